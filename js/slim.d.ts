// "poisson-tree/slim": the sampler, the .wasm a separate file (await init() once in a browser).
export { default as init, initSync, poissonDisc, Sampler, StepKind } from './sampler.js';
export type { InitInput, InitOutput, SyncInitInput, SamplerOptions, SeedResult } from './sampler.js';
export { forEachEdge } from './arrays.js';
