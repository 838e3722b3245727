// The drop-ins' own promises, beside the peers' suites (tests/peer-suites, run from the tarball
// by tests/package): poisson-tree/pds and poisson-tree/f2d keep the peers' meaning on both
// engines, keep the distance where the peers do not (5-D), and refuse what the peers silently
// mishandle with an Error naming the option and the value, the sampler still usable after.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { createRequire } from 'node:module';
import PoissonDiskSampling from '../../js/pds.js';
import FastPoissonDiskSampling from '../../js/f2d.js';
import Peer from 'poisson-disk-sampling';
import { validatePoints } from './validate.mjs';
import { memory } from '../../js/load.js';
import { Sampler } from '../../js/pds/core.js';
import { seedFrom } from '../../js/pds/wasm.js';
import { inside } from '../../js/pds/check.js';

/** A seeded generator in [0, 1) (mulberry32), for repeatable sets. */
const seeded = (seed) => () => {
  seed = (seed + 0x6d2b79f5) >>> 0;
  let t = Math.imul(seed ^ (seed >>> 15), seed | 1);
  t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
  return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
};
const same = (a, b) => a.length === b.length && a.every((p, i) => p.every((v, k) => v === b[i][k]));

test('2-D, the default shell (the wasm path): every pair at least minDistance, every nearest neighbour within 2 × minDistance, fresh plain arrays in the order they came', () => {
  const o = { shape: [300, 200], minDistance: 6 };
  const pds = new PoissonDiskSampling(o, seeded(1));
  const first = pds.addRandomPoint();
  const grown = [pds.next(), pds.next()];
  const points = pds.fill();
  assert.equal(points, pds.getAllPoints(), 'fill() returns the array getAllPoints() does');
  assert.equal(points[0], first);
  assert.deepEqual(points.slice(1, 3), grown, 'next() points come in order');
  assert.ok(points.length > 700, `${points.length} points`);
  assert.equal(new Set(points).size, points.length, 'each point its own array');
  assert.ok(points.every((p) => Object.getPrototypeOf(p) === Array.prototype));
  validatePoints(points, { ...o, maxDistance: 12 });
  assert.equal(pds.next(), null, 'nothing grows after fill()');
});

test('a seeded rng gives the same set every run, on the wasm path and on the JS engine; another seed another set', () => {
  for (const o of [{ shape: [200, 100], minDistance: 5 }, { shape: [200, 100], minDistance: 5, maxDistance: 7 }, { shape: [30, 30, 30], minDistance: 4 }]) {
    const a = new PoissonDiskSampling(o, seeded(7)).fill(), b = new PoissonDiskSampling(o, seeded(7)).fill();
    assert.ok(same(a, b), `${JSON.stringify(o)}: the same rng gave two sets`);
    assert.ok(!same(a, new PoissonDiskSampling(o, seeded(8)).fill()), `${JSON.stringify(o)}: another seed, the same set`);
  }
  const f = { shape: [200, 100], radius: 5 };
  assert.ok(same(new FastPoissonDiskSampling(f, seeded(3)).fill(), new FastPoissonDiskSampling(f, seeded(3)).fill()));
});

test('the rng makes every draw of addRandomPoint: coordinates are its draws times the shape', () => {
  const draws = [0.25, 0.5, 0.75, 0.125, 0.5];
  let i = 0;
  const pds = new PoissonDiskSampling({ shape: [40, 20, 10], minDistance: 2 }, () => draws[i++]);
  assert.deepEqual(pds.addRandomPoint(), [10, 10, 7.5]);
  const wasm = new PoissonDiskSampling({ shape: [40, 20], minDistance: 2 }, () => draws[i++ % 5]);
  i = 3;
  assert.deepEqual(wasm.addRandomPoint(), [5, 10]);
});

