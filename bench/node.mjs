// `make bench` (node part): our wasm package against the npm peers, in one node process, same
// r and k, median of several runs each, interleaved so machine noise hits both alike.
//   classic  vs poisson-disk-sampling@2.3.1          (Bridson, radius-uniform candidates)
//   dense    vs fast-2d-poisson-disk-sampling@1.0.3  (Roberts-style dense candidates)
// ρ = sqrt(N·r²·√3 / (2·W·H)); 1 is the hexagonal packing.
import { initSync, Sampler } from '../js/index.js';
import PoissonDiskSampling from 'poisson-disk-sampling';
import FastPoissonDiskSampling from 'fast-2d-poisson-disk-sampling';

initSync();
const r = 2, k = 30;
const median = (a) => [...a].sort((x, y) => x - y)[a.length >> 1];
const rho = (n, w, h) => Math.sqrt((n * r * r * Math.sqrt(3)) / (2 * w * h));

const ours = (w, h, scheme) => () => {
  const s = new Sampler({ width: w, height: h, radius: r, tries: k, scheme });
  const n = s.fill() + 0;
  s.free();
  return n;
};
const pds = (w, h) => () => new PoissonDiskSampling({ shape: [w, h], minDistance: r, maxDistance: 2 * r, tries: k }).fill().length;
const f2d = (w, h) => () => new FastPoissonDiskSampling({ shape: [w, h], radius: r, tries: k }).fill().length;

function race(w, h, runs, a, b) {
  const t = { a: [], b: [] }, n = {};
  for (let i = 0; i < runs; i++) {
    for (const [key, f] of [['a', a], ['b', b]]) {
      const t0 = performance.now();
      n[key] = f();
      t[key].push(performance.now() - t0);
    }
  }
  return ['a', 'b'].map((key) => ({ n: n[key], ms: median(t[key]), pps: n[key] / median(t[key]) * 1000, rho: rho(n[key], w, h) }));
}

const row = (name, x) =>
  console.log(`  ${name.padEnd(34)} ${String(x.n).padStart(9)} pts ${x.ms.toFixed(0).padStart(7)} ms ${(x.pps / 1e6).toFixed(2).padStart(6)} Mpts/s  rho ${x.rho.toFixed(4)}`);

for (const [w, h, runs] of [[1000, 1000, Number(process.env.RUNS ?? 7)], [4000, 4000, Number(process.env.RUNS_LARGE ?? 3)]]) {
  console.log(`node ${process.version}, ${w}x${h}, r = ${r}, k = ${k}, median of ${runs} interleaved runs`);
  const [c, p] = race(w, h, runs, ours(w, h, 'classic'), pds(w, h));
  row('poisson-tree classic (wasm)', c);
  row('poisson-disk-sampling 2.3.1', p);
  console.log(`  ratio: ${(c.pps / p.pps).toFixed(2)}x points/s (target 4x)`);
  const [d, f] = race(w, h, runs, ours(w, h, 'dense'), f2d(w, h));
  row('poisson-tree dense (wasm)', d);
  row('fast-2d-poisson-disk-sampling 1.0.3', f);
  console.log(`  ratio: ${(d.pps / f.pps).toFixed(2)}x points/s at rho ${d.rho.toFixed(3)} vs ${f.rho.toFixed(3)} (target 4x)\n`);
}
