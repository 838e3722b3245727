// A tap or a click, never a swipe: what plants seeds in the hero and the figures. Planting on
// `pointerdown` turned a finger starting a scroll into a cross of seeds (issue 32: one swipe, 26
// points). `click` comes only for the primary button and never after the browser took the
// pointer over for a scroll or a zoom (`pointercancel`); a press that moved SLOP px or more
// from where it went down (a drag, a swipe nothing scrolled) is not a tap either.

/** The most a press may move, in CSS px, and still be a tap. */
export const SLOP = 10;

/** Call `fn(event)` (the `click`) on each tap or click on `target`. */
export function onTap(target, fn) {
  let x = 0, y = 0;
  target.addEventListener('pointerdown', (e) => { x = e.clientX; y = e.clientY; });
  target.addEventListener('click', (e) => Math.hypot(e.clientX - x, e.clientY - y) < SLOP && fn(e));
}
