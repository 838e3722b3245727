import { CanvasElement } from '../core/canvas-element.js';
import { drawPoints, title, TITLE_H } from '../core/draw.js';
import { DIM, INK } from '../core/theme.js';
import { mulberry32 } from './maths.js';

/** The status: `n` points a panel, at radius `r` px. */
const said = (n, r) => `${n} points in each panel. On the right no two are closer than r = ${r.toFixed(1)} px.`;

/** 1. The same number of points, white noise left and Poisson right. */
export class RandomVsPoisson extends CanvasElement {
  static statuses = [said(88888, 88.8)];
  static label = 'The same number of points twice: uniformly random points clump and leave gaps; a Poisson-disc set is even.';
  counts = { random: 0, poisson: 0 };
  #roll = 1;
  #sets = null;
  constructor() {
    super();
    this.button('Re-roll', () => { this.#roll++; this.restart(); });
  }
  layout() {
    // The panels start under their titles' band (a title over the dots hid some of them).
    const { w } = this.size, h = this.size.h - TITLE_H, half = w / 2 - 4;
    const r = Math.max(4, Math.sqrt((half * h) / 900));
    const s = new this.Sampler({ width: half, height: h, radius: r, seed: this.#roll });
    s.fill();
    const n = s.length, poisson = s.positions;
    s.free();
    const rnd = mulberry32(this.#roll), random = new Float64Array(2 * n);
    for (let i = 0; i < 2 * n; i += 2) { random[i] = rnd() * half; random[i + 1] = rnd() * h; }
    this.#sets = { half, r, n, poisson, random };
    this.counts = { random: n, poisson: n };
    this.say(said(n, r));
  }
  draw() {
    const { w } = this.size, h = this.size.h - TITLE_H, { half, n, poisson, random } = this.#sets, ctx = this.ctx;
    this.clear();
    ctx.save();
    ctx.translate(0, TITLE_H);
    ctx.strokeStyle = DIM;
    ctx.strokeRect(0.5, 0.5, half - 1, h - 1);
    ctx.strokeRect(w / 2 + 4.5, 0.5, half - 1, h - 1);
    drawPoints(ctx, random, 0, n, INK, 1.6);
    ctx.save();
    ctx.translate(w / 2 + 4, 0);
    drawPoints(ctx, poisson, 0, n, INK, 1.6);
    ctx.restore();
    ctx.restore();
    title(ctx, 'random: white noise', 0, half);
    title(ctx, 'Poisson disc: blue noise', w / 2 + 4, half);
  }
}
