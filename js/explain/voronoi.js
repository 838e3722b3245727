import { CanvasElement } from '../core/canvas-element.js';
import { axes, drawPoints, inset, polygon, ticks, title, TITLE_H } from '../core/draw.js';
import { BG, INK } from '../core/theme.js';
import { histogram, mulberry32, spread, voronoi } from './maths.js';

/** Cell colours by area ÷ mean, from 0 to 2 and past: small cells purple, average teal, large yellow. */
const RAMP = [[59, 31, 92], [31, 111, 139], [254, 202, 87]];
const LEVELS = 24;
const BINS = 15;
const MAX_RATIO = 3;
const GAP = 1.2; // px of background between cells
/**
 * The histograms change slowly: both are redrawn together once every LABELS_MS, in a frame that
 * moves no panel (text and bars on top of a panel's cells made the figure's heaviest frames,
 * bench/figures.mjs). The status is written only when the figure is drawn whole (layout,
 * resize): while the cells drift their titles carry the live numbers, and a screen reader is
 * not read a new sentence twice a second.
 */
const LABELS_MS = 500;

function ramp(t) {
  const u = Math.min(1, Math.max(0, t)) * (RAMP.length - 1), k = Math.min(RAMP.length - 2, Math.floor(u)), f = u - k;
  return `rgb(${RAMP[k].map((c, i) => Math.round(c + f * (RAMP[k + 1][i] - c))).join(',')})`;
}
const COLOURS = Array.from({ length: LEVELS }, (_, k) => ramp((k + 0.5) / LEVELS));
const COLOUR_MAX = 2; // area ÷ mean at the ramp's end

/** The status: `n` points a panel, the spread of the cell areas (% of the mean) in each. */
const said = (n, a, b) => `${n} points a panel. Cell areas vary by about ${a}% of the mean for random points, ${b}% for Poisson-disc points.`;

/**
 * 6. The Voronoi cells of drifting points, white noise beside Poisson disc, each cell coloured by
 * its area; under each panel the histogram of the areas in the same colours (its axis is the
 * colour legend). The cells are exact polygons (maths.js), drawn as paths: sharp at any size.
 */
