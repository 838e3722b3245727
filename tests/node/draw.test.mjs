// The drawing module with a fake 2D context: it draws exactly the new edges, batched by colour.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { axes, drawEdges, drawGrid, drawPoints, inset, legend, paint, colourOf, polygon, ticks, title } from '../../js/core/draw.js';

function fakeContext() {
  const calls = [];
  const ctx = new Proxy({ calls }, {
    get: (t, k) => (k in t ? t[k] : (...a) => calls.push([k, ...a])),
    // A function assigned is a method the test provides (measureText); anything else is state.
    set: (t, k, v) => { if (typeof v === 'function') t[k] = v; else calls.push([`=${String(k)}`, v]); return true; },
  });
  return ctx;
}

// Points 0 and 3 are seeds (groups 0 and 1); 1, 2 grow from 0; 4 from 3.
const positions = new Float64Array([0, 0, 10, 0, 0, 10, 50, 50, 60, 50]);
const parents = new Int32Array([-1, 0, 0, -1, 3]);
const groups = new Uint32Array([0, 0, 0, 1, 1]);
const palette = ['#f00', '#0f0'];

test('draws one segment per new non-seed point, one stroke per colour, a dot per seed', () => {
  const ctx = fakeContext();
  drawEdges(ctx, positions, parents, groups, 0, 5, palette, 2);
  const lines = ctx.calls.filter(([k]) => k === 'lineTo');
  assert.deepEqual(lines.map((c) => c.slice(1)), [[10, 0], [0, 10], [60, 50]]);
  const strokes = ctx.calls.filter(([k]) => k === '=strokeStyle').map(([, v]) => v);
  assert.deepEqual(strokes, ['#f00', '#0f0']);
  assert.equal(ctx.calls.filter(([k]) => k === 'stroke').length, 2);
  assert.equal(ctx.calls.filter(([k]) => k === 'arc').length, 2);
});

test('a point a resize cut from its parent (`cut`) has no edge and no seed\'s dot; the seeds keep theirs (was: a row of dots along the window\'s side)', () => {
  const ctx = fakeContext();
  drawEdges(ctx, positions, parents, groups, 0, 5, palette, 2, new Set([3]));
  assert.deepEqual(ctx.calls.filter(([k]) => k === 'arc').map((c) => c.slice(1, 3)), [[0, 0]]);
  assert.equal(ctx.calls.filter(([k]) => k === 'lineTo').length, 3, 'the edges all drawn');
});

test('draws only the new slice, and nothing for an empty one', () => {
  const ctx = fakeContext();
  drawEdges(ctx, positions, parents, groups, 4, 5, palette, 1);
  assert.deepEqual(ctx.calls.filter(([k]) => k === 'moveTo').map((c) => c.slice(1)), [[50, 50]]);
  const empty = fakeContext();
  drawEdges(empty, positions, parents, groups, 5, 5, palette, 1);
  assert.equal(empty.calls.length, 0);
});

test('colours cycle, points and paint use the context only', () => {
  assert.equal(colourOf(palette, 3), '#0f0');
  const ctx = fakeContext();
  drawPoints(ctx, positions, 0, 5, '#fff', 1);
  assert.equal(ctx.calls.filter(([k]) => k === 'arc').length, 5);
  const bg = fakeContext();
  paint(bg, 100, 50, '#123', 0.5);
  assert.deepEqual(bg.calls.find(([k]) => k === 'fillRect').slice(1), [0, 0, 100, 50]);
  assert.ok(bg.calls.some(([k, v]) => k === '=globalAlpha' && v === 0.5));
});

test('drawGrid draws one line per cell boundary', () => {
  const ctx = fakeContext();
  drawGrid(ctx, 10, 30, 20, '#333');
  assert.equal(ctx.calls.filter(([k]) => k === 'moveTo').length, 4 + 3);
  assert.equal(ctx.calls.filter(([k]) => k === 'stroke').length, 1);
});

test('plantCross places five seeds 1.2r apart from the centre, in one group, skipping conflicts', async () => {
  const { plantCross } = await import('../../js/core/seeds.js');
  const seeds = [];
  const fake = { radius: 10, addSeed: (x, y, g) => { const ok = seeds.length !== 2; seeds.push([x, y, g]); return { placed: ok }; } };
  assert.equal(plantCross(fake, 100, 50, 3), 4);
  assert.deepEqual(seeds, [[100, 50, 3], [112, 50, 3], [88, 50, 3], [100, 62, 3], [100, 38, 3]]);
});

