import { CanvasElement } from '../core/canvas-element.js';
import { drawPoints, label } from '../core/draw.js';
import { INK } from '../core/theme.js';
import { mulberry32 } from './maths.js';

/** 1. The same number of points, white noise left and Poisson right. */
export class RandomVsPoisson extends CanvasElement {
  static label = 'Two panels with the same number of points: on the left uniformly random points, which clump and leave gaps; on the right a Poisson-disc set, evenly spread.';
  counts = { random: 0, poisson: 0 };
  #roll = 1;
  constructor() {
    super();
    this.button('Re-roll', () => { this.#roll++; this.layout(); });
  }
  layout() {
    const { w, h } = this.size, half = w / 2 - 4;
    this.clear();
    const r = Math.max(4, Math.sqrt((half * h) / 900));
    const s = new this.Sampler({ width: half, height: h, radius: r, seed: this.#roll });
    s.fill();
    const n = s.length;
    this.ctx.save();
    this.ctx.translate(w / 2 + 4, 0);
    drawPoints(this.ctx, s.views().positions, 0, n, INK, 1.6);
    this.ctx.restore();
    const rnd = mulberry32(this.#roll), xy = new Float64Array(2 * n);
    for (let i = 0; i < 2 * n; i += 2) { xy[i] = rnd() * half; xy[i + 1] = rnd() * h; }
    drawPoints(this.ctx, xy, 0, n, INK, 1.6);
    label(this.ctx, 'random (white noise)', 8, 16);
    label(this.ctx, 'Poisson disc (blue noise)', w / 2 + 12, 16);
    this.counts = { random: n, poisson: n };
    this.say(`${n} points on each side, r = ${r.toFixed(1)} px`);
    s.free();
  }
}
