import { CanvasElement } from '../core/canvas-element.js';
import { label } from '../core/draw.js';
import { DIM } from '../core/theme.js';
import { mulberry32, spectrum } from './maths.js';

/** 6. Radially averaged power spectrum of Poisson vs white-noise sets on the unit square. */
export class Spectrum extends CanvasElement {
  static label = 'Radially averaged power spectra of random points, flat, and of Poisson-disc points, with a hole at low frequencies.';
  curves = null;
  #roll = 1;
  constructor() {
    super();
    this.button('Re-roll', () => { this.#roll++; this.layout(); });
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
    this.curves = { poisson: spectrum(sets.poisson), white: spectrum(sets.white), n: sets.poisson[0].length / 2 };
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
