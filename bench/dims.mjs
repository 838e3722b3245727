// 3-D from JavaScript against poisson-disk-sampling 2.3.1 in 3-D, in one node process: the
// wasm core's box (`new Sampler({ width, height, depth, radius })` of poisson-tree/variable, its
// flat positions) and poisson-tree/pds (the same core, arrays of arrays) against the peer's
// `new PoissonDiskSampling({ shape, minDistance, tries }).fill()`; r = 2, k = 30, medians of
// interleaved runs. `node bench/dims.mjs` (RUNS=5 by default); docs/performance.md, "In three
// dimensions", has the table.
import { Sampler } from '../js/variable.js';
import PoissonDiskSampling from '../js/pds.js';
import Peer from 'poisson-disk-sampling';

const r = 2, k = 30, RUNS = Number(process.env.RUNS ?? 5);
const median = (a) => [...a].sort((x, y) => x - y)[a.length >> 1];

const ours = ([width, height, depth]) => () => {
  const s = new Sampler({ width, height, depth, radius: r, tries: k });
  s.fill();
  const P = s.positions;
  s.free();
  return P.length / 3;
};
const pds = (shape) => () => new PoissonDiskSampling({ shape, minDistance: r, tries: k }).fill().length;
const peer = (shape) => () => new Peer({ shape, minDistance: r, tries: k }).fill().length;

console.log(`node ${process.version}, r = ${r}, k = ${k}, median of ${RUNS} interleaved runs; ratio = points a second, against the peer's`);
console.log('| box | sampler | points | ms | ratio (points/s) |');
console.log('| --- | --- | --- | --- | --- |');
for (const shape of [[100, 100, 100], [200, 100, 50]]) {
  const runs = [ours(shape), pds(shape), peer(shape)];
  const t = runs.map(() => []), n = runs.map(() => 0);
  for (let i = 0; i < RUNS; i++) {
    runs.forEach((f, j) => {
      const t0 = performance.now();
      n[j] = f();
      t[j].push(performance.now() - t0);
    });
  }
  const ms = t.map(median), rate = (j) => n[j] / ms[j];
  ['poisson-tree/variable, depth (wasm)', 'poisson-tree/pds (wasm, arrays of arrays)', 'poisson-disk-sampling 2.3.1'].forEach((name, j) => {
    console.log(`| ${shape.join(' × ')} | ${name} | ${n[j]} | ${ms[j].toFixed(0)} | ${(rate(j) / rate(2)).toFixed(2)}× |`);
  });
}
