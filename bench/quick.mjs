import { readFileSync } from 'node:fs';
import { initSync, Sampler } from '/work/main/pkg/poisson_tree.js';
import PDS from 'poisson-disk-sampling';
import F2D from 'fast-2d-poisson-disk-sampling';
initSync({ module: readFileSync('/work/main/pkg/poisson_tree_bg.wasm') });
const W = 1000, H = 1000, r = 2, k = 30;
const time = (f) => { const t = performance.now(); const n = f(); return [performance.now() - t, n]; };
const med = (a) => a.sort((x, y) => x - y)[a.length >> 1];
for (const [name, f] of [
  ['ours classic', () => { const s = new Sampler({ width: W, height: H, radius: r, tries: k }); const n = s.fill(); s.free(); return n; }],
  ['pds', () => new PDS({ shape: [W, H], minDistance: r, maxDistance: 2 * r, tries: k }).fill().length],
  ['ours dense', () => { const s = new Sampler({ width: W, height: H, radius: r, tries: k, scheme: 'dense' }); const n = s.fill(); s.free(); return n; }],
  ['f2d', () => new F2D({ shape: [W, H], radius: r, tries: k }).fill().length],
]) {
  const ts = []; let n;
  for (let i = 0; i < 5; i++) { const [t, m] = time(f); ts.push(t); n = m; }
  console.log(name, n, med(ts).toFixed(1), 'ms', (n / med(ts) * 1000 / 1e6).toFixed(2), 'Mpts/s');
}
