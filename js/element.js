// poisson-tree/element: registers <poisson-tree>, the hero element, when imported in a browser.
// On a server (no DOM) importing it registers nothing and throws nothing. The explainer's
// figures are a separate entry, poisson-tree/explain, so a page with the hero loads only it.
import { define as register } from './core/base.js';
import { PoissonTreeElement } from './poisson-tree.js';

export { PoissonTreeElement };

/** Register <poisson-tree> if it is not yet registered (importing already does, where it can). */
export function define() {
  register('poisson-tree', PoissonTreeElement);
}
