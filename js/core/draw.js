// Drawing for the widgets. Every function takes a 2D context and the sampler's flat arrays and
// owns nothing (d3-delaunay's render(context) pattern), so it can be tested with a fake context.
//
// The arrays: positions [x0, y0, x1, y1, ...], parents (Int32Array, -1 for seeds), groups.
//   const x = positions[2 * i], y = positions[2 * i + 1], p = parents[i];
import { INK } from './theme.js';

/** The figures' canvas type, in CSS px: 14 at least, so a phone reads every label. */
export const TEXT_PX = 14;

/** Colour of a group: the palette, cycled. */
export function colourOf(palette, group) {
  return palette[group % palette.length];
}

/**
 * Draw the parent -> child edges of points [from, to), one path per colour (in palette order),
 * and a dot for each seed (not for a point in `cut`, a Set: one a resize cut from its parent,
 * js/core/carry.js). Cost is proportional to the new points only, whatever the palette's
 * length: the edges are bucketed by colour in one pass, and only colours in use are stroked.
 * The canvas keeps what was drawn before.
 */
export function drawEdges(ctx, positions, parents, groups, from, to, palette, lineWidth, cut) {
  if (to <= from) return;
  ctx.lineWidth = lineWidth;
  ctx.lineCap = 'round';
  const buckets = new Map();
  for (let i = from; i < to; i++) {
    if (parents[i] < 0) continue;
    const k = groups[i] % palette.length;
    const b = buckets.get(k);
    if (b) b.push(i);
    else buckets.set(k, [i]);
  }
  for (const k of [...buckets.keys()].sort((a, b) => a - b)) {
    ctx.beginPath();
    for (const i of buckets.get(k)) {
      const p = parents[i];
      ctx.moveTo(positions[2 * p], positions[2 * p + 1]);
      ctx.lineTo(positions[2 * i], positions[2 * i + 1]);
    }
    ctx.strokeStyle = palette[k];
    ctx.stroke();
  }
  for (let i = from; i < to; i++) {
    if (parents[i] >= 0 || cut?.has(i)) continue;
    ctx.fillStyle = colourOf(palette, groups[i]);
    ctx.beginPath();
    ctx.arc(positions[2 * i], positions[2 * i + 1], lineWidth * 1.5, 0, Math.PI * 2);
    ctx.fill();
  }
}

/** Dots for points [from, to) in one colour, one path; with `ids`, for points ids[from] to ids[to - 1]. */
export function drawPoints(ctx, positions, from, to, colour, size, ids) {
  ctx.fillStyle = colour;
  ctx.beginPath();
  for (let k = from; k < to; k++) {
    const i = ids ? ids[k] : k, x = positions[2 * i], y = positions[2 * i + 1];
    ctx.moveTo(x + size, y);
    ctx.arc(x, y, size, 0, Math.PI * 2);
  }
  ctx.fill();
}

/** Lines of a grid of `cell`-sized squares over width × height (nothing for cells under 1 px). */
export function drawGrid(ctx, cell, width, height, colour) {
  // A cell under a pixel would be a solid fill of lines, and a cell of 0 an endless loop.
  if (!(cell >= 1)) return;
  ctx.strokeStyle = colour;
  ctx.lineWidth = 1;
  ctx.beginPath();
  for (let x = 0; x <= width; x += cell) { ctx.moveTo(x, 0); ctx.lineTo(x, height); }
  for (let y = 0; y <= height; y += cell) { ctx.moveTo(0, y); ctx.lineTo(width, y); }
  ctx.stroke();
}

/** Fill the whole canvas with `background` at `alpha` (1 clears; less fades what is there). */
export function paint(ctx, width, height, background, alpha = 1) {
  ctx.save();
  ctx.globalAlpha = alpha;
  if (background === 'transparent') {
    ctx.globalCompositeOperation = 'destination-out';
    ctx.fillStyle = '#000';
  } else {
    ctx.fillStyle = background;
  }
  ctx.fillRect(0, 0, width, height);
  ctx.restore();
}

/** A line of text at `(x, y)` (its baseline), in the explainer's type; `align` as canvas's. */
export function label(ctx, text, x, y, colour = INK, align = 'left', size = TEXT_PX) {
  ctx.fillStyle = colour;
  ctx.font = `${size}px system-ui, sans-serif`;
  ctx.textAlign = align;
  ctx.fillText(text, x, y);
  ctx.textAlign = 'left';
}

