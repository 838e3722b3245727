// A walk over a sampler's tree, shared by every entry with a Sampler (js/index.js, js/slim.js,
// js/variable.js).

import { count, fail } from './check.js';

/**
 * Calls `fn(x0, y0, x1, y1, group, child)` for each parent->child edge of points [from, length),
 * over copies taken first: what `fn` does to the sampler (or to any other) changes none of the
 * edges it is given. In 3-D (`depth`) the edge's x and y (its z at `positions[3 * child + 2]`,
 * its parent's at `3 * parents[child] + 2`).
 */
export function forEachEdge(sampler, fn, from = 0) {
  const f = typeof fn == 'function';
  if (!f || !sampler?.views) fail('forEachEdge', 'takes (sampler, fn(x0, y0, x1, y1, group, child), from = 0)', f ? sampler : fn);
  const P = sampler.positions, par = sampler.parents, g = sampler.groups;
  // Coordinates a point: 2, or 3 with depth.
  const d = P.length / par.length;
  for (let i = count(from, 'from'); i < par.length; i++) {
    const p = par[i];
    if (p >= 0) fn(P[d * p], P[d * p + 1], P[d * i], P[d * i + 1], g[i], i);
  }
}
