import { CanvasElement } from '../core/canvas-element.js';
import { drawPoints, label } from '../core/draw.js';
import { INK } from '../core/theme.js';
import { histogram, mulberry32, spread } from './maths.js';

/** 5. Voronoi cells of Poisson and white-noise points, computed in wasm through the grid. */
export class Voronoi extends CanvasElement {
  static label = 'Voronoi cells of drifting points: random points on one side, Poisson-disc points on the other, with histograms of the cell areas.';
  panels = [];
  #t = 0;
  constructor() {
    super();
    this.playButton = this.button('Pause', () => { this.animating = !this.animating; this.playButton.textContent = this.animating ? 'Pause' : 'Play'; this.schedule(); });
  }
  dispose() { for (const p of this.panels) p.grid.free(); this.panels = []; }
  layout() {
    this.dispose();
    const { w, h } = this.size, pw = Math.floor(w / 2) - 4, ph = h - 60;
    const r = Math.max(10, Math.sqrt((pw * ph) / 200));
    const poisson = new this.Sampler({ width: pw, height: ph, radius: r, seed: 11 });
    poisson.fill();
    const base = [poisson.positions];
    poisson.free();
    const n = base[0].length / 2, rnd = mulberry32(3), white = new Float64Array(2 * n);
    for (let i = 0; i < 2 * n; i += 2) { white[i] = rnd() * pw; white[i + 1] = rnd() * ph; }
    base.push(white);
    // Each panel's points live in a sampler whose grid answers the nearest-point queries; its
    // radius is small enough that drifting points (at most 0.15r) still fit.
    this.panels = base.map((xy, k) => ({
      name: k ? 'white noise' : 'Poisson disc', x0: k ? pw + 8 : 0, base: xy,
      grid: new this.Sampler({ width: pw, height: ph, radius: k ? 1 : r * 0.6 }),
      cols: Math.ceil(pw / 3), rows: Math.ceil(ph / 3), map: null, pw, ph,
    }));
    // Per-frame buffers, made once per layout: the frame loop allocates nothing of its own.
    for (const p of this.panels) {
      p.map = new Uint32Array(p.cols * p.rows);
      p.tmp = new OffscreenCanvas(p.cols, p.rows);
      p.img = p.tmp.getContext('2d').createImageData(p.cols, p.rows);
      p.area = new Uint32Array(p.base.length / 2);
    }
    this.animating = !this.reduced;
    this.playButton.textContent = this.animating ? 'Pause' : 'Play';
    this.#render();
  }
  frame(dt) {
    this.#t += dt / 1000;
    this.#render();
  }
  #render() {
    const ctx = this.ctx;
    this.clear();
    for (const p of this.panels) {
      const g = p.grid, n = p.base.length / 2, amp = 0.15 * (p.name === 'white noise' ? 8 : g.radius / 0.6);
      g.reset();
      p.index = new Int32Array(n).fill(-1);
      for (let i = 0; i < n; i++) {
        const x = p.base[2 * i] + amp * Math.sin(this.#t * 0.7 + i * 1.3), y = p.base[2 * i + 1] + amp * Math.cos(this.#t * 0.6 + i * 2.1);
        const res = g.addSeed(Math.min(p.pw - 1e-6, Math.max(0, x)), Math.min(p.ph - 1e-6, Math.max(0, y)), i);
        if (res.placed) p.index[i] = res.index;
      }
      g.nearestMap(p.cols, p.rows, p.map);
      const img = p.img, area = p.area.subarray(0, g.length);
      area.fill(0);
      for (let k = 0; k < p.map.length; k++) {
        const o = p.map[k], hue = (o * 2654435761) >>> 0;
        area[o]++;
        img.data[4 * k] = 60 + (hue & 127); img.data[4 * k + 1] = 60 + ((hue >> 8) & 127); img.data[4 * k + 2] = 90 + ((hue >> 16) & 127); img.data[4 * k + 3] = 255;
      }
      p.tmp.getContext('2d').putImageData(img, 0, 0);
      ctx.imageSmoothingEnabled = false;
      ctx.drawImage(p.tmp, p.x0, 0, p.pw, p.ph);
      ctx.save();
      ctx.translate(p.x0, 0);
      drawPoints(ctx, g.views().positions, 0, g.length, '#0d1117', 1.8);
      ctx.restore();
      // Histogram of cell areas (in raster pixels), 20 bins up to 3x the mean.
      const mean = (p.cols * p.rows) / g.length, bins = histogram(area, 20, 3 * mean);
      const top = Math.max(...bins), bw = p.pw / 20;
      ctx.fillStyle = INK;
      bins.forEach((b, i) => ctx.fillRect(p.x0 + i * bw, this.size.h - 4 - (b / top) * 40, bw - 1, (b / top) * 40));
      const sd = spread(area);
      p.spread = sd;
      label(ctx, `${p.name}: cell area spread ${(100 * sd).toFixed(0)}% of the mean`, p.x0 + 4, p.ph + 12);
    }
    this.say(this.panels.map((p) => `${p.name} ${p.grid.length} cells`).join(' · '));
  }
}