test('drawing costs the same whatever the palette length (was: one pass over the points per colour)', () => {
  // 3000 points in 3 groups, one chain each; a palette of 3 colours, then of 10,000.
  const n = 3000, positions = new Float64Array(2 * n), parents = new Int32Array(n), groups = new Uint32Array(n);
  for (let i = 0; i < n; i++) {
    positions[2 * i] = i;
    positions[2 * i + 1] = i % 7;
    groups[i] = i % 3;
    parents[i] = i < 3 ? -1 : i - 3;
  }
  // The work: context calls, and reads of the group array (the old code read it once per point
  // per colour: 30 M reads for this palette of 10,000).
  const cost = (palette) => {
    const ctx = fakeContext();
    let reads = 0;
    const counted = new Proxy(groups, { get: (t, k) => (typeof k === 'string' && /^\d+$/.test(k) && reads++, t[k]) });
    drawEdges(ctx, positions, parents, counted, 0, n, palette, 1);
    return { calls: ctx.calls.length, reads };
  };
  const small = cost(['#f00', '#0f0', '#00f']);
  const huge = cost(Array.from({ length: 10000 }, (_, k) => `#${(k % 4096).toString(16).padStart(3, '0')}`));
  assert.deepEqual(huge, small);
  assert.ok(small.reads <= 2 * n, `${small.reads} reads of groups for ${n} points`);
  // One moveTo and lineTo per edge, and a handful of calls per colour and per seed.
  assert.ok(small.calls < 2 * n + 40, `${small.calls} calls`);
});

test('ticks: 0 to the first nice value at or past max, in steps of 1, 2 or 5 × 10^k', () => {
  assert.deepEqual(ticks(32, 6), [0, 5, 10, 15, 20, 25, 30, 35]);
  assert.deepEqual(ticks(1, 2), [0, 0.5, 1]);
  assert.deepEqual(ticks(0.23, 2), [0, 0.1, 0.2, 0.3]);
  for (const max of [0.07, 3, 200, 4567, 1e6]) {
    const t = ticks(max), step = t[1] - t[0];
    assert.ok(t.at(-1) >= max && t.at(-2) < max, `${max}: ${t}`);
    assert.ok([1, 2, 5, 10].some((m) => Math.abs(step / 10 ** Math.floor(Math.log10(step)) - m) < 1e-9), `${max}: step ${step}`);
  }
});

test('legend: wraps its entries within the width, one mark and one label each', () => {
  const ctx = fakeContext();
  ctx.measureText = (s) => ({ width: 7 * s.length });
  const entries = [['#f00', 'active'], ['#0f0', 'ring r to 2r', 'ring'], ['#00f', 'accepted'], ['#ff0', 'rejected', 'line'], ['#0ff', 'cells checked', 'box']];
  const wide = legend(ctx, entries, 0, 0, 1000, 12), narrow = legend(ctx, entries, 0, 0, 150, 12);
  assert.ok(narrow > 2 * wide, `a narrow legend takes more rows: ${narrow} vs ${wide}`);
  const texts = ctx.calls.filter(([k]) => k === 'fillText').map(([, t]) => t);
  assert.deepEqual(texts, [...entries, ...entries].map((e) => e[1]));
});

test('legend: an entry wider than the legend breaks at spaces into lines that fit, its mark on the first (was: it ran off a phone-width figure)', () => {
  const ctx = fakeContext();
  ctx.measureText = (s) => ({ width: 7 * s.length });
  const text = 'Poisson disc: a hole, then a peak just below 1/r';
  legend(ctx, [['#fff', 'random', 'line'], ['#0ff', text, 'line']], 0, 0, 150, 12);
  const lines = ctx.calls.filter(([k]) => k === 'fillText').map(([, t]) => t);
  assert.equal(lines[0], 'random');
  assert.ok(lines.length > 2, `broken into lines: ${JSON.stringify(lines)}`);
  assert.equal(lines.slice(1).join(' '), text, 'every word kept, in order');
  for (const t of lines) assert.ok(7 * t.length <= 150 - 30, `"${t}" fits`);
  // Two marks (two strokes of a line mark), not one a line of text.
  assert.equal(ctx.calls.filter(([k]) => k === 'stroke').length, 2);
});

