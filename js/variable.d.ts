// "poisson-tree/variable": "poisson-tree" plus the `radii` option (a radius that varies over
// the domain), with its own inlined .wasm.
export { default as init, initSync, poissonDisc, Sampler, StepKind } from './sampler.js';
export type { InitInput, InitOutput, SyncInitInput, SamplerOptions, SeedResult, Radii } from './sampler.js';
export { forEachEdge } from './arrays.js';
