// poisson-tree/pds: poisson-disk-sampling 2.3.1's API and meaning, so switching is one import
// (`require('poisson-tree/pds')` or `import PoissonDiskSampling from 'poisson-tree/pds'`).
// Two engines behind one class: fixed density in 2-D and 3-D with the default shell
// (maxDistance = 2 × minDistance) runs on the wasm core (pds/wasm.js, its sampler pds/core.js);
// any other dimension, shell or a distanceFunction runs on the JS engine (pds/engine.js), and so does a wasm run from the
// moment addPoint or addRandomPoint places a point closer than minDistance, which the core
// refuses (the run is handed over with its points: pds/wasm.js `Run`). `getAllPoints()` is the
// one array of plain `[x, y, …]` arrays, in the order the points came; each engine keeps its own copy.
import { given, generator, inside, pdsOptions } from './pds/check.js';
import { Engine } from './pds/engine.js';
import { Run } from './pds/wasm.js';
import { Sampler } from './pds/core.js';

const NO_DISTANCES = 'PoissonDiskSampling: getAllPointsWithDistance() is not available in fixed-density implementation: give a distanceFunction for a distance that varies';

export default class PoissonDiskSampling {
  #o;
  #draw;
  #points = [];
  #run;

  /**
   * `new PoissonDiskSampling({ shape, minDistance, maxDistance, tries, distanceFunction, bias }, rng)`:
   * rng (default Math.random) makes every draw of addRandomPoint and seeds the core's generator.
   */
  constructor(options, rng) {
    this.#o = pdsOptions(options);
    this.#draw = generator(this.#o.who, rng);
    const o = this.#o;
    // The core: 2-D or 3-D, fixed density, the shell [min, 2 min); else the JS engine throughout.
    const wasm = (o.d === 2 || o.d === 3) && o.distanceFunction === null && o.maxDistance === 2 * o.minDistance;
    const [width, height, depth] = o.shape, core = { width, height, radius: o.minDistance, tries: o.tries };
    if (o.d === 3) core.depth = depth;
    this.#run = new Run(wasm ? (seed) => new Sampler({ ...core, seed }) : null, () => new Engine(o, this.#draw), this.#draw, o.who);
  }

  /** The extents, a copy. */
  get shape() { return this.#o.shape.slice(); }

  /** A point uniform in the shape, with no distance check (rng is called once a coordinate). */
  addRandomPoint() {
    return this.#place(this.#run.alone('addRandomPoint', () => this.#o.shape.map((s) => inside(this.#draw(), s))));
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

  /** Every point, `[x, y, …]`, in order: the array fill() returned, which grows as points come. */
  getAllPoints() {
    return this.#points;
  }

  /** With a distanceFunction: each point with its value appended, `[x, y, …, v]`, fresh arrays. */
  getAllPointsWithDistance() {
    if (this.#o.distanceFunction === null) throw new Error(NO_DISTANCES);
    return this.#points.map((p, i) => [...p, this.#run.engine.valueOf(i)]);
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
export { PoissonDiskSampling as 'module.exports' };
