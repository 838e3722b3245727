// "poisson-tree/variable": "poisson-tree" with its own inlined .wasm, the one with `radii` and
// `maximal` today; the same types (soon an alias of it).
export * from './index.js';
