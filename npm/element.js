// poisson-tree/element: registers <poisson-tree> and the explainer's elements
// (<pt-random-vs-poisson>, <pt-dart-throwing>, <pt-bridson-steps>, <pt-five-seeds>,
// <pt-voronoi>, <pt-spectrum>) when imported in a browser. On a server (no DOM) importing it
// registers nothing and throws nothing.
import { define as register } from './js/base.js';
import { PoissonTreeElement } from './js/poisson-tree.js';
import { EXPLAINERS } from './js/explain.js';

export { PoissonTreeElement } from './js/poisson-tree.js';
export { RandomVsPoisson, DartThrowing, BridsonSteps, FiveSeeds, Voronoi, Spectrum } from './js/explain.js';

/** Register every element that is not yet registered (importing already does, where it can). */
export function define() {
  register('poisson-tree', PoissonTreeElement);
  for (const [name, cls] of EXPLAINERS) register(name, cls);
}
