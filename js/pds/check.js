// The drop-ins' arguments (poisson-tree/pds, poisson-tree/f2d), read and checked once. What the
// peers accept, these accept with the same meaning (`tries` 0, NaN or none and `maxDistance: 0`
// mean the default, a `bias` past [0, 1] is clamped, `tries` under 1 is 1 and in f2d under 3 is
// 3, past MOST_TRIES it is MOST_TRIES, and a shape's extents or `tries` may be numeric strings,
// as the peers' arithmetic takes them: read from a query string or a CLI); what the peers
// silently mishandle throws an Error naming the option, with the value: NaN or a negative in a
// shape, a distance that is not a number > 0, maxDistance below minDistance, an option name
// neither peer has (with "did you mean"), an rng that is not a function or returns numbers
// outside [0, 1), a distanceFunction that returns NaN, an infinity or no number, or throws.
import { fail, nearestName, show } from '../check.js';

/** The most dimensions a shape may have: the neighbourhood of a cell grows as 7^d past five. */
export const MOST_DIMENSIONS = 5;
/** The most candidates a point may get (the wasm core's cap too): a step stays a short call. */
export const MOST_TRIES = 10000;

/** The options' own enumerable properties as data; a name not in `known` throws. */
function read(who, options, known, elsewhere) {
  if (options === null || typeof options !== 'object') fail(`${who}: options`, 'must be an object like { shape: [width, height], minDistance: 4 }', options);
  const o = Object.create(null);
  try {
    for (const k of Object.keys(options)) o[k] = options[k];
  } catch (e) {
    fail(`${who}: options`, `unreadable: reading its properties threw (${e?.message}); pass a plain object`);
  }
  for (const k in o) {
    if (known.includes(k)) continue;
    if (Object.hasOwn(elsewhere, k)) fail(`${who}: options`, `has no option ${show(k)}: ${elsewhere[k]}`);
    const near = nearestName(k, known);
    fail(`${who}: options`, `has no option ${show(k)}${near ? `: did you mean "${near}"? The` : '; the'} options are ${known.join(', ')}`);
  }
  return o;
}

/** A finite number > 0 (a distance, an extent). */
const positive = (who, name, v) => (typeof v === 'number' && v > 0 && v < Infinity ? v : fail(`${who}: ${name}`, 'must be a finite number > 0', v));

/** A string that is a finite number, as that number (the peers' arithmetic reads "100" as 100); anything else as it is. */
const numeric = (v) => (typeof v === 'string' && v.trim() !== '' && Number.isFinite(Number(v)) ? Number(v) : v);

function shape(who, v, dimensions) {
  if (!Array.isArray(v) && !ArrayBuffer.isView(v)) fail(`${who}: shape`, 'must be an array of extents, like [width, height]', v);
  const [least, most] = dimensions;
  if (v.length < least || v.length > most) {
    fail(`${who}: shape`, least === most ? `must have ${least} extents, [width, height] (got ${v.length})` : `must have ${least} to ${most} extents, one a dimension (got ${v.length})`);
  }
  return Array.from(v, (x, i) => positive(who, `shape[${i}]`, numeric(x)));
}

/** `minDistance`, or `radius` (fast-2d-poisson-disk-sampling's name for it): one, or both equal. */
function distance(who, o) {
  const { minDistance: m, radius: r } = o;
  if (m === undefined && r === undefined) fail(`${who}: minDistance`, 'is missing: give the smallest distance between points, { shape: [100, 100], minDistance: 4 }');
  if (m !== undefined && r !== undefined && m !== r) fail(`${who}: options`, `give minDistance or radius (the same thing), not both (got ${show(m)} and ${show(r)})`);
  return m !== undefined ? positive(who, 'minDistance', m) : positive(who, 'radius', r);
}

/**
 * `tries` as the peers read it, `Math.max(least, Math.ceil(tries || 30))`: none, 0 or NaN is 30,
 * fewer than `least` is `least`; past MOST_TRIES it is MOST_TRIES (a step stays a short call; the
 * tries past it would place nothing the sample could tell). Infinity, which hangs the peers, and
 * what is not a number throw.
 */
function tries(who, v, least) {
  const t = numeric(v) || 30;
  if (!(typeof t === 'number' && t < Infinity)) fail(`${who}: tries`, `must be a finite number (0 or none for 30; at most ${MOST_TRIES} are used)`, v);
  return Math.min(MOST_TRIES, Math.max(least, Math.ceil(t)));
}

/**
 * The random generator: `Math.random` unless given; each draw is checked, since a draw of 1 or
 * more would place a point outside the shape and NaN everywhere. Returns `() => u`, u in [0, 1).
 */
export function generator(who, rng) {
  if (rng === undefined || rng === null) return Math.random;
  if (typeof rng !== 'function') fail(`${who}: rng, the second argument,`, 'must be a function returning numbers from 0 to 1 (1 excluded), as Math.random does; for a repeatable set pass a seeded generator', rng);
  return () => {
    const u = rng();
    return typeof u === 'number' && u >= 0 && u < 1 ? u : fail(`${who}: rng`, 'must return numbers from 0 to 1 (1 excluded), as Math.random does', u);
  };
}

