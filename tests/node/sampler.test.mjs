// The wasm package from JavaScript, in node 20: what `import { Sampler, initSync }` users get.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { forEachEdge, initSync, Sampler, StepKind } from '../../js/index.js';
import { validate } from './validate.mjs';
import { MESSAGES, TOO_MANY_CELLS } from '../../js/sampler.js';
import { VariableNotBuilt, VariableUnsupported } from '../../pkg/messages.js';
import { VARIABLE_MESSAGES } from '../../pkg/variable-messages.js';

const wasm = initSync();
const ok = { width: 300, height: 200, radius: 6, seed: 1 };


test('fill, step and seeds through the JS API', () => {
  const s = new Sampler({ ...ok, nonCrossing: true });
  assert.equal(s.addSeed(150, 100, 2).placed, true);
  assert.deepEqual({ ...s.addSeed(151, 100, 2) }, { placed: false, reason: 'tooClose', conflict: 0 });
  assert.equal(s.step(), StepKind.Accepted);
  assert.equal(s.parents[s.lastIndex], 0);
  const n = s.fill();
  assert.equal(s.length, n + 2);
  assert.ok(s.isDone && s.step() === StepKind.Done);
  assert.ok([...s.groups].every((g) => g === 2));
  validate(s);
  s.free();
});

test('the getters return copies: kept, written to or kept past free(), they change nothing (was: 567 pairs closer than r in the next sampler)', () => {
  const s = new Sampler({ width: 400, height: 300, radius: 4, seed: 2 });
  s.stepPoints(10);
  const kept = s.positions;
  s.fill();
  assert.equal(kept.length, 20, 'a kept array keeps what it was');
  assert.deepEqual([...kept], [...s.positions.subarray(0, 20)]);
  // Write through every array the sampler handed out, then free it and let a new sampler take
  // the same memory: the new one must be untouched.
  const mine = [s.positions, s.parents, s.groups, s.active];
  s.free();
  const t = new Sampler({ width: 400, height: 300, radius: 4, seed: 3 });
  for (const a of mine) a.fill(0);
  t.fill();
  validate(t);
  for (const a of [t.positions, t.parents]) a.fill(0);
  validate(t);
  t.free();
});

test('views() is zero-copy, and documented as valid until the next call that may allocate', () => {
  const s = new Sampler({ width: 400, height: 300, radius: 4, seed: 2 });
  s.fill();
  const v = s.views();
  assert.equal(v.positions.buffer, wasm.memory.buffer, 'a view of wasm memory');
  assert.deepEqual([...v.positions], [...s.positions]);
  assert.deepEqual([...v.parents], [...s.parents]);
  assert.deepEqual([...v.groups], [...s.groups]);
  assert.equal(v.active.length, 0);
  // A view taken before the points existed shows the length it had: read views() again.
  const t = new Sampler({ width: 400, height: 300, radius: 4, seed: 2 });
  const early = t.views().positions;
  t.fill();
  assert.equal(early.length, 0);
  assert.equal(t.views().positions.length, 2 * t.length);
  s.free();
  t.free();
});

test('same seed, same points; BigInt seeds accepted', () => {
  const run = (seed) => { const s = new Sampler({ ...ok, seed }); s.fill(); const p = [...s.positions]; s.free(); return p; };
  assert.deepEqual(run(7), run(7n));
  assert.notDeepEqual(run(7), run(8));
});

// The bad-input matrix: every option and argument, every kind of bad value. Each throws an
// Error naming the argument (never a RuntimeError), and the sampler stays usable afterwards.
const BAD_NUMBERS = [NaN, Infinity, -Infinity, 0, -1, -0, 1e300, '5', undefined, null, {}, [], 5n, true];

function throwsNaming(f, name) {
  let err;
  try { f(); } catch (e) { err = e; }
  assert.ok(err instanceof Error, `expected an Error naming ${name}`);
  assert.ok(!(err instanceof WebAssembly.RuntimeError), `a wasm trap: ${err}`);
  assert.match(err.message, new RegExp(name), `message "${err.message}" should name ${name}`);
}

