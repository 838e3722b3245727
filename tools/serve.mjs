// A small static server for the widgets: the pages of www/ at /, the JS sources of js/ at /js/ and
// the wasm build at /pkg/, on 127.0.0.1.
// `node tools/serve.mjs [--port 8080]`; port 0 picks a free one. Also imported by the tests.
import { createServer } from 'node:http';
import { readFile, stat } from 'node:fs/promises';
import { extname, join, normalize, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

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
      if (file && (await stat(file)).isDirectory()) file = join(file, 'index.html');
      const body = await readFile(file);
      res.writeHead(200, {
        'content-type': TYPES[extname(file)] ?? 'application/octet-stream',
        ...(csp && { 'content-security-policy': csp }),
        'cache-control': 'no-store',
      });
      res.end(body);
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
