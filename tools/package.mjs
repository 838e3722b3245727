// `make package`: stage dist/ (the npm package: js/ and pkg/ side by side, as the element's
// imports expect) and `npm pack` it into poisson-tree-<version>.tgz at the repository root.
import { cpSync, mkdirSync, readFileSync, rmSync, writeFileSync, readdirSync } from 'node:fs';
import { execFileSync } from 'node:child_process';
import { rollup } from 'rollup';

const root = JSON.parse(readFileSync('package.json', 'utf8'));
rmSync('dist', { recursive: true, force: true });
mkdirSync('dist/pkg', { recursive: true });
const PKG = ['poisson_tree.js', 'poisson_tree.d.ts', 'poisson_tree_raw.js', 'poisson_tree_raw.d.ts', 'poisson_tree_bg.wasm'];
for (const f of PKG) cpSync(`pkg/${f}`, `dist/pkg/${f}`);
for (const f of readdirSync('npm')) cpSync(`npm/${f}`, `dist/${f}`);
// Each element entry ships as one module: npm/element.js (the hero) and npm/explain.js (the
// explainer's figures), each with the www/js modules it imports, bundled by rollup (the
// sampler's pkg/ files stay separate, so a page that imports both, or "poisson-tree" too,
// shares one wasm instance), then minified. One file gzips smaller than its modules apart, and
// costs one request instead of several. A page with the hero loads none of the figures' code.
cpSync('www/js', 'dist/js', { recursive: true });
for (const entry of ['element', 'explain']) {
  const bundle = await rollup({ input: `dist/${entry}.js`, external: (id) => id.includes('/pkg/'), onwarn: (w) => { throw new Error(w.message); } });
  await bundle.write({ file: `dist/${entry}.js`, format: 'es' });
  await bundle.close();
  execFileSync(process.execPath, ['node_modules/terser/bin/terser', `dist/${entry}.js`, '--module', '--compress', '--mangle', '-o', `dist/${entry}.js`]);
}
rmSync('dist/js', { recursive: true });
cpSync('LICENSE', 'dist/LICENSE');
const pkg = {
  name: root.name,
  version: root.version,
  description: root.description,
  license: root.license,
  type: 'module',
  engines: root.engines,
  keywords: ['poisson-disc', 'blue-noise', 'bridson', 'sampling', 'wasm', 'custom-element', 'canvas'],
  main: './index.js',
  types: './index.d.ts',
  exports: {
    '.': { types: './index.d.ts', default: './index.js' },
    './element': { types: './element.d.ts', default: './element.js' },
    './explain': { types: './explain.d.ts', default: './explain.js' },
    './poisson_tree_bg.wasm': './pkg/poisson_tree_bg.wasm',
    './package.json': './package.json',
  },
  // Importing an element entry registers its custom elements; nothing else has side effects.
  sideEffects: ['./element.js', './explain.js'],
  files: ['index.js', 'index.d.ts', 'element.js', 'element.d.ts', 'explain.js', 'explain.d.ts', ...PKG.map((f) => `pkg/${f}`)],
};
writeFileSync('dist/package.json', JSON.stringify(pkg, null, 2) + '\n');
const out = execFileSync('npm', ['pack', './dist', '--pack-destination', '.', '--json'], { encoding: 'utf8' });
const [{ filename, files, size }] = JSON.parse(out);
console.log(`${filename}: ${files.length} files, ${(size / 1024).toFixed(1)} KB packed`);
