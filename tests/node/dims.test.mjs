// A box in 3-D from JavaScript ("poisson-tree/variable", whose .wasm has it; `depth`): the shared
// validate() in three dimensions, seeds at (x, y, z), the torus, determinism, the errors, and
// the plane's methods refused. Its own file, so its own process: this entry's .wasm must be the
// one loaded (js/sampler.js is one module a process).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { forEachEdge, initSync, poissonDisc, Sampler } from '../../js/variable.js';
import { validate } from './validate.mjs';

initSync();

test('a 3-D fill keeps every invariant, both schemes, in the box and on the torus', () => {
  for (const scheme of ['classic', 'dense']) {
    for (const wrap of [false, true]) {
      const s = new Sampler({ width: 24, height: 20, depth: 16, radius: 2, scheme, wrap, seed: 5 });
      const n = s.fill();
      assert.ok(n > 250, `${scheme}, wrap ${wrap}: ${n} points`);
      assert.equal(s.positions.length, 3 * n);
      assert.ok(s.isDone && s.depth === 16 && s.wrap === wrap);
      validate(s);
      s.free();
    }
  }
});

test('the same seed gives the same points in 3-D, and poissonDisc returns them with stride 3', () => {
  const o = { width: 30, height: 20, depth: 10, radius: 1.5, seed: 9 };
  const a = poissonDisc(o), b = poissonDisc(o), c = poissonDisc({ ...o, seed: 10 });
  assert.deepEqual(a, b);
  assert.notDeepEqual(a, c);
  assert.equal(a.length % 3, 0);
  const s = new Sampler(o);
  let steps = 0;
  while (s.stepPoints(17) > 0) steps++;
  assert.deepEqual(s.positions, a);
  assert.ok(steps > 10);
  s.free();
});

test('seeds in 3-D: at (x, y, z) in a group, refused too close or out of the box, and the tree grows from them', () => {
  const s = new Sampler({ width: 20, height: 20, depth: 20, radius: 2, seed: 1 });
  assert.deepEqual(s.addSeed(10, 10, 10, 4), { placed: true, index: 0 });
  assert.deepEqual(s.addSeed(10, 10, 11, 4), { placed: false, reason: 'tooClose', conflict: 0 });
  assert.deepEqual(s.addSeed(10, 10, 20, 4), { placed: false, reason: 'outOfBounds' });
  assert.deepEqual(s.addSeed(10, 10, NaN, 4), { placed: false, reason: 'outOfBounds' });
  assert.deepEqual(s.addSeed(10, 10, 13, 4, 0), { placed: true, index: 1 });
  assert.deepEqual(s.addSeed(2, 2, 2, 6), { placed: true, index: 2 });
  assert.deepEqual([...s.parents], [-1, 0, -1]);
  // A call written for the plane: the message shows the call in 3-D (was: only "z must be a number").
  assert.throws(() => s.addSeed(1, 1), { message: 'z must be a number: a sampler with depth takes addSeed(x, y, z, group, parent) (got undefined)' });
  assert.throws(() => s.addSeed(1, 1, 'a'), /takes addSeed\(x, y, z, group, parent\) \(got "a"\)/);
  s.fill();
  validate(s);
  assert.ok([...s.groups].every((g) => g === 4 || g === 6));
  s.free();
});

test('bad 3-D options and the plane\'s own are Errors that name them', () => {
  const box = { width: 20, height: 20, depth: 20, radius: 2 };
  const cases = [
    [{ depth: -1 }, /depth must be a finite number > 0 \(got -1\)$/],
    [{ depth: NaN }, /depth must be a finite number > 0 \(got NaN\)$/],
    [{ depth: '3' }, /depth must be a number \(got "3"\)$/],
    [{ width: 0 }, /width must be a finite number > 0 \(got 0\)$/],
    [{ radius: 1e-3, depth: 1e9 }, /radius too small for this box: its grid of cells of radius\/sqrt\(3\), two more round each side, .*\(got 20 x 20 x 1000000000, radius 0.001\)$/],
    [{ wrap: true, depth: 5 }, /wrap needs width, height and depth of at least 4 x radius \(got 20 x 20 x 5, radius 2\)$/],
    [{ maximal: true }, /maximal is the plane's/],
    [{ nonCrossing: true }, /nonCrossing is the plane's/],
    [{ radius: undefined, radii: { data: [1, 2], cols: 2, rows: 1 } }, /radii is the plane's/],
    [{ polygon: [[[1, 1], [9, 1], [9, 9]]] }, /polygon is the plane's/],
    [{ dpeth: 3 }, /did you mean "depth"/],
  ];
  for (const [o, message] of cases) assert.throws(() => new Sampler({ ...box, ...o }), message, JSON.stringify(o));
  const s = new Sampler({ ...box, seed: 2 });
  for (const f of [() => s.nearestMap(2, 2, new Uint32Array(4)), () => s.setTracing(true)]) {
    assert.throws(f, /is not for a sampler with depth: it is the plane's/);
  }
  // Nothing was lost: the sampler still fills.
  assert.ok(s.fill() > 100);
  s.free();
});

test('a freed 3-D sampler\'s memory is reused: making and freeing many keeps memory flat', () => {
  const make = () => {
    const s = new Sampler({ width: 40, height: 40, depth: 40, radius: 2, seed: 3 });
    s.fill();
    s.free();
  };
  make();
  const { memory } = initSync();
  const before = memory.buffer.byteLength;
  for (let i = 0; i < 20; i++) make();
  assert.equal(memory.buffer.byteLength, before);
});

test('nearest(x, y, z) in 3-D agrees with brute force, on the torus too, and needs its z', () => {
  for (const wrap of [false, true]) {
    const s = new Sampler({ width: 24, height: 20, depth: 16, radius: 2, wrap, seed: 4 });
    s.fill();
    const P = s.positions, n = s.length, sides = [24, 20, 16];
    for (let t = 0; t < 300; t++) {
      const q = sides.map((e) => (Math.random() * 1.6 - 0.3) * e);
      let best = -1, bd = Infinity;
      for (let i = 0; i < n; i++) {
        let d = 0;
        for (let a = 0; a < 3; a++) {
          let e = Math.abs(P[3 * i + a] - q[a]);
          if (wrap) e = Math.min(e % sides[a], sides[a] - (e % sides[a]));
          d += e * e;
        }
        if (d < bd) [best, bd] = [i, d];
      }
      assert.equal(s.nearest(...q), best, JSON.stringify(q));
    }
    assert.throws(() => s.nearest(1, 2), { message: 'z must be a number: a sampler with depth takes nearest(x, y, z) (got undefined)' });
    assert.equal(s.nearest(NaN, 1, 1), -1);
    s.free();
  }
});

test('forEachEdge in 3-D gives each edge\'s x and y, read with stride 3 (was: stride 2, other points\' coordinates)', () => {
  const s = new Sampler({ width: 10, height: 10, depth: 10, radius: 2, seed: 1 });
  s.fill();
  const P = s.positions, par = s.parents;
  let edges = 0;
  forEachEdge(s, (x0, y0, x1, y1, group, child) => {
    const p = par[child];
    assert.deepEqual([x0, y0, x1, y1], [P[3 * p], P[3 * p + 1], P[3 * child], P[3 * child + 1]]);
    edges++;
  });
  assert.equal(edges, [...par].filter((p) => p >= 0).length);
  assert.ok(edges > 20);
  s.free();
});

