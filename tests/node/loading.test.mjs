// Loading poisson-tree/slim's .wasm over HTTP (js/wasm.js), as a page does with init(url): the
// failures a server can cause. A local server on 127.0.0.1; its own file, so its own process
// (js/sampler.js is one module per process, and init() must run here first).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { createServer } from 'node:http';
import { readFileSync } from 'node:fs';
import { init, Sampler } from '../../js/slim.js';

const WASM = readFileSync(new URL('../../pkg/poisson_tree_bg.wasm', import.meta.url));
let server, base;
before(async () => {
  server = createServer((req, res) => {
    if (req.url === '/plain/poisson_tree_bg.wasm') res.writeHead(200, { 'content-type': 'application/octet-stream' }).end(WASM);
    else res.writeHead(404, { 'content-type': 'text/html' }).end('<h1>Not Found</h1>');
  });
  await new Promise((r) => server.listen(0, '127.0.0.1', r));
  base = `http://127.0.0.1:${server.address().port}`;
});
after(() => server?.close());

test('slim: a 404 for the .wasm is an Error naming the status and the URL (was: a CompileError about magic bytes), and a later init() with a right URL still loads', async () => {
  const url = `${base}/missing/poisson_tree_bg.wasm`;
  await assert.rejects(init(url), (e) => {
    assert.ok(e instanceof Error && !(e instanceof WebAssembly.CompileError), `${e.name}: ${e.message}`);
    assert.match(e.message, /404/);
    assert.ok(e.message.includes(url), e.message);
    return true;
  });
  // Served without application/wasm (no streaming compile): it still works.
  await init(new URL(`${base}/plain/poisson_tree_bg.wasm`));
  const s = new Sampler({ width: 50, height: 50, radius: 4, seed: 1 });
  s.fill();
  assert.ok(s.length > 40, `${s.length} points`);
  s.free();
});
