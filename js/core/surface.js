// One canvas lifecycle, written once and composed by every element (the hero and each figure of
// the explainer), the way Lit's reactive controllers are: the element owns a Surface and hands
// it three callbacks; the Surface owns everything a canvas needs to live on a page.
//
//   - size: the backing store follows the box at devicePixelRatio (capped, see backingScale);
//   - resize: a ResizeObserver on the box; `resize()` hears only real changes;
//   - visibility: off screen (IntersectionObserver) or in a hidden tab, no frames run;
//   - going away: the element's own document (it may have been moved into an iframe) unloading
//     or vanishing stops the loop for good and calls `gone()`;
//   - the 2D context: one, with the same attributes for every element (CONTEXT below);
//   - one frame loop: `frame(dt, now)` while `wants()` and visible. Its clock carries over from
//     frame to frame: restarting it after each frame's work would drop that work's time from
//     every dt (the hero's pace once ran slow for it: bench/pace.mjs);
//   - the reader's motion setting, read here and nowhere else: `reduced`
//     (prefers-reduced-motion), and `motion()` when it changes.
import { backingScale } from './base.js';

/**
 * The attributes of every element's 2D context. `desynchronized`: the canvas hands its pixels to
 * the display without a copy for the compositor each frame. Where Chromium composites in software
 * that copy was the whole backing store (megabytes a frame for a full-screen canvas): without
 * the hint a canvas drawing one short line a frame cost the main thread several times as much
 * (bench/floor.mjs, which also shows the pixels reach the screen; docs/performance.md). It is a hint: browsers without it ignore it.
 */
const CONTEXT = { desynchronized: true };

export class Surface {
  /** The box in CSS pixels and the backing scale in use (0 × 0 until first measured). */
  w = 0;
  h = 0;
  dpr = 1;
  /** The canvas's 2D context (its attributes: CONTEXT). */
  ctx;
  /** Set to an array to collect the main-thread milliseconds of each frame (for the benches). */
  frameTimes = null;
  #host;
  #canvas;
  #box;
  #on;
  #raf = 0;
  #last = 0;
  #onScreen = true;
  #offs = [];
  /** The highest backing scale used, whatever devicePixelRatio is (re-measure after a change). */
  maxScale;
  #motion = null;

  /**
   * `host`: the element; `canvas`: the canvas it draws on; `box`: the element whose size the
   * canvas takes (the host itself, or the canvas where controls share the host);
   * `on`: { resize(changed), frame(dt, now), wants(), gone(), motion?() }; `maxScale`:
   * the highest backing scale used, whatever devicePixelRatio is.
   */
  constructor(host, canvas, box, on, maxScale = 3) {
    this.#host = host;
    this.#canvas = canvas;
    this.ctx = canvas.getContext('2d', CONTEXT);
    this.#box = box;
    this.#on = on;
    this.maxScale = maxScale;
  }

  /** Start observing (from connectedCallback). */
  connect() {
    const doc = this.#host.ownerDocument, win = doc.defaultView;
    const resize = new ResizeObserver(() => this.measure());
    resize.observe(this.#box);
    const seen = new IntersectionObserver(([e]) => { this.#onScreen = e.isIntersecting; this.schedule(); });
    seen.observe(this.#host);
    // Every listener goes with one abort.
    const off = new AbortController(), o = { signal: off.signal };
    doc.addEventListener('visibilitychange', () => this.schedule(), o);
    this.#motion = win?.matchMedia('(prefers-reduced-motion: reduce)');
    this.#motion?.addEventListener('change', () => this.#on.motion?.(), o);
    // Not for a page kept in the back-forward cache (persisted): it comes back as it was.
    win?.addEventListener('pagehide', (e) => e.persisted || this.#gone(), o);
    this.#offs = [() => resize.disconnect(), () => seen.disconnect(), () => off.abort()];
  }

  /** Stop observing and stop the loop (from disconnectedCallback). */
  disconnect() {
    cancelAnimationFrame(this.#raf);
    this.#raf = 0;
    this.#offs.forEach((off) => off());
    this.#offs = [];
    this.w = this.h = 0;
  }

  #gone() {
    this.disconnect();
    this.#on.gone?.();
  }

  /**
   * Size the backing store to the box; calls `resize()` when the size or scale changed (or when
   * `force`). A box with no area (hidden, collapsed) changes nothing: what is drawn stays until
   * there is a real size again.
   */
  measure(force = false) {
    const r = this.#box.getBoundingClientRect();
    if (r.width === 0 || r.height === 0) return false;
    const w = Math.max(1, Math.round(r.width)), h = Math.max(1, Math.round(r.height));
    const dpr = backingScale(this.#host, w, h, Math.min(this.maxScale, devicePixelRatio));
    if (!force && w === this.w && h === this.h && dpr === this.dpr) return false;
    Object.assign(this, { w, h, dpr });
    this.#canvas.width = Math.round(w * dpr);
    this.#canvas.height = Math.round(h * dpr);
    this.#on.resize();
    this.schedule();
    return true;
  }

  /** Whether the reader asked for reduced motion (false before `connect`). */
  get reduced() {
    return this.#motion?.matches ?? false;
  }

  /** Whether frames run now: the element wants them, it is on screen and its tab is shown. */
  get running() {
    return this.#onScreen && this.#host.ownerDocument.visibilityState !== 'hidden' && this.#on.wants();
  }

  /** Keep a frame coming while running (call after anything that may change `wants()`). */
  schedule(fromFrame = false) {
    const run = this.running;
    if (run && !this.#raf) {
      if (!fromFrame) this.#last = performance.now();
      this.#raf = requestAnimationFrame((t) => this.#tick(t));
    } else if (!run && this.#raf) {
      cancelAnimationFrame(this.#raf);
      this.#raf = 0;
    }
  }

  #tick(now) {
    this.#raf = 0;
    if (!this.#host.ownerDocument.defaultView) return this.#gone();
    if (!this.running) return;
    const dt = Math.min(100, Math.max(0, now - this.#last));
    this.#last = now;
    const t0 = performance.now();
    this.#on.frame(dt, now);
    this.frameTimes?.push(performance.now() - t0);
    this.schedule(true);
  }

  /** A client-space point (a pointer event's) in the box's CSS pixels. */
  local(clientX, clientY) {
    const r = this.#box.getBoundingClientRect();
    return [clientX - r.left, clientY - r.top];
  }
}
