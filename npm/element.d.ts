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

declare global {
  interface HTMLElementTagNameMap {
    'poisson-tree': PoissonTreeElement;
  }
}