test('the codes js/ names itself index the messages they mean (MESSAGES follows the core\'s code order: tests/native/errors.rs)', () => {
  assert.match(MESSAGES[TOO_MANY_CELLS - 1], /^radius too small/);
  // The codes only poisson-tree/variable gives are in its own table, not in every entry's.
  const variable = { [VariableNotBuilt]: /^radii is not in this build/, [VariableUnsupported]: /without nonCrossing/ };
  for (const [code, text] of Object.entries(variable)) {
    assert.match(VARIABLE_MESSAGES[code], text, `code ${code}`);
    assert.equal(MESSAGES[code - 1], null, `code ${code} is not in every entry's table`);
  }
});

/** tests/common/mod.rs `hash`: FNV-1a 64 over each value as 8 little-endian bytes (positions as f64 bits, parents and groups as u64). */
const fnv = (positions, parents, groups) => {
  const P = 0x100000001b3n, M = (1n << 64n) - 1n, b = new DataView(new ArrayBuffer(8));
  let h = 0xcbf29ce484222325n;
  const eat = () => { for (let i = 0; i < 8; i++) h = ((h ^ BigInt(b.getUint8(i))) * P) & M; };
  for (const v of positions) { b.setFloat64(0, v, true); eat(); }
  for (const v of [...parents, ...groups]) { b.setBigUint64(0, BigInt(v >>> 0), true); eat(); }
  return h;
};

test('the inlined wasm, whose large grids are banded, gives the native build\'s golden large set (tests/common/mod.rs GOLDEN_LARGE; the Rust wasm test runs without bands)', () => {
  const src = readFileSync(new URL('../common/mod.rs', import.meta.url), 'utf8');
  const fixture = src.match(/GOLDEN_LARGE: \(f64, f64, f64, u64, u32\) = \(([\d.]+), ([\d.]+), ([\d.]+), (\d+), ([\d_]+)\);/);
  const [w, h, r, sd, n] = fixture.slice(1).map((v) => Number(v.replaceAll('_', '')));
  const want = BigInt(src.match(/GOLDEN_LARGE_HASH: u64 = (0x[0-9a-f_]+);/)[1].replaceAll('_', ''));
  const s = new Sampler({ width: w, height: h, radius: r, seed: sd });
  assert.equal(s.stepPoints(n), n);
  assert.equal(fnv(s.positions, s.parents, s.groups), want);
  s.free();
});

test('bad constructor options throw readable Errors', () => {
  for (const v of [undefined, null, 5, 'x']) throwsNaming(() => new Sampler(v), 'options');
  for (const key of ['width', 'height', 'radius']) {
    for (const v of BAD_NUMBERS) {
      if (v === 1e300 && key !== 'radius') continue; // a huge side is valid; the grid cap decides
      throwsNaming(() => new Sampler({ ...ok, [key]: v }), key === 'radius' && v === 1e300 ? 'radius' : key);
    }
  }
  throwsNaming(() => new Sampler({ ...ok, width: 1e300 }), 'radius too small');
  for (const v of [NaN, Infinity, 0, -1, 2.5, 1e300, '30', null, {}, 30n]) throwsNaming(() => new Sampler({ ...ok, tries: v }), 'tries');
  for (const v of [NaN, Infinity, -1, 1.5, 2 ** 60, '1', {}, -1n, 2n ** 64n]) throwsNaming(() => new Sampler({ ...ok, seed: v }), 'seed');
  for (const v of ['fast', 1, null, {}]) throwsNaming(() => new Sampler({ ...ok, scheme: v }), 'scheme');
  for (const v of [1, 'yes', null]) throwsNaming(() => new Sampler({ ...ok, nonCrossing: v }), 'nonCrossing');
  // Accepted edge values: -0 and null seed mean "entropy"; 2^53 and 2^64-1 are valid seeds.
  for (const seed of [null, undefined, 0, -0, 2 ** 53, 2n ** 64n - 1n]) new Sampler({ ...ok, seed }).free();
});

