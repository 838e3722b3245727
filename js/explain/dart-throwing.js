import { CanvasElement } from '../core/canvas-element.js';
import { axes, drawPoints, label, legend, legendLayout, ticks } from '../core/draw.js';
import { BAD, DIM, INK, OK } from '../core/theme.js';
import { mulberry32 } from './maths.js';

/** Darts a second: constant, so the points a second fall as the misses rise, and you see it. */
const DARTS_PER_S = 90;
/** A miss stays on screen this long, fading. */
const MISS_MS = 900;
/** The rejection rate is over the last WINDOW darts. */
const WINDOW = 100;

/** The status: the darts so far (thrown, kept, % of the last WINDOW missed, tests), and Bridson's run. */
const said = (darts, kept, missed, tests, points, candidates) => `${darts} darts, ${kept} kept, ${missed.toFixed(0)}% of the last ${WINDOW} missed; ${tests} distance tests. ` +
  `Bridson fills this square with ${points} points after ${candidates} candidates, each tested against the points of at most 16 cells.`;
/** The chart's legend, above it: inside, the lines near 100 % ran under it. */
const LEGEND = [[BAD, `rejected (last ${WINDOW})`, 'line'], [OK, "points kept ÷ Bridson's", 'line']];

/** Said after the status under reduced motion, until Play asks for the motion. */
const STILL = ' Motion is reduced, so it is shown finished; Play throws it dart by dart, Restart throws another set.';

/**
 * 2. Dart throwing, live: a random dart, tested against every point so far, kept if it is at
 * least r clear. Misses flash red; beside it, the rejection rate and the points so far (as a
 * share of what Bridson places in the same square) against the darts thrown.
 */
