// The variable radius from JavaScript ("poisson-tree/variable", its own .wasm): the pair rule
// through the shared validate(), rasters and images, errors, memory. Its own file, so its own
// process: js/sampler.js is one module per process, and this entry's .wasm must be the one loaded.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { initSync, Sampler, StepKind } from '../../js/variable.js';
import { validate } from './validate.mjs';

const wasm = initSync();

test('every export js/radii.js calls exists in poisson-tree/variable\'s .wasm', () => {
  const src = readFileSync(new URL('../../js/radii.js', import.meta.url), 'utf8');
  const names = [...src.matchAll(/wasm\.(pt_\w+)/g)].map((m) => m[1]);
  assert.ok(names.length >= 4);
  assert.deepEqual(names.filter((n) => typeof wasm[n] !== 'function'), []);
});

test('a step of the gap sweep is StepKind.Swept, and stepping one by one ends Done with the same set as fill(), in both schemes', () => {
  const radii = { data: [2, 8], cols: 2, rows: 1 };
  for (const scheme of ['classic', 'dense']) {
    const o = { width: 300, height: 150, radii, seed: 3, scheme };
    const a = new Sampler(o), b = new Sampler(o);
    a.fill();
    const kinds = new Set();
    for (let k; (k = b.step()) !== StepKind.Done;) kinds.add(k);
    assert.ok(kinds.has(StepKind.Swept) && kinds.has(StepKind.Accepted) && kinds.has(StepKind.Retired), `${scheme}: ${[...kinds].join()}`);
    assert.deepEqual(b.positions, a.positions, scheme);
    assert.ok(a.isDone && b.isDone, scheme);
    validate(a);
    a.free(); b.free();
  }
});

test('radii: a radius raster keeps the pair rule (validate), each point takes its pixel\'s radius, and the density follows it', () => {
  const cols = 40, rows = 20, data = new Float32Array(cols * rows);
  for (let j = 0; j < rows; j++) for (let i = 0; i < cols; i++) data[j * cols + i] = 2 + 6 * (i / cols) * (j / rows);
  for (const seed of [1, 2, 3]) {
    const s = new Sampler({ width: 300, height: 150, radii: { data, cols, rows }, seed });
    s.addSeed(20, 20, 4);
    s.fill();
    validate(s);
    assert.equal(s.radius, Math.min(...data));
    assert.equal(s.maxRadius, Math.max(...data));
    const P = s.positions, R = s.radii;
    for (let i = 0; i < s.length; i++) {
      const c = Math.min(cols - 1, Math.floor(P[2 * i] / 300 * cols)), r = Math.min(rows - 1, Math.floor(P[2 * i + 1] / 150 * rows));
      assert.equal(R[i], data[r * cols + c]);
    }
    assert.ok(new Set(s.groups).has(4));
    s.free();
  }
  // Two halves, radius 2 and 4: about 4× the points where the radius is half.
  const halves = new Sampler({ width: 400, height: 200, radii: { data: [2, 4], cols: 2, rows: 1 }, seed: 5 });
  halves.fill();
  const xs = halves.positions.filter((_, k) => k % 2 === 0), left = xs.filter((x) => x < 200).length;
  const ratio = left / (xs.length - left);
  assert.ok(ratio > 3.3 && ratio < 4.7, `left/right ${ratio}`);
  halves.free();
});

test('radii with scheme "dense": the pair rule (validate), candidates on the parent\'s circle, a denser set than classic\'s, seeds in groups', () => {
  const cols = 40, rows = 20, data = new Float32Array(cols * rows);
  for (let j = 0; j < rows; j++) for (let i = 0; i < cols; i++) data[j * cols + i] = 2 + 6 * (i / cols) * (j / rows);
  for (const seed of [1, 2, 3]) {
    const o = { width: 300, height: 150, radii: { data, cols, rows }, tries: 10, seed };
    const dense = new Sampler({ ...o, scheme: 'dense' }), classic = new Sampler(o);
    assert.equal(dense.scheme, 'dense');
    dense.addSeed(20, 20, 4);
    dense.fill();
    classic.fill();
    validate(dense);
    assert.ok(new Set(dense.groups).has(4));
    // Each child at r(parent)(1 + ε) from its parent (classic children lie anywhere in [r, 2r)).
    const P = dense.positions, R = dense.radii, parents = dense.parents;
    for (let i = 0; i < dense.length; i++) {
      const p = parents[i];
      if (p < 0) continue;
      const d = Math.hypot(P[2 * i] - P[2 * p], P[2 * i + 1] - P[2 * p + 1]);
      assert.ok(Math.abs(d / R[p] - 1) < 1e-4, `child ${i} at ${d} from a parent of radius ${R[p]}`);
    }
    assert.ok(dense.length > 1.15 * classic.length, `dense ${dense.length}, classic ${classic.length}`);
    dense.free(); classic.free();
  }
});

