// The argument checks, once, for every entry, and their messages: each says what was wrong,
// with the value received, and what to give. A string, BigInt, null or object where a number
// belongs throws an Error naming the argument (never a coercion, never a wasm trap). The core
// checks what only it can (ranges, the cell cap); js/sampler.js throws its codes' messages.

export const U32_MAX = 4294967295;

/**
 * A value as a message shows it: `"5"` (cut at 40 characters), `5n`, `NaN`, `[5, 5]` (an array's
 * first four items, one level deep), `[object Float64Array]`, `a function`.
 */
export const show = (v, deep) => {
  try {
    return typeof v === 'string' ? JSON.stringify(v.slice(0, 40)) : typeof v === 'bigint' ? `${v}n` : typeof v === 'function' ? 'a function'
      : Array.isArray(v) ? `[${deep ? '...' : v.slice(0, 4).map((e) => show(e, 1)).join(', ') + (v.length > 4 ? ', ...' : '')}]`
      : typeof v === 'object' && v ? Object.prototype.toString.call(v) : String(v);
  } catch {
    return 'an object'; // a Proxy whose trap threw
  }
};
/** `fail(name, rule)`, or with the value received: `fail('radius', 'must be a number', '5')`. */
export const fail = (name, rule, ...got) => { throw new Error(`${name} ${rule}${got.length ? ` (got ${show(got[0])})` : ''}`); };
export const number = (v, name) => (typeof v === 'number' ? v : fail(name, 'must be a number', v));
/** A count: a whole number >= 0; Infinity and anything past 2^32-1 mean "no limit". */
export const count = (v, name) => {
  const n = number(v, name);
  if (!(n >= 0) || (Number.isFinite(n) && !Number.isInteger(n))) fail(name, 'must be a whole number >= 0 (or Infinity)', n);
  return n > U32_MAX ? U32_MAX : n;
};
/** A size (a raster's columns or rows): a whole number >= 1, not a count's Infinity. */
export const size = (v, name) => {
  const n = number(v, name);
  return Number.isInteger(n) && n >= 1 ? n : fail(name, 'must be a whole number >= 1', n);
};
export const group = (v) => {
  if (v === undefined) return 0;
  if (typeof v === 'number' && Number.isInteger(v) && v >= 0 && v <= U32_MAX) return v;
  return fail('group', 'must be a whole number from 0 to 4294967295', v);
};
export const bool = (v, name) => (typeof v === 'boolean' ? v : fail(name, 'must be true or false', v));
const SEED_RULE = 'must be a whole number from 0 to 2^53, or a BigInt from 0 to 2^64-1';
const seed = (v) => {
  if (v === undefined || v === null) return undefined;
  if (typeof v === 'bigint') return v >= 0n && v < 2n ** 64n ? v : fail('seed', SEED_RULE, v);
  if (typeof v === 'number' && Number.isInteger(v) && v >= 0 && v <= 2 ** 53) return BigInt(v);
  return fail('seed', SEED_RULE, v);
};

const OPTIONS = ['width', 'height', 'depth', 'radius', 'radii', 'tries', 'seed', 'scheme', 'nonCrossing', 'wrap', 'maximal', 'polygon', 'mask', 'count'];
/** Where a newcomer from the peers reads the mapping: a section of both READMEs. */
const PEERS_DOC = 'coming from poisson-disk-sampling? see "Coming from poisson-disk-sampling" in the README';
/** poisson-disk-sampling's option names (fast-2d-poisson-disk-sampling's `shape` too), and what they are here. */
const PEERS = { shape: 'width and height', minDistance: 'radius', maxDistance: 'left out (candidates fall within 2 x radius), or radii for a distance that varies', distanceFunction: 'radii', bias: 'radii' };
/** Levenshtein distance, case folded, one row at a time. */
const distance = (a, b) => {
  a = a.toLowerCase();
  b = b.toLowerCase();
  let row = [...Array(b.length + 1).keys()];
  for (let i = 1; i <= a.length; i++) {
    const next = [i];
    for (let j = 1; j <= b.length; j++) next[j] = Math.min(row[j] + 1, next[j - 1] + 1, row[j - 1] + (a[i - 1] !== b[j - 1]));
    row = next;
  }
  return row[b.length];
};
/**
 * The known name nearest to `name`, if near enough to be a slip: one edit in a name of three
 * letters or fewer, else two or a third of its letters (`raduis`, `trys`, `nonCrosing`).
 */
