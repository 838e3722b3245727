// Svelte 5: the element in svelte/elements' table (what svelte-check reads for <poisson-tree>).
import 'poisson-tree/element';
import type { SvelteHTMLElements } from 'svelte/elements';
type Props = SvelteHTMLElements['poisson-tree'];
export const ok: Props = { radius: 8, loop: true, seed: 3, class: 'hero', onsaturated: (e) => e.currentTarget.reset() };
// @ts-expect-error a misspelt attribute is a type error
export const misspelt: Props = { radus: 8 };
// @ts-expect-error scheme is "classic" or "dense"
export const scheme: Props = { scheme: 'fast' };
export const stipple: SvelteHTMLElements['pt-stipple'] = { src: 'a.png', class: 'f' };
// @ts-expect-error a figure takes no radius
export const figure: SvelteHTMLElements['pt-voronoi'] = { radius: 3 };