test('radii from an image: dark pixels get min, light ones max, through gamma; transparent counts as white', () => {
  const px = new Uint8ClampedArray([0, 0, 0, 255, 255, 255, 255, 255, 128, 128, 128, 255, 0, 0, 0, 0]);
  const image = { width: 4, height: 1, data: px };
  const s = new Sampler({ width: 400, height: 100, radii: { image, min: 2, max: 6, gamma: 2 }, seed: 1 });
  s.fill();
  validate(s);
  const P = s.positions, R = s.radii, grey = 2 + 4 * (128 / 255) ** 2;
  for (let i = 0; i < s.length; i++) {
    const want = [2, 6, grey, 6][Math.floor(P[2 * i] / 100)];
    assert.ok(Math.abs(R[i] - want) < 1e-5, `${R[i]} vs ${want}`);
  }
  s.free();
});

test('radii from an image with gamma: each radius within 4e-6 of (max - min) of min + (max - min) * v^gamma, for gamma 0.1 to 10, dark, light, coloured and translucent pixels (the table js/radii.js reads instead of Math.pow)', () => {
  const n = 48, px = new Uint8ClampedArray(4 * n);
  // Dark levels either side of the table's first, greys, colours, translucency.
  const pick = [[0, 0, 0, 255], [1, 1, 1, 255], [3, 4, 5, 255], [4, 4, 4, 255], [255, 255, 255, 255], [128, 128, 128, 0], [17, 200, 90, 255]];
  let seed = 7;
  const next = () => (seed = (seed * 1103515245 + 12345) % 2147483648) % 256;
  for (let i = 0; i < n; i++) px.set(i < pick.length ? pick[i] : [next(), next(), next(), next()], 4 * i);
  const image = { width: n, height: 1, data: px }, min = 2, max = 6;
  for (const gamma of [0.1, 0.5, 1.4, 2.2, 10]) {
    const s = new Sampler({ width: 100 * n, height: 100, radii: { image, min, max, gamma }, seed: 2 });
    s.fill();
    const P = s.positions, R = s.radii, seen = new Set();
    for (let i = 0; i < s.length; i++) {
      const j = 4 * Math.floor(P[2 * i] / 100), a = px[j + 3] / 255;
      const v = (0.2126 * px[j] + 0.7152 * px[j + 1] + 0.0722 * px[j + 2]) / 255 * a + 1 - a;
      const want = min + (max - min) * Math.pow(v, gamma);
      assert.ok(Math.abs(R[i] - want) <= 4e-6 * (max - min), `gamma ${gamma}, pixel ${j / 4} (v ${v}): ${R[i]} vs ${want}`);
      seen.add(j);
    }
    assert.ok(seen.size === n, `every pixel has points (${seen.size} of ${n})`);
    s.free();
  }
});

test('radii: a getter on radii.data that grows wasm memory loses no value (was: the view being written was detached, later values dropped, the raster refused)', () => {
  let grew = 0;
  const data = [3, 0, 4, 6];
  Object.defineProperty(data, 1, {
    get() {
      // As many bytes as memory holds: it must grow (any wasm allocation a getter causes could).
      const before = wasm.memory.buffer.byteLength, n = before >>> 2;
      wasm.pt_buffer_free(wasm.pt_buffer(n), n);
      grew = wasm.memory.buffer.byteLength - before;
      return 5;
    },
  });
  const s = new Sampler({ width: 400, height: 100, radii: { data, cols: 4, rows: 1 }, seed: 3 });
  assert.ok(grew > 0, 'the getter grew wasm memory');
  s.fill();
  const P = s.positions, R = s.radii;
  for (let i = 0; i < s.length; i++) assert.equal(R[i], [3, 5, 4, 6][Math.floor(P[2 * i] / 100)]);
  s.free();
});

