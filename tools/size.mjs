// `make size`: gzipped sizes of what a page downloads, from the npm package as built in dist/.
// Sampler entry = wasm + glue; element entry = the element modules plus the sampler entry.
// gzip -9 via node's zlib.
import { readFileSync, readdirSync } from 'node:fs';
import { gzipSync } from 'node:zlib';
const gz = (f) => gzipSync(readFileSync(f), { level: 9 }).length;
const kb = (n) => (n / 1024).toFixed(1) + ' KB';
const wasm = gz('dist/pkg/poisson_tree_bg.wasm');
const glue = gz('dist/pkg/poisson_tree.js');
const js = readdirSync('dist/js').filter((f) => f.endsWith('.js'));
const element = js.reduce((s, f) => s + gz(`dist/js/${f}`), 0) + gz('dist/element.js');
console.log(`wasm            ${kb(wasm)} gzipped`);
console.log(`glue (JS)       ${kb(glue)} gzipped`);
console.log(`sampler entry   ${kb(wasm + glue)} gzipped (target <= 12 KB)`);
console.log(`element modules ${kb(element)} gzipped (${js.join(', ')})`);
console.log(`element entry   ${kb(element + wasm + glue)} gzipped: the modules plus the sampler entry (target <= 20 KB)`);
// What a page with only the hero downloads: poisson-tree.js and the modules it imports.
const heroModules = ['poisson-tree.js', 'load.js', 'draw.js', 'attributes.js', 'seeds.js'].reduce((s, f) => s + gz(`dist/js/${f}`), 0);
console.log(`hero page       ${kb(heroModules + wasm + glue)} gzipped (${kb(heroModules)} of hero modules plus the sampler entry)`);
