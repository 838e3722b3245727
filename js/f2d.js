// poisson-tree/f2d: fast-2d-poisson-disk-sampling 1.0.3's API and meaning, so switching is one
// import (`require('poisson-tree/f2d')` or `import FastPoissonDiskSampling from
// 'poisson-tree/f2d'`). It runs on the wasm core's dense scheme, which is the peer's algorithm
// (its stateful angle, tries and turns: src/scheme/dense.rs), with the peer's tiny ε: candidates
// at r + ε, a few units in the last place, so every nearest neighbour is at r within 5e-14 as
// the peer's suite demands (the core's `dense_epsilon`). Points the core refuses (addPoint or
// addRandomPoint closer than r), or a shape past its cell cap, run on the JS engine
// (pds/fast.js, pds/wasm.js `Run`). `getAllPoints()` is the one array of plain `[x, y]` arrays,
// in the order the points came.
import { epsilon, f2dOptions, generator, given, inside } from './pds/check.js';
import { Fast } from './pds/fast.js';
import { EPSILON, Run } from './pds/wasm.js';
import { Sampler } from './index.js';

export default class FastPoissonDiskSampling {
  #o;
  #draw;
  #points = [];
  #run;

  /** `new FastPoissonDiskSampling({ shape: [w, h], radius, tries }, rng)` (`minDistance` for `radius` too). */
  constructor(options, rng) {
    const o = (this.#o = f2dOptions(options));
    this.#draw = generator(o.who, rng);
    const [width, height] = o.shape, radius = o.radius;
    // ε relative to r, as the core takes it: the same r + ε as the JS engine's.
    const core = { width, height, radius, tries: o.tries, scheme: 'dense', [EPSILON]: epsilon(o.shape, radius) / radius };
    this.#run = new Run((seed) => new Sampler({ ...core, seed }), () => new Fast(o, this.#draw), this.#draw, o.who);
  }

  /** The extents, a copy. */
  get shape() { return this.#o.shape.slice(); }

  /** A point uniform in the shape, with no distance check. */
  addRandomPoint() {
    const [w, h] = this.#o.shape;
    return this.#place(this.#run.alone('addRandomPoint', () => [inside(this.#draw(), w), inside(this.#draw(), h)]));
  }

  /** Add `point` (a copy), with no distance check; null for a wrong dimension or outside [0, shape). */
  addPoint(point) {
    const p = given(this.#o.who, point, this.#o.shape);
    return p && this.#place(p);
  }

  /** One more point grown from those there, or null once none can grow. */
  next() {
    if (this.#points.length === 0) return null;
    const p = this.#run.next();
    if (p) this.#points.push(p);
    return p;
  }

  /** Grow until no point can (a random first point if there are none); getAllPoints(). */
  fill() {
    if (this.#points.length === 0) this.addRandomPoint();
    this.#run.fill(this.#points);
    return this.#points;
  }

  /** Every point, `[x, y]`, in order: the array fill() returned. */
  getAllPoints() {
    return this.#points;
  }

  /** Forget every point: a new array for getAllPoints(), so one read before keeps its points. */
  reset() {
    this.#points = [];
    this.#run.reset();
  }

  #place(p) {
    this.#run.add(p);
    this.#points.push(p);
    return p;
  }
}
export { FastPoissonDiskSampling as 'module.exports' };
