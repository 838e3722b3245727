// `make package`: the npm package staged in dist/ from the sources in js/ and the build in pkg/,
// then `npm pack`ed into poisson-tree-<version>.tgz at the repository root.
//
// Each entry ships as one minified module, bundled by rollup:
//   index.js    js/index.js: the sampler with the wasm inlined (zero configuration)
//   slim.js     js/slim.js: the sampler, poisson_tree_bg.wasm beside it
//   variable.js js/variable.js: the sampler with the variable radius (`radii`), its own wasm inlined
//   element.js  js/element.js: the hero element     } both import ./index.js, so a page with
//   explain.js  js/explain.js: the nine figures      } either, both and "poisson-tree" has one wasm
//               (the hero imports ./variable.js, the shape-capable sampler, only when it has a shape)
//   stipple.js  js/stipple.js: <pt-stipple>, importing ./variable.js
//   worker.js   js/worker.js: fillInWorker(), which starts fill-worker.js (js/fill-worker.js,
//               importing ./index.js) by the URL beside it
//   pds.js      js/pds.js: the poisson-disk-sampling drop-in, its own wasm (with the 3-D box) inlined
//   f2d.js      js/f2d.js: the fast-2d-poisson-disk-sampling drop-in, importing ./index.js (its wasm path)
// One file gzips smaller than its modules apart and costs one request. Each has its source map
// beside it (entry.js.map, the sources inside, the inlined wasm's text left out).
import { cpSync, mkdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { execFileSync } from 'node:child_process';
import { resolve } from 'node:path';
import { rollup } from 'rollup';
import { minify } from 'terser';

const root = JSON.parse(readFileSync('package.json', 'utf8'));
const REPO = readFileSync('Cargo.toml', 'utf8').match(/^repository = "(.*)"$/m)?.[1];
if (!REPO) throw new Error('Cargo.toml has no repository = "..." line');
const INDEX = resolve('js/index.js');
rmSync('dist', { recursive: true, force: true });
mkdirSync('dist');

// In the source tree the .wasm is in ../pkg/; in the package, beside slim.js. The literal stays a
// literal, so bundlers still see `new URL('./x.wasm', import.meta.url)` and copy the file.
const wasmBeside = {
  name: 'wasm-beside',
  transform(code, id) {
    if (!id.endsWith('/js/slim.js')) return null;
    const out = code.replace("'../pkg/poisson_tree_bg.wasm'", "'./poisson_tree_bg.wasm'");
    if (out === code) this.error('js/slim.js no longer names ../pkg/poisson_tree_bg.wasm');
    return { code: out, map: null };
  },
};

const VARIABLE = resolve('js/variable.js');
// The element entries import a sampler entry, kept a separate file: ./index.js, or for
// pt-stipple (radii) ./variable.js. (The figures' default loader imports ./index.js dynamically;
// in stipple's bundle that import names ./variable.js, a superset, so the entry names one file.
// pt-stipple loads ./variable.js itself and never calls the default.)
const SHARED = { element: [INDEX, VARIABLE], explain: [INDEX, VARIABLE], stipple: [VARIABLE, INDEX], 'fill-worker': [INDEX], f2d: [INDEX] };
const PATHS = { stipple: { [INDEX]: './variable.js', [VARIABLE]: './variable.js' } };
const ENTRIES = ['index', 'slim', 'variable', 'element', 'explain', 'stipple', 'worker', 'fill-worker', 'pds', 'f2d'];
for (const entry of ENTRIES) {
  const bundle = await rollup({
    input: `js/${entry}.js`,
    external: SHARED[entry] ?? [],
    plugins: [wasmBeside],
    onwarn: (w) => { throw new Error(w.message); },
  });
  // Source maps, sources named as in the repository (js/sampler.js, resolving beside the package's
  // files): a stack trace under `node --enable-source-maps` or in devtools names the source line.
  const { output: [chunk] } = await bundle.generate({
    format: 'es', sourcemap: true, paths: PATHS[entry] ?? { [INDEX]: './index.js', [VARIABLE]: './variable.js' },
  });
  await bundle.close();
  // ascii_only: the inlined wasm's \xNN escapes stay escapes (js/index.js says why).
  // keep_classnames: a user's console shows a `Sampler`, and `Sampler()` without `new` names it
  // (mangled, both said `X`).
  const { code, map } = await minify(chunk.code, {
    module: true, compress: { passes: 2 }, mangle: true, keep_classnames: true, format: { ascii_only: true },
    sourceMap: { content: chunk.map, url: `${entry}.js.map`, includeSources: true },
  });
  writeFileSync(`dist/${entry}.js`, code);
  // The inlined wasm's text is no source anyone reads: its name stays, its 40 KB do not.
  const m = JSON.parse(map);
  m.sourcesContent = m.sources.map((f, i) => (f.startsWith('pkg/') ? null : m.sourcesContent[i]));
  writeFileSync(`dist/${entry}.js.map`, JSON.stringify(m));
}
// The drop-ins' types are .d.cts: `export =`, as the peers' @types have it (js/pds.d.cts says why).
const TYPES = ['index.d.ts', 'slim.d.ts', 'variable.d.ts', 'stipple.d.ts', 'sampler.d.ts', 'arrays.d.ts', 'element.d.ts', 'frameworks.d.ts', 'explain.d.ts', 'worker.d.ts', 'pds.d.cts', 'f2d.d.cts'];
for (const f of [...TYPES, 'README.md']) cpSync(`js/${f}`, `dist/${f}`);
cpSync('pkg/poisson_tree_bg.wasm', 'dist/poisson_tree_bg.wasm');
cpSync('LICENSE', 'dist/LICENSE');
const entry = (name, types = `${name}.d.ts`) => ({ types: `./${types}`, default: `./${name}.js` });
const pkg = {
  name: root.name,
  version: root.version,
  description: root.description,
  license: root.license,
  type: 'module',
  engines: root.engines,
  // The repository is the crate's (Cargo.toml `repository`): one address for both front doors.
  repository: { type: 'git', url: `git+${REPO}.git` },
  homepage: `${REPO}#readme`,
  bugs: { url: `${REPO}/issues` },
  keywords: ['poisson-disc', 'poisson-disk-sampling', 'blue-noise', 'bridson', 'sampling', 'wasm', 'custom-element', 'canvas'],
  main: './index.js',
  types: './index.d.ts',
  exports: {
    '.': entry('index'),
    './slim': entry('slim'),
    './variable': entry('variable'),
    './element': entry('element'),
    './explain': entry('explain'),
    './stipple': entry('stipple'),
    './worker': entry('worker'),
    './pds': entry('pds', 'pds.d.cts'),
    './f2d': entry('f2d', 'f2d.d.cts'),
    './poisson_tree_bg.wasm': './poisson_tree_bg.wasm',
    './package.json': './package.json',
  },
  // The same types for TypeScript's node10 resolution (`"module": "commonjs"` implies it), which
  // reads no `exports`: without this, `import PDS = require('poisson-tree/pds')` was TS7016
  // there, where @types/poisson-disk-sampling resolves.
  typesVersions: { '*': Object.fromEntries(['slim', 'variable', 'element', 'explain', 'stipple', 'worker', 'pds', 'f2d'].map((e) => [e, [`./${e}.d.${/^(pds|f2d)$/.test(e) ? 'cts' : 'ts'}`]])) },
  // Importing an element entry registers its custom elements, and fill-worker.js is a worker's
  // script; nothing else has side effects.
  sideEffects: ['./element.js', './explain.js', './stipple.js', './fill-worker.js'],
  files: [...ENTRIES.flatMap((e) => [`${e}.js`, `${e}.js.map`]), 'poisson_tree_bg.wasm', ...TYPES],
};
writeFileSync('dist/package.json', JSON.stringify(pkg, null, 2) + '\n');
const out = execFileSync('npm', ['pack', './dist', '--pack-destination', '.', '--json'], { encoding: 'utf8' });
const [{ filename, files, size }] = JSON.parse(out);
console.log(`${filename}: ${files.length} files, ${(size / 1024).toFixed(1)} KB packed`);
