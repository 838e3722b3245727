// The explainer's elements, one per figure of the blog post, one file each. Each works alone in
// a page with the "poisson-tree/explain" entry; each reads the sampler's own state and steps.
import { define } from '../core/base.js';
import { RandomVsPoisson } from './random-vs-poisson.js';
import { DartThrowing } from './dart-throwing.js';
import { GridCell } from './grid-cell.js';
import { BridsonSteps } from './bridson-steps.js';
import { FiveSeeds } from './five-seeds.js';
import { Voronoi } from './voronoi.js';
import { Spectrum } from './spectrum.js';
import { Tiling } from './tiling.js';
import { ShapeFill } from './shape-fill.js';

/** The explainer's tags and classes. */
export const EXPLAINERS = [['pt-random-vs-poisson', RandomVsPoisson], ['pt-dart-throwing', DartThrowing], ['pt-grid-cell', GridCell], ['pt-bridson-steps', BridsonSteps],
  ['pt-five-seeds', FiveSeeds], ['pt-voronoi', Voronoi], ['pt-spectrum', Spectrum], ['pt-tiling', Tiling], ['pt-shape-fill', ShapeFill]];
for (const [name, cls] of EXPLAINERS) define(name, cls);
export { RandomVsPoisson, DartThrowing, GridCell, BridsonSteps, FiveSeeds, Voronoi, Spectrum, Tiling, ShapeFill };