test('radii: bad input throws an Error that says what to give, and the sampler is not made', () => {
  const data = new Float32Array([1, 2]);
  const cases = [
    [{ radius: 1, radii: { data, cols: 2, rows: 1 } }, /radius or radii, not both/],
    [{ radii: data }, /must be \{ data, cols, rows \}/],
    // The length and the bad value shown (was: "(got [object Float32Array])", and no value).
    [{ radii: { data, cols: 3, rows: 1 } }, /radii.data must hold cols \* rows radii, cols and rows >= 1 \(got 2 values for 3 x 1\)$/],
    [{ radii: { data: [1, 'x'], cols: 2, rows: 1 } }, /radii.data\[1\] must be a finite number > 0 \(a radius\) \(got "x"\)$/],
    [{ radii: { data: [1, 2, -1, 4], cols: 2, rows: 2 } }, /radii.data\[2\] must be a finite number > 0 \(a radius\) \(got -1\)$/],
    [{ radii: { data: new Float64Array([1, NaN]), cols: 2, rows: 1 } }, /radii.data\[1\] .*\(got NaN\)$/],
    [{ radii: { data, cols: 2, rows: 1, gamma: 2 } }, /has no option "gamma"/],
    [{ radii: { image: { width: 1, height: 1, data: new Uint8ClampedArray(4) }, min: 3, max: 1 } }, /0 < min <= max/],
    [{ radii: { image: { width: 2, height: 1, data: new Uint8ClampedArray(4) }, min: 1, max: 2 } }, /4 \* width \* height/],
    [{ radii: { image: { width: 1, height: 1, data: new Uint8ClampedArray(4) }, min: 1, max: 2, gamma: 0 } }, /gamma must be/],
    [{ radii: { data, cols: 2, rows: 1 }, nonCrossing: true }, /without nonCrossing/],
    // The largest radius shown (was: "radius undefined").
    [{ radii: { data: [2, 30], cols: 2, rows: 1 }, wrap: true }, /4 x the largest radius\) \(got 100 x 100, radius 30\)/],
    [{ radii: { data, cols: 2, rows: 1 }, scheme: 'dense', nonCrossing: true }, /without nonCrossing/],
    [{ radii: { data, cols: 2, rows: 1 }, scheme: 'round' }, /must be "classic" or "dense"/],
    // The cap's message names the smallest radius and what to raise (was: the fixed radius's words).
    [{ radii: { data: [1e-3], cols: 1, rows: 1 } }, /radii has a smallest radius too small .* raise the smallest radius \(the least of radii.data, or radii.min\)/],
  ];
  for (const [o, message] of cases) assert.throws(() => new Sampler({ width: 100, height: 100, seed: 1, ...o }), message, JSON.stringify(o));
});

test('radii with wrap: the set tiles (validate checks it tiled 3×3 across the seams), and growth crosses the seams', () => {
  const cols = 16, rows = 12, data = new Float32Array(cols * rows);
  // A periodic map, so that the tile's density is seamless too.
  for (let j = 0; j < rows; j++) for (let i = 0; i < cols; i++) data[j * cols + i] = 2 + 2.5 * (1 + Math.sin(2 * Math.PI * i / cols) * Math.cos(2 * Math.PI * j / rows));
  for (const seed of [1, 2]) {
    const s = new Sampler({ width: 250.5, height: 170.3, radii: { data, cols, rows }, wrap: true, seed });
    s.fill();
    assert.ok(s.wrap && s.isDone);
    validate(s);
    const P = s.positions, Q = s.parents;
    let across = 0;
    for (let i = 0; i < s.length; i++) if (Q[i] >= 0 && Math.abs(P[2 * i] - P[2 * Q[i]]) > 125) across++;
    assert.ok(across > 5, `${across} edges across the x seam`);
    s.free();
  }
});

