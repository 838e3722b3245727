// The JS engine of poisson-tree/pds: poisson-disk-sampling 2.3.1's algorithm and meaning, for
// what the wasm core cannot express (docs/api.md, The drop-ins): 1 to 5 dimensions, a shell
// other than [r, 2r), a distance that varies, and a point placed closer than the distance.
// Written from the peer's documented behaviour and its test suite, not from its code:
//   - the points to grow from wait in a queue, first in first out; the one at its head stays
//     current until `tries` candidates in a row fail (so next() after a success tries it again);
//   - fixed density: candidates at a distance uniform in (min, max), in a uniform direction;
//     one is taken when no point is nearer than min;
//   - variable density: each point p has v(p) = distanceFunction(p) in [0, 1]; its candidates
//     sit at min + (max − min)·(v + (1 − v)·bias), and two points clash when nearer than
//     min + (max − min)·lerp(min(v), max(v), bias) of their two values.
// Candidates sit ε past the inner radius (check.js, epsilon), so that every nearest neighbour
// is at the distance within the peers' 5e-14. Coordinates live in one Float64Array, d a point,
// with one more slot for the candidate being tested; the points handed out are fresh arrays.
import { fail, show } from '../check.js';
import { epsilon } from './check.js';
import { direction, sphere } from './direction.js';
import { Grid } from './grid.js';

/** The point at `xs[at…at+d)` as a fresh array. */
function point(xs, at, d) {
  const p = new Array(d);
  for (let a = 0; a < d; a++) p[a] = xs[at + a];
  return p;
}

export class Engine {
  #o;
  #draw;
  #d;
  #xs;
  /** Each point's distanceFunction value (variable density), else null. */
  #values = null;
  #n = 0;
  #grid;
  /** The queue of points to grow from: `#queue[#head…#tail)`. */
  #queue = new Int32Array(64);
  #head = 0;
  #tail = 0;
  #current = -1;
  /** The candidate's value (variable density). */
  #value = 0;
  #lo;
  #span;
  #unit;

  /** For checked options `o` (check.js, pdsOptions) and a checked generator. */
  constructor(o, draw) {
    this.#o = o;
    this.#draw = draw;
    this.#d = o.d;
    this.#lo = o.minDistance + epsilon(o.shape, o.maxDistance);
    this.#span = Math.max(0, o.maxDistance - this.#lo);
    // Fixed density: no point within min, cells min/√d; variable: no clash past max, cells max/√d.
    const far = o.distanceFunction ? o.maxDistance : o.minDistance, wide = o.d === 3;
    this.#grid = new Grid(o.shape, wide ? far : far / Math.sqrt(o.d), o.who, wide);
    this.#xs = new Float64Array(64 * o.d);
    if (o.distanceFunction) this.#values = new Float64Array(64);
    this.#unit = new Float64Array(o.d);
  }

