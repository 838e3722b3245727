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
