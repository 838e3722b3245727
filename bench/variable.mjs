// `make bench` (variable radius): poisson-tree/variable's `radii` against poisson-disk-sampling's
// variable-density mode (its `distanceFunction`) on the same radius map, in one node process,
// runs interleaved, medians. The map: r = 2 + 6·t(x, y), t a smooth pattern in [0, 1] held as a
// 256 × 256 raster (ours reads the raster; the peer's distanceFunction reads the same pixel).
// The peer places candidates on the circle of the parent's radius and keeps pairs min(r(p), r(q))
// apart (bias 0, its default; bias 1 puts every candidate at the largest radius); ours takes
// candidates in [r(p), 2r(p)) and keeps max(r(p), r(q)): classic draws them uniform by area,
// dense puts them at r(p)(1 + ε), on the parent's circle as the peer does. So the sets differ in
// size: the ratio is of points per second; the time to fill the same map is shown too (the
// peer's ms ÷ ours), which flatters ours by the peer's larger sets, so it is not the target.
// Linear in points: our Mpts/s at four canvas sizes (classic).
import { initSync, Sampler } from '../js/variable.js';
import PoissonDiskSampling from 'poisson-disk-sampling';

initSync();
const N = 256, T = new Float32Array(N * N);
for (let j = 0; j < N; j++) for (let i = 0; i < N; i++) {
  const x = i / N, y = j / N;
  T[j * N + i] = 0.5 + 0.25 * Math.sin(9 * x + 2 * Math.cos(5 * y)) + 0.25 * Math.cos(7 * y - 3 * x * x);
}
const R_MIN = 2, R_MAX = 8, radii = Float32Array.from(T, (t) => R_MIN + (R_MAX - R_MIN) * t);
const median = (a) => [...a].sort((x, y) => x - y)[a.length >> 1];
const ours = (w, h, k, scheme = 'classic') => { const s = new Sampler({ width: w, height: h, radii: { data: radii, cols: N, rows: N }, tries: k, scheme }); const n = s.fill() + 0; s.free(); return n; };
const peer = (w, h, k) => new PoissonDiskSampling({
  shape: [w, h], minDistance: R_MIN, maxDistance: R_MAX, tries: k,
  distanceFunction: (p) => T[Math.min(N - 1, Math.floor((p[1] / h) * N)) * N + Math.min(N - 1, Math.floor((p[0] / w) * N))],
}).fill().length;
const RUNS = Number(process.env.RUNS ?? 5);
console.log(`node ${process.version}; radius map 2 to 8 (256² raster); medians of ${RUNS} interleaved runs`);
console.log('| canvas | k | scheme | ours ms | ours points | poisson-disk-sampling ms | its points | ours ÷ peer (points/s) | time to fill, peer ÷ ours |');
console.log('| --- | ---: | --- | ---: | ---: | ---: | ---: | ---: | ---: |');
const runs = { classic: (w, h, k) => ours(w, h, k), dense: (w, h, k) => ours(w, h, k, 'dense'), peer };
for (const [w, h] of [[1000, 1000], [1920, 1080]]) for (const k of [10, 30]) {
  const t = { classic: [], dense: [], peer: [] }, n = {};
  for (let i = 0; i < RUNS; i++) for (const [key, f] of Object.entries(runs)) {
    const t0 = performance.now();
    n[key] = f(w, h, k);
    t[key].push(performance.now() - t0);
  }
  const b = median(t.peer);
  for (const scheme of ['classic', 'dense']) {
    const a = median(t[scheme]);
    console.log(`| ${w}×${h} | ${k} | ${scheme} | ${a.toFixed(1)} | ${n[scheme]} | ${b.toFixed(1)} | ${n.peer} | **${((n[scheme] / a) / (n.peer / b)).toFixed(2)}×** | ${(b / a).toFixed(2)}× |`);
  }
}
console.log('\nlinear in points (k = 30): ours, Mpts/s by canvas');
console.log('| canvas | points | ms | Mpts/s |');
console.log('| --- | ---: | ---: | ---: |');
for (const side of [500, 1000, 2000, 4000]) {
  const ts = [];
  let n = 0;
  for (let i = 0; i < (side > 2000 ? 1 : 3); i++) { const t0 = performance.now(); n = ours(side, side, 30); ts.push(performance.now() - t0); }
  const ms = median(ts);
  console.log(`| ${side}² | ${n} | ${ms.toFixed(1)} | ${(n / ms / 1000).toFixed(2)} |`);
}