/** The height of a panel's title (`title`). */
export const TITLE_H = 24;

/** A panel's title on a dark backing, at the panel's top-left `(x, 0)`, at most `width` wide. */
export function title(ctx, text, x, width) {
  ctx.font = `${TEXT_PX}px system-ui, sans-serif`;
  ctx.fillStyle = 'rgba(13, 17, 23, 0.85)';
  ctx.fillRect(x, 0, Math.min(width, ctx.measureText(text).width + 12), TITLE_H);
  label(ctx, text, x + 6, TITLE_H - 7);
}

/** Add a flat polygon `[x0, y0, x1, y1, ...]` to the current path, closed. */
export function polygon(ctx, c) {
  ctx.moveTo(c[0], c[1]);
  for (let v = 2; v < c.length; v += 2) ctx.lineTo(c[v], c[v + 1]);
  ctx.closePath();
}

/**
 * A convex polygon `[x0, y0, ...]` (counter-clockwise or clockwise) moved in by `d` on every
 * side, into `out`: each vertex goes along the bisector of its corner, by d / cos(half the turn),
 * capped at 4d so a needle-sharp corner does not shoot across. Filling cells inset by half a gap
 * draws the gaps between them without stroking every edge twice.
 */
export function inset(c, d, out = []) {
  const n = c.length / 2, len = (x, y) => Math.sqrt(x * x + y * y) || 1;
  let area = 0;
  for (let i = 0; i < n; i++) { const j = (i + 1) % n; area += c[2 * i] * c[2 * j + 1] - c[2 * j] * c[2 * i + 1]; }
  const s = area > 0 ? 1 : -1; // inward normal of edge (dx, dy): s·(−dy, dx)
  out.length = 2 * n;
  for (let i = 0; i < n; i++) {
    const p = (i + n - 1) % n, q = (i + 1) % n, x = c[2 * i], y = c[2 * i + 1];
    let ax = x - c[2 * p], ay = y - c[2 * p + 1], bx = c[2 * q] - x, by = c[2 * q + 1] - y;
    // sqrt, not Math.hypot (which guards against overflow these sizes never reach): the Voronoi
    // figure insets every cell 30 times a second, and hypot was a fifth of its frame.
    const la = len(ax, ay), lb = len(bx, by);
    ax /= la; ay /= la; bx /= lb; by /= lb;
    // The two inward normals, and their sum scaled so each side moves by exactly d.
    const nx = s * (-ay - by), ny = s * (ax + bx), dot = 1 + (ax * bx + ay * by);
    const k = dot > 1e-9 ? Math.min(4, 1 / Math.sqrt(dot / 2)) * d / len(nx, ny) : 0;
    out[2 * i] = x + k * nx;
    out[2 * i + 1] = y + k * ny;
  }
  return out;
}

/**
 * How a legend of entries `[colour, text, mark]` lays out within `width` at `size` px: its rows
 * (each entry with its x offset), its height and the width it uses. A figure that keeps its
 * drawing clear of the legend asks this first (`legend` draws the same layout).
 */
export function legendLayout(ctx, entries, width, size = TEXT_PX) {
  ctx.font = `${size}px system-ui, sans-serif`;
  const line = size + 8, rows = [[]], room = width - 30, wd = (t) => ctx.measureText(t).width;
  let used = 0;
  for (const [colour, text, mark] of entries) {
    // An entry wider than the legend is broken at spaces into lines of its own, the first with
    // its mark (on a phone a long entry ran off the figure's edge).
    const lines = [];
    for (const word of text.split(' ')) lines.length && wd(`${lines.at(-1)} ${word}`) <= room ? (lines[lines.length - 1] += ` ${word}`) : lines.push(word);
    const w = 30 + wd(lines[0]);
    if ((lines[1] || used + w > width) && rows.at(-1).length) { rows.push([]); used = 0; }
    lines.forEach((t, k) => { if (k) rows.push([]); rows.at(-1).push([[colour, t, k ? 0 : mark], used]); });
    used = lines[1] ? width : used + w;
  }
  const h = rows.length * line + 4, wide = Math.min(width, Math.max(...rows.map((r) => { const [e, at] = r.at(-1); return at + 30 + wd(e[1]); })));
  return { rows, h, wide, line };
}

