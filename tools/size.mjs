// `make size`: gzipped sizes of what a page downloads for each entry, from the npm package as
// built in dist/ (gzip -9 via node's zlib, file by file, as a server sends them). Exits 1 when
// an entry is over its budget. `measure(dir)` is the same for the tests (the installed package).
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { gzipSync } from 'node:zlib';
const gzipped = (path) => gzipSync(readFileSync(path), { level: 9 }).length;
/** Gzipped bytes an entry may take (make test fails past them). */
// element 22 -> 22.5 KB: the hero's tap hint and its starting colours (issue 32 item 3, +297 B:
// 22,524 B, 4 B under 22 KB); explain 30 -> 30.5 KB: a figure lays out anew when a phone turns,
// five seeds carrying its colours over (carry.js) and Bridson its step (item 2, +368 B: over).
// variable 30 -> 46 KB, stipple 35 -> 51.5 KB: domains of any shape and the exact count (issue
// 31: polygons, masks, pieces, maximal inside, count, the deep cells' skip; 14.4 KB of .wasm and
// 1.4 KB of js/shape.js);
// slim 13 -> 13.5 KB, explain 30.5 -> 31 KB: every entry's checks name polygon, mask and count
// (and say where they are), and a seed's "outsideShape" (+330 B; poisson-tree stays in its 16 KB).
// element 22.5 -> 23.5 KB: the hero's text, mask and mask-polygon (issue 31 item 7, +1,172 B: the
// shape drawn into a mask and its share, the outside click; the shape sampler itself is ./variable.js, fetched
// only for a shape); explain 31 -> 32 KB: <pt-shape-fill>, the box filter beside the step
// (+1,225 B; its sampler is ./variable.js, imported when it connects).
// f2d 4 -> 20.5 KB: poisson-tree/f2d runs on the wasm core (issue 30, items 4 and 6), so it
// carries ./index.js as pds does; slim 13.5 -> 14 KB, element 23.5 -> 24 KB: the core's dense ε
// (`Options::dense_epsilon`, its own point tested exactly and its walk made unit below the
// settled ε: 175-205 B more in every entry with the fixed-radius core, which took slim 29 B and
// element 146 B past their budgets).
// explain 32 -> 32.5 KB, stipple 51.5 -> 52 KB: a figure's first layout in parts, a task each
// (issue 32, the explainer scrolled at 4x CPU), the inlined wasm decoded by a loop, with the
// dense epsilon above (+237 B and +239 B past their budgets).
// variable 46 -> 46.5 KB: the dense epsilon's own-point test on a torus, after the fold (a
// red-team find; +51 B past its budget).
// variable 46.5 -> 47 KB, stipple 52 -> 52.5 KB: each polygon of a shape a second chance at a
// seed once the growth stops (a polygon closer than a cell to another shared its piece and
// could stay empty with room; +464 B, 62 B and 348 B past their budgets).
// stipple 52.5 -> 53 KB: a mask laid out from JS's bytes where they are, and its deep cells
// marked with two rows of memory, not a table of 4 bytes a cell (a 4096^2 mask took wasm memory
// to 129 MiB, now 49; +193 B, 52 B past its budget).
// variable 47 -> 47.5 KB: a red-team's finds in the polygons' second chance (is_done said true
// while it was still to come, one step tried 32 spots in every one of 10,000 polygons, each box
// was measured a try); +348 B, 98 B past its budget.
// variable 47.5 -> 54.5 KB, stipple 53 -> 60.5 KB: `depth`, a box in 3-D (issue 30 item 2): the
// 3-D driver, grid and nearest point in poisson-tree/variable's wasm (+6.8 KB gzipped;
// docs/performance.md, Size) and js/dims.js; element 24 -> 24.5 KB, explain 32.5 -> 33 KB, worker 19 -> 19.5 KB, pds
// 21 -> 21.5 KB: the Sampler's own part of it in every entry with ./index.js (the branch to
// js/dims.js, addSeed's z, the plane's methods refused in 3-D, the depth getter: +229 B, of
// which the wasm's JsSampler made repr(C) took back 23), and fillInWorker's refusal of the
// options its worker lacks (a polygon, mask, count or depth was dropped in silence).
// pds 21.5 -> 28.5 KB: its own wasm with the 3-D box, so that poisson-disk-sampling's 3-D runs
// on the wasm core (issue 30 item 3) rather than the JS engine; f2d keeps ./index.js's.
// variable 54.5 -> 55.5 KB, stipple 60.5 -> 61 KB: a polygon's outline cells decided in the cell
// (a spot clear of the edges where one passes through the centre; a point on an edge by the
// half-open rule there) and a point's piece by bisection, where each read a whole row: a comb of
// 10,000 teeth filled in 54 s and its maximal set in 125 s, now 3.4 s and 6.2 s (+633 B).
// explain 33 -> 33.5 KB: a phone turned keeps the figures' stage (the darts and the stipple
// thrown on at once to where they were, five seeds full stays full, a paused figure paused) and
// carry.js's sliding window and regrowth (a turned tree was scaled to dots without edges):
// +419 B, though index.js in it is 79 B smaller (the messages only shapes or depth give moved
// out of its table, -128 B; a 3-D addSeed or nearest without z shows the call).
const BUDGET = { index: 16384, slim: 14336, variable: 56832, element: 25088, explain: 34304, stipple: 62464, worker: 19968, pds: 29184, f2d: 20992 };
const kb = (n) => `${(n / 1024).toFixed(1)} KB`.padStart(8);
// Each budget is what the entry measured when it was last raised, with a little room; why each
// moved, and by how much, is in docs/history.md (Sizes) and the current table in
// docs/performance.md (Size). A budget moves only with the feature that needed the bytes.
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
