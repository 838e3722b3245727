// The one theme: the colours every element draws with (the hero's palette and background are
// its attributes' defaults; the figures use the same), and how a page sets them: an attribute
// wins, then the CSS custom properties --pt-background, --pt-palette (colours separated by
// spaces) and --pt-line-width on the element or any ancestor, then the defaults below.

/** The page and canvas background. */
export const BG = '#0d1117';
/** Text and points on the background. */
export const INK = '#e6edf3';
/** Grid lines, axes. */
export const DIM = '#30363d';
/** Active points. */
export const ACTIVE = '#feca57';
/** Accepted candidates. */
export const OK = '#1dd1a1';
/** Rejected candidates. */
export const BAD = '#ff6b6b';
/** Group g is drawn in PALETTE[g % PALETTE.length]. */
export const PALETTE = ['#ff6b6b', '#feca57', '#48dbfb', '#1dd1a1', '#ff9ff3', '#54a0ff', '#f8f9fa'];
/**
 * The palette on a light or transparent background: each colour has a contrast of at least 3:1
 * (WCAG's for graphics) against white and against BG, so it reads on either (PALETTE's white
 * and yellow vanish on a light page).
 */
export const LIGHT_PALETTE = ['#e03131', '#1c7ed6', '#2f9e44', '#e8590c', '#ae3ec9', '#0c8599', '#d6336c'];

/** The default background: BG, or transparent (the page shows through) under a light scheme. */
export function defaultBackground(win = globalThis) {
  return win.matchMedia?.('(prefers-color-scheme: light)').matches ? 'transparent' : BG;
}

/** Whether a CSS colour is transparent or light (relative luminance over 0.4): LIGHT_PALETTE's. */
export function isLight(colour) {
  if (colour === 'transparent') return true;
  const probe = new OffscreenCanvas(1, 1).getContext('2d');
  probe.fillStyle = colour;
  probe.fillRect(0, 0, 1, 1);
  const [r, g, b, a] = probe.getImageData(0, 0, 1, 1).data;
  const lin = (v) => ((v /= 255) <= 0.03928 ? v / 12.92 : ((v + 0.055) / 1.055) ** 2.4);
  return a < 128 || 0.2126 * lin(r) + 0.7152 * lin(g) + 0.0722 * lin(b) > 0.4;
}
