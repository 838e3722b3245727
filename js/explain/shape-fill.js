import { CanvasElement } from '../core/canvas-element.js';
import { loadShapes } from '../core/load-shapes.js';
import { drawPoints, polygon, title, TITLE_H } from '../core/draw.js';
import { BAD, DIM, INK, OK } from '../core/theme.js';
import { inside, uncovered } from './maths.js';

/**
 * The shape, in units of its panel (0..1 across and down): a C (its concave inside corners),
 * with a hole in its back, and an island apart (a second piece). GeoJSON rings: outer, holes.
 */
const SHAPE = [
  [[[0.06, 0.08], [0.6, 0.08], [0.6, 0.3], [0.3, 0.3], [0.3, 0.7], [0.6, 0.7], [0.6, 0.92], [0.06, 0.92]], [[0.12, 0.4], [0.22, 0.4], [0.22, 0.6], [0.12, 0.6]]],
  [[[0.72, 0.22], [0.95, 0.5], [0.72, 0.78]]],
];
/** The C's arms: its concave part, where the box filter misses the most. */
export const ARMS = [[0.3, 0.08, 0.6, 0.3], [0.3, 0.7, 0.6, 0.92]];

const pct = (v) => `${(100 * v).toFixed(v < 0.1 ? 1 : 0)} %`;
/** The status: the box filter's kept, sampled and uncovered share, the shape's points and share. */
const said = (b, s) => `Box filter: ${b.kept} of ${b.sampled} points kept, ${pct(b.share)} of the shape farther than r from any (red). In the step: ${s.n} points, every piece seeded, ${pct(s.share)} uncovered.`;

/**
 * A shape filled two ways, side by side (stacked on a narrow screen): on the left the usual
 * answer, a Bridson fill of the bounding box with the points outside thrown away (drawn dim),
 * which leaves bands along the outline and the concave corners bare, where a thrown-away point
 * had blocked the inside; on the right the sampler's own shape option (poisson-tree/variable's
 * `polygon`, `maximal`), candidates outside rejected in the step and every piece seeded, full to
 * the corners. The inside farther than r from every point is shaded red. Still: Re-roll draws
 * another pair.
 */
export class ShapeFill extends CanvasElement {
  static statuses = [said({ kept: 8888, sampled: 8888, share: 0.888 }, { n: 8888, share: 0.888 })];
  static label = 'A shape filled two ways: sampling its bounding box and dropping what falls outside leaves its edges and concave corners bare; rejecting candidates in the step, with every piece seeded, fills it to the corners.';
  static load = loadShapes;
  #roll = 1;
  /** What was drawn, in the figure's units, for the tests: `{ r, pw, ph, stacked, box: { kept, dropped, share }, shape: { points, share } }`. */
  sets = null;
  constructor() {
    super();
    this.button('Re-roll', () => { this.#roll++; this.restart(); });
  }
  /** Two fills and the measure of each: a part a slice (the base runs the first layout so). */
  *layout() {
    const { w, h } = this.size, stacked = w < 1.3 * h, gap = 8;
    // Side by side, or one above the other (a phone held upright): each panel under its title.
    const pw = stacked ? w : (w - gap) / 2, ph = (stacked ? (h - gap) / 2 : h) - TITLE_H;
    const r = Math.max(3.5, Math.sqrt((pw * ph) / 1500)), g = Math.max(1, r / 3);
    const px = SHAPE.map((rings) => rings.map((ring) => ring.map(([x, y]) => [x * pw, y * ph])));
    const flat = px.flat().map((ring) => ring.flat());
    // The box: sampled whole, seeded once, then filtered.
    const a = new this.Sampler({ width: pw, height: ph, radius: r, seed: this.#roll });
    a.fill();
    const all = a.positions, kept = [], dropped = [];
    a.free();
    for (let i = 0; i < all.length; i += 2) (inside(flat, all[i], all[i + 1]) ? kept : dropped).push(all[i], all[i + 1]);
    yield;
    const box = { kept: Float64Array.from(kept), dropped: Float64Array.from(dropped), ...uncovered(kept, flat, pw, ph, r, g) };
    yield;
    // The shape: rejected in the step, every piece seeded, maximal.
    const b = new this.Sampler({ width: pw, height: ph, radius: r, seed: this.#roll, polygon: px, maximal: true });
    b.fill();
    const points = b.positions;
    b.free();
    yield;
    const shape = { points, ...uncovered(points, flat, pw, ph, r, g) };
    this.sets = { r, pw, ph, stacked, gap, flat, box, shape, g };
    this.say(said({ kept: box.kept.length / 2, sampled: all.length / 2, share: box.share }, { n: points.length / 2, share: shape.share }));
  }
  draw() {
    const { pw, ph, stacked, gap, flat, box, shape, g } = this.sets, ctx = this.ctx;
    this.clear();
    const panel = (k, name, p) => {
      const [x0, y0] = stacked ? [0, k * (ph + TITLE_H + gap)] : [k * (pw + gap), 0];
      ctx.save();
      ctx.translate(x0, y0 + TITLE_H);
      ctx.strokeStyle = DIM;
      ctx.strokeRect(0.5, 0.5, pw - 1, ph - 1);
      // The uncovered inside, shaded: the missed corners and bands.
      ctx.fillStyle = BAD;
      ctx.globalAlpha = 0.8;
      // Each probe's square a little larger than the probe step: a band, not a dotted line.
      for (let i = 0; i < p.spots.length; i += 2) ctx.fillRect(p.spots[i] - g, p.spots[i + 1] - g, 2 * g, 2 * g);
      ctx.globalAlpha = 1;
      ctx.beginPath();
      for (const c of flat) polygon(ctx, c);
      ctx.strokeStyle = OK;
      ctx.lineWidth = 1.5;
      ctx.stroke();
      if (p.dropped) drawPoints(ctx, p.dropped, 0, p.dropped.length / 2, DIM, 1.6);
      const xy = p.kept ?? p.points;
      drawPoints(ctx, xy, 0, xy.length / 2, INK, 1.6);
      ctx.restore();
      const [tx, ty] = stacked ? [0, k * (ph + TITLE_H + gap)] : [k * (pw + gap), 0];
      ctx.save();
      ctx.translate(0, ty);
      title(ctx, name, tx, pw);
      ctx.restore();
    };
    panel(0, 'sample the box, drop what is outside', box);
    panel(1, 'reject in the step: every piece seeded', shape);
  }
}
