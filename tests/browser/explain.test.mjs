// The explainer's elements in headless Chromium: rendering, stepping, keyboard, Voronoi
// ownership, the spectrum, reduced motion, and each element alone in a page.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { start, open } from './helpers.mjs';

let env;
before(async () => (env = await start()));
after(async () => env?.close());

const NAMES = ['pt-random-vs-poisson', 'pt-dart-throwing', 'pt-bridson-steps', 'pt-five-seeds', 'pt-voronoi', 'pt-spectrum'];
const on = (page, name, src, arg) => page.evaluate(([n, s, a]) => new Function('el', 'a', s)(document.querySelector(n), a), [name, src, arg]);
const inked = (page, name) => on(page, name, `
  const c = el.shadowRoot.querySelector('canvas'), d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
  let n = 0; for (let i = 0; i < d.length; i += 4) if (d[i] + d[i + 1] + d[i + 2] > 150) n++; return n;`);
const ready = (page, name) => page.waitForFunction((n) => document.querySelector(n)?.Sampler && document.querySelector(n).size.w > 0, name);

test('every element renders on the explainer page with a clean console', async () => {
  const { page, problems, context } = await open(env, 'explain.html', { viewport: { width: 1000, height: 800 } });
  for (const name of NAMES) {
    await page.locator(name).scrollIntoViewIfNeeded();
    await ready(page, name);
    await page.waitForTimeout(150);
    assert.ok((await inked(page, name)) > 200, `${name} drew nothing`);
  }
  const rvp = await on(page, 'pt-random-vs-poisson', 'return el.counts');
  assert.ok(rvp.random === rvp.poisson && rvp.poisson > 100, JSON.stringify(rvp));
  assert.deepEqual(problems, []);
  await context.close();
});

test('Step advances the sampler by one step; the displayed counts are the sampler\'s', async () => {
  const { page, problems, context } = await open(env, 'explain.html');
  const name = 'pt-bridson-steps';
  await page.locator(name).scrollIntoViewIfNeeded();
  await ready(page, name);
  const step = page.locator(`${name} button`, { hasText: 'Step' });
  for (let i = 1; i <= 25; i++) {
    const before = await on(page, name, 'return el.sampler.iterations');
    if (i % 2) await step.click();
    else { await step.focus(); await page.keyboard.press('Enter'); } // keyboard works as well as the mouse
    const s = await on(page, name, `const s = el.sampler; return { it: s.iterations, n: s.length, a: s.active.length, text: el.status.textContent }`);
    assert.equal(s.it, before + 1, `step ${i}`);
    const m = s.text.match(/points (\d+) · active (\d+) · steps (\d+)/);
    assert.ok(m, s.text);
    assert.deepEqual([+m[1], +m[2], +m[3]], [s.n, s.a, s.it]);
  }
  // Every control has an accessible name.
  const names = await page.locator(`${name} button, ${name} input`).evaluateAll((els) => els.map((e) => e.textContent.trim() || e.closest('label')?.textContent.trim()));
  assert.ok(names.length >= 6 && names.every((n) => n && n.length > 0), JSON.stringify(names));
  assert.deepEqual(problems, []);
  await context.close();
});

test('Voronoi ownership matches a brute-force nearest point on sampled pixels', async () => {
  const { page, problems, context } = await open(env, 'explain.html');
  const name = 'pt-voronoi';
  await page.locator(name).scrollIntoViewIfNeeded();
  await page.waitForFunction((n) => document.querySelector(n)?.panels?.[1]?.area, name);
  const r = await on(page, name, `el.animating = false;
    return el.panels.map((p) => {
      const P = p.grid.positions, n = p.grid.length, sx = p.pw / p.cols, sy = p.ph / p.rows;
      let checked = 0, wrong = 0;
      for (let k = 0; k < p.map.length; k += 13) {
        const x = ((k % p.cols) + 0.5) * sx, y = (Math.floor(k / p.cols) + 0.5) * sy;
        let best = -1, bd = Infinity;
        for (let i = 0; i < n; i++) { const d = (P[2*i] - x) ** 2 + (P[2*i+1] - y) ** 2; if (d < bd) { bd = d; best = i; } }
        checked++; if (p.map[k] !== best) wrong++;
      }
      return { name: p.name, checked, wrong, spread: p.spread };
    });`);
  for (const p of r) {
    assert.ok(p.checked > 100);
    assert.equal(p.wrong, 0, `${p.name}: ${p.wrong} of ${p.checked} pixels owned by the wrong point`);
  }
  assert.ok(r[0].spread < r[1].spread * 0.7, `Poisson cells should be more even: ${JSON.stringify(r)}`);
  assert.deepEqual(problems, []);
  await context.close();
});

test('the white-noise spectrum averages about 1; the Poisson one is far below 1 near zero', async () => {
  const { page, problems, context } = await open(env, 'explain.html');
  const name = 'pt-spectrum';
  await page.locator(name).scrollIntoViewIfNeeded();
  await page.waitForFunction((n) => document.querySelector(n)?.curves, name);
  const c = await on(page, name, 'return el.curves');
  const mean = (a) => a.reduce((s, v) => s + v, 0) / a.length;
  const white = mean(c.white.slice(3).filter(Number.isFinite));
  const low = mean(c.poisson.slice(1, 5));
  assert.ok(Math.abs(white - 1) < 0.15, `white-noise mean ${white}`);
  assert.ok(low < 0.3, `Poisson low-frequency power ${low}`);
  assert.deepEqual(problems, []);
  await context.close();
});

