import { initSync, Sampler } from '../js/index.js';
initSync();
const median = (a) => [...a].sort((x, y) => x - y)[a.length >> 1];
for (const [w, h] of [[1000, 1000], [300, 300]]) for (const scheme of ['classic', 'dense']) {
  const t = [[], []], n = [0, 0];
  for (let i = 0; i < 9; i++) for (const wrap of [false, true]) {
    const t0 = performance.now();
    const s = new Sampler({ width: w, height: h, radius: 2, scheme, seed: i + 1, wrap });
    n[+wrap] = s.fill(); s.free();
    t[+wrap].push(performance.now() - t0);
  }
  console.log(`${w}x${h} ${scheme}: plain ${median(t[0]).toFixed(1)} ms (${n[0]}), wrap ${median(t[1]).toFixed(1)} ms (${n[1]}), wrap costs ${(100 * (median(t[1]) / median(t[0]) - 1)).toFixed(0)} %`);
}
