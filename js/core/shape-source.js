// The hero's shape (`text`, `mask`, `mask-polygon`): the `mask` or `polygon` option its sampler
// fills, made anew for each size. Text and images are drawn into an offscreen canvas at the
// backing size (so the letters' edges are as sharp as the picture's pixels) and read back as a
// mask; the core stretches it over the domain in CSS pixels and seeds every piece (each letter).
// The sampler that takes shapes is loaded (load-shapes.js) only when one of these attributes is
// present: a page without them downloads none of it.

/** The attributes that give the hero a shape, the first present winning. */
export const SHAPES = ['text', 'mask', 'mask-polygon'];

/** Which shape attribute `el` has, or null. */
export const shapeOf = (el) => SHAPES.find((a) => el.hasAttribute(a)) ?? null;

/** What the shape is called where a click outside it says why nothing grew. */
export const outsideSaid = (kind) => (kind === 'text' ? 'Outside the letters: trees grow only inside them.' : 'Outside the shape: trees grow only inside it.');

/** The font the text is drawn in, at `px`: the `font-weight` and `font-family` attributes, else the element's computed ones. */
function font(el, px) {
  const cs = getComputedStyle(el);
  const weight = el.getAttribute('font-weight')?.trim() || cs.fontWeight, family = el.getAttribute('font-family')?.trim() || cs.fontFamily;
  return `${cs.fontStyle} ${weight} ${px}px ${family}`;
}

/**
 * What must be ready before the first layout: the page's web font for the text (drawn in a
 * fallback otherwise, and the letters would change under the growing trees), or the image.
 * Resolves to the image (or null).
 */
export async function prepare(el, kind) {
  if (kind === 'text') {
    await document.fonts?.load(font(el, 100), el.getAttribute('text') || ' ').catch(() => {});
    return null;
  }
  if (kind !== 'mask') return null;
  const img = new Image();
  // Its pixels are read back: a cross-origin image needs CORS (a same-origin one is unaffected).
  img.crossOrigin = 'anonymous';
  img.src = el.getAttribute('mask');
  await img.decode().catch(() => { throw new Error(`mask="${img.src}" could not be loaded as an image`); });
  return img;
}

/**
 * The share of the `w` × `h` box a shape option covers: what a reduced-motion plant grows is a
 * share of the shape, not of the box (seeds.js `growBudget`), or the first plant fills the letters.
 */
export function shareOf(shape, w, h) {
  if (shape.polygon) {
    const area = (ring) => Math.abs(ring.reduce((a, [x, y], i) => { const [u, v] = ring[(i + 1) % ring.length]; return a + x * v - u * y; }, 0)) / 2;
    const polygons = Array.isArray(shape.polygon[0]?.[0]?.[0]) ? shape.polygon : [shape.polygon];
    return Math.min(1, polygons.reduce((a, [outer, ...holes]) => a + area(outer) - holes.reduce((b, r) => b + area(r), 0), 0) / (w * h));
  }
  // As js/shape.js reads an image: inside where alpha × darkness reaches the threshold.
  const { image: { data }, threshold } = shape.mask;
  let n = 0;
  for (let j = 0; j < data.length; j += 4) if (data[j + 3] * (1 - (0.2126 * data[j] + 0.7152 * data[j + 1] + 0.0722 * data[j + 2]) / 255) >= threshold - 0.5) n++;
  return n / (data.length / 4);
}

/**
 * The sampler's shape option for a `w` × `h` CSS-pixel box at backing scale `dpr`:
 * `{ mask }` (text, an image) or `{ polygon }` (`mask-polygon`), or null with nothing to fill.
 */
export function shapeOptions(el, kind, image, w, h, dpr) {
  if (kind === 'mask-polygon') {
    // Normalised coordinates, 0..1 across and down the box: the shape keeps its place however the box is resized.
    let rings;
    try {
      rings = JSON.parse(el.getAttribute('mask-polygon'));
    } catch {
      throw new Error('mask-polygon must be JSON: rings [[[x, y], ...], ...] with x and y from 0 to 1');
    }
    const scale = (a) => (typeof a?.[0] === 'number' ? [a[0] * w, a[1] * h] : Array.isArray(a) ? a.map(scale) : a);
    return { polygon: scale(rings) };
  }
  const cols = Math.max(1, Math.round(w * dpr)), rows = Math.max(1, Math.round(h * dpr));
  const ctx = new OffscreenCanvas(cols, rows).getContext('2d', { willReadFrequently: true });
  ctx.scale(cols / w, rows / h);
  if (kind === 'text') {
    const text = el.getAttribute('text');
    ctx.font = font(el, 100);
    const m = ctx.measureText(text);
    const tw = m.actualBoundingBoxLeft + m.actualBoundingBoxRight, th = m.actualBoundingBoxAscent + m.actualBoundingBoxDescent;
    if (!(tw > 0 && th > 0)) return null;
    // Fitted: as large as the box holds, with a margin, centred on its ink (not its advance).
    const s = Math.min((0.92 * w) / tw, (0.8 * h) / th);
    ctx.font = font(el, 100 * s);
    ctx.fillText(text, (w - tw * s) / 2 + m.actualBoundingBoxLeft * s, (h - th * s) / 2 + m.actualBoundingBoxAscent * s);
  } else {
    // Contained: the whole picture, centred, its proportions kept.
    const s = Math.min(w / image.naturalWidth, h / image.naturalHeight);
    ctx.drawImage(image, (w - image.naturalWidth * s) / 2, (h - image.naturalHeight * s) / 2, image.naturalWidth * s, image.naturalHeight * s);
  }
  return { mask: { image: ctx.getImageData(0, 0, cols, rows), threshold: 128 } };
}
