// A set carried from one sampler to another of a different size: how a canvas keeps its tree
// when it is resized. The tree stays centred: the old domain's centre goes to the new one's.
// Where that would crop a whole colour away (a region planted near an edge of a canvas that
// shrank), the tree is scaled down to fit instead, so every colour stays. The points that land
// inside go over in order, each with its parent where the parent went too (otherwise it starts
// a tree of its own), and each is active in the new sampler, so a larger canvas grows on from
// the old border. The edges are a subset of the old, moved (and scaled) as one, so they still
// never cross, and the new ones are checked against them. Scaling brings some points closer
// than r: those are left out, and the gaps they leave grow back.

/**
 * Add the points of `from` ({ positions, parents, groups, width, height }) to `to` (an empty
 * sampler), centred, or scaled to fit where centring would lose a group. Returns how many went.
 */
export function carry(from, to) {
  const groups = new Set(from.groups), n = place(from, to, 1);
  if (groups.size === new Set(to.groups).size) return n;
  to.reset();
  return place(from, to, Math.min(1, to.width / from.width, to.height / from.height));
}

function place(from, to, s) {
  const P = from.positions, parents = from.parents, groups = from.groups;
  const ox = (to.width - s * from.width) / 2, oy = (to.height - s * from.height) / 2;
  const moved = new Int32Array(parents.length).fill(-1);
  let n = 0;
  for (let i = 0; i < parents.length; i++) {
    const x = ox + s * P[2 * i], y = oy + s * P[2 * i + 1], p = parents[i];
    if (!(x >= 0 && y >= 0 && x < to.width && y < to.height)) continue;
    const res = to.addSeed(x, y, groups[i], p >= 0 && moved[p] >= 0 ? moved[p] : undefined);
    if (res.placed) {
      moved[i] = res.index;
      n++;
    }
  }
  return n;
}
