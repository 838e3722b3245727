// The wasm path of the drop-ins. poisson-tree/pds: poisson-disk-sampling's fixed density in 2-D
// and 3-D with the default shell [minDistance, 2 × minDistance) is the core's classic Bridson
// (in 3-D its box, `depth`). poisson-tree/f2d: fast-2d-poisson-disk-sampling is the core's dense
// scheme, its candidates at r + ε with the peer's tiny ε (the core's `dense_epsilon`, EPSILON
// below). Either way a `Sampler` of the entry's own (each drop-in hands `Run` a maker of them),
// its generator seeded from the caller's rng. The core refuses a point closer than the distance,
// so a run hands over to the entry's JS engine when addPoint or addRandomPoint asks for one:
// every point, and those still active (`Run`).

/** The key of the core's dense ε among a `Sampler`'s options (js/sampler.js, from the symbol registry). */
export const EPSILON = Symbol.for('poisson-tree dense epsilon');

/** 64 bits of seed from two draws of the caller's generator: a seeded rng, the same set. */
export const seedFrom = (draw) => (BigInt(Math.floor(draw() * 2 ** 32)) << 32n) | BigInt(Math.floor(draw() * 2 ** 32));

export class Core {
  #s;
  /** 2, or 3 for a sampler with depth: the numbers a point. */
  #d;

  /** Over `sampler`, a new `Sampler` (2-D or 3-D) that nothing else holds. */
  constructor(sampler) {
    this.#s = sampler;
    this.#d = sampler.depth ? 3 : 2;
  }

