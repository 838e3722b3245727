// What lets the element modules load anywhere. On a server (node, as Next.js, Astro and
// SvelteKit import modules to render a page) there is no HTMLElement and no customElements:
// the classes then extend an empty stand-in, and define() registers nothing, so importing never
// throws. In a browser they are the real thing.

/** HTMLElement, or an empty class where there is none. */
export const Base = globalThis.HTMLElement ?? class {};

/** Register `cls` as `<name>` where custom elements exist, once; later calls do nothing. */
export function define(name, cls) {
  if (globalThis.customElements && !customElements.get(name)) customElements.define(name, cls);
}

let sheet = null;

/** Every element's shadow styles, one theme: the host a block with `hidden` honoured
 * (`:host { display: block }` alone would outrank the browser's `[hidden]` rule), controls
 * styled for the dark page with touch targets of at least 44 px, and visible focus. The --pt-* properties
 * transition, discretely, only so that a change to one fires `transitionend` (poisson-tree.js). */
const STYLES = `
:host { display: block; transition: --pt-background 1ms allow-discrete, --pt-palette 1ms allow-discrete, --pt-line-width 1ms allow-discrete }
:host([hidden]) { display: none }
button { min-height: 44px; min-width: 44px; padding: 0 1rem; font: 14px system-ui, sans-serif; color: #e6edf3;
  background: #21262d; border: 1px solid #3d444d; border-radius: 6px; cursor: pointer }
button:hover { background: #30363d } button[aria-pressed=true] { background: #1f3a5f; border-color: #58a6ff }
label { display: inline-flex; align-items: center; gap: 0.4rem; min-height: 44px; color: #e6edf3 }
input[type=range] { accent-color: #48dbfb; min-height: 44px; margin: 0 }
button:focus-visible, input:focus-visible, canvas:focus-visible { outline: 2px solid #58a6ff; outline-offset: 2px }`;

/**
 * Adopt STYLES into `root`: a constructed stylesheet, shared by every element. CSSOM, so a
 * strict `style-src` allows it, and, unlike an inline style on the element, page CSS still
 * overrides it.
 */
export function hostStyles(root) {
  if (!sheet) {
    sheet = new CSSStyleSheet();
    sheet.replaceSync(STYLES);
  }
  root.adoptedStyleSheets = [sheet];
}

/** Browsers refuse canvases past about 32767 px a side or 268 M px (Chromium), and each backing
 * pixel costs 4 bytes: the backing store stays within these, sharpness giving way first. */
export const MAX_SIDE = 16384;
export const MAX_AREA = 2 ** 25;

const capped = new WeakSet();

/**
 * The backing-store scale for a `w`×`h` CSS-px canvas: devicePixelRatio (at most 3), lowered so
 * the canvas stays within MAX_SIDE and MAX_AREA. Warns once per element when it had to lower it.
 */
export function backingScale(el, w, h, dpr) {
  const want = Math.min(dpr || 1, 3);
  const fit = Math.min(want, MAX_SIDE / w, MAX_SIDE / h, Math.sqrt(MAX_AREA / (w * h)));
  if (fit < want && !capped.has(el)) {
    capped.add(el);
    console.warn(`<${el.localName}>: a ${w}x${h} canvas at ${want}x would pass the browser's canvas limits; drawing it at ${fit.toFixed(3)}x`);
  }
  return fit;
}
