// The click of the hero and the explainer: five seeds in a small cross, one group.
// Arms sit 1.2r from the centre (so 1.7r from each other): each seed clears the others.
const CROSS = [[0, 0], [1, 0], [-1, 0], [0, 1], [0, -1]];

/** Add the cross at (x, y) in `group`; seeds closer than r to a point are skipped. Returns how many were placed. */
export function plantCross(sampler, x, y, group) {
  const arm = 1.2 * sampler.radius;
  let placed = 0;
  for (const [dx, dy] of CROSS) if (sampler.addSeed(x + dx * arm, y + dy * arm, group).placed) placed++;
  return placed;
}
