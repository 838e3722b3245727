// The `polygon`, `mask` and `count` options (a domain of any shape: src/shape.rs; an exact
// count: src/count.rs), for
// "poisson-tree/variable" only, as js/radii.js is: the entry hands `shape` to js/load.js, so
// "poisson-tree" and "poisson-tree/slim" carry neither this parser nor the shape code in their
// .wasm. The caller's data is read into a JS array first (its getters may run any code), then
// copied into a buffer in wasm memory (`pt_words`) once no user code can run any more, laid over
// the new sampler (`pt_shape`, the core's checks and codes) and given back.
import { fail, number, show, size } from './check.js';
import { VARIABLE_MESSAGES } from '../pkg/variable-messages.js';
import { Count, Mask, MESSAGES, OutOfMemory, PolygonArea, PolygonHole, PolygonRing, PolygonVertex, Radius, TooManyCells } from '../pkg/messages.js';

/** GeoJSON's Polygon (rings), MultiPolygon (polygons), their geometry objects, or a Feature. */
function polygons(v) {
  if (v && !Array.isArray(v) && typeof v === 'object') {
    const g = v.type === 'Feature' ? v.geometry : v;
    if (g?.type === 'Polygon') return [g.coordinates];
    if (g?.type === 'MultiPolygon') return g.coordinates;
  }
  if (!Array.isArray(v)) fail('polygon', 'must be rings [[[x, y], ...], ...] (a GeoJSON Polygon), a list of such polygons (a MultiPolygon), or a GeoJSON geometry', v);
  // One ring given alone, [[x, y], ...]: a level of brackets short (GeoJSON's rings nest in a list).
  if (typeof v[0]?.[0] === 'number') fail('polygon', `is one ring [[x, y], ...] (its first element [${v[0].slice(0, 2).map(show).join(', ')}]) where rings are asked for: put it in a list, [[[x, y], ...]] (the outer ring, then any holes)`);
  // A Polygon's first ring's first vertex is [x, y]; a MultiPolygon's is one more level down.
  return Array.isArray(v[0]?.[0]?.[0]) ? v : [v];
}

/**
 * `polygon` as the core reads it, `[polygons, then each's rings, then each ring's n and x, y
 * pairs]`, and the rings in the core's order (for a bad vertex's message).
 */
function encode(v) {
  const out = [], all = [];
  const list = (a, name) => (Array.isArray(a) ? a : fail(name, 'must be an array', a));
  const ps = list(polygons(v), 'polygon');
  out.push(ps.length);
  ps.forEach((rings, p) => {
    list(rings, `polygon[${p}]`);
    out.push(rings.length);
    rings.forEach((ring, r) => {
      list(ring, `polygon[${p}][${r}]`);
      all.push(ring);
      out.push(ring.length);
      // Not a number: NaN, which the core refuses naming the ring and vertex.
      // By index, to the length written above (an iterator of its own could yield another count).
      for (let v = 0; v < ring.length; v++) for (const k of [0, 1]) out.push(typeof ring[v]?.[k] === 'number' ? ring[v][k] : NaN);
    });
  });
  return [0, 0, 0, Float64Array.from(out), all];
}

/** `mask` as bytes: `{ data, cols, rows, threshold = 1 }` or `{ image, threshold = 128 }`. */
function raster(v) {
  if (v === null || typeof v !== 'object') fail('mask', 'must be { data, cols, rows, threshold } (0..255 values) or { image, threshold } (an ImageData)', v);
  const o = Object.create(null);
  for (const k of Object.keys(v)) o[k] = v[k];
  const keys = 'image' in o ? ['image', 'threshold'] : ['data', 'cols', 'rows', 'threshold'];
  for (const k in o) if (!keys.includes(k)) fail('mask', `has no option "${k}"; give { data, cols, rows, threshold } or { image, threshold }`);
  const threshold = o.threshold === undefined ? ('image' in o ? 128 : 1) : number(o.threshold, 'mask.threshold');
  if (!(Number.isInteger(threshold) && threshold >= 1 && threshold <= 255)) fail('mask.threshold', 'must be a whole number from 1 to 255 (inside where a value reaches it)', threshold);
  if (!('image' in o)) {
    const cols = size(o.cols, 'mask.cols'), rows = size(o.rows, 'mask.rows'), d = o.data;
    if (!(ArrayBuffer.isView(d) || Array.isArray(d))) fail('mask.data', 'must be an array (or Uint8Array) of cols * rows values from 0 to 255', d);
    // Bytes as they are; anything else clamped to 0..255 (a loop: `Uint8Array.from` with a map
    // function calls it per byte; docs/performance.md, Shapes).
    if (d instanceof Uint8Array || d instanceof Uint8ClampedArray) return [cols, rows, threshold, new Uint8Array(d)];
    const bytes = new Uint8Array(d.length);
    for (let i = 0; i < d.length; i++) bytes[i] = d[i] > 0 ? Math.min(255, d[i]) : 0;
    return [cols, rows, threshold, bytes];
  }
  let img = o.image;
  // An <img>, <canvas> or ImageBitmap: drawn to read its pixels.
  if (img && !img.data && typeof OffscreenCanvas === 'function' && img.width > 0 && img.height > 0) {
    const c = new OffscreenCanvas(img.width, img.height).getContext('2d');
    c.drawImage(img, 0, 0);
    img = c.getImageData(0, 0, img.width, img.height);
  }
  if (!(img?.data instanceof Uint8ClampedArray || img?.data instanceof Uint8Array)) fail('mask.image', 'must be an ImageData (or { data: RGBA bytes, width, height }, or an image element)', img);
  const cols = size(img.width, 'mask.image.width'), rows = size(img.height, 'mask.image.height');
  if (img.data.length !== 4 * cols * rows) fail('mask.image', `must hold 4 * width * height RGBA bytes (got ${img.data.length} bytes for ${cols} x ${rows})`);
  // Inside where the pixel is opaque and dark: alpha x darkness (text drawn on a transparent
  // canvas, a black logo on white, a coloured one on transparent).
  const px = img.data, bytes = new Uint8Array(cols * rows);
  for (let i = 0, j = 0; i < bytes.length; i++, j += 4) bytes[i] = Math.round(px[j + 3] * (1 - (0.2126 * px[j] + 0.7152 * px[j + 1] + 0.0722 * px[j + 2]) / 255));
  return [cols, rows, threshold, bytes];
}

