// Attribute parsing shared by the elements. With `css` (a custom property's name), a missing
// attribute is read from that property of the element's computed style (theme.js). Attributes are data: a bad value falls back to the
// default with one console warning (once per element, attribute and value, however often the
// attributes are read again), never a broken page. Parsing cost is bounded: a value longer than
// MAX_LENGTH characters, or a palette of more than MAX_COLOURS, is refused before it is parsed.

/** The longest attribute value read, in characters. */
export const MAX_LENGTH = 4096;
/** The most colours a palette may have. */
export const MAX_COLOURS = 256;

/**
 * A number in [min, max] (integer if asked), or the fallback; `shown` is what the warning calls
 * the fallback where the value is not what it means (`speed`'s 0 is "auto").
 */
export function number(el, name, fallback, min, max, integer = false, css, shown = fallback) {
  let raw;
  [raw, name] = read(el, name, shown, css);
  if (raw === null || raw.trim() === '') return fallback;
  const v = Number(raw);
  if (Number.isFinite(v) && v >= min && v <= max && (!integer || Number.isInteger(v))) return v;
  warn(el, name, raw, `${integer ? 'an integer' : 'a number'} from ${min} to ${max}`, shown);
  return fallback;
}

/** A CSS colour, or the fallback. */
export function colour(el, name, fallback, css) {
  let raw;
  [raw, name] = read(el, name, fallback, css);
  if (raw === null || raw.trim() === '') return fallback;
  if (raw.trim() === 'transparent' || CSS.supports('color', raw.trim())) return raw.trim();
  warn(el, name, raw, 'a CSS colour', fallback);
  return fallback;
}

/** A list of CSS colours separated by spaces or commas outside parentheses, or the fallback. */
export function palette(el, name, fallback, css) {
  let raw;
  [raw, name] = read(el, name, fallback.join(' '), css);
  if (raw === null || raw.trim() === '') return fallback;
  const parts = raw.match(/[^\s,()]+(\([^)]*\))?/g) ?? [];
  if (parts.length > 0 && parts.length <= MAX_COLOURS && parts.every((c) => CSS.supports('color', c))) return parts;
  warn(el, name, raw, `up to ${MAX_COLOURS} CSS colours separated by spaces`, fallback.join(' '));
  return fallback;
}

/** One of `choices`, or the first. */
export function choice(el, name, choices) {
  const [raw] = read(el, name, choices[0]);
  if (raw === null || choices.includes(raw)) return raw ?? choices[0];
  warn(el, name, raw, choices.map((c) => `"${c}"`).join(' or '), choices[0]);
  return choices[0];
}

/**
 * [the attribute (or, missing, the `css` property; null if neither), the name it came from],
 * the value null (with a warning) when it is too long to parse.
 */
function read(el, name, fallback, css) {
  let raw = el.getAttribute(name);
  if (raw === null && css) {
    raw = getComputedStyle(el).getPropertyValue(css).trim() || null;
    name = css;
  }
  if (raw === null || raw.length <= MAX_LENGTH) return [raw, name];
  warn(el, name, raw, `at most ${MAX_LENGTH} characters`, fallback);
  return [null, name];
}

/** What each element was already warned about: `name=value` keys. */
const warned = new WeakMap();

function warn(el, name, raw, expected, fallback) {
  let seen = warned.get(el);
  // Bounded: a page cycling through endless bad values keeps at most 64 short keys an element.
  if (!seen || seen.size >= 64) warned.set(el, (seen = new Set()));
  const key = `${name}=${raw.length > 200 ? `${raw.slice(0, 200)}…${raw.length}` : raw}`;
  if (seen.has(key)) return;
  seen.add(key);
  const shown = raw.length > 80 ? `${raw.slice(0, 60)}… (${raw.length} characters)` : raw;
  console.warn(`<${el.localName}>: ignoring ${name}="${shown}" (expected ${expected}); using ${fallback}`);
}
