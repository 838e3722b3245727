// The explainer's arithmetic (js/explain/maths.js), without a canvas: what its figures claim.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { histogram, inside as insideRings, mulberry32, spectrum, spread, uncovered, voronoi } from '../../js/explain/maths.js';
import { Sampler } from '../../js/index.js';

test('mulberry32: the same seed gives the same sequence, uniform in [0, 1)', () => {
  const a = mulberry32(7), b = mulberry32(7), c = mulberry32(8);
  const xs = Array.from({ length: 100000 }, a);
  assert.deepEqual(xs.slice(0, 10), Array.from({ length: 10 }, b));
  assert.notEqual(xs[0], c());
  assert.ok(xs.every((x) => x >= 0 && x < 1));
  const mean = xs.reduce((s, x) => s + x, 0) / xs.length;
  assert.ok(Math.abs(mean - 0.5) < 0.005, `mean ${mean}`);
  const bins = histogram(xs, 10, 1);
  assert.ok(bins.every((n) => Math.abs(n - 10000) < 500), `deciles ${bins}`);
});

test('histogram: equal bins over [0, max), the rest in the last, nothing lost', () => {
  assert.deepEqual(histogram([0, 0.5, 0.99, 1, 1.5, 2, 7], 4, 2), [1, 2, 1, 3]);
  assert.equal(histogram(Array.from({ length: 1000 }, (_, i) => i / 7), 20, 50).reduce((s, n) => s + n), 1000);
});

test('spread: standard deviation over mean', () => {
  assert.equal(spread([3, 3, 3]), 0);
  assert.equal(spread([0, 2]), 1);
  assert.ok(Math.abs(spread([1, 2, 3, 4]) - Math.sqrt(1.25) / 2.5) < 1e-15);
});

test('spectrum: white noise is flat at 1; a Poisson-disc set has a hole at low frequencies and a peak near 1/r', () => {
  const rnd = mulberry32(1), r = 0.035, poisson = [], white = [];
  for (let k = 0; k < 4; k++) {
    const s = new Sampler({ width: 1, height: 1, radius: r, seed: k + 1 });
    s.fill();
    poisson.push(s.positions);
    white.push(Float64Array.from({ length: 2 * s.length }, rnd));
    s.free();
  }
  const W = spectrum(white), P = spectrum(poisson);
  assert.equal(W.length, 40);
  const mean = (a, from, to) => a.slice(from, to).reduce((s, v) => s + v, 0) / (to - from);
  const flat = mean(W, 2, 40);
  assert.ok(Math.abs(flat - 1) < 0.1, `white noise averages ${flat}`);
  // Below about 0.5/r (f < 14 here) a blue-noise set has almost no power; near 1/r (28.6) it
  // peaks above the white level.
  assert.ok(mean(P, 1, 10) < 0.2, `low frequencies ${mean(P, 1, 10)}`);
  const peak = P.indexOf(Math.max(...P.slice(1)));
  assert.ok(peak > 20 && peak < 36 && P[peak] > 1.2, `peak ${P[peak]} at ${peak}`);
});

test('voronoi: the cells tile the box, and every probe lies in the cell of its nearest point (brute force)', () => {
  const rnd = mulberry32(9), w = 300, h = 170;
  const poisson = new Sampler({ width: w, height: h, radius: 9, seed: 4 });
  poisson.fill();
  // An even set, white noise, a clump with far outliers, and duplicates-free tiny sets.
  const white = Float64Array.from({ length: 600 }, (_, i) => rnd() * (i % 2 ? h : w));
  const clump = Float64Array.from({ length: 400 }, (_, i) => (i < 390 ? 20 + rnd() * 10 : rnd() * (i % 2 ? h : w)));
  for (const [name, xy] of [['poisson', poisson.positions], ['white', white], ['clump', clump], ['one', new Float64Array([5, 5])], ['two', new Float64Array([10, 10, 250, 150])]]) {
    const n = xy.length / 2, { cells, areas } = voronoi(xy, n, w, h);
    const total = areas.reduce((a, b) => a + b, 0);
    assert.ok(Math.abs(total - w * h) < 1e-6 * w * h, `${name}: the cells cover ${total} of ${w * h}`);
    let wrong = 0;
    for (let t = 0; t < 3000; t++) {
      const x = rnd() * w, y = rnd() * h;
      let best = 0, bd = Infinity;
      for (let i = 0; i < n; i++) { const d = (xy[2 * i] - x) ** 2 + (xy[2 * i + 1] - y) ** 2; if (d < bd) { bd = d; best = i; } }
      if (!inside(cells[best], x, y)) wrong++;
    }
    assert.equal(wrong, 0, `${name}: ${wrong} of 3000 probes outside their nearest point's cell`);
  }
  poisson.free();
});

/** Whether (x, y) is inside convex polygon `p` (either orientation), with a little slack. */
function inside(p, x, y) {
  let pos = 0, neg = 0;
  for (let v = 0; v < p.length; v += 2) {
    const u = (v + 2) % p.length, c = (p[u] - p[v]) * (y - p[v + 1]) - (p[u + 1] - p[v + 1]) * (x - p[v]);
    if (c > 1e-9) pos++;
    else if (c < -1e-9) neg++;
  }
  return pos === 0 || neg === 0;
}

test('inside: even-odd over every ring (a hole is outside, a second piece inside); uncovered: the share of the inside farther than r from every point', () => {
  const square = [0, 0, 10, 0, 10, 10, 0, 10], hole = [4, 4, 6, 4, 6, 6, 4, 6], apart = [20, 0, 30, 0, 30, 10];
  const rings = [square, hole, apart];
  assert.equal(insideRings(rings, 1, 1), true);
  assert.equal(insideRings(rings, 5, 5), false, 'in the hole');
  assert.equal(insideRings(rings, 15, 5), false, 'between the pieces');
  assert.equal(insideRings(rings, 28, 2), true, 'in the second piece');
  // One point at the centre of the square alone: covered within r = 3, the corners not.
  const one = uncovered([5, 5], [square], 10, 10, 3, 0.5);
  const want = 1 - (Math.PI * 9) / 100;
  assert.ok(Math.abs(one.share - want) < 0.03, `${one.share} against ${want}`);
  assert.equal(uncovered([], [square], 10, 10, 3, 1).share, 1, 'no point: all of it');
  assert.equal(uncovered([5, 5], [square], 10, 10, 10, 1).share, 0, 'r past the corners: none');
});
