// The drop-ins against the peers they replace, in one node process: poisson-tree/pds against
// poisson-disk-sampling 2.3.1 and poisson-tree/f2d against fast-2d-poisson-disk-sampling 1.0.3,
// the same calls (`new X(options).fill()`, arrays of arrays included), r = 2, k = 30, medians of
// interleaved runs. pds in 2-D and 3-D with the default shell runs on the wasm core; with another
// shell (maxDistance 3r here) and a distanceFunction on the JS engine; f2d on the wasm core's
// dense scheme at the peer's tiny ε; its JS engine (pds/fast.js, which takes a run over when
// addPoint places a point closer than r) driven directly, for comparison. Last, what the
// arrays of arrays cost: the wasm path against the native Sampler's fill() and flat positions.
// `node bench/pds.mjs` (RUNS=7 by default); docs/performance.md, Drop-ins, has the table.
import PoissonDiskSampling from '../js/pds.js';
import FastPoissonDiskSampling from '../js/f2d.js';
import Peer from 'poisson-disk-sampling';
import PeerF2d from 'fast-2d-poisson-disk-sampling';
import { Sampler } from '../js/index.js';
import { Fast } from '../js/pds/fast.js';
import { f2dOptions } from '../js/pds/check.js';

const r = 2, k = 30, RUNS = Number(process.env.RUNS ?? 7);
const median = (a) => [...a].sort((x, y) => x - y)[a.length >> 1];

/** Median ms and the last run's point count of `a` and `b`, taking turns. */
function race(a, b, runs) {
  const t = [[], []], n = [0, 0];
  for (let i = 0; i < runs; i++) {
    [a, b].forEach((f, j) => {
      const t0 = performance.now();
      n[j] = f().length;
      t[j].push(performance.now() - t0);
    });
  }
  return t.map((ms, j) => ({ n: n[j], ms: median(ms) }));
}

/** What a caller does: `fill()`, or a random point and `next()` until null (an animation's loop). */
const fill = (X, o) => () => new X(o).fill();
const stepwise = (X, o) => () => {
  const s = new X(o);
  s.addRandomPoint();
  while (s.next());
  return s.getAllPoints();
};
/** f2d's JS engine alone (pds/fast.js), as a handed-over run goes on: `new FastJs(o).fill()`. */
class FastJs {
  #o;
  #e;
  constructor(o) {
    this.#o = f2dOptions(o);
    this.#e = new Fast(this.#o, Math.random);
  }
  fill() {
    const [w, h] = this.#o.shape, points = [[Math.random() * w, Math.random() * h]];
    this.#e.add(points[0]);
    for (let p; (p = this.#e.next()) !== null;) points.push(p);
    return points;
  }
}
const CASES = [
  ['pds', 'wasm', { shape: [1000, 1000], minDistance: r, tries: k }, PoissonDiskSampling, Peer],
  ['pds', 'wasm', { shape: [1920, 1080], minDistance: r, tries: k }, PoissonDiskSampling, Peer],
  ['pds', 'wasm, next() until null', { shape: [1000, 1000], minDistance: r, tries: k }, PoissonDiskSampling, Peer, stepwise],
  ['pds', 'JS (maxDistance 3r)', { shape: [1000, 1000], minDistance: r, maxDistance: 3 * r, tries: k }, PoissonDiskSampling, Peer],
  ['pds', 'wasm (3-D)', { shape: [100, 100, 100], minDistance: r, tries: k }, PoissonDiskSampling, Peer],
  ['pds', 'wasm (3-D)', { shape: [200, 100, 50], minDistance: r, tries: k }, PoissonDiskSampling, Peer],
  ['pds', 'wasm (3-D), next() until null', { shape: [100, 100, 100], minDistance: r, tries: k }, PoissonDiskSampling, Peer, stepwise],
  ['pds', 'JS (3-D, maxDistance 3r)', { shape: [100, 100, 100], minDistance: r, maxDistance: 3 * r, tries: k }, PoissonDiskSampling, Peer],
  ['pds', 'JS (distanceFunction)', { shape: [1000, 1000], minDistance: r, maxDistance: 4 * r, tries: k, distanceFunction: (p) => p[0] / 1000 }, PoissonDiskSampling, Peer],
  ['f2d', 'wasm', { shape: [1000, 1000], radius: r, tries: k }, FastPoissonDiskSampling, PeerF2d],
  ['f2d', 'wasm', { shape: [1920, 1080], radius: r, tries: k }, FastPoissonDiskSampling, PeerF2d],
  ['f2d', 'wasm, next() until null', { shape: [1000, 1000], radius: r, tries: k }, FastPoissonDiskSampling, PeerF2d, stepwise],
  ['f2d', 'JS', { shape: [1000, 1000], radius: r, tries: k }, FastJs, PeerF2d],
];

console.log(`node ${process.version}, r = ${r}, k = ${k}, median of ${RUNS} interleaved runs; ratio = the peer's ms / ours, and points a second`);
console.log('| drop-in | engine | shape | points (ours / peer) | ms (ours / peer) | ratio (time) | ratio (points/s) |');
console.log('| --- | --- | --- | --- | --- | --- | --- |');
for (const [name, engine, o, Ours, Theirs, how = fill] of CASES) {
  const runs = o.shape.length === 3 || o.distanceFunction ? Math.max(3, RUNS >> 1) : RUNS;
  const [a, b] = race(how(Ours, o), how(Theirs, o), runs);
  console.log(`| ${name} | ${engine} | ${o.shape.join('×')} | ${a.n} / ${b.n} | ${a.ms.toFixed(0)} / ${b.ms.toFixed(0)} | ${(b.ms / a.ms).toFixed(2)}× | ${((a.n / a.ms) / (b.n / b.ms)).toFixed(2)}× |`);
}

console.log('\n| shape | poisson-tree/pds ms | Sampler fill() + positions ms | the arrays\' share |');
console.log('| --- | --- | --- | --- |');
for (const [w, h] of [[1000, 1000], [1920, 1080]]) {
  const native = () => {
    const s = new Sampler({ width: w, height: h, radius: r, tries: k });
    s.fill();
    const P = s.positions;
    s.free();
    return { length: P.length / 2 };
  };
  const [a, b] = race(() => new PoissonDiskSampling({ shape: [w, h], minDistance: r, tries: k }).fill(), native, RUNS);
  console.log(`| ${w}×${h} | ${a.ms.toFixed(0)} | ${b.ms.toFixed(0)} | ${(100 * (1 - b.ms / a.ms)).toFixed(0)} % |`);
}
