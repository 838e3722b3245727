// The argument checks, once, for every entry: a string, BigInt, null or object where a number
// belongs throws an Error naming the argument (never a coercion, never a wasm trap). The core
// checks what only it can (ranges, the cell cap); js/sampler.js throws its codes' messages.

export const U32_MAX = 4294967295;
export const fail = (name, rule) => { throw new Error(`${name} ${rule}`); };
export const number = (v, name) => (typeof v === 'number' ? v : fail(name, 'must be a number'));
/** A count: a whole number >= 0; Infinity and anything past 2^32-1 mean "no limit". */
export const count = (v, name) => {
  const n = number(v, name);
  if (!(n >= 0) || (Number.isFinite(n) && !Number.isInteger(n))) fail(name, 'must be a whole number >= 0 (or Infinity)');
  return n > U32_MAX ? U32_MAX : n;
};
export const group = (v) => {
  if (v === undefined) return 0;
  if (typeof v === 'number' && Number.isInteger(v) && v >= 0 && v <= U32_MAX) return v;
  return fail('group', 'must be a whole number from 0 to 4294967295');
};
export const bool = (v, name) => (typeof v === 'boolean' ? v : fail(name, 'must be true or false'));
const SEED_RULE = 'must be a whole number from 0 to 2^53, or a BigInt from 0 to 2^64-1';
const seed = (v) => {
  if (v === undefined || v === null) return undefined;
  if (typeof v === 'bigint') return v >= 0n && v < 2n ** 64n ? v : fail('seed', SEED_RULE);
  if (typeof v === 'number' && Number.isInteger(v) && v >= 0 && v <= 2 ** 53) return BigInt(v);
  return fail('seed', SEED_RULE);
};
const OPTIONS = ['width', 'height', 'radius', 'radii', 'tries', 'seed', 'scheme', 'nonCrossing', 'wrap', 'maximal'];
/**
 * The options as data: a null-prototype copy of the object's own enumerable properties, so an
 * inherited `tries` (a polluted Object.prototype) is not the caller's word, a getter runs once,
 * and a misspelt name (`radious`) throws instead of falling back to a default.
 */
const read = (options) => {
  const o = Object.create(null);
  try {
    for (const k of Object.keys(options)) o[k] = options[k];
  } catch {
    fail('options', 'unreadable');
  }
  for (const k in o) if (!OPTIONS.includes(k)) fail('options', `has no option "${k}"; the options are ${OPTIONS.join(', ')}`);
  return o;
};

/**
 * `new Sampler(options)`'s options, checked, defaults filled: `{ width, height, radius, radii,
 * tries, seed, dense, nonCrossing, wrap, maximal }` (`radii` undefined with one radius, `radius`
 * 0 with `radii`; `seed` a BigInt or undefined). Ranges are the core's to check.
 */
export function options(options) {
  if (options === null || typeof options !== 'object') fail('options', 'must be an object like { width, height, radius }');
  const o = read(options);
  const width = number(o.width, 'width');
  const height = number(o.height, 'height');
  const variable = o.radii !== undefined;
  if (variable && o.radius !== undefined) fail('options', 'take radius or radii, not both: radii sets the radius everywhere');
  const radius = variable ? 0 : number(o.radius, 'radius');
  let tries = o.tries;
  if (tries === undefined) tries = 30;
  else if (!(typeof tries === 'number' && Number.isInteger(tries) && tries >= 1 && tries <= 10000)) fail('tries', 'must be an integer from 1 to 10000');
  const s = seed(o.seed);
  let scheme = o.scheme;
  if (scheme === undefined) scheme = 'classic';
  if (scheme !== 'classic' && scheme !== 'dense') fail('scheme', 'must be "classic" or "dense"');
  let nonCrossing = o.nonCrossing;
  nonCrossing = nonCrossing === undefined ? false : bool(nonCrossing, 'nonCrossing');
  const wrap = o.wrap === undefined ? false : bool(o.wrap, 'wrap');
  const maximal = o.maximal === undefined ? false : bool(o.maximal, 'maximal');
  return { width, height, radius, radii: o.radii, tries, seed: s, dense: scheme === 'dense', nonCrossing, wrap, maximal };
}
