import { CanvasElement } from '../core/canvas-element.js';
import { drawEdges, drawGrid, drawPoints, legend, legendLayout, paint } from '../core/draw.js';
import { ACTIVE, BAD, BG, DIM, OK } from '../core/theme.js';

const RING = '#48dbfb';
const WINDOW = '#b392f0';
const SEED = 3;
/** Where the figure opens, as a share of the run: a square part grown, its active front showing. */
const OPEN_AT = 0.3;
const RETIRED = '#8b949e';
/** The faint exclusion discs of radius r around the points that can block a candidate. */
const DISC = 'rgba(230, 237, 243, 0.45)';
/** The legend's entries (the grey of retired points too: a dot no legend named). */
const LEGEND = [[ACTIVE, 'active'], [RETIRED, 'retired'], [RING, 'ring r to 2r', 'ring'], [DISC, 'exclusion disc r', 'ring'], [OK, 'accepted'], [BAD, 'rejected'], [WINDOW, 'cells checked', 'box']];
/** The legend's type, in CSS px: at least 14 so a phone reads it. */
const LEGEND_PX = 14;

/** The status: step `t` of `total`, `n` points, `a` active, and what the step did (below). */
const said = (t, total, n, a, what) => `Step ${t} of ${total}: ${n} points, ${a} active. ${what}`;
const accepted = (tried, k, index) => `Accepted candidate ${tried} of at most ${k} as point ${index}.`;
const retired = (tried, index) => `All ${tried} candidates were too close: point ${index} retires.`;
const DONE = 'Done: no active point is left, the square is full.';

/**
 * 4. Bridson, step by step: the grid, the active list, the annulus, each candidate and the
 * block of cells it is checked against. Steps go forward and back, or scrub the timeline: the
 * sampler is deterministic for its seed, so going back is replaying from the start to step t.
 */
