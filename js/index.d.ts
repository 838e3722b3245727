// "poisson-tree": the sampler, the wasm inlined (no init() needed).
export { default as init, initSync, poissonDisc, Sampler, StepKind } from './sampler.js';
export type { InitInput, InitOutput, SyncInitInput, SamplerOptions, SeedResult, Radii, Shape, Mask } from './sampler.js';
export { forEachEdge } from './arrays.js';
