// <poisson-tree> in headless Chromium, on pages served from 127.0.0.1 under the strict CSP
// (script-src 'self' 'wasm-unsafe-eval'), which tools/serve.mjs sends with every page.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { start, open } from './helpers.mjs';

let env;
before(async () => (env = await start()));
after(async () => env?.close());

const hero = (page, fn, arg) => page.evaluate(([src, a]) => new Function('el', 'a', src)(document.querySelector('poisson-tree'), a), [fn, arg]);
const ready = (page) => page.waitForFunction(() => document.querySelector('poisson-tree')?.sampler?.length > 0);
const saturated = (page, timeout = 30000) => page.waitForFunction(() => document.querySelector('poisson-tree').state === 'saturated', null, { timeout });

/** Pixels of the element's canvas that differ from its background. */
const drawnPixels = (page) =>
  hero(page, `
    const c = el.shadowRoot.querySelector('canvas');
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    let n = 0;
    for (let i = 0; i < d.length; i += 4) if (Math.abs(d[i] - 13) + Math.abs(d[i + 1] - 17) + Math.abs(d[i + 2] - 23) > 30) n++;
    return n;`);

/** Count, near (x, y), pixels whose colour is (closest to) each palette entry. */
const coloursNear = (page, x, y, half) =>
  hero(page, `
    const [x, y, half] = a;
    const hex = (h) => [1, 3, 5].map((i) => parseInt(h.slice(i, i + 2), 16));
    const pal = el.palette.map(hex);
    const c = el.shadowRoot.querySelector('canvas');
    const d = c.getContext('2d').getImageData(x - half, y - half, 2 * half, 2 * half).data;
    const counts = pal.map(() => 0);
    for (let i = 0; i < d.length; i += 4) {
      // Only near-solid line pixels: each channel within 24 of a palette colour.
      pal.forEach((p, k) => { if (p.every((v, j) => Math.abs(v - d[i + j]) < 24)) counts[k]++; });
    }
    return counts;`, [x, y, half]);

/** No two parent->child edges cross: brute force over a hash grid, from the sampler's state. */
const crossings = (page) =>
  hero(page, `
    const s = el.sampler, P = s.positions, par = s.parents, n = s.length, cell = 4 * s.radius;
    const key = (i) => Math.floor(P[2 * i] / cell) + ',' + Math.floor(P[2 * i + 1] / cell);
    const grid = new Map();
    for (let i = 0; i < n; i++) { const k = key(i); if (!grid.has(k)) grid.set(k, []); grid.get(k).push(i); }
    const o = (a, b, c) => (P[2*b] - P[2*a]) * (P[2*c+1] - P[2*a+1]) - (P[2*b+1] - P[2*a+1]) * (P[2*c] - P[2*a]);
    const cross = (a, b, c, d) => { const d1 = o(a, b, c), d2 = o(a, b, d), d3 = o(c, d, a), d4 = o(c, d, b);
      return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)); };
    let found = 0, edges = 0;
    for (let i = 0; i < n; i++) {
      if (par[i] < 0) continue;
      edges++;
      const cx = Math.floor(P[2 * i] / cell), cy = Math.floor(P[2 * i + 1] / cell);
      for (let dx = -1; dx <= 1; dx++) for (let dy = -1; dy <= 1; dy++)
        for (const j of grid.get((cx + dx) + ',' + (cy + dy)) ?? [])
          if (j > i && par[j] >= 0 && cross(par[i], i, par[j], j)) found++;
    }
    return { found, edges };`);

test('the hero loads cleanly, grows frame over frame and saturates', async () => {
  const { page, problems, context } = await open(env, 'index.html');
  await ready(page);
  const a = await drawnPixels(page);
  await page.waitForTimeout(400);
  const b = await drawnPixels(page);
  await page.waitForTimeout(400);
  const c = await drawnPixels(page);
  assert.ok(a < b && b < c, `drawn pixels should grow: ${a}, ${b}, ${c}`);
  await hero(page, `el.setAttribute('speed', '50000')`);
  await saturated(page);
  const s = await hero(page, `return { n: el.sampler.length, done: el.sampler.isDone, w: el.sampler.width }`);
  assert.ok(s.done && s.n > 3000, JSON.stringify(s));
  assert.deepEqual(problems, []);
  await context.close();
});

