// <poisson-tree>: Bridson's sampler growing a visible spanning tree on a canvas.
//
//   <script type="module" src="/js/poisson-tree.js"></script>
//   <poisson-tree radius="8" loop></poisson-tree>
//
// Attributes: radius (1-500, 8), tries (1-100, 30), speed (points per second; default: saturate
// in about 14 s), seed (integer), palette (CSS colours), background (CSS colour), line-width
// (0.1-20, 1.25), scheme ("classic", non-crossing, or "dense"), loop (boolean), hold (seconds a
// saturated canvas holds before a loop fades it, 0-60, 2.5).
// API: reset(), pause(), play(), addSeeds(x, y) (CSS pixels in the element); event "saturated".
import { load } from './core/load.js';
import { colourOf, drawEdges, paint } from './core/draw.js';
import { freshGroup, plantCross } from './core/seeds.js';
import { carry } from './core/carry.js';
import * as attr from './core/attributes.js';
import { Base, define, hostStyles } from './core/base.js';
import { Surface } from './core/surface.js';

import { BG as BACKGROUND, PALETTE } from './core/theme.js';
const FADE_MS = 900;
const FRAME_BUDGET_MS = 6; // stepping stops within a frame after this much time
const SATURATE_S = 14; // the default pace fills the canvas in about this long

export class PoissonTreeElement extends Base {
  static observedAttributes = ['radius', 'tries', 'speed', 'seed', 'palette', 'background', 'line-width', 'scheme', 'loop', 'hold'];

  #canvas;
  #ctx;
  /** Holds the canvas and, above it, the brief rings of clicks that found no room. */
  #layer;
  #Sampler = null;
  #sampler = null;
  #config = null;
  /** The canvas lifecycle (size, DPR, resize, visibility, frame loop), shared with the figures. */
  #surface;
  /** The next layout starts a new tree (a radius, tries, seed or scheme change) instead of carrying it. */
  #fresh = true;
  #drawn = 0;
  #group = 0;
  #state = 'idle'; // growing | saturated | fading
  #stateSince = 0;
  #cycles = 0;
  #carry = 0;
  #paused = false;
  #motion = null;
  #offMotion = null;

  /** Set to an array to collect { sample, draw, points } (ms) per growing frame; for benches. */
  frameStats = null;

