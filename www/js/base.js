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

/**
 * The host's own styles: a block (custom elements are inline by default), and `hidden` honoured
 * (`:host { display: block }` alone would outrank the browser's `[hidden]` rule). A constructed
 * stylesheet, shared by every element: CSSOM, so a strict `style-src` allows it, and, unlike an
 * inline style on the element, any page CSS still overrides it.
 */
export function hostStyles(root) {
  if (!sheet) {
    sheet = new CSSStyleSheet();
    sheet.replaceSync(':host { display: block } :host([hidden]) { display: none }');
  }
  root.adoptedStyleSheets = [sheet];
}
