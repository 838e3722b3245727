// The packed tarball, as users meet it: installed in a scratch folder, never the source tree.
// 1. node 20 imports the sampler; 2. tsc accepts a typed consumer; 3. a plain HTML page with no
// bundler renders the element in Chromium; 4. a Vite 7 build of a page renders it too.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { cpSync, mkdtempSync, readdirSync, readFileSync, rmSync, writeFileSync, mkdirSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { serve } from '../../tools/serve.mjs';
import { FLAGS } from '../browser/helpers.mjs';

const repo = resolve(fileURLToPath(new URL('../..', import.meta.url)));
const tarball = readdirSync(repo).find((f) => /^poisson-tree-.*\.tgz$/.test(f));
let dir, browser;

before(async () => {
  assert.ok(tarball, 'run `make package` first (make test does)');
  dir = mkdtempSync(join(tmpdir(), 'poisson-tree-consumer-'));
  writeFileSync(join(dir, 'package.json'), JSON.stringify({ name: 'consumer', private: true, type: 'module' }));
  execFileSync('npm', ['install', '--no-audit', '--no-fund', '--offline', join(repo, tarball)], { cwd: dir, stdio: 'pipe' });
  browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: FLAGS });
});
after(async () => {
  await browser?.close();
  if (dir) rmSync(dir, { recursive: true, force: true });
});

/** Load `path` from a server over `root`; the element must render with a clean console. */
async function renders(root, path) {
  const { server, url } = await serve({ port: 0, dirs: [['/', root]] });
  const page = await browser.newPage({ viewport: { width: 600, height: 400 } });
  const problems = [];
  page.on('console', (m) => m.type() === 'error' && problems.push(m.text()));
  page.on('pageerror', (e) => problems.push(e.message));
  page.on('request', (r) => !r.url().startsWith(url) && !r.url().startsWith('data:') && problems.push(`external: ${r.url()}`));
  try {
    await page.goto(url + path);
    await page.waitForFunction(() => document.querySelector('poisson-tree')?.sampler?.length > 20, null, { timeout: 15000 });
    const drawn = await page.evaluate(() => {
      const c = document.querySelector('poisson-tree').shadowRoot.querySelector('canvas');
      const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
      let n = 0;
      for (let i = 0; i < d.length; i += 4) if (d[i] + d[i + 1] + d[i + 2] > 120) n++;
      return n;
    });
    assert.ok(drawn > 50, `only ${drawn} pixels drawn`);
    assert.deepEqual(problems, []);
  } finally {
    await page.close();
    await new Promise((ok) => server.close(ok));
  }
}

