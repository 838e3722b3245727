// poisson-tree/slim: the sampler with its .wasm kept a separate file (poisson_tree_bg.wasm beside
// this module), for pages that count bytes or want the browser's streaming compile: in a browser
// `await init()` once (or `init(url)` for a .wasm served from elsewhere, a CDN); in node nothing,
// the file is read from disk on first use. Bundlers that understand `new URL(file,
// import.meta.url)` (Vite build, webpack 5, Parcel) copy the .wasm; Vite's dev server and
// esbuild do not, so there use "poisson-tree", which has the bytes inlined.
import { provide } from './load.js';

// The literal is rewritten to './poisson_tree_bg.wasm' in the package (tools/package.mjs).
const url = () => new URL('../pkg/poisson_tree_bg.wasm', import.meta.url);
// Node (and Deno, Bun): read the file, synchronously. No import statement, so that bundlers for
// the browser see nothing to resolve; getBuiltinModule is in node 20.16 and 22.3.
const fs = () => (url().protocol === 'file:' ? globalThis.process?.getBuiltinModule?.('fs') : undefined);
provide({
  bytes: () => fs()?.readFileSync(url()) ?? null,
  input: () => fs()?.readFileSync(url()) ?? url(),
});

export { default as init, initSync } from './load.js';
export { poissonDisc, Sampler, StepKind } from './sampler.js';
export { forEachEdge } from './arrays.js';
