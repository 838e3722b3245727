// Loads the shape-capable sampler ("poisson-tree/variable", its own wasm) once per page, for the
// hero with a shape and the shape figure. The import is dynamic, so a page that never shows a
// shape downloads none of it: in the package ./variable.js beside element.js and explain.js (an
// external of their bundles, tools/package.mjs), in the site pages/variable.js (tools/serve.mjs).

let shapes = null;

/** Resolves to the variable entry's `Sampler` class (polygon, mask) once its wasm is instantiated. */
export function loadShapes() {
  shapes ??= import('../variable.js').then(({ init, Sampler }) => init().then(() => Sampler));
  return shapes;
}
