// Types of poisson-tree/pds (js/pds.js): poisson-disk-sampling 2.3.1's class, as
// @types/poisson-disk-sampling declares it (`export =`), so `import PoissonDiskSampling from
// 'poisson-tree/pds'` and `import PoissonDiskSampling = require('poisson-tree/pds')` type-check
// where the peer's did. A .d.cts: `export =` is CommonJS's form, and the module gives the class
// itself to require() as to import.

declare namespace PoissonDiskSampling {
  /** A point: one coordinate a dimension, `[x, y]` in 2-D. */
  type Point = number[];
  /** `minDistance`, the smallest distance between points, or `radius` (the same option, fast-2d-poisson-disk-sampling's name). */
  type Options = Common & ({ minDistance: number; radius?: number | undefined } | { radius: number; minDistance?: number | undefined });
  interface Common {
    /** The extent of each dimension, 1 to 5 of them: `[width, height]`. */
    shape: number[];
    /** The outer radius of the shell candidates are drawn in. Default `2 × minDistance` (the wasm core's). */
    maxDistance?: number | undefined;
    /** Candidates per point before it is done, 1 to 10000 (fewer is 1, more is 10000). Default 30 (also for 0 or NaN). */
    tries?: number | undefined;
    /** A point's value from 0 to 1: the distance there lerps from `minDistance` to `maxDistance`. */
    distanceFunction?: ((point: Point) => number) | null | undefined;
    /** With a distanceFunction, which of two points' distances a pair keeps: 0 the smaller (default), 1 the larger. */
    bias?: number | undefined;
  }
}

declare class PoissonDiskSampling {
  /**
   * @param rng called for every draw of addRandomPoint; seeds the generator of fill() and
   * next() (so a seeded rng gives the same set every run). Default `Math.random`.
   */
  constructor(options: PoissonDiskSampling.Options, rng?: (() => number) | null);
  /** The extents (a copy). */
  readonly shape: number[];
  /** A point uniform in the shape, with no distance check. */
  addRandomPoint(): PoissonDiskSampling.Point;
  /** Add a point (a copy is kept), with no distance check; `null` for a wrong dimension or outside `[0, shape)`. */
  addPoint(point: PoissonDiskSampling.Point): PoissonDiskSampling.Point | null;
  /** One more point grown from those there, or `null` once none can grow. */
  next(): PoissonDiskSampling.Point | null;
  /** Grow until no point can (from a random point if there are none); the array getAllPoints() returns. */
  fill(): PoissonDiskSampling.Point[];
  /** Every point, in the order they came. */
  getAllPoints(): PoissonDiskSampling.Point[];
  /** With a distanceFunction: each point with its value appended; without one it throws. */
  getAllPointsWithDistance(): PoissonDiskSampling.Point[];
  /** Forget every point (an array read before keeps them). */
  reset(): void;
}

export = PoissonDiskSampling;
