// A small static server for the widgets: the pages of www/ at /, the JS sources of js/ at /js/,
// the wasm build at /pkg/, and the pages' bundles at /pages/, on 127.0.0.1, gzipped for a
// browser that asks (as a real host would serve them).
// `node tools/serve.mjs [--port 8080]`; port 0 picks a free one. Also imported by the tests.
//
// The pages load what a site using the package would: minified bundles of the same sources,
// built here with esbuild (rebuilt when a source changes). pages/hero.js is js/element.js in
// one file, the sampler and its wasm included: one request (each further module level cost the
// hero page a 562 ms round trip on Fast 3G, bench/pages.mjs). pages/explain.js is
// www/figures.js, which loads each figure's code as it nears the viewport; the sampler is a
// chunk of its own, loaded when the first figure connects. pages/stipple.js is js/stipple.js
// alone, with the variable sampler (as the package ships it): until "poisson-tree/variable"
// is the main entry, the two samplers must not share a module. pages/variable.js is that sampler
// for a shape (the hero's text, mask, mask-polygon; the shape figure), imported only then.
import { createServer } from 'node:http';
import { readFile, stat } from 'node:fs/promises';
import { statSync } from 'node:fs';
import { extname, join, normalize, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { gzipSync } from 'node:zlib';

const root = resolve(fileURLToPath(new URL('..', import.meta.url)));
const TYPES = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.wasm': 'application/wasm',
  '.css': 'text/css; charset=utf-8',
  '.png': 'image/png',
  '.json': 'application/json',
  '.ts': 'text/plain; charset=utf-8',
};
// The strict policy the hero promises to run under; every page gets it.
export const CSP = "default-src 'self'; script-src 'self' 'wasm-unsafe-eval'; style-src 'self'; img-src 'self' data:";


/** figures.js's import of ./stipple.js is the other bundle, at run time. */
const stippleApart = { name: 'stipple-apart', setup: (b) => b.onResolve({ filter: /^\.\/stipple\.js$/ }, () => ({ path: './stipple.js', external: true })) };
/**
 * load-shapes.js's dynamic import of the shape-capable sampler is pages/variable.js, fetched only
 * when a shape is shown: bundled in, it would put that sampler in the hero's one file (and share
 * the figures' sampler module, which must not be: see above).
 */
const variableApart = { name: 'variable-apart', setup: (b) => b.onResolve({ filter: /\/variable\.js$/ }, (a) => (a.importer.endsWith('load-shapes.js') ? { path: './variable.js', external: true } : undefined)) };
let bundles = null;

/** The pages' bundles: { files: Map(name -> bytes), inputs: [[path, mtime]] }, built if stale. */
async function pageBundles() {
  if (bundles && bundles.inputs.every(([f, t]) => { try { return statSync(f).mtimeMs === t; } catch { return false; } })) return bundles;
  const { build } = await import('esbuild');
  const common = { absWorkingDir: root, bundle: true, format: 'esm', minify: true, write: false, outdir: join(root, 'pages'), metafile: true, target: 'es2022', logLevel: 'silent' };
  const outs = await Promise.all([
    build({ ...common, entryPoints: { hero: join(root, 'js/element.js') }, plugins: [variableApart] }),
    build({ ...common, entryPoints: { explain: join(root, 'www/figures.js') }, splitting: true, chunkNames: 'chunk-[hash]', plugins: [stippleApart, variableApart] }),
    build({ ...common, entryPoints: { stipple: join(root, 'js/stipple.js') } }),
    build({ ...common, entryPoints: { variable: join(root, 'js/variable.js') } }),
  ]);
  const files = new Map(outs.flatMap((o) => o.outputFiles).map((f) => [f.path.slice(join(root, 'pages').length + 1), Buffer.from(f.contents)]));
  const inputs = [...new Set(outs.flatMap((o) => Object.keys(o.metafile.inputs)))].map((f) => [resolve(root, f), statSync(resolve(root, f)).mtimeMs]);
  // A page open before a source changed still asks for its own build's chunks (named by their
  // hashes) as its figures near the viewport: the last few builds' chunks stay served (was: 404).
  const chunks = new Map([...files].filter(([name]) => name.startsWith('chunk-')));
  const old = bundles ? [bundles.chunks, ...bundles.old].slice(0, KEPT_BUILDS) : [];
  bundles = { files, chunks, old, inputs, preload: firstFigure(outs[1].metafile) };
  return bundles;
}

