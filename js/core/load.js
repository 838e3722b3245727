// Loads the sampler once per page, for every element. The main entry has the wasm inlined, so
// this needs no URL and no bundler configuration; `init()` compiles it off the main thread.
// The import is dynamic: it runs when the first element connects (never on a server, where
// none does), and an entry whose elements load another sampler (pt-stipple's "variable")
// names this one without fetching it.

let ready = null;
let exports = null;

/** Resolves to the `Sampler` class once the wasm module is instantiated (once per page). */
export function load() {
  ready ??= import('../index.js').then(({ init, Sampler }) => init().then((wasm) => {
    exports = wasm;
    return Sampler;
  }));
  return ready;
}

/** Bytes of wasm linear memory in use by this page's module (0 before `load()` resolves). */
export function wasmMemoryBytes() {
  return exports ? exports.memory.buffer.byteLength : 0;
}

/**
 * The one load-and-report of every element: `ready(Sampler)` once `loader()` resolves, or, when
 * it fails, a console error, `failed()` and an `error` event on `el` that names the cause.
 */
export function loadFor(el, loader, ready, failed) {
  loader().then(ready, (e) => {
    console.error(`<${el.localName}>: could not load the sampler`, e);
    failed();
    el.dispatchEvent(new ErrorEvent('error', { error: e, message: `could not load the sampler: ${e?.message ?? e}` }));
  });
}
