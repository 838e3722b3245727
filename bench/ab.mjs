// A/B of two builds of the wasm in one node process: `node bench/ab.mjs OLD_DIR` (a checkout
// with pkg/ built) against this one, interleaved, medians. For refactors that must not cost speed.
const dirs = [process.argv[2], new URL('..', import.meta.url).pathname];
const mods = await Promise.all(dirs.map((d) => import(`${d}/js/index.js`)));
for (const m of mods) m.initSync();
const median = (a) => [...a].sort((x, y) => x - y)[a.length >> 1];
for (const [w, h, scheme, k, runs] of [[1000, 1000, 'classic', 30, 9], [1000, 1000, 'dense', 30, 9], [1000, 1000, 'dense', 5, 9], [3000, 3000, 'classic', 30, 3]]) {
  const t = [[], []];
  for (let i = 0; i < runs; i++) for (const [j, m] of mods.entries()) {
    const t0 = performance.now();
    const s = new m.Sampler({ width: w, height: h, radius: 2, tries: k, scheme, seed: i + 1 });
    s.fill();
    s.free();
    t[j].push(performance.now() - t0);
  }
  console.log(`${w}x${h} ${scheme} k=${k}: A ${median(t[0]).toFixed(1)} ms, B ${median(t[1]).toFixed(1)} ms, B/A ${(median(t[1]) / median(t[0])).toFixed(3)}`);
}