test('clicks plant their own colours, side by side, and no edges cross', async () => {
  const { page, problems, context } = await open(env, 'index.html');
  await ready(page);
  // The home page's hero starts from three colours; this counts the clicks' from one.
  await hero(page, `el.setAttribute('line-width', '3'); el.setAttribute('colours', '1'); el.reset()`);
  // Paused while the clicks land, at spots the first tree has not reached (was: on a loaded
  // machine it could grow over a spot before the click, which then placed one seed).
  const grown = await hero(page, `el.pause(); return Array.from(el.sampler.positions)`);
  const clear = ([x, y]) => grown.every((v, i) => i % 2 || Math.hypot(v - x, grown[i + 1] - y) > 40);
  const clicks = [[[150, 130], [800, 420]], [[150, 420], [800, 130]], [[450, 130], [1000, 420]], [[450, 420], [1000, 130]]].find((pair) => pair.every(clear));
  assert.ok(clicks, 'two spots clear of the first tree');
  for (const [x, y] of clicks) await page.mouse.click(x, y);
  await hero(page, `el.play()`);
  await page.waitForTimeout(500); // a few frames
  const near = [];
  for (const [x, y] of clicks) near.push(await coloursNear(page, x, y, 12));
  // Click k is group k + 1: its colour is palette[k + 1], and the other click's is absent.
  assert.ok(near[0][1] > 5 && near[0][2] === 0, `first click: ${near[0]}`);
  assert.ok(near[1][2] > 5 && near[1][1] === 0, `second click: ${near[1]}`);
  await hero(page, `el.setAttribute('speed', '50000')`);
  // Paused in the task that sees it saturated: the home page's hero loops, and after its hold
  // (2.5 s) starts afresh, which the scans below could outlast on a loaded machine (they did:
  // "edges > 3000" failed on a canvas that had just restarted).
  await page.waitForFunction(() => { const el = document.querySelector('poisson-tree'); return el.state === 'saturated' && (el.pause(), true); }, null, { timeout: 30000 });
  const groups = await hero(page, `const g = {}; for (const v of el.sampler.groups) g[v] = (g[v] ?? 0) + 1; return g;`);
  assert.ok(groups[1] > 100 && groups[2] > 100, JSON.stringify(groups));
  // Every drawn pixel is a blend of the background and a palette colour (antialiasing), and the
  // colours used are exactly those of the groups present.
  const seen = await hero(page, `
    const hex = (h) => [1, 3, 5].map((i) => parseInt(h.slice(i, i + 2), 16));
    const pal = el.palette.map(hex), bg = [13, 17, 23];
    const c = el.shadowRoot.querySelector('canvas');
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    const used = pal.map(() => 0); let drawn = 0, unexplained = 0;
    for (let i = 0; i < d.length; i += 4) {
      const p = [d[i], d[i + 1], d[i + 2]];
      if (p.reduce((s, v, j) => s + Math.abs(v - bg[j]), 0) < 40) continue;
      drawn++;
      let best = Infinity, bestK = -1;
      pal.forEach((q, k) => {
        const dir = q.map((v, j) => v - bg[j]), len2 = dir.reduce((s, v) => s + v * v, 0);
        const t = Math.max(0, Math.min(1, dir.reduce((s, v, j) => s + v * (p[j] - bg[j]), 0) / len2));
        const res = Math.hypot(...p.map((v, j) => v - (bg[j] + t * dir[j])));
        if (res < best) { best = res; bestK = k; }
      });
      if (best < 14) used[bestK]++; else unexplained++;
    }
    return { drawn, unexplained, used };`);
  assert.ok(seen.unexplained / seen.drawn < 0.01, JSON.stringify(seen));
  const usedGroups = seen.used.map((n, k) => [k, n]).filter(([, n]) => n > seen.drawn * 0.005).map(([k]) => String(k));
  assert.deepEqual(usedGroups.sort(), Object.keys(groups).sort(), JSON.stringify(seen));
  const { found, edges } = await crossings(page);
  assert.ok(edges > 3000);
  assert.equal(found, 0, `${found} crossing pairs among ${edges} edges`);
  assert.deepEqual(problems, []);
  await context.close();
});

