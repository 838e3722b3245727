// The shared base of the explainer's figures. It composes the one canvas lifecycle (Surface:
// size, DPR, resize, visibility, frame loop) with what a figure adds: controls built with
// createElement (never innerHTML), a status line, prefers-reduced-motion (no autoplay), and a
// figure's own coordinates that survive any resize.
//
// A figure lays itself out once, in the CSS size its canvas has when it first gets one (its
// "model": `this.size`), and from then on is drawn scaled to fit the canvas, centred:
//
//   canvas (any size, any DPR)        model (this.size, fixed until a Reset/Re-roll asks)
//   +---------------------------+     +-----------------+
//   |   ox  +---------------+   |  =  | all state lives |   drawn at scale s = min(W/w, H/h)
//   |<----->| model × s     |   |     | in these units  |   offset (ox, oy) to centre
//   |       +---------------+   |     +-----------------+
//   +---------------------------+
//
// So a resize or controls re-wrapping re-draw the same state (`draw()`), never restart it; the
// figure's own Reset/Re-roll/Clear lays it out anew (`restart()`), and so does a change of shape
// that would leave over a third of the canvas bare (a phone turned: `reshape()`, which a figure
// holding the reader's work overrides to carry it over).
import { paint } from './draw.js';
import { Base, hostStyles } from './base.js';
import { Surface } from './surface.js';
import { BG } from './theme.js';
import { load, loadFor } from './load.js';
import { statusHeight } from './status-height.js';
import { turned } from './turned.js';

/** The least time between two writes of an animating figure's status (`say`), in ms. */
const SAY_MS = 500;
/** What the base itself may say: a failed load, a size it cannot draw at (`#guard`). */
const UNLOADED = 'The sampler could not be loaded.';
/** The status until the sampler arrives (on a slow network the figure stood blank under its buttons). */
const LOADING = 'Loading…';
const unfit = (w, h) => `This figure cannot be drawn at ${w}×${h} px.`;
const BASE_STATUS = [UNLOADED, unfit(88888, 88888)];
/** The longest a figure's first layout or first draw waits for the main thread to be idle, in ms. */
const IDLE_MS = 250;
/**
 * Run `f` in a task of its own, when the main thread is next idle (or after IDLE_MS), so that
 * it shares no task with the module's evaluation, another figure's setup or a frame. Returns
 * what `cancel` takes.
 */
const later = (f) => (globalThis.requestIdleCallback ? requestIdleCallback(f, { timeout: IDLE_MS }) : setTimeout(f, 0));
const cancel = (id) => (globalThis.cancelIdleCallback ? cancelIdleCallback(id) : clearTimeout(id));

