// The explainer page's one script: each figure's code is fetched and its element defined when
// the figure comes within a screen of the viewport, so the page's first load carries none of
// them (and no wasm until a figure needs it). tools/serve.mjs bundles this file (pages/explain.js).
import { define } from '../js/core/base.js';

/** Each tag, its module and the class it exports. */
const FIGURES = {
  'pt-random-vs-poisson': [() => import('../js/explain/random-vs-poisson.js'), 'RandomVsPoisson'],
  'pt-dart-throwing': [() => import('../js/explain/dart-throwing.js'), 'DartThrowing'],
  'pt-grid-cell': [() => import('../js/explain/grid-cell.js'), 'GridCell'],
  'pt-bridson-steps': [() => import('../js/explain/bridson-steps.js'), 'BridsonSteps'],
  'pt-five-seeds': [() => import('../js/explain/five-seeds.js'), 'FiveSeeds'],
  'pt-voronoi': [() => import('../js/explain/voronoi.js'), 'Voronoi'],
  'pt-spectrum': [() => import('../js/explain/spectrum.js'), 'Spectrum'],
  'pt-tiling': [() => import('../js/explain/tiling.js'), 'Tiling'],
  // Its sampler is pages/variable.js, imported when it connects (tools/serve.mjs, variable-apart).
  'pt-shape-fill': [() => import('../js/explain/shape-fill.js'), 'ShapeFill'],
  // Its own bundle, pages/stipple.js (as the package's poisson-tree/stipple is), with its own
  // copy of the sampler module: the variable-radius wasm, which the others' module, loaded
  // first, would not be.
  'pt-stipple': [() => import('./stipple.js'), 'Stipple'],
};

const near = new IntersectionObserver((seen) => {
  for (const { target, isIntersecting } of seen) {
    if (!isIntersecting) continue;
    const name = target.localName, entry = FIGURES[name];
    for (const el of document.querySelectorAll(name)) near.unobserve(el);
    if (!entry || customElements.get(name)) continue;
    entry[0]().then((m) => define(name, m[entry[1]]), (e) => console.error(`could not load <${name}>`, e));
  }
}, { rootMargin: '100% 0px' });
for (const name of Object.keys(FIGURES)) for (const el of document.querySelectorAll(name)) near.observe(el);
