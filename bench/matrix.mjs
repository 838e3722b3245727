// `make bench` (node part, the matrix): our wasm sampler against both npm peers over
// k ∈ {5, 10, 30, 60} × canvases {1000², 4000², 1920×1080, 300×3000} at r = 2, in one node
// process, runs interleaved so machine noise hits all alike; medians; ρ for each.
//   classic  vs poisson-disk-sampling@2.3.1          (Bridson: candidates in [r, 2r))
//   dense    vs fast-2d-poisson-disk-sampling@1.0.3  (Roberts-style dense candidates)
// Each row also gives ours against the other peer, so "≥ 4× both peers" reads off one table.
// ρ = sqrt(N·r²·√3 / (2·W·H)); 1 is the hexagonal packing. RUNS (3) and RUNS_LARGE (1, for
// 4000²) set the runs; K and CANVAS (e.g. K=30 CANVAS=1000x1000) pick one cell.
import { initSync, Sampler } from '../js/index.js';
import PoissonDiskSampling from 'poisson-disk-sampling';
import FastPoissonDiskSampling from 'fast-2d-poisson-disk-sampling';

initSync();
const r = 2;
const median = (a) => [...a].sort((x, y) => x - y)[a.length >> 1];
const rho = (n, w, h) => Math.sqrt((n * r * r * Math.sqrt(3)) / (2 * w * h));
const impls = {
  classic: (w, h, k) => { const s = new Sampler({ width: w, height: h, radius: r, tries: k }); const n = s.fill() + 0; s.free(); return n; },
  dense: (w, h, k) => { const s = new Sampler({ width: w, height: h, radius: r, tries: k, scheme: 'dense' }); const n = s.fill() + 0; s.free(); return n; },
  pds: (w, h, k) => new PoissonDiskSampling({ shape: [w, h], minDistance: r, maxDistance: 2 * r, tries: k }).fill().length,
  f2d: (w, h, k) => new FastPoissonDiskSampling({ shape: [w, h], radius: r, tries: k }).fill().length,
};
const ks = process.env.K ? [Number(process.env.K)] : [5, 10, 30, 60];
const canvases = process.env.CANVAS ? [process.env.CANVAS.split('x').map(Number)] : [[1000, 1000], [4000, 4000], [1920, 1080], [300, 3000]];
const x = (a, b) => `${(a / b).toFixed(2)}×`;

console.log(`node ${process.version}, r = ${r}; ms are medians of interleaved runs; ratios are points per second, ours over the peer's`);
console.log('| canvas | k | classic ms (ρ) | poisson-disk-sampling ms (ρ) | dense ms (ρ) | fast-2d ms (ρ) | classic ÷ pds | dense ÷ f2d | classic ÷ f2d | dense ÷ pds |');
console.log('| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |');
for (const [w, h] of canvases) {
  const runs = w * h > 4e6 ? Number(process.env.RUNS_LARGE ?? 1) : Number(process.env.RUNS ?? 3);
  for (const k of ks) {
    const t = {}, n = {};
    for (const key of Object.keys(impls)) t[key] = [];
    for (let i = 0; i < runs; i++) {
      for (const [key, f] of Object.entries(impls)) {
        const t0 = performance.now();
        n[key] = f(w, h, k);
        t[key].push(performance.now() - t0);
      }
    }
    const ms = Object.fromEntries(Object.keys(impls).map((key) => [key, median(t[key])]));
    const pps = (key) => n[key] / ms[key];
    const cell = (key) => `${ms[key].toFixed(0)} (${rho(n[key], w, h).toFixed(3)})`;
    console.log(`| ${w}×${h} | ${k} | ${cell('classic')} | ${cell('pds')} | ${cell('dense')} | ${cell('f2d')} | ${x(pps('classic'), pps('pds'))} | ${x(pps('dense'), pps('f2d'))} | ${x(pps('classic'), pps('f2d'))} | ${x(pps('dense'), pps('pds'))} |`);
  }
}
