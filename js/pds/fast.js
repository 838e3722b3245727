// The JS engine of poisson-tree/f2d: fast-2d-poisson-disk-sampling 1.0.3's algorithm and
// meaning, for what the wasm core cannot hold (a point closer than r, placed by addPoint or
// addRandomPoint; a shape past its cell cap: pds/wasm.js `Run`). Written from the peer's
// documented behaviour, not its code:
//   - each point to grow from keeps a heading and a count of tries spent; a step picks one
//     uniformly, and on its first try turns the heading by up to ±120°;
//   - candidates sit at r + ε in the heading's direction, the heading turning by 2π/tries a
//     miss; a hit is the new point (its heading the direction it grew in), and sends the
//     parent's heading on by 60° and a random part of one turn, spending a sixth of its tries;
//   - a point with its tries spent is dropped (the last one takes its place).
// A new point's heading, from addPoint or addRandomPoint, is random.
import { epsilon } from './check.js';
import { Grid } from './grid.js';

const TAU = 2 * Math.PI, SIXTY = Math.PI / 3;

export class Fast {
  #o;
  #draw;
  #xs = new Float64Array(128);
  #n = 0;
  #grid;
  /** The points to grow from, and each point's heading and tries spent. */
  #active = new Int32Array(64);
  #live = 0;
  #heading = new Float64Array(64);
  /** Each point's parent, -1 for one added: a candidate's first test (a third of its circle is within r of it). */
  #parent = new Int32Array(64);
  #spent = new Int32Array(64);
  #reach;
  #turn;
  #onHit;
  #skip;

  /** For checked options `o` (check.js, f2dOptions) and a checked generator. */
  constructor(o, draw) {
    this.#o = o;
    this.#draw = draw;
    this.#grid = new Grid(o.shape, o.radius * Math.SQRT1_2, o.who);
    this.#reach = o.radius + epsilon(o.shape, o.radius);
    this.#turn = TAU / o.tries;
    // A hit turns the parent past 60° (and a hair, so the sixth of the tries it spends is a
    // whole count that covers the 60°).
    this.#onHit = SIXTY + 2e-14;
    this.#skip = Math.ceil(this.#onHit / this.#turn);
  }

  get length() { return this.#n; }

  /** Add `[x, y]` (in the shape) with no distance check, heading random, to grow from. */
  add(p) {
    this.#room();
    this.#xs[2 * this.#n] = p[0];
    this.#xs[2 * this.#n + 1] = p[1];
    this.#keep(TAU * this.#draw(), -1);
  }

  /**
   * Take over the core's run: its points `xy` (`[x0, y0, x1, …]`), the indices of those still
   * `active`, and each point's parent (-1 for none). The core keeps its walks to itself, so an
   * active point starts afresh: its heading the way it grew (random for a seed), no tries spent.
   */
  restore(xy, active, parents) {
    for (let i = 0; i < xy.length; i += 2) {
      this.#room();
      const x = (this.#xs[2 * this.#n] = xy[i]), y = (this.#xs[2 * this.#n + 1] = xy[i + 1]), g = parents[i >> 1];
      this.#keep(g >= 0 ? Math.atan2(y - xy[2 * g + 1], x - xy[2 * g]) : TAU * this.#draw(), g);
    }
    this.#live = 0;
    for (const i of active) this.#active[this.#live++] = i;
  }

  /** A new point, `[x, y]`, or null once nothing can grow. */
  next() {
    const w = this.#o.shape[0], h = this.#o.shape[1], tries = this.#o.tries, R = this.#reach;
    this.#room();
    const xs = this.#xs, at = 2 * this.#n;
    while (this.#live > 0) {
      const k = Math.floor(this.#live * this.#draw()), p = this.#active[k];
      let a = this.#heading[p], t = this.#spent[p];
      const g = this.#parent[p], gx = g >= 0 ? xs[2 * g] : Infinity, gy = g >= 0 ? xs[2 * g + 1] : Infinity, rr = this.#o.radius ** 2;
      if (t === 0) a += (this.#draw() - 0.5) * 4 * SIXTY;
      for (; t < tries; t++, a += this.#turn) {
        const x = xs[2 * p] + Math.cos(a) * R, y = xs[2 * p + 1] + Math.sin(a) * R;
        if (!(x >= 0 && x < w && y >= 0 && y < h) || (x - gx) ** 2 + (y - gy) ** 2 < rr) continue;
        xs[at] = x;
        xs[at + 1] = y;
        if (this.#grid.clashes(xs, at, this.#o.radius)) continue;
        this.#heading[p] = a + this.#onHit + this.#draw() * this.#turn;
        this.#spent[p] = t + this.#skip;
        this.#keep(a, p);
        return [x, y];
      }
      this.#active[k] = this.#active[--this.#live];
    }
    return null;
  }

  /** Forget every point. */
  reset() {
    this.#n = this.#live = 0;
    this.#grid.clear();
  }

  #room() {
    if (2 * (this.#n + 2) > this.#xs.length) {
      const xs = new Float64Array(2 * this.#xs.length);
      xs.set(this.#xs);
      this.#xs = xs;
    }
    if (this.#n + 1 > this.#heading.length) {
      const grow = (a) => {
        const b = new a.constructor(2 * a.length);
        b.set(a);
        return b;
      };
      this.#heading = grow(this.#heading);
      this.#spent = grow(this.#spent);
      this.#parent = grow(this.#parent);
      this.#active = grow(this.#active);
    }
  }

  /** The point at slot `#n` becomes point `#n`, filed and active with heading `a`, grown from `parent`. */
  #keep(a, parent) {
    const i = this.#n++;
    this.#parent[i] = parent;
    this.#grid.insert(i, this.#xs);
    this.#heading[i] = a;
    this.#spent[i] = 0;
    this.#active[this.#live++] = i;
  }
}
