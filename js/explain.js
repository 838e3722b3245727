// poisson-tree/explain: registers the explainer's figures (<pt-random-vs-poisson>,
// <pt-dart-throwing>, <pt-grid-cell>, <pt-bridson-steps>, <pt-five-seeds>, <pt-voronoi>, <pt-spectrum>, <pt-tiling>, <pt-shape-fill>) when
// imported in a browser; <pt-shape-fill> imports ./variable.js (the shape sampler) only when it connects. On a server (no DOM) importing it registers nothing and throws nothing.
import { define as register } from './core/base.js';
import { EXPLAINERS } from './explain/index.js';

export { RandomVsPoisson, DartThrowing, GridCell, BridsonSteps, FiveSeeds, Voronoi, Spectrum, Tiling, ShapeFill } from './explain/index.js';

/** Register every figure not yet registered (importing already does, where it can). */
export function define() {
  for (const [name, cls] of EXPLAINERS) register(name, cls);
}
