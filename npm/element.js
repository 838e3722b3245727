// poisson-tree/element: registers <poisson-tree> and the explainer's elements
// (<pt-random-vs-poisson>, <pt-dart-throwing>, <pt-bridson-steps>, <pt-five-seeds>,
// <pt-voronoi>, <pt-spectrum>). Importing this module has that side effect.
export { PoissonTreeElement } from './js/poisson-tree.js';
export { RandomVsPoisson, DartThrowing, BridsonSteps, FiveSeeds, Voronoi, Spectrum } from './js/explain.js';
