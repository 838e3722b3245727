import { CanvasElement } from '../core/canvas-element.js';
import { INK } from '../core/theme.js';
import { mulberry32 } from './maths.js';

/** 2. Dart throwing, live, against Bridson's count for the same domain and radius. */
export class DartThrowing extends CanvasElement {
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