test('reduced motion draws a still picture at once: a fifth of the canvas grown, and nothing moves after; no Pause button, with nothing to pause (was: "Pause the animation" over a still picture)', async () => {
  const { page, problems, context } = await open(env, 'index.html', { reducedMotion: 'reduce' });
  await ready(page);
  const s = await hero(page, `return { state: el.state, done: el.sampler.isDone, n: el.sampler.length }`);
  assert.ok(!s.done && s.n > 800, JSON.stringify(s));
  assert.equal(await page.locator('poisson-tree').getByRole('button', { name: /the animation/ }).count(), 0, 'a Pause button under reduced motion');
  const drawn = await drawnPixels(page);
  assert.ok(drawn > 20000, `${drawn} pixels drawn`);
  await page.waitForTimeout(300);
  assert.equal(await hero(page, 'return el.sampler.length'), s.n, 'no growth over frames');
  // Resized larger, and turned: still the same share of the canvas grown, at once (was: the
  // new area, or a turned canvas's bands, empty for good).
  const density = 'const s = el.sampler; return s.length / (s.width * s.height)', before = await hero(page, density);
  for (const [width, height] of [[1200, 700], [500, 900]]) {
    await page.setViewportSize({ width, height });
    await page.waitForFunction((w) => document.querySelector('poisson-tree').sampler?.width === w, width);
    const now = await hero(page, density);
    assert.ok(Math.abs(now / before - 1) < 0.02, `at ${width}×${height}: ${now} points a px², ${before} before`);
  }
  assert.deepEqual(problems, []);
  await context.close();
});

test('resizing re-lays the canvas to the new size, sharp at devicePixelRatio', async () => {
  const { page, problems, context } = await open(env, 'index.html');
  await ready(page);
  await page.setViewportSize({ width: 640, height: 400 });
  await page.waitForFunction(() => document.querySelector('poisson-tree').sampler.width === 640);
  const s = await hero(page, `const c = el.shadowRoot.querySelector('canvas');
    return { w: el.sampler.width, h: el.sampler.height, cw: c.width, ch: c.height, dpr: devicePixelRatio }`);
  assert.deepEqual([s.w, s.h], [640, 400]);
  assert.deepEqual([s.cw, s.ch], [640 * s.dpr, 400 * s.dpr]);
  await page.waitForTimeout(300);
  assert.ok((await hero(page, `return el.sampler.length`)) > 1, 'it keeps growing');
  assert.deepEqual(problems, []);
  await context.close();
  const hi = await env.browser.newContext({ viewport: { width: 400, height: 300 }, deviceScaleFactor: 2 });
  const p2 = await hi.newPage();
  await p2.goto(env.url + 'index.html');
  await ready(p2);
  const c = await hero(p2, `const c = el.shadowRoot.querySelector('canvas'); return [c.width, c.height, el.sampler.width]`);
  assert.deepEqual(c, [800, 600, 400]);
  await hi.close();
});