  /** Place `[x, y]` or `[x, y, z]` (in the shape): true, or false when it is too close to a point. */
  add(p) {
    const s = this.#s;
    return (this.#d === 3 ? s.addSeed(p[0], p[1], p[2]) : s.addSeed(p[0], p[1])).placed;
  }

  /** One more point, `[x, y, …]`, or null once nothing can grow. */
  next() {
    const s = this.#s, d = this.#d;
    if (s.length === 0 || s.stepPoints(1) === 0) return null;
    const P = s.views().positions, i = P.length - d;
    return d === 3 ? [P[i], P[i + 1], P[i + 2]] : [P[i], P[i + 1]];
  }

  /** Grow until done, appending each new point to `points` as `[x, y, …]`, in order. */
  fill(points) {
    const s = this.#s;
    if (s.length === 0) return;
    const from = s.length;
    s.fill();
    const P = s.views().positions;
    if (this.#d === 3) for (let i = 3 * from; i < P.length; i += 3) points.push([P[i], P[i + 1], P[i + 2]]);
    else for (let i = 2 * from; i < P.length; i += 2) points.push([P[i], P[i + 1]]);
  }

  /** Forget every point; the generator goes on (as the rng does in the peer). */
  reset() {
    this.#s.reset();
  }

  /** Whether it has nothing left to grow (`isDone`: some point placed, none active). */
  get done() {
    return this.#s.isDone;
  }

  /** Its wasm memory, in bytes. */
  get bytes() {
    return this.#s.memoryBytes;
  }

  /** The run as `[positions, active, parents]` (copies), and the core freed. */
  takeOut() {
    const s = this.#s, run = [s.positions, s.active, s.parents];
    s.free();
    return run;
  }
}

/**
 * The wasm memory the drop-ins' cores may hold at once. The peers have no `free()`, so their
 * users drop instances; a dropped core's memory comes back only when its finalizer runs, and
 * wasm memory never shrinks: 600 instances made and dropped in a loop took it to its 4 GiB cap.
 * Past this, the least recently used run moves to its JS engine (a dropped one is just freed).
 */
const MOST_CORE_BYTES = 256 * 1024 * 1024;
/** The runs on the core, least recently used first: each a core and a weak reference to its run. */
const live = new Map();

/**
 * A drop-in's run: on the core while it can hold it (made at first use, its seed drawn then),
 * on the JS engine from the moment a point is placed that the core refuses (handed over with
 * its points), or throughout when the core refuses the options (its cell cap, memory) or the
 * entry gives none. A run that has grown all it can gives its core back (`#settle`): its points
 * are kept, and an `add` after that continues on the JS engine. At most MOST_CORE_BYTES of
 * cores are live at once, over all runs.
 */
export class Run {
  /** `(seed) => new Sampler(…)`, the core's maker, or null for the JS engine throughout. */
  #sampler;
  #engine = null;
  #core = null;
  /** A finished run whose core was given back: `[positions, active, parents]`, or null. */
  #settled = null;
  #make;
  #draw;
  /** This run in `live`: its key, and a weak reference to it (a dropped run is not kept). */
  #key = {};
  #ref = new WeakRef(this);
  /** The class's name, for the messages; whether a call of the run's is under way. */
  #who;
  #busy = false;

  /** `sampler` as above; `make()` the JS engine; `draw` the caller's checked generator. */
  constructor(sampler, make, draw, who) {
    this.#sampler = sampler;
    this.#make = make;
    this.#draw = draw;
    this.#who = who;
  }

  /**
   * `f()`, the run's one call at a time (the class's addRandomPoint draws under it too): the
   * caller's rng and distanceFunction run inside its calls, and a call back into the run from
   * one of them (a `next()` in the rng) left sets with pairs too close, or none.
   */
  alone(what, f) {
    if (this.#busy) throw new Error(`${this.#who}: ${what}() was called from inside its own rng or distanceFunction, while another of its calls runs: call it after that call returns`);
    this.#busy = true;
    try {
      return f();
    } finally {
      this.#busy = false;
    }
  }

  /** The JS engine, once the run is on it; null before. */
  get engine() {
    return this.#engine;
  }

  /** Add a checked point `p`: to the core, or (too close for it, settled, or no core) the JS engine. */
  add(p) {
    this.alone('addPoint', () => {
      const core = this.#run();
      if (core?.add(p)) return;
      if (core) this.#leave();
      this.#js().add(p);
    });
  }

  /** One more point, `[x, y, …]`, or null once nothing can grow. */
  next() {
    return this.alone('next', () => {
      if (this.#settled) return null;
      const core = this.#run();
      if (!core) return this.#js().next();
      const p = core.next();
      if (core.done) this.#settle();
      return p;
    });
  }

  /** Grow until done, appending each new point to `points`. */
  fill(points) {
    this.alone('fill', () => {
      if (this.#settled) return;
      const core = this.#run();
      if (core) {
        core.fill(points);
        this.#settle();
      } else for (let e = this.#js(), p; (p = e.next()) !== null;) points.push(p);
    });
  }

  /** Forget every point: a new run on a new core (its seed drawn from the caller's rng), or the JS engine's dropped. */
  reset() {
    this.alone('reset', () => {
      this.#drop();
      this.#settled = null;
      this.#engine = null;
    });
  }

  #run() {
    if (!this.#sampler || this.#engine || this.#settled) return null;
    if (this.#core) {
      // Most recently used: to the end of the order.
      live.delete(this.#key);
      live.set(this.#key, [this.#core, this.#ref]);
      return this.#core;
    }
    const seed = seedFrom(this.#draw); // (an rng that misbehaves throws here, as anywhere)
    try {
      this.#core = new Core(this.#sampler(seed));
    } catch {
      // The core refuses the shape (its cell cap, or memory): the JS engine, with its own caps.
      this.#sampler = null;
      return null;
    }
    live.set(this.#key, [this.#core, this.#ref]);
    let held = 0;
    for (const [core] of live.values()) held += core.bytes;
    for (const [key, [core, ref]] of live) {
      if (held <= MOST_CORE_BYTES || key === this.#key) break;
      held -= core.bytes;
      const run = ref.deref();
      if (run) run.#leave();
      else {
        live.delete(key);
        core.takeOut();
      }
    }
    return this.#core;
  }

  /** The core's run, moved to the JS engine (its points and those still active); the core freed. */
  #leave() {
    const [positions, active, parents] = this.#drop();
    this.#js().restore(positions, active, parents);
  }

  /** A finished run: its core given back, its points kept for an `add` to come. */
  #settle() {
    this.#settled = this.#drop();
  }

  /** The core's run taken out and the core freed; null without one. */
  #drop() {
    const core = this.#core;
    if (!core) return null;
    this.#core = null;
    live.delete(this.#key);
    return core.takeOut();
  }

  #js() {
    if (!this.#engine) {
      this.#engine = this.#make();
      if (this.#settled) this.#engine.restore(...this.#settled);
      this.#settled = null;
    }
    return this.#engine;
  }
}
