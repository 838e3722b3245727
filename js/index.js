// poisson-tree: the sampler, with its wasm inlined, so it loads with no configuration anywhere a
// module runs (node, any bundler, a dev server, a plain page): `new Sampler({ width, height,
// radius })` or `poissonDisc({ ... })` straight after the import, no `init()` needed (it is
// there for those who prefer to compile off the main thread: `await init()`).
//
// pkg/poisson_tree_bytes.js (tools/inline-wasm.mjs) holds the .wasm as a pure-ASCII string, one
// char per byte, rotated by ROT so that gzip sees few escapes (its cost over the .wasm: docs/performance.md, Size).
import BYTES, { ROT } from '../pkg/poisson_tree_bytes.js';
import { inlined, provide } from './load.js';

provide(inlined(BYTES, ROT));

export { default as init, initSync } from './load.js';
export { poissonDisc, Sampler, StepKind } from './sampler.js';
export { forEachEdge } from './arrays.js';
