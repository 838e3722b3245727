// The click of the hero and the explainer: five seeds in a small cross, one group, in a colour
// its neighbours do not have.
// Arms sit 1.2r from the centre (so 1.7r from each other): each seed clears the others.
const CROSS = [[0, 0], [1, 0], [-1, 0], [0, 1], [0, -1]];

/**
 * Add the cross at (x, y) in `group`; seeds closer than r to a point (or outside the sampler's
 * shape) are skipped. Returns how many were placed; `why`, a Set, collects the skipped seeds' reasons.
 */
export function plantCross(sampler, x, y, group, why) {
  const arm = 1.2 * sampler.radius;
  let placed = 0;
  for (const [dx, dy] of CROSS) {
    const res = sampler.addSeed(x + dx * arm, y + dy * arm, group);
    if (res.placed) placed++;
    else why?.add(res.reason);
  }
  return placed;
}

/**
 * The next group after `last` whose colour (group mod `colours`) no point within 8r of (x, y)
 * has, so a new region does not grow into one of its own colour though the palette cycles.
 * One pass over the points: a click's cost, not a frame's.
 */
export function freshGroup(sampler, x, y, last, colours) {
  const { positions: P, groups: g } = sampler.views(), reach2 = (8 * sampler.radius) ** 2;
  const near = new Set();
  for (let i = 0; i < sampler.length; i++) if ((P[2 * i] - x) ** 2 + (P[2 * i + 1] - y) ** 2 < reach2) near.add(g[i] % colours);
  for (let k = last + 1; k <= last + colours; k++) if (!near.has(k % colours)) return k;
  return last + 1;
}

/**
 * The points one plant grows at once under reduced motion: a fifth of what fills the canvas
 * (about 0.6 points per r² of area), so a still picture shows each new colour growing beside the
 * old ones, and after a few plants they meet, instead of the first filling everything. `share`:
 * the part of the canvas a shape covers (the hero's text, mask, mask-polygon).
 */
export function growBudget(sampler, share = 1) {
  return Math.max(1, Math.ceil((0.6 * share * sampler.width * sampler.height) / sampler.radius ** 2 / 5));
}