test('bad method arguments throw, change nothing, and the sampler keeps working', () => {
  const s = new Sampler(ok);
  for (const v of [NaN, -Infinity, -1, 1.5, '3', undefined, null, {}, 3n]) {
    throwsNaming(() => s.stepPoints(v), 'n');
    throwsNaming(() => s.stepIterations(v), 'n');
  }
  for (const v of ['1', undefined, null, {}, 1n]) {
    throwsNaming(() => s.addSeed(v, 10), 'x');
    throwsNaming(() => s.addSeed(10, v), 'y');
    throwsNaming(() => s.nearest(v, 10), 'x');
  }
  for (const v of [-1, 1.5, 2 ** 32, NaN, '1', null, 1n]) throwsNaming(() => s.addSeed(10, 10, v), 'group');
  for (const v of [1, 'true', null]) throwsNaming(() => s.setTracing(v), 'on');
  for (const v of [NaN, -1, 1.5, '3', undefined, null, {}, 3n]) {
    throwsNaming(() => s.nearestMap(v, 4, new Uint32Array(16)), 'cols');
    throwsNaming(() => s.nearestMap(4, v, new Uint32Array(16)), 'rows');
  }
  throwsNaming(() => s.nearestMap(1e300, 4, new Uint32Array(16)), 'out');
  for (const v of [0, Infinity]) throwsNaming(() => s.nearestMap(v, 4, new Uint32Array(16)), 'cols');
  for (const out of [undefined, null, [], new Float64Array(16), {}]) assert.throws(() => s.nearestMap(4, 4, out), Error);
  assert.equal(s.length, 0);
  // Documented as accepted: NaN/Infinity/huge positions are "out of bounds"; Infinity/1e300 counts mean "no limit".
  for (const [x, y] of [[NaN, 1], [Infinity, 1], [-0, -1], [1e300, 5]]) assert.equal(s.addSeed(x, y).reason, 'outOfBounds');
  assert.equal(s.addSeed(-0, 0).placed, true);
  s.reset();
  assert.ok(s.stepPoints(1e300) > 100 && s.isDone);
  s.reset();
  assert.ok(s.stepIterations(Infinity) > 100 && s.isDone);
  validate(s);
  s.free();
});

test('the cell cap gives the documented error, and a smaller request still works after it', () => {
  throwsNaming(() => new Sampler({ width: 7680, height: 4320, radius: 2 }), 'radius too small');
  const s = new Sampler({ width: 3840, height: 2160, radius: 2, seed: 1 });
  assert.ok(s.memoryBytes > 4e6);
  s.stepPoints(1000);
  assert.equal(s.length, 1000);
  s.free();
});

test('nearestMap of a sparse set over a large grid is the brute-force nearest, tile by tile (was: 16 s for a 1024^2 map of 3,000 points, the rings reading the empty grid a pixel)', () => {
  for (const wrap of [false, true]) {
    const s = new Sampler({ width: 2000, height: 1500, radius: 1, seed: 3, wrap });
    s.addSeed(5, 5);
    s.stepPoints(2000);
    for (let k = 0; k < 40; k++) s.addSeed((k * 733) % 2000, (k * 379) % 1500);
    const cols = 300, rows = 260, out = new Uint32Array(cols * rows);
    s.nearestMap(cols, rows, out);
    const P = s.positions;
    for (let k = 0; k < out.length; k += 97) {
      const x = ((k % cols) + 0.5) * (2000 / cols), y = (Math.floor(k / cols) + 0.5) * (1500 / rows);
      let bd = Infinity;
      for (let i = 0; i < s.length; i++) {
        let dx = Math.abs(P[2 * i] - x), dy = Math.abs(P[2 * i + 1] - y);
        if (wrap) { dx = Math.min(dx, 2000 - dx); dy = Math.min(dy, 1500 - dy); }
        bd = Math.min(bd, dx * dx + dy * dy);
      }
      let dx = Math.abs(P[2 * out[k]] - x), dy = Math.abs(P[2 * out[k] + 1] - y);
      if (wrap) { dx = Math.min(dx, 2000 - dx); dy = Math.min(dy, 1500 - dy); }
      assert.ok(Math.abs(dx * dx + dy * dy - bd) <= 1e-9 * bd, `wrap ${wrap}, pixel ${k}: ${dx * dx + dy * dy} against ${bd}`);
    }
    s.free();
  }
});

