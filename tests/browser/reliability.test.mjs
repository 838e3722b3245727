// Long-running and hostile use of <poisson-tree>: the soak, many instances, create/remove churn,
// attributes as data, and a request past the grid cap, all in headless Chromium.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { start, open } from './helpers.mjs';

let env;
before(async () => (env = await start()));
after(async () => env?.close());

/**
 * wasm linear memory, and what the page's JS keeps: the bytes of a heap snapshot's V8 objects
 * (the snapshot collects garbage first), compiled code left out. V8 compiles, optimizes and
 * drops the code of hot functions as it runs, the harness's too: a cache bounded by the
 * functions there are, whose size rose and fell from round to round by more than the 5 % a
 * leak is judged by, while every object a leak is made of (closures, objects, arrays, strings,
 * listeners' wrappers, the DOM's JS side) stayed flat (docs/reliability.md). `by`: bytes per
 * constructor, to name what grew.
 */
async function memory(page) {
  const cdp = await page.context().newCDPSession(page);
  const chunks = [];
  cdp.on('HeapProfiler.addHeapSnapshotChunk', ({ chunk }) => chunks.push(chunk));
  await cdp.send('HeapProfiler.takeHeapSnapshot', { reportProgress: false });
  await cdp.detach();
  const { snapshot: { meta }, nodes, strings } = JSON.parse(chunks.join(''));
  const f = meta.node_fields, [type, name, size] = ['type', 'name', 'self_size'].map((k) => f.indexOf(k));
  // 'code': bytecode, feedback, optimized code and their metadata; 'native': Blink's own objects,
  // never part of the JS heap's figure.
  const skip = new Set(['code', 'native'].map((t) => meta.node_types[0].indexOf(t)));
  const by = new Map();
  let heap = 0;
  for (let i = 0; i < nodes.length; i += f.length) {
    if (skip.has(nodes[i + type])) continue;
    heap += nodes[i + size];
    const k = `${meta.node_types[0][nodes[i + type]]} ${strings[nodes[i + name]].replace(/ @\d+$/, '').slice(0, 60)}`;
    by.set(k, (by.get(k) ?? 0) + nodes[i + size]);
  }
  const wasm = await page.evaluate(async () => (await import('/js/core/load.js')).wasmMemoryBytes());
  return { wasm, heap, by };
}

/** The constructors that grew most from `a` to `b` (memory()'s readings), for a failure's message. */
const grew = (a, b) => [...b.by].map(([k, v]) => [k, v - (a.by.get(k) ?? 0)]).sort((x, y) => y[1] - x[1]).slice(0, 5).map(([k, d]) => `${k} +${d} B`).join(', ');

const within = (a, b, pct) => b <= a * (1 + pct / 100);

test('soak: 50 fast loop cycles, 200 resizes, 1000 clicks; memory flat after warm-up', { timeout: 240000 }, async (t) => {
  const { page, problems, context } = await open(env, 'index.html', { viewport: { width: 800, height: 450 }, source: true });
  await page.waitForFunction(() => document.querySelector('poisson-tree')?.sampler);
  await page.evaluate(() => {
    const el = document.querySelector('poisson-tree');
    el.setAttribute('speed', '500000');
    el.setAttribute('hold', '0');
    el.setAttribute('loop', '');
  });
  const resize = (i) => page.evaluate((i) => {
    const el = document.querySelector('poisson-tree');
    el.style.position = 'fixed';
    el.style.width = `${400 + ((i * 37) % 400)}px`;
    el.style.height = `${250 + ((i * 53) % 200)}px`;
  }, i);
  let seed = 12345;
  const rnd = () => ((seed = (seed * 1103515245 + 12345) % 2 ** 31) / 2 ** 31);
  // Real pointer clicks through Chromium's input pipeline (what page.mouse.click sends: a move, a
  // press, a release), five at a time: the page takes a batch a frame, where page.mouse.click's
  // round trip per event took about three frames a click (500 clicks were 28 s of a 64 s soak).
  const cdp = await context.newCDPSession(page);
  const clicksAt = (points) => Promise.all(points.flatMap(([x, y]) => ['mouseMoved', 'mousePressed', 'mouseReleased']
    .map((type) => cdp.send('Input.dispatchMouseEvent', { type, x, y, button: type === 'mouseMoved' ? 'none' : 'left', clickCount: type === 'mouseMoved' ? 0 : 1 }))));
  const clicked = () => page.evaluate(() => window.__clicks);
  await page.evaluate(() => { window.__clicks = 0; document.querySelector('poisson-tree').addEventListener('click', () => window.__clicks++); });
  /** The mixed workload: `resizes` re-lays, `clicks` real pointer clicks, then back to full size. */
  const work = async (resizes, clicks) => {
    for (let i = 0; i < resizes; i++) {
      await resize(i);
      if (i % 20 === 0) await page.waitForTimeout(30);
    }
    await page.waitForTimeout(100);
    // On the canvas, left of the Pause button (top right): a click there would pause the loop.
    const before = await clicked();
    for (let i = 0; i < clicks; i += 5) await clicksAt(Array.from({ length: Math.min(5, clicks - i) }, () => [5 + rnd() * 300, 5 + rnd() * 240]));
    assert.equal(await clicked() - before, clicks, 'every click reached the element');
    await page.evaluate(() => { const el = document.querySelector('poisson-tree'); el.style.width = '800px'; el.style.height = '450px'; });
  };
  // Warm-up runs the same mix as the measured phase (loop cycles, re-layouts, clicks), so the
  // allocator's pools, Chromium's one-time caches and each path's first objects are in place:
  // what this compares is round two against round one, where a leak would show as growth.
  await page.waitForFunction(() => document.querySelector('poisson-tree').cycles >= 3, null, { timeout: 30000 });
  await work(100, 500);
  const cyclesAtWarm = await page.evaluate(() => document.querySelector('poisson-tree').cycles);
  await page.waitForFunction((c) => document.querySelector('poisson-tree').cycles >= c + 2, cyclesAtWarm, { timeout: 30000 });
  const warm = await memory(page);
  await page.waitForFunction(() => document.querySelector('poisson-tree').cycles >= 50, null, { timeout: 120000, polling: 250 });
  await work(100, 500);
  const cyclesAtEnd = await page.evaluate(() => document.querySelector('poisson-tree').cycles);
  await page.waitForFunction((c) => document.querySelector('poisson-tree').cycles >= c + 2, cyclesAtEnd, { timeout: 60000, polling: 250 });
  const end = await memory(page);
  t.diagnostic(`wasm ${warm.wasm} -> ${end.wasm} B, JS heap ${warm.heap} -> ${end.heap} B`);
  assert.ok(within(warm.wasm, end.wasm, 5), `wasm memory ${warm.wasm} -> ${end.wasm}`);
  assert.ok(within(warm.heap, end.heap, 5), `JS heap ${warm.heap} -> ${end.heap}; grew most: ${grew(warm, end)}`);
  assert.deepEqual(problems, []);
  await context.close();
});

