// The drop-ins' background grid, in any dimension: cells of `cell` per side (the peers' size,
// distance/√d, so a cell's diagonal is the distance), each the head of a list of the points in
// it. A list, not one slot: addPoint and addRandomPoint place points with no distance check,
// so a cell can hold several, and a slot would forget all but the last (what the peers do, so
// their later candidates can land on a forgotten point).
//
// The neighbourhood: every cell offset whose nearest corner is within the distance, √d cells
// (Σ max(0, |o| − 1)² < d), nearest first. In 5-D that needs offsets of 3 cells (√5 > 2), which
// a ±2 table misses.
import { fail } from '../check.js';

/** The most cells a grid may have: 128 MiB of list heads. */
export const MOST_CELLS = 2 ** 25;

/**
 * The cell offsets within √`cells2` cells, nearest first, as one flat array of d-tuples: `d` for
 * cells of the distance / √d (the peers'), 1 for cells of the distance.
 */
function neighbourhood(d, cells2 = d) {
  const reach = Math.ceil(Math.sqrt(cells2)), side = 2 * reach + 1, found = [];
  for (let k = 0; k < side ** d; k++) {
    const o = [];
    let gap = 0;
    for (let a = 0, r = k; a < d; a++, r = Math.floor(r / side)) {
      const v = (r % side) - reach;
      o.push(v);
      gap += Math.max(0, Math.abs(v) - 1) ** 2;
    }
    if (gap < cells2) found.push(o);
  }
  const norm = (o) => o.reduce((s, v) => s + v * v, 0);
  found.sort((a, b) => norm(a) - norm(b));
  return Int32Array.from(found.flat());
}
const TABLES = [], WIDE = [];

/** The 3-D neighbourhood's offsets as cell-index offsets, for strides `sx`, `sy` (and 1). */
function flatOffsets(offsets, sx, sy) {
  const flat = new Int32Array(offsets.length / 3);
  for (let k = 0; k < flat.length; k++) flat[k] = offsets[3 * k] * sx + offsets[3 * k + 1] * sy + offsets[3 * k + 2];
  return flat;
}

/** The squared distance two points with values u and w keep, by poisson-disk-sampling's pair rule. */
function pair(u, w, min, span, bias) {
  const lo = u < w ? u : w, hi = u < w ? w : u, t = min + span * (lo + (hi - lo) * bias);
  return t * t;
}

export class Grid {
  /** A grid over `shape` of cells `cell` across; `who` names the sampler in the cap's error. */
  constructor(shape, cell, who, wide = false) {
    const d = shape.length;
    this.d = d;
    this.cell = cell;
    // Counted in doubles before any Int32Array holds them: an axis of 2^31 cells or more
    // wrapped there, and a wrapped count passed the cap (a RangeError, or a grid of the wrong
    // size that sampled a sliver of the shape).
    const dims = Array.from(shape, (s) => Math.max(1, Math.ceil(s / cell)));
    const cells = dims.reduce((n, c) => n * c, 1);
    if (!(cells <= MOST_CELLS)) fail(`${who}:`, `the shape and distance need ${cells} grid cells, more than ${MOST_CELLS}: use a larger distance or a smaller shape (got shape [${shape.join(', ')}], cells ${cell} across)`);
    this.dims = Int32Array.from(dims);
    this.strides = new Int32Array(d);
    for (let a = d - 1, n = 1; a >= 0; a--) {
      this.strides[a] = n;
      n *= dims[a];
    }
    this.head = new Int32Array(cells).fill(-1);
    this.link = new Int32Array(64);
    // Cells of the distance itself (`wide`, in space): 27 neighbours, not 117 of the peers' size,
    // also as index offsets (`clashes3`).
    this.offsets = wide ? (WIDE[d] ??= neighbourhood(d, 1)) : (TABLES[d] ??= neighbourhood(d));
    this.flat = wide ? flatOffsets(this.offsets, this.strides[0], this.strides[1]) : null;
    this.at = new Int32Array(d);
  }

