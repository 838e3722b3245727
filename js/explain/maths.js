// The explainer's arithmetic, apart from any canvas so that node can test it
// (tests/node/maths.test.mjs): the random points the figures draw beside the sampler's, the
// periodogram of the spectrum figure, the cell-area statistics of the Voronoi figure, and the
// inside and coverage tests of the shape figure.

/** A small deterministic generator for the JS-side random points (white noise, darts). */
export function mulberry32(seed) {
  return () => {
    seed = (seed + 0x6d2b79f5) | 0;
    let t = Math.imul(seed ^ (seed >>> 15), 1 | seed);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** P(f) = |Σ exp(-2πi f·x)|² / N over integer f with |f| < F, radially averaged by |f|. */
export function spectrum(sets, F = 40) {
  const p = new Periodogram(F);
  for (const xy of sets) {
    p.start();
    p.add(xy, 0, xy.length / 2);
    p.end();
  }
  return p.curve();
}

/**
 * The same sum, a few points at a time, so a figure can spread it over frames: `start()` a set,
 * `add(xy, from, to)` its points in any chunks, `end()` it; `curve()` averages the sets so far.
 */
export class Periodogram {
  constructor(F = 40) {
    this.F = F;
    this.sum = new Float64Array(F);
    this.count = new Float64Array(F);
    this.re = new Float64Array((2 * F + 1) * (F + 1));
    this.im = new Float64Array(this.re.length);
    this.n = 0;
    this.trig = [new Float64Array(2 * F + 1), new Float64Array(2 * F + 1), new Float64Array(F + 1), new Float64Array(F + 1)];
  }
  start() {
    this.re.fill(0);
    this.im.fill(0);
    this.n = 0;
  }
  add(xy, from, to) {
    const { F, re, im } = this, [cx, sx, cy, sy] = this.trig;
    for (let i = from; i < to; i++) {
      const ax = -2 * Math.PI * xy[2 * i], ay = -2 * Math.PI * xy[2 * i + 1];
      for (let f = -F; f <= F; f++) { cx[f + F] = Math.cos(ax * f); sx[f + F] = Math.sin(ax * f); }
      for (let f = 0; f <= F; f++) { cy[f] = Math.cos(ay * f); sy[f] = Math.sin(ay * f); }
      for (let fy = 0; fy <= F; fy++) {
        const c = cy[fy], s = sy[fy], row = fy * (2 * F + 1);
        for (let fx = 0; fx <= 2 * F; fx++) {
          re[row + fx] += cx[fx] * c - sx[fx] * s;
          im[row + fx] += cx[fx] * s + sx[fx] * c;
        }
      }
    }
    this.n += to - from;
  }
  end() {
    const { F, re, im, n } = this;
    for (let fy = 0; fy <= F; fy++) for (let fx = -F; fx <= F; fx++) {
      if (fy === 0 && fx <= 0) continue; // half plane: P(f) = P(-f); skip f = 0
      const b = Math.round(Math.hypot(fx, fy));
      if (b >= F) continue;
      const k = fy * (2 * F + 1) + fx + F;
      this.sum[b] += (re[k] ** 2 + im[k] ** 2) / n;
      this.count[b]++;
    }
  }
  curve() {
    return Array.from(this.sum, (s, b) => (this.count[b] ? s / this.count[b] : NaN));
  }
}

/** Counts of `values` in `bins` equal bins over [0, max); larger values go in the last bin. */
export function histogram(values, bins, max) {
  const out = new Array(bins).fill(0);
  for (const v of values) out[Math.min(bins - 1, Math.floor((v / max) * bins))]++;
  return out;
}

/** The coefficient of variation of `values`: their standard deviation over their mean. */
export function spread(values) {
  let sum = 0;
  for (const v of values) sum += v;
  const mean = sum / values.length;
  let sq = 0;
  for (const v of values) sq += (v - mean) ** 2;
  return Math.sqrt(sq / values.length) / mean;
}

/**
 * The Voronoi cells of `n` points `xy` ([x0, y0, x1, y1, ...]) clipped to [0, w] × [0, h]: for
 * each point, its cell as a flat convex polygon (a Float64Array [x0, y0, x1, y1, ...]), and its
 * area. Each cell starts as the box and is cut by the bisector with each neighbour, nearest cells
 * of a bucket grid first; a point farther than twice the cell's farthest vertex cannot cut it,
 * which ends the search. About O(n) for even sets, O(n log n)-ish for clumped ones. The cuts
 * ping-pong between two scratch buffers: the figure recomputes every cell 30 times a second,
 * and an array per cut made the garbage collector a part of its frames.
 */
export function voronoi(xy, n, w, h) {
  const g = Math.max(1e-9, Math.sqrt((w * h) / Math.max(1, n))), cols = Math.max(1, Math.ceil(w / g)), rows = Math.max(1, Math.ceil(h / g));
  const head = new Int32Array(cols * rows).fill(-1), next = new Int32Array(n);
  const cellOf = (i) => Math.min(rows - 1, Math.max(0, Math.floor(xy[2 * i + 1] / g))) * cols + Math.min(cols - 1, Math.max(0, Math.floor(xy[2 * i] / g)));
  for (let i = 0; i < n; i++) { const c = cellOf(i); next[i] = head[c]; head[c] = i; }
  const cells = new Array(n), areas = new Float64Array(n);
  // A cell is the box cut by at most n - 1 half-planes: at most n + 3 vertices.
  let a = new Float64Array(2 * n + 8), b = new Float64Array(a.length);
  for (let i = 0; i < n; i++) {
    const sx = xy[2 * i], sy = xy[2 * i + 1], ci = Math.floor(sx / g), cj = Math.floor(sy / g);
    a[0] = 0; a[1] = 0; a[2] = w; a[3] = 0; a[4] = w; a[5] = h; a[6] = 0; a[7] = h;
    let len = 8;
    for (let ring = 0; ; ring++) {
      for (let j = cj - ring; j <= cj + ring; j++) {
        if (j < 0 || j >= rows) continue;
        const edge = j === cj - ring || j === cj + ring;
        for (let k = ci - ring; k <= ci + ring; k += edge ? 1 : 2 * ring) {
          if (k < 0 || k >= cols) continue;
          for (let q = head[j * cols + k]; q >= 0; q = next[q]) {
            if (q === i) continue;
            const out = cut(a, len, b, sx, sy, xy[2 * q], xy[2 * q + 1]);
            if (out >= 0) { len = out; const t = a; a = b; b = t; }
          }
        }
      }
      // Every point not yet seen is at least ring·g away; it cuts nothing if that exceeds twice
      // the farthest vertex (its bisector lies beyond every vertex).
      let far = 0;
      for (let v = 0; v < len; v += 2) far = Math.max(far, (a[v] - sx) ** 2 + (a[v + 1] - sy) ** 2);
      if (ring * g >= 2 * Math.sqrt(far) || ring > cols + rows) break;
    }
    cells[i] = a.slice(0, len);
    let area = 0;
    for (let v = 0; v < len; v += 2) {
      const u = v + 2 < len ? v + 2 : 0;
      area += a[v] * a[u + 1] - a[u] * a[v + 1];
    }
    areas[i] = area / 2; // the box is wound positively, and cuts keep the winding
  }
  return { cells, areas };
}

/**
 * The part of convex polygon `poly` (its first `len` numbers) nearer (sx, sy) than (qx, qy),
 * into `out` (Sutherland-Hodgman, one plane): the new length, or -1 when nothing is cut off.
 */
function cut(poly, len, out, sx, sy, qx, qy) {
  const dx = qx - sx, dy = qy - sy, m = (dx * (sx + qx) + dy * (sy + qy)) / 2;
  let o = 0, cuts = 0, x = poly[len - 2], y = poly[len - 1], sa = x * dx + y * dy - m;
  for (let v = 0; v < len; v += 2) {
    const x2 = poly[v], y2 = poly[v + 1], sb = x2 * dx + y2 * dy - m; // > 0: nearer q
    if ((sa <= 0) !== (sb <= 0)) {
      cuts++;
      const t = sa / (sa - sb);
      out[o++] = x + t * (x2 - x); out[o++] = y + t * (y2 - y);
    }
    if (sb <= 0) { out[o++] = x2; out[o++] = y2; }
    x = x2; y = y2; sa = sb;
  }
  return cuts ? o : -1;
}

/** Whether (x, y) is inside `rings` (flat `[x0, y0, x1, y1, ...]` each, any number, holes too) by the even-odd rule. */
export function inside(rings, x, y) {
  let odd = false;
  for (const c of crossings(rings, y)) if (x < c) odd = !odd;
  return odd;
}

/**
 * Where the rings' edges cross the line at height `y`, sorted: the points of the line with an
 * odd number of them to their right are inside (`inside` counts them).
 */
function crossings(rings, y) {
  const xs = [];
  for (const c of rings) {
    for (let i = 0, j = c.length - 2; i < c.length; j = i, i += 2) {
      const xi = c[i], yi = c[i + 1], xj = c[j], yj = c[j + 1];
      if (yi > y !== yj > y) xs.push(xj + ((y - yj) * (xi - xj)) / (yi - yj));
    }
  }
  return xs.sort((a, b) => a - b);
}

/**
 * The share of a shape's inside farther than `r` from every point of `xy`, probed on a grid of
 * step `g` over `w` × `h`: `{ share, spots }`, `spots` the uncovered probes' [x, y] pairs (flat).
 * The points are bucketed by cells of r, so each probe reads nine cells; a row's probes are
 * told inside from its crossings, found once for the row.
 */
export function uncovered(xy, rings, w, h, r, g) {
  const cols = Math.ceil(w / r) + 1, rows = Math.ceil(h / r) + 1, cells = Array.from({ length: cols * rows }, () => []);
  for (let i = 0; i < xy.length; i += 2) cells[Math.floor(xy[i + 1] / r) * cols + Math.floor(xy[i] / r)].push(xy[i], xy[i + 1]);
  const spots = [];
  let probes = 0;
  for (let y = g / 2; y < h; y += g) {
    const xs = crossings(rings, y);
    // `left`: how many crossings are at or left of x, so inside is an odd number to its right.
    for (let x = g / 2, left = 0; x < w; x += g) {
      while (left < xs.length && xs[left] <= x) left++;
      if ((xs.length - left) % 2 === 0) continue;
      probes++;
      const cx = Math.floor(x / r), cy = Math.floor(y / r);
      let near = false;
      for (let j = Math.max(0, cy - 1); j <= Math.min(rows - 1, cy + 1) && !near; j++) {
        for (let i = Math.max(0, cx - 1); i <= Math.min(cols - 1, cx + 1) && !near; i++) {
          const c = cells[j * cols + i];
          for (let k = 0; k < c.length && !near; k += 2) near = (c[k] - x) ** 2 + (c[k + 1] - y) ** 2 <= r * r;
        }
      }
      if (!near) spots.push(x, y);
    }
  }
  return { share: probes ? spots.length / 2 / probes : 0, spots };
}
