// `make size`: gzipped sizes of what a page downloads. Sampler entry = wasm + glue; element entry =
// the element's own modules (without the sampler). gzip -9 via node's zlib.
import { readFileSync, readdirSync } from 'node:fs';
import { gzipSync } from 'node:zlib';
const gz = (f) => gzipSync(readFileSync(f), { level: 9 }).length;
const kb = (n) => (n / 1024).toFixed(1) + ' KB';
const wasm = gz('pkg/poisson_tree_bg.wasm');
const glue = gz('pkg/poisson_tree.js');
const js = readdirSync('www/js').filter((f) => f.endsWith('.js'));
const element = js.reduce((s, f) => s + gz(`www/js/${f}`), 0);
console.log(`wasm            ${kb(wasm)} gzipped`);
console.log(`glue (JS)       ${kb(glue)} gzipped`);
console.log(`sampler entry   ${kb(wasm + glue)} gzipped (target <= 12 KB)`);
console.log(`element modules ${kb(element)} gzipped (${js.join(', ')}), plus the sampler entry: ${kb(element + wasm + glue)} (target <= 20 KB)`);
