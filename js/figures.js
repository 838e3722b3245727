// The explainer's elements, one per figure of the blog post. Each works alone in a page with
// this one module script; each reads the sampler's own state and step reports.
//   <pt-random-vs-poisson> <pt-dart-throwing> <pt-bridson-steps> <pt-five-seeds> <pt-voronoi> <pt-spectrum>
import { CanvasElement } from './core/canvas-element.js';
import { define } from './core/base.js';
import { drawEdges, drawGrid, drawPoints } from './core/draw.js';
import { plantCross } from './core/seeds.js';

const BG = '#0d1117', INK = '#e6edf3', DIM = '#30363d', ACTIVE = '#feca57', OK = '#1dd1a1', BAD = '#ff6b6b';
const PALETTE = ['#ff6b6b', '#feca57', '#48dbfb', '#1dd1a1', '#ff9ff3', '#54a0ff', '#f8f9fa'];

/** A small deterministic generator for the JS-side random points (white noise, darts). */
function mulberry32(seed) {
  return () => {
    seed = (seed + 0x6d2b79f5) | 0;
    let t = Math.imul(seed ^ (seed >>> 15), 1 | seed);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

function label(ctx, text, x, y, colour = INK) {
  ctx.fillStyle = colour;
  ctx.font = '13px system-ui, sans-serif';
  ctx.fillText(text, x, y);
}

/** 1. The same number of points, white noise left and Poisson right. */
class RandomVsPoisson extends CanvasElement {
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

/** 2. Dart throwing, live, against Bridson's count for the same domain and radius. */
class DartThrowing extends CanvasElement {
  static label = 'Dart throwing: random darts land one after another; a dart closer than r to an accepted point is rejected, more and more often as the square fills.';
  stats = { attempts: 0, accepted: 0, checks: 0 };
  bridson = null;
  #pts = [];
  #recent = [];
  #rnd = mulberry32(7);
  #r = 10;
  constructor() {
    super();
    this.playButton = this.button('Pause', () => { this.animating = !this.animating; this.playButton.textContent = this.animating ? 'Pause' : 'Play'; this.schedule(); });
    this.button('Restart', () => this.layout());
  }
  layout() {
    const { w, h } = this.size;
    this.#r = Math.max(6, Math.sqrt((w * h) / 1400));
    this.#pts = [];
    this.#recent = [];
    this.stats = { attempts: 0, accepted: 0, checks: 0 };
    this.clear();
    // Bridson's cost for the same domain and radius, from its own traced steps.
    const s = new this.Sampler({ width: w, height: h, radius: this.#r, seed: 1 });
    s.setTracing(true);
    let candidates = 0;
    while (s.step() !== 0) candidates += s.traceCandidates.length / 4;
    this.bridson = { points: s.length, iterations: s.iterations, candidates };
    s.free();
    this.animating = !this.reduced;
    this.playButton.textContent = this.animating ? 'Pause' : 'Play';
    this.#report();
  }
  frame() {
    const { w, h } = this.size, r2 = this.#r * this.#r;
    for (let t = 0; t < 40; t++) {
      const x = this.#rnd() * w, y = this.#rnd() * h;
      let ok = true;
      for (const [px, py] of this.#pts) {
        this.stats.checks++;
        if ((px - x) ** 2 + (py - y) ** 2 < r2) { ok = false; break; }
      }
      this.stats.attempts++;
      this.#recent.push(ok);
      if (this.#recent.length > 500) this.#recent.shift();
      if (ok) {
        this.#pts.push([x, y]);
        this.stats.accepted++;
        this.ctx.fillStyle = INK;
        this.ctx.beginPath();
        this.ctx.arc(x, y, 2, 0, Math.PI * 2);
        this.ctx.fill();
      }
    }
    if (this.stats.attempts > 400000) this.animating = false;
    this.#report();
  }
  /** Share of the last 500 darts that missed. */
  get rejectionRate() {
    return this.#recent.length ? this.#recent.filter((ok) => !ok).length / this.#recent.length : 0;
  }
  #report() {
    const b = this.bridson, st = this.stats;
    this.say(`darts ${st.attempts} · accepted ${st.accepted} · rejected lately ${(100 * this.rejectionRate).toFixed(1)}% · distance checks ${st.checks}` +
      (b ? `  |  Bridson: ${b.points} points in ${b.iterations} steps, ${b.candidates} candidates, each checked against 16 of the 5×5 grid cells around it` : ''));
  }
}

/** 3. Bridson, step by step: grid, active list, annulus, candidates, the 5×5 window. */
class BridsonSteps extends CanvasElement {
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

/** 4. The hero's click on a small canvas with the grid visible. */
class FiveSeeds extends CanvasElement {
  static label = 'Five seeds in a cross per click, each click a new colour; the coloured regions grow until they meet.';
  sampler = null;
  #group = 0;
  #drawn = 0;
  constructor() {
    super();
    this.button('Clear', () => this.layout());
    this.canvas.addEventListener('pointerdown', (e) => {
      const b = this.canvas.getBoundingClientRect();
      this.plant(e.clientX - b.left, e.clientY - b.top);
    });
  }
  dispose() { this.sampler?.free(); this.sampler = null; }
  layout() {
    this.sampler?.free();
    this.sampler = new this.Sampler({ width: this.size.w, height: this.size.h, radius: 12, nonCrossing: true, seed: 5 });
    this.#group = 0;
    this.#drawn = 0;
    this.clear();
    drawGrid(this.ctx, this.sampler.cellSize, this.size.w, this.size.h, DIM);
    label(this.ctx, 'click to plant five seeds', 8, 16, '#8b949e');
    this.say('points 0 · colours 0');
  }
  /** Five seeds in a cross at (x, y), one new colour. Returns how many were placed. */
  plant(x, y) {
    const s = this.sampler, placed = plantCross(s, x, y, ++this.#group);
    if (this.reduced) { s.fill(); this.#draw(); } else { this.animating = true; this.schedule(); }
    return placed;
  }
  frame() {
    this.sampler.stepPoints(12);
    this.#draw();
    if (this.sampler.isDone) this.animating = false;
  }
  #draw() {
    const s = this.sampler;
    const v = s.views();
    drawEdges(this.ctx, v.positions, v.parents, v.groups, this.#drawn, s.length, PALETTE, 2);
    this.#drawn = s.length;
    this.say(`points ${s.length} · colours ${this.#group} · active ${v.active.length}`);
  }
}

/** 5. Voronoi cells of Poisson and white-noise points, computed in wasm through the grid. */
class Voronoi extends CanvasElement {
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
      const mean = (p.cols * p.rows) / g.length, bins = new Array(20).fill(0);
      for (const a of area) bins[Math.min(19, Math.floor((a / mean / 3) * 20))]++;
      const top = Math.max(...bins), bw = p.pw / 20;
      ctx.fillStyle = INK;
      bins.forEach((b, i) => ctx.fillRect(p.x0 + i * bw, this.size.h - 4 - (b / top) * 40, bw - 1, (b / top) * 40));
      const sd = Math.sqrt(area.reduce((s, a) => s + (a - mean) ** 2, 0) / area.length) / mean;
      p.spread = sd;
      label(ctx, `${p.name}: cell area spread ${(100 * sd).toFixed(0)}% of the mean`, p.x0 + 4, p.ph + 12);
    }
    this.say(this.panels.map((p) => `${p.name} ${p.grid.length} cells`).join(' · '));
  }
}

/** 6. Radially averaged power spectrum of Poisson vs white-noise sets on the unit square. */
class Spectrum extends CanvasElement {
  static label = 'Radially averaged power spectra of random points, flat, and of Poisson-disc points, with a hole at low frequencies.';
  curves = null;
  #roll = 1;
  constructor() {
    super();
    this.button('Re-roll', () => { this.#roll++; this.layout(); });
  }
  /** P(f) = |Σ exp(-2πi f·x)|² / N over integer f with |f| < F, radially averaged by |f|. */
  static spectrum(sets, F = 40) {
    const sum = new Float64Array(F), count = new Float64Array(F);
    for (const xy of sets) {
      const n = xy.length / 2;
      const re = new Float64Array((2 * F + 1) * (F + 1)), im = new Float64Array(re.length);
      const cx = new Float64Array(2 * F + 1), sx = new Float64Array(2 * F + 1), cy = new Float64Array(F + 1), sy = new Float64Array(F + 1);
      for (let i = 0; i < n; i++) {
        const ax = -2 * Math.PI * xy[2 * i], ay = -2 * Math.PI * xy[2 * i + 1];
        for (let f = -F; f <= F; f++) { cx[f + F] = Math.cos(ax * f); sx[f + F] = Math.sin(ax * f); }
        for (let f = 0; f <= F; f++) { cy[f] = Math.cos(ay * f); sy[f] = Math.sin(ay * f); }
        for (let fy = 0; fy <= F; fy++) for (let fx = -F; fx <= F; fx++) {
          const k = fy * (2 * F + 1) + fx + F;
          re[k] += cx[fx + F] * cy[fy] - sx[fx + F] * sy[fy];
          im[k] += cx[fx + F] * sy[fy] + sx[fx + F] * cy[fy];
        }
      }
      for (let fy = 0; fy <= F; fy++) for (let fx = -F; fx <= F; fx++) {
        if (fy === 0 && fx <= 0) continue; // half plane: P(f) = P(-f); skip f = 0
        const b = Math.round(Math.hypot(fx, fy));
        if (b >= F) continue;
        const k = fy * (2 * F + 1) + fx + F;
        sum[b] += (re[k] ** 2 + im[k] ** 2) / n;
        count[b]++;
      }
    }
    return Array.from(sum, (s, b) => (count[b] ? s / count[b] : NaN));
  }
  layout() {
    const sets = { poisson: [], white: [] }, rnd = mulberry32(this.#roll);
    for (let k = 0; k < 4; k++) {
      const s = new this.Sampler({ width: 1, height: 1, radius: 0.035, seed: this.#roll * 10 + k });
      s.fill();
      sets.poisson.push(s.positions);
      const n = s.length, white = new Float64Array(2 * n);
      for (let i = 0; i < 2 * n; i++) white[i] = rnd();
      sets.white.push(white);
      s.free();
    }
    this.curves = { poisson: Spectrum.spectrum(sets.poisson), white: Spectrum.spectrum(sets.white), n: sets.poisson[0].length / 2 };
    this.#draw();
  }
  #draw() {
    const ctx = this.ctx, { w, h } = this.size, pad = 30, F = this.curves.poisson.length, yMax = 2;
    this.clear();
    const X = (f) => pad + ((w - 2 * pad) * f) / F, Y = (v) => h - pad - ((h - 2 * pad) * Math.min(v, yMax)) / yMax;
    ctx.strokeStyle = DIM;
    ctx.beginPath(); ctx.moveTo(pad, Y(1)); ctx.lineTo(w - pad, Y(1)); ctx.moveTo(pad, Y(0)); ctx.lineTo(w - pad, Y(0)); ctx.stroke();
    for (const [key, colour] of [['white', '#8b949e'], ['poisson', '#48dbfb']]) {
      ctx.strokeStyle = colour; ctx.lineWidth = 2; ctx.beginPath();
      this.curves[key].forEach((v, f) => { if (f > 0 && Number.isFinite(v)) (f === 1 ? ctx.moveTo : ctx.lineTo).call(ctx, X(f), Y(v)); });
      ctx.stroke();
    }
    label(ctx, 'white noise: flat at 1', pad + 4, Y(1) - 6, '#8b949e');
    label(ctx, 'Poisson disc: a hole at low frequencies, a peak near 1/r', pad + 4, 16, '#48dbfb');
    label(ctx, 'radial frequency |f| →', w - pad - 150, h - 8, '#8b949e');
    this.say(`${this.curves.n} points per set, 4 sets each, periodogram |Σ e^(-2πi f·x)|²/N radially averaged`);
  }
}

/** The explainer's tags and classes. */
export const EXPLAINERS = [['pt-random-vs-poisson', RandomVsPoisson], ['pt-dart-throwing', DartThrowing], ['pt-bridson-steps', BridsonSteps],
  ['pt-five-seeds', FiveSeeds], ['pt-voronoi', Voronoi], ['pt-spectrum', Spectrum]];
for (const [name, cls] of EXPLAINERS) define(name, cls);
export { RandomVsPoisson, DartThrowing, BridsonSteps, FiveSeeds, Voronoi, Spectrum };