  /** The cell of the point at `xs[base…base+d)`: its coordinates into `this.at`, its index returned. */
  locate(xs, base) {
    let index = 0;
    for (let a = 0; a < this.d; a++) {
      // Clamped: x < shape, but x / cell can round up to the count of cells.
      const c = Math.min(this.dims[a] - 1, Math.floor(xs[base + a] / this.cell));
      this.at[a] = c;
      index += c * this.strides[a];
    }
    return index;
  }

  /** File point `i`, at `xs[i·d…]`. */
  insert(i, xs) {
    if (i >= this.link.length) {
      const grown = new Int32Array(2 * this.link.length);
      grown.set(this.link);
      this.link = grown;
    }
    const cell = this.locate(xs, i * this.d);
    this.link[i] = this.head[cell];
    this.head[cell] = i;
  }

  /**
   * Whether a point filed near the one at `xs[base…]` clashes with it: is nearer than `min`; or,
   * with `values` (each point's distanceFunction value) and the candidate's own `w`, nearer than
   * `min + span·lerp(the lower value, the higher, bias)`, poisson-disk-sampling's pair rule. The
   * distance is at most the cells' diagonal. One loop, no callback: most candidates meet a point
   * that blocks them in the first cells, nearest first.
   */
  clashes(xs, base, min, values = null, w = 0, span = 0, bias = 0) {
    // The variable threshold is at least min, so a point within min clashes either way.
    const { d, head, link, offsets } = this, mm = min * min;
    if (d === 2) {
      // The plane, unrolled: most calls are here.
      const x = xs[base], y = xs[base + 1], cols = this.dims[0], rows = this.dims[1];
      const ci = Math.min(cols - 1, Math.floor(x / this.cell)), cj = Math.min(rows - 1, Math.floor(y / this.cell));
      for (let k = 0; k < offsets.length; k += 2) {
        const i = ci + offsets[k], j = cj + offsets[k + 1];
        if (i < 0 || j < 0 || i >= cols || j >= rows) continue;
        for (let q = head[i * rows + j]; q >= 0; q = link[q]) {
          const dx = xs[2 * q] - x, dy = xs[2 * q + 1] - y;
          const s = dx * dx + dy * dy;
          if (s < mm || (values !== null && s < pair(values[q], w, min, span, bias))) return true;
        }
      }
      return false;
    }
    this.locate(xs, base);
    const { dims, strides, at } = this;
    for (let k = 0; k < offsets.length; k += d) {
      let index = 0, a = 0;
      for (; a < d; a++) {
        const c = at[a] + offsets[k + a];
        if (c < 0 || c >= dims[a]) break;
        index += c * strides[a];
      }
      if (a < d) continue;
      for (let q = head[index]; q >= 0; q = link[q]) {
        let s = 0;
        for (let b = 0; b < d; b++) {
          const e = xs[q * d + b] - xs[base + b];
          s += e * e;
        }
        if (s < mm || (values !== null && s < pair(values[q], w, min, span, bias))) return true;
      }
    }
    return false;
  }

  /**
   * `clashes` for a candidate in space with one distance, on a wide grid (the engine's
   * `#grow3`): a cell or more from every side (most candidates), each neighbour by its index
   * offset; nearer one, the general loop. The peer's 3-D runs spend most of their time here.
   */
  clashes3(xs, base, min) {
    const { head, link, flat, cell } = this, [nx, ny, nz] = this.dims, mm = min * min;
    const x = xs[base], y = xs[base + 1], z = xs[base + 2];
    const ci = Math.floor(x / cell), cj = Math.floor(y / cell), ck = Math.floor(z / cell);
    if (!(ci >= 1 && cj >= 1 && ck >= 1 && ci < nx - 1 && cj < ny - 1 && ck < nz - 1)) return this.clashes(xs, base, min);
    const c0 = ci * this.strides[0] + cj * this.strides[1] + ck;
    for (let k = 0; k < flat.length; k++) {
      for (let q = head[c0 + flat[k]]; q >= 0; q = link[q]) {
        const dx = xs[3 * q] - x, dy = xs[3 * q + 1] - y, dz = xs[3 * q + 2] - z;
        if (dx * dx + dy * dy + dz * dz < mm) return true;
      }
    }
    return false;
  }

  /** Forget every point. */
  clear() {
    this.head.fill(-1);
  }
}