test('radii: a refused raster gives its wasm buffer back (100 refusals of a 1 MB raster leave memory as it was)', async () => {
  const { memory } = wasm;
  const bad = { data: new Float32Array(250000).fill(2), cols: 500, rows: 500 };
  bad.data[7] = 400; // too large for a torus of 1000: found in wasm (pt_check_raster), after the buffer was taken
  const tooSmall = { data: new Float32Array(250000).fill(1e-3), cols: 500, rows: 500 }; // the cell cap
  for (const radii of [bad, tooSmall]) assert.throws(() => new Sampler({ width: 1000, height: 1000, radii, wrap: true, seed: 1 }), /4 x the largest radius|radius too small/);
  const before = memory.buffer.byteLength;
  for (let i = 0; i < 100; i++) for (const radii of [bad, tooSmall]) assert.throws(() => new Sampler({ width: 1000, height: 1000, radii, wrap: true, seed: 1 }));
  assert.equal(memory.buffer.byteLength, before);
});

test('radii: nearest and nearestMap find the nearest point, never a trap (was: a cell marked "inside a disc" read as a point index)', () => {
  const s = new Sampler({ width: 200, height: 120, radii: { data: [1.5, 3, 6, 9], cols: 2, rows: 2 }, seed: 4 });
  s.fill();
  const P = s.positions, n = s.length, cols = 50, rows = 30, out = new Uint32Array(cols * rows);
  s.nearestMap(cols, rows, out);
  for (let j = 0; j < rows; j += 3) for (let i = 0; i < cols; i += 3) {
    const x = (i + 0.5) * (200 / cols), y = (j + 0.5) * (120 / rows);
    let best = Infinity;
    for (let k = 0; k < n; k++) best = Math.min(best, Math.hypot(P[2 * k] - x, P[2 * k + 1] - y));
    const got = out[j * cols + i], d = Math.hypot(P[2 * got] - x, P[2 * got + 1] - y);
    assert.ok(Math.abs(d - best) < 1e-9, `pixel ${i},${j}`);
    assert.equal(s.nearest(x, y), got);
  }
  s.free();
});

// Every probe of a grid of spacing r/4 over the domain within r of a point (by nearest()): a
// sampled check of maximality from JS (tests/native/maximal.rs proves it natively).
const uncovered = (s) => {
  const P = s.positions, r = s.radius, step = r / 4;
  let miss = 0;
  for (let y = step / 2; y < s.height; y += step) for (let x = step / 2; x < s.width; x += step) {
    const i = s.nearest(x, y);
    if (Math.hypot(P[2 * i] - x, P[2 * i + 1] - y) > r) miss++;
  }
  return miss;
};

test('maximal: true (this entry only) leaves no gap where a point would fit, both schemes; the pass runs in the step', () => {
  for (const scheme of ['classic', 'dense']) {
    const s = new Sampler({ width: 240, height: 130, radius: 3, tries: 2, scheme, maximal: true, seed: 4 });
    s.fill();
    assert.ok(s.maximal && s.isDone, scheme);
    validate(s);
    assert.equal(uncovered(s), 0, scheme);
    // Without the pass, k = 2 leaves holes that the same check finds (so it is a real one).
    const plain = new Sampler({ width: 240, height: 130, radius: 3, tries: 2, scheme, seed: 4 });
    plain.fill();
    assert.ok(!plain.maximal && uncovered(plain) > 20, `${scheme}: ${uncovered(plain)} probes uncovered`);
    assert.ok(s.length > plain.length);
    s.free(); plain.free();
  }
  // The pass is part of the step: stepping one by one gives fill()'s set, its seeds (no
  // parent) in group 0.
  const a = new Sampler({ width: 300, height: 200, radius: 2, maximal: true, seed: 2 }), b = new Sampler({ width: 300, height: 200, radius: 2, maximal: true, seed: 2 });
  a.fill();
  while (b.step() !== StepKind.Done);
  assert.deepEqual(b.positions, a.positions);
  const roots = [...a.parents].filter((p) => p < 0).length;
  assert.ok(roots > 10 && [...a.groups].every((g) => g === 0), `${roots} roots`);
  a.free(); b.free();
});