test('a point placed closer than minDistance moves the run to the JS engine, in 2-D and 3-D: every point kept, the later ones keep the distance from all (was: the core refuses it)', () => {
  for (const [o, least] of [[{ shape: [200, 200], minDistance: 8 }, 300], [{ shape: [60, 60, 60], minDistance: 8 }, 250]]) {
    const pds = new PoissonDiskSampling(o, seeded(2));
    pds.addPoint(o.shape.map((s) => s / 2));
    for (let i = 0; i < 40; i++) pds.next();
    const before = pds.getAllPoints().map((p) => p.slice());
    const near = [before[5][0] + 1, ...before[5].slice(1)];
    assert.deepEqual(pds.addPoint(near), near);
    const all = pds.fill();
    assert.ok(same(all.slice(0, 41), before), 'the points before stay, in order');
    assert.ok(all.length > least, `${o.shape.length}-D: ${all.length} points`);
    validatePoints(all, { ...o, forced: new Set([41]) });
  }
  // addRandomPoint ignores the distance too, on either engine.
  const tiny = new PoissonDiskSampling({ shape: [3, 3], minDistance: 8 }, seeded(4));
  tiny.addRandomPoint();
  tiny.addRandomPoint();
  assert.equal(tiny.getAllPoints().length, 2);
});

test('reset() gives a new array (the one read before keeps its points) and a new set from the same rng stream', () => {
  for (const o of [{ shape: [100, 100], minDistance: 5 }, { shape: [100, 100], minDistance: 5, maxDistance: 6 }]) {
    const pds = new PoissonDiskSampling(o, seeded(5));
    const a = pds.fill();
    pds.addPoint([a[0][0] + 0.5, a[0][1]]); // and from the JS engine, once moved there
    const n = a.length;
    pds.reset();
    assert.equal(a.length, n);
    assert.equal(pds.getAllPoints().length, 0);
    const b = pds.fill();
    assert.notEqual(a, b);
    assert.ok(!same(a.slice(0, n), b));
    validatePoints(b, { ...o, maxDistance: o.maxDistance ?? 10 });
  }
});

test('3-D with the default shell runs on the wasm core: the set is a Sampler\'s with depth, seeded as the drop-in seeds it; the distance kept, inside the shape, about as many points as the peer (was: the JS engine)', () => {
  const o = { shape: [40, 30, 20], minDistance: 3 };
  const points = new PoissonDiskSampling(o, seeded(4)).fill();
  // fill(): addRandomPoint's three draws, then the core's seed from two more (pds/wasm.js).
  const draw = seeded(4), first = o.shape.map((s) => inside(draw(), s));
  const core = new Sampler({ width: 40, height: 30, depth: 20, radius: 3, tries: 30, seed: seedFrom(draw) });
  core.addSeed(...first);
  core.fill();
  assert.deepEqual(points.flat(), [...core.positions], 'the drop-in\'s 3-D set is the core\'s');
  core.free();
  validatePoints(points, { ...o, maxDistance: 6 });
  const theirs = new Peer(o, seeded(4)).fill().length;
  assert.ok(points.length > 0.9 * theirs && points.length < 1.15 * theirs, `${points.length} points, the peer ${theirs}`);
});

test('1 to 5 dimensions (2-D and 3-D here with another shell, so on the JS engine): the distance kept, inside the shape, about as many points as the peer (in 5-D the peer, with a ±2 cell neighbourhood, places pairs too close)', () => {
  const cases = [[[400], 3], [[60, 40], 3, 5], [[24, 24, 24], 3, 5], [[12, 12, 12, 12], 3], [[10, 10, 10, 10, 10], 2.5]];
  for (const [shape, minDistance, maxDistance] of cases) {
    const o = { shape, minDistance, maxDistance, tries: 30 };
    const ours = new PoissonDiskSampling(o, seeded(9)).fill();
    validatePoints(ours, { ...o, maxDistance: maxDistance ?? 2 * minDistance });
    const theirs = new Peer(o, seeded(9)).fill().length;
    // The peer's 5-D count includes its too-close pairs.
    assert.ok(ours.length > 0.9 * theirs && ours.length < 1.1 * theirs, `${shape.length}-D: ${ours.length} points, the peer ${theirs}`);
  }
});

