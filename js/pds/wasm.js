// The wasm path of poisson-tree/pds: poisson-disk-sampling's 2-D fixed density with the default
// shell [minDistance, 2 × minDistance) is the core's classic Bridson (`poisson-tree`, the same
// module and memory as that entry), whose generator is seeded from the caller's rng. The core
// refuses a point closer than the distance, so a run hands over to the JS engine (engine.js)
// when addPoint or addRandomPoint asks for one: every point, and those still active.
import { Sampler } from '../index.js';

/** 64 bits of seed from two draws of the caller's generator: a seeded rng, the same set. */
export const seedFrom = (draw) => (BigInt(Math.floor(draw() * 2 ** 32)) << 32n) | BigInt(Math.floor(draw() * 2 ** 32));

export class Core {
  #s;

  /** For checked options `o` (2-D, fixed, the default shell); throws where the core refuses them. */
  constructor(o, seed) {
    this.#s = new Sampler({ width: o.shape[0], height: o.shape[1], radius: o.minDistance, tries: o.tries, seed });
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

  /** Hand the run to `engine` (engine.js `restore`) and free the core. */
  handOver(engine) {
    engine.restore(this.#s.positions, this.#s.active);
    this.#s.free();
  }
}