test('five-seed clicks plant colours; reduced motion means no autoplay; off-screen pauses', async () => {
  const { page, problems, context } = await open(env, 'explain.html', { reducedMotion: 'reduce' });
  await page.locator('pt-dart-throwing').scrollIntoViewIfNeeded();
  await ready(page, 'pt-dart-throwing');
  await page.waitForTimeout(400);
  assert.equal(await on(page, 'pt-dart-throwing', 'return el.stats.attempts'), 0, 'no autoplay with reduced motion');
  await page.locator('pt-five-seeds').scrollIntoViewIfNeeded();
  await ready(page, 'pt-five-seeds');
  const box = await page.locator('pt-five-seeds').boundingBox();
  await page.mouse.click(box.x + 100, box.y + 100);
  const s = await on(page, 'pt-five-seeds', 'return { n: el.sampler.length, done: el.sampler.isDone, groups: new Set(el.sampler.groups).size }');
  assert.ok(s.done && s.n > 100 && s.groups === 1, JSON.stringify(s));
  await context.close();

  const moving = await open(env, 'explain.html');
  const p = moving.page;
  await p.locator('pt-dart-throwing').scrollIntoViewIfNeeded();
  await ready(p, 'pt-dart-throwing');
  await p.waitForTimeout(300);
  const a = await on(p, 'pt-dart-throwing', 'return el.stats.attempts');
  assert.ok(a > 0, 'it plays when visible');
  await p.locator('pt-spectrum').scrollIntoViewIfNeeded();
  await p.waitForTimeout(300);
  const b = await on(p, 'pt-dart-throwing', 'return el.stats.attempts');
  await p.waitForTimeout(400);
  assert.equal(await on(p, 'pt-dart-throwing', 'return el.stats.attempts'), b, 'paused off-screen');
  assert.deepEqual([...problems, ...moving.problems], []);
  await moving.context.close();
});

test('each element works alone in a page with one module script', async () => {
  for (const name of NAMES) {
    const { page, problems, context } = await open(env, 'alone.html', {
      viewport: { width: 700, height: 500 },
      body: `<!doctype html><link rel="icon" href="data:,"><link rel="stylesheet" href="/style.css"><body class="explain"><script type="module" src="/js/explain.js"></script><${name}></${name}></body>`,
    });
    await ready(page, name);
    await page.waitForTimeout(200);
    assert.ok((await inked(page, name)) > 200, `${name} alone drew nothing`);
    assert.deepEqual(problems, [], name);
    await context.close();
  }
});

test('phone, 390×844 at DPR 3: each tap on Step steps, and the figure never resets (was: the status wrapped, the canvas shrank, the figure restarted)', async () => {
  const { page, problems, context } = await open(env, 'explain.html', { phone: true });
  const name = 'pt-bridson-steps';
  await page.locator(name).scrollIntoViewIfNeeded();
  await ready(page, name);
  const step = page.locator(`${name} button`, { hasText: 'Step' });
  const first = await on(page, name, 'return { s: el.sampler, h: el.canvas.getBoundingClientRect().height }');
  for (let i = 1; i <= 12; i++) {
    await step.tap();
    await page.waitForTimeout(60); // room for a resize to land, were there one
    const now = await on(page, name, 'return { it: el.sampler.iterations, h: el.canvas.getBoundingClientRect().height, text: el.status.textContent }');
    assert.equal(now.it, i, `tap ${i}: ${now.text}`);
    assert.equal(now.h, first.h, `tap ${i}: the canvas changed height`);
  }
  // Touch targets: every control of every figure at least 44 px each way.
  const small = await page.evaluate(() => [...document.querySelectorAll('*')].filter((e) => e.shadowRoot)
    .flatMap((e) => [...e.shadowRoot.querySelectorAll('button, label')].map((c) => ({ tag: e.localName, what: c.textContent, ...c.getBoundingClientRect().toJSON() })))
    .filter((r) => r.height < 44 || r.width < 44));
  assert.deepEqual(small, []);
  assert.deepEqual(problems, []);
  await context.close();
});

test('a live status changes at most a few times a second while its figure animates (was: every frame)', async () => {
  const { page, problems, context } = await open(env, 'explain.html');
  const name = 'pt-dart-throwing';
  await page.locator(name).scrollIntoViewIfNeeded();
  await ready(page, name);
  const changes = await on(page, name, `
    return new Promise((done) => {
      let n = 0;
      const watch = new MutationObserver(() => n++);
      watch.observe(el.status, { childList: true, characterData: true, subtree: true });
      setTimeout(() => { watch.disconnect(); done({ n, animating: el.animating }); }, 2000);
    });`);
  assert.ok(changes.animating, 'the figure animated throughout');
  assert.ok(changes.n >= 2 && changes.n <= 10, `${changes.n} changes in 2 s`);
  assert.deepEqual(problems, []);
  await context.close();
});
