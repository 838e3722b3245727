// "poisson-tree": the sampler, the wasm inlined (no init() needed): one radius, both schemes,
// `nonCrossing` and `wrap` (MainOptions). The other modes are "poisson-tree/variable"'s.
import { SamplerBase, type MainOptions } from './sampler.js';

export { default as init, initSync, StepKind } from './sampler.js';
export type { InitInput, InitOutput, SyncInitInput, SeedResult, MainOptions, MainOptions as SamplerOptions } from './sampler.js';
export { forEachEdge } from './arrays.js';

/** `new Sampler({ width, height, radius, tries = 30, seed, scheme = "classic", nonCrossing = false, wrap = false })`. */
export declare class Sampler extends SamplerBase {
  constructor(options: MainOptions);
}
/** The whole set in one call: positions `[x0, y0, x1, y1, …]`, a fresh array the caller owns. */
export function poissonDisc(options: MainOptions): Float64Array;
