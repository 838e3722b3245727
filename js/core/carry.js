// A set carried from one sampler to another of a different size: how a canvas keeps its tree
// when it is resized. The tree stays centred: the old domain's centre goes to the new one's.
// Where that would crop a colour away (a region planted near an edge of a canvas that shrank),
// the window slides to the nearest place to the centre where every colour keeps a share
// (`slide`). The points that land inside go over in order, each with its parent where the parent
// went too (otherwise it starts a tree of its own), and each is active in the new sampler, so a
// larger canvas grows on from the old border. The edges are a subset of the old, moved as one,
// so they still never cross, and the new ones are checked against them.
//
// A canvas that changed shape (turned.js: a phone turned), or one where no window keeps every
// colour, grows its tree anew instead: each colour's first seed goes to the same place relative
// to the canvas, and the new tree grows at once to the old one's share of the canvas. A window
// of the new shape would show a band of the old picture, cut edges as seeds along its sides,
// and a paused or still (reduced motion) picture would keep the band. (Scaling the old points
// down, as this once did, brought most of them closer than r: the few left over were seeds
// without edges, a lattice of dots where the tree had been.)
import { turned } from './turned.js';

/** A colour survives a window where this many of its sampled points (or all it has, if fewer) land inside. */
const KEPT = 5;
/** At most this many points of a colour are sampled for the window's test (`slide`). */
const SAMPLE = 64;
/** The window positions tried along each axis that shrank (evenly from one end to the other). */
const TRIED = 17;

/**
 * Add the points of `from` ({ positions, parents, groups, width, height, and `cut`: a Set of
 * the points an earlier carry cut from their parents, or none }) to `to` (an empty sampler), in
 * the window that keeps every colour, or grown anew. `laid`: the `[width, height]`
 * the tree was last grown anew for (a window's tree keeps that shape: a window made narrower in
 * small steps, each too small to count as a turn, turns it all the same once they add up);
 * `grow`: a window's tree grows at once to the old share of the canvas too (a still picture:
 * nothing else will grow it); `anew`: grow it anew (by default, when turned from `laid`).
 * Returns `{ n, anew, cut }`: the points `to` holds, whether the tree was grown anew (the next
 * `laid` is then `to`'s size), and the points the window cut from their parents: no seeds,
 * though they have no edge (drawn without a seed's dot: the branch leaves the picture there).
 */
export function carry(from, to, { laid = [from.width, from.height], grow = false, anew = turned(laid[0], laid[1], to.width, to.height) } = {}) {
  const at = !anew && slide(from, to), cut = at ? place(from, to, at[0], at[1]) : [];
  if (!at) seed(from, to);
  if (grow || !at) share(from, to);
  return { n: to.length, anew: !at, cut };
}

/**
 * The offset (old to new) of the window nearest the centre that keeps every colour, or null. A
 * colour is kept where KEPT of its points land inside (all it has, if fewer), of up to SAMPLE of
 * them spread over it in order: so a large colour keeps a fair share, not just a few points, and
 * the work is bounded however many points there are (every point, each window: 38 s for a 4K
 * canvas's 1.3 million, a colour in a corner).
 */
function slide(from, to) {
  const P = from.positions, g = from.groups, of = new Map();
  for (let i = 0; i < g.length; i++) (of.get(g[i]) ?? of.set(g[i], []).get(g[i])).push(i);
  const picks = [...of.values()].map((ids) => ids.filter((_, j) => j % Math.ceil(ids.length / SAMPLE) === 0));
  // Along each axis that shrank, TRIED places from one end to the other (the middle one centred);
  // along one that grew, centred. Tried nearest the centre first.
  const along = (a, b) => (b >= a ? [(b - a) / 2] : Array.from({ length: TRIED }, (_, k) => (k / (TRIED - 1)) * (b - a)));
  const xs = along(from.width, to.width), ys = along(from.height, to.height), mx = (to.width - from.width) / 2, my = (to.height - from.height) / 2;
  const tries = xs.flatMap((ox) => ys.map((oy) => [ox, oy])).sort((u, v) => Math.hypot(u[0] - mx, u[1] - my) - Math.hypot(v[0] - mx, v[1] - my));
  const keeps = (ox, oy, ids) => {
    let inside = 0;
    for (const i of ids) {
      const x = ox + P[2 * i], y = oy + P[2 * i + 1];
      if (x >= 0 && y >= 0 && x < to.width && y < to.height && ++inside >= KEPT) return true;
    }
    return inside === ids.length;
  };
  return tries.find(([ox, oy]) => picks.every((ids) => keeps(ox, oy, ids))) ?? null;
}

/**
 * The points of `from` moved by (ox, oy) that land inside `to`, in order, with the edges whose
 * two ends do. Returns the new indices of the points cut from their parents (and of those
 * `from.cut` names: cut before), which have no edge now but are no seeds.
 */
function place(from, to, ox, oy) {
  const P = from.positions, parents = from.parents, groups = from.groups, before = from.cut;
  const moved = new Int32Array(parents.length).fill(-1), cut = [];
  for (let i = 0; i < parents.length; i++) {
    const x = ox + P[2 * i], y = oy + P[2 * i + 1], p = parents[i];
    if (!(x >= 0 && y >= 0 && x < to.width && y < to.height)) continue;
    const res = to.addSeed(x, y, groups[i], p >= 0 && moved[p] >= 0 ? moved[p] : undefined);
    if (res.placed) {
      moved[i] = res.index;
      if ((p >= 0 && moved[p] < 0) || before?.has(i)) cut.push(res.index);
    }
  }
  return cut;
}

/**
 * Seeds of a new tree in `to`: each colour's first point, at the same place relative to the
 * canvas (the next of its points where that spot is taken).
 */
function seed(from, to) {
  const P = from.positions, g = from.groups, sx = to.width / from.width, sy = to.height / from.height;
  const done = new Set();
  for (let i = 0; i < g.length; i++) if (!done.has(g[i]) && to.addSeed(sx * P[2 * i], sy * P[2 * i + 1], g[i]).placed) done.add(g[i]);
}

/** Grow `to` to the share of its canvas that `from` covered of its own. */
function share(from, to) {
  const want = Math.round((from.groups.length * to.width * to.height) / (from.width * from.height));
  if (to.length < want) to.stepPoints(want - to.length);
}
