// A set carried from one sampler to another of a different size: how a canvas keeps its tree
// when it is resized. The points inside the new domain go over in order, each with its parent
// where the parent went too (otherwise it starts a tree of its own), and each is active in the
// new sampler, so a larger canvas grows on from the old border; the edges are a subset of the
// old, so they still never cross, and the new ones are checked against them.

/** Add the points of `from` that fit in `to` (an empty sampler); returns how many went. */
export function carry(from, to) {
  const P = from.positions, parents = from.parents, groups = from.groups, w = to.width, h = to.height;
  const moved = new Int32Array(parents.length).fill(-1);
  let n = 0;
  for (let i = 0; i < parents.length; i++) {
    const x = P[2 * i], y = P[2 * i + 1], p = parents[i];
    if (x >= w || y >= h) continue;
    const res = to.addSeed(x, y, groups[i], p >= 0 && moved[p] >= 0 ? moved[p] : undefined);
    if (res.placed) {
      moved[i] = res.index;
      n++;
    }
  }
  return n;
}
