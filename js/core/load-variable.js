// Loads "poisson-tree/variable" (the sampler with `radii`, its own wasm) once per page, for the
// elements that vary the radius (<pt-stipple>). Apart from load.js so that the other elements'
// bundles do not carry the variable sampler.
import { init, Sampler } from '../variable.js';

let ready = null;

/** Resolves to the variable entry's `Sampler` class once its wasm is instantiated. */
export function loadVariable() {
  ready ??= init().then(() => Sampler);
  return ready;
}
