// poisson-tree/f2d: fast-2d-poisson-disk-sampling 1.0.3's API and meaning, so switching is one
// import (`require('poisson-tree/f2d')` or `import FastPoissonDiskSampling from
// 'poisson-tree/f2d'`). It runs on a JS engine (pds/fast.js), not the wasm core: see there why.
// `getAllPoints()` is the one array of plain `[x, y]` arrays, in the order the points came.
import { f2dOptions, generator, given, inside } from './pds/check.js';
import { Fast } from './pds/fast.js';

export default class FastPoissonDiskSampling {
  #o;
  #draw;
  #points = [];
  #engine;

  /** `new FastPoissonDiskSampling({ shape: [w, h], radius, tries }, rng)` (`minDistance` for `radius` too). */
  constructor(options, rng) {
    this.#o = f2dOptions(options);
    this.#draw = generator(this.#o.who, rng);
    this.#engine = new Fast(this.#o, this.#draw);
  }

  /** The extents, a copy. */
  get shape() { return this.#o.shape.slice(); }

  /** A point uniform in the shape, with no distance check. */
  addRandomPoint() {
    const [w, h] = this.#o.shape;
    return this.#place([inside(this.#draw(), w), inside(this.#draw(), h)]);
  }

  /** Add `point` (a copy), with no distance check; null for a wrong dimension or outside [0, shape). */
  addPoint(point) {
    const p = given(this.#o.who, point, this.#o.shape);
    return p && this.#place(p);
  }

  /** One more point grown from those there, or null once none can grow. */
  next() {
    const p = this.#engine.next();
    if (p) this.#points.push(p);
    return p;
  }

  /** Grow until no point can (a random first point if there are none); getAllPoints(). */
  fill() {
    if (this.#points.length === 0) this.addRandomPoint();
    for (let p; (p = this.#engine.next()) !== null;) this.#points.push(p);
    return this.#points;
  }

  /** Every point, `[x, y]`, in order: the array fill() returned. */
  getAllPoints() {
    return this.#points;
  }

  /** Forget every point: a new array for getAllPoints(), so one read before keeps its points. */
  reset() {
    this.#points = [];
    this.#engine.reset();
  }

  #place(p) {
    this.#engine.add(p);
    this.#points.push(p);
    return p;
  }
}
export { FastPoissonDiskSampling as 'module.exports' };