/**
 * A legend inside a figure: entries `[colour, text, mark]` (mark: 'dot', 'ring', 'line' or
 * 'box'), laid left to right from (x, y) and wrapped within `width` (`legendLayout`), on a dark
 * backing so it reads over anything. Returns the height it took.
 */
export function legend(ctx, entries, x, y, width, size = TEXT_PX) {
  const { rows, h, wide, line } = legendLayout(ctx, entries, width, size);
  ctx.fillStyle = 'rgba(13, 17, 23, 0.82)';
  ctx.fillRect(x, y, wide, h);
  rows.forEach((row, k) => {
    const cy = y + 2 + k * line + line / 2;
    for (const [[colour, text, mark = 'dot'], at] of row) {
      const mx = x + 6 + at + 6;
      ctx.strokeStyle = ctx.fillStyle = colour;
      ctx.lineWidth = 2;
      ctx.beginPath();
      if (mark === 'dot') { ctx.arc(mx, cy, 4, 0, Math.PI * 2); ctx.fill(); }
      else if (mark === 'ring') { ctx.arc(mx, cy, 5, 0, Math.PI * 2); ctx.stroke(); }
      else if (mark === 'line') { ctx.moveTo(mx - 7, cy); ctx.lineTo(mx + 7, cy); ctx.stroke(); }
      else if (mark === 'box') { ctx.strokeRect(mx - 5, cy - 5, 10, 10); }
      ctx.lineWidth = 1;
      label(ctx, text, mx + 12, cy + size / 2 - 2, INK, 'left', size);
    }
  });
  return h;
}

/** "Nice" tick values from 0 up to the first at or past `max`: steps of 1, 2 or 5 × 10^k, about
 * `count` of them. The last one is the axis's end, so nothing plotted passes it. */
export function ticks(max, count = 4) {
  const raw = max / count, p = 10 ** Math.floor(Math.log10(raw)), m = raw / p;
  const step = (m < 1.5 ? 1 : m < 3.5 ? 2 : m < 7.5 ? 5 : 10) * p;
  const out = [0];
  while (out.at(-1) < max * (1 - 1e-9)) out.push(Number((out.length * step).toPrecision(12)));
  return out;
}

/**
 * The axes of a chart in the box (x, y, w, h): a baseline and a left axis, ticks with labels
 * (`fmt` formats a value), and each axis's title with its unit. `X` and `Y` map values to pixels.
 */
export function axes(ctx, { x, y, w, h, xTicks, yTicks, X, Y, xTitle, yTitle, xFmt = String, yFmt = String, colour = '#8b949e' }) {
  ctx.strokeStyle = colour;
  ctx.lineWidth = 1;
  ctx.beginPath();
  ctx.moveTo(x, y); ctx.lineTo(x, y + h); ctx.lineTo(x + w, y + h);
  for (const v of xTicks) { ctx.moveTo(X(v), y + h); ctx.lineTo(X(v), y + h + 4); }
  for (const v of yTicks) { ctx.moveTo(x - 4, Y(v)); ctx.lineTo(x, Y(v)); }
  ctx.stroke();
  // The last x tick's number ends at the axis's end (centred on it, "3×" ran off a phone's edge).
  xTicks.forEach((v, k) => label(ctx, xFmt(v), X(v), y + h + 18, colour, k === xTicks.length - 1 ? 'right' : 'center'));
  for (const v of yTicks) label(ctx, yFmt(v), x - 6, Y(v) + 5, colour, 'right');
  label(ctx, xTitle, x + w, y + h + 35, colour, 'right');
  // The y title just left of the widest tick label, and at least 12 px from the figure's left
  // edge (at a fixed 40 px left of the axis the canvas's edge cut it on a phone).
  const widest = Math.max(...yTicks.map((v) => ctx.measureText(yFmt(v)).width));
  ctx.save();
  ctx.translate(Math.max(12, x - 14 - widest), y + h / 2);
  ctx.rotate(-Math.PI / 2);
  label(ctx, yTitle, 0, 0, colour, 'center');
  ctx.restore();
}
