// poisson-tree/variable: "poisson-tree" (wasm inlined, zero configuration) plus the `radii`
// option, a radius that varies over the domain (stippling, density maps), and the `polygon` and
// `mask` options, a domain of any shape, and the `depth` option, a box in 3-D. Its own entry with
// its own .wasm, because the variable sampler would take "poisson-tree" past its size budget
// (docs/performance.md, Size): pages that never vary the radius do not download it.
import BYTES, { ROT } from '../pkg/poisson_tree_variable_bytes.js';
import { inlined, provide } from './load.js';
import { create } from './radii.js';
import { create as dims } from './dims.js';
import * as shape from './shape.js';

provide({ ...inlined(BYTES, ROT), radii: create, shape, dims });

export { default as init, initSync } from './load.js';
export { poissonDisc, Sampler, StepKind } from './sampler.js';
export { forEachEdge } from './arrays.js';
