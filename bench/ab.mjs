// A/B of two builds of the wasm in one node process: `node bench/ab.mjs OLD_DIR` (a checkout
// with pkg/ built) against this one, interleaved, medians. For refactors that must not cost speed.
// `--variable`: the variable-radius entry instead (its own process: one entry's .wasm a process).
const variable = process.argv.includes('--variable');
const dirs = [process.argv[2], new URL('..', import.meta.url).pathname];
const mods = await Promise.all(dirs.map((d) => import(`${d}/js/${variable ? 'variable' : 'index'}.js`)));
for (const m of mods) m.initSync();
const median = (a) => [...a].sort((x, y) => x - y)[a.length >> 1];
// A radius map from 1.5 to 6 (a smooth 64 × 64 raster), as bench/variable.mjs uses.
const map = { cols: 64, rows: 64, data: new Float32Array(64 * 64).map((_, k) => 1.5 + 4.5 * (0.5 + 0.5 * Math.sin((k % 64) / 9) * Math.cos((k >> 6) / 7))) };
const cases = variable
  ? [[1000, 1000, 'classic', 30, 9], [2000, 2000, 'classic', 30, 5], [2900, 2900, 'classic', 30, 3]]
  : [[1000, 1000, 'classic', 30, 9], [1000, 1000, 'dense', 30, 9], [1000, 1000, 'dense', 5, 9], [3000, 3000, 'classic', 30, 3]];
for (const [w, h, scheme, k, runs] of cases) {
  const t = [[], []];
  for (let i = 0; i < runs; i++) for (const [j, m] of mods.entries()) {
    const t0 = performance.now();
    const s = new m.Sampler(variable ? { width: w, height: h, radii: map, tries: k, seed: i + 1 } : { width: w, height: h, radius: 2, tries: k, scheme, seed: i + 1 });
    s.fill();
    s.free();
    t[j].push(performance.now() - t0);
  }
  console.log(`${w}x${h} ${scheme} k=${k}: A ${median(t[0]).toFixed(1)} ms, B ${median(t[1]).toFixed(1)} ms, B/A ${(median(t[1]) / median(t[0])).toFixed(3)}`);
}