test('a resize keeps the tree: the points inside stay, in order, with their edges, those cut from their parents drawn without a seed\'s dot, and the new area grows on (was: thrown away; a row of dots along the cut)', async () => {
  const { page, problems, context } = await open(env, 'index.html', { viewport: { width: 900, height: 600 } });
  await ready(page);
  // A fixed seed, and most of the canvas grown: without a seed the first point lands anywhere,
  // and 2000 points around a corner seed left only a few hundred inside the smaller size.
  await hero(page, `el.setAttribute('seed', '3'); el.setAttribute('speed', '20000')`);
  await page.waitForFunction(() => { const el = document.querySelector('poisson-tree'); return el.sampler.length > 4000 && (el.pause(), true); });
  const before = await hero(page, `const s = el.sampler; return { P: [...s.positions], parents: [...s.parents], n: s.length }`);
  // The dots drawn: one a seed (was: one for each point the resize cut from its parent too).
  await hero(page, `const c = el.shadowRoot.querySelector('canvas').getContext('2d'), arc = c.arc; window.__dots = []; c.arc = function (x, y, ...a) { window.__dots.push([x, y]); return arc.call(this, x, y, ...a); }; el.play()`);
  // Narrower and shorter: the points inside 600 × 400 must all be there, first and in order.
  await page.setViewportSize({ width: 600, height: 400 });
  // Both sides: a resize can reach the element as two layouts, the width first.
  await page.waitForFunction(() => { const s = document.querySelector('poisson-tree').sampler; return s.width === 600 && s.height === 400; });
  await hero(page, 'el.pause()');
  const after = await hero(page, `const s = el.sampler; return { P: [...s.positions], parents: [...s.parents], n: s.length, state: el.state }`);
  // Centred: the old canvas's centre (450, 300) is the new one's (300, 200).
  const inside = [], dx = -150, dy = -100;
  for (let i = 0; i < before.n; i++) {
    const x = before.P[2 * i] + dx, y = before.P[2 * i + 1] + dy;
    if (x >= 0 && y >= 0 && x < 600 && y < 400) inside.push(i);
  }
  assert.ok(inside.length > 500, `${inside.length} points inside`);
  assert.ok(after.n >= inside.length);
  inside.forEach((i, j) => {
    assert.deepEqual([after.P[2 * j], after.P[2 * j + 1]], [before.P[2 * i] + dx, before.P[2 * i + 1] + dy], `point ${i} kept as ${j}`);
    const p = before.parents[i], at = inside.indexOf(p);
    assert.equal(after.parents[j], p >= 0 && at >= 0 ? at : -1, `the edge of point ${i}`);
  });
  const dots = await page.evaluate(() => window.__dots.map(([x, y]) => `${x},${y}`));
  const seeds = inside.filter((i) => before.parents[i] < 0).map((i) => `${before.P[2 * i] + dx},${before.P[2 * i + 1] + dy}`);
  const cut = inside.filter((i) => before.parents[i] >= 0 && !inside.includes(before.parents[i]));
  assert.ok(cut.length > 0, 'some points cut from their parents');
  assert.deepEqual([...new Set(dots)].filter((d) => !seeds.includes(d)).filter((d) => { const [x, y] = d.split(',').map(Number); return inside.some((i) => before.P[2 * i] + dx === x && before.P[2 * i + 1] + dy === y); }), [], 'a dot on a carried point that is no seed');
  // Larger again: the new area fills from the kept tree, and no edges cross.
  await hero(page, `el.play(); el.setAttribute('speed', '100000')`);
  await page.setViewportSize({ width: 1000, height: 650 });
  await page.waitForFunction(() => { const s = document.querySelector('poisson-tree').sampler; return s.width === 1000 && s.height === 650; });
  await saturated(page);
  const grown = await hero(page, 'return el.sampler.length');
  assert.ok(grown > 1.5 * after.n, `${grown} points after growing back from ${after.n}`);
  const { found, edges } = await crossings(page);
  assert.equal(found, 0, `${found} crossing pairs among ${edges} edges`);
  assert.ok((await drawnPixels(page)) > 50000);
  assert.deepEqual(problems, []);
  await context.close();
});

test('a phone turned and turned back, paused: every colour stays, drawn as a tree of as many points (each but the two seeds with its edge), the edges never cross, and it grows on when played (was: the tree scaled down to its few points farther than r apart, dots without edges; a small paused tree kept only the band a window showed)', async () => {
  const { page, problems, context } = await open(env, 'index.html', { phone: true });
  await ready(page);
  // Paused, with a colour planted near the top and one near the bottom, grown a little: a turn
  // grows the tree anew from them, as many points as before (the same area), and nothing more.
  const planted = await hero(page, `el.setAttribute('seed', '4'); el.pause(); el.sampler.reset(); el.addSeeds(195, 60); el.addSeeds(195, 780); el.sampler.stepPoints(800); return [...new Set(el.sampler.groups)].sort().join()`);
  assert.equal(planted.split(',').length, 2);
  const tree = `const s = el.sampler; let edges = 0; for (const p of s.parents) edges += p >= 0; return { w: s.width, n: s.length, edges, colours: [...new Set(s.groups)].sort().join() }`;
  const upright = await hero(page, tree);
  for (const [width, height] of [[844, 390], [390, 844]]) {
    await page.setViewportSize({ width, height });
    await page.waitForFunction((w) => document.querySelector('poisson-tree').sampler?.width === w, width);
    const got = await hero(page, tree);
    assert.equal(got.colours, planted, `at ${width}×${height}: the colours`);
    assert.ok(got.n === upright.n && got.edges === got.n - 2, `at ${width}×${height}: ${got.edges} edges for ${got.n} points (${upright.n} before)`);
    const { found } = await crossings(page);
    assert.equal(found, 0, `at ${width}×${height}: crossing edges`);
  }
  const n = await hero(page, 'el.play(); return el.sampler.length');
  await page.waitForFunction((n) => document.querySelector('poisson-tree').sampler.length > n + 100, n);
  assert.deepEqual(problems, []);
  await context.close();
});