export class DartThrowing extends CanvasElement {
  // At most 100 darts a point Bridson places (`frame` stops there), each tested against all kept.
  static statuses = [said(888888, 8888, 100, 888888888, 8888, 888888)];
  static label = 'Dart throwing: darts closer than r to a kept point are rejected, more often as the square fills; a chart plots the rejection rate.';
  stats = { attempts: 0, accepted: 0, checks: 0 };
  bridson = null;
  /** The curve: [darts, rejection rate, points / Bridson's] every 20 darts. */
  curve = [];
  /** The kept darts, flat: [x0, y0, x1, y1, ...]. */
  #pts = [];
  #misses = [];
  #recent = [];
  #rnd = null;
  #r = 10;
  #carry = 0;
  #box = null;
  /** Which set of darts: Restart throws another. */
  #round = 0;
  /** Play was pressed under reduced motion: the reader asked to watch, so the sets play. */
  #watch = false;
  #play;
  constructor() {
    super();
    this.#play = this.playButton();
    this.button('Restart', () => { this.#round++; this.restart(); });
  }
  /** The square, Bridson's cost for it, and under reduced motion the end state: in slices (see the base). */
  *layout() {
    const { w, h } = this.size;
    // The square on the left (or the top, on a tall figure), the chart in the rest.
    const wide = w >= h * 1.3, side = Math.floor(wide ? Math.min(h, w * 0.5) : Math.min(w, h * 0.5));
    // On a tall figure the square is centred above the chart (flush left it left half the width empty).
    const box = wide ? { side, sx: 0, cx: side + 70, cy: 12, cw: w - side - 82, ch: h - 52 } : { side, sx: Math.floor((w - side) / 2), cx: 58, cy: side + 14, cw: w - 70, ch: h - side - 58 };
    // The legend takes the chart's top rows: the chart starts below it.
    const top = legendLayout(this.ctx, LEGEND, box.cw).h + 6;
    this.#box = { ...box, ly: box.cy, cy: box.cy + top, ch: box.ch - top };
    this.#r = Math.max(5, side / 24);
    this.#pts = [];
    this.#misses = [];
    this.#recent = [];
    this.curve = [[0, 0, 0]];
    this.#rnd = mulberry32(7 + this.#round);
    this.stats = { attempts: 0, accepted: 0, checks: 0 };
    // Bridson's cost for the same square and radius, from its own traced steps.
    const s = new this.Sampler({ width: side, height: side, radius: this.#r, seed: 1 });
    s.setTracing(true);
    let candidates = 0;
    try {
      for (let n = 1; s.step() !== 0; n++) {
        candidates += s.traceCandidates.length / 4;
        if (n % 100 === 0) yield;
      }
      this.bridson = { points: s.length, iterations: s.iterations, candidates };
    } finally {
      // Also when the layout is dropped part-way (a Restart, the figure removed: the base ends it).
      s.free();
    }
    // Reduced motion: the end state at once, the still picture that teaches (the square as full
    // as darts get it, the last misses, the whole curve), rather than an empty square.
    if (this.reduced && !this.#watch) {
      for (let n = 1; !this.spent; n++) {
        this.throw();
        if (n % 500 === 0) yield;
      }
      this.#misses = this.#misses.slice(-60);
    }
    this.animating = !this.reduced || this.#watch;
    this.#report();
  }
  /**
   * A new shape (a phone turned): a new square, thrown at once to as many darts a Bridson point
   * as the old had, so the reader sees the same stage of the run (was: it started over).
   */
  reshape() {
    const share = this.bridson ? this.stats.attempts / this.bridson.points : 0;
    super.reshape();
    if (!this.bridson || !share) return;
    const darts = Math.round(share * this.bridson.points);
    while (this.stats.attempts < darts && !this.spent) this.throw();
    // The misses of the last moment only: the rest would all flash at once.
    this.#misses = this.#misses.slice(-Math.round(DARTS_PER_S * MISS_MS / 1000));
    // (Paused, it stays paused: the base sees to that.)
    if (this.spent) this.animating = false;
    this.draw();
    this.#report();
  }
  /** Throw one dart; true if kept. */
  throw() {
    const side = this.#box.side, r2 = this.#r * this.#r, x = this.#rnd() * side, y = this.#rnd() * side;
    let ok = true;
    const P = this.#pts;
    for (let i = 0; i < P.length; i += 2) {
      this.stats.checks++;
      if ((P[i] - x) ** 2 + (P[i + 1] - y) ** 2 < r2) { ok = false; break; }
    }
    this.stats.attempts++;
    this.#recent.push(ok);
    if (this.#recent.length > WINDOW) this.#recent.shift();
    if (ok) { this.#pts.push(x, y); this.stats.accepted++; } else this.#misses.push([x, y, performance.now()]);
    if (this.stats.attempts % 20 === 0) this.curve.push([this.stats.attempts, this.rejectionRate, this.stats.accepted / this.bridson.points]);
    return ok;
  }
  frame(dt) {
    // Play on the finished square of reduced motion: the reader asked for the motion; a new set
    // thrown dart by dart.
    if (this.reduced && !this.#watch) {
      this.#watch = true;
      return this.restart();
    }
    this.#carry += (DARTS_PER_S * dt) / 1000;
    while (this.#carry >= 1) { this.#carry--; this.throw(); }
    const now = performance.now();
    while (this.#misses.length && now - this.#misses[0][2] > MISS_MS) this.#misses.shift();
    if (this.spent) this.animating = false;
    this.draw();
    this.#report();
  }
  /** Nearly every dart misses: it has stopped being worth watching. */
  get spent() {
    const st = this.stats, most = this.bridson.points;
    return (this.rejectionRate >= 0.99 && st.attempts > 20 * most) || st.attempts > 100 * most;
  }
  /** Share of the last WINDOW darts that missed. */
  get rejectionRate() {
    return this.#recent.length ? this.#recent.filter((ok) => !ok).length / this.#recent.length : 0;
  }
  draw() {
    const ctx = this.ctx, { side, sx, cx, cy, cw, ch, ly } = this.#box, now = performance.now();
    this.clear();
    ctx.save();
    ctx.translate(sx, 0);
    ctx.strokeStyle = DIM;
    ctx.strokeRect(0.5, 0.5, side - 1, side - 1);
    drawPoints(ctx, this.#pts, 0, this.#pts.length / 2, INK, 2);
    for (const [x, y, t] of this.#misses) {
      ctx.globalAlpha = this.reduced ? 0.7 : Math.max(0, 1 - (now - t) / MISS_MS);
      ctx.strokeStyle = BAD;
      ctx.lineWidth = 1.5;
      ctx.beginPath(); ctx.moveTo(x - 4, y - 4); ctx.lineTo(x + 4, y + 4); ctx.moveTo(x + 4, y - 4); ctx.lineTo(x - 4, y + 4); ctx.stroke();
    }
    ctx.globalAlpha = 1;
    if (!this.stats.attempts) label(ctx, 'press Play', side / 2, side / 2, '#8b949e', 'center');
    ctx.restore();
    // The chart: darts thrown (x) against two shares (y, 0 to 100 %).
    const xMax = Math.max(200, this.curve.at(-1)[0]), xt = ticks(xMax, cw < 200 ? 2 : 4);
    const X = (v) => cx + (cw * v) / xt.at(-1), Y = (v) => cy + ch - ch * v;
    axes(ctx, { x: cx, y: cy, w: cw, h: ch, xTicks: xt, yTicks: [0, 0.5, 1], X, Y, xTitle: 'darts thrown', yTitle: 'share', yFmt: (v) => `${100 * v}%` });
    for (const [k, colour] of [[1, BAD], [2, OK]]) {
      ctx.strokeStyle = colour;
      ctx.lineWidth = 2;
      ctx.beginPath();
      this.curve.forEach((p, i) => (i ? ctx.lineTo(X(p[0]), Y(p[k])) : ctx.moveTo(X(p[0]), Y(p[k]))));
      ctx.stroke();
    }
    ctx.lineWidth = 1;
    legend(ctx, LEGEND, cx, ly, cw);
  }
  #report() {
    const b = this.bridson, st = this.stats;
    // Once nearly every dart misses there is nothing left to play: Restart throws a new set
    // (under reduced motion, until Play is pressed, Play throws one to watch).
    const still = this.reduced && !this.#watch;
    this.#play.disabled = this.spent && !still;
    this.say(said(st.attempts, st.accepted, 100 * this.rejectionRate, st.checks, b.points, b.candidates) + (still ? STILL : ''));
  }
}
