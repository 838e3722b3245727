// A walk over a sampler's tree, shared by both entries (js/index.js, js/slim.js). (The copies
// `snapshot()` made are what the getters return now.)

/**
 * Calls `fn(x0, y0, x1, y1, group, child)` for each parent->child edge of points [from, length),
 * through `views()` (no copy); `fn` must not call the sampler. In 3-D (`depth`) the edge's x and
 * y (its z at `positions[3 * child + 2]`, its parent's at `3 * parents[child] + 2`).
 */
export function forEachEdge(sampler, fn, from = 0) {
  const { positions: P, parents: par, groups: g } = sampler.views();
  // Coordinates a point: 2, or 3 with depth.
  const d = P.length / par.length;
  for (let i = from; i < par.length; i++) {
    const p = par[i];
    if (p >= 0) fn(P[d * p], P[d * p + 1], P[d * i], P[d * i + 1], g[i], i);
  }
}
