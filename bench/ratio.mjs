// The radius-ratio sweep (issue 34, F1): poisson-tree/variable on a W × W canvas with a 2 × 2
// radius raster [1, R, 1, 1] (r_min = 1, one corner at R), R from 1 to 10⁶: a whole fill's time
// and points, its time an iteration against R = 1's, and the slowest `stepIterations(2000)` of
// the fill. Medians of RUNS runs. `node bench/ratio.mjs [W]` (W = 400).
import { initSync, Sampler } from '../js/variable.js';

initSync();
const W = Number(process.argv[2] ?? 400), RUNS = Number(process.env.RUNS ?? 3);
const median = (a) => [...a].sort((x, y) => x - y)[a.length >> 1];
const run = (R) => {
  const s = new Sampler({ width: W, height: W, radii: { data: new Float32Array([1, R, 1, 1]), cols: 2, rows: 2 }, seed: 4 });
  let worst = 0;
  const t0 = performance.now();
  while (!s.isDone) {
    const t = performance.now();
    s.stepIterations(2000);
    worst = Math.max(worst, performance.now() - t);
  }
  const ms = performance.now() - t0, points = s.length, iterations = s.iterations;
  s.free();
  return { ms, points, iterations, worst };
};
console.log(`node ${process.version}; ${W}² canvas, radii [1, R, 1, 1] (2 × 2), medians of ${RUNS}`);
console.log('| R (ratio) | fill ms | points | µs an iteration | ÷ ratio 1 | slowest stepIterations(2000), ms |');
console.log('| ---: | ---: | ---: | ---: | ---: | ---: |');
let base;
for (const R of [1, 10, 100, 1e3, 1e4, 1e6]) {
  const rs = Array.from({ length: RUNS }, () => run(R));
  const ms = median(rs.map((r) => r.ms)), per = median(rs.map((r) => (1000 * r.ms) / r.iterations));
  base ??= per;
  console.log(`| ${R} | ${ms.toFixed(0)} | ${rs[0].points} | ${per.toFixed(2)} | ${(per / base).toFixed(2)} | ${median(rs.map((r) => r.worst)).toFixed(1)} |`);
}
