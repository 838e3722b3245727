// The `radii` option (a radius that varies over the domain), for "poisson-tree/variable" only:
// the entry hands `create` to js/load.js (which js/sampler.js asks), so "poisson-tree" and "poisson-tree/slim" carry
// neither this parser nor the variable sampler's wasm. The radii are written straight into a
// buffer in wasm memory (`pt_buffer`), checked there (`pt_check_raster`, the core's codes) and
// taken by `pt_create_raster`, which owns the buffer from then on; on any error before that, the
// buffer is given back (`pt_buffer_free`).
import { count, fail, number, show } from './check.js';
import { oom, said, TOO_MANY_CELLS, view } from './sampler.js';

/**
 * The `radii` option, written as f32 radii into `out(n)` (a view of wasm memory it returns):
 * `{ data, cols, rows }`, radii row-major, or `{ image, min, max, gamma = 1 }`, an ImageData
 * (or `{ data, width, height }` of RGBA bytes) whose dark pixels get `min` and light ones `max`:
 * `r = min + (max - min) * luminance^gamma`, transparent pixels counting as white. Returns
 * `[cols, rows]`.
 */
const RADII_KEYS = [['data', 'cols', 'rows'], ['image', 'min', 'max', 'gamma']];
function raster(v, out) {
  if (v === null || typeof v !== 'object' || ArrayBuffer.isView(v)) fail('radii', 'must be { data, cols, rows } (radii) or { image, min, max, gamma } (an ImageData)', v);
  const o = Object.create(null);
  for (const k of Object.keys(v)) o[k] = v[k];
  const keys = 'image' in o ? RADII_KEYS[1] : RADII_KEYS[0];
  for (const k in o) if (!keys.includes(k)) fail('radii', `has no option "${k}"; give { ${RADII_KEYS[0].join(', ')} } or { ${RADII_KEYS[1].join(', ')} }`);
  if (!('image' in o)) {
    const cols = count(o.cols, 'radii.cols'), rows = count(o.rows, 'radii.rows'), d = o.data;
    if (!(d instanceof Float32Array || d instanceof Float64Array || Array.isArray(d)) || d.length !== cols * rows || !cols) fail('radii.data', `must be a Float32Array (or Float64Array, or array) of cols * rows radii, cols and rows >= 1 (here ${cols} x ${rows})`, d);
    const buf = out(d.length);
    for (let i = 0; i < d.length; i++) buf[i] = typeof d[i] === 'number' ? d[i] : NaN;
    return [cols, rows];
  }
  const img = o.image;
  if (img === null || typeof img !== 'object' || !(img.data instanceof Uint8ClampedArray || img.data instanceof Uint8Array)) fail('radii.image', 'must be an ImageData (or { data: Uint8ClampedArray of RGBA, width, height })', img);
  const cols = count(img.width, 'radii.image.width'), rows = count(img.height, 'radii.image.height');
  if (!cols || !rows || img.data.length !== 4 * cols * rows) fail('radii.image', `must hold 4 * width * height RGBA bytes, width and height >= 1 (got ${img.data.length} bytes for ${cols} x ${rows})`);
  const min = number(o.min, 'radii.min'), max = number(o.max, 'radii.max');
  if (!(min > 0 && max >= min && Number.isFinite(max))) fail('radii', `needs min and max with 0 < min <= max, finite (got min ${show(min)}, max ${show(max)})`);
  const gamma = o.gamma === undefined ? 1 : number(o.gamma, 'radii.gamma');
  if (!(gamma > 0 && Number.isFinite(gamma))) fail('radii.gamma', 'must be a finite number > 0', gamma);
  const buf = out(cols * rows), px = img.data;
  for (let i = 0, j = 0; i < buf.length; i++, j += 4) {
    const a = px[j + 3] / 255, lum = (0.2126 * px[j] + 0.7152 * px[j + 1] + 0.0722 * px[j + 2]) / 255;
    buf[i] = min + (max - min) * Math.pow(lum * a + 1 - a, gamma);
  }
  return [cols, rows];
}

/** The sampler's address for `radii` (src/wasm.rs `pt_create_raster`; `scheme` 0 classic, 1 dense), or an Error. */
export function create(wasm, radii, width, height, tries, seed, wrap, scheme) {
  let at = 0, n = 0;
  try {
    const [cols, rows] = raster(radii, (len) => {
      n = len;
      at = wasm.pt_buffer(n) >>> 0 || oom('a radius raster');
      return view(Float32Array, at, n);
    });
    const code = wasm.pt_check_raster(width, height, tries, cols, rows, at, n, wrap);
    // The grid's cell is the smallest radius's: say which radius, and what to raise.
    if (code === TOO_MANY_CELLS) fail('radii', 'has a smallest radius too small for this width and height: the grid of cells of smallest radius/sqrt(2) would exceed its cap (8388608 cells); raise the smallest radius (radii.min) or use a smaller width and height');
    if (code) throw new Error(said(code, width, height));
    const buf = at;
    at = 0; // taken, whatever comes of it
    return wasm.pt_create_raster(width, height, tries, seed, cols, rows, buf, n, wrap, scheme) || oom('a sampler of this width, height and smallest radius');
  } finally {
    if (at) wasm.pt_buffer_free(at, n);
  }
}
