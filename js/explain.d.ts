// Types of poisson-tree/explain: the explainer's figures.
/// <reference lib="dom" />
import type { Sampler } from './index.js';

/** Base of the explainer elements: a canvas sized by CSS, controls, a status line. */
export declare class ExplainerElement extends HTMLElement {
  /** How long a slice of a figure's first layout runs before the rest waits for another task, in ms (12); 0: a part a task. */
  static sliceMs: number;
  /** Whether it animates (play/pause); never autoplays under prefers-reduced-motion. */
  animating: boolean;
  readonly canvas: HTMLCanvasElement;
  readonly status: HTMLOutputElement;
  /** The figure's own coordinates (CSS px when first laid out); a resize scales, never restarts. */
  readonly size: { w: number; h: number };
  /** Whether it has drawn its first picture (its first layout and draw run in idle tasks after it connects). */
  readonly shown: boolean;
  /** Lay the figure out anew for its current size (what its Reset / Re-roll / Clear button does). */
  restart(): void;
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
  /** [darts thrown, rejection rate, points kept / Bridson's points], every 20 darts. */
  readonly curve: [number, number, number][];
}
/** One grid cell r/√2 wide: its diagonal is r, so a point's disc of radius r covers it. */
export declare class GridCell extends ExplainerElement {
  /** The point, in cell units from the cell's top-left corner. */
  readonly point: [number, number];
  /** The farthest spot of the cell from the point, in units of r (never more than 1). */
  readonly farthest: number;
}
/** Bridson step by step: Back, Step, Play/Pause, Reset, a timeline, speed, r, k. */
export declare class BridsonSteps extends ExplainerElement {
  readonly sampler: Sampler | null;
  /** Steps in the whole run, to saturation. */
  readonly total: number;
  /** One sampler step: 0 done, 1 accepted, 2 retired. */
  step(): number;
  /** Go to step t (0 to total), forward or back. */
  seek(t: number): void;
}
/** The five-seed click on a small canvas with the grid visible. */
export declare class FiveSeeds extends ExplainerElement {
  readonly sampler: Sampler | null;
  /** Colours planted so far (clicks that placed at least one seed). */
  readonly colours: number;
  /** Points a second it grows at (it fills in about 24 s). */
  readonly pace: number;
  /** Plant five seeds at (x, y) in figure coordinates; returns how many fitted. */
  plant(x: number, y: number): number;
}
/** Voronoi cells (exact polygons) of drifting Poisson vs white-noise points, with area histograms. */
export declare class Voronoi extends ExplainerElement {
  readonly panels: { name: string; n: number; pw: number; ph: number; xy: Float64Array; cells: number[][]; areas: Float64Array; spread: number }[];
}
/** Radially averaged power spectrum of Poisson vs white-noise sets. */
export declare class Spectrum extends ExplainerElement {
  readonly curves: { poisson: number[]; white: number[]; n: number } | null;
}

/** One tile made with `wrap: true`, repeated 3×3 with its Voronoi cells; Wrap on/off, Re-roll. */
export declare class Tiling extends ExplainerElement {
  /** Whether the tile is made on a torus (the Wrap button). */
  wrap: boolean;
  /** Pairs closer than r in the 3×3 tiling (only across seams can there be any). */
  readonly tooClose: number;
}
/** A shape filled by the box filter and in the step, side by side; its sampler is "poisson-tree/variable", imported when it connects. */
export declare class ShapeFill extends ExplainerElement {
  /** What was drawn, in the figure's units (null before the first layout). */
  readonly sets: {
    r: number; pw: number; ph: number; stacked: boolean;
    box: { kept: Float64Array; dropped: Float64Array; share: number };
    shape: { points: Float64Array; share: number };
  } | null;
}

/** Register every figure not yet registered. Importing this module in a browser already does;
 * on a server (no DOM) importing registers nothing and throws nothing. */
export function define(): void;

declare global {
  namespace JSX {
    interface IntrinsicElements {
      'pt-random-vs-poisson': Record<string, unknown>;
      'pt-dart-throwing': Record<string, unknown>;
      'pt-grid-cell': Record<string, unknown>;
      'pt-bridson-steps': Record<string, unknown>;
      'pt-five-seeds': Record<string, unknown>;
      'pt-voronoi': Record<string, unknown>;
      'pt-spectrum': Record<string, unknown>;
      'pt-tiling': Record<string, unknown>;
      'pt-shape-fill': Record<string, unknown>;
    }
  }
  interface HTMLElementTagNameMap {
    'pt-random-vs-poisson': RandomVsPoisson;
    'pt-dart-throwing': DartThrowing;
    'pt-grid-cell': GridCell;
    'pt-bridson-steps': BridsonSteps;
    'pt-five-seeds': FiveSeeds;
    'pt-voronoi': Voronoi;
    'pt-spectrum': Spectrum;
    'pt-tiling': Tiling;
    'pt-shape-fill': ShapeFill;
  }
}