export class BridsonSteps extends CanvasElement {
  // k is at most 60 (its slider).
  static statuses = [DONE, accepted(88, 88, 88888), retired(88, 88888)].map((what) => said(888888, 888888, 88888, 88888, what));
  static label = "Bridson's algorithm step by step: active points, the ring r to 2r around the chosen one, its candidates accepted or rejected, and the cells checked.";
  sampler = null;
  /** Steps in the whole run (saturation), counted once per layout. */
  total = 0;
  last = null;
  #r = 24;
  #k = 30;
  #speed = 8;
  #carry = 0;
  /**
   * What stays from step to step, drawn once into a bitmap of the canvas's size: the grid, the
   * tree's edges and every point's dot, with the points of each new step added on top. A frame
   * copies it and draws the step's own marks over it. (Redrawing all of it every step was most
   * of a frame's main-thread time at 60 steps/s: Chromium rasters canvas paths there when it
   * has no GPU.) Rebuilt when the sampler, the canvas or its transform changes.
   */
  #base = null;
  /**
   * The legend's band above the square, in figure px: the square is sampled below it, so the
   * legend never covers the drawing (wrapped over the square on a phone, it hid the chosen point
   * and the 5×5 block).
   */
  top = 0;
  constructor() {
    super();
    this.backButton = this.button('Back', () => this.seek(this.sampler.iterations - 1));
    this.button('Step', () => this.step());
    this.playButton();
    this.button('Reset', () => this.restart());
    this.timeline = this.slider('step', 0, 9999, 1, 0, (t) => this.seek(t), true);
    this.slider('steps/s', 1, 60, 1, this.#speed, (v) => (this.#speed = v));
    this.slider('r', 10, 60, 1, this.#r, (v) => { this.#r = v; this.restart(); });
    this.slider('k', 1, 60, 1, this.#k, (v) => { this.#k = v; this.restart(); });
    this.animating = false;
  }
  dispose() {
    this.sampler?.free();
    this.sampler = null;
    this.#base = null;
  }
  #fresh() {
    const { w, h } = this.size;
    return new this.Sampler({ width: w, height: h - this.top, radius: this.#r, tries: this.#k, seed: SEED });
  }
  /** The run's length, then the opening step: in slices (see the base). */
  *layout() {
    this.top = legendLayout(this.ctx, LEGEND, this.size.w - 8, LEGEND_PX).h + 8;
    // A sampler of another size (a Reset after a resize) is not replayed: a fresh one.
    this.sampler?.free();
    this.sampler = null;
    const probe = this.#fresh();
    probe.fill();
    this.total = probe.iterations;
    probe.free();
    this.timeline.max = String(this.total);
    yield;
    // Not an empty square: partway, with a step's candidates on it (Reset and the timeline
    // reach step 0). The base draws it (in a task of its own, the first time).
    this.#advance(Math.round(OPEN_AT * this.total));
    this.#report();
  }
  /** A new shape (a phone turned): the same share of the run, in a square of the new shape. */
  reshape() {
    const at = this.sampler.iterations / this.total;
    super.reshape();
    this.seek(at * this.total);
  }
  /** Go to step `t` (0 to total): forward by stepping, back by replaying from the start. */
  seek(t) {
    this.#advance(t);
    this.draw();
    this.#report();
  }
  #advance(t) {
    t = Math.max(0, Math.min(this.total, Math.round(t)));
    if (!this.sampler || t < this.sampler.iterations) {
      this.sampler?.free();
      this.sampler = this.#fresh();
      this.sampler.setTracing(true);
      this.last = null;
    }
    while (this.sampler.iterations < t && this.#one() !== 0);
  }
  #one() {
    const s = this.sampler, kind = s.step();
    this.last = { kind, index: s.lastIndex, active: s.traceActive, candidates: s.traceCandidates };
    return kind;
  }
  /** One sampler step; returns its kind (0 done, 1 accepted, 2 retired). */
  step() {
    const kind = this.#one();
    this.draw();
    this.#report();
    if (kind === 0 && this.animating) this.animating = false;
    return kind;
  }
  frame(dt) {
    this.#carry += (this.#speed * dt) / 1000;
    let kind = -1;
    while (this.#carry >= 1) {
      this.#carry--;
      if ((kind = this.#one()) === 0) break;
    }
    if (kind < 0) return;
    this.draw();
    this.#report();
    if (kind === 0) this.animating = false;
  }
  draw() {
    const s = this.sampler, ctx = this.ctx, { w } = this.size, c = s.cellSize;
    const { positions: P, parents, groups, active: act } = s.views(), n = s.length;
    this.#drawBase(P, parents, groups, n);
    ctx.save();
    ctx.translate(0, this.top);
    // The step's marks stay in the square (a block of cells at its top edge would reach into
    // the legend's band).
    ctx.beginPath();
    ctx.rect(0, 0, w, this.size.h - this.top);
    ctx.clip();
    // One path for all of them: a fill per point was a fill call per active point a frame.
    drawPoints(ctx, P, 0, act.length, ACTIVE, 3.5, act);
    const last = this.last;
    if (last && last.active >= 0) {
      const ax = P[2 * last.active], ay = P[2 * last.active + 1], r = s.radius;
      this.#discs(P, n, ax, ay, r);
      ctx.fillStyle = 'rgba(72, 219, 251, 0.12)';
      ctx.beginPath();
      ctx.arc(ax, ay, 2 * r, 0, Math.PI * 2);
      ctx.arc(ax, ay, r, 0, Math.PI * 2, true);
      ctx.fill();
      ctx.strokeStyle = RING;
      ctx.lineWidth = 1.5;
      ctx.beginPath();
      ctx.arc(ax, ay, 6, 0, Math.PI * 2);
      ctx.stroke();
      const T = last.candidates;
      // T holds 4 numbers a candidate (x, y, outcome, other): candidate t/4 is "point" t/2 of T
      // read 2 at a time. One path for the lines to the points that blocked candidates, one a
      // kind of dot (a path and a fill a candidate was 30 fills a frame at k = 30).
      const kinds = [[], [], []];
      ctx.strokeStyle = 'rgba(255, 107, 107, 0.6)';
      ctx.beginPath();
      for (let t = 0; t < T.length; t += 4) {
        const outcome = T[t + 2], other = T[t + 3];
        if (outcome === 2 && other >= 0) { ctx.moveTo(T[t], T[t + 1]); ctx.lineTo(P[2 * other], P[2 * other + 1]); }
        kinds[Math.min(2, outcome)].push(t / 2);
      }
      ctx.stroke();
      // The accepted one last, on top.
      for (const outcome of [1, 2, 0]) drawPoints(ctx, T, 0, kinds[outcome].length, outcome === 0 ? OK : outcome === 1 ? '#6e7681' : BAD, outcome === 0 ? 4.5 : 2.5, kinds[outcome]);
      if (T.length) {
        // The last candidate's cell, the 5×5 block around it where a conflict could be, and the
        // 4×4 part of it that can hold one given which quarter of its cell the candidate is in
        // (the grid reads those 16 cells: see src/grid.rs).
        const x = T[T.length - 4], y = T[T.length - 3];
        const ci = Math.floor(x / c), cj = Math.floor(y / c);
        const qi = x / c - ci < 0.5 ? -2 : -1, qj = y / c - cj < 0.5 ? -2 : -1;
        ctx.strokeStyle = WINDOW;
        ctx.lineWidth = 1;
        ctx.setLineDash([4, 3]);
        ctx.strokeRect((ci - 2) * c, (cj - 2) * c, 5 * c, 5 * c);
        ctx.setLineDash([]);
        ctx.lineWidth = 2;
        ctx.strokeRect((ci + qi) * c, (cj + qj) * c, 4 * c, 4 * c);
        ctx.fillStyle = 'rgba(179, 146, 240, 0.25)';
        ctx.fillRect(ci * c, cj * c, c, c);
        ctx.lineWidth = 1;
      }
    }
    ctx.restore();
    legend(ctx, LEGEND, 4, 4, w - 8, LEGEND_PX);
  }
  /**
   * The exclusion disc of radius r of every point that can block a candidate of the active point
   * at (ax, ay): one within 3r (a candidate lies within 2r, and is blocked within r of a point).
   */
  #discs(P, n, ax, ay, r) {
    const ctx = this.ctx, near = 9 * r * r;
    ctx.strokeStyle = DISC;
    ctx.lineWidth = 1;
    ctx.beginPath();
    for (let i = 0; i < n; i++) {
      const x = P[2 * i], y = P[2 * i + 1], dx = x - ax, dy = y - ay;
      if (dx * dx + dy * dy > near) continue;
      ctx.moveTo(x + r, y);
      ctx.arc(x, y, r, 0, Math.PI * 2);
    }
    ctx.stroke();
  }
  /** Bring the base bitmap (see `#base`) up to `n` points, and copy it onto the canvas. */
  #drawBase(P, parents, groups, n) {
    const { width, height } = this.canvas, t = this.ctx.getTransform();
    const key = `${width}x${height} ${t.a} ${t.d} ${t.e} ${t.f}`;
    let b = this.#base;
    if (!b || b.key !== key || b.sampler !== this.sampler || n < b.n) {
      const bitmap = b && b.width === width && b.height === height ? b.bitmap
        : typeof OffscreenCanvas === 'function' ? new OffscreenCanvas(width, height) : Object.assign(document.createElement('canvas'), { width, height });
      const bctx = bitmap.getContext('2d');
      bctx.setTransform(1, 0, 0, 1, 0, 0);
      paint(bctx, width, height, BG);
      bctx.setTransform(t);
      bctx.translate(0, this.top);
      drawGrid(bctx, this.sampler.cellSize, this.size.w, this.size.h - this.top, DIM);
      b = this.#base = { key, bitmap, ctx: bctx, width, height, sampler: this.sampler, n: 0 };
    }
    if (n > b.n) {
      drawEdges(b.ctx, P, parents, groups, b.n, n, ['#57606a'], 1);
      // The new points' dots, and their parents' again, over the new edges (edges lie under
      // every dot, as when all of it was drawn at once).
      const ids = [];
      for (let i = b.n; i < n; i++) { ids.push(i); if (parents[i] >= 0 && parents[i] < b.n) ids.push(parents[i]); }
      drawPoints(b.ctx, P, 0, ids.length, RETIRED, 3, ids);
      b.n = n;
    }
    this.ctx.save();
    this.ctx.setTransform(1, 0, 0, 1, 0, 0);
    this.ctx.drawImage(b.bitmap, 0, 0);
    this.ctx.restore();
  }
  #report() {
    const s = this.sampler, last = this.last, n = s.length, a = s.views().active.length, t = s.iterations;
    this.backButton.disabled = t === 0;
    const tried = last ? last.candidates.length / 4 : 0;
    const what = !last ? 'Press Step, or Play.' : last.kind === 0 ? DONE
      : last.active < 0 ? `Step 1 places the first seed, at random.`
        : last.kind === 1 ? accepted(tried, s.tries, last.index) : retired(tried, last.index);
    // The timeline moves with the status: twice a second while playing, as a video's scrubber
    // moves on its `timeupdate` (a thumb moved every frame was a layout and a paint every frame).
    this.say(said(t, this.total, n, a, what), () => this.setSlider(this.timeline, t));
  }
}
