// <poisson-tree>: Bridson's sampler growing a visible spanning tree on a canvas.
//
//   <script type="module" src="/js/poisson-tree.js"></script>
//   <poisson-tree radius="8" loop></poisson-tree>
//
// Attributes: radius (1-500, 8), tries (1-100, 30), speed (points per second; default: saturate
// in about 14 s), seed (integer), palette (CSS colours), background (CSS colour), line-width
// (0.1-20, 1.25), scheme ("classic", non-crossing, or "dense"), loop (boolean), hold (seconds a
// saturated canvas holds before a loop fades it, 0-60, 2.5), max-pixel-ratio (the backing
// store's most device pixels a CSS pixel, 1-3, 2), height (a CSS length, or px: the element's
// height, for pages whose policy forbids a style attribute), colours (1-7, 1: how many colours a
// tree starts from), hint (boolean, or its text: "Tap to plant a colour" shown over the canvas
// until the first plant), text (grow inside these letters, drawn in the element's computed
// font-family and font-weight, or the font-family and font-weight attributes, fitted to the box),
// mask (an image URL: grow where it is dark and opaque, the picture fitted to the box),
// mask-polygon (JSON rings, x and y from 0 to 1 across the box): shapes load poisson-tree/variable.
// CSS: --pt-background, --pt-palette, --pt-line-width (the attributes win); parts canvas,
// pause, ring, cursor, hint.
// API: reset(), pause(), play(), addSeeds(x, y) (CSS pixels in the element); event "saturated".
import { load, loadFor } from './core/load.js';
import { colourOf, drawEdges, paint } from './core/draw.js';
import { freshGroup, growBudget, plantCross } from './core/seeds.js';
import { carry } from './core/carry.js';
import * as attr from './core/attributes.js';
import { Base, define, hostStyles } from './core/base.js';
import { Surface } from './core/surface.js';
import { onTap } from './core/tap.js';
import { defaultBackground, isLight, LIGHT_PALETTE, PALETTE } from './core/theme.js';
import { outsideSaid, prepare, SHAPES, shapeOf, shapeOptions, shareOf } from './core/shape-source.js';
import { loadShapes } from './core/load-shapes.js';

const FADE_MS = 900;
const FRAME_BUDGET_MS = 6; // stepping stops within a frame after this much time
const SATURATE_S = 14; // the default pace fills the canvas in about this long

export class PoissonTreeElement extends Base {
  static observedAttributes = ['radius', 'tries', 'speed', 'seed', 'palette', 'background', 'line-width', 'scheme', 'loop', 'hold', 'max-pixel-ratio', 'height', 'colours', 'hint', ...SHAPES, 'font-family', 'font-weight'];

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
  #state = 'idle'; // growing | saturated
  #stateSince = 0;
  #cycles = 0;
  #carry = 0;
  #paused = false;
  /** The visible Pause/Play button (WCAG 2.2.2: anything that moves for over 5 s can be paused). */
  #pause;
  /** A polite live region: what a plant did ("colour 3 planted", "no room here"). */
  #said;
  /** The keyboard's planting spot (CSS px), moved by the arrow keys, and its mark. */
  #at = null;
  #mark;
  #offTheme = null;
  /** The "tap to plant" label (`hint`), until the first plant. */
  #hint;
  #planted = false;
  /** The fading copy of the last picture, while it fades. */
  #fading = null;
  /** The shape attribute in use (shape-source.js), its loaded image, and the option the sampler got. */
  #kind = null;
  #image = null;
  #shape = null;
  /** The share of the canvas the shape covers (1 without one). */
  #share = 1;
  /** The canvas size the tree was last grown anew for (carry.js `laid`). */
  #laid = null;
  /** The points a resize cut from their parents (carry.js `cut`): drawn without a seed's dot. */
  #cut = new Set();

  /** Set to an array to collect { sample, draw, points } (ms) per growing frame; for benches. */
  frameStats = null;