  get length() { return this.#n; }

  /** Point `i`'s distanceFunction value (variable density). */
  valueOf(i) { return this.#values[i]; }

  /** Add `p` (in the shape, d numbers) with no distance check, to grow from; its index. */
  add(p) {
    const v = this.#values ? this.#ask(p) : 0;
    this.#room();
    this.#xs.set(p, this.#n * this.#d);
    return this.#keep(v, true);
  }

  /**
   * Take over a run of the wasm core: its points (`flat`, d numbers a point, in order) and the
   * indices of those still active, which are queued, in the core's order.
   */
  restore(flat, active) {
    const d = this.#d;
    for (let i = 0; i < flat.length; i += d) {
      this.#room();
      this.#xs.set(flat.subarray(i, i + d), this.#n * d);
      this.#keep(0, false);
    }
    for (const i of active) this.#enqueue(i);
  }

  /** A new point grown from the queue, as a fresh array, or null once nothing can grow. */
  next() {
    const d = this.#d, o = this.#o, shape = o.shape, unit = this.#unit, variable = this.#values !== null;
    while (this.#current >= 0 || this.#head < this.#tail) {
      if (this.#current < 0) this.#current = this.#queue[this.#head++];
      const from = this.#current * d;
      this.#room();
      const xs = this.#xs, at = this.#n * d;
      const v = variable ? this.#values[this.#current] : 0;
      if (d === 3 && !variable) {
        if (this.#grow3(from, at)) return point(xs, at, d);
        this.#current = -1;
        continue;
      }
      for (let t = 0; t < o.tries; t++) {
        const r = variable ? this.#lo + this.#span * (v + (1 - v) * o.bias) : this.#lo + this.#span * this.#draw();
        direction(d, this.#draw, unit);
        let a = 0;
        for (; a < d; a++) {
          const x = xs[from + a] + unit[a] * r;
          if (!(x >= 0 && x < shape[a])) break;
          xs[at + a] = x;
        }
        if (a < d) continue;
        if (variable) {
          this.#value = this.#ask(point(xs, at, d));
          if (this.#grid.clashes(xs, at, o.minDistance, this.#values, this.#value, this.#span, o.bias)) continue;
        } else if (this.#grid.clashes(xs, at, o.minDistance)) continue;
        this.#keep(this.#value, true);
        return point(xs, at, d);
      }
      this.#current = -1;
    }
    return null;
  }

  /**
   * Space with one distance, unrolled (most of what a 3-D fill costs; a method of its own, so
   * that the general loop's code is not reshaped by it): `tries` candidates round the point at
   * `xs[from…]`, each direction written straight into the candidate's slot `at`. Whether one
   * was kept (the point at `at`).
   */
  #grow3(from, at) {
    const o = this.#o, xs = this.#xs, draw = this.#draw, grid = this.#grid, lo = this.#lo, span = this.#span, min = o.minDistance;
    const [w, h, dep] = o.shape, px = xs[from], py = xs[from + 1], pz = xs[from + 2];
    for (let t = 0; t < o.tries; t++) {
      const r = lo + span * draw();
      sphere(draw, xs, at);
      const x = (xs[at] = px + r * xs[at]), y = (xs[at + 1] = py + r * xs[at + 1]), z = (xs[at + 2] = pz + r * xs[at + 2]);
      if (!(x >= 0 && x < w && y >= 0 && y < h && z >= 0 && z < dep) || grid.clashes3(xs, at, min)) continue;
      this.#keep(0, true);
      return true;
    }
    return false;
  }

  /**
   * distanceFunction at `p` (a fresh array), checked: a finite number (or a numeric string, as
   * the peer's arithmetic takes one) clamped to [0, 1], or an Error naming it. Clamped, as a
   * density that overshoots a little (a distance from a corner, 1.41 at the far one) ran on the
   * peer and threw here: past 1 the peer's pairs are farther than its grid looks.
   */
  #ask(p) {
    const who = this.#o.who;
    let v;
    try {
      v = this.#o.distanceFunction(p);
    } catch (e) {
      throw new Error(`${who}: distanceFunction threw for the point [${p.join(', ')}] (${e?.message ?? show(e)}); nothing was added`, { cause: e });
    }
    const u = typeof v === 'string' && v.trim() !== '' ? Number(v) : v;
    return typeof u === 'number' && Number.isFinite(u) ? Math.min(1, Math.max(0, u))
      : fail(`${who}: distanceFunction`, `must return a number from 0 to 1 (got ${show(v)} for the point [${p.join(', ')}]). Nothing was added`);
  }

  /** Room for one more point and the candidate slot after it. */
  #room() {
    const d = this.#d;
    if ((this.#n + 2) * d > this.#xs.length) {
      const xs = new Float64Array(2 * this.#xs.length);
      xs.set(this.#xs);
      this.#xs = xs;
    }
    if (this.#values && this.#n + 1 > this.#values.length) {
      const values = new Float64Array(2 * this.#values.length);
      values.set(this.#values);
      this.#values = values;
    }
  }

  /** The point written at slot `#n` becomes point `#n`: filed, and queued if `active`. */
  #keep(v, active) {
    const i = this.#n++;
    if (this.#values) this.#values[i] = v;
    this.#grid.insert(i, this.#xs);
    if (active) this.#enqueue(i);
    return i;
  }

  #enqueue(i) {
    if (this.#tail === this.#queue.length) {
      // Slide the waiting points to the front, or grow when they fill it.
      const waiting = this.#tail - this.#head;
      if (waiting * 2 > this.#queue.length) {
        const q = new Int32Array(2 * this.#queue.length);
        q.set(this.#queue.subarray(this.#head, this.#tail));
        this.#queue = q;
      } else {
        this.#queue.copyWithin(0, this.#head, this.#tail);
      }
      this.#head = 0;
      this.#tail = waiting;
    }
    this.#queue[this.#tail++] = i;
  }
}
