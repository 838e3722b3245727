import type { Sampler } from './pkg/poisson_tree.js';

/**
 * `<poisson-tree>`: Bridson's sampler growing a visible spanning tree.
 *
 * Attributes (bad values fall back to the default with a console warning):
 * `radius` (1-500, 8), `tries` (1-100, 30), `speed` (points per second; default saturates in
 * about 14 s), `seed` (integer), `palette` (CSS colours), `background` (CSS colour or
 * "transparent"), `line-width` (0.1-20, 1.25), `scheme` ("classic" | "dense"), `loop`
 * (boolean), `hold` (seconds, 0-60, 2.5).
 */
export declare class PoissonTreeElement extends HTMLElement {
  static readonly observedAttributes: string[];
  /** The live sampler: read its arrays, do not free it. Null before the wasm module loads. */
  readonly sampler: Sampler | null;
  /** The colours in use; group g is drawn in palette[g % palette.length]. */
  readonly palette: string[];
  readonly state: 'idle' | 'growing' | 'saturated' | 'fading';
  /** Times the canvas saturated since it was attached. */
  readonly cycles: number;
  /** Set to an array to collect per-frame timings (ms). */
  frameStats: { sample: number; draw: number; points: number }[] | null;
  /** Clear the canvas and grow a new tree from a random seed. */
  reset(): void;
  pause(): void;
  play(): void;
  /** Five seeds in a cross at (x, y), CSS pixels, in a new colour; returns how many were placed. */
  addSeeds(x: number, y: number): number;
  addEventListener<K extends keyof PoissonTreeElementEventMap>(
    type: K,
    listener: (this: PoissonTreeElement, ev: PoissonTreeElementEventMap[K]) => unknown,
    options?: boolean | AddEventListenerOptions,
  ): void;
  addEventListener(type: string, listener: EventListenerOrEventListenerObject, options?: boolean | AddEventListenerOptions): void;
}

export interface PoissonTreeElementEventMap extends HTMLElementEventMap {
  /** The canvas is full: nothing more fits. */
  saturated: Event;
}

/** The attributes, as an object (for frameworks and typed templates). */
export interface PoissonTreeAttributes {
  radius?: number | string;
  tries?: number | string;
  speed?: number | string;
  seed?: number | string;
  palette?: string;
  background?: string;
  'line-width'?: number | string;
  scheme?: 'classic' | 'dense';
  loop?: boolean | '';
  hold?: number | string;
}

/** Base of the explainer elements: a canvas sized by CSS, controls, a status line. */
export declare class ExplainerElement extends HTMLElement {
  /** Whether it animates (play/pause); never autoplays under prefers-reduced-motion. */
  animating: boolean;
  readonly canvas: HTMLCanvasElement;
  readonly status: HTMLOutputElement;
}
/** Random vs Poisson: the same number of points, side by side; a Re-roll button. */
export declare class RandomVsPoisson extends ExplainerElement {
  readonly counts: { random: number; poisson: number };
}
/** Dart throwing live, with Bridson's cost for the same domain. */
export declare class DartThrowing extends ExplainerElement {
  readonly stats: { attempts: number; accepted: number; checks: number };
  readonly bridson: { points: number; iterations: number; candidates: number } | null;
  readonly rejectionRate: number;
}
/** Bridson step by step: Step, Play/Pause, speed, Reset, r, k. */
export declare class BridsonSteps extends ExplainerElement {
  readonly sampler: Sampler | null;
  /** One sampler step: 0 done, 1 accepted, 2 retired. */
  step(): number;
}
/** The five-seed click on a small canvas with the grid visible. */
export declare class FiveSeeds extends ExplainerElement {
  readonly sampler: Sampler | null;
  plant(x: number, y: number): number;
}
/** Voronoi cells (computed in wasm) of Poisson vs white-noise points, with area histograms. */
export declare class Voronoi extends ExplainerElement {}
/** Radially averaged power spectrum of Poisson vs white-noise sets. */
export declare class Spectrum extends ExplainerElement {
  readonly curves: { poisson: number[]; white: number[]; n: number } | null;
}

declare global {
  interface HTMLElementTagNameMap {
    'poisson-tree': PoissonTreeElement;
    'pt-random-vs-poisson': RandomVsPoisson;
    'pt-dart-throwing': DartThrowing;
    'pt-bridson-steps': BridsonSteps;
    'pt-five-seeds': FiveSeeds;
    'pt-voronoi': Voronoi;
    'pt-spectrum': Spectrum;
  }
}
