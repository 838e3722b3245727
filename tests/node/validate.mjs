// The invariants every JS test checks on a sampler, the same as tests/common/mod.rs's
// `validate()` (written from the arrays, independently of the crate), in the plane or a 3-D box:
// bounds, parents before children, edges in [r, 2r), groups inherited, and no two points closer
// than r. On a torus (`wrap`), distances are measured the short way round: the set tiled keeps r
// everywhere.
// With a variable radius (`radii`), the pair rule: every two points at least max(r(p), r(q))
// apart, each edge in [r(parent), 2r(parent)), each radius in [radius, maxRadius].
import assert from 'node:assert/strict';

/** The same invariants as tests/common/mod.rs, from the typed arrays; in 3-D (`depth`) too. */
export function validate(s) {
  const P = s.positions, par = s.parents, g = s.groups, n = s.length;
  const sides = s.depth ? [s.width, s.height, s.depth] : [s.width, s.height], d = sides.length;
  const radii = s.radii, r = radii ? (i) => radii[i] : () => s.radius;
  if (radii) {
    assert.equal(radii.length, n);
    for (let i = 0; i < n; i++) assert.ok(radii[i] >= s.radius && radii[i] <= s.maxRadius, `radius ${radii[i]} of point ${i}`);
  }
  // The distance between two points: straight, or on a torus the least over the tiling.
  const apart = (i, j) => {
    let sum = 0;
    for (let a = 0; a < d; a++) {
      let e = Math.abs(P[d * i + a] - P[d * j + a]);
      if (s.wrap) e = Math.min(e, sides[a] - e);
      sum += e * e;
    }
    return Math.sqrt(sum);
  };
  // The dense scheme's 3-D candidates lie r(1 + 1e-5) out, to about 1e-12 (src/coords.rs).
  const far = (p) => (d === 3 && s.scheme === 'dense' ? r(p) * (1 + 1e-5) * (1 + 1e-9) : 2 * r(p));
  assert.equal(P.length, d * n);
  for (let i = 0; i < n; i++) {
    for (let a = 0; a < d; a++) assert.ok(P[d * i + a] >= 0 && P[d * i + a] < sides[a], `point ${i} outside the domain`);
    const p = par[i];
    if (p >= 0) {
      assert.ok(p < i);
      const e = apart(i, p);
      assert.ok(e >= r(p) && e < far(p), `edge ${p}->${i} is ${e}, r(parent) ${r(p)}`);
      assert.equal(g[i], g[p]);
    }
    for (let j = i + 1; j < n; j++) if (apart(i, j) < Math.max(r(i), r(j))) assert.fail(`points ${i} and ${j} closer than r (the larger of their radii)`);
  }
}

/**
 * The drop-ins' invariants (poisson-tree/pds, poisson-tree/f2d), from their arrays of arrays:
 * each point a plain array of `shape.length` numbers in [0, shape); no two closer than
 * `minDistance`, unless the later of the two was placed without the check (`forced`: indices
 * of addPoint/addRandomPoint points); and, with `maxDistance`, every point's nearest neighbour
 * within it (each grew within it of its parent, or is the parent of one). Returns each point's
 * nearest-neighbour distance. Brute force: every pair.
 */
export function validatePoints(points, { shape, minDistance, maxDistance, forced = new Set() }) {
  const d = shape.length, n = points.length, nearest = new Array(n).fill(Infinity);
  for (const [i, p] of points.entries()) {
    assert.ok(Array.isArray(p) && p.length === d, `point ${i} is ${p}`);
    for (let a = 0; a < d; a++) assert.ok(p[a] >= 0 && p[a] < shape[a], `point ${i} [${p}] is outside [0, ${shape})`);
  }
  for (let i = 0; i < n; i++) {
    for (let j = i + 1; j < n; j++) {
      let s = 0;
      for (let a = 0; a < d; a++) s += (points[i][a] - points[j][a]) ** 2;
      const e = Math.sqrt(s);
      if (e < nearest[i]) nearest[i] = e;
      if (e < nearest[j]) nearest[j] = e;
      if (e < minDistance && !forced.has(j)) assert.fail(`points ${i} [${points[i]}] and ${j} [${points[j]}] are ${e} apart, under ${minDistance}`);
    }
  }
  if (maxDistance !== undefined && n > 1) nearest.forEach((e, i) => assert.ok(e < maxDistance + 1e-12, `point ${i}'s nearest neighbour is ${e} away, past ${maxDistance}`));
  return nearest;
}
