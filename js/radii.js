// The `radii` option (a radius that varies over the domain), for "poisson-tree/variable" only:
// the entry hands `create` to js/load.js (which js/sampler.js asks), so "poisson-tree" and
// "poisson-tree/slim" carry neither this parser nor the variable sampler's wasm. The radii are
// read into a JS array first, and copied into a buffer in wasm memory (`pt_buffer`) only once no
// user code can run any more: a getter on the caller's data that grew wasm memory would
// otherwise detach the view being written (issue 34, F10). The buffer is checked there
// (`pt_check_raster`, the core's codes) and taken by `pt_create_raster`, which owns it from then
// on; on any error before that, it is given back (`pt_buffer_free`).
import { fail, number, show, size } from './check.js';
import { oom, said, TOO_MANY_CELLS, view } from './sampler.js';
import { VariableUnsupported } from '../pkg/messages.js';
import { VARIABLE_MESSAGES } from '../pkg/variable-messages.js';

/**
 * The `radii` option as f32 radii: `{ data, cols, rows }`, radii row-major, or
 * `{ image, min, max, gamma = 1 }`, an ImageData (or `{ data, width, height }` of RGBA bytes)
 * whose dark pixels get `min` and light ones `max`: `r = min + (max - min) * luminance^gamma`,
 * transparent pixels counting as white. Returns `[cols, rows, radii]` (a Float32Array).
 */
const RADII_KEYS = [['data', 'cols', 'rows'], ['image', 'min', 'max', 'gamma']];
/** A radius raster holds 32-bit floats: a positive radius past their range rounds to 0 or Infinity. */
const F32 = 'a 32-bit float, from 1.401298464324817e-45 to 3.4028234663852886e+38';
const outside = (name, v) => fail(name, `is ${v}, outside what a radius raster holds (${F32}): give a radius in that range`);
/** Whether `v`, a finite radius > 0, turned into 0 or Infinity as a 32-bit float `r`. */
const lost = (v, r) => (r === 0 || r === Infinity) && v > 0 && Number.isFinite(v);
function raster(v) {
  if (v === null || typeof v !== 'object' || ArrayBuffer.isView(v)) fail('radii', 'must be { data, cols, rows } (radii) or { image, min, max, gamma } (an ImageData)', v);
  const o = Object.create(null);
  for (const k of Object.keys(v)) o[k] = v[k];
  if ('image' in o && 'data' in o) fail('radii', `takes { ${RADII_KEYS[0].join(', ')} } or { ${RADII_KEYS[1].join(', ')} }, not both`);
  const keys = 'image' in o ? RADII_KEYS[1] : RADII_KEYS[0];
  for (const k in o) if (!keys.includes(k)) fail('radii', `has no option "${k}"; give { ${RADII_KEYS[0].join(', ')} } or { ${RADII_KEYS[1].join(', ')} }`);
  if (!('image' in o)) {
    const cols = size(o.cols, 'radii.cols'), rows = size(o.rows, 'radii.rows'), d = o.data;
    if (!(d instanceof Float32Array || d instanceof Float64Array || Array.isArray(d))) fail('radii.data', 'must be a Float32Array (or Float64Array, or array) of cols * rows radii', d);
    if (d.length !== cols * rows) fail('radii.data', `must hold cols * rows radii, cols and rows >= 1 (got ${d.length} values for ${cols} x ${rows})`);
    const buf = new Float32Array(d.length);
    for (let i = 0; i < d.length; i++) {
      const x = d[i];
      if (!(typeof x === 'number' && x > 0 && x < Infinity)) fail(`radii.data[${i}]`, 'must be a finite number > 0 (a radius)', x);
      buf[i] = x;
      if (lost(x, buf[i])) outside(`radii.data[${i}]`, x);
    }
    return [cols, rows, buf];
  }
  const img = o.image;
  if (img === null || typeof img !== 'object' || !(img.data instanceof Uint8ClampedArray || img.data instanceof Uint8Array)) fail('radii.image', 'must be an ImageData (or { data: Uint8ClampedArray of RGBA, width, height })', img);
  const cols = size(img.width, 'radii.image.width'), rows = size(img.height, 'radii.image.height');
  if (!cols || !rows || img.data.length !== 4 * cols * rows) fail('radii.image', `must hold 4 * width * height RGBA bytes, width and height >= 1 (got ${img.data.length} bytes for ${cols} x ${rows})`);
  const min = number(o.min, 'radii.min'), max = number(o.max, 'radii.max');
  for (const [name, v] of [['radii.min', min], ['radii.max', max]]) if (lost(v, Math.fround(v))) outside(name, v);
  if (!(min > 0 && max >= min && Number.isFinite(max))) fail('radii', `needs min and max with 0 < min <= max, finite (got min ${show(min)}, max ${show(max)})`);
  const gamma = o.gamma === undefined ? 1 : number(o.gamma, 'radii.gamma');
  if (!(gamma > 0 && Number.isFinite(gamma))) fail('radii.gamma', 'must be a finite number > 0', gamma);
  const buf = new Float32Array(cols * rows), px = img.data, span = max - min, curve = gammaCurve(gamma);
  for (let i = 0, j = 0; i < buf.length; i++, j += 4) {
    const a = px[j + 3] / 255, lum = (0.2126 * px[j] + 0.7152 * px[j + 1] + 0.0722 * px[j + 2]) / 255;
    const v = lum * a + 1 - a;
    if (curve && v >= DARK) {
      // Math.pow per pixel cost 350 ns (22 s for 8000²): the table, between its two levels.
      const t = v * LEVELS, k = t | 0;
      buf[i] = min + span * (curve[k] + (curve[k + 1] - curve[k]) * (t - k));
    } else buf[i] = min + span * (curve ? Math.pow(v, gamma) : v);
  }
  return [cols, rows, buf];
}