test('axes: a tick and a label per value, at the mapped positions, and both titles; the y title just left of the widest tick label (was: cut by the canvas edge)', () => {
  const ctx = fakeContext();
  const moved = [];
  ctx.save = ctx.restore = ctx.rotate = () => {};
  ctx.translate = (x, y) => moved.push([x, y]);
  ctx.measureText = (s) => ({ width: 6 * s.length });
  const X = (v) => 10 + v * 100, Y = (v) => 200 - v * 100;
  axes(ctx, { x: 10, y: 100, w: 200, h: 100, xTicks: [0, 1, 2], yTicks: [0, 0.5, 1], X, Y, xTitle: 'darts', yTitle: 'share', yFmt: (v) => `${100 * v}%` });
  const texts = ctx.calls.filter(([k]) => k === 'fillText');
  assert.deepEqual(texts.map(([, t]) => t), ['0', '1', '2', '0%', '50%', '100%', 'darts', 'share']);
  assert.deepEqual(texts.slice(0, 3).map(([, , x]) => x), [10, 110, 210]);
  assert.deepEqual(texts.slice(3, 6).map(([, , , y]) => y), [205, 155, 105]);
  // At x = 10 there is no room left of the labels: the title keeps 12 px from the edge. At
  // x = 60, just left of "100%", the widest label (24 wide here), right-aligned 6 left of the axis, 14 px left of it.
  axes(ctx, { x: 60, y: 100, w: 200, h: 100, xTicks: [0], yTicks: [0, 0.5, 1], X, Y, xTitle: 'darts', yTitle: 'share', yFmt: (v) => `${100 * v}%` });
  assert.deepEqual(moved, [[12, 150], [60 - 14 - 24, 150]]);
});

test('drawGrid with a cell under a pixel draws nothing and returns (was: a cell of 0 looped forever and crashed the tab)', () => {
  for (const cell of [0, 0.5, -3, NaN]) {
    const ctx = fakeContext();
    drawGrid(ctx, cell, 100, 100, '#333');
    assert.equal(ctx.calls.filter(([k]) => k === 'lineTo').length, 0, `cell ${cell}`);
  }
});

test('polygon adds one closed ring of the flat vertices; title backs its text no wider than the panel', () => {
  const ctx = fakeContext();
  polygon(ctx, [0, 0, 10, 0, 10, 5]);
  assert.deepEqual(ctx.calls.map(([k, ...a]) => [k, ...a]), [['moveTo', 0, 0], ['lineTo', 10, 0], ['lineTo', 10, 5], ['closePath']]);
  const t = fakeContext();
  t.measureText = (s) => ({ width: 7 * s.length });
  title(t, 'a long panel title', 40, 60);
  const rect = t.calls.find(([k]) => k === 'fillRect');
  assert.deepEqual(rect.slice(1), [40, 0, 60, 24]);
  assert.deepEqual(t.calls.find(([k]) => k === 'fillText').slice(1), ['a long panel title', 46, 17]);
});

test('inset moves every side of a convex polygon in by d, in either orientation, and caps sharp corners', () => {
  // Distance from (x, y) to the line through (ax, ay)–(bx, by).
  const dist = (x, y, ax, ay, bx, by) => Math.abs((bx - ax) * (ay - y) - (ax - x) * (by - ay)) / Math.hypot(bx - ax, by - ay);
  const cases = [[0, 0, 10, 0, 10, 10, 0, 10], [0, 0, 0, 10, 10, 10, 10, 0], [0, 0, 30, 2, 12, 20], [5, 0, 9, 3, 8, 9, 2, 9, 0, 4]];
  for (const c of cases) {
    const d = 0.6, o = inset(c, d), n = c.length / 2;
    assert.equal(o.length, c.length);
    for (let i = 0; i < n; i++) {
      const j = (i + 1) % n;
      // Both new ends of side i lie at distance d from the old side, and inside it.
      for (const v of [i, j]) assert.ok(Math.abs(dist(o[2 * v], o[2 * v + 1], c[2 * i], c[2 * i + 1], c[2 * j], c[2 * j + 1]) - d) < 1e-9, `case ${c}: side ${i}`);
    }
    const area = (p) => { let a = 0; for (let i = 0; i < p.length / 2; i++) { const j = (i + 1) % (p.length / 2); a += p[2 * i] * p[2 * j + 1] - p[2 * j] * p[2 * i + 1]; } return a / 2; };
    assert.ok(Math.abs(area(o)) < Math.abs(area(c)) && Math.sign(area(o)) === Math.sign(area(c)));
  }
  inset([0, 0, 10, 0, 10, 10, 0, 10], 1).forEach((v, k) => assert.ok(Math.abs(v - [1, 1, 9, 1, 9, 9, 1, 9][k]) < 1e-12));
  // A needle corner (about 1°) moves at most 4d, not the 115d its bisector would ask for.
  const tip = [0, 0, 100, -1, 100, 1], needle = inset(tip, 0.5);
  for (let v = 0; v < 3; v++) assert.ok(Math.hypot(needle[2 * v] - tip[2 * v], needle[2 * v + 1] - tip[2 * v + 1]) <= 2 + 1e-9, `vertex ${v}`);
  assert.ok(needle[0] > 1.9, 'the tip moves in by the cap, 4d');
});
