// Domains of any shape from JavaScript ("poisson-tree/variable": `polygon`, `mask`), checked
// against an even-odd test written here (winding numbers, not the core's crossing rule), the
// shared validate(), a probe for maximality, and the errors. Its own file, so its own process:
// this entry's .wasm must be the one loaded.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { initSync, Sampler } from '../../js/variable.js';
import { validate } from './validate.mjs';

const wasm = initSync();

/** A C open to the right with two square holes in its back, in 300 × 200 (as tests/native/shape.rs). */
const C = [
  [[20, 20], [280, 20], [280, 70], [110, 70], [110, 130], [280, 130], [280, 180], [20, 180], [20, 20]],
  [[40, 40], [40, 70], [80, 70], [80, 40]],
  [[40, 120], [40, 150], [80, 150], [80, 120]],
];
const winding = (ring, [x, y]) => {
  let w = 0;
  for (let i = 0; i < ring.length; i++) {
    const [ax, ay] = ring[i], [bx, by] = ring[(i + 1) % ring.length];
    const side = (bx - ax) * (y - ay) - (by - ay) * (x - ax);
    if (ay <= y && by > y && side > 0) w++;
    else if (ay > y && by <= y && side < 0) w--;
  }
  return w;
};
const inside = (p) => winding(C[0], p) !== 0 && winding(C[1], p) === 0 && winding(C[2], p) === 0;

test('every export js/shape.js calls exists in poisson-tree/variable\'s .wasm', () => {
  const src = readFileSync(new URL('../../js/shape.js', import.meta.url), 'utf8');
  const names = [...src.matchAll(/wasm\.(pt_\w+)/g)].map((m) => m[1]);
  assert.ok(names.length >= 4);
  assert.deepEqual(names.filter((n) => typeof wasm[n] !== 'function'), []);
});

test('a concave polygon with two holes: every point inside, r apart, and maximal leaves no probe inside farther than r, in both schemes', () => {
  for (const scheme of ['classic', 'dense']) {
    const s = new Sampler({ width: 300, height: 200, radius: 4, seed: 5, scheme, polygon: C, maximal: true });
    s.fill();
    validate(s);
    const P = s.positions;
    for (let i = 0; i < P.length; i += 2) assert.ok(inside([P[i], P[i + 1]]), `${scheme}: (${P[i]}, ${P[i + 1]}) is outside`);
    // The probe: a grid of spots r/5 apart, each inside within r of a sample (by brute force).
    for (let y = 0.3; y < 200; y += 0.8) {
      for (let x = 0.3; x < 300; x += 0.8) {
        if (!inside([x, y])) continue;
        let near = false;
        for (let i = 0; i < P.length && !near; i += 2) near = Math.hypot(P[i] - x, P[i + 1] - y) <= 4 * (1 + 1e-9);
        assert.ok(near, `${scheme}: the probe (${x}, ${y}) is farther than r from every sample`);
      }
    }
    s.free();
  }
});

test('a mask rasterised from the polygon gives no point on an empty pixel, and a GeoJSON MultiPolygon seeds every piece', () => {
  const cols = 150, rows = 100, data = new Uint8Array(cols * rows);
  for (let j = 0; j < rows; j++) for (let i = 0; i < cols; i++) data[j * cols + i] = inside([2 * i + 1, 2 * j + 1]) ? 255 : 0;
  const m = new Sampler({ width: 300, height: 200, radius: 3, seed: 2, mask: { data, cols, rows, threshold: 128 } });
  m.fill();
  validate(m);
  const P = m.positions;
  assert.ok(m.length > 1000);
  for (let i = 0; i < P.length; i += 2) assert.equal(data[Math.floor(P[i + 1] / 2) * cols + Math.floor(P[i] / 2)], 255);
  const square = (x, y) => [[[x, y], [x + 20, y], [x + 20, y + 20], [x, y + 20], [x, y]]];
  const islands = { type: 'MultiPolygon', coordinates: [square(10, 10), square(200, 150), square(120, 60)] };
  const s = new Sampler({ width: 300, height: 200, radius: 2, seed: 1, polygon: islands });
  s.fill();
  validate(s);
  const Q = s.positions;
  for (const [[[x, y]]] of islands.coordinates) {
    let n = 0;
    for (let i = 0; i < Q.length; i += 2) n += Q[i] >= x && Q[i] < x + 20 && Q[i + 1] >= y && Q[i + 1] < y + 20;
    assert.ok(n > 20, `the island at (${x}, ${y}) has ${n} points`);
  }
  assert.deepEqual(s.addSeed(150, 20), { placed: false, reason: 'outsideShape' });
  assert.deepEqual(s.addSeed(350, 20), { placed: false, reason: 'outOfBounds' });
});

