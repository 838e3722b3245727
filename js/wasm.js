// Instantiating the .wasm and calling its exports: what wasm-bindgen's generated glue does for
// `RawSampler` (src/wasm.rs), written for this module only, in a third of its size (its glue
// was 1.5 KB of the 12 KB budget gzipped). The Rust side is still wasm-bindgen's: the exports
// are `rawsampler_<method>(ptr, ...)`, `__wbg_rawsampler_free(ptr, 0 | 1)` and
// `__wbindgen_start`, and the module imports a thrower and an externref-table initialiser. The
// imports are matched by name, not by their hashed full names, and any other import fails at
// load with a message: a wasm-bindgen upgrade that changes this is caught by every test. The
// crate pins wasm-bindgen with `=` for that reason.

let exports = null;

/** The imports the module asks for (`WebAssembly.Module.imports`), each by what it does. */
function imports(module) {
  const out = {};
  for (const { module: from, name } of WebAssembly.Module.imports(module)) {
    (out[from] ??= {})[name] = name.includes('wbindgen_throw')
      ? (ptr, len) => { throw new Error(new TextDecoder().decode(new Uint8Array(exports.memory.buffer, ptr >>> 0, len))); }
      : name === '__wbindgen_init_externref_table'
        ? () => {
          // wasm-bindgen's reserved slots (0.2.130): undefined, then undefined, null, true, false.
          const t = exports.__wbindgen_externrefs;
          t.set(0, undefined);
          t.set(1024, undefined);
          t.set(1025, null);
          t.set(1026, true);
          t.set(1027, false);
        }
        : () => { throw new Error(`poisson-tree: no import ${name}`); };
  }
  return out;
}

function start(instance) {
  exports = instance.exports;
  exports.__wbindgen_start();
  return exports;
}

/** Bytes or a `WebAssembly.Module`, compiled and instantiated now. */
export function instantiateSync(input) {
  const module = input instanceof WebAssembly.Module ? input : new WebAssembly.Module(input);
  return start(new WebAssembly.Instance(module, imports(module)));
}

/** The same from a URL, a `Response` (or a promise of one), bytes or a module, off the main thread. */
export async function instantiate(input) {
  input = await input;
  if (typeof input === 'string' || input instanceof URL) input = await fetch(input);
  let module;
  if (typeof Response === 'function' && input instanceof Response) {
    if (!input.ok) throw new Error(`poisson-tree: fetching the .wasm failed: ${input.status} ${input.statusText} (${input.url})`);
    // Streaming needs the right MIME type; a server without it still gets a working module.
    module = await (input.headers.get('content-type')?.startsWith('application/wasm')
      ? WebAssembly.compileStreaming(input)
      : WebAssembly.compile(await input.arrayBuffer()));
  } else {
    module = input instanceof WebAssembly.Module ? input : await WebAssembly.compile(input);
  }
  return start(await WebAssembly.instantiate(module, imports(module)));
}
