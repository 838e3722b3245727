import { CanvasElement } from '../core/canvas-element.js';
import { drawEdges, drawGrid, drawPoints } from '../core/draw.js';
import { DIM, ACTIVE, OK, BAD } from '../core/theme.js';

/** 3. Bridson, step by step: grid, active list, annulus, candidates, the 5×5 window. */
export class BridsonSteps extends CanvasElement {
  static label = "Bridson's algorithm step by step: the background grid, the active points, the annulus around the active point, each candidate accepted or rejected, and the 5 by 5 block of cells checked.";
  sampler = null;
  #r = 24;
  #k = 30;
  #speed = 8;
  #carry = 0;
  constructor() {
    super();
    this.button('Step', () => this.step());
    this.playButton = this.button('Play', () => this.toggle());
    this.slider('speed', 1, 60, 1, this.#speed, (v) => (this.#speed = v));
    this.button('Reset', () => this.layout());
    this.slider('r', 10, 60, 1, this.#r, (v) => { this.#r = v; this.layout(); });
    this.slider('k', 1, 60, 1, this.#k, (v) => { this.#k = v; this.layout(); });
  }
  toggle() {
    this.animating = !this.animating;
    this.playButton.textContent = this.animating ? 'Pause' : 'Play';
    this.schedule();
  }
  dispose() {
    this.sampler?.free();
    this.sampler = null;
  }
  layout() {
    this.sampler?.free();
    const { w, h } = this.size;
    this.sampler = new this.Sampler({ width: w, height: h, radius: this.#r, tries: this.#k, seed: 3 });
    this.sampler.setTracing(true);
    this.last = null;
    this.draw();
  }
  /** One sampler step; returns its kind (0 done, 1 accepted, 2 retired). */
  step() {
    const s = this.sampler;
    const kind = s.step();
    this.last = { kind, index: s.lastIndex, active: s.traceActive, candidates: s.traceCandidates.slice() };
    this.draw();
    if (kind === 0 && this.animating) this.toggle();
    return kind;
  }
  frame(dt) {
    this.#carry += (this.#speed * dt) / 1000;
    while (this.#carry >= 1) {
      this.#carry--;
      if (this.step() === 0) break;
    }
  }
  draw() {
    const s = this.sampler, ctx = this.ctx, { w, h } = this.size, c = s.cellSize;
    this.clear();
    drawGrid(ctx, c, w, h, DIM);
    const { positions: P, parents, groups, active: act } = s.views(), n = s.length;
    drawEdges(ctx, P, parents, groups, 0, n, ['#57606a'], 1);
    drawPoints(ctx, P, 0, n, '#8b949e', 3);
    for (const i of act) drawPoints(ctx, P, i, i + 1, ACTIVE, 3.5);
    const last = this.last;
    if (last && last.active >= 0) {
      const ax = P[2 * last.active], ay = P[2 * last.active + 1], r = s.radius;
      ctx.fillStyle = 'rgba(72, 219, 251, 0.12)';
      ctx.beginPath();
      ctx.arc(ax, ay, 2 * r, 0, Math.PI * 2);
      ctx.arc(ax, ay, r, 0, Math.PI * 2, true);
      ctx.fill();
      ctx.strokeStyle = '#48dbfb';
      ctx.beginPath();
      ctx.arc(ax, ay, 5, 0, Math.PI * 2);
      ctx.stroke();
      const T = last.candidates;
      for (let t = 0; t < T.length; t += 4) {
        const [x, y, outcome, other] = [T[t], T[t + 1], T[t + 2], T[t + 3]];
        if (outcome === 2 && other >= 0) {
          ctx.strokeStyle = 'rgba(255, 107, 107, 0.6)';
          ctx.beginPath(); ctx.moveTo(x, y); ctx.lineTo(P[2 * other], P[2 * other + 1]); ctx.stroke();
        }
        drawPoints(ctx, T, t / 2, t / 2 + 1, outcome === 0 ? OK : outcome === 1 ? '#6e7681' : BAD, outcome === 0 ? 4 : 2.5);
      }
      if (T.length) {
        // The 5×5 block of cells around the last candidate's cell: where a conflict could be.
        const x = T[T.length - 4], y = T[T.length - 3];
        const ci = Math.floor(x / c), cj = Math.floor(y / c);
        ctx.strokeStyle = '#feca57';
        ctx.strokeRect((ci - 2) * c, (cj - 2) * c, 5 * c, 5 * c);
        ctx.strokeRect(ci * c, cj * c, c, c);
      }
    }
    const what = !last ? 'press Step' : last.kind === 1 ? (last.active < 0 ? `placed the first seed #${last.index}` : `accepted #${last.index} after ${last.candidates.length / 4} candidates`)
      : last.kind === 2 ? `retired #${last.index} after ${last.candidates.length / 4} misses` : 'done: saturated';
    this.say(`points ${n} · active ${act.length} · steps ${s.iterations} · ${what}`);
  }
}