test('maximal with wrap: no gap on the torus, across the seams too (was: refused), both schemes', () => {
  for (const scheme of ['classic', 'dense']) {
    const o = { width: 123.4, height: 77.7, radius: 2.9, scheme, wrap: true, seed: 5 };
    const s = new Sampler({ ...o, maximal: true }), plain = new Sampler(o);
    s.fill(); plain.fill();
    assert.ok(s.maximal && s.wrap && s.isDone);
    validate(s);
    // Every probe within r of a sample the shortest way round (nearest() measures it so).
    const torus = (t) => {
      const P = t.positions, r = t.radius, step = r / 4;
      let miss = 0;
      for (let y = step / 2; y < t.height; y += step) for (let x = step / 2; x < t.width; x += step) {
        const i = t.nearest(x, y);
        let dx = Math.abs(P[2 * i] - x), dy = Math.abs(P[2 * i + 1] - y);
        dx = Math.min(dx, t.width - dx); dy = Math.min(dy, t.height - dy);
        if (Math.hypot(dx, dy) > r) miss++;
      }
      return miss;
    };
    assert.equal(torus(s), 0, scheme);
    assert.ok(torus(plain) > 0, `${scheme}: the probe finds plain Bridson's gaps (${torus(plain)})`);
    s.free(); plain.free();
  }
});

// Probes where a point could still go under the pair rule, |x - q| >= max(r(x), r(q)) for every
// point q (the shortest way round on a torus): the independent check of maximal with radii.
const pairGaps = (s, radiusAt, step) => {
  const P = s.positions, R = s.radii, n = s.length, w = s.width, h = s.height;
  const cell = s.maxRadius, cols = Math.max(1, Math.floor(w / cell)), rows = Math.max(1, Math.floor(h / cell));
  const buckets = Array.from({ length: cols * rows }, () => []);
  const at = (x, y) => [Math.min(cols - 1, Math.floor((x / w) * cols)), Math.min(rows - 1, Math.floor((y / h) * rows))];
  for (let i = 0; i < n; i++) { const [a, b] = at(P[2 * i], P[2 * i + 1]); buckets[b * cols + a].push(i); }
  const d = (v, side) => (s.wrap ? Math.min(Math.abs(v), side - Math.abs(v)) : Math.abs(v));
  let free = 0;
  for (let y = step / 2; y < h; y += step) for (let x = step / 2; x < w; x += step) {
    const r = radiusAt(x, y), [a, b] = at(x, y);
    let held = false;
    for (let db = -1; db <= 1 && !held; db++) for (let da = -1; da <= 1 && !held; da++) {
      let aa = a + da, bb = b + db;
      if (s.wrap) { aa = (aa + cols) % cols; bb = (bb + rows) % rows; } else if (aa < 0 || bb < 0 || aa >= cols || bb >= rows) continue;
      for (const q of buckets[bb * cols + aa]) if (Math.hypot(d(P[2 * q] - x, w), d(P[2 * q + 1] - y, h)) < Math.max(r, R[q])) { held = true; break; }
    }
    if (!held) free++;
  }
  return free;
};

test('maximal with radii (was: refused): no spot where a point could go under the pair rule, both schemes, on a torus too; the sweep alone leaves some', () => {
  const [cols, rows, w, h] = [6, 4, 180, 120];
  const data = Float32Array.from({ length: cols * rows }, (_, k) => (k % 3 === 0 ? 8 : 2 + (k % 4) * 0.6));
  const radiusAt = (x, y) => data[Math.min(rows - 1, Math.floor((y * rows) / h)) * cols + Math.min(cols - 1, Math.floor((x * cols) / w))];
  for (const scheme of ['classic', 'dense']) for (const wrap of [false, true]) {
    const o = { width: w, height: h, radii: { data, cols, rows }, scheme, wrap, seed: 3 };
    const s = new Sampler({ ...o, maximal: true }), plain = new Sampler(o);
    s.fill(); plain.fill();
    assert.ok(s.maximal && s.isDone && !plain.maximal, `${scheme}, wrap ${wrap}`);
    validate(s);
    assert.equal(pairGaps(s, radiusAt, 0.5), 0, `${scheme}, wrap ${wrap}`);
    if (!wrap && scheme === 'classic') assert.ok(pairGaps(plain, radiusAt, 0.5) > 0, 'the probe finds the sweep\'s gaps');
    assert.ok(s.length >= plain.length);
    s.free(); plain.free();
  }
});

test('maximal: refused when not a boolean, with an Error saying so', () => {
  assert.throws(() => new Sampler({ width: 100, height: 100, radius: 2, maximal: 1 }), /maximal must be/);
});