  constructor() {
    super();
    const root = this.attachShadow({ mode: 'open' });
    hostStyles(root);
    this.#canvas = document.createElement('canvas');
    this.#canvas.setAttribute('part', 'canvas');
    // Styles through the CSSOM: allowed under a strict style-src, unlike inline <style>.
    Object.assign(this.#canvas.style, { display: 'block', width: '100%', height: '100%', touchAction: 'manipulation' });
    this.#layer = document.createElement('div');
    Object.assign(this.#layer.style, { position: 'relative', width: '100%', height: '100%', overflow: 'hidden' });
    this.#layer.append(this.#canvas);
    root.append(this.#layer);
    this.#surface = new Surface(this, this.#canvas, this, {
      resize: () => this.#layout(),
      frame: (dt, now) => this.#frame(dt, now),
      // A saturated canvas holds without `loop`, and always under reduced motion (no fading
      // cycles): no frames until a click or a reset.
      wants: () => Boolean(this.#sampler) && !this.#paused && !(this.#state === 'saturated' && (!this.hasAttribute('loop') || this.#reduced())),
      gone: () => this.#teardown(),
    });
    this.#ctx = this.#surface.ctx;
    this.#canvas.addEventListener('pointerdown', (e) => {
      const rect = this.#canvas.getBoundingClientRect();
      this.addSeeds(e.clientX - rect.left, e.clientY - rect.top);
    });
    // From the keyboard: focus the canvas, Enter or Space plants a cross at a random spot.
    this.#canvas.tabIndex = 0;
    this.#canvas.setAttribute('role', 'img');
    this.#canvas.setAttribute('aria-label', 'A tree of evenly spaced points growing from seeds, each region its own colour. Click, tap, or press Enter to plant five seeds in a new colour.');
    this.#canvas.addEventListener('keydown', (e) => {
      if (e.key !== 'Enter' && e.key !== ' ') return;
      e.preventDefault();
      this.addSeeds(Math.random() * this.#surface.w, Math.random() * this.#surface.h);
    });
  }

  connectedCallback() {
    this.#config = this.#readConfig();
    this.#surface.connect();
    this.#motion = matchMedia('(prefers-reduced-motion: reduce)');
    const onMotion = () => this.reset();
    this.#motion.addEventListener('change', onMotion);
    this.#offMotion = () => this.#motion.removeEventListener('change', onMotion);
    load().then((Sampler) => {
      this.#Sampler = Sampler;
      if (this.isConnected) this.#relayout();
    }, (e) => {
      console.error('<poisson-tree>: could not load the sampler', e);
      this.#setState('error');
      this.dispatchEvent(new ErrorEvent('error', { error: e, message: `could not load the sampler: ${e?.message ?? e}` }));
    });
  }

  disconnectedCallback() {
    this.#teardown();
  }

  /** Stop the loop, drop the observers and free the sampler (removed, or its document gone). */
  #teardown() {
    this.#surface.disconnect();
    this.#offMotion?.();
    this.#offMotion = null;
    this.#sampler?.free();
    this.#sampler = null;
    this.#fresh = true;
  }

  /** A new tree for the current size (an option that shapes the tree changed, or first load). */
  #relayout() {
    this.#fresh = true;
    this.#surface.measure(true);
  }

  attributeChangedCallback(name, old, value) {
    if (old === value || !this.#config) return;
    const before = this.#config;
    this.#config = this.#readConfig();
    const c = this.#config;
    if (['radius', 'tries', 'seed', 'scheme'].includes(name) && before[name] !== c[name]) this.#relayout();
    else if (name === 'background' || name === 'palette' || name === 'line-width') this.#redraw();
    else if (name === 'loop' || name === 'hold') this.#surface.schedule();
  }

  /** The live wasm Sampler (read its arrays; do not free it). Null before the module loads. */
  get sampler() {
    return this.#sampler;
  }

  /** The colours in use, indexed by group modulo length; set an array (or a string) to change them. */
  get palette() {
    return [...(this.#config ?? this.#readConfig()).palette];
  }

  set palette(v) {
    this.setAttribute('palette', Array.isArray(v) ? v.join(' ') : String(v));
  }

  // Attributes reflected as properties: `el.radius = 6` sets the attribute, `el.radius` reads the
  // value in use (the default when the attribute is missing or bad); null or undefined removes it.
  static {
    const props = { radius: 'radius', tries: 'tries', speed: 'speed', seed: 'seed', background: 'background', lineWidth: 'line-width', scheme: 'scheme', hold: 'hold' };
    for (const [prop, name] of Object.entries(props)) {
      Object.defineProperty(this.prototype, prop, {
        get() { return (this.#config ?? this.#readConfig())[prop]; },
        set(v) { v == null ? this.removeAttribute(name) : this.setAttribute(name, String(v)); },
      });
    }
    Object.defineProperty(this.prototype, 'loop', {
      get() { return this.hasAttribute('loop'); },
      set(v) { this.toggleAttribute('loop', Boolean(v)); },
    });
  }

  /**
   * "growing", "saturated", "fading"; "idle" before the first layout (no size yet, or the wasm
   * still loading); "error" if the wasm failed to load or no sampler fits this size (an `error`
   * event says why; a resize tries again).
   */
  get state() {
    return this.#state;
  }

  /** How many times the canvas saturated since it was attached. */
  get cycles() {
    return this.#cycles;
  }

  /** Clear the canvas and grow a new tree from a random seed. */
  reset() {
    if (!this.#sampler) return;
    this.#sampler.reset();
    this.#group = 0;
    this.#begin();
  }

  pause() {
    this.#paused = true;
    this.#surface.schedule();
  }

  play() {
    this.#paused = false;
    this.#surface.schedule();
  }

  /**
   * Five seeds in a small cross at (x, y) (CSS pixels), in a new colour that no point near the
   * spot has; children inherit it. Seeds closer than `radius` to a point are skipped; where none
   * fits (grown canvas), a ring in that colour shows the click and fades, and no colour is used
   * up. On a saturated canvas the click starts a fresh canvas from that spot. Returns how many
   * seeds were placed.
   */
  addSeeds(x, y) {
    const s = this.#sampler;
    if (!s || !Number.isFinite(x) || !Number.isFinite(y)) return 0;
    if (this.#state !== 'growing') {
      s.reset();
      this.#begin(false);
    }
    const group = freshGroup(s, x, y, this.#group, this.#config.palette.length);
    const placed = plantCross(s, x, y, group);
    if (placed === 0) {
      this.#ring(x, y, group);
      return 0;
    }
    this.#group = group;
    if (this.#reduced()) this.#finishNow();
    else this.#surface.schedule();
    return placed;
  }

  /** A ring at (x, y) that grows and fades (only fades, with reduced motion): "no room here". */
  #ring(x, y, group) {
    const d = 6 * this.#config.radius;
    const ring = document.createElement('div');
    ring.setAttribute('part', 'ring');
    Object.assign(ring.style, {
      position: 'absolute', left: `${x - d / 2}px`, top: `${y - d / 2}px`, width: `${d}px`, height: `${d}px`,
      boxSizing: 'border-box', borderRadius: '50%', border: `2px solid ${colourOf(this.#config.palette, group)}`, pointerEvents: 'none',
    });
    this.#layer.append(ring);
    const keys = this.#reduced() ? [{ opacity: 1 }, { opacity: 0 }] : [{ transform: 'scale(0.25)', opacity: 1 }, { transform: 'scale(1)', opacity: 0 }];
    ring.animate(keys, { duration: 700, easing: 'ease-out' }).onfinish = () => ring.remove();
  }

  #readConfig() {
    return {
      radius: attr.number(this, 'radius', 8, 1, 500),
      tries: attr.number(this, 'tries', 30, 1, 100, true),
      speed: attr.number(this, 'speed', 0, 1, 1e7, false, 'auto'),
      seed: attr.number(this, 'seed', undefined, 0, Number.MAX_SAFE_INTEGER, true, 'a random seed'),
      palette: attr.palette(this, 'palette', PALETTE),
      background: attr.colour(this, 'background', BACKGROUND),
      lineWidth: attr.number(this, 'line-width', 1.25, 0.1, 20),
      scheme: attr.choice(this, 'scheme', ['classic', 'dense']),
      hold: attr.number(this, 'hold', 2.5, 0, 60),
    };
  }

  #reduced() {
    return this.#motion?.matches ?? false;
  }

  /**
   * The surface has a new size (or a new tree was asked for): start a sampler for it, carrying
   * the tree over unless `#fresh`.
   */
  #layout() {
    if (!this.#Sampler) return;
    const { w, h, dpr } = this.#surface, force = this.#fresh;
    this.#fresh = false;
    const c = this.#config;
    // A resize keeps the tree (a change of radius, tries, seed or scheme forces a new one): the
    // old arrays are copied, the old sampler freed first (two alive at once would raise wasm
    // memory's high-water mark), and the points that fit carried to the new one.
    const s = this.#sampler;
    const old = !force && s?.length ? { positions: s.positions, parents: s.parents, groups: s.groups } : null;
    this.#sampler?.free();
    this.#sampler = null;
    try {
      this.#sampler = new this.#Sampler({
        width: w,
        height: h,
        radius: c.radius,
        tries: c.tries,
        seed: c.seed,
        scheme: c.scheme,
        nonCrossing: true,
      });
    } catch (e) {
      // A canvas too large for the radius (the grid cap), or for the memory left: stay blank
      // until resized, and say why in `state` and an event (was: `idle` for good, one warning).
      console.warn(`<poisson-tree>: ${e.message}`);
      this.#setState('error');
      this.dispatchEvent(new ErrorEvent('error', { error: e, message: e.message }));
      return;
    }
    if (old && carry(old, this.#sampler)) {
      this.#ctx.setTransform(dpr, 0, 0, dpr, 0, 0); // sizing the canvas reset it
      this.#setState('growing');
      this.#redraw();
      if (this.#reduced()) this.#finishNow();
      return;
    }
    this.#group = 0;
    this.#begin();
  }

  /**
   * Start a cycle on the current sampler: clear, then grow from a random seed; or, without
   * `seed`, wait for the caller's seeds (a click), which then grow (or, with reduced motion,
   * finish) from there. Filling now would put a random seed first and leave the click no room.
   */
  #begin(seed = true) {
    const { w, h, dpr } = this.#surface;
    this.#ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    paint(this.#ctx, w, h, this.#config.background);
    this.#drawn = 0;
    this.#carry = 0;
    this.#setState('growing');
    if (!seed) return;
    this.#sampler.step(); // the first step places the random seed
    if (this.#reduced()) this.#finishNow();
    else this.#surface.schedule();
  }

  #finishNow() {
    this.#sampler.fill();
    this.#drawNew();
    this.#saturated();
  }

  #redraw() {
    if (!this.#sampler) return;
    paint(this.#ctx, this.#surface.w, this.#surface.h, this.#config.background);
    this.#drawn = 0;
    this.#drawNew();
  }

  #drawNew() {
    const s = this.#sampler;
    const n = s.length;
    if (n > this.#drawn) {
      // Views are rebuilt on every read: a step may have grown wasm memory.
      const v = s.views(); // zero-copy: read now, before any other call on a sampler
      drawEdges(this.#ctx, v.positions, v.parents, v.groups, this.#drawn, n, this.#config.palette, this.#config.lineWidth);
      this.#drawn = n;
    }
  }

  #setState(state) {
    this.#state = state;
    this.#stateSince = performance.now();
  }

  #saturated() {
    this.#setState('saturated');
    this.#cycles++;
    // Bubbling and composed: a listener on any ancestor hears it, across shadow roots too.
    this.dispatchEvent(new Event('saturated', { bubbles: true, composed: true }));
  }

  /** Points per second: the attribute, or enough to saturate in about SATURATE_S seconds. */
  #pace() {
    if (this.#config.speed > 0) return this.#config.speed;
    const { w, h } = this.#surface;
    const expected = (0.6 * w * h) / (this.#config.radius * this.#config.radius);
    return Math.max(60, expected / SATURATE_S);
  }

  /** One frame of the surface's loop: grow, hold, or fade. */
  #frame(dt, now) {
    const s = this.#sampler;
    if (this.#state === 'growing') {
      this.#carry += (this.#pace() * dt) / 1000;
      const start = performance.now();
      // Step in chunks so the time budget holds whatever the pace.
      while (this.#carry >= 1 && !s.isDone && performance.now() - start < FRAME_BUDGET_MS) {
        const want = Math.min(Math.floor(this.#carry), 512);
        this.#carry -= want;
        s.stepPoints(want);
      }
      const sampled = performance.now();
      if (sampled - start >= FRAME_BUDGET_MS) this.#carry = Math.min(this.#carry, this.#pace());
      this.#drawNew();
      this.frameStats?.push({ sample: sampled - start, draw: performance.now() - sampled, points: s.length });
      if (s.isDone) this.#saturated();
    } else if (this.#state === 'saturated') {
      if (now - this.#stateSince > this.#config.hold * 1000) this.#setState('fading');
    } else if (this.#state === 'fading') {
      paint(this.#ctx, this.#surface.w, this.#surface.h, this.#config.background, 0.12);
      if (now - this.#stateSince > FADE_MS) this.reset();
    }
  }
}

define('poisson-tree', PoissonTreeElement);
