// The invariants every JS test checks on a sampler, the same as tests/common/mod.rs's
// `validate()` (written from the arrays, independently of the crate): bounds, parents before
// children, edges in [r, 2r), groups inherited, and no two points closer than r.
import assert from 'node:assert/strict';

/** The same invariants as tests/common/mod.rs, from the typed arrays. */
export function validate(s) {
  const P = s.positions, par = s.parents, g = s.groups, n = s.length, r = s.radius;
  assert.equal(P.length, 2 * n);
  for (let i = 0; i < n; i++) {
    assert.ok(P[2 * i] >= 0 && P[2 * i] < s.width && P[2 * i + 1] >= 0 && P[2 * i + 1] < s.height);
    const p = par[i];
    if (p >= 0) {
      assert.ok(p < i);
      const d = Math.hypot(P[2 * i] - P[2 * p], P[2 * i + 1] - P[2 * p + 1]);
      assert.ok(d >= r && d < 2 * r, `edge ${p}->${i} is ${d}`);
      assert.equal(g[i], g[p]);
    }
    for (let j = i + 1; j < n; j++) {
      const d2 = (P[2 * i] - P[2 * j]) ** 2 + (P[2 * i + 1] - P[2 * j + 1]) ** 2;
      if (d2 < r * r) assert.fail(`points ${i} and ${j} closer than r`);
    }
  }
}
