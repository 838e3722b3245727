// What a shape costs a point (issue 31): poisson-tree/variable fills its bounding rectangle, a
// mask of it with every pixel inside (the mask's test alone), a concave C with two holes
// (tests/native/shape.rs's, scaled), a mask rasterised from the same C at one pixel a unit, and a
// 10,000-gon (a wavy circle), in one process, the runs interleaved. Reports the time a point
// (building the sampler and its shape included), each against the rectangle's; medians of RUNS
// runs. Both schemes. The C's outline is 2.7 times the rectangle's a unit of area, so some of
// its cost is the outline's own: candidates near it fall outside more often.
// `node bench/shape.mjs [S]` (S = 4: the C's 260 × 160 box times S, r = 1).
import { initSync, Sampler } from '../js/variable.js';

initSync();
const S = Number(process.argv[2] ?? 4), RUNS = Number(process.env.RUNS ?? 7);
const median = (a) => [...a].sort((x, y) => x - y)[a.length >> 1];
const W = 260 * S, H = 160 * S;
const at = (pts) => pts.map(([x, y]) => [x * S, y * S]);
const C = [
  at([[0, 0], [260, 0], [260, 50], [90, 50], [90, 110], [260, 110], [260, 160], [0, 160], [0, 0]]),
  at([[20, 20], [20, 50], [60, 50], [60, 20]]),
  at([[20, 100], [20, 130], [60, 130], [60, 100]]),
];
const inC = (x, y) => x < 260 * S && y < 160 * S && !(x >= 90 * S && y >= 50 * S && y < 110 * S) && !(x >= 20 * S && x < 60 * S && ((y >= 20 * S && y < 50 * S) || (y >= 100 * S && y < 130 * S)));
const data = new Uint8Array(W * H);
for (let j = 0; j < H; j++) for (let i = 0; i < W; i++) data[j * W + i] = inC(i + 0.5, j + 0.5) ? 1 : 0;
const n = 10000, wavy = [Array.from({ length: n }, (_, k) => {
  const a = (k / n) * 2 * Math.PI, r = 0.45 * H + 0.02 * H * Math.sin(40 * a);
  return [W / 2 + r * Math.cos(a), H / 2 + r * Math.sin(a)];
})];
// A mask with every pixel inside: what the mask's test alone costs, against no shape.
const full = new Uint8Array(W * H).fill(1);
const cases = { rectangle: {}, 'mask, all inside': { mask: { data: full, cols: W, rows: H } }, polygon: { polygon: C }, mask: { mask: { data, cols: W, rows: H } }, '10,000-gon': { polygon: wavy } };
console.log(`node ${process.version}; ${W} × ${H}, r = 1, medians of ${RUNS}, runs interleaved`);
console.log('| scheme | shape | points | µs a point | ÷ rectangle |');
console.log('| --- | --- | ---: | ---: | ---: |');
for (const scheme of ['classic', 'dense']) {
  const times = Object.fromEntries(Object.keys(cases).map((k) => [k, []]));
  const points = {};
  for (let run = 0; run < RUNS; run++) {
    for (const [name, extra] of Object.entries(cases)) {
      const t0 = performance.now();
      const s = new Sampler({ width: W, height: H, radius: 1, seed: run + 1, scheme, ...extra });
      s.fill();
      times[name].push((1000 * (performance.now() - t0)) / s.length);
      points[name] = s.length;
      s.free();
    }
  }
  const base = median(times.rectangle);
  for (const name of Object.keys(cases)) console.log(`| ${scheme} | ${name} | ${points[name]} | ${median(times[name]).toFixed(3)} | ${(median(times[name]) / base).toFixed(2)}× |`);
}