/**
 * The checked options' `polygon`, `mask` and `count` (js/check.js `options()`), read now:
 * `{ radius, refused(code), lay(wasm, ptr, seed, oom) }`, the radius the sampler is made with
 * (a count's own, without one given), the Error for a `pt_check` code about it, and what lays
 * the shape and the count over the new sampler.
 */
export function read(o, variable) {
  const { polygon, mask, count: n } = o;
  if (polygon !== undefined && mask !== undefined) fail('options', 'take polygon or mask, not both');
  const shape = polygon !== undefined ? encode(polygon) : mask !== undefined ? raster(mask) : null;
  let radius;
  if (n !== undefined) {
    if (!(Number.isInteger(n) && n >= 1 && n <= 4294967295)) fail('count', 'must be a whole number from 1 to 4294967295', n);
    if (variable) fail('options', 'take count or radii, not both: count picks one radius for its points');
    if (o.maximal || o.nonCrossing) fail('count', 'takes neither maximal nor nonCrossing: its set is a maximal fill, thinned to the count');
    // Without a radius, a start (src/count.rs picks the count's own), the one Rust's
    // build_exactly_within lays a shape out at, so that a seed gives the same points in both;
    // within a torus's 4 r.
    if (!o.radius) radius = Math.min(Math.sqrt((o.width * o.height) / n), o.wrap ? Math.min(o.width, o.height) / 4 : Infinity);
  }
  const spaced = !!o.radius;
  return {
    radius,
    // The start too small for the grid: the count does not fit.
    refused: (code) => (n !== undefined && !spaced && (code === Radius || code === TooManyCells) ? new Error(`${VARIABLE_MESSAGES[Count]} (got ${n})`) : null),
    lay(wasm, ptr, seed, oom) {
      if (shape) lay(wasm, ptr, shape, oom);
      if (n !== undefined) exactly(wasm, ptr, n, seed, spaced, oom);
    },
  };
}
/** Lay the shape `read` gave over the sampler at `ptr`, or throw why not (the sampler is then the caller's to free). */
function lay(wasm, ptr, [cols, rows, threshold, data, rings], oom) {
  const words = Math.ceil(data.byteLength / 8);
  const buf = wasm.pt_words(words) || oom('the shape');
  try {
    new Uint8Array(wasm.memory.buffer, buf, data.byteLength).set(new Uint8Array(data.buffer, data.byteOffset, data.byteLength));
    const kind = data instanceof Float64Array ? 0 : 1;
    const code = wasm.pt_shape(ptr, kind, buf, words, data.length, cols, rows, threshold);
    if (!code) return;
    if (code === OutOfMemory) oom('the shape');
    const ring = wasm.pt_last_detail(0), vertex = wasm.pt_last_detail(1);
    const where = code === PolygonVertex ? ` (ring ${ring}, vertex ${vertex}: ${show(rings[ring][vertex])})` : [PolygonRing, PolygonArea, PolygonHole].includes(code) ? ` (ring ${ring})` : code === Mask ? ` (got ${data.length} values for ${show(cols)} x ${show(rows)})` : '';
    throw new Error((VARIABLE_MESSAGES[code] ?? MESSAGES[code - 1]) + where);
  } finally {
    wasm.pt_words_free(buf, words);
  }
}

/** Make the new sampler at `ptr` one of exactly `n` points (`pt_exactly`; `spaced`: at its radius), or throw why not. */
function exactly(wasm, ptr, n, seed, spaced, oom) {
  const code = wasm.pt_exactly(ptr, n, seed, spaced ? 1 : 0);
  if (code === OutOfMemory) oom(`a count of ${n}`);
  if (code) throw new Error(`${VARIABLE_MESSAGES[code]} (got ${n})`);
}
