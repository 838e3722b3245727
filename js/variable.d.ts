// "poisson-tree/variable": "poisson-tree" with its own inlined .wasm, and every mode:
// `radii`, `maximal`, `polygon`, `mask`, `count` and `depth` (SamplerOptions).
export { default as init, initSync, poissonDisc, Sampler, StepKind } from './sampler.js';
export type { InitInput, InitOutput, SyncInitInput, SamplerOptions, SeedResult, Radii, Shape, Mask } from './sampler.js';
export { forEachEdge } from './arrays.js';