const PDS_OPTIONS = ['shape', 'minDistance', 'maxDistance', 'tries', 'distanceFunction', 'bias', 'radius'];
const PDS_ELSEWHERE = { width: 'give shape: [width, height]', height: 'give shape: [width, height]', seed: 'pass a seeded generator as the second argument, new PoissonDiskSampling(options, rng)' };

/**
 * poisson-disk-sampling 2.3.1's options, checked: `{ shape, d, minDistance, maxDistance, tries,
 * distanceFunction, bias }` (`distanceFunction` null in fixed-density mode).
 */
export function pdsOptions(options) {
  const who = 'PoissonDiskSampling';
  const o = read(who, options, PDS_OPTIONS, PDS_ELSEWHERE);
  if (o.shape === undefined) fail(`${who}: shape`, 'is missing: give the extent of each dimension, { shape: [width, height], minDistance: 4 }');
  const s = shape(who, o.shape, [1, MOST_DIMENSIONS]);
  const minDistance = distance(who, o);
  let maxDistance = o.maxDistance;
  if (maxDistance === undefined || maxDistance === null || maxDistance === 0) maxDistance = 2 * minDistance;
  else if (positive(who, 'maxDistance', maxDistance) < minDistance) fail(`${who}: maxDistance`, `must be at least minDistance (${minDistance}): it is the outer radius of the shell candidates are drawn in`, maxDistance);
  const f = o.distanceFunction ?? null;
  if (f !== null && typeof f !== 'function') fail(`${who}: distanceFunction`, 'must be a function (point) => a number from 0 to 1, or left out', f);
  let bias = o.bias ?? 0;
  if (typeof bias !== 'number' || Number.isNaN(bias)) fail(`${who}: bias`, 'must be a number from 0 to 1', bias);
  bias = Math.min(1, Math.max(0, bias));
  return { who, shape: s, d: s.length, minDistance, maxDistance, tries: tries(who, o.tries, 1), distanceFunction: f, bias };
}

// maxDistance is taken and has no effect, as the peer takes it: its README offers minDistance
// for options shared with poisson-disk-sampling, whose maxDistance they hold too.
const F2D_OPTIONS = ['shape', 'radius', 'minDistance', 'maxDistance', 'tries'];
const F2D_ELSEWHERE = {
  distanceFunction: 'fast-2d-poisson-disk-sampling has one radius; for a distance that varies use poisson-tree/pds',
  bias: 'fast-2d-poisson-disk-sampling has one radius; for a distance that varies use poisson-tree/pds',
  ...PDS_ELSEWHERE,
};

/** fast-2d-poisson-disk-sampling 1.0.3's options, checked: `{ shape, radius, tries }`. */
export function f2dOptions(options) {
  const who = 'FastPoissonDiskSampling';
  const o = read(who, options, F2D_OPTIONS, F2D_ELSEWHERE);
  if (o.shape === undefined) fail(`${who}: shape`, 'is missing: give { shape: [width, height], radius: 4 }');
  const s = shape(who, o.shape, [2, 2]), radius = distance(who, o), m = o.maxDistance;
  if (!(m === undefined || m === null || m === 0) && positive(who, 'maxDistance', m) < radius) fail(`${who}: maxDistance`, `must be at least the radius (${radius}), or left out: it has no effect here, candidates are at the radius`, m);
  return { who, shape: s, radius, tries: tries(who, o.tries, 3) };
}

/** A point given to addPoint: its coordinates, or null (wrong dimension, outside [0, shape)). */
export function given(who, point, s) {
  if (!Array.isArray(point) && !ArrayBuffer.isView(point)) fail(`${who}: addPoint`, `takes a point, an array of ${s.length} coordinates`, point);
  if (point.length !== s.length) return null;
  const c = new Array(s.length);
  for (let i = 0; i < s.length; i++) {
    const v = point[i];
    if (typeof v !== 'number') fail(`${who}: addPoint`, `takes numbers: point[${i}] is not one`, v);
    // NaN fails both tests: outside, as the peers have it.
    if (!(v >= 0 && v < s[i])) return null;
    c[i] = v;
  }
  return c;
}

/** `u · extent`, kept below the extent (a draw just under 1 can round the product up to it). */
export const inside = (u, extent) => Math.min(u * extent, extent * (1 - Number.EPSILON));

/**
 * The ε that candidates sit past the inner radius: a few units in the last place of the largest
 * coordinate and distance, so that rounding never puts a child within the distance of its own
 * parent, and small enough that every nearest neighbour is at the distance within 5e-14 (the
 * peers' suites demand it) on shapes up to a few hundred across.
 */
export const epsilon = (s, reach) => (Math.max(...s) + reach) * 2 ** -51;
