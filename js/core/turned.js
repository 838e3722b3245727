// When a canvas changed shape rather than size: a phone turned, a window made much narrower.
// The old picture scaled to fit the new canvas would leave over a third of its width or height
// bare (a phone's portrait picture filled 44 % of a landscape canvas's width). Then a figure lays
// itself out anew (canvas-element.js) and a tree grows anew to the same share of the canvas
// (carry.js) rather than keeping what a window of the new shape can show of the old.

/** The least share of the new canvas's width and height the old, scaled to fit, must fill. */
const FILL = 2 / 3;

/** Whether a `w0 × h0` picture scaled to fit `w1 × h1` leaves over a third of either side bare. */
export function turned(w0, h0, w1, h1) {
  const s = Math.min(w1 / w0, h1 / h0);
  return s * w0 < FILL * w1 || s * h0 < FILL * h1;
}