/**
 * `level^gamma` at LEVELS + 1 levels `k / LEVELS` (and once more past the last, so that reading
 * at white stays inside it); null for gamma 1. Read linearly between two levels, which is
 * within 2e-6 of `v^gamma` from DARK up for gamma from 0.1 to 10 (the error grows with the
 * curve's bend, `v^(gamma - 2)`, so the darkest pixels take Math.pow);
 * tests/node/variable.test.mjs checks it against Math.pow.
 */
const LEVELS = 4096, DARK = 1 / 64;
function gammaCurve(gamma) {
  if (gamma === 1) return null;
  const curve = new Float64Array(LEVELS + 2);
  for (let k = 0; k <= LEVELS; k++) curve[k] = Math.pow(k / LEVELS, gamma);
  curve[LEVELS + 1] = curve[LEVELS];
  return curve;
}

/** The sampler's address for `radii` (src/wasm/mod.rs `pt_create_raster`; `scheme` 0 classic, 1 dense), or an Error. */
export function create(wasm, radii, width, height, tries, seed, wrap, scheme, maximal, nonCrossing) {
  if (nonCrossing) throw new Error(VARIABLE_MESSAGES[VariableUnsupported]);
  // All user code (getters on `radii`, its data, its image) runs in `raster`, before wasm
  // memory is touched.
  const [cols, rows, radiiF32] = raster(radii);
  const n = radiiF32.length;
  let at = wasm.pt_buffer(n) >>> 0 || oom('a radius raster');
  try {
    view(Float32Array, at, n).set(radiiF32);
    const code = wasm.pt_check_raster(width, height, tries, cols, rows, at, n, wrap);
    // The grid's cell is the smallest radius's: say which radius, and what to raise.
    if (code === TOO_MANY_CELLS) fail('radii', 'has a smallest radius too small for this width and height: the grid of cells of smallest radius/sqrt(2) would exceed its cap (8388608 cells); raise the smallest radius (the least of radii.data, or radii.min) or use a smaller width and height');
    if (code) {
      // The largest radius is the one a torus's sides are measured by (read only for the message).
      let largest = 0;
      for (const r of radiiF32) largest = r > largest ? r : largest;
      throw new Error(VARIABLE_MESSAGES[code] ?? said(code, width, height, largest));
    }
    const buf = at;
    at = 0; // taken, whatever comes of it
    return wasm.pt_create_raster(width, height, tries, seed, scheme, 0, wrap, maximal, cols, rows, buf, n) || oom('a sampler of this width, height and smallest radius');
  } finally {
    if (at) wasm.pt_buffer_free(at, n);
  }
}
