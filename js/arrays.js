// A walk over a sampler's tree, shared by both entries (js/index.js, js/slim.js). (The copies
// `snapshot()` made are what the getters return now.)

/**
 * Calls `fn(x0, y0, x1, y1, group, child)` for each parent->child edge of points [from, length),
 * through `views()` (no copy); `fn` must not call the sampler.
 */
export function forEachEdge(sampler, fn, from = 0) {
  const { positions: P, parents: par, groups: g } = sampler.views();
  for (let i = from; i < par.length; i++) {
    const p = par[i];
    if (p >= 0) fn(P[2 * p], P[2 * p + 1], P[2 * i], P[2 * i + 1], g[i], i);
  }
}