test('several instances share a page and grow independently', async () => {
  const { page, problems, context } = await open(env, 'index.html');
  await page.evaluate(() => {
    for (let i = 0; i < 4; i++) {
      const el = document.createElement('poisson-tree');
      el.setAttribute('radius', String(5 + i));
      el.style.cssText = 'display:block;width:200px;height:120px';
      el.className = 'extra';
      document.body.append(el);
    }
  });
  await page.waitForFunction(() => [...document.querySelectorAll('poisson-tree.extra')].every((e) => e.sampler?.length > 10));
  const radii = await page.evaluate(() => [...document.querySelectorAll('poisson-tree.extra')].map((e) => e.sampler.radius));
  assert.deepEqual(radii, [5, 6, 7, 8]);
  assert.deepEqual(problems, []);
  await context.close();
});

test('creating and removing 200 elements leaves memory flat; a removed element stops and frees', { timeout: 120000 }, async (t) => {
  const { page, problems, context } = await open(env, 'index.html', { source: true });
  await page.waitForFunction(() => document.querySelector('poisson-tree')?.sampler);
  const churn = (n) => page.evaluate(async (n) => {
    for (let i = 0; i < n; i++) {
      const el = document.createElement('poisson-tree');
      el.style.cssText = 'display:block;width:300px;height:200px';
      document.body.append(el);
      await new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok)));
      el.remove();
    }
  }, n);
  await churn(100); // warm-up: the allocator settles within the first hundred
  const warm = await memory(page);
  await churn(200);
  const end = await memory(page);
  t.diagnostic(`wasm ${warm.wasm} -> ${end.wasm} B, JS heap ${warm.heap} -> ${end.heap} B`);
  assert.ok(within(warm.wasm, end.wasm, 5), `wasm memory ${warm.wasm} -> ${end.wasm}`);
  assert.ok(within(warm.heap, end.heap, 5), `JS heap ${warm.heap} -> ${end.heap}; grew most: ${grew(warm, end)}`);
  const stopped = await page.evaluate(async () => {
    const el = document.createElement('poisson-tree');
    el.style.cssText = 'display:block;width:300px;height:200px';
    document.body.append(el);
    await new Promise((ok) => setTimeout(ok, 300));
    el.frameStats = [];
    el.remove();
    await new Promise((ok) => setTimeout(ok, 300));
    return { frames: el.frameStats.length, sampler: el.sampler };
  });
  assert.deepEqual(stopped, { frames: 0, sampler: null });
  assert.deepEqual(problems, []);
  await context.close();
});

test('attributes are data: markup and script in values change nothing but a warning', async () => {
  const { page, problems, context } = await open(env, 'index.html');
  await page.waitForFunction(() => document.querySelector('poisson-tree')?.sampler);
  const result = await page.evaluate(async () => {
    window.__pwned = false;
    const el = document.querySelector('poisson-tree');
    const evil = ['<img src=x onerror="window.__pwned=true">', '"><script>window.__pwned=true</script>', 'javascript:window.__pwned=true', '${window.__pwned=true}'];
    for (const v of evil) for (const a of ['palette', 'background', 'radius', 'scheme', 'seed', 'hint', 'colours']) el.setAttribute(a, v);
    await new Promise((ok) => setTimeout(ok, 200));
    // The shadow tree is still exactly the element's own: a layer holding the canvas, the
    // keyboard's cursor mark, the tap hint (its text set as text), the Pause button and the live
    // region, nothing more.
    const all = [...el.shadowRoot.querySelectorAll('*')].map((e) => e.localName);
    return { pwned: window.__pwned, all };
  });
  assert.deepEqual(result, { pwned: false, all: ['div', 'canvas', 'div', 'div', 'button', 'div'] });
  assert.deepEqual(problems, []);
  await context.close();
});

test('a canvas too large for the radius gets the documented error and the page stays alive', async () => {
  const { page, problems, context } = await open(env, 'index.html');
  await page.waitForFunction(() => document.querySelector('poisson-tree')?.sampler);
  const msg = await page.evaluate(async () => {
    const Sampler = await (await import('/js/core/load.js')).load();
    try { new Sampler({ width: 7680, height: 4320, radius: 2 }); return 'no error'; } catch (e) { return `${e.constructor.name}: ${e.message}`; }
  });
  assert.match(msg, /^Error: radius too small/);
  const alive = await page.evaluate(() => document.querySelector('poisson-tree').sampler.length > 0);
  assert.ok(alive);
  assert.deepEqual(problems, []);
  await context.close();
});
