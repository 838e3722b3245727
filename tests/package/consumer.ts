// A typed consumer: `tsc --noEmit` must accept it against the installed package's types.
import { init, poissonDisc, Sampler, StepKind, forEachEdge, type SamplerOptions } from 'poisson-tree';
import { define, PoissonTreeElement, type PoissonTreeAttributes } from 'poisson-tree/element';
import { define as defineFigures, BridsonSteps } from 'poisson-tree/explain';
import { Sampler as VariableSampler, type Radii } from 'poisson-tree/variable';
import { Stipple, scene } from 'poisson-tree/stipple';

const radii: Radii = { data: new Float32Array([2, 4]), cols: 2, rows: 1 };
export function stippled(): number {
  const v = new VariableSampler({ width: 100, height: 50, radii, seed: 1 });
  const r: Float64Array | null = v.radii;
  const most: number = v.maxRadius;
  const full = new VariableSampler({ width: 60, height: 40, radius: 2, maximal: true, seed: 2 });
  const maximal: boolean = full.maximal;
  const st = document.createElement('pt-stipple') as Stipple;
  st.image = scene(20, 10);
  // A box in 3-D: positions with stride 3, a seed at (x, y, z).
  const box = new VariableSampler({ width: 20, height: 20, depth: 10, radius: 2, seed: 3, wrap: true });
  const placed = box.addSeed(10, 10, 5, 1);
  const depth: number = box.depth;
  // @ts-expect-error: a box in 3-D has one radius
  new VariableSampler({ width: 20, height: 20, depth: 10, radii });
  // @ts-expect-error: maximal is the plane's
  new VariableSampler({ width: 20, height: 20, depth: 10, radius: 2, maximal: true });
  return v.fill() + (r?.length ?? 0) + most + (st.art?.expected ?? 0) + (maximal ? full.fill() : 0) + box.fill() + depth + (placed.placed ? 1 : 0);
}

const options: SamplerOptions = { width: 100, height: 80, radius: 4, seed: 7n, scheme: 'dense' };
const tiled = new Sampler({ width: 100, height: 80, radius: 4, wrap: true, nonCrossing: true });
// What "poisson-tree" throws for at run time, its types refuse (was: accepted, as variable's).
// @ts-expect-error: radii is poisson-tree/variable's
new Sampler({ width: 100, height: 80, radii });
// @ts-expect-error: depth is poisson-tree/variable's
new Sampler({ width: 100, height: 80, depth: 10, radius: 2 });
// @ts-expect-error: maximal is poisson-tree/variable's
poissonDisc({ width: 100, height: 80, radius: 2, maximal: true });
// @ts-expect-error: polygon is poisson-tree/variable's
new Sampler({ width: 100, height: 80, radius: 2, polygon: [[[1, 1], [9, 1], [9, 9]]] });
export const tiles: boolean = tiled.wrap;
export async function run(): Promise<number> {
  await init();
  const s = new Sampler(options);
  const kind: StepKind = s.step();
  const xs: Float64Array = s.positions;
  const parents: Int32Array = s.parents;
  const copy: { positions: Float64Array } = { positions: s.positions };
  const views: { parents: Int32Array; active: Uint32Array } = s.views();
  let edges = 0;
  forEachEdge(s, (x0, y0, x1, y1, group) => { edges += x0 + y0 + x1 + y1 + group > -1 ? 1 : 0; });
  const n: number = s.fill();
  s.free();
  const all: Float64Array = poissonDisc(options);
  return all.length + n + kind + xs.length + parents.length + copy.positions.length + views.parents.length + edges;
}

const el: PoissonTreeElement = document.createElement('poisson-tree');
el.addEventListener('saturated', (e: Event) => el.reset());
el.addEventListener('error', (e: ErrorEvent) => console.log(e.error));
document.body.addEventListener('saturated', (e: Event) => e.target);
el.radius = 6;
el.loop = true;
el.palette = ['red', 'blue'];
const r: number = el.radius + el.tries + el.lineWidth;
const sch: 'classic' | 'dense' = el.scheme;
define();
const placed: number = el.addSeeds(10, 20);
const attrs: PoissonTreeAttributes = { radius: 8, loop: true, scheme: 'classic' };
const steps: BridsonSteps = document.createElement('pt-bridson-steps');
defineFigures();
const kind2: number = steps.step();
export { placed, attrs, kind2, r, sch };

// The slim entry has the same API; init() takes a URL for a .wasm served from elsewhere.
import { init as initSlim, Sampler as SlimSampler } from 'poisson-tree/slim';
export async function slim(): Promise<number> {
  await initSlim(new URL('https://cdn.example/poisson_tree_bg.wasm'));
  return new SlimSampler({ width: 10, height: 10, radius: 1 }).fill();
}

// `using` frees the sampler at the end of the block (the lib here has esnext.disposable).
export function scoped(): number {
  using s = new Sampler({ width: 10, height: 10, radius: 1 });
  return s.fill();
}

// The drop-ins: poisson-disk-sampling's and fast-2d-poisson-disk-sampling's classes, typed as
// their @types have them (`export =`: a default import here; tests/package/dropins.cts the
// `import = require` form).
import PoissonDiskSampling from 'poisson-tree/pds';
import FastPoissonDiskSampling from 'poisson-tree/f2d';
export function dropins(): number {
  const o: PoissonDiskSampling.Options = { shape: [100, 100], minDistance: 4, maxDistance: 8, tries: 20, distanceFunction: (p) => p[0] / 100, bias: 0.5 };
  const pds = new PoissonDiskSampling(o, Math.random);
  const points: PoissonDiskSampling.Point[] = pds.fill();
  const one: number[] | null = pds.next() ?? pds.addPoint([1, 2]);
  const f2d = new FastPoissonDiskSampling({ shape: [10, 10], radius: 1 });
  // @ts-expect-error: fast-2d-poisson-disk-sampling has no getAllPointsWithDistance
  f2d.getAllPointsWithDistance();
  return points.length + (one?.length ?? 0) + f2d.fill().length + pds.getAllPointsWithDistance().length + pds.shape.length;
}
