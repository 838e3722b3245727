// What `wrap` costs a variable radius: the same radius map on the box and on the torus, one
// process, interleaved, medians of points per second. `node bench/variable-wrap.mjs`.
import { initSync, Sampler } from '../js/variable.js';
initSync();
const median = (a) => [...a].sort((x, y) => x - y)[a.length >> 1];
// A periodic map from 1.5 to 6 (so the torus's density is seamless too).
const n = 64, data = new Float32Array(n * n).map((_, k) => 1.5 + 4.5 * (0.5 + 0.5 * Math.sin(2 * Math.PI * (k % n) / n) * Math.cos(2 * Math.PI * 2 * Math.floor(k / n) / n)));
for (const [w, h, runs] of [[1000, 1000, 9], [2000, 1000, 5]]) {
  const rate = { box: [], torus: [] };
  for (let i = 0; i < runs; i++) for (const wrap of [false, true]) {
    const t0 = performance.now();
    const s = new Sampler({ width: w, height: h, radii: { data, cols: n, rows: n }, wrap, seed: i + 1 });
    s.fill();
    rate[wrap ? 'torus' : 'box'].push(s.length / (performance.now() - t0) / 1e3);
    s.free();
  }
  const [b, t] = [median(rate.box), median(rate.torus)];
  console.log(`${w}x${h}: box ${b.toFixed(2)} Mpts/s, torus ${t.toFixed(2)} Mpts/s, cost ${((b / t - 1) * 100).toFixed(1)} %`);
}
