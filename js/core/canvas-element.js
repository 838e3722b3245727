// The shared base of the explainer elements: a canvas sized by CSS and sharp at
// devicePixelRatio, controls built with createElement (never innerHTML), a frame loop that
// pauses off-screen and in hidden tabs, and prefers-reduced-motion (no autoplay).
import { load } from './load.js';
import { paint } from './draw.js';
import { Base, backingScale, hostStyles } from './base.js';
import { BG } from './theme.js';

export class CanvasElement extends Base {
  /** Set by subclasses that animate: frame(dt) is called while true, visible and not paused. */
  animating = false;
  ctx = null;
  size = { w: 0, h: 0 };
  Sampler = null;
  #raf = 0;
  #last = 0;
  #visible = true;
  #offs = [];
  /** The message of the error that stopped the figure, if one did. */
  #broken = null;

  constructor() {
    super();
    const root = this.attachShadow({ mode: 'open' });
    hostStyles(root);
    this.canvas = document.createElement('canvas');
    Object.assign(this.canvas.style, { display: 'block', width: '100%', flex: '1 1 auto', minHeight: '0' });
    // What the figure shows, for screen readers (each figure's static `label`).
    this.canvas.setAttribute('role', 'img');
    this.canvas.setAttribute('aria-label', this.constructor.label ?? 'A figure of the explainer');
    this.controls = document.createElement('div');
    this.controls.setAttribute('part', 'controls');
    Object.assign(this.controls.style, { display: 'flex', flexWrap: 'wrap', gap: '0.5rem', alignItems: 'center', padding: '0.4rem 0', font: '14px system-ui, sans-serif' });
    this.status = document.createElement('output');
    this.status.setAttribute('part', 'status');
    this.status.setAttribute('aria-live', 'polite');
    // A fixed height (three lines, the rest clipped): the figure's size must never depend on the
    // length of its own text, or a longer status would shrink the canvas and re-lay the figure.
    Object.assign(this.status.style, { font: '13px/1.3 ui-monospace, monospace', height: '3.9em', overflow: 'hidden', display: 'block' });
    const box = document.createElement('div');
    Object.assign(box.style, { display: 'flex', flexDirection: 'column', height: '100%' });
    box.append(this.canvas, this.controls, this.status);
    root.append(box);
    this.ctx = this.canvas.getContext('2d');
  }

  get reduced() {
    return matchMedia('(prefers-reduced-motion: reduce)').matches;
  }

  connectedCallback() {
    const resize = new ResizeObserver(() => this.#resize());
    resize.observe(this.canvas);
    const seen = new IntersectionObserver(([e]) => { this.#visible = e.isIntersecting; this.schedule(); });
    seen.observe(this);
    const vis = () => this.schedule();
    document.addEventListener('visibilitychange', vis);
    this.#offs = [() => resize.disconnect(), () => seen.disconnect(), () => document.removeEventListener('visibilitychange', vis)];
    load().then((Sampler) => {
      this.Sampler = Sampler;
      if (this.isConnected) this.#resize(true);
    }, (e) => {
      console.error(`<${this.localName}>: could not load the sampler`, e);
      this.status.textContent = 'The sampler could not be loaded.';
      this.dispatchEvent(new ErrorEvent('error', { error: e, message: `could not load the sampler: ${e?.message ?? e}` }));
    });
  }

  disconnectedCallback() {
    cancelAnimationFrame(this.#raf);
    this.#raf = 0;
    this.#offs.forEach((f) => f());
    this.dispose?.();
  }

  #resize(force = false) {
    if (!this.Sampler) return;
    const r = this.canvas.getBoundingClientRect();
    // Not rendered (hidden, or no room at all): keep the figure as it is until there is a size.
    if (r.width === 0 || r.height === 0) return;
    const w = Math.max(1, Math.round(r.width)), h = Math.max(1, Math.round(r.height));
    if (!force && w === this.size.w && h === this.size.h) return;
    const dpr = backingScale(this, w, h, devicePixelRatio);
    this.canvas.width = Math.round(w * dpr);
    this.canvas.height = Math.round(h * dpr);
    this.ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    this.size = { w, h };
    this.#guard(() => this.layout());
    this.schedule();
  }

  /**
   * Run a subclass's `layout` or `frame`. A figure given a size it cannot use (a few pixels, or
   * one that needs more grid cells than the sampler allows) stops and says so, once, instead of
   * throwing on every frame; the next size tries again.
   */
  #guard(f) {
    try {
      f();
      this.#broken = null;
    } catch (e) {
      this.animating = false;
      this.clear();
      this.status.textContent = `This figure cannot be drawn at ${this.size.w}×${this.size.h} px.`;
      if (this.#broken !== e.message) console.warn(`<${this.localName}>: ${e.message}`);
      this.#broken = e.message;
    }
  }

  /** (Re)build for the current size: subclasses override. */
  layout() {}

  /** Keep a frame coming while animating; from a frame the clock goes on (see the hero's). */
  schedule(fromFrame = false) {
    const run = this.animating && this.#visible && document.visibilityState !== 'hidden';
    if (run && !this.#raf) {
      if (!fromFrame) this.#last = performance.now();
      this.#raf = requestAnimationFrame((t) => this.#frame(t));
    }
  }

  #frame(t) {
    this.#raf = 0;
    const dt = Math.min(100, t - this.#last);
    this.#last = t;
    if (!this.animating || !this.#visible || document.visibilityState === 'hidden') return;
    this.#guard(() => this.frame(dt));
    this.schedule(true);
  }

  /** One animation frame: subclasses override. */
  frame() {}

  #said = 0;
  #pending = null;
  /** The one flush of `#pending` that may be scheduled (0: none). */
  #flush = 0;

  /**
   * Set the status line. It is a live region (screen readers read each change), so while the
   * figure animates at most four changes a second reach the page, the last one always; a still
   * figure (a Step, a Re-roll) shows its text at once.
   */
  say(text) {
    const now = performance.now();
    if (!this.animating || now - this.#said >= 250) {
      // A direct write replaces any flush still scheduled: that flush, firing late, would
      // otherwise write again right after this one.
      clearTimeout(this.#flush);
      this.#flush = 0;
      this.#pending = null;
      this.status.textContent = text;
      this.#said = now;
      return;
    }
    this.#pending = text;
    this.#flush ||= setTimeout(() => {
      this.#flush = 0;
      this.status.textContent = this.#pending;
      this.#said = performance.now();
      this.#pending = null;
    }, 250 - (now - this.#said));
  }

  /** A labelled button. */
  button(label, onClick) {
    const b = document.createElement('button');
    b.type = 'button';
    b.textContent = label;
    b.addEventListener('click', onClick);
    this.controls.append(b);
    return b;
  }

  /** A labelled range input; `onInput(value)`. */
  slider(label, min, max, step, value, onInput) {
    const l = document.createElement('label');
    const text = document.createElement('span');
    const input = document.createElement('input');
    Object.assign(input, { type: 'range', min, max, step, value });
    const shown = document.createElement('span');
    // Wide enough for any value, so the controls never re-wrap as it changes.
    Object.assign(shown.style, { display: 'inline-block', minWidth: `${String(max).length + 2}ch` });
    shown.textContent = String(value);
    input.addEventListener('input', () => { shown.textContent = input.value; onInput(Number(input.value)); });
    text.textContent = `${label} `;
    l.append(text, input, shown);
    this.controls.append(l);
    return input;
  }

  /** Clear to the page background. */
  clear(colour = BG) {
    paint(this.ctx, this.size.w, this.size.h, colour);
  }
}