test('nearestMap of a raster one pixel wide or one tall, past a tile of pixels, returns and is the nearest point (was: 1 x 65539 never returned, a tile 0 pixels wide)', () => {
  const s = new Sampler({ width: 100, height: 100, radius: 5, seed: 1 });
  s.fill();
  const P = s.positions;
  for (const [cols, rows] of [[1, 65539], [65539, 1], [2, 131073], [3, 70000]]) {
    const out = new Uint32Array(cols * rows);
    s.nearestMap(cols, rows, out);
    for (let k = 0; k < out.length; k += 1009) {
      const x = ((k % cols) + 0.5) * (100 / cols), y = (Math.floor(k / cols) + 0.5) * (100 / rows);
      const d2 = (i) => (P[2 * i] - x) ** 2 + (P[2 * i + 1] - y) ** 2;
      let bd = Infinity;
      for (let i = 0; i < s.length; i++) bd = Math.min(bd, d2(i));
      assert.equal(d2(out[k]), bd, `${cols} x ${rows}, pixel ${k}`);
    }
  }
  s.free();
});

test('nearestMap matches a brute-force nearest point on sampled pixels', () => {
  const s = new Sampler({ ...ok, radius: 15 });
  s.fill();
  const cols = 60, rows = 40, out = new Uint32Array(cols * rows);
  s.nearestMap(cols, rows, out);
  const P = s.positions;
  for (let k = 0; k < out.length; k += 7) {
    const x = ((k % cols) + 0.5) * (300 / cols), y = (Math.floor(k / cols) + 0.5) * (200 / rows);
    let best = -1, bd = Infinity;
    for (let i = 0; i < s.length; i++) {
      const d = (P[2 * i] - x) ** 2 + (P[2 * i + 1] - y) ** 2;
      if (d < bd) { bd = d; best = i; }
    }
    assert.equal(out[k], best, `pixel ${k}`);
  }
  throwsNaming(() => s.nearestMap(10, 10, new Uint32Array(5)), 'out');
  s.free();
});

test('addSeed with a parent: the point is its child; a parent that is not an earlier point throws, naming it', () => {
  const s = new Sampler({ width: 100, height: 100, radius: 5, seed: 1 });
  const a = s.addSeed(50, 50, 2);
  const b = s.addSeed(57, 50, 2, a.index);
  assert.deepEqual([...s.parents], [-1, a.index]);
  assert.ok(b.placed);
  for (const bad of [2, -1, 0.5, '0', null, NaN]) throwsNaming(() => s.addSeed(70, 50, 2, bad), 'parent');
  assert.equal(s.length, 2, 'nothing added by a refused call');
  validate(s);
  s.free();
});

