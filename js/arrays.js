// Helpers over a sampler's flat arrays, shared by both entries (js/index.js, js/slim.js).

/**
 * Copies of the sampler's flat arrays, safe to keep across calls (the getters return views that
 * die when wasm memory grows). `positions[2i], positions[2i+1]`; `parents[i]` is -1 for seeds.
 */
export function snapshot(sampler) {
  return {
    positions: sampler.positions.slice(),
    parents: sampler.parents.slice(),
    groups: sampler.groups.slice(),
  };
}

/** Calls `fn(x0, y0, x1, y1, group, child)` for each parent->child edge of points [from, length). */
export function forEachEdge(sampler, fn, from = 0) {
  const P = sampler.positions, par = sampler.parents, g = sampler.groups;
  for (let i = from; i < par.length; i++) {
    const p = par[i];
    if (p >= 0) fn(P[2 * p], P[2 * p + 1], P[2 * i], P[2 * i + 1], g[i], i);
  }
}
