// `make package`: stage dist/ (the npm package: js/ and pkg/ side by side, as the element's
// imports expect) and `npm pack` it into poisson-tree-<version>.tgz at the repository root.
import { cpSync, mkdirSync, readFileSync, rmSync, writeFileSync, readdirSync } from 'node:fs';
import { execFileSync } from 'node:child_process';

const root = JSON.parse(readFileSync('package.json', 'utf8'));
rmSync('dist', { recursive: true, force: true });
mkdirSync('dist/pkg', { recursive: true });
for (const f of ['poisson_tree.js', 'poisson_tree.d.ts', 'poisson_tree_bg.wasm', 'poisson_tree_bg.wasm.d.ts']) cpSync(`pkg/${f}`, `dist/pkg/${f}`);
cpSync('www/js', 'dist/js', { recursive: true });
// Ship the element modules minified (the readable source is in the repository's www/js).
for (const f of readdirSync('dist/js')) {
  execFileSync(process.execPath, ['node_modules/terser/bin/terser', `dist/js/${f}`, '--module', '--compress', '--mangle', '-o', `dist/js/${f}`]);
}
for (const f of readdirSync('npm')) cpSync(`npm/${f}`, `dist/${f}`);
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
  sideEffects: ['./element.js', './js/poisson-tree.js', './js/explain.js'],
  files: ['index.js', 'index.d.ts', 'element.js', 'element.d.ts', 'js/', 'pkg/poisson_tree.js', 'pkg/poisson_tree.d.ts', 'pkg/poisson_tree_bg.wasm', 'pkg/poisson_tree_bg.wasm.d.ts'],
};
writeFileSync('dist/package.json', JSON.stringify(pkg, null, 2) + '\n');
const out = execFileSync('npm', ['pack', './dist', '--pack-destination', '.', '--json'], { encoding: 'utf8' });
const [{ filename, files, size }] = JSON.parse(out);
console.log(`${filename}: ${files.length} files, ${(size / 1024).toFixed(1)} KB packed`);
