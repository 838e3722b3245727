// Types of poisson-tree/explain: the explainer's figures.
import type { Sampler } from './index.js';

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

/** Register every figure not yet registered. Importing this module in a browser already does;
 * on a server (no DOM) importing registers nothing and throws nothing. */
export function define(): void;

declare global {
  namespace JSX {
    interface IntrinsicElements {
      'pt-random-vs-poisson': Record<string, unknown>;
      'pt-dart-throwing': Record<string, unknown>;
      'pt-bridson-steps': Record<string, unknown>;
      'pt-five-seeds': Record<string, unknown>;
      'pt-voronoi': Record<string, unknown>;
      'pt-spectrum': Record<string, unknown>;
    }
  }
  interface HTMLElementTagNameMap {
    'pt-random-vs-poisson': RandomVsPoisson;
    'pt-dart-throwing': DartThrowing;
    'pt-bridson-steps': BridsonSteps;
    'pt-five-seeds': FiveSeeds;
    'pt-voronoi': Voronoi;
    'pt-spectrum': Spectrum;
  }
}
