// `make size`: gzipped sizes of what a page downloads for each entry, from the npm package as
// built in dist/ (gzip -9 via node's zlib, file by file, as a server sends them). Exits 1 when
// an entry is over its budget. `measure(dir)` is the same for the tests (the installed package).
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { gzipSync } from 'node:zlib';
const gzipped = (path) => gzipSync(readFileSync(path), { level: 9 }).length;
const kb = (n) => `${(n / 1024).toFixed(1)} KB`.padStart(8);
// Every entry with the sampler carries its messages (js/check.js: the value received, "did you
// mean", the peers' names) and the loader split from the class: 0.9 KB, so each budget below but
// poisson-tree's (which had room) is 1 KB over what it was before them.
const rows = [
  ['poisson-tree', ['index.js'], 16384, 'the sampler, wasm inlined (zero configuration)'],
  ['poisson-tree/slim', ['slim.js', 'poisson_tree_bg.wasm'], 13312, 'the sampler, the .wasm fetched beside it'],
  // The modes beyond the peers, in their own entry so the others do not carry them: the variable
  // radius (in "poisson-tree" it took that entry from 12.9 to 19.3 KB) with wrap, and since
  // session 7 maximal sets (2.6 KB of it): 25 KB, was 22. 26.5 KB since session 14: the
  // variable radius takes the dense scheme too (1.2 KB: a candidate loop for each scheme, as one
  // loop over both was 5-9 % slower for classic in wasm).
  ['poisson-tree/variable', ['variable.js'], 28160, 'the sampler with radii, wrap and maximal, its own wasm inlined'],
  ['poisson-tree/element', ['element.js', 'index.js'], 20480, 'the hero, with the sampler it imports'],
  // Eight figures with their charts, legends and Voronoi polygons; a page of figures, not a library.
  // 27 KB since session 6: the sampler's JS grew by the radii option's wiring and the one-instance
  // init() fix (0.3 KB), the Voronoi by inset(). 27.5 KB since session 18: each figure's status
  // line takes the height its longest text needs at its width (0.45 KB; on a phone five
  // statuses had been cut off after two lines).
  ['poisson-tree/explain', ['explain.js', 'index.js'], 29184, 'the eight figures, with the sampler'],
  // The stipple element and the entry above: 30 KB since the latter took maximal sets (was 27),
  // 31 KB since it took the dense scheme, 31.5 KB since its status line's height (above).
  ['poisson-tree/stipple', ['stipple.js', 'variable.js'], 33280, '<pt-stipple>, with the variable sampler'],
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