test('every export js/sampler.js calls exists in the .wasm (was: resized() called a pt_resized that had been removed: a TypeError)', () => {
  const src = readFileSync(new URL('../../js/sampler.js', import.meta.url), 'utf8');
  const names = new Set([...src.matchAll(/#call\('(\w+)'/g)].map((m) => `pt_${m[1]}`));
  // (A `typeof wasm.pt_x` is a presence test, not a call.)
  for (const m of src.matchAll(/(?<!typeof )wasm\.(pt_\w+)/g)) names.add(m[1]);
  assert.ok(names.size >= 12, [...names].join(' '));
  const missing = [...names].filter((n) => typeof wasm[n] !== 'function');
  assert.deepEqual(missing, []);
  // js/radii.js calls the raster exports, which only poisson-tree/variable's .wasm has
  // (tests/node/variable.test.mjs checks them there).
  const radii = readFileSync(new URL('../../js/radii.js', import.meta.url), 'utf8');
  const more = [...radii.matchAll(/wasm\.(pt_\w+)/g)].map((m) => m[1]);
  assert.ok(more.length >= 4, more.join(' '));
  assert.deepEqual(more.filter((n) => typeof wasm[n] === 'function'), [], 'poisson-tree carries no raster exports');
});

test('wrap: a torus whose set tiles (validate checks across the seams), both schemes, seeds and groups', async () => {
  const { validate } = await import('./validate.mjs');
  for (const scheme of ['classic', 'dense']) {
    const s = new Sampler({ width: 123.4, height: 77.7, radius: 4, seed: 3, scheme, wrap: true });
    assert.equal(s.wrap, true);
    assert.equal(s.addSeed(1, 1, 1).placed, true);
    assert.equal(s.addSeed(122.9, 77.2, 2).placed, false, 'too close across the corner');
    s.fill();
    validate(s);
    // Some edge grows across a seam: parent and child more than 2r apart as stored.
    const P = s.positions, par = s.parents;
    assert.ok([...par].some((p, i) => p >= 0 && Math.hypot(P[2 * i] - P[2 * p], P[2 * i + 1] - P[2 * p + 1]) > 8), scheme);
    s.free();
  }
  // Without wrap the same set has pairs closer than r through the seams: the check is real.
  const plain = new Sampler({ width: 123.4, height: 77.7, radius: 4, seed: 3 });
  plain.fill();
  assert.throws(() => validate({ positions: plain.positions, parents: plain.parents, groups: plain.groups, length: plain.length, radius: 4, width: 123.4, height: 77.7, wrap: true }), /closer than r|edge/);
  plain.free();
  assert.throws(() => new Sampler({ width: 10, height: 40, radius: 3, wrap: true }), { message: 'wrap needs width and height of at least 4 x radius (with radii, 4 x the largest radius) (got 10 x 40, radius 3)' });
  assert.throws(() => new Sampler({ width: 40, height: 40, radius: 3, wrap: 1 }), { message: /wrap must be true or false/ });
});

test('maximal: true in this entry (whose .wasm leaves it out) throws an Error naming the entry that has it, in the words of the other options it has (was: a Cargo feature, to a JS user)', () => {
  assert.throws(() => new Sampler({ width: 100, height: 100, radius: 2, maximal: true }), { message: "maximal is in poisson-tree/variable, not this entry: import { Sampler } from 'poisson-tree/variable'" });
  assert.throws(() => new Sampler({ width: 100, height: 100, radius: 2, count: 50 }), { message: "count is in poisson-tree/variable, not this entry: import { Sampler } from 'poisson-tree/variable'" });
  const s = new Sampler({ width: 100, height: 100, radius: 2, maximal: false, seed: 1 });
  assert.equal(s.maximal, false);
  s.free();
});

test('reset() then fill() makes a set within 3 % of the first fill\'s size, on the plain grid and the banded one, both schemes (was: only "the digest differs"; a grid keeping stale cells fills far fewer)', () => {
  // 300×200 at r 2: a plain grid; 800² at r 1.5: 569 k cells, past 2^19, so banded.
  // (No validate() here: its crossing check is quadratic; the small sets below are validated.)
  for (const o of [{ width: 300, height: 200, radius: 2 }, { width: 800, height: 800, radius: 1.5 }]) {
    for (const scheme of ['classic', 'dense']) {
      const s = new Sampler({ ...o, scheme, seed: 11 });
      const first = s.fill();
      s.reset();
      assert.equal(s.length, 0);
      const again = s.fill();
      assert.ok(Math.abs(again / first - 1) < 0.03, `${o.width}×${o.height} ${scheme}: ${first} points, then ${again} after reset()`);
      s.free();
    }
  }
  const small = new Sampler({ width: 120, height: 80, radius: 4, seed: 3 });
  small.fill();
  small.reset();
  small.fill();
  validate(small);
  small.free();
});

/** Pairs of edges of `s` that properly cross (brute force, exact enough for the tests' sets). */
function crossings(s) {
  const P = s.positions, par = s.parents, e = [...par.keys()].filter((i) => par[i] >= 0);
  const o = (a, b, c) => Math.sign((P[2 * b] - P[2 * a]) * (P[2 * c + 1] - P[2 * a + 1]) - (P[2 * b + 1] - P[2 * a + 1]) * (P[2 * c] - P[2 * a]));
  let found = 0;
  for (const [u, i] of e.entries()) for (const j of e.slice(u + 1)) {
    const [a, b, c, d] = [par[i], i, par[j], j];
    if (a === c || a === d || b === c) continue;
    if (o(a, b, c) * o(a, b, d) < 0 && o(c, d, a) * o(c, d, b) < 0) found++;
  }
  return found;
}

test('carry() after a shrinking resize: the points inside the centred window go over in order, each edge whose ends both fit goes with them, the points cut from their parents named as such (no seeds: drawn without a dot), and the smaller set grows on under the rules (was: only one browser test; each cut edge drawn as a seed, a row of dots along the window\'s side)', async () => {
  const { carry } = await import('../../js/core/carry.js');
  const from = new Sampler({ width: 300, height: 200, radius: 6, seed: 4, nonCrossing: true });
  from.fill();
  const to = new Sampler({ width: 170, height: 110, radius: 6, seed: 5, nonCrossing: true });
  // One colour, so the tree is centred, not scaled: the old centre goes to the new one's.
  const ox = (170 - 300) / 2, oy = (110 - 200) / 2;
  const P = from.positions, par = from.parents;
  const inside = (i) => { const x = P[2 * i] + ox, y = P[2 * i + 1] + oy; return x >= 0 && y >= 0 && x < 170 && y < 110; };
  const kept = [...par.keys()].filter(inside);
  assert.ok(kept.length > 50 && kept.length < from.length / 2, `${kept.length} of ${from.length} inside`);
  const got = carry(from, to);
  assert.deepEqual([got.n, got.anew], [kept.length, false]);
  const Q = to.positions, qpar = to.parents, qg = to.groups, at = new Map(kept.map((i, j) => [i, j]));
  kept.forEach((i, j) => {
    assert.deepEqual([Q[2 * j], Q[2 * j + 1], qg[j]], [P[2 * i] + ox, P[2 * i + 1] + oy, from.groups[i]], `point ${i} carried as ${j}`);
    const p = par[i];
    assert.equal(qpar[j], p >= 0 && at.has(p) ? at.get(p) : -1, `point ${i}'s edge`);
  });
  assert.ok(kept.some((i) => par[i] >= 0 && at.has(par[i]) && at.get(par[i]) !== par[i]), 'some parent index moved (the case a stale index gets wrong)');
  // The points cut from their parents, named (drawn without a seed's dot); and carried again, still named.
  const cut = kept.filter((i) => par[i] >= 0 && !at.has(par[i])).map((i) => at.get(i));
  assert.ok(cut.length > 3, `${cut.length} cut`);
  assert.deepEqual(got.cut, cut);
  const again = new Sampler({ width: 170, height: 110, radius: 6, seed: 5, nonCrossing: true });
  assert.deepEqual(carry({ positions: Q, parents: qpar, groups: qg, width: 170, height: 110, cut: new Set(cut) }, again).cut, cut, 'cut before, still cut');
  again.free();
  validate(to);
  assert.equal(crossings(to), 0, 'crossing edges');
  to.fill();
  validate(to);
  assert.equal(crossings(to), 0, 'crossing edges after the fill');
  from.free(); to.free();
});

/** How many points of each colour `s` holds, by colour. */
const colours = (s) => { const m = new Map(); for (const g of s.groups) m.set(g, (m.get(g) ?? 0) + 1); return Object.fromEntries([...m].sort()); };

test('carry() where the centred window crops a colour away: the window slides to keep every colour, the points inside going over with every edge whose ends both fit; with `grow`, the tree then grows to the old share of the canvas (was: the tree scaled down and thinned, its kept points seeds without edges)', async () => {
  const { carry } = await import('../../js/core/carry.js');
  // Colour 1 near the left edge, colour 2 in the middle; 600 × 400 to 420 × 300 (about the same
  // shape): the window centred on the old (x 90 to 510) misses colour 1, the one at the left
  // (x 0 to 420) keeps both.
  const grown = (seed) => {
    const s = new Sampler({ width: 600, height: 400, radius: 8, seed, nonCrossing: true });
    s.addSeed(40, 200, 1);
    s.addSeed(330, 200, 2);
    s.stepPoints(100);
    return s;
  };
  const from = grown(6), to = new Sampler({ width: 420, height: 300, radius: 8, seed: 7, nonCrossing: true });
  const { n, anew } = carry(from, to);
  assert.equal(anew, false);
  assert.deepEqual(Object.keys(colours(to)), ['1', '2'], 'both colours kept');
  // A slide, not a regrowth: every point carried is an old one moved by one offset, and every
  // edge is an old edge.
  const P = from.positions, Q = to.positions;
  const key = (x, y) => `${x},${y}`, where = new Map([...Array(from.length).keys()].map((i) => [key(P[2 * i], P[2 * i + 1]), i]));
  // The one offset that takes the first carried point back to an old one and every other with it.
  const [dx, dy] = [...Array(from.length).keys()].map((i) => [Q[0] - P[2 * i], Q[1] - P[2 * i + 1]])
    .find(([dx, dy]) => [...Array(n).keys()].every((j) => where.has(key(Q[2 * j] - dx, Q[2 * j + 1] - dy)))) ?? assert.fail('no one offset moves the old points to the new');
  const index = [...Array(n).keys()].map((j) => where.get(key(Q[2 * j] - dx, Q[2 * j + 1] - dy)));
  assert.deepEqual(index, [...index].sort((a, b) => a - b), 'in their old order');
  assert.notEqual(dx, (420 - 600) / 2, 'the window slid off the centre');
  // Each edge is the old one; a point without one had none, or its parent was left outside.
  const carried = new Set(index);
  for (let j = 0; j < n; j++) {
    const old = from.parents[index[j]];
    if (to.parents[j] >= 0) assert.equal(old, index[to.parents[j]], `point ${j}'s edge is its old edge`);
    else assert.ok(old < 0 || !carried.has(old), `point ${j} lost the edge to its parent ${old}, which went over`);
  }
  validate(to);
  // `grow` (a still picture) on a larger canvas: every old point, centred, then grown to the old
  // share of the canvas.
  const again = grown(6), still = new Sampler({ width: 700, height: 460, radius: 8, seed: 7, nonCrossing: true });
  assert.equal(carry(again, still, { grow: true }).n, Math.round((102 * 700 * 460) / (600 * 400)));
  assert.deepEqual([...still.positions.slice(0, 2 * 102)], [...again.positions].map((v, i) => v + (i % 2 ? 30 : 50)), 'the old points first, centred');
  validate(still);
  for (const s of [from, to, again, still]) s.free();
});

test('carry() to a canvas of another shape (a phone turned), or where no window keeps every colour: the tree grows anew from each colour\'s first seed, in the same place relative to the canvas, to the old share of the canvas, every point but the seeds with its edge (was: scaled down to 5 % of its points, most of them dots without edges; a small tree kept only the band a window showed)', async () => {
  const { carry } = await import('../../js/core/carry.js');
  // A phone upright (390 × 844): a colour near the top and one near the bottom (no band 390 px
  // high holds five points of each), or both in the middle (a band holds them all).
  for (const [y1, y2] of [[60, 780], [380, 470]]) {
    const from = new Sampler({ width: 390, height: 844, radius: 8, seed: 6, nonCrossing: true });
    from.addSeed(195, y1, 1);
    from.addSeed(195, y2, 2);
    from.stepPoints(600);
    const to = new Sampler({ width: 844, height: 390, radius: 8, seed: 7, nonCrossing: true });
    const { n, anew } = carry(from, to);
    assert.ok(anew && n === to.length);
    assert.equal(n, from.length, 'as many points as before (the same area)');
    assert.deepEqual(Object.keys(colours(to)), ['1', '2']);
    // Each colour's seed: its old place, relative (x by 844 / 390, y by 390 / 844).
    const seeds = [...to.parents.keys()].filter((j) => to.parents[j] < 0);
    assert.deepEqual(seeds.map((j) => [to.positions[2 * j], to.positions[2 * j + 1], to.groups[j]]), [[195 * 844 / 390, y1 * 390 / 844, 1], [195 * 844 / 390, y2 * 390 / 844, 2]]);
    validate(to);
    // The colours stay apart: every edge joins two points of one colour.
    for (let j = 0; j < n; j++) if (to.parents[j] >= 0) assert.equal(to.groups[to.parents[j]], to.groups[j]);
    // Turned back: the same again.
    const back = new Sampler({ width: 390, height: 844, radius: 8, seed: 8, nonCrossing: true });
    assert.deepEqual(carry(to, back), { n, anew: true, cut: [] });
    assert.deepEqual(Object.keys(colours(back)), ['1', '2']);
    validate(back);
    from.free(); to.free(); back.free();
  }
});

test('carry() through a window made narrower in small steps, each too small to count as a turn: once they add up to one from the shape the tree was laid out for (`laid`), it grows anew, every colour a fair share (was: each step cropped, one colour down to 8 points of 1,190)', async () => {
  const { carry } = await import('../../js/core/carry.js');
  // Three colours spread as the hero spreads them (R2 steps from the first), grown a while.
  let s = new Sampler({ width: 1440, height: 900, radius: 8, seed: 3, nonCrossing: true });
  for (let k = 0; k < 3; k++) s.addSeed((200 + k * 0.7549 * 1440) % 1440, (450 + k * 0.5698 * 900) % 900, k);
  s.stepPoints(1800);
  let laid = [1440, 900], grown = 0;
  for (let w = 1420; w >= 400; w -= 20) {
    const to = new Sampler({ width: w, height: 760, radius: 8, seed: w, nonCrossing: true });
    const got = carry(s, to, { laid });
    if (got.anew) { laid = [w, 760]; grown++; }
    s.free();
    s = to;
    // The frames between two steps of the drag grow it on.
    s.stepPoints(40);
  }
  validate(s);
  assert.ok(grown >= 1, 'grown anew at least once');
  const share = Object.values(colours(s)).map((m) => m / s.length);
  assert.equal(share.length, 3, 'every colour');
  assert.ok(share.every((f) => f >= 0.1), `the colours' shares: ${share.map((f) => f.toFixed(3))}`);
  s.free();
});

test('carry() reads each point a bounded number of times whatever window it settles on: a colour in a corner of a large set (was: every point for each of up to 289 windows, 38 s for a 4K canvas at r = 2)', async () => {
  const { carry } = await import('../../js/core/carry.js');
  const s = new Sampler({ width: 1200, height: 800, radius: 3, seed: 2, nonCrossing: true });
  s.addSeed(600, 400, 1);
  s.fill();
  // A colour of the points within 30 px of the top left corner: only the window at that corner keeps it.
  const P = s.positions, groups = new Uint32Array(s.groups);
  for (let i = 0; i < groups.length; i++) if (P[2 * i] < 30 && P[2 * i + 1] < 30) groups[i] = 2;
  let reads = 0;
  const positions = new Proxy(P, { get: (t, k) => { if (typeof k === 'string' && /^\d/.test(k)) reads++; const v = Reflect.get(t, k); return typeof v === 'function' ? v.bind(t) : v; } });
  const to = new Sampler({ width: 1000, height: 700, radius: 3, seed: 3, nonCrossing: true });
  const got = carry({ positions, parents: s.parents, groups, width: 1200, height: 800 }, to);
  assert.equal(got.anew, false);
  assert.ok(to.groups.includes(2), 'the corner\'s colour kept');
  assert.ok(reads <= 6 * s.length, `${reads} reads of ${s.length} points' coordinates`);
  s.free(); to.free();
});

test('polygon, mask and count in an entry without them name the option and the entry that has them (was: a message about wrap, which the caller had not set)', () => {
  for (const [extra, name] of [[{ polygon: [[[1, 1], [50, 1], [50, 50]]] }, 'polygon'], [{ mask: { data: [1], cols: 1, rows: 1 } }, 'mask'], [{ count: 10 }, 'count']]) {
    assert.throws(() => new Sampler({ width: 100, height: 100, radius: 2, ...extra }), { message: `${name} is in poisson-tree/variable, not this entry: import { Sampler } from 'poisson-tree/variable'` });
  }
});

test('forEachEdge walks copies: a callback that frees the sampler and makes another is given the same edges (was: the freed memory, reused, read as the new sampler\'s); bad arguments are Errors', () => {
  const edges = (s, free) => {
    const out = [];
    forEachEdge(s, (...e) => {
      out.push(e.join());
      if (free && out.length === 3) {
        s.free();
        const other = new Sampler({ width: 100, height: 100, radius: 5, seed: 77 });
        other.fill();
      }
    });
    return out;
  };
  const a = new Sampler({ width: 100, height: 100, radius: 5, seed: 1 }), b = new Sampler({ width: 100, height: 100, radius: 5, seed: 1 });
  a.fill(); b.fill();
  const want = edges(a), got = edges(b, true);
  assert.ok(want.length > 100);
  assert.deepEqual(got, want);
  assert.throws(() => forEachEdge(b, () => {}), /Sampler was freed/);
  assert.throws(() => forEachEdge(a), /forEachEdge takes \(sampler, fn\(x0, y0, x1, y1, group, child\), from = 0\) \(got undefined\)/);
  assert.throws(() => forEachEdge({}, () => {}), /forEachEdge takes .* \(got \[object Object\]\)/);
  assert.throws(() => forEachEdge(a, () => {}, -1), /from must be a whole number/);
  a.free();
});
