import { CanvasElement } from '../core/canvas-element.js';
import { drawPoints, label, legend, legendLayout, polygon } from '../core/draw.js';
import { BG, INK, PALETTE } from '../core/theme.js';
import { voronoi } from './maths.js';

const SEAM = '#feca57';

/** The status: the tile made on a torus (`n` points, radius `r` px), or without (`close` pairs too close). */
const wrapped = (n, r) => `One tile of ${n} points made with wrap: true, repeated 3×3. No two points anywhere are closer than r = ${r.toFixed(1)} px, across the seams too.`;
const unwrapped = (close) => `The same tile made without wrap: ${close} pairs closer than r across the seams (circled), and gaps where the edges did not know about each other.`;

/**
 * 8. A texture that tiles: one Poisson-disc tile made on a torus (`wrap: true`), repeated 3×3,
 * with the Voronoi cells of the repeated points. With wrap off, the same tiling shows its
 * seams: points closer than r across them (marked) and gaps along them.
 */
export class Tiling extends CanvasElement {
  static statuses = [wrapped(8888, 88.8), unwrapped(8888)];
  static label = 'A tile of Poisson-disc points repeated three by three with its Voronoi cells: made with wrap, no seams show.';
  /** Whether the tile is made on a torus; and pairs closer than r across its seams, as drawn. */
  wrap = true;
  tooClose = 0;
  #roll = 1;
  #tile = null;
  constructor() {
    super();
    this.wrapButton = this.button('Wrap', () => { this.wrap = !this.wrap; this.restart(); });
    this.button('Re-roll', () => { this.#roll++; this.restart(); });
  }
  /** The tile, its seams and the cells of the 3×3: in slices (see the base). */
  *layout() {
    // The legend's rows above the tiles (over them it hid the top-left cells).
    const { w, h } = this.size, top = legendLayout(this.ctx, this.#legend(999), Math.min(w - 8, 320)).h + 8;
    const side = Math.floor(Math.min(w, h - top) / 3), r = Math.max(6, side / 9);
    const s = new this.Sampler({ width: side, height: side, radius: r, seed: this.#roll, wrap: this.wrap });
    s.fill();
    const one = s.positions, n = s.length;
    s.free();
    // The tile repeated 3×3; the cells of the middle tile are those of a seamless texture.
    const xy = new Float64Array(18 * n);
    for (let t = 0; t < 9; t++) for (let i = 0; i < n; i++) {
      xy[2 * (t * n + i)] = one[2 * i] + (t % 3) * side;
      xy[2 * (t * n + i) + 1] = one[2 * i + 1] + Math.floor(t / 3) * side;
    }
    // Pairs closer than r: only across seams can there be any.
    const close = [];
    for (let i = 0; i < 9 * n; i++) for (let j = i + 1; j < 9 * n; j++) {
      if ((xy[2 * i] - xy[2 * j]) ** 2 + (xy[2 * i + 1] - xy[2 * j + 1]) ** 2 < r * r) close.push(i, j);
    }
    this.tooClose = close.length / 2;
    yield;
    this.#tile = { side, top, r, n, xy, close, cells: voronoi(xy, 9 * n, 3 * side, 3 * side).cells };
    // A toggle: a fixed label, its state in aria-pressed (and its look: base.js).
    this.wrapButton.setAttribute('aria-pressed', String(this.wrap));
    this.say(this.wrap ? wrapped(n, r) : unwrapped(this.tooClose));
  }
  /** The legend's entries, with `close` pairs closer than r. */
  #legend(close) {
    return [[SEAM, 'tile borders', 'line'], ['#ff6b6b', `closer than r: ${close}`, 'ring']];
  }
  draw() {
    const ctx = this.ctx, { side, top, n, xy, close, cells } = this.#tile, { w, h } = this.size;
    this.clear();
    ctx.save();
    ctx.translate(Math.round((w - 3 * side) / 2), top + Math.round((h - top - 3 * side) / 2));
    cells.forEach((c, k) => {
      ctx.fillStyle = PALETTE[(k % n) % PALETTE.length] + '55';
      ctx.beginPath();
      polygon(ctx, c);
      ctx.fill();
      ctx.strokeStyle = BG;
      ctx.stroke();
    });
    drawPoints(ctx, xy, 0, 9 * n, INK, 1.8);
    ctx.strokeStyle = SEAM;
    ctx.setLineDash([5, 4]);
    for (let k = 1; k < 3; k++) {
      ctx.beginPath();
      ctx.moveTo(k * side, 0); ctx.lineTo(k * side, 3 * side);
      ctx.moveTo(0, k * side); ctx.lineTo(3 * side, k * side);
      ctx.stroke();
    }
    ctx.setLineDash([]);
    ctx.strokeStyle = '#ff6b6b';
    ctx.lineWidth = 2;
    for (let q = 0; q < close.length; q += 2) {
      const [i, j] = [close[q], close[q + 1]];
      ctx.beginPath();
      ctx.arc((xy[2 * i] + xy[2 * j]) / 2, (xy[2 * i + 1] + xy[2 * j + 1]) / 2, 7, 0, Math.PI * 2);
      ctx.stroke();
    }
    ctx.lineWidth = 1;
    ctx.restore();
    legend(ctx, this.#legend(this.tooClose), 4, 4, Math.min(w - 8, 320));
    if (!this.wrap) label(ctx, 'wrap off', w - 8, h - 8, '#ff6b6b', 'right');
  }
}
