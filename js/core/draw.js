// Drawing for the widgets. Every function takes a 2D context and the sampler's flat arrays and
// owns nothing (d3-delaunay's render(context) pattern), so it can be tested with a fake context.
//
// The arrays: positions [x0, y0, x1, y1, ...], parents (Int32Array, -1 for seeds), groups.
//   const x = positions[2 * i], y = positions[2 * i + 1], p = parents[i];
import { INK } from './theme.js';

/** Colour of a group: the palette, cycled. */
export function colourOf(palette, group) {
  return palette[group % palette.length];
}

/**
 * Draw the parent -> child edges of points [from, to), one path per colour (in palette order),
 * and a dot for each seed. Cost is proportional to the new points only, whatever the palette's
 * length: the edges are bucketed by colour in one pass, and only colours in use are stroked.
 * The canvas keeps what was drawn before.
 */
export function drawEdges(ctx, positions, parents, groups, from, to, palette, lineWidth) {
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
    if (parents[i] >= 0) continue;
    ctx.fillStyle = colourOf(palette, groups[i]);
    ctx.beginPath();
    ctx.arc(positions[2 * i], positions[2 * i + 1], lineWidth * 1.5, 0, Math.PI * 2);
    ctx.fill();
  }
}

/** Dots for points [from, to), in one colour. */
export function drawPoints(ctx, positions, from, to, colour, size) {
  ctx.fillStyle = colour;
  ctx.beginPath();
  for (let i = from; i < to; i++) {
    const x = positions[2 * i], y = positions[2 * i + 1];
    ctx.moveTo(x + size, y);
    ctx.arc(x, y, size, 0, Math.PI * 2);
  }
  ctx.fill();
}

/** Lines of a grid of `cell`-sized squares over width × height. */
export function drawGrid(ctx, cell, width, height, colour) {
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

/** A line of text at `(x, y)` (its baseline), in the explainer's type. */
export function label(ctx, text, x, y, colour = INK) {
  ctx.fillStyle = colour;
  ctx.font = '13px system-ui, sans-serif';
  ctx.fillText(text, x, y);
}
