// The one loader: where the wasm comes from (the entry says, through `provide()`), and its one
// instance, `wasm` (its exports) and `memory`, which js/sampler.js calls and reads.
//
// Where the wasm comes from is the entry's business, not this file's: js/index.js hands over
// bytes inlined in the module (zero configuration anywhere), js/slim.js a URL beside itself (the
// .wasm a separate, streaming-compiled file). Either way `new Sampler()` works with no `init()`
// wherever the bytes can be had synchronously (inlined, or read from disk in node): `ready()`.
import { instantiate, instantiateSync } from './wasm.js';
import { fail } from './check.js';

/** The instance's exports, and its memory; null until loaded (live bindings). */
export let wasm = null;
export let memory = null;
/**
 * Set once by the entry: `{ bytes() }` (sync: bytes or null), `{ input() }` (for init()), and
 * in "poisson-tree/variable" `{ radii(wasm, radii, width, height, tries, seed) }` (js/radii.js).
 */
export let source = null;

/** Called once by the entry module (js/index.js, js/slim.js): where the wasm comes from. */
export function provide(s) {
  // Where entries share this file (the source tree: an explainer page with a figure from each),
  // the one that does most wins until the wasm is loaded: poisson-tree/variable's .wasm does
  // everything pds's does (the 3-D box), which does everything poisson-tree's does. (The
  // package's entries are separate bundles, each with its own copy.)
  const rank = (e) => (e.radii ? 2 : 0) + (e.dims ? 1 : 0);
  if (!source || (rank(s) > rank(source) && !wasm)) source = s;
}

/**
 * The bytes of a .wasm inlined as text (tools/inline-wasm.mjs: a char per byte, rotated by
 * `rot`), decoded when first asked for: what an inlining entry provides as `bytes` and `input`.
 * A plain loop: `Uint8Array.from(text, f)` made a one-char string and a call per byte, about
 * eight times the time on a page's cold first load (docs/performance.md, Frames and pages).
 */
export function inlined(text, rot) {
  let bytes = null;
  const decode = () => {
    if (!bytes) {
      bytes = new Uint8Array(text.length);
      for (let i = 0; i < text.length; i++) bytes[i] = text.charCodeAt(i) - rot;
    }
    return bytes;
  };
  return { bytes: decode, input: decode };
}

// The first instance stays. Two init() calls at once (two elements each loading), or an
// initSync() while an init() compiles, would each instantiate the module; had the later one
// replaced the first, samplers made in between would call into the wrong memory and trap.
const loaded = (w) => {
  if (!wasm) {
    wasm = w;
    memory = w.memory;
  }
  return wasm;
};
let pending = null;

/**
 * Instantiate the wasm module (once; later calls resolve to the same exports). With no argument
 * the entry's own source is used; `input` is a URL, a `Response`, bytes or a `WebAssembly.Module`
 * (or `{ module_or_path }`), for a .wasm served from elsewhere (a CDN).
 */
export default async function init(input) {
  if (wasm) return wasm;
  pending ??= instantiate(input === undefined ? source.input() : input?.module_or_path ?? input).then(loaded, (e) => { pending = null; throw e; });
  return pending;
}

/** The same, synchronously: `initSync()` (when the entry can read the bytes) or `initSync({ module: bytes })`. */
export function initSync(input) {
  if (wasm) return wasm;
  const module = input === undefined ? source.bytes() : input?.module ?? input;
  if (!module) fail('initSync()', 'needs the bytes here: initSync({ module: bytes }), or await init()');
  return loaded(instantiateSync(module));
}

/** The instance, loaded now from the entry's bytes if need be (what `new Sampler` does first). */
export function ready() {
  if (!wasm) {
    const bytes = source.bytes();
    if (!bytes) fail('poisson-tree/slim', 'is not loaded yet: await init() first');
    initSync({ module: bytes });
  }
  return wasm;
}
