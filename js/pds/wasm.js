// The wasm path of the drop-ins. poisson-tree/pds: poisson-disk-sampling's 2-D fixed density
// with the default shell [minDistance, 2 × minDistance) is the core's classic Bridson.
// poisson-tree/f2d: fast-2d-poisson-disk-sampling is the core's dense scheme, its candidates at
// r + ε with the peer's tiny ε (the core's `dense_epsilon`, EPSILON below). Either way the same
// module and memory as `poisson-tree`, its generator seeded from the caller's rng. The core
// refuses a point closer than the distance, so a run hands over to the entry's JS engine when
// addPoint or addRandomPoint asks for one: every point, and those still active (`Run`).
import { Sampler } from '../index.js';

/** The key of the core's dense ε among a `Sampler`'s options (js/sampler.js, from the symbol registry). */
export const EPSILON = Symbol.for('poisson-tree dense epsilon');

/** 64 bits of seed from two draws of the caller's generator: a seeded rng, the same set. */
export const seedFrom = (draw) => (BigInt(Math.floor(draw() * 2 ** 32)) << 32n) | BigInt(Math.floor(draw() * 2 ** 32));

export class Core {
  #s;

  /** For a `Sampler`'s options (2-D, checked by the entry); throws where the core refuses them. */
  constructor(options) {
    this.#s = new Sampler(options);
  }

  /** Place `[x, y]` (in the shape): true, or false when it is too close to a point. */
  add(p) {
    return this.#s.addSeed(p[0], p[1]).placed;
  }

  /** One more point, `[x, y]`, or null once nothing can grow. */
  next() {
    const s = this.#s;
    if (s.length === 0 || s.stepPoints(1) === 0) return null;
    const P = s.views().positions, i = P.length - 2;
    return [P[i], P[i + 1]];
  }

  /** Grow until done, appending each new point to `points` as `[x, y]`, in order. */
  fill(points) {
    const s = this.#s;
    if (s.length === 0) return;
    const from = s.length;
    s.fill();
    const P = s.views().positions;
    for (let i = 2 * from; i < P.length; i += 2) points.push([P[i], P[i + 1]]);
  }

  /** Forget every point; the generator goes on (as the rng does in the peer). */
  reset() {
    this.#s.reset();
  }

  /** Hand the run to `engine` (its `restore(positions, active, parents)`) and free the core. */
  handOver(engine) {
    engine.restore(this.#s.positions, this.#s.active, this.#s.parents);
    this.#s.free();
  }
}

/**
 * A drop-in's run: on the core while it can hold it (made at first use, its seed drawn then),
 * on the JS engine from the moment a point is placed that the core refuses (handed over with
 * its points), or throughout when the core refuses the options (its cell cap, memory) or the
 * entry gives none.
 */
export class Run {
  /** The core `Sampler`'s options without the seed, or null for the JS engine throughout. */
  #options;
  #engine = null;
  #core = null;
  #make;
  #draw;

  /** `options` as above; `make()` the JS engine; `draw` the caller's checked generator. */
  constructor(options, make, draw) {
    this.#options = options;
    this.#make = make;
    this.#draw = draw;
  }

  /** The JS engine, once the run is on it; null before. */
  get engine() {
    return this.#engine;
  }

  /** Add a checked point `p`: to the core, or (too close for it, or no core) the JS engine. */
  add(p) {
    const core = this.#run();
    if (core?.add(p)) return;
    if (core) {
      this.#core = null;
      core.handOver(this.#js());
    }
    this.#js().add(p);
  }

  /** One more point, `[x, y, …]`, or null once nothing can grow. */
  next() {
    const core = this.#run();
    return core ? core.next() : this.#js().next();
  }

  /** Grow until done, appending each new point to `points`. */
  fill(points) {
    const core = this.#run();
    if (core) core.fill(points);
    else for (let e = this.#js(), p; (p = e.next()) !== null;) points.push(p);
  }

  /** Forget every point: the core's run goes on from empty, a JS run is dropped. */
  reset() {
    this.#core?.reset();
    this.#engine = null;
  }

  #run() {
    if (!this.#options || this.#engine) return null;
    if (this.#core) return this.#core;
    const seed = seedFrom(this.#draw); // (an rng that misbehaves throws here, as anywhere)
    try {
      return (this.#core = new Core({ ...this.#options, seed }));
    } catch {
      // The core refuses the shape (its cell cap, or memory): the JS engine, with its own caps.
      this.#options = null;
      return null;
    }
  }

  #js() {
    return (this.#engine ??= this.#make());
  }
}