test('bad shapes are Errors that name the polygon or mask and what was wrong, and the module stays usable', () => {
  const o = { width: 100, height: 100, radius: 2 };
  const bad = [
    [{ polygon: [[[1, 1], [2, 2], [1, 1]]] }, /polygon: every ring needs at least 3 distinct vertices.*\(ring 0\)/],
    // The vertex's value shown (was: only where it was).
    [{ polygon: [[[1, 1], [NaN, 2], [3, 1]]] }, /polygon: every vertex must be a finite \[x, y\].*\(ring 0, vertex 1: \[NaN, 2\]\)/],
    [{ polygon: [[[1, 1], ['2', 2], [3, 1]]] }, /\(ring 0, vertex 1: \["2", 2\]\)/],
    [{ polygon: [[[1, 1], [2, 2], [3, 3]]] }, /polygon: a ring encloses no area.*\(ring 0\)/],
    [{ polygon: [[[10, 10], [20, 10], [20, 20]], [[50, 50], [60, 50], [60, 60]]] }, /polygon: a hole .* must lie inside .*\(ring 1\)/],
    [{ polygon: [[[-5, 1], [20, 10], [20, 20]]] }, /move the shape into the domain.*\(ring 0, vertex 0: \[-5, 1\]\)/],
    [{ polygon: 'C' }, /polygon must be rings/],
    [{ mask: { data: [1, 0, 1], cols: 2, rows: 2 } }, /mask: data must hold cols x rows values.*\(got 3 values for 2 x 2\)/],
    [{ mask: { data: [0, 0, 0, 0], cols: 2, rows: 2 } }, /mask: no value reaches the threshold/],
    [{ mask: { data: [1], cols: 1, rows: 1, threshold: 0 } }, /mask.threshold must be a whole number from 1 to 255/],
    [{ polygon: C, mask: { data: [1], cols: 1, rows: 1 } }, /take polygon or mask, not both/],
    [{ polygon: [[[10, 10], [20, 10], [20, 20]]], wrap: true }, /does not combine with wrap/],
    [{ polgon: C }, /did you mean "polygon"/],
  ];
  for (const [extra, message] of bad) assert.throws(() => new Sampler({ ...o, ...extra }), message, JSON.stringify(extra));
  const s = new Sampler({ ...o, seed: 1, polygon: [[[10, 10], [90, 10], [50, 90]]] });
  assert.ok(s.fill() > 100);
  validate(s);
});

test('a freed shaped sampler\'s memory is reused: a thousand of them do not grow wasm memory', () => {
  const make = (i) => {
    const s = new Sampler({ width: 300, height: 200, radius: 8, seed: i, polygon: C });
    s.stepPoints(10);
    s.free();
  };
  make(1000); // the first may grow memory to its size
  const before = wasm.memory.buffer.byteLength;
  for (let i = 0; i < 1000; i++) make(i);
  assert.equal(wasm.memory.buffer.byteLength, before);
});

test('count: exactly that many points, in the domain or a shape, every two at least the radius apart; with a radius given, exact or an Error that it does not fit', () => {
  for (const extra of [{}, { polygon: C }, { mask: { data: [1, 1, 0, 1], cols: 2, rows: 2 } }, { wrap: true }, { radius: 4 }]) {
    for (const count of [1, 37, 800]) {
      const s = new Sampler({ width: 300, height: 200, seed: 4, count, ...extra });
      assert.equal(s.length, count, JSON.stringify(extra).slice(0, 30));
      validate(s);
      if (extra.radius) assert.equal(s.radius, 4);
      if (extra.polygon) {
        const P = s.positions;
        for (let i = 0; i < P.length; i += 2) assert.ok(inside([P[i], P[i + 1]]));
      }
      // Done at the count: a fill() after it adds nothing (was: 13 more after count 50).
      assert.ok(s.isDone && s.fill() === 0 && s.length === count, JSON.stringify(extra).slice(0, 30));
      s.free();
    }
  }
  assert.throws(() => new Sampler({ width: 300, height: 200, radius: 4, count: 5000 }), /count must be a whole number from 1 to what fits: with a radius, what a dense, maximal fill at it holds.*\(got 5000\)/);
  assert.throws(() => new Sampler({ width: 300, height: 200, count: 2.5 }), /count must be a whole number from 1/);
  // A point of the raster form and the image form at once.
  assert.throws(() => new Sampler({ width: 100, height: 100, radii: { data: [2], cols: 1, rows: 1, image: {} } }), /radii takes \{ data, cols, rows \} or \{ image, min, max, gamma \}, not both/);
  // One ring alone, a level of brackets short (was: "every vertex must be a finite [x, y] ... (ring 0, vertex 0)").
  assert.throws(() => new Sampler({ width: 300, height: 200, radius: 4, polygon: [[0, 0], [100, 0], [100, 100]] }), /polygon is one ring \[\[x, y\], \.\.\.\] \(its first element \[0, 0\]\) where rings are asked for: put it in a list/);
  assert.throws(() => new Sampler({ width: 300, height: 200, count: 5, maximal: true }), /count takes neither maximal nor nonCrossing/);
  assert.throws(() => new Sampler({ width: 300, height: 200, count: 5, radii: { data: [1], cols: 1, rows: 1 } }), /take count or radii, not both/);
  assert.throws(() => new Sampler({ width: 1e6, height: 1e6, count: 4e9 }), /count must be a whole number from 1 to what fits.*\(got 4000000000\)/);
});