/** The ```js blocks of a Markdown file under `heading` (a `## ` section), in order. */
function jsBlocks(file, heading) {
  const md = readFileSync(join(repo, file), 'utf8');
  const section = md.split(/^## /m).find((p) => p.startsWith(heading + '\n'));
  assert.ok(section, `${file} has no "## ${heading}"`);
  return [...section.matchAll(/```js\n([\s\S]*?)```/g)].map((m) => m[1]);
}

test('the README\'s JavaScript example runs as pasted, against the installed tarball', () => {
  const [block] = jsBlocks('README.md', 'From JavaScript');
  writeFileSync(join(dir, 'readme.mjs'), block);
  const out = execFileSync(process.execPath, ['readme.mjs'], { cwd: dir, encoding: 'utf8' });
  const [points, tree] = out.match(/\d+/g).map(Number);
  assert.ok(points > 1000 && tree > 1000, out);
});

test('server-side import: "poisson-tree/element", "poisson-tree/explain" and "poisson-tree" load in node with no DOM (was: HTMLElement is not defined)', () => {
  // What Next.js, Astro and SvelteKit do when they render a page that imports the element.
  writeFileSync(join(dir, 'ssr.mjs'), `
    const el = await import('poisson-tree/element');
    const figures = await import('poisson-tree/explain');
    const core = await import('poisson-tree');
    el.define(); // registers nothing here, and does not throw
    figures.define();
    console.log([typeof el.PoissonTreeElement, typeof figures.BridsonSteps, typeof core.Sampler, typeof globalThis.customElements].join(' '));
  `);
  const out = execFileSync(process.execPath, ['ssr.mjs'], { cwd: dir, encoding: 'utf8' });
  assert.equal(out.trim(), 'function function function undefined');
});

test('node 20: import { Sampler, initSync } from "poisson-tree"', () => {
  writeFileSync(join(dir, 'node.mjs'), `
    import { readFileSync } from 'node:fs';
    import { fileURLToPath } from 'node:url';
    import { initSync, Sampler, snapshot } from 'poisson-tree';
    initSync({ module: readFileSync(fileURLToPath(import.meta.resolve('poisson-tree/poisson_tree_bg.wasm'))) });
    const s = new Sampler({ width: 200, height: 100, radius: 5, seed: 3 });
    const n = s.fill();
    const { positions: P, parents } = snapshot(s);
    let bad = 0;
    for (let i = 0; i < s.length; i++) for (let j = i + 1; j < s.length; j++)
      if ((P[2*i] - P[2*j]) ** 2 + (P[2*i+1] - P[2*j+1]) ** 2 < 25) bad++;
    let err = ''; try { new Sampler({ width: 'x', height: 1, radius: 1 }); } catch (e) { err = e.message; }
    console.log(JSON.stringify({ n, length: s.length, seeds: [...parents].filter((p) => p < 0).length, bad, err }));`);
  const out = JSON.parse(execFileSync(process.execPath, ['node.mjs'], { cwd: dir, encoding: 'utf8' }));
  assert.equal(out.length, out.n, "fill() counts the automatic first seed too");
  assert.ok(out.n > 200);
  assert.equal(out.seeds, 1);
  assert.equal(out.bad, 0);
  assert.match(out.err, /width/);
});

test('tsc --noEmit accepts a typed consumer', () => {
  for (const f of ['consumer.ts', 'tsconfig.json']) cpSync(join(repo, 'tests/package', f), join(dir, f));
  execFileSync(process.execPath, [join(repo, 'node_modules/typescript/bin/tsc'), '-p', dir], { cwd: dir, stdio: 'pipe' });
  writeFileSync(join(dir, 'bad.ts'), `import { Sampler } from 'poisson-tree';\nconst s: string = new Sampler({ width: 1, height: 1, radius: 1 }).positions;\n`);
  assert.throws(() => execFileSync(process.execPath, [join(repo, 'node_modules/typescript/bin/tsc'), '--noEmit', '--strict', '--moduleResolution', 'bundler', '--module', 'es2022', '--target', 'es2022', 'bad.ts'], { cwd: dir, stdio: 'pipe' }), 'the types must reject a wrong use');
});

test('a plain HTML page with no bundler renders the element', async () => {
  // Sized by a stylesheet: the served pages forbid inline styles (style-src 'self').
  writeFileSync(join(dir, 'plain.css'), 'poisson-tree { display: block; height: 300px; }\n');
  writeFileSync(join(dir, 'plain.html'), `<!doctype html><link rel="icon" href="data:,"><link rel="stylesheet" href="plain.css">
    <script type="module" src="/node_modules/poisson-tree/element.js"></script>
    <poisson-tree radius="6"></poisson-tree>`);
  await renders(dir, 'plain.html');
});

test('a plain page with "poisson-tree/explain" draws a figure, and loads none of it with the hero alone', async () => {
  writeFileSync(join(dir, 'figures.css'), 'pt-random-vs-poisson { display: block; height: 300px; }\n');
  writeFileSync(join(dir, 'figures.html'), `<!doctype html><link rel="icon" href="data:,"><link rel="stylesheet" href="figures.css">
    <script type="module" src="/node_modules/poisson-tree/explain.js"></script>
    <pt-random-vs-poisson></pt-random-vs-poisson>`);
  const { server, url } = await serve({ port: 0, dirs: [['/', dir]] });
  const page = await browser.newPage({ viewport: { width: 600, height: 400 } });
  const problems = [];
  page.on('pageerror', (e) => problems.push(e.message));
  page.on('console', (m) => m.type() === 'error' && problems.push(m.text()));
  try {
    await page.goto(url + '/figures.html');
    await page.waitForFunction(() => document.querySelector('pt-random-vs-poisson')?.counts?.poisson > 50, null, { timeout: 15000 });
    assert.deepEqual(problems, []);
    // The hero's entry does not contain the figures.
    const hero = readFileSync(join(dir, 'node_modules/poisson-tree/element.js'), 'utf8');
    assert.ok(!hero.includes('pt-bridson-steps') && !hero.includes('pt-voronoi'), 'the figures are bundled into the hero entry');
  } finally {
    await page.close();
    await new Promise((ok) => server.close(ok));
  }
});

test('a Vite 7 build of a page that imports "poisson-tree/element" renders it', async () => {
  const app = join(dir, 'app');
  mkdirSync(app);
  writeFileSync(join(app, 'index.html'), `<!doctype html><link rel="icon" href="data:,">
    <script type="module" src="./main.js"></script>
    <poisson-tree radius="6"></poisson-tree>`);
  writeFileSync(join(app, 'style.css'), 'poisson-tree { display: block; height: 300px; }\n');
  writeFileSync(join(app, 'main.js'), `import './style.css';\nimport 'poisson-tree/element';\n`);
  execFileSync(process.execPath, [join(repo, 'node_modules/vite/bin/vite.js'), 'build', '--logLevel', 'warn'], { cwd: app, stdio: 'pipe' });
  const built = readdirSync(join(app, 'dist/assets'));
  assert.ok(built.some((f) => f.endsWith('.wasm')), `no .wasm emitted: ${built}`);
  await renders(join(app, 'dist'), 'index.html');
});
