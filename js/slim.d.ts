// "poisson-tree/slim": the sampler, the .wasm a separate file (await init() once in a browser):
// one radius, both schemes, the step API, tracing and seeds; no `wrap`, `radii` or `maximal`.
import { SamplerBase, type SlimOptions } from './sampler.js';

export { default as init, initSync, StepKind } from './sampler.js';
export type { InitInput, InitOutput, SyncInitInput, SeedResult, SlimOptions, SlimOptions as SamplerOptions } from './sampler.js';
export { forEachEdge } from './arrays.js';

/** `new Sampler({ width, height, radius, tries = 30, seed, scheme = "classic", nonCrossing = false })`. */
export declare class Sampler extends SamplerBase {
  constructor(options: SlimOptions);
}
/** The whole set in one call: positions `[x0, y0, x1, y1, …]`, a fresh array the caller owns. */
export function poissonDisc(options: SlimOptions): Float64Array;
