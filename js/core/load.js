// Loads the sampler once per page, for every element. The main entry has the wasm inlined, so
// this needs no URL and no bundler configuration; `init()` compiles it off the main thread.
import { init, Sampler } from '../index.js';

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
