// Types of poisson-tree/f2d (js/f2d.js): fast-2d-poisson-disk-sampling 1.0.3's class, `export =`
// as for poisson-tree/pds (pds.d.cts says why a .d.cts).

declare namespace FastPoissonDiskSampling {
  /** A point, `[x, y]`. */
  type Point = [number, number] | number[];
  type Options = {
    /** `[width, height]`. */
    shape: [number, number] | number[];
    /** Candidates per point before it is done, 3 to 10000 (fewer is 3, more is 10000). Default 30 (also for 0 or NaN). */
    tries?: number | undefined;
    /** poisson-disk-sampling's, for options shared with it: taken (at least the radius) and changes nothing. */
    maxDistance?: number | null | undefined;
  } & ({ radius: number; minDistance?: number | undefined } | { minDistance: number; radius?: number | undefined });
}

declare class FastPoissonDiskSampling {
  /** @param rng every draw; a seeded rng gives the same set every run. Default `Math.random`. */
  constructor(options: FastPoissonDiskSampling.Options, rng?: (() => number) | null);
  /** The extents (a copy). */
  readonly shape: number[];
  /** A point uniform in the shape, with no distance check. */
  addRandomPoint(): number[];
  /** Add a point (a copy is kept), with no distance check; `null` for a wrong dimension or outside `[0, shape)`. */
  addPoint(point: FastPoissonDiskSampling.Point): number[] | null;
  /** One more point, or `null` once none can grow. */
  next(): number[] | null;
  /** Grow until no point can (from a random point if there are none); the array getAllPoints() returns. */
  fill(): number[][];
  /** Every point, in the order they came. */
  getAllPoints(): number[][];
  /** Forget every point (an array read before keeps them). */
  reset(): void;
}

export = FastPoissonDiskSampling;
