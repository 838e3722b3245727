import { CanvasElement } from '../core/canvas-element.js';
import { loadVariable } from '../core/load-variable.js';
import { label } from '../core/draw.js';

const PAPER = '#f3eee4';
const INK_DOT = '#16181d';
/** Seconds the stipple takes to grow, at the pace the figure steps. */
const GROW_S = 8;

/**
 * The image stippled when none is given: a lit sphere on a graded ground with its shadow,
 * computed per pixel (no file, no download), as RGBA like an ImageData: `{ data, width, height }`.
 */
export function scene(width, height) {
  const data = new Uint8ClampedArray(4 * width * height), s = Math.min(width, height);
  const [lx, ly, lz] = [-0.5, -0.62, 0.6].map((v, _, a) => v / Math.hypot(...a));
  for (let j = 0; j < height; j++) for (let i = 0; i < width; i++) {
    const x = (i + 0.5 - width * 0.5) / s, y = (j + 0.5 - height * 0.46) / s;
    // The ground: light at the top, darker towards the bottom, with the sphere's soft shadow.
    let lum = 0.9 - 0.5 * (j / height);
    const sh = ((x - 0.12) / 0.42) ** 2 + ((y - 0.33) / 0.1) ** 2;
    if (sh < 1) lum *= 0.45 + 0.55 * sh;
    const dx = x / 0.3, dy = y / 0.3, d2 = dx * dx + dy * dy;
    if (d2 < 1) {
      // Lambert with a little ambient light, and a highlight.
      const nz = Math.sqrt(1 - d2), dot = Math.max(0, dx * lx + dy * ly + nz * lz);
      lum = 0.02 + 0.9 * dot + 0.4 * dot ** 24;
    }
    const v = Math.round(255 * Math.min(1, Math.max(0, lum))), q = 4 * (j * width + i);
    data[q] = data[q + 1] = data[q + 2] = v;
    data[q + 3] = 255;
  }
  return { data, width, height };
}

/** Said under reduced motion, where the stipple is drawn finished at once, until Play asks for the motion. */
const STILL = ' Motion is reduced, so it is shown finished; Play grows it dot by dot, Restart draws another set.';
/** The status while it grows and once full: `n` dots, radii `min` to `max` px; `still`: STILL. */
const said = (n, done, min, max, still) => `${n} dots${done ? '' : ' so far'}; the radius runs from ${min.toFixed(1)} px where the picture is darkest to ${max.toFixed(1)} px where it is lightest.${still ? STILL : ''}`;

/**
 * Stippling: dots placed by a variable-radius Poisson-disc sampler (poisson-tree/variable's
 * `radii` from an image), growing live: dark where the radius is small, so the dots are dense,
 * light where it is large. Each dot's size follows its point's radius (its fourth root, so that
 * darkness, density × dot area, still falls steeply as the radius grows: as r^-1.5). `src` (a
 * same-origin image) or the `image` property (an ImageData) sets the picture; without either
 * it stipples `scene()`. `mask` (an image URL, stretched over the picture: inside where it is
 * opaque and dark) or `mask-alpha` (the picture's own alpha, inside where it is at least half
 * opaque) stipples only inside; the core seeds every piece of the mask.
 */
