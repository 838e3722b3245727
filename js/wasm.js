// Instantiating the .wasm. It imports nothing (src/wasm.rs is plain `extern "C"`, no
// wasm-bindgen), so this is all the glue there is; js/sampler.js calls the exports,
// `pt_<method>(sampler, ...)`, directly.

/** Bytes or a `WebAssembly.Module`, compiled and instantiated now; the exports. */
export function instantiateSync(input) {
  const module = input instanceof WebAssembly.Module ? input : new WebAssembly.Module(input);
  return new WebAssembly.Instance(module).exports;
}

/** The same from a URL, a `Response` (or a promise of one), bytes or a module, off the main thread. */
export async function instantiate(input) {
  input = await input;
  if (typeof input === 'string' || input instanceof URL) input = await fetch(input);
  if (typeof Response === 'function' && input instanceof Response) {
    if (!input.ok) throw new Error(`poisson-tree: fetching the .wasm failed: ${input.status} ${input.statusText} (${input.url})`);
    // Streaming needs the right MIME type; a server without it still gets a working module.
    input = await (input.headers.get('content-type')?.startsWith('application/wasm')
      ? WebAssembly.compileStreaming(input)
      : input.arrayBuffer());
  }
  // From bytes: { module, instance }; from a module: the instance.
  const out = await WebAssembly.instantiate(input);
  return (out.instance ?? out).exports;
}