test('a distanceFunction: each pair at least min + (max − min)·lerp(the two values, bias), candidates at the parent\'s distance, getAllPointsWithDistance() the values', () => {
  for (const bias of [0, 0.5, 1]) {
    const f = (p) => p[0] / 120;
    const o = { shape: [120, 80], minDistance: 2, maxDistance: 6, tries: 20, distanceFunction: f, bias };
    const pds = new PoissonDiskSampling(o, seeded(11));
    const points = pds.fill();
    const withValues = pds.getAllPointsWithDistance();
    assert.equal(withValues.length, points.length);
    withValues.forEach((q, i) => assert.deepEqual(q, [...points[i], f(points[i])]));
    for (let i = 0; i < points.length; i++) {
      for (let j = 0; j < i; j++) {
        const [u, w] = [f(points[i]), f(points[j])].sort((x, y) => x - y);
        const e = Math.hypot(points[i][0] - points[j][0], points[i][1] - points[j][1]);
        assert.ok(e >= 2 + 4 * (u + (w - u) * bias) - 1e-12, `bias ${bias}: ${i} and ${j} ${e} apart`);
      }
    }
    assert.ok(points.length > 150, `${points.length} points`);
  }
  assert.throws(() => new PoissonDiskSampling({ shape: [9, 9], minDistance: 1 }).fill() && new PoissonDiskSampling({ shape: [9, 9], minDistance: 1 }).getAllPointsWithDistance(), /is not available in fixed-density implementation/);
});

