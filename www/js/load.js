// Loads the wasm package once per page. `new URL(..., import.meta.url)` (inside the glue) finds
// the .wasm next to it, so no bundler configuration is needed.
import init, { Sampler } from '../pkg/poisson_tree.js';

let ready = null;
let exports = null;

/** Resolves to the `Sampler` class once the wasm module is instantiated (once per page). */
export function load() {
  ready ??= init().then((wasm) => {
    exports = wasm;
    return Sampler;
  });
  return ready;
}

/** Bytes of wasm linear memory in use by this page's module (0 before `load()` resolves). */
export function wasmMemoryBytes() {
  return exports ? exports.memory.buffer.byteLength : 0;
}
