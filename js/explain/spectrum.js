import { CanvasElement } from '../core/canvas-element.js';
import { axes, label, legend, ticks } from '../core/draw.js';
import { DIM } from '../core/theme.js';
import { mulberry32, Periodogram } from './maths.js';

// Of a frame, for the sums: with Chromium's own part, a frame of sums stays under 4 ms.
const BUDGET_MS = 1;

const R = 0.05; // radius on the unit square: the peak sits near 1/R = 20 cycles per side
const F = 32;
const SETS = 4;
const WHITE = '#8b949e';
const BLUE = '#48dbfb';

/** The status once the spectra are summed: sets of about `n` points. */
const said = (n) => `The average of ${SETS} random and ${SETS} Poisson-disc sets of about ${n} points each. Re-roll for new sets.`;
const SUMMING = 'Computing the spectra…';

/**
 * 7. The radially averaged power spectrum of Poisson-disc and white-noise sets on the unit
 * square. The sums take tens of ms in all (bench/figures.mjs); a (re-)roll spreads them over frames, BUDGET_MS a
 * frame, so the page never stalls on them.
 */
export class Spectrum extends CanvasElement {
  static statuses = [said(88888), SUMMING];
  static label = 'Power spectra: random points flat at 1; Poisson-disc points near 0 at low frequencies, peaking near 1 over r.';
  /** { poisson, white, n } once every set is in; null while rolling. */
  curves = null;
  #roll = 1;
  /** Sets still to sum: [periodogram, points, next point]; the sums so far. */
  #todo = [];
  #sums = null;
  #n = 0;
  constructor() {
    super();
    this.button('Re-roll', () => { this.#roll++; this.restart(); });
  }
  layout() {
    this.curves = null;
    this.#sums = { poisson: new Periodogram(F), white: new Periodogram(F) };
    this.#todo = [];
    for (let k = 0; k < SETS; k++) {
      const s = new this.Sampler({ width: 1, height: 1, radius: R, seed: this.#roll * 10 + k });
      s.fill();
      const xy = s.positions, n = s.length, rnd = mulberry32(this.#roll * 10 + k), white = new Float64Array(2 * n);
      s.free();
      for (let i = 0; i < 2 * n; i++) white[i] = rnd();
      this.#todo.push([this.#sums.poisson, xy, 0], [this.#sums.white, white, 0]);
      this.#n = n;
    }
    this.say(SUMMING);
    this.animating = true;
  }
  frame() {
    const t0 = performance.now();
    let summed = false;
    while (this.#todo.length && performance.now() - t0 < BUDGET_MS) {
      summed = true;
      const job = this.#todo[0], [p, xy, at] = job, n = xy.length / 2;
      if (at === 0) p.start();
      const to = Math.min(n, at + 8);
      p.add(xy, at, to);
      job[2] = to;
      if (to === n) { p.end(); this.#todo.shift(); }
    }
    // The curves and the chart in a frame of their own, not after a frame's worth of sums; the
    // status in the frame after that: a frame lays out and paints the status or rasters the
    // chart, never both (together they were the figure's heaviest frame, bench/figures.mjs).
    if (this.#todo.length || summed) return;
    if (!this.curves) {
      this.curves = { poisson: this.#sums.poisson.curve(), white: this.#sums.white.curve(), n: this.#n };
      return this.draw();
    }
    this.animating = false;
    this.say(said(this.#n));
  }
  draw() {
    const ctx = this.ctx, { w, h } = this.size, yMax = 2.45; // room above 2 for the legend
    this.clear();
    const box = { x: 58, y: 12, w: w - 72, h: h - 58 };
    const X = (f) => box.x + (box.w * f) / F, Y = (v) => box.y + box.h - (box.h * Math.min(v, yMax)) / yMax;
    ctx.strokeStyle = DIM;
    ctx.setLineDash([4, 4]);
    ctx.beginPath(); ctx.moveTo(box.x, Y(1)); ctx.lineTo(box.x + box.w, Y(1)); ctx.moveTo(X(1 / R), box.y); ctx.lineTo(X(1 / R), box.y + box.h); ctx.stroke();
    ctx.setLineDash([]);
    label(ctx, '1/r', X(1 / R) + 4, box.y + box.h - 6, WHITE);
    axes(ctx, { ...box, xTicks: ticks(F, w < 400 ? 3 : 6).filter((v) => v <= F), yTicks: [0, 0.5, 1, 1.5, 2], X, Y, xTitle: 'frequency (cycles per side)', yTitle: 'power' });
    if (!this.curves) return label(ctx, 'computing…', box.x + box.w / 2, box.y + box.h / 2, WHITE, 'center');
    for (const [key, colour] of [['white', WHITE], ['poisson', BLUE]]) {
      ctx.strokeStyle = colour; ctx.lineWidth = 2; ctx.beginPath();
      this.curves[key].forEach((v, f) => { if (f > 0 && Number.isFinite(v)) (f === 1 ? ctx.moveTo : ctx.lineTo).call(ctx, X(f), Y(v)); });
      ctx.stroke();
    }
    ctx.lineWidth = 1;
    legend(ctx, [[WHITE, 'random: flat at 1', 'line'], [BLUE, 'Poisson disc: a hole, then a peak just below 1/r', 'line']], box.x + 8, box.y + 4, box.w - 16);
  }
}