export const nearestName = (name, names) => {
  let best, least = (name.length < 4 ? 1 : Math.max(2, name.length / 3)) + 1;
  // (A name of thousands of letters is nobody's slip: no quadratic work for it.)
  if (name.length < 40) for (const n of names) {
    const d = distance(name, n);
    if (d < least) [best, least] = [n, d];
  }
  return best;
};
/** An option `name` does not know: a peer's name, a slip of one of `names`, or neither. */
const unknown = (k, names, name) => {
  const what = `has no option ${show(k)}`;
  if (Object.hasOwn(PEERS, k)) fail(name, `${what}: poisson-disk-sampling's ${k} is ${PEERS[k]} here; ${PEERS_DOC}`);
  const near = nearestName(k, names);
  fail(name, `${what}${near ? `: did you mean "${near}"? The` : '; the'} options are ${names.join(', ')}`);
};
/**
 * The options as data: a null-prototype copy of the object's own enumerable properties, so an
 * inherited `tries` (a polluted Object.prototype) is not the caller's word, a getter runs once,
 * and a misspelt name (`radious`) throws instead of falling back to a default. `names`: the
 * options known (the sampler's by default); `name`: what a message calls the object.
 */
export const read = (options, names = OPTIONS, name = 'options') => {
  const o = Object.create(null);
  try {
    for (const k of Object.keys(options)) o[k] = options[k];
  } catch (e) {
    fail(name, `unreadable: reading its properties threw (${e?.message}); pass a plain object`);
  }
  for (const k in o) if (!names.includes(k)) unknown(k, names, name);
  return o;
};

/**
 * poisson-disk-sampling's `new PoissonDiskSampling(options, rng)`: here a second argument would
 * be silently ignored, a set the caller thinks is theirs coming from another generator.
 */
export const one = (name, args) => {
  if (args.length > 1 && args[1] !== undefined) fail(name, `takes one argument, the options (got a second: ${show(args[1])}); for a repeatable set give { seed: 42 } in them, not a random generator; ${PEERS_DOC}`);
};

/**
 * `new Sampler(options)`'s options, checked, defaults filled: `{ width, height, depth, radius, radii,
 * tries, seed, dense, nonCrossing, wrap, maximal, polygon, mask, count }` (the last three as
 * given, for js/shape.js; `radius` 0 with a count and no radius) (`radii` undefined with one radius, `radius`
 * 0 with `radii`; `seed` a BigInt or undefined). Ranges are the core's to check.
 */
export function options(options) {
  if (options === null || typeof options !== 'object') fail('options', 'must be an object like { width, height, radius }', options);
  const o = read(options);
  for (const k of ['width', 'height']) if (o[k] === undefined) fail(k, 'is missing: give { width, height, radius }');
  const width = number(o.width, 'width');
  const height = number(o.height, 'height');
  const depth = o.depth === undefined ? undefined : number(o.depth, 'depth');
  const variable = o.radii !== undefined;
  if (variable && o.radius !== undefined) fail('options', 'take radius or radii, not both: radii sets the radius everywhere');
  if (!variable && o.radius === undefined && o.count === undefined) fail('radius', 'is missing: give the smallest distance between points, { width, height, radius: 10 } (or count: 500 for exactly that many)');
  const radius = variable || o.radius === undefined ? 0 : number(o.radius, 'radius');
  let tries = o.tries;
  if (tries === undefined) tries = 30;
  else if (!(typeof tries === 'number' && Number.isInteger(tries) && tries >= 1 && tries <= 10000)) fail('tries', 'must be an integer from 1 to 10000', tries);
  const s = seed(o.seed);
  let scheme = o.scheme;
  if (scheme === undefined) scheme = 'classic';
  if (scheme !== 'classic' && scheme !== 'dense') fail('scheme', 'must be "classic" or "dense"', scheme);
  let nonCrossing = o.nonCrossing;
  nonCrossing = nonCrossing === undefined ? false : bool(nonCrossing, 'nonCrossing');
  const wrap = o.wrap === undefined ? false : bool(o.wrap, 'wrap');
  const maximal = o.maximal === undefined ? false : bool(o.maximal, 'maximal');
  return { width, height, depth, radius, radii: o.radii, tries, seed: s, dense: scheme === 'dense', nonCrossing, wrap, maximal, polygon: o.polygon, mask: o.mask, count: o.count };
}
