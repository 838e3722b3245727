/// <reference path="./frameworks.d.ts" />
/// <reference lib="dom" />
import type { Sampler } from './index.js';

/**
 * `<poisson-tree>`: Bridson's sampler growing a visible spanning tree.
 *
 * Attributes (bad values fall back to the default with a console warning):
 * `radius` (1-500, 8), `tries` (1-100, 30), `speed` (points per second; default saturates in
 * about 14 s), `seed` (integer), `palette` (CSS colours), `background` (CSS colour or
 * "transparent"), `line-width` (0.1-20, 1.25), `scheme` ("classic" | "dense"), `loop`
 * (boolean), `hold` (seconds, 0-60, 2.5), `max-pixel-ratio` (1-3, 2), `height` (a CSS length, or
 * px), `colours` (1-7, 1: the colours a tree starts from), `hint` (boolean or a text: a label
 * saying that a tap plants, until the first plant), `text` (grow inside these letters: the
 * element's computed font-family and font-weight, or the `font-family` and `font-weight`
 * attributes, fitted to the box), `mask` (an image URL: inside where it is opaque and dark),
 * `mask-polygon` (JSON rings, x and y from 0 to 1 across the box); a shape loads
 * poisson-tree/variable. CSS custom properties `--pt-background`, `--pt-palette`, `--pt-line-width` apply where
 * the attribute is missing; under a light colour scheme the default background is transparent.
 */
export declare class PoissonTreeElement extends HTMLElement {
  static readonly observedAttributes: string[];
  /** The live sampler: read its arrays, do not free it. Null before the wasm module loads. */
  readonly sampler: Sampler | null;
  /** The shape the sampler fills, as given to it in CSS pixels (`text`, `mask`, `mask-polygon`); null without one. */
  readonly shape: { mask: { image: ImageData; threshold: number } } | { polygon: number[][][] | number[][][][] } | null;
  /** The colours in use; group g is drawn in palette[g % palette.length]. Settable. */
  get palette(): string[];
  set palette(v: string[] | string);
  /**
   * "idle" until the first layout (no size yet, or the wasm loading); "error": the wasm module
   * failed to load, or no sampler fits this size (the grid cap, or memory); an `error` event
   * carried the cause, and a resize tries again.
   */
  readonly state: 'idle' | 'growing' | 'saturated' | 'error';
  // The attributes, reflected: reading gives the value in use (the default when the attribute is
  // missing or bad); setting writes the attribute; null or undefined removes it.
  get radius(): number;
  set radius(v: number | string | null | undefined);
  get tries(): number;
  set tries(v: number | string | null | undefined);
  /** 0: the default pace. */
  get speed(): number;
  set speed(v: number | string | null | undefined);
  get seed(): number | undefined;
  set seed(v: number | string | null | undefined);
  get background(): string;
  set background(v: string | null | undefined);
  get lineWidth(): number;
  set lineWidth(v: number | string | null | undefined);
  get scheme(): 'classic' | 'dense';
  set scheme(v: 'classic' | 'dense' | null | undefined);
  get hold(): number;
  set hold(v: number | string | null | undefined);
  /** The backing store's most device pixels a CSS pixel (1-3, 2). */
  get maxPixelRatio(): number;
  set maxPixelRatio(v: number | string | null | undefined);
  loop: boolean;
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
  /** The canvas is full: nothing more fits. Bubbles, and is composed. */
  saturated: Event;
  /** The wasm module failed to load, or no sampler fits this size; `error` is the cause. */
  error: ErrorEvent;
}

/** Register `<poisson-tree>` if not yet registered. Importing this module in a browser already
 * does; on a server (no DOM) importing registers nothing and throws nothing. The explainer's
 * figures are in `poisson-tree/explain`. */
export function define(): void;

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
  'max-pixel-ratio'?: number | string;
  height?: number | string;
  colours?: number | string;
  hint?: boolean | string;
  text?: string;
  mask?: string;
  'mask-polygon'?: string;
  'font-family'?: string;
  'font-weight'?: number | string;
}

/** What JSX accepts on `<poisson-tree>` besides a framework's own (React 19, Preact, Vue, Svelte: frameworks.d.ts). */
export type PoissonTreeJSX = import('./frameworks.js').PoissonTreeJSXProps;

declare global {
  interface HTMLElementEventMap {
    /** From `<poisson-tree>`: the canvas is full. */
    saturated: Event;
  }
  interface HTMLElementTagNameMap {
    'poisson-tree': PoissonTreeElement;
  }
}