  constructor() {
    super();
    const root = this.attachShadow({ mode: 'open' });
    hostStyles(root);
    this.#canvas = document.createElement('canvas');
    this.#canvas.setAttribute('part', 'canvas');
    // Styles through the CSSOM: allowed under a strict style-src, unlike inline <style>.
    // The focus ring inside the box: the layer clips what is outside it.
    Object.assign(this.#canvas.style, { display: 'block', width: '100%', height: '100%', touchAction: 'manipulation', outlineOffset: '-3px' });
    this.#layer = document.createElement('div');
    Object.assign(this.#layer.style, { position: 'relative', width: '100%', height: '100%', overflow: 'hidden' });
    this.#pause = document.createElement('button');
    Object.assign(this.#pause, { type: 'button', textContent: 'Pause' });
    this.#pause.setAttribute('part', 'pause');
    this.#pause.setAttribute('aria-label', 'Pause the animation');
    Object.assign(this.#pause.style, { position: 'absolute', top: '0.5rem', right: '0.5rem', opacity: '0.85' });
    this.#pause.addEventListener('click', () => (this.#paused ? this.play() : this.pause()));
    this.#said = document.createElement('div');
    this.#said.setAttribute('aria-live', 'polite');
    // Read, not seen (the usual visually-hidden box).
    Object.assign(this.#said.style, { position: 'absolute', width: '1px', height: '1px', overflow: 'hidden', clipPath: 'inset(50%)', whiteSpace: 'nowrap' });
    this.#mark = this.#markAt();
    // A reader who never reads the page's text still learns that a tap plants (`hint`): a label
    // over the canvas, gone with the first plant. Seen, not read: the canvas's label says it.
    this.#hint = document.createElement('div');
    this.#hint.setAttribute('part', 'hint');
    this.#hint.setAttribute('aria-hidden', 'true');
    Object.assign(this.#hint.style, { position: 'absolute', top: '0.5rem', left: '0.5rem', padding: '0.45rem 0.8rem', borderRadius: '999px', background: 'rgba(13, 17, 23, 0.75)', color: '#e6edf3', font: '14px system-ui, sans-serif', pointerEvents: 'none' });
    this.#layer.append(this.#canvas, this.#mark, this.#hint, this.#pause, this.#said);
    root.append(this.#layer);
    this.#surface = new Surface(this, this.#canvas, this, {
      resize: () => this.#layout(),
      frame: (dt, now) => this.#frame(dt, now),
      // A saturated canvas holds without `loop`: no frames until a click or a reset. Under
      // reduced motion no frames at all: each plant grows at once (#growNow), and nothing fades.
      wants: () => Boolean(this.#sampler) && !this.#paused && !this.#reduced() && !(this.#state === 'saturated' && !this.hasAttribute('loop')),
      gone: () => this.#teardown(),
      motion: () => this.reset(),
    }, 2);
    this.#ctx = this.#surface.ctx;
    // A tap or a click, not a swipe that starts a scroll (tap.js).
    onTap(this.#canvas, (e) => {
      const rect = this.#canvas.getBoundingClientRect();
      this.addSeeds(e.clientX - rect.left, e.clientY - rect.top);
    });
    // From the keyboard: focus the canvas, the arrow keys move a planting cursor (its mark shows
    // where), Enter or Space plants there.
    this.#canvas.tabIndex = 0;
    this.#canvas.setAttribute('role', 'img');
    this.#canvas.setAttribute('aria-label', 'A tree of evenly spaced points growing from seeds, each region its own colour. Click, tap, or press Enter to plant five seeds in a new colour; the arrow keys move where.');
    this.#canvas.addEventListener('keydown', (e) => this.#key(e));
    this.#canvas.addEventListener('blur', () => (this.#mark.hidden = true));
  }

  connectedCallback() {
    this.#config = this.#readConfig();
    this.#sized();
    this.#hinted();
    this.#surface.maxScale = this.#config.maxPixelRatio;
    this.#surface.connect();
    // A --pt-* property changed (the host's stylesheet transitions them, discretely, so that a
    // change fires `transitionend`, by when the new value is the computed one: no polling), or
    // the colour scheme did: redraw in the new colours.
    const off = { signal: (this.#offTheme = new AbortController()).signal }, themed = (e) => e.propertyName?.startsWith('--pt-') !== false && this.#themed();
    this.addEventListener('transitionend', themed, off);
    matchMedia('(prefers-color-scheme: light)').addEventListener('change', themed, off);
    this.#load();
  }

  /** Load the sampler this element needs (the shape-capable one with a shape), and what its shape needs, then lay out. */
  #load() {
    const kind = shapeOf(this);
    // No layout with the other kind's sampler meanwhile (the plain one refuses a shape).
    if (kind !== this.#kind) [this.#Sampler, this.#kind] = [null, kind];
    const loader = kind ? () => Promise.all([loadShapes(), prepare(this, kind)]).then(([S, image]) => ((this.#image = image), S)) : load;
    loadFor(this, loader, (Sampler) => {
      if (kind !== this.#kind) return; // a later change of shape loads its own
      this.#Sampler = Sampler;
      if (this.isConnected) this.#relayout();
    }, () => this.#setState('error'));
  }

  /** The shape the sampler fills: `{ mask }` or `{ polygon }` as given to it (CSS pixels), or null. */
  get shape() {
    return this.#shape;
  }

  /** The mark of the keyboard's planting spot: a ring, shown while the canvas has focus. */
  #markAt() {
    const m = document.createElement('div');
    m.setAttribute('part', 'cursor');
    m.hidden = true;
    Object.assign(m.style, { position: 'absolute', width: '24px', height: '24px', margin: '-12px 0 0 -12px', boxSizing: 'border-box', borderRadius: '50%', border: '2px solid currentColor', pointerEvents: 'none', color: '#58a6ff' });
    return m;
  }

  /** Arrow keys move the planting spot by 4 radii (1 with Shift); Enter or Space plants there. */
  #key(e) {
    const { w, h } = this.#surface, step = (e.shiftKey ? 1 : 4) * this.#config.radius;
    const move = { ArrowLeft: [-step, 0], ArrowRight: [step, 0], ArrowUp: [0, -step], ArrowDown: [0, step] }[e.key];
    if (!move && e.key !== 'Enter' && e.key !== ' ') return;
    e.preventDefault();
    this.#at ??= [w / 2, h / 2];
    if (move) this.#at = [Math.min(w, Math.max(0, this.#at[0] + move[0])), Math.min(h, Math.max(0, this.#at[1] + move[1]))];
    else this.addSeeds(...this.#at);
    Object.assign(this.#mark.style, { left: `${this.#at[0]}px`, top: `${this.#at[1]}px` });
    this.#mark.hidden = false;
  }

  /** Show the `hint` attribute's label (its text, or the default for a finger or a mouse) until the first plant. */
  #hinted() {
    const text = this.getAttribute('hint')?.trim();
    this.#hint.hidden = this.#planted || text == null;
    this.#hint.textContent = text || `${matchMedia('(pointer: coarse)').matches ? 'Tap' : 'Click'} to plant a new colour`;
  }

  /** The height this element set on itself (from its `height` attribute), to undo it alone. */
  #height = '';

  /** The `height` attribute as the element's own height (CSSOM: allowed by a strict style-src). */
  #sized() {
    const raw = this.getAttribute('height')?.trim();
    let h = raw && (/^\d+(\.\d+)?$/.test(raw) ? `${raw}px` : raw);
    if (h && !CSS.supports('height', h)) {
      console.warn(`<poisson-tree>: ignoring height="${raw}" (expected a CSS length, or a number of px)`);
      h = '';
    }
    // A height the page set itself stays, unless the attribute asks for another.
    if (h) this.style.height = h;
    else if (this.#height && this.style.height === this.#height) this.style.height = '';
    this.#height = h;
  }

  disconnectedCallback() {
    this.#teardown();
  }

  /** Stop the loop, drop the observers and free the sampler (removed, or its document gone). */
  #teardown() {
    this.#surface.disconnect();
    this.#offTheme?.abort();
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
    // A new shape, or the text's font: drawn (and loaded) anew, a new tree.
    else if (SHAPES.includes(name) || (name.startsWith('font-') && this.#kind === 'text')) this.#load();
    else if (name === 'height') this.#sized();
    else if (name === 'hint') this.#hinted();
    else if (name === 'max-pixel-ratio') { this.#surface.maxScale = c.maxPixelRatio; this.#surface.measure(); }
  }

  /** The page's --pt-* properties or its colour scheme changed: redraw in the new colours. */
  #themed() {
    if (!this.#config) return;
    const before = this.#config;
    this.#config = this.#readConfig();
    if (['background', 'lineWidth'].some((k) => before[k] !== this.#config[k]) || before.palette.join() !== this.#config.palette.join()) this.#redraw();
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
    const props = { radius: 'radius', tries: 'tries', speed: 'speed', seed: 'seed', background: 'background', lineWidth: 'line-width', scheme: 'scheme', hold: 'hold', maxPixelRatio: 'max-pixel-ratio' };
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
   * "growing" or "saturated" (a loop's fade runs over a new tree, growing); "idle" before the
   * first layout (no size yet, or the wasm still loading); "error" if the wasm failed to load or
   * no sampler fits this size (an `error` event says why; a resize tries again).
   */
  get state() {
    return this.#state;
  }

  /** How many times the canvas saturated since it was attached. */
  get cycles() {
    return this.#cycles;
  }

  /** Fade the picture out and grow a new tree from a random seed. */
  reset() {
    if (!this.#sampler) return;
    this.#playing();
    this.#fadeOut();
    this.#sampler.reset();
    this.#group = 0;
    this.#begin();
  }

  pause() {
    this.#paused = true;
    this.#playing();
  }

  play() {
    this.#paused = false;
    this.#playing();
  }

  #playing() {
    this.#pause.textContent = this.#paused ? 'Play' : 'Pause';
    this.#pause.setAttribute('aria-label', `${this.#paused ? 'Play' : 'Pause'} the animation`);
    // Under reduced motion nothing moves (each plant grows at once): nothing to pause.
    this.#pause.hidden = this.#reduced();
    this.#surface.schedule();
  }

  /**
   * Five seeds in a small cross at (x, y) (CSS pixels), in a new colour that no point near the
   * spot has; children inherit it. Seeds closer than `radius` to a point are skipped; where none
   * fits (grown canvas), a ring in that colour shows the click and fades, and no colour is used
   * up. On a saturated canvas the click starts a fresh canvas from that spot, the old picture
   * fading out over it. With reduced motion each click grows its region by a fixed share of the
   * canvas at once (growBudget), so the regions still meet. Returns how many seeds were placed.
   */
  addSeeds(x, y) {
    const s = this.#sampler;
    if (!s || !Number.isFinite(x) || !Number.isFinite(y)) return 0;
    const why = new Set();
    if (this.#state !== 'growing') {
      // Outside the shape, the finished picture stays (a new one would have nowhere to start):
      // the cross is tried on it first, where inside the shape only a gap would take a seed.
      if (this.#shape) {
        if (!plantCross(s, x, y, this.#group, why) && !why.has('tooClose')) return this.#nothing(x, y, this.#group, why);
        why.clear();
      }
      this.#fadeOut();
      s.reset();
      this.#begin(false);
      // With a shape, the first step seeds a piece, and the others as growth stops (the core
      // seeds every piece of a sampler that started empty, not of one given seeds first).
      if (this.#shape) s.step();
    }
    const group = freshGroup(s, x, y, this.#group, this.#config.palette.length);
    const placed = plantCross(s, x, y, group, why);
    if (placed === 0) return this.#nothing(x, y, group, why);
    this.#group = group;
    this.#say(`Colour ${(group % this.#config.palette.length) + 1} planted.`);
    if (!this.#planted) {
      // The hint has done its work: it fades (at once with reduced motion).
      this.#planted = true;
      const hint = this.#hint;
      if (this.#reduced() || hint.hidden) hint.hidden = true;
      else hint.animate([{ opacity: 1 }, { opacity: 0 }], { duration: FADE_MS, fill: 'forwards' }).onfinish = () => (hint.hidden = true);
    }
    if (this.#reduced()) this.#growNow();
    else this.#surface.schedule();
    return placed;
  }

  /** Nothing planted: a ring where, and why (no room, or outside the shape). */
  #nothing(x, y, group, why) {
    this.#ring(x, y, group);
    this.#say(why.has('tooClose') ? 'No room here: every spot near it is taken.' : outsideSaid(this.#kind));
    return 0;
  }

  #say(text) {
    // The same words twice in a row are still read: the region is emptied first.
    this.#said.textContent = '';
    requestAnimationFrame(() => (this.#said.textContent = text));
  }

  /**
   * A copy of the picture over the canvas, fading out on the compositor (no frame redraws the
   * canvas for it), while the new tree draws beneath; at once with reduced motion.
   */
  #fadeOut() {
    // One copy at most (memory bounded however fast the clicks come): a newer picture replaces it.
    this.#fading?.remove();
    if (this.#reduced() || !this.#drawn || !this.#surface.w) return;
    const old = (this.#fading = document.createElement('canvas'));
    Object.assign(old, { width: this.#canvas.width, height: this.#canvas.height });
    old.setAttribute('part', 'fading');
    old.getContext('2d').drawImage(this.#canvas, 0, 0);
    Object.assign(old.style, { position: 'absolute', inset: '0', width: '100%', height: '100%', pointerEvents: 'none' });
    this.#canvas.after(old);
    old.animate([{ opacity: 1 }, { opacity: 0 }], { duration: FADE_MS, easing: 'ease-in' }).onfinish = () => old.remove();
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
    // The attribute, then the page's --pt-* property, then the default: under a light colour
    // scheme a transparent background, and on a transparent or light one a palette that reads
    // on light and dark (theme.js).
    const background = attr.colour(this, 'background', defaultBackground(), '--pt-background');
    return {
      radius: attr.number(this, 'radius', 8, 1, 500),
      tries: attr.number(this, 'tries', 30, 1, 100, true),
      speed: attr.number(this, 'speed', 0, 1, 1e7, false, undefined, 'auto'),
      seed: attr.number(this, 'seed', undefined, 0, Number.MAX_SAFE_INTEGER, true, undefined, 'a random seed'),
      palette: attr.palette(this, 'palette', isLight(background) ? LIGHT_PALETTE : PALETTE, '--pt-palette'),
      background,
      lineWidth: attr.number(this, 'line-width', 1.25, 0.1, 20, false, '--pt-line-width'),
      scheme: attr.choice(this, 'scheme', ['classic', 'dense']),
      hold: attr.number(this, 'hold', 2.5, 0, 60),
      maxPixelRatio: attr.number(this, 'max-pixel-ratio', 2, 1, 3),
      colours: attr.number(this, 'colours', 1, 1, 7, true),
    };
  }

  #reduced() {
    return this.#surface.reduced;
  }

  /**
   * The surface has a new size (or a new tree was asked for): start a sampler for it, carrying
   * the tree over unless `#fresh`.
   */
  #layout() {
    if (!this.#Sampler) return;
    this.#playing();
    const { w, h, dpr } = this.#surface;
    // A shape is drawn anew for the new size (letters refitted): a new tree, not the old carried.
    const force = this.#fresh || Boolean(this.#kind);
    this.#fresh = false;
    const c = this.#config;
    this.#at = null;
    // A resize keeps the tree (a change of radius, tries, seed or scheme forces a new one): the
    // old arrays are copied, the old sampler freed first (two alive at once would raise wasm
    // memory's high-water mark), and the tree carried to the new one (carry.js: the points a
    // window of the old shows, or on a turned canvas a tree grown anew in their place).
    const s = this.#sampler;
    const old = !force && s?.length ? { positions: s.positions, parents: s.parents, groups: s.groups, width: s.width, height: s.height, cut: this.#cut } : null;
    this.#sampler?.free();
    this.#sampler = null;
    try {
      this.#shape = this.#kind ? shapeOptions(this, this.#kind, this.#image, w, h, dpr) : null;
      this.#share = this.#shape ? shareOf(this.#shape, w, h) : 1;
      this.#sampler = new this.#Sampler({
        ...this.#shape,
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
    // Under reduced motion no frame grows the new area: the tree grows at once to the old share.
    const kept = old && carry(old, this.#sampler, { laid: this.#laid, grow: this.#reduced() });
    if (kept?.n) {
      if (kept.anew) this.#laid = [w, h];
      this.#cut = new Set(kept.cut);
      this.#ctx.setTransform(dpr, 0, 0, dpr, 0, 0); // sizing the canvas reset it
      this.#setState('growing');
      this.#redraw();
      return;
    }
    this.#group = 0;
    this.#begin();
  }

  /**
   * Start a cycle on the current sampler: clear, then grow from a random seed; or, without
   * `seed`, wait for the caller's seeds (a click), which then grow from there (with reduced
   * motion, by a budget at once). Growing now would put a random seed first and leave the click
   * no room.
   */
  #begin(seed = true) {
    const { w, h, dpr } = this.#surface;
    this.#laid = [w, h];
    this.#cut = new Set();
    this.#ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    paint(this.#ctx, w, h, this.#config.background);
    this.#drawn = 0;
    this.#carry = 0;
    this.#setState('growing');
    if (!seed) return;
    const s = this.#sampler;
    s.step(); // the first step places the random seed
    // `colours`: the others start at once, spread from the first over the canvas by the R2
    // sequence's steps (as even as a few points get), so the regions meet within seconds instead
    // of one colour growing alone until a click.
    const [x, y] = s.positions;
    // In a shape the sequence goes on past the spots outside it (64 steps at most).
    for (let k = 1, j = 1; k < this.#config.colours && j < 64; j++) if (s.addSeed((x + j * 0.7549 * w) % w, (y + j * 0.5698 * h) % h, k).placed || !this.#shape) k++;
    this.#group = this.#config.colours - 1;
    if (this.#reduced()) this.#growNow();
    else this.#surface.schedule();
  }

  /** Reduced motion: grow a fixed share of the canvas at once (a still picture, no frames). */
  #growNow() {
    const s = this.#sampler;
    s.stepPoints(growBudget(s, this.#share));
    this.#drawNew();
    if (s.isDone) this.#saturated();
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
      drawEdges(this.#ctx, v.positions, v.parents, v.groups, this.#drawn, n, this.#config.palette, this.#config.lineWidth, this.#cut);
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
    const expected = (0.6 * this.#share * w * h) / (this.#config.radius * this.#config.radius);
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
      if (now - this.#stateSince > this.#config.hold * 1000) this.reset();
    }
  }
}

define('poisson-tree', PoissonTreeElement);