test('nearest of a NaN or infinite coordinate is -1 for one radius and for radii alike (was: an arbitrary index, or 0, for one radius)', () => {
  const fixed = new Sampler({ width: 200, height: 100, radius: 4, seed: 3 });
  const varied = new Sampler({ width: 200, height: 100, seed: 3, radii: { data: new Float32Array([4, 8]), cols: 2, rows: 1 } });
  for (const s of [fixed, varied]) {
    s.fill();
    assert.ok(s.length > 100);
    for (const [x, y] of [[NaN, 5], [5, NaN], [Infinity, 5], [5, -Infinity]]) assert.equal(s.nearest(x, y), -1, `nearest(${x}, ${y})`);
    // Off the domain: the plain distance from where the probe is.
    const p = s.positions;
    const brute = (x, y) => { let best = 0, d = Infinity; for (let i = 0; i < s.length; i++) { const e = Math.hypot(p[2 * i] - x, p[2 * i + 1] - y); if (e < d) [best, d] = [i, e]; } return best; };
    for (const [x, y] of [[-50, 50], [250, -20], [100, 1e6]]) assert.equal(s.nearest(x, y), brute(x, y), `nearest(${x}, ${y})`);
    s.free();
  }
});

test('radii: reset() then fill() makes a set within 3 % of the first fill\'s size, both schemes (was: only "the digest differs")', () => {
  for (const scheme of ['classic', 'dense']) {
    const s = new Sampler({ width: 200, height: 150, radii: { data: [2, 5, 3, 8], cols: 2, rows: 2 }, scheme, seed: 12 });
    const first = s.fill();
    s.reset();
    const again = s.fill();
    assert.ok(Math.abs(again / first - 1) < 0.03, `${scheme}: ${first} points, then ${again} after reset()`);
    validate(s);
    s.free();
  }
});

test('radii: a seed at the last float below height or width, on a raster whose rows and columns do not divide the domain, takes the last row\'s or column\'s radius (was: a lookup past the raster, a trap)', () => {
  const below = (v) => new Float64Array(new BigInt64Array([new BigInt64Array(new Float64Array([v]).buffer)[0] - 1n]).buffer)[0];
  const cols = 3, rows = 5, data = Float32Array.from({ length: cols * rows }, (_, i) => 1 + i / 4);
  for (const [w, h] of [[100, 100], [70, 110], [1e3 / 3, 2e3 / 7]]) {
    const x = below(w), y = below(h);
    assert.ok(x < w && y < h && below(x) < x);
    for (const [px, py, want] of [[1, y, data[(rows - 1) * cols]], [x, 1, data[cols - 1]], [x, y, data[rows * cols - 1]]]) {
      const s = new Sampler({ width: w, height: h, radii: { data, cols, rows }, seed: 1 });
      const got = s.addSeed(px, py);
      assert.ok(got.placed, `${w}×${h}: the seed at (${px}, ${py}) was placed`);
      assert.equal(s.radii[got.index], want, `${w}×${h}: (${px}, ${py})`);
      assert.ok(s.fill() > 100);
      s.free();
    }
  }
});

test('radii past what a 32-bit float holds are refused by name and value, with the range (was: "must hold ... finite numbers > 0", and for an image a message about a cols x rows raster never passed)', () => {
  for (const v of [1e-300, 3.5e38]) {
    assert.throws(() => new Sampler({ width: 100, height: 100, radii: { data: [2, v], cols: 2, rows: 1 } }), { message: `radii.data[1] is ${v}, outside what a radius raster holds (a 32-bit float, from 1.401298464324817e-45 to 3.4028234663852886e+38): give a radius in that range` });
  }
  const image = { data: new Uint8ClampedArray(4 * 4).fill(255), width: 2, height: 2 };
  assert.throws(() => new Sampler({ width: 100, height: 100, radii: { image, min: 1e-50, max: 3 } }), /^Error: radii\.min is 1e-50, outside what a radius raster holds/);
  // The range's own ends are radii like any other.
  const s = new Sampler({ width: 100, height: 100, radii: { data: [2, 3.4e38], cols: 2, rows: 1 }, seed: 1 });
  s.free();
});
