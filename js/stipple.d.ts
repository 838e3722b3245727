// Types of poisson-tree/stipple: <pt-stipple>, a picture stippled by a variable-radius set.
/// <reference lib="dom" />
import type { Sampler } from './variable.js';
import type { ExplainerElement } from './explain.js';

/** RGBA pixels, as an ImageData has them. */
export interface Picture { readonly data: Uint8ClampedArray | Uint8Array; readonly width: number; readonly height: number }

/**
 * `<pt-stipple src="same-origin.png">`: the picture stippled live, dots dense where it is dark.
 * Without `src` or `image`, it stipples `scene()`. Uses "poisson-tree/variable"'s `radii`.
 * `mask="logo.png"` (an image URL stretched over the picture: inside where it is opaque and
 * dark) or `mask-alpha` (the picture's own alpha, inside where it is at least half opaque):
 * dots only inside, every piece of the mask seeded.
 */
export declare class Stipple extends ExplainerElement {
  /** The picture stippled; setting it re-stipples. `null`: the built-in scene. */
  image: Picture | null;
  /** The sampler of the current stipple (its `radii` give each dot's radius). */
  readonly sampler: Sampler | null;
  /** The panel and radius range: `{ pad, pw, ph, min, max, expected }` (expected: dots when full). */
  readonly art: { pad: number; pw: number; ph: number; min: number; max: number; expected: number } | null;
}

/** The built-in picture: a lit sphere and its shadow, computed per pixel (no download). */
export function scene(width: number, height: number): Picture;
/** Register <pt-stipple> (importing already does, in a browser). */
export function define(): void;