test('bad input the peer silently mishandles throws an Error naming the option and the value', () => {
  const bad = [
    [{ shape: [NaN, 10], minDistance: 1 }, /shape\[0\] must be a finite number > 0 \(got NaN\)/],
    [{ shape: [10, -3], minDistance: 1 }, /shape\[1\] must be a finite number > 0 \(got -3\)/],
    [{ shape: [], minDistance: 1 }, /shape must have 1 to 5 extents/],
    [{ shape: [1, 1, 1, 1, 1, 1], minDistance: 1 }, /shape must have 1 to 5 extents.*got 6/],
    [{ shape: '10x10', minDistance: 1 }, /shape must be an array/],
    [{ shape: [10, 10], minDistance: -2 }, /minDistance must be a finite number > 0 \(got -2\)/],
    [{ shape: [10, 10], minDistance: '2' }, /minDistance must be a finite number > 0 \(got "2"\)/],
    [{ shape: [10, 10] }, /minDistance is missing/],
    [{ shape: [10, 10], minDistance: 2, maxDistance: 1 }, /maxDistance must be at least minDistance \(2\).*\(got 1\)/],
    [{ shape: [10, 10], minDistance: 2, tries: Infinity }, /tries must be a finite number \(0 or none for 30; at most 10000 are used\) \(got Infinity\)/],
    [{ shape: [10, 10], minDistance: 2, tries: 'many' }, /tries must be a finite number.*\(got "many"\)/],
    [{ shape: ['10', 'wide'], minDistance: 2 }, /shape\[1\] must be a finite number > 0 \(got "wide"\)/],
    [{ shape: [10, 10], minDistance: 2, bias: NaN }, /bias must be a number from 0 to 1 \(got NaN\)/],
    [{ shape: [10, 10], minDistance: 2, distanceFunction: 0.5 }, /distanceFunction must be a function/],
    [{ shape: [10, 10], minDistanse: 2 }, /has no option "minDistanse": did you mean "minDistance"\?/],
    [{ shape: [10, 10], minDistance: 2, seed: 4 }, /has no option "seed": pass a seeded generator/],
    [{ shape: [10, 10], minDistance: 2, radius: 3 }, /give minDistance or radius \(the same thing\), not both \(got 2 and 3\)/],
  ];
  for (const [o, message] of bad) assert.throws(() => new PoissonDiskSampling(o), (e) => e instanceof Error && message.test(e.message), JSON.stringify(o));
  assert.throws(() => new PoissonDiskSampling({ shape: [10, 10], minDistance: 2 }, 42), /rng, the second argument, must be a function.*\(got 42\)/);
  const rigged = new PoissonDiskSampling({ shape: [10, 10], minDistance: 2 }, () => 1);
  assert.throws(() => rigged.fill(), /rng must return numbers from 0 to 1 \(1 excluded\).*\(got 1\)/);
  assert.equal(rigged.getAllPoints().length, 0, 'nothing was added');
  // A string is not a number, though it compares as one (was: '0.5' taken as 0.5).
  assert.throws(() => new PoissonDiskSampling({ shape: [100, 100], minDistance: 5 }, () => '0.5').fill(), /rng must return numbers from 0 to 1 \(1 excluded\).*\(got "0.5"\)/);
  assert.throws(() => new PoissonDiskSampling({ shape: [10, 10], minDistance: 2 }).addPoint('1,2'), /addPoint takes a point/);
  // What the peer accepts with a meaning, these accept with it.
  assert.equal(new PoissonDiskSampling({ shape: [10, 10], radius: 2, tries: 0, maxDistance: 0, bias: 7 }).fill().length > 3, true);
  // The peers' Math.max(least, Math.ceil(tries || 30)), and numeric strings as their arithmetic
  // reads them (was: each threw, though the peer ran; found switching, with a query string).
  const fill = (C, o) => new C(o, seeded(5)).fill();
  for (const [C, d, least] of [[PoissonDiskSampling, 'minDistance', 1], [FastPoissonDiskSampling, 'radius', 3]]) {
    const base = { shape: [60, 40], [d]: 3 };
    assert.deepEqual(fill(C, { ...base, tries: -4 }), fill(C, { ...base, tries: least }), `${C.name}: tries -4 is ${least}`);
    assert.deepEqual(fill(C, { ...base, tries: NaN }), fill(C, base), `${C.name}: tries NaN is 30`);
    assert.deepEqual(fill(C, { ...base, tries: '12', shape: ['60', ' 40 '] }), fill(C, { ...base, tries: 12 }), `${C.name}: numeric strings`);
    assert.deepEqual(fill(C, { ...base, tries: 20000 }), fill(C, { ...base, tries: 10000 }), `${C.name}: tries past 10000 are 10000`);
  }
  const pds = new PoissonDiskSampling({ shape: [10, 10], minDistance: 2 });
  assert.deepEqual([pds.addPoint([1]), pds.addPoint([1, 2, 3]), pds.addPoint([NaN, 1]), pds.addPoint([10, 1]), pds.addPoint([1, -0.1])], [null, null, null, null, null]);
});