export class CanvasElement extends Base {
  /**
   * A figure's status texts at their longest (each message it says, its numbers at their
   * widest). The status line takes the height the longest needs at the figure's width, so a
   * phone shows every word, and the canvas's height still never depends on what it says now.
   */
  static statuses = [];
  /**
   * Where the figure's sampler comes from: "poisson-tree"'s, loaded once per page (load.js), so
   * that a figure imported alone works; pt-stipple names "poisson-tree/variable"'s.
   */
  static load = load;
  /**
   * How long a slice of a first layout (a `*layout()`'s parts) runs on before the rest waits for
   * another task, in ms (`#slice`); 0 gives each part a task of its own.
   */
  static sliceMs = 12;
  ctx = null;
  /** The figure's coordinates (CSS px at first layout); all its state is in these units. */
  size = { w: 0, h: 0 };
  Sampler = null;
  /** The canvas lifecycle (see surface.js). */
  surface;
  #animating = false;
  #fit = { s: 1, ox: 0, oy: 0 };
  /** The message of the error that stopped the figure, if one did. */
  #broken = null;
  #play = null;
  /** Whether the figure has drawn its first picture since it was laid out (no frames before). */
  #shown = false;
  /** The scheduled step of the first layout (`#setUp`), or 0. */
  #setting = 0;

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
    Object.assign(this.controls.style, { display: 'flex', flexWrap: 'wrap', gap: '0.5rem', alignItems: 'center', padding: '0.5rem 0 0.25rem' });
    this.status = document.createElement('output');
    this.status.setAttribute('part', 'status');
    // Read on a Step, a pause and the end, not while it plays (see `animating`).
    this.status.setAttribute('aria-live', 'polite');
    // A height set by the width (`#reserve`), never by the text of the moment: a status that
    // grew a line at each new text would shrink the canvas as the figure plays. Its own box
    // (contain: strict, in a wrapper: a flex item cannot be one), so a new status lays out
    // that box alone, not the page from its root.
    // A long word (a URL) breaks anywhere rather than run off the right-hand side.
    Object.assign(this.status.style, { font: '14px/1.4 system-ui, sans-serif', color: '#9da7b3', height: '2.8em', overflow: 'hidden', overflowWrap: 'anywhere', display: 'block', contain: 'strict' });
    const statusBox = document.createElement('div');
    statusBox.append(this.status);
    const box = document.createElement('div');
    Object.assign(box.style, { display: 'flex', flexDirection: 'column', height: '100%' });
    box.append(this.canvas, this.controls, statusBox);
    root.append(box);
    this.surface = new Surface(this, this.canvas, this.canvas, {
      resize: () => this.#resized(),
      frame: (dt, now) => this.#guard(() => this.frame(dt, now)),
      wants: () => this.#animating && this.#shown,
      gone: () => this.dispose?.(),
      // A figure laid out for motion lays itself out anew for stillness, and back.
      motion: () => this.restart(),
      // At most 2× for the figures: on a 3× phone, rastering several full-width figures at 3×
      // while scrolling past them made long tasks (bench/figures.mjs,
      // bench/long.mjs); at 2× none, and their lines stay crisp. The hero keeps 3×.
    }, 2);
    this.ctx = this.surface.ctx;
  }

  /** Whether the reader asked for reduced motion (the surface reads it). */
  get reduced() {
    return this.surface.reduced;
  }

  /**
   * Whether the figure has drawn its first picture: its first layout and first draw come each
   * in a task of their own, after it connects (`#setUp`).
   */
  get shown() {
    return this.#shown;
  }

  /** Whether the figure plays (frames run while it is also on screen); a Play/Pause button follows it. */
  get animating() {
    return this.#animating;
  }

  set animating(on) {
    on = Boolean(on);
    const was = this.#animating;
    this.#animating = on;
    // A label that says what a press does, and no aria-pressed (which read "Play, pressed" on
    // a paused figure): one of the two patterns ARIA allows, not both at once.
    if (this.#play) this.#play.textContent = on ? 'Pause' : 'Play';
    // While it plays the status changes a few times a second: a screen reader hearing each
    // would talk over everything. It is read again when the figure stops (a pause, the end).
    this.status.setAttribute('aria-live', on ? 'off' : 'polite');
    if (was && !on) this.#announce();
    this.surface.schedule();
  }

  /**
   * The figure stopped: its last status now (a write the throttle held back lands at once), and
   * a polite live region reads it (it reads changes only: the text is emptied and put back).
   */
  #announce() {
    if (this.#flush) this.#pending();
    const text = this.status.textContent;
    this.status.textContent = '';
    queueMicrotask(() => { if (!this.status.textContent) this.status.textContent = text; });
  }

  /** The one Play/Pause button of a figure. */
  playButton() {
    this.#play = this.button('Play', () => (this.animating = !this.animating));
    return this.#play;
  }

  connectedCallback() {
    this.surface.connect();
    if (!this.Sampler && !this.status.textContent) this.status.textContent = LOADING;
    loadFor(this, this.constructor.load, (Sampler) => {
      this.Sampler = Sampler;
      // Measured in the next frame, not now: the sampler is often already loaded, and then this
      // runs in the task that defined the element, where reading its box laid the whole page out
      // once more (the longest tasks of a phone scrolling the explainer, bench/pages.mjs).
      requestAnimationFrame(() => this.isConnected && this.surface.measure(true));
    }, () => (this.status.textContent = UNLOADED));
  }

  disconnectedCallback() {
    this.surface.disconnect();
    this.#unset();
    this.dispose?.();
    this.size = { w: 0, h: 0 };
  }

  #resized() {
    if (!this.Sampler || this.#reserve()) return;
    if (!this.size.w) return this.#setUp();
    // Turned (turned.js): the figure lays out anew for the new shape. Paused, it stays paused
    // (a new layout starts playing).
    if (this.#shown && !this.#broken && turned(this.size.w, this.size.h, this.surface.w, this.surface.h)) {
      const playing = this.#animating;
      this.reshape();
      if (!playing) this.animating = false;
      return;
    }
    this.#fitTo();
    // Before the first draw a resize only refits: the draw to come uses the new fit.
    if (!this.#broken && this.#shown) this.#guard(() => this.draw());
  }

  /**
   * The first layout, then the first draw, each in tasks of their own (`later`): the figure's
   * module is evaluated and its element upgraded as it nears the viewport, and doing all of it
   * in that one task made the long tasks of a phone scrolling the page (bench/pages.mjs). A
   * `layout` written as a generator (`*layout()`) yields between the parts of its work, and the
   * first layout runs them in slices of about `sliceMs`, each slice a task: a figure that samples
   * twice and measures both (pt-shape-fill) made the longest task of a phone scrolling through.
   * No frame runs before the first draw (`wants`).
   */
  #setUp() {
    if (this.#setting) return;
    this.#setting = later(() => {
      this.#setting = 0;
      if (!this.isConnected || this.size.w || !this.surface.w) return;
      this.size = { w: this.surface.w, h: this.surface.h };
      this.#fitTo();
      this.#guard(() => {
        const parts = this.layout();
        if (parts?.next) this.#parts = parts;
      });
      this.#slice();
    });
  }

  /** The first layout's parts still to run (a generator's), or null. */
  #parts = null;

  /** Run parts of the first layout for about `sliceMs`; the rest, or the first draw, in a later task. */
  #slice() {
    this.#setting = 0;
    const start = performance.now();
    while (this.#parts && this.size.w) {
      this.#guard(() => this.#parts.next().done && (this.#parts = null));
      if (performance.now() - start >= this.constructor.sliceMs) break;
    }
    if (!this.size.w) return this.#unset();
    this.#setting = later(this.#parts ? () => this.#slice() : () => {
      this.#setting = 0;
      if (this.size.w) this.#draw();
    });
  }

  /** Cancel a first layout or draw still to come (a layout's parts end: its `finally` runs). */
  #unset() {
    if (this.#setting) cancel(this.#setting);
    this.#setting = 0;
    this.#parts?.return();
    this.#parts = null;
    this.#shown = false;
  }

  /** Draw the whole figure; frames may run from now on. */
  #draw() {
    this.#fitTo();
    this.#guard(() => this.draw());
    this.#shown = Boolean(this.size.w);
    this.surface.schedule();
  }

  /**
   * Give the status line the height the longest of its texts (`static statuses`, the base's, and
   * the one shown) takes at its width (status-height.js). When that moved the canvas, the canvas
   * is measured again, and that `resize` lays out or draws: true, nothing is left to do here.
   */
  #reserve() {
    const st = this.status, height = statusHeight(this.shadowRoot, st, [...BASE_STATUS, ...this.constructor.statuses, st.textContent]);
    return st.style.height !== height && ((st.style.height = height), this.surface.measure());
  }

  /** Scale and centre the model in the canvas. */
  #fitTo() {
    const { w, h, dpr } = this.surface, s = Math.min(w / this.size.w, h / this.size.h);
    this.#fit = { s, ox: (w - s * this.size.w) / 2, oy: (h - s * this.size.h) / 2 };
    this.ctx.setTransform(dpr * s, 0, 0, dpr * s, dpr * this.#fit.ox, dpr * this.#fit.oy);
  }

  /** Lay the figure out anew for the canvas as it is now (what Reset, Re-roll and Clear do). */
  restart() {
    if (!this.Sampler || !this.surface.w) return;
    this.#unset();
    this.size = { w: this.surface.w, h: this.surface.h };
    this.#fitTo();
    // All of it now: a Reset or a Re-roll draws the new layout in the same task.
    this.#guard(() => {
      const parts = this.layout();
      if (parts?.next) while (!parts.next().done);
    });
    if (this.size.w) this.#draw();
  }

  /**
   * A new layout for a canvas of another shape (see `#resized`). A figure that holds what the
   * reader did (planted colours, a step of the timeline) overrides it to carry that over.
   */
  reshape() {
    this.restart();
  }

  /** A pointer event's position in the figure's coordinates. */
  at(e) {
    const [x, y] = this.surface.local(e.clientX, e.clientY), f = this.#fit;
    return [(x - f.ox) / f.s, (y - f.oy) / f.s];
  }

  /** A point in the figure's coordinates, in client coordinates (the inverse of `at`). */
  client(x, y) {
    const r = this.canvas.getBoundingClientRect(), f = this.#fit;
    return [r.left + f.ox + x * f.s, r.top + f.oy + y * f.s];
  }

  /**
   * Run a subclass's `layout`, `draw` or `frame`. A figure given a size it cannot use (a few
   * pixels, or one that needs more grid cells than the sampler allows) stops and says so, once,
   * instead of throwing on every frame; the next Reset or first size tries again.
   */
  #guard(f) {
    try {
      f();
      this.#broken = null;
    } catch (e) {
      this.#animating = false;
      this.clear();
      this.status.textContent = unfit(this.size.w, this.size.h);
      if (this.#broken !== e.message) console.warn(`<${this.localName}>: ${e.message}`);
      this.#broken = e.message;
      this.size = { w: 0, h: 0 };
    }
  }

  /**
   * Build the figure's state for `this.size`: subclasses override. A generator (`*layout()`)
   * may `yield` between parts of the work: the first layout runs the parts in tasks of about
   * `sliceMs` each (`#setUp`), a Reset all at once.
   */
  layout() {}

  /** Draw everything from the state (after layout, and on every resize): subclasses override. */
  draw() {}

  /** One animation frame: subclasses override. */
  frame() {}

  #said = 0;
  #pending = null;
  /** The one flush of `#pending` that may be scheduled (0: none). */
  #flush = 0;

  /**
   * Set the status line, and run `also` (what else the figure shows that changes with it, as a
   * timeline's thumb) at the same moment. It is a live region (screen readers read each
   * change), so while the figure animates at most two changes a second reach the page (SAY_MS),
   * the last one always; a still figure (a Step, a Re-roll) shows its text at once. (Fewer DOM
   * changes are also fewer frames that lay out and paint, and those were the slowest of
   * Bridson's frames: bench/figures.mjs.)
   */
  say(text, also) {
    const now = performance.now(), write = () => {
      clearTimeout(this.#flush);
      this.#flush = 0;
      // The same words again would still be a DOM change: a layout and a paint for nothing.
      if (this.status.textContent !== text) {
        this.status.textContent = text;
        // Longer than `static statuses` allowed for (a message with a URL in it): the line grows
        // to show all of it, and the canvas, a line shorter, is redrawn (never re-laid) when
        // its ResizeObserver sees that.
        const st = this.status;
        if (st.scrollHeight > st.clientHeight + 1) st.style.height = `${st.scrollHeight}px`;
      }
      also?.();
      this.#said = performance.now();
    };
    if (!this.animating || now - this.#said >= SAY_MS) return write();
    // The last call's write wins: a direct one replaces any flush still scheduled, which,
    // firing late, would otherwise write again right after it.
    this.#pending = write;
    this.#flush ||= setTimeout(() => this.#pending(), SAY_MS - (now - this.#said));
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

  /**
   * A labelled range input; `onInput(value)`. `wide`: it takes the row's spare width (a
   * timeline). Set its value with `setSlider`, which shows the number too.
   */
  slider(label, min, max, step, value, onInput, wide = false) {
    const l = document.createElement('label');
    const input = document.createElement('input');
    Object.assign(input, { type: 'range', min, max, step, value });
    const shown = document.createElement('span');
    // The input and its number each fill a box of a fixed height that their contents cannot
    // resize (contain: strict), inside a box of the row: moving the thumb or changing the number
    // then lays out that box alone. Without it Chromium laid out the page from its root for each,
    // a good part of every frame of a playing timeline (bench/figures.mjs). The number's box is
    // wide enough for any value, so the controls never re-wrap as it changes.
    const track = document.createElement('span'), holder = document.createElement('span');
    // (A flex item of the label: a block box already.)
    Object.assign(track.style, wide ? { flex: '1' } : { width: '8rem' });
    Object.assign(input.style, { display: 'block', width: '100%', height: '44px', contain: 'strict' });
    Object.assign(shown.style, { display: 'block', width: `${String(max).length + 1}ch`, height: '1.4em', contain: 'strict', fontVariantNumeric: 'tabular-nums' });
    track.append(input);
    holder.append(shown);
    shown.textContent = String(value);
    // The number is for the eye: the slider's own value is read out, and as part of the label's
    // text it made the slider's name "r 24" (its value read twice, and a name that changes).
    shown.setAttribute('aria-hidden', 'true');
    // Where `setSlider` finds it.
    input.shown = shown;
    input.addEventListener('input', () => { shown.textContent = input.value; onInput(Number(input.value)); });
    l.append(label, track, holder);
    if (wide) l.style.flex = '1 1 16rem';
    this.controls.append(l);
    return input;
  }

  /** Move a slider (made by `slider`) to `value`, and show it, without calling its `onInput`. */
  setSlider(input, value) {
    input.value = String(value);
    input.shown.textContent = input.value;
  }

  /** Clear the whole canvas (margins included) to the page background. */
  clear(colour = BG) {
    this.ctx.save();
    this.ctx.setTransform(1, 0, 0, 1, 0, 0);
    paint(this.ctx, this.canvas.width, this.canvas.height, colour);
    this.ctx.restore();
  }
}