export class Stipple extends CanvasElement {
  // Not the messages about an image that failed, which name its URL: their line grows to fit.
  static statuses = [said(888888, false, 88.8, 88.8, true)];
  static label = 'A picture stippled by a Poisson-disc set whose radius follows its brightness: dense dots where it is dark.';
  static load = loadVariable;
  static observedAttributes = ['src', 'mask', 'mask-alpha'];
  #image = null;
  /** The `mask` attribute's image, read (an ImageData), or null. */
  #mask = null;
  #sampler = null;
  #finished = false;
  #seed = 7;
  /** The panel and the radius range of the current stipple. */
  art = null;
  /** Dots drawn so far (the frame draws only the new ones). */
  drawn = 0;
  constructor() {
    super();
    this.playButton();
    // A new set each time (with the same picture): under reduced motion, where Play has no growth
    // to show, a Restart that drew the same dots again looked like a dead button.
    this.button('Restart', () => { this.#seed++; this.restart(); });
  }
  /** The picture: an ImageData (or `{ data, width, height }` of RGBA bytes); re-stipples. */
  get image() {
    return this.#image;
  }
  set image(v) {
    this.#picture(v, 'The image given as the image property');
  }
  /** Take a picture, saying where it came from (the status names it if it cannot be used). */
  #picture(v, from) {
    this.#image = v;
    this.#from = from;
    this.#trouble = null;
    this.restart();
  }
  #from = '';
  get sampler() {
    return this.#sampler;
  }
  attributeChangedCallback(name, _, src) {
    if (name === 'mask-alpha' || (name === 'mask' && !src)) {
      this.#mask = null;
      return this.restart();
    }
    if (!src) return;
    this.#read(src, name === 'mask' ? (data) => { this.#mask = data; this.restart(); } : (data) => this.#picture(data, `The image at ${src}`));
  }
  /** Load the image at `src` and hand its pixels (an ImageData) to `then`, or say what went wrong. */
  #read(src, then) {
    const img = new Image();
    img.onload = () => {
      const c = document.createElement('canvas');
      [c.width, c.height] = [img.naturalWidth, img.naturalHeight];
      const g = c.getContext('2d', { willReadFrequently: true });
      g.drawImage(img, 0, 0);
      let data;
      try {
        data = g.getImageData(0, 0, c.width, c.height);
      } catch (e) {
        return this.#problem(`The image at ${src} cannot be read (is it on another origin?): ${e.message}`);
      }
      then(data);
    };
    img.onerror = () => this.#problem(`The image at ${src} could not be loaded.`);
    img.src = src;
  }
  /** The sampler's `mask` option: the `mask` image, or with `mask-alpha` the picture's own alpha; undefined without. */
  #maskOf(image) {
    if (this.hasAttribute('mask-alpha')) {
      const data = new Uint8Array(image.width * image.height);
      for (let i = 0; i < data.length; i++) data[i] = image.data[4 * i + 3];
      return { data, cols: image.width, rows: image.height, threshold: 128 };
    }
    return this.#mask ? { image: this.#mask, threshold: 128 } : undefined;
  }
  /** What went wrong with the last `src`, until a picture comes (`image`): the status meanwhile. */
  #trouble = null;
  /** Stop where it is and say what went wrong; a redraw (a resize) says it again, not the progress. */
  #problem(text) {
    this.animating = false;
    this.#trouble = text;
    this.#report();
  }
  /** The picture, its sampler, the dots to expect: a part a slice (the base runs the first layout so). */
  *layout() {
    const { w, h } = this.size, pad = 8, pw = w - 2 * pad, ph = h - 2 * pad;
    // The radius range scales with the panel: about 9 000 dots on a 720 × 340 panel.
    const min = Math.max(1.2, Math.sqrt(pw * ph) / 360), max = 6 * min;
    const image = this.#image ?? scene(Math.max(2, Math.round(pw / 3)), Math.max(2, Math.round(ph / 3)));
    yield;
    this.#sampler?.free();
    this.#sampler = this.art = null;
    const mask = this.#maskOf(image);
    let s;
    try {
      s = this.#sampler = new this.Sampler({ width: pw, height: ph, radii: { image, min, max, gamma: 1.4 }, mask, seed: this.#seed });
    } catch (e) {
      // Not the base's "cannot be drawn at this size": the picture (or its mask) is at fault, so say which.
      if (!this.#image && !mask) throw e;
      this.clear();
      this.#problem(`${this.#image ? this.#from : 'The picture'}${mask ? ' with its mask' : ''} cannot be stippled: ${e.message}`);
      return;
    }
    // A few seeds across the paper, so that the growth reads as the picture filling in. Not in a
    // mask: the core seeds each of its pieces, and seeds given first would leave it to them.
    if (!mask) for (let k = 0; k < 5; k++) s.addSeed(pw * (0.1 + 0.2 * k), ph * (k % 2 ? 0.3 : 0.7), 0);
    yield;
    // The expected number of dots: about 0.62 / r² a unit of area, summed over the picture.
    let expected = 0;
    const px = image.data, cell = (pw * ph) / (image.width * image.height);
    for (let q = 0; q < px.length; q += 4) {
      const a = px[q + 3] / 255, lum = ((0.2126 * px[q] + 0.7152 * px[q + 1] + 0.0722 * px[q + 2]) / 255) * a + 1 - a;
      const r = min + (max - min) * lum ** 1.4;
      expected += (0.62 * cell) / (r * r);
    }
    this.art = { pad, pw, ph, min, max, expected };
    this.drawn = 0;
    this.#finished = false;
    // Reduced motion: the end state, filled a slice at a time (a Restart fills it at once).
    if (this.reduced && !this.#watch) while (!s.isDone) { s.stepPoints(1000); yield; }
    this.animating = !this.reduced || this.#watch;
  }
  /**
   * A new shape (a phone turned): a new stipple for the new panel, grown at once to the share
   * of its dots the old one had, so it goes on from where it was (was: it started over).
   */
  reshape() {
    const old = this.#sampler, done = old?.isDone, share = old && this.art ? old.length / this.art.expected : 0;
    super.reshape();
    const s = this.#sampler;
    if (!s || !this.art || !share) return;
    if (done) s.fill();
    else s.stepPoints(Math.max(0, Math.ceil(share * this.art.expected) - s.length));
    this.#finished = s.isDone;
    // (Paused, it stays paused: the base sees to that.)
    if (s.isDone) this.animating = false;
    this.draw();
  }
  frame(dt) {
    const s = this.#sampler;
    if (!s) return;
    // Play on the finished stipple of reduced motion: the reader asked for the motion; a new
    // set grown dot by dot.
    if (this.reduced && !this.#watch) {
      this.#watch = true;
      return this.restart();
    }
    // Play on a stipple that finished plays it again.
    if (this.#finished) {
      this.restart();
      return;
    }
    s.stepPoints(Math.max(1, Math.ceil((this.art.expected * dt) / 1000 / GROW_S)));
    this.#dots(this.drawn, s.length);
    this.#report();
    if (s.isDone) {
      this.animating = false;
      this.#finished = true;
    }
  }
  draw() {
    if (!this.art) return;
    const ctx = this.ctx, { pad, pw, ph } = this.art;
    this.clear();
    ctx.fillStyle = PAPER;
    ctx.fillRect(pad, pad, pw, ph);
    this.drawn = 0;
    this.#dots(0, this.#sampler?.length ?? 0);
    if (!this.#sampler?.length) label(ctx, 'stippling…', pad + pw / 2, pad + ph / 2, INK_DOT, 'center', 14);
    this.#report();
  }
  /** Dots `from` to `to`, each sized by its point's radius. */
  #dots(from, to) {
    if (to <= from) return;
    const ctx = this.ctx, { pad, min } = this.art, { positions, radii } = this.#sampler.views();
    ctx.fillStyle = INK_DOT;
    ctx.beginPath();
    for (let i = from; i < to; i++) {
      const x = pad + positions[2 * i], y = pad + positions[2 * i + 1], d = 0.55 * min * (radii[i] / min) ** 0.25;
      ctx.moveTo(x + d, y);
      ctx.arc(x, y, d, 0, Math.PI * 2);
    }
    ctx.fill();
    this.drawn = to;
  }
  #report() {
    const s = this.#sampler, { min, max } = this.art ?? {};
    this.say(this.#trouble ?? (s ? said(s.length, s.isDone, min, max, this.reduced && !this.#watch) : ''));
  }
  /** Play was pressed under reduced motion: the reader asked to watch, so the stipples grow. */
  #watch = false;
  dispose() {
    this.#sampler?.free();
    this.#sampler = null;
  }
}