test('a distanceFunction that returns NaN, an infinity, no number or throws: an Error naming it and the value; nothing is added and the sampler goes on', () => {
  for (const [wrong, message] of [[NaN, /distanceFunction must return a number from 0 to 1 \(got NaN for the point \[/], [Infinity, /\(got Infinity for the point/], [undefined, /\(got undefined for the point/], ['half', /\(got "half" for/], ['throw', /distanceFunction threw for the point \[[\d., ]+\] \(no value here\); nothing was added/]]) {
    let fail = 0;
    const f = (p) => {
      if (p[0] > 30 && fail++ < 1) {
        if (wrong === 'throw') throw new Error('no value here');
        return wrong;
      }
      return 0.5;
    };
    const o = { shape: [60, 40], minDistance: 2, maxDistance: 4, distanceFunction: f };
    const pds = new PoissonDiskSampling(o, seeded(13));
    pds.addPoint([10, 10]);
    let e;
    try {
      while (pds.next());
    } catch (caught) {
      e = caught;
    }
    assert.ok(e instanceof Error && message.test(e.message), `${wrong}: ${e?.message}`);
    if (wrong === 'throw') assert.equal(e.cause.message, 'no value here');
    const n = pds.getAllPoints().length;
    assert.equal(pds.getAllPointsWithDistance().length, n, 'the values match the points');
    const all = pds.fill();
    assert.ok(all.length > n + 50, 'it goes on');
    validatePoints(all, { shape: o.shape, minDistance: 2 + 2 * 0.5 - 1e-12 });
  }
});

test('a distanceFunction past [0, 1] is clamped to it, and a numeric string is its number, as the peer runs them (was: an Error at the first value over 1, a radial density\'s corner)', () => {
  // The distance from the centre over 250: 1.41 in the corners; the peer fills it.
  const o = { shape: [500, 500], minDistance: 2, maxDistance: 8, distanceFunction: (p) => Math.hypot(p[0] - 250, p[1] - 250) / 250 };
  const ours = new PoissonDiskSampling(o, seeded(3)), all = ours.fill(), peer = new Peer(o, seeded(3)).fill().length;
  assert.ok(Math.abs(all.length - peer) < 0.1 * peer, `${all.length} points against the peer's ${peer}`);
  const v = ours.getAllPointsWithDistance().map((p) => p[2]);
  assert.ok(v.every((x) => x >= 0 && x <= 1) && v.some((x) => x === 1), 'the values as kept: clamped, some at 1');
  for (let i = 0; i < all.length; i += 7) {
    for (let j = 0; j < all.length; j++) {
      if (i === j) continue;
      const need = 2 + 6 * Math.min(v[i], v[j]) - 1e-9;
      assert.ok(Math.hypot(all[i][0] - all[j][0], all[i][1] - all[j][1]) >= need, `points ${i} and ${j}`);
    }
  }
  for (const value of [-1, 1.5, '0.5', ' 1 ']) {
    const p = new PoissonDiskSampling({ shape: [9, 9], minDistance: 1, distanceFunction: () => value });
    assert.deepEqual(p.addPoint([1, 1]), [1, 1]);
    assert.equal(p.getAllPointsWithDistance()[0][2], Math.min(1, Math.max(0, Number(value))));
  }
});

test('a shape past the core\'s cell cap runs on the JS engine; past the JS engine\'s an Error says so; an rng that misbehaves at the core\'s seeding throws and adds nothing', () => {
  // 3000² at r = 1: 18 M cells of r/√2, past the core's 2^23 and within the JS engine's 2^25.
  const big = new PoissonDiskSampling({ shape: [3000, 3000], minDistance: 1 }, seeded(19));
  big.addPoint([1500, 1500]);
  for (let i = 0; i < 200; i++) big.next();
  validatePoints(big.getAllPoints(), { shape: [3000, 3000], minDistance: 1, maxDistance: 2 });
  assert.equal(big.getAllPoints().length, 201);
  assert.throws(() => new PoissonDiskSampling({ shape: [6000, 6000], minDistance: 1 }).addPoint([1, 1]), /PoissonDiskSampling: the shape and distance need 72012196 grid cells, more than 33554432: use a larger distance or a smaller shape \(got shape \[6000, 6000\]/);
  // The core is seeded at the first point: two draws after addRandomPoint's two, the second bad.
  let calls = 0;
  const late = new PoissonDiskSampling({ shape: [50, 50], minDistance: 2 }, () => (calls++ === 3 ? 1 : 0.5));
  assert.throws(() => late.addRandomPoint(), /rng must return numbers from 0 to 1 \(1 excluded\).*\(got 1\)/);
  assert.equal(late.getAllPoints().length, 0, 'nothing was added');
  assert.ok(late.fill().length > 50, 'and it goes on');
});

test('a grid of 2^31 cells or more on an axis is refused by its count, not wrapped (was: a RangeError for minDistance 1e-10, and a shape 9.1e9 long gave 75 points over a sliver of it)', () => {
  const cap = /the shape and distance need (?:[\d.e+]+|Infinity) grid cells, more than 33554432: use a larger distance or a smaller shape/;
  for (const [shape, minDistance] of [[[100, 60], 1e-10], [[100, 60], 1e-300], [[1e12], 1], [[4294967296 * Math.SQRT1_2 * 3, 1], 1], [[100, 60, 10], 1e-100]]) {
    assert.throws(() => new PoissonDiskSampling({ shape, minDistance }).fill(), cap, `shape [${shape}], minDistance ${minDistance}`);
  }
  assert.throws(() => new FastPoissonDiskSampling({ shape: [100, 60], radius: 1e-10 }).fill(), cap);
  assert.ok(new PoissonDiskSampling({ shape: [100, 60], minDistance: 2 }).fill().length > 500, 'and a shape that fits still fills');
});

test('a constant rng (a mocked Math.random) ends in every dimension on the JS engine (was: fill() never returned: the direction\'s rejection loops drew for ever)', () => {
  for (const [o, v] of [[{ shape: [10, 10, 10, 10], minDistance: 3 }, 0], [{ shape: [30, 30, 30], minDistance: 3, maxDistance: 9 }, 0.5], [{ shape: [30, 30, 30], minDistance: 3, maxDistance: 6, distanceFunction: () => 0.5 }, 0.5], [{ shape: [30, 30], minDistance: 3, maxDistance: 9 }, 0], [{ shape: [6, 6, 6, 6, 6], minDistance: 3 }, 0.999]]) {
    const points = new PoissonDiskSampling(o, () => v).fill();
    assert.ok(points.length >= 1, `shape [${o.shape}], rng () => ${v}`);
    validatePoints(points, { shape: o.shape, minDistance: o.minDistance });
  }
});

test('a call into the sampler from inside its own rng or distanceFunction is an Error, and the sampler goes on (was: a next() in the rng left pairs closer than minDistance; a reset() there, an empty fill)', () => {
  const again = /was called from inside its own rng or distanceFunction, while another of its calls runs: call it after that call returns/;
  // The core draws from the rng only for its seed (the third draw, after the first point's two).
  for (const [what, o, at] of [['the JS engine', { shape: [50, 50], minDistance: 4, maxDistance: 9 }, 7], ['the core', { shape: [50, 50], minDistance: 4 }, 2]]) {
    for (const call of ['next', 'reset', 'fill', 'addRandomPoint']) {
      const rng = seeded(5);
      let p, calls = 0, armed = true;
      p = new PoissonDiskSampling(o, () => {
        if (armed && calls++ === at) p[call]();
        return rng();
      });
      // A next() before the first point is placed returns null and touches nothing.
      if (what === 'the core' && call === 'next') validatePoints(p.fill(), { shape: o.shape, minDistance: 4 });
      else assert.throws(() => p.fill(), again, `${what}: ${call}() in the rng`);
      armed = false;
      validatePoints(p.fill(), { shape: o.shape, minDistance: 4 });
    }
  }
  let f, n = 0;
  f = new FastPoissonDiskSampling({ shape: [40, 40], radius: 3 }, () => (n++ === 0 ? f.fill() : 0.5));
  assert.throws(() => f.fill(), again);
  let d, m = 0;
  d = new PoissonDiskSampling({ shape: [50, 50], minDistance: 4, maxDistance: 6, distanceFunction: () => (m++ === 3 ? d.next() : 0) }, seeded(2));
  assert.throws(() => d.fill(), again);
});

test('poisson-tree/f2d: every nearest neighbour at the radius, within 5e-14 on the suite\'s scale (a few units in the last place of the extent on larger ones); tries under 3 are 3; 2-D only, its options only', () => {
  for (const [shape, radius, within] of [[[60, 40], 2, 5e-14], [[300, 300], 7, 300 * 2 ** -48]]) {
    const f = new FastPoissonDiskSampling({ shape, radius, tries: 10 }, seeded(17));
    const points = f.fill();
    assert.equal(points, f.getAllPoints());
    const nearest = validatePoints(points, { shape, minDistance: radius - 5e-14 });
    for (const e of nearest) assert.ok(Math.abs(e - radius) < within, `a nearest neighbour ${e} away, radius ${radius}`);
  }
  assert.ok(same(new FastPoissonDiskSampling({ shape: [50, 50], radius: 3, tries: 1 }, seeded(1)).fill(), new FastPoissonDiskSampling({ shape: [50, 50], minDistance: 3, tries: 3 }, seeded(1)).fill()));
  assert.throws(() => new FastPoissonDiskSampling({ shape: [10, 10, 10], radius: 1 }), /shape must have 2 extents, \[width, height\] \(got 3\)/);
  // poisson-disk-sampling's options as they are, maxDistance and all: taken, as the peer takes them (was: "has no option").
  const shared = { shape: [50, 50], minDistance: 3, maxDistance: 6, tries: 10 };
  assert.ok(same(new FastPoissonDiskSampling(shared, seeded(4)).fill(), new FastPoissonDiskSampling({ ...shared, maxDistance: undefined }, seeded(4)).fill()), 'maxDistance changes nothing');
  assert.throws(() => new FastPoissonDiskSampling({ ...shared, maxDistance: 2 }), /maxDistance must be at least the radius \(3\), or left out: it has no effect here.*\(got 2\)/);
  assert.throws(() => new FastPoissonDiskSampling({ shape: [10, 10], radius: 1, bias: 1 }), /has no option "bias": .*use poisson-tree\/pds/);
  assert.throws(() => new FastPoissonDiskSampling({ shape: [10, 10], radius: 0 }), /radius must be a finite number > 0 \(got 0\)/);
});

test('poisson-tree/f2d on the wasm core: every nearest neighbour at r within 5e-14, by brute force over whole fills, as dense as the peer; a point closer than r hands the run to the JS engine, which goes on', async () => {
  const { default: PeerF2d } = await import('fast-2d-poisson-disk-sampling');
  const nearest = (points) => points.map((p, i) => points.reduce((m, q, j) => (j === i ? m : Math.min(m, Math.hypot(p[0] - q[0], p[1] - q[1]))), Infinity));
  let ours = 0, theirs = 0;
  for (const [shape, radius, tries] of [[[50, 50], 4, 10], [[64, 48], 2.5, 30], [[50, 30], 1.5, 3]]) {
    for (let seed = 1; seed <= 4; seed++) {
      const points = new FastPoissonDiskSampling({ shape, radius, tries }, seeded(seed)).fill();
      for (const [i, e] of nearest(points).entries()) assert.ok(Math.abs(e - radius) < 5e-14, `${shape} r ${radius}: point ${i}'s nearest neighbour ${e} away`);
      ours += points.length;
      theirs += new PeerF2d({ shape, radius, tries }, seeded(seed)).fill().length;
    }
  }
  assert.ok(Math.abs(ours / theirs - 1) < 0.02, `${ours} points against the peer's ${theirs}`);
  // A point too close for the core: the run goes on in JS, with every point kept.
  const f = new FastPoissonDiskSampling({ shape: [60, 40], radius: 2 }, seeded(5));
  const before = f.fill().length, [x, y] = f.getAllPoints()[7];
  assert.deepEqual(f.addPoint([x + 0.5, y]), [x + 0.5, y]);
  while (f.next());
  assert.equal(f.getAllPoints().length, before + 1, 'a full set, and the new point');
  f.reset();
  assert.ok(f.fill().length > 200, 'after reset, a new run');
  validatePoints(f.getAllPoints(), { shape: [60, 40], minDistance: 2 });
});

test('require() gives the class itself, as import does (node >= 20.19 loads ES modules with require)', () => {
  const require = createRequire(import.meta.url);
  assert.equal(require('../../js/pds.js'), PoissonDiskSampling);
  assert.equal(require('../../js/f2d.js'), FastPoissonDiskSampling);
});

test('dropped drop-ins do not pin wasm memory: a finished run gives its core back, and past 256 MiB of cores the oldest run moves to its JS engine and still grows a valid set (was: 100 instances made and dropped mid-run took wasm memory to its 4 GiB cap; a red-team find)', () => {
  // Mid-run and dropped, as the peers' users do (they have no free()): a core each, ~30 MB.
  const keep = new FastPoissonDiskSampling({ shape: [200, 200], radius: 2 }, seeded(8));
  keep.addRandomPoint();
  for (let i = 0; i < 50; i++) keep.next();
  for (let k = 0; k < 100; k++) {
    const s = new FastPoissonDiskSampling({ shape: [1920, 1080], radius: 2 }, seeded(k));
    s.addRandomPoint();
    s.next();
  }
  assert.ok(memory.buffer.byteLength < 600 * 2 ** 20, `wasm memory ${memory.buffer.byteLength} B after 100 dropped runs`);
  // The first run, moved to its JS engine part-way, grows on to a valid set of the usual size.
  const points = keep.fill();
  validatePoints(points, { shape: [200, 200], minDistance: 2 });
  assert.ok(points.length > 0.8 * 0.87 * 200 * 200 / 4, `${points.length} points`);
  // Filled runs give their cores back at once: the same memory again, none grown.
  const before = memory.buffer.byteLength;
  for (let k = 0; k < 30; k++) new PoissonDiskSampling({ shape: [1000, 1000], minDistance: 2 }, seeded(k)).fill();
  assert.equal(memory.buffer.byteLength, before, 'filled runs kept their cores');
  // A finished run takes a point and grows from it on the JS engine.
  const f = new FastPoissonDiskSampling({ shape: [200, 200], radius: 2 }, seeded(3));
  const n = f.fill().length;
  f.addPoint([100.5, 100.5]);
  assert.ok(f.getAllPoints().length === n + 1 && f.fill().length >= n + 1);
});

test('a direction in space is a unit vector uniform on the sphere (Marsaglia\'s map, js/pds/direction.js): coordinate means 0, their squares 1/3, an eighth in each octant', async () => {
  const { sphere } = await import('../../js/pds/direction.js');
  let seed = 7;
  const draw = () => ((seed = (Math.imul(seed, 1664525) + 1013904223) >>> 0) / 2 ** 32);
  const n = 200000, out = new Float64Array(3), mean = [0, 0, 0], sq = [0, 0, 0], octant = new Array(8).fill(0);
  for (let i = 0; i < n; i++) {
    sphere(draw, out, 0);
    assert.ok(Math.abs(Math.hypot(out[0], out[1], out[2]) - 1) < 1e-12);
    for (let a = 0; a < 3; a++) { mean[a] += out[a] / n; sq[a] += out[a] ** 2 / n; }
    octant[(out[0] > 0) + 2 * (out[1] > 0) + 4 * (out[2] > 0)]++;
  }
  // Standard errors: sqrt(1/3n) for a mean, sqrt(4/45n) for a mean square, sqrt(7/64n)·n for a count.
  for (let a = 0; a < 3; a++) {
    assert.ok(Math.abs(mean[a]) < 4 * Math.sqrt(1 / (3 * n)), `axis ${a}: mean ${mean[a]}`);
    assert.ok(Math.abs(sq[a] - 1 / 3) < 4 * Math.sqrt(4 / (45 * n)), `axis ${a}: mean square ${sq[a]}`);
  }
  for (const c of octant) assert.ok(Math.abs(c - n / 8) < 4 * Math.sqrt((7 / 64) * n), `octants ${octant}`);
});
