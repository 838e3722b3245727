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
// The element entry ships as one module: npm/element.js and the www/js modules it imports,
// bundled by rollup (the sampler's pkg/ files stay separate, so a page that also imports
// "poisson-tree" shares one wasm instance), then minified. One file gzips 1.3 KB smaller
// than the seven modules apart, and costs one request instead of seven.
cpSync('www/js', 'dist/js', { recursive: true });
const bundle = await rollup({ input: 'dist/element.js', external: (id) => id.includes('/pkg/'), onwarn: (w) => { throw new Error(w.message); } });
await bundle.write({ file: 'dist/element.js', format: 'es' });
await bundle.close();
rmSync('dist/js', { recursive: true });
execFileSync(process.execPath, ['node_modules/terser/bin/terser', 'dist/element.js', '--module', '--compress', '--mangle', '-o', 'dist/element.js']);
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
    './poisson_tree_bg.wasm': './pkg/poisson_tree_bg.wasm',
    './package.json': './package.json',
  },
  // Importing the element entry registers the custom elements; nothing else has side effects.
  sideEffects: ['./element.js'],
  files: ['index.js', 'index.d.ts', 'element.js', 'element.d.ts', ...PKG.map((f) => `pkg/${f}`)],
};
writeFileSync('dist/package.json', JSON.stringify(pkg, null, 2) + '\n');
const out = execFileSync('npm', ['pack', './dist', '--pack-destination', '.', '--json'], { encoding: 'utf8' });
const [{ filename, files, size }] = JSON.parse(out);
console.log(`${filename}: ${files.length} files, ${(size / 1024).toFixed(1)} KB packed`);
