import { CanvasElement } from '../core/canvas-element.js';
import { drawGrid, drawPoints, label, legend } from '../core/draw.js';
import { ACTIVE, BAD, DIM, INK } from '../core/theme.js';
import { onTap } from '../core/tap.js';

const DISC = '#48dbfb';
/** The hint under the legend: for a mouse or pen, and for a finger (pointer: coarse). */
const HINT = ['click the cell, or move the pointer over it', 'tap the cell to place the point'];

/** The status: how far the cell's farthest spot is, in units of r. */
const said = (far) => `The farthest spot of the cell is ${far.toFixed(2)} r from the point: never more than r, so no second point can share the cell.`;

/**
 * 3. Why the cells are r/√2 wide: a cell's diagonal is then exactly r, so a point anywhere in a
 * cell is within r of every spot of it and no second point fits. A point wanders through the
 * middle cell (or follows the pointer); its disc of radius r always covers the whole cell, and
 * the farthest spot of the cell from it is at most r away.
 *
 *        r/√2
 *      +------+        diagonal² = 2 (r/√2)² = r²
 *      |    / |
 *      |  /r  |  r/√2
 *      |/     |
 *      +------+
 */
export class GridCell extends CanvasElement {
  static statuses = [said(0.88)];
  static label = 'A grid cell r over root 2 wide: its diagonal is r, so the disc of radius r around a point in it covers the whole cell.';
  /** The point, in units of the cell from its top-left corner (0 to 1 on each axis). */
  point = [0.3, 0.35];
  /** The farthest spot of the cell from the point, in units of r (≤ 1). */
  farthest = 0;
  #t = 0;
  #follow = false;
  /** The distance the status shows (the legend says the same, though the point moves on). */
  #said = 0;
  #geo = null;
  constructor() {
    super();
    this.playButton();
    // A mouse (or a hovering pen) moves the point by hovering; a tap or click places it (a swipe
    // that starts a scroll does not: tap.js).
    this.canvas.addEventListener('pointermove', (e) => e.pointerType !== 'touch' && this.#pointer(e));
    onTap(this.canvas, (e) => this.#pointer(e));
    this.canvas.addEventListener('pointerleave', () => { this.#follow = false; });
  }
  layout() {
    const { w, h } = this.size, wide = w >= h * 1.4;
    // The 5×5 block around the middle cell, on the left (or the top when the figure is narrow).
    const c = Math.floor(Math.min(wide ? h / 5.2 : w / 5.2, wide ? (w * 0.5) / 5.2 : (h * 0.6) / 5.2));
    if (c < 6) throw new Error(`a ${w}x${h} figure leaves cells of ${c} px: too small to show`);
    this.#geo = { c, x0: Math.round(wide ? c * 0.2 : (w - 5 * c) / 2), y0: Math.round(wide ? (h - 5 * c) / 2 : c * 0.2), wide };
    this.animating = !this.reduced;
    this.#measure();
  }
  #pointer(e) {
    const [x, y] = this.at(e), { c, x0, y0 } = this.#geo;
    const u = (x - x0) / c - 2, v = (y - y0) / c - 2;
    if (u < -0.5 || u > 1.5 || v < -0.5 || v > 1.5) return;
    // A mouse (or a hovering pen) holds the point while it is over the cell. A finger lifts as
    // soon as it taps, and the point would be gone along its path at once: a tap pauses the
    // figure instead, and Play lets the point move on.
    if (e.pointerType === 'touch') this.animating = false;
    else this.#follow = true;
    this.point = [Math.min(1, Math.max(0, u)), Math.min(1, Math.max(0, v))];
    this.#measure();
    this.draw();
  }
  frame(dt) {
    if (this.#follow) return;
    this.#t += dt / 1000;
    this.point = [0.5 + 0.45 * Math.sin(this.#t * 0.9), 0.5 + 0.45 * Math.sin(this.#t * 1.3 + 1)];
    this.#measure();
    this.draw();
  }
  /** The middle cell, in figure coordinates: top-left corner and side. */
  get cell() {
    const { c, x0, y0 } = this.#geo;
    return { x: x0 + 2 * c, y: y0 + 2 * c, size: c };
  }
  #measure() {
    const [u, v] = this.point;
    // In units of the cell the farthest corner is at hypot(max(u, 1-u), max(v, 1-v)); r = √2 cells.
    this.farthest = Math.hypot(Math.max(u, 1 - u), Math.max(v, 1 - v)) / Math.SQRT2;
    const far = this.farthest;
    this.say(said(far), () => (this.#said = far));
  }
  draw() {
    const ctx = this.ctx, { w, h } = this.size, { c, x0, y0, wide } = this.#geo, r = c * Math.SQRT2;
    this.clear();
    ctx.save();
    ctx.translate(x0, y0);
    drawGrid(ctx, c, 5 * c + 0.5, 5 * c + 0.5, DIM);
    ctx.fillStyle = 'rgba(254, 202, 87, 0.12)';
    ctx.fillRect(2 * c, 2 * c, c, c);
    const [u, v] = this.point, px = (2 + u) * c, py = (2 + v) * c;
    ctx.fillStyle = 'rgba(72, 219, 251, 0.14)';
    ctx.strokeStyle = DISC;
    ctx.beginPath();
    ctx.arc(px, py, r, 0, Math.PI * 2);
    ctx.fill();
    ctx.stroke();
    // The diagonal, labelled r, and a side, labelled r/√2.
    ctx.strokeStyle = ACTIVE;
    ctx.lineWidth = 2;
    ctx.beginPath(); ctx.moveTo(2 * c, 3 * c); ctx.lineTo(3 * c, 2 * c); ctx.stroke();
    ctx.strokeRect(2 * c, 2 * c, c, c);
    label(ctx, 'r', 2.5 * c + 6, 2.5 * c + 10, ACTIVE, 'left', 15);
    label(ctx, 'r/√2', 2.5 * c, 3 * c + 17, ACTIVE, 'center', 14);
    // The farthest spot of the cell.
    const fx = (u < 0.5 ? 3 : 2) * c, fy = (v < 0.5 ? 3 : 2) * c;
    ctx.strokeStyle = BAD;
    ctx.beginPath(); ctx.moveTo(px, py); ctx.lineTo(fx, fy); ctx.stroke();
    ctx.lineWidth = 1;
    drawPoints(ctx, [px, py], 0, 1, INK, 4);
    ctx.restore();
    let [x, y, width] = wide ? [x0 + 5.5 * c, 8, w - x0 - 5.5 * c - 4] : [8, y0 + 5.25 * c, w - 16];
    for (const entry of [[ACTIVE, 'side r/√2, so the diagonal is r', 'line'], [DISC, 'within r of the point: the whole cell', 'ring'],
      [BAD, `farthest spot: ${this.#said.toFixed(2)} r, never over r`, 'line']]) y += legend(ctx, [entry], x, y, width, 14) + 4;
    // A finger has no pointer to move over the cell (a touch moving over it scrolls): it taps.
    if (h - y > 30) label(ctx, HINT[matchMedia('(pointer: coarse)').matches ? 1 : 0], x + 6, y + 16, '#8b949e', 'left', 14);
  }
}
