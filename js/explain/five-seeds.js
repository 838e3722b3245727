import { CanvasElement } from '../core/canvas-element.js';
import { drawEdges, drawGrid, label } from '../core/draw.js';
import { freshGroup, growBudget, plantCross } from '../core/seeds.js';
import { carry } from '../core/carry.js';
import { onTap } from '../core/tap.js';
import { DIM, PALETTE } from '../core/theme.js';

/** How long the figure takes to fill, so that regions planted a second or two apart still meet. */
const FILL_S = 24;
const RING_MS = 700;
/** "No room there" stays this long before the growth's counts replace it. */
const NO_ROOM_MS = 2500;

/** The statuses: before a click, a click with no room, growing (`n` points, `colours`, `active`), full. */
const START = 'Click or tap to plant five seeds; each click is a new colour.';
const FULL = 'The canvas is full: press Clear to start again.';
const NO_ROOM = 'No room there: every spot within r of a point is taken. Try a dark area.';
const growing = (n, colours, active) => `${n} points in ${colours} colour${colours === 1 ? '' : 's'}; ${active} still active at the growing edges.`;
const full = (n, colours) => `Full: ${n} points in ${colours} colours. Click anywhere for a ring; Clear starts over.`;

/** 5. The hero's click on a small canvas with the grid visible, slowly enough to watch regions meet. */
export class FiveSeeds extends CanvasElement {
  static statuses = [START, FULL, NO_ROOM, growing(88888, 888, 8888), full(88888, 888)];
  static label = 'Each click, tap or Enter plants five seeds in a new colour; the regions grow until they meet, never merging.';
  sampler = null;
  /** Colours planted (clicks that placed at least one seed). */
  colours = 0;
  #group = 0;
  #carry = 0;
  /** Clicks that found no room: [x, y, colour, start ms], drawn as fading rings. */
  #rings = [];
  /** Until when (performance.now()) the status keeps saying NO_ROOM. */
  #noRoom = 0;
  /** Paused by the reader (Pause pressed): a plant then shows its seeds and waits for Play. */
  #held = false;
  constructor() {
    super();
    // The figures' one Play/Pause (it grows for about FILL_S seconds: WCAG 2.2.2). After the
    // base's toggle: Play on an empty canvas plants, as Enter does.
    this.playButton().addEventListener('click', () => {
      this.#held = !this.animating;
      if (this.animating && this.sampler && !this.sampler.length) this.#plantAnywhere();
    });
    this.button('Clear', () => this.restart());
    this.canvas.tabIndex = 0;
    // A tap or a click, not a swipe that starts a scroll (tap.js).
    onTap(this.canvas, (e) => this.plant(...this.at(e)));
    this.canvas.addEventListener('keydown', (e) => {
      if (e.key !== 'Enter' && e.key !== ' ') return;
      e.preventDefault();
      this.#plantAnywhere();
    });
  }
  #plantAnywhere() {
    return this.plant(Math.random() * this.size.w, Math.random() * this.size.h);
  }
  dispose() { this.sampler?.free(); this.sampler = null; }
  layout() {
    this.sampler?.free();
    this.sampler = new this.Sampler({ width: this.size.w, height: this.size.h, radius: 12, nonCrossing: true, seed: 5 });
    this.#group = 0;
    this.colours = 0;
    this.#rings = [];
    this.#held = false;
    this.animating = false;
    this.say(START);
  }
  /** A new shape (a phone turned): the colours planted so far grow anew, each from its first seed in its place (carry.js), and grow on. */
  reshape() {
    const s = this.sampler, old = { positions: s.positions, parents: s.parents, groups: s.groups, width: s.width, height: s.height };
    const kept = [this.#group, this.colours, this.animating], full = s.isDone;
    super.reshape();
    if (!old.parents.length) return;
    carry(old, this.sampler, { anew: true });
    // A full canvas stays full (its carried points are all active again: they would say so).
    if (full) this.sampler.fill();
    [this.#group, this.colours] = kept;
    this.draw();
    this.#report();
    this.animating = kept[2] && !this.sampler.isDone;
  }
  /** Points per second: the figure fills in about FILL_S seconds. */
  get pace() {
    return Math.max(20, (0.6 * this.size.w * this.size.h) / 144 / FILL_S);
  }
  /** Five seeds in a cross at (x, y), in a colour its neighbours lack. Returns how many were placed. */
  plant(x, y) {
    const s = this.sampler;
    if (!s) return 0;
    const group = freshGroup(s, x, y, this.#group, PALETTE.length);
    const placed = plantCross(s, x, y, group);
    if (placed === 0) {
      this.#rings.push([x, y, PALETTE[group % PALETTE.length], performance.now()]);
      this.say(s.isDone ? FULL : NO_ROOM);
      this.#noRoom = performance.now() + NO_ROOM_MS;
    } else {
      this.#group = group;
      this.colours++;
      // A plant that took says so at once, in place of an earlier "No room there".
      this.#noRoom = 0;
    }
    // Reduced motion: each plant grows a fixed share at once (growBudget), so a still figure
    // still shows regions meeting after a few plants (filling at once left the first colour
    // alone on the canvas and every later click no room). Paused: the seeds show, and grow on Play.
    if (this.reduced && !this.animating && placed) s.stepPoints(growBudget(s));
    if ((this.reduced || this.#held) && !this.animating) { this.draw(); if (placed) this.#report(); } else this.animating = true;
    return placed;
  }
  frame(dt) {
    const s = this.sampler;
    this.#carry += (this.pace * dt) / 1000;
    const want = Math.floor(this.#carry);
    this.#carry -= want;
    if (want) s.stepPoints(want);
    const now = performance.now();
    this.#rings = this.#rings.filter((r) => now - r[3] < RING_MS);
    this.draw();
    if (s.isDone && !this.#rings.length) this.animating = false;
    if (want) this.#report();
  }
  draw() {
    const s = this.sampler, { w, h } = this.size, ctx = this.ctx;
    this.clear();
    drawGrid(ctx, s.cellSize, w, h, DIM);
    const v = s.views();
    drawEdges(ctx, v.positions, v.parents, v.groups, 0, s.length, PALETTE, 2);
    const now = performance.now();
    for (const [x, y, colour, t0] of this.#rings) {
      const k = Math.min(1, (now - t0) / RING_MS);
      ctx.globalAlpha = 1 - k;
      ctx.strokeStyle = colour;
      ctx.lineWidth = 2;
      ctx.beginPath();
      ctx.arc(x, y, 12 + 36 * (this.reduced ? 1 : k), 0, Math.PI * 2);
      ctx.stroke();
      ctx.globalAlpha = 1;
    }
    if (!s.length) label(ctx, 'click or tap to plant five seeds', w / 2, h / 2, '#8b949e', 'center', 14);
  }
  #report() {
    const s = this.sampler;
    if (performance.now() < this.#noRoom && !s.isDone) return;
    this.say(s.isDone ? full(s.length, this.colours) : growing(s.length, this.colours, s.views().active.length));
  }
}
