import { CanvasElement } from '../core/canvas-element.js';
import { drawEdges, drawGrid, label } from '../core/draw.js';
import { plantCross } from '../core/seeds.js';
import { DIM, PALETTE } from '../core/theme.js';

/** 4. The hero's click on a small canvas with the grid visible. */
export class FiveSeeds extends CanvasElement {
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
