// The one theme: the colours every element draws with (the hero's palette and background are
// its attributes' defaults; the figures use the same).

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
