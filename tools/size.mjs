// `make size`: gzipped sizes of what a page downloads, from the npm package as built in dist/.
// Sampler entry = wasm + glue (wasm-bindgen's and the public module); element entry = the
// bundled element module plus the sampler entry. gzip -9 via node's zlib, file by file, as
// a server sends them.
import { readFileSync } from 'node:fs';
import { gzipSync } from 'node:zlib';
import { minify } from 'terser';
const gz = (bytes) => gzipSync(bytes, { level: 9 }).length;
const file = (f) => gz(readFileSync(f));
const kb = (n) => (n / 1024).toFixed(1) + ' KB';
const wasm = file('dist/pkg/poisson_tree_bg.wasm');
const glue = file('dist/pkg/poisson_tree_raw.js') + file('dist/pkg/poisson_tree.js');
const element = file('dist/element.js');
const explain = file('dist/explain.js');
console.log(`wasm            ${kb(wasm)} gzipped (${wasm} B)`);
console.log(`glue (JS)       ${kb(glue)} gzipped (${glue} B: poisson_tree_raw.js, poisson_tree.js)`);
console.log(`sampler entry   ${kb(wasm + glue)} gzipped (${wasm + glue} B; target <= 12 KB)`);
console.log(`element module  ${kb(element)} gzipped (element.js: the hero element, bundled)`);
console.log(`element entry   ${kb(element + wasm + glue)} gzipped (${element + wasm + glue} B): element.js plus the sampler entry (target <= 20 KB)`);
console.log(`explain module  ${kb(explain)} gzipped (explain.js: the explainer's six figures, bundled)`);
console.log(`explain entry   ${kb(explain + wasm + glue)} gzipped (${explain + wasm + glue} B): explain.js plus the sampler entry (target <= 20 KB)`);
// The demo's hero page (www/index.html) loads only the hero's modules from www/js.
let hero = 0;
for (const f of ['poisson-tree.js', 'load.js', 'draw.js', 'attributes.js', 'seeds.js', 'base.js']) {
  hero += gz((await minify(readFileSync(`www/js/${f}`, 'utf8'), { module: true })).code);
}
console.log(`hero page       ${kb(hero + wasm + glue)} gzipped (${kb(hero)} of hero modules, minified, plus the sampler entry)`);