export class Voronoi extends CanvasElement {
  static statuses = [said(88888, 888, 888)];
  static label = 'Voronoi cells of drifting points, coloured by area: random cells vary widely; Poisson-disc cells are nearly equal.';
  panels = [];
  #t = 0;
  /** The panel the next frame moves and redraws. */
  #turn = 0;
  /** When the histograms were last redrawn (performance.now()). */
  labelled = -Infinity;
  constructor() {
    super();
    this.playButton();
  }
  /** The two sets and their cells, a panel a slice (see the base). */
  *layout() {
    const { w, h } = this.size, pw = Math.floor(w / 2) - 4, ph = Math.max(40, h - 96 - TITLE_H);
    const r = Math.max(10, Math.sqrt((pw * ph) / 240));
    const s = new this.Sampler({ width: pw, height: ph, radius: r, seed: 11 });
    s.fill();
    const poisson = s.positions, n = s.length;
    s.free();
    const rnd = mulberry32(3), white = new Float64Array(2 * n);
    for (let i = 0; i < 2 * n; i += 2) { white[i] = rnd() * pw; white[i + 1] = rnd() * ph; }
    // Each point drifts on its own small loop: a phase and a speed each, amplitude 0.35 r.
    const phase = Float64Array.from({ length: 2 * n }, () => rnd() * 2 * Math.PI), speed = Float64Array.from({ length: 2 * n }, () => 0.5 + 0.5 * rnd());
    this.panels = [['random', white, 0], ['Poisson disc', poisson, pw + 8]].map(([name, base, x0]) => ({ name, base, x0, pw, ph, n, amp: 0.35 * r, phase, speed, xy: new Float64Array(2 * n), cells: null, areas: null, spread: 0 }));
    this.#t = 0;
    for (const p of this.panels) {
      yield;
      this.#move(p);
    }
    this.animating = !this.reduced;
  }
  frame(dt) {
    this.#t += dt / 1000;
    // One panel a frame, in turn: each drifts and is redrawn 30 times a second (the drift is
    // slow), so a frame computes and rasters half the figure (bench/figures.mjs: the whole
    // figure a frame cost the main thread most of a frame, mostly Chromium rastering its paths:
    // bench/figures.mjs).
    if (performance.now() - this.labelled >= LABELS_MS) return this.#labels(true);
    const p = this.panels[this.#turn];
    this.#turn = 1 - this.#turn;
    this.#move(p);
    this.#panel(p, true);
  }
  /** Both histograms (over their own area, cleared first when `clear`). */
  #labels(clear) {
    this.labelled = performance.now();
    for (const p of this.panels) {
      // Under the panel's cells, from 4 px below them (above the top tick's number).
      if (clear) this.#clearColumn(p, TITLE_H + p.ph + 4, this.size.h - TITLE_H - p.ph - 4);
      this.#histogram(p);
    }
  }
  /**
   * Clear panel `p`'s column, `height` from `top`: from the middle of the 8 px gap between the
   * panels, so the other panel's pixels stay as they are.
   */
  #clearColumn(p, top, height) {
    const left = p.x0 ? p.x0 - 4 : 0;
    this.ctx.fillStyle = BG;
    this.ctx.fillRect(left, top, p.x0 ? this.size.w - left : p.pw + 4, height);
  }
  /** Drift a panel's points to time #t and recompute its cells. */
  #move(p) {
    const { base, xy, amp, phase, speed, pw, ph } = p;
    for (let i = 0; i < xy.length; i += 2) {
      xy[i] = Math.min(pw, Math.max(0, base[i] + amp * Math.sin(this.#t * speed[i] + phase[i])));
      xy[i + 1] = Math.min(ph, Math.max(0, base[i + 1] + amp * Math.cos(this.#t * speed[i + 1] + phase[i + 1])));
    }
    Object.assign(p, voronoi(xy, p.n, pw, ph));
    p.spread = spread(p.areas);
  }
  draw() {
    this.clear();
    for (const p of this.panels) this.#panel(p, false);
    this.#labels(false);
    // To the nearest 5 %: the drift moves the titles' exact figures a few points either way.
    const [a, b] = this.panels.map((p) => 5 * Math.round(20 * p.spread));
    this.say(said(this.panels[0].n, a, b));
  }
  /**
   * One panel: its cells, points and title; over its own column cleared first, down to 4 px
   * under the cells (the histogram under them is `#labels`').
   */
  #panel(p, clear) {
    const ctx = this.ctx;
    if (clear) this.#clearColumn(p, 0, TITLE_H + p.ph + 4);
    const mean = (p.pw * p.ph) / p.n, byColour = Array.from({ length: LEVELS }, () => []);
    p.areas.forEach((a, i) => byColour[Math.min(LEVELS - 1, Math.floor((a / mean / COLOUR_MAX) * LEVELS))].push(i));
    // No clip: the cells are cut to the panel already (a clip here cost Chromium one long
    // task when the figure came into view on a phone, bench/long.mjs).
    ctx.save();
    // Under the title's band (a title over the cells hid their dots).
    ctx.translate(p.x0, TITLE_H);
    // The gaps between cells are the cells filled inset by half a gap: a stroke of every
    // edge (each drawn twice) was half of what Chromium spent rastering a frame on a phone
    // (bench/figures.mjs).
    const scratch = [];
    byColour.forEach((ids, k) => {
      if (!ids.length) return;
      ctx.fillStyle = COLOURS[k];
      ctx.beginPath();
      for (const i of ids) polygon(ctx, inset(p.cells[i], GAP / 2, scratch));
      ctx.fill();
    });
    drawPoints(ctx, p.xy, 0, p.n, INK, 2);
    ctx.restore();
    const sd = `${(100 * p.spread).toFixed(0)}%`;
    title(ctx, p.pw > 260 ? `${p.name}: areas vary ${sd}` : `${p.name}: ±${sd}`, p.x0, p.pw);
  }
  /** The areas' histogram under the panel, bars in the cells' colours; the x axis is the legend. */
  #histogram(p) {
    const mean = (p.pw * p.ph) / p.n, ctx = this.ctx, x = p.x0 + 52, y = TITLE_H + p.ph + 10, w = p.pw - 62, h = this.size.h - TITLE_H - p.ph - 10 - 40;
    const bins = histogram(Array.from(p.areas, (a) => a / mean), BINS, MAX_RATIO), share = bins.map((b) => b / p.n);
    const yt = ticks(Math.max(0.05, ...share), 2), X = (v) => x + (w * v) / MAX_RATIO, Y = (v) => y + h - (h * v) / yt.at(-1);
    share.forEach((v, k) => {
      ctx.fillStyle = ramp(((k + 0.5) * MAX_RATIO) / BINS / COLOUR_MAX);
      ctx.fillRect(X((k * MAX_RATIO) / BINS) + 0.5, Y(v), w / BINS - 1, y + h - Y(v));
    });
    axes(ctx, { x, y, w, h, xTicks: [0, 1, 2, 3], yTicks: yt, X, Y, xTitle: 'cell area ÷ mean', yTitle: 'cells', xFmt: (v) => `${v}×`, yFmt: (v) => `${Math.round(100 * v)}%` });
  }
}
