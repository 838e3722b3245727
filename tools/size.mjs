// `make size`: gzipped sizes of what a page downloads for each entry, from the npm package as
// built in dist/ (gzip -9 via node's zlib, file by file, as a server sends them). Exits 1 when
// an entry is over its budget. `measure(dir)` is the same for the tests (the installed package).
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { gzipSync } from 'node:zlib';
const gzipped = (path) => gzipSync(readFileSync(path), { level: 9 }).length;
/** Gzipped bytes an entry may take (make test fails past them). */
const BUDGET = { index: 18432, slim: 15872, variable: 63488, element: 27136, explain: 36352, stipple: 69120, worker: 22016, pds: 31232, f2d: 23552 };
const kb = (n) => `${(n / 1024).toFixed(1)} KB`.padStart(8);
// Each budget is what the entry measured when it was last raised, with a little room; why each
// moved, and by how much, is in docs/history.md (Budgets, and each session's Sizes since) and
// the current table in docs/performance.md (Size). A budget moves only with the feature that needed the bytes.
const rows = [
  ['poisson-tree', ['index.js'], BUDGET.index, 'the sampler, wasm inlined (zero configuration)'],
  ['poisson-tree/slim', ['slim.js', 'poisson_tree_bg.wasm'], BUDGET.slim, 'the sampler, the .wasm fetched beside it'],
  ['poisson-tree/variable', ['variable.js'], BUDGET.variable, 'the sampler with radii, wrap, maximal, shapes and depth, its own wasm inlined'],
  ['poisson-tree/element', ['element.js', 'index.js'], BUDGET.element, 'the hero, with the sampler it imports'],
  ['poisson-tree/explain', ['explain.js', 'index.js'], BUDGET.explain, 'the nine figures, with the sampler'],
  ['poisson-tree/stipple', ['stipple.js', 'variable.js'], BUDGET.stipple, '<pt-stipple>, with the variable sampler'],
  ['poisson-tree/worker', ['worker.js', 'fill-worker.js', 'index.js'], BUDGET.worker, 'fillInWorker() on the main thread; in the worker, its script and the sampler'],
  ['poisson-tree/pds', ['pds.js'], BUDGET.pds, "poisson-disk-sampling's class, with its sampler (2-D and 3-D), its own wasm inlined"],
  ['poisson-tree/f2d', ['f2d.js', 'index.js'], BUDGET.f2d, "fast-2d-poisson-disk-sampling's class, with the sampler it runs on"],
];
/** Each entry of the package in `dir`: `{ name, files, bytes, budget, what }`, bytes gzipped. */
export function measure(dir = 'dist') {
  return rows.map(([name, files, budget, what]) => ({ name, files, bytes: files.reduce((a, f) => a + gzipped(join(dir, f)), 0), budget, what }));
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const entries = measure();
  for (const { name, files, bytes, budget, what } of entries) {
    const ok = bytes <= budget;
    console.log(`${name.padEnd(22)}${kb(bytes)} (${bytes} B; budget ${budget / 1024} KB${ok ? '' : ', OVER'})  ${files.join(' + ')}: ${what}`);
  }
  console.log(`${'wasm alone'.padEnd(22)}${kb(gzipped('dist/poisson_tree_bg.wasm'))}`);
  if (entries.some((e) => e.bytes > e.budget)) process.exit(1);
}