test('bad attributes fall back to defaults with a warning, never an error', async () => {
  const { page, problems, context } = await open(env, 'index.html');
  const warnings = [];
  page.on('console', (m) => m.type() === 'warning' && warnings.push(m.text()));
  await ready(page);
  for (const [k, v] of [['radius', 'abc'], ['radius', '-3'], ['tries', '2.5'], ['speed', 'NaN'], ['seed', '-1'],
    ['palette', 'notacolour red'], ['background', 'javascript:alert(1)'], ['line-width', '1e9'], ['scheme', '<b>']]) {
    await hero(page, `el.setAttribute(a[0], a[1])`, [k, v]);
  }
  await page.waitForTimeout(200);
  assert.ok(warnings.length >= 9, warnings.join('\n'));
  assert.ok(warnings.some((w) => w.includes('radius="abc"')));
  const s = await hero(page, `return { r: el.sampler.radius, k: el.sampler.tries, n: el.sampler.length }`);
  assert.deepEqual([s.r, s.k], [8, 30]);
  assert.deepEqual(problems, []);
  await context.close();
});

test('pause and play, and the JS API', async () => {
  const { page, problems, context } = await open(env, 'index.html');
  await ready(page);
  assert.equal(await page.locator('poisson-tree').getByRole('button', { name: 'Pause the animation' }).count(), 1);
  await hero(page, `el.pause()`);
  const a = await hero(page, `return el.sampler.length`);
  await page.waitForTimeout(300);
  assert.equal(await hero(page, `return el.sampler.length`), a, 'paused: no growth');
  await hero(page, `el.play()`);
  await page.waitForTimeout(300);
  assert.ok((await hero(page, `return el.sampler.length`)) > a, 'playing again');
  const placed = await hero(page, `el.reset(); return el.addSeeds(300, 200)`);
  assert.equal(placed, 5);
  assert.deepEqual(problems, []);
  await context.close();
});

test('soak: 10 loop cycles with flat wasm memory and a clean console', async () => {
  const { page, problems, context } = await open(env, 'index.html', { viewport: { width: 800, height: 450 }, source: true });
  await ready(page);
  await hero(page, `el.setAttribute('speed', '200000'); el.setAttribute('hold', '0'); el.setAttribute('loop', '')`);
  const memory = () => page.evaluate(async () => (await import('/js/core/load.js')).wasmMemoryBytes());
  await page.waitForFunction(() => document.querySelector('poisson-tree').cycles >= 1, null, { timeout: 20000 });
  const first = await memory();
  await page.waitForFunction(() => document.querySelector('poisson-tree').cycles >= 10, null, { timeout: 60000, polling: 200 });
  const last = await memory();
  assert.equal(last, first, `wasm memory grew from ${first} to ${last}`);
  assert.deepEqual(problems, []);
  await context.close();
});

test('the hero pauses when scrolled off-screen or when the tab is hidden, and resumes', async () => {
  // A page where the element sits in the flow, above a tall spacer.
  const { page, problems, context } = await open(env, 'flow.html', {
    viewport: { width: 800, height: 500 },
    body: `<!doctype html><link rel="icon" href="data:,"><link rel="stylesheet" href="/style.css">
      <script type="module" src="/js/poisson-tree.js"></script>
      <body class="explain"><main><poisson-tree radius="4" speed="300"></poisson-tree><pt-spacer></pt-spacer></main></body>`,
  });
  await page.evaluate(() => {
    document.querySelector('poisson-tree').style.height = '300px';
    const spacer = document.querySelector('pt-spacer');
    spacer.style.display = 'block';
    spacer.style.height = '3000px';
  });
  await page.waitForFunction(() => document.querySelector('poisson-tree').sampler?.length > 5);
  const count = () => page.evaluate(() => document.querySelector('poisson-tree').sampler.length);
  await page.evaluate(() => window.scrollTo(0, 2500));
  await page.waitForTimeout(300);
  const a = await count();
  await page.waitForTimeout(500);
  assert.equal(await count(), a, 'no growth while off-screen');
  await page.evaluate(() => window.scrollTo(0, 0));
  await page.waitForTimeout(500);
  const b = await count();
  assert.ok(b > a, 'grows again when back on screen');
  await page.evaluate(() => {
    Object.defineProperty(document, 'visibilityState', { value: 'hidden', configurable: true });
    document.dispatchEvent(new Event('visibilitychange'));
  });
  await page.waitForTimeout(200);
  const c = await count();
  await page.waitForTimeout(500);
  assert.equal(await count(), c, 'no growth while the tab is hidden');
  await page.evaluate(() => {
    Object.defineProperty(document, 'visibilityState', { value: 'visible', configurable: true });
    document.dispatchEvent(new Event('visibilitychange'));
  });
  await page.waitForTimeout(500);
  assert.ok((await count()) > c, 'resumes when the tab is visible');
  assert.deepEqual(problems, []);
  await context.close();
});
