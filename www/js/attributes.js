// Attribute parsing shared by the elements. Attributes are data: a bad value falls back to the
// default with one console warning, never a broken page.

/** A number in [min, max] (integer if asked), or the fallback. */
export function number(el, name, fallback, min, max, integer = false) {
  const raw = el.getAttribute(name);
  if (raw === null || raw.trim() === '') return fallback;
  const v = Number(raw);
  if (Number.isFinite(v) && v >= min && v <= max && (!integer || Number.isInteger(v))) return v;
  warn(el, name, raw, `${integer ? 'an integer' : 'a number'} from ${min} to ${max}`, fallback);
  return fallback;
}

/** A CSS colour, or the fallback. */
export function colour(el, name, fallback) {
  const raw = el.getAttribute(name);
  if (raw === null || raw.trim() === '') return fallback;
  if (raw.trim() === 'transparent' || CSS.supports('color', raw.trim())) return raw.trim();
  warn(el, name, raw, 'a CSS colour', fallback);
  return fallback;
}

/** A list of CSS colours separated by spaces or commas outside parentheses, or the fallback. */
export function palette(el, name, fallback) {
  const raw = el.getAttribute(name);
  if (raw === null || raw.trim() === '') return fallback;
  const parts = raw.match(/[^\s,()]+(\([^)]*\))?/g) ?? [];
  if (parts.length > 0 && parts.every((c) => CSS.supports('color', c))) return parts;
  warn(el, name, raw, 'CSS colours separated by spaces', fallback.join(' '));
  return fallback;
}

/** One of `choices`, or the first. */
export function choice(el, name, choices) {
  const raw = el.getAttribute(name);
  if (raw === null || choices.includes(raw)) return raw ?? choices[0];
  warn(el, name, raw, choices.map((c) => `"${c}"`).join(' or '), choices[0]);
  return choices[0];
}

function warn(el, name, raw, expected, fallback) {
  console.warn(`<${el.localName}>: ignoring ${name}="${raw}" (expected ${expected}); using ${fallback}`);
}