/** How many builds before the last keep their chunks served. */
const KEPT_BUILDS = 4;

/** A bundle of pages/ by name: the last build's, or an earlier build's chunk. */
async function pageFile(name) {
  const b = await pageBundles();
  return b.files.get(name) ?? b.old.find((m) => m.has(name))?.get(name);
}

/**
 * The explainer's chunks its first figure needs (the figures' base, the figure's own, the
 * sampler and their imports): preloaded from the page's head, so a slow network fetches them
 * at once rather than one level of imports a round trip (four levels, about 0.6 s each on Fast
 * 3G). Names as pages/ serves them.
 */
function firstFigure(meta, figure = 'js/explain/random-vs-poisson.js') {
  const at = (entry) => Object.keys(meta.outputs).find((path) => meta.outputs[path].entryPoint === entry);
  // The page's script: its static imports (its dynamic ones are every figure). The figure: its
  // imports of both kinds (the dynamic one is the sampler, which its first frame waits for).
  const seen = new Set(), todo = [[at('www/figures.js'), false], [at(figure), true]];
  while (todo.length) {
    const [path, dynamic] = todo.pop();
    if (seen.has(path) || !meta.outputs[path]) continue;
    seen.add(path);
    for (const i of meta.outputs[path].imports) if (!i.external && (dynamic || i.kind === 'import-statement')) todo.push([i.path, dynamic]);
  }
  return [...seen].map((path) => path.split('/').pop()).filter((f) => f !== 'explain.js');
}

/** Map a URL path to a file: /pkg/* from pkg/, /js/* from js/, anything else from www/ (or `dirs` given). */
function locate(urlPath, dirs) {
  const clean = normalize(decodeURIComponent(urlPath.split('?')[0])).replace(/^(\.\.[/\\])+/, '');
  for (const [prefix, dir] of dirs) {
    if (clean.startsWith(prefix)) {
      const file = join(dir, clean.slice(prefix.length));
      if (file.startsWith(dir)) return file;
    }
  }
  return null;
}

/** Start serving; resolves to { server, url }. `csp`: the policy sent (null: none). */
export function serve({ port = 8080, dirs, csp = CSP } = {}) {
  const map = dirs ?? [
    ['/pkg/', join(root, 'pkg')],
    ['/js/', join(root, 'js')],
    ['/', join(root, 'www')],
  ];
  const server = createServer(async (req, res) => {
    let file = locate(req.url, map);
    try {
      let body;
      const page = !dirs && normalize(req.url.split('?')[0]).match(/^\/pages\/([\w-]+\.js)$/);
      if (page) {
        body = await pageFile(page[1]);
        if (!body) throw new Error('no such bundle');
        file = page[1];
      } else {
        if (file && (await stat(file)).isDirectory()) file = join(file, 'index.html');
        body = await readFile(file);
        if (!dirs && file === join(root, 'www/explain.html')) {
          const links = (await pageBundles()).preload.map((f) => `<link rel="modulepreload" href="pages/${f}">`).join('\n  ');
          body = Buffer.from(body.toString().replace('<script type="module" src="pages/explain.js">', `${links}\n  $&`));
        }
      }
      const type = TYPES[extname(file)] ?? 'application/octet-stream';
      // Scripts and wasm (what the pages' weight is), not the HTML a test may rewrite in flight.
      const gzip = /gzip/.test(req.headers['accept-encoding'] ?? '') && /javascript|wasm/.test(type);
      res.writeHead(200, {
        'content-type': type,
        ...(csp && { 'content-security-policy': csp }),
        ...(gzip && { 'content-encoding': 'gzip' }),
        'cache-control': 'no-store',
      });
      res.end(gzip ? gzipSync(body, { level: 9 }) : body);
    } catch {
      res.writeHead(404, { 'content-type': 'text/plain' });
      res.end('not found');
    }
  });
  return new Promise((ok) =>
    server.listen(port, '127.0.0.1', () => ok({ server, url: `http://127.0.0.1:${server.address().port}/` })),
  );
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const i = process.argv.indexOf('--port');
  const port = i > 0 ? Number(process.argv[i + 1]) : 8080;
  const { url } = await serve({ port });
  console.log(`poisson-tree demo: ${url}  (hero)  ${url}explain.html  (explainer)   Ctrl-C stops`);
}
