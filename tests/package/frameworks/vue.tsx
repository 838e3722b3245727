/** @jsxImportSource vue */
// Vue 3: the element among Vue's native elements (what vue-tsc checks templates against, and Vue's JSX).
import 'poisson-tree/element';
import type { IntrinsicElementAttributes } from 'vue';
export const ok = <poisson-tree radius={8} loop seed={3} class="hero" onSaturated={(e: Event) => e.type} />;
// @ts-expect-error a misspelt attribute is a type error
export const misspelt = <poisson-tree radus={8} />;
export const attrs: IntrinsicElementAttributes['poisson-tree'] = { radius: 8, scheme: 'dense', onSaturated: () => {} };
// @ts-expect-error scheme is "classic" or "dense"
export const bad: IntrinsicElementAttributes['poisson-tree'] = { scheme: 'fast' };
