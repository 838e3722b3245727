/** @jsxImportSource preact */
// Preact: the same props through preact's JSX.
import 'poisson-tree/element';
export const ok = <poisson-tree radius={8} loop seed={3} class="hero" onsaturated={(e) => e.type} />;
// @ts-expect-error a misspelt attribute is a type error
export const misspelt = <poisson-tree radus={8} />;
