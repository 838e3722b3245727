// The explainer's elements in headless Chromium: rendering, stepping, keyboard, Voronoi
// ownership, the spectrum, reduced motion, and each element alone in a page. On a phone:
// explain-phone.test.mjs (a file of its own, so that the two run side by side).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { start, open, ready, on, FIGURES as NAMES, CUT } from './helpers.mjs';

let env;
before(async () => (env = await start()));
after(async () => env?.close());

/** The module that registers a figure: pt-stipple has its own entry (poisson-tree/stipple). */
const MODULE = (name) => (name === 'pt-stipple' ? '/js/stipple.js' : '/js/explain.js');
/**
 * Whether the figure's canvas comes to have more than `least` inked pixels (channels summing
 * over 150) within 10 s: waited on, where a fixed 150-200 ms after `ready` was (2 s a run).
 */
const inks = (page, name, least) => page.waitForFunction(([n, least]) => {
  const c = document.querySelector(n).shadowRoot.querySelector('canvas'), d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
  let k = 0; for (let i = 0; i < d.length; i += 4) if (d[i] + d[i + 1] + d[i + 2] > 150) k++; return k > least;
}, [name, least], { timeout: 10000, polling: 100 }).then(() => true, () => false);

test('every element renders on the explainer page with a clean console', async () => {
  const { page, problems, context } = await open(env, 'explain.html', { viewport: { width: 1000, height: 800 } });
  for (const name of NAMES) {
    await page.locator(name).scrollIntoViewIfNeeded();
    await ready(page, name);
    assert.ok(await inks(page, name, 200), `${name} drew nothing`);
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
    const m = s.text.match(/^Step (\d+) of \d+: (\d+) points, (\d+) active\./);
    assert.ok(m, s.text);
    assert.deepEqual([+m[2], +m[3], +m[1]], [s.n, s.a, s.it]);
  }
  // Every control has an accessible name.
  const names = await page.locator(`${name} button, ${name} input`).evaluateAll((els) => els.map((e) => e.textContent.trim() || e.closest('label')?.textContent.trim()));
  assert.ok(names.length >= 6 && names.every((n) => n && n.length > 0), JSON.stringify(names));
  assert.deepEqual(problems, []);
  await context.close();
});

test('Voronoi: every probed pixel lies in the drawn cell of its brute-force nearest point; the points drift visibly; Poisson cells are more even', async () => {
  const { page, problems, context } = await open(env, 'explain.html');
  const name = 'pt-voronoi';
  await page.locator(name).scrollIntoViewIfNeeded();
  await page.waitForFunction((n) => document.querySelector(n)?.panels?.[1]?.cells, name);
  const where = 'return el.panels.map((p) => Array.from(p.xy))';
  const before = await on(page, name, where);
  await page.waitForTimeout(1500);
  const after = await on(page, name, where);
  const moved = before.map((xy, k) => Math.max(...xy.map((v, i) => Math.abs(v - after[k][i]))));
  assert.ok(moved.every((d) => d > 2), `the largest drift in 1.5 s, in px: ${moved} (was: 0.2 px in 2 s)`);
  const r = await on(page, name, `el.animating = false;
    const inside = (c, x, y) => { let pos = 0, neg = 0; for (let v = 0; v < c.length; v += 2) { const u = (v + 2) % c.length, z = (c[u] - c[v]) * (y - c[v + 1]) - (c[u + 1] - c[v + 1]) * (x - c[v]); if (z > 1e-9) pos++; else if (z < -1e-9) neg++; } return !pos || !neg; };
    return el.panels.map((p) => {
      let checked = 0, wrong = 0;
      for (let y = 0.5; y < p.ph; y += 7) for (let x = 0.5; x < p.pw; x += 7) {
        let best = -1, bd = Infinity;
        for (let i = 0; i < p.n; i++) { const d = (p.xy[2*i] - x) ** 2 + (p.xy[2*i+1] - y) ** 2; if (d < bd) { bd = d; best = i; } }
        checked++; if (!inside(p.cells[best], x, y)) wrong++;
      }
      return { name: p.name, checked, wrong, spread: p.spread, area: p.areas.reduce((a, b) => a + b, 0) / (p.pw * p.ph) };
    });`);
  for (const p of r) {
    assert.ok(p.checked > 500);
    assert.equal(p.wrong, 0, `${p.name}: ${p.wrong} of ${p.checked} pixels outside their nearest point's cell`);
    assert.ok(Math.abs(p.area - 1) < 1e-6, `${p.name}: the cells cover ${p.area} of the panel`);
  }
  assert.ok(r[1].spread < r[0].spread * 0.7, `Poisson cells should be more even: ${JSON.stringify(r)}`);
  assert.deepEqual(problems, []);
  await context.close();
});

test('Voronoi: each histogram stays on screen while the cells drift, redrawn a few times a second (was: every frame, text and all); its live status is not rewritten while they drift', async () => {
  const { page, problems, context } = await open(env, 'explain.html');
  const name = 'pt-voronoi';
  await page.locator(name).scrollIntoViewIfNeeded();
  await page.waitForFunction((n) => document.querySelector(n)?.panels?.[1]?.cells, name);
  // The status the figure wrote on coming into view may still be waiting on its throttle (SAY_MS,
  // half a second): let it land before watching for rewrites.
  await page.waitForTimeout(600);
  // Every 100 ms for 2 s: each panel's histogram area (its bars, in device pixels from the
  // context's transform) has pixels lit, and how many times the histograms were drawn.
  const seen = await on(page, name, `
    const t = el.ctx.getTransform(), lit = [], times = new Set();
    let writes = 0;
    const watch = new MutationObserver((m) => (writes += m.length));
    watch.observe(el.status, { childList: true, characterData: true, subtree: true });
    // (The panels start under a 24 px band of titles.)
    const area = (p) => [Math.round(t.a * (p.x0 + 52) + t.e), Math.round(t.d * (24 + p.ph + 12) + t.f), Math.round(t.a * (p.pw - 58)), Math.round(t.d * (el.size.h - 24 - p.ph - 62))];
    return new Promise((done) => {
      const look = () => {
        lit.push(el.panels.map((p) => { const d = el.ctx.getImageData(...area(p)).data; let n = 0; for (let i = 0; i < d.length; i += 4) n += d[i] + d[i + 1] + d[i + 2] > 200; return n; }));
        times.add(el.labelled);
      };
      const id = setInterval(look, 100);
      setTimeout(() => { clearInterval(id); watch.disconnect(); done({ lit, draws: times.size, animating: el.animating, writes }); }, 2000);
    });`);
  assert.ok(seen.animating, 'the figure drifted throughout');
  assert.ok(seen.draws >= 3 && seen.draws <= 12, `the histograms drawn ${seen.draws} times in 2 s`);
  // A screen reader reads a live region's every change: the drifting numbers are the titles'.
  assert.equal(seen.writes, 0, 'the status was rewritten while the cells drifted');
  for (const lit of seen.lit) assert.ok(lit.every((n) => n > 200), `lit pixels of the histograms: ${lit}`);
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
  assert.equal(await on(page, 'pt-dart-throwing', 'return el.animating'), false, 'no autoplay with reduced motion');
  await page.locator('pt-five-seeds').scrollIntoViewIfNeeded();
  await ready(page, 'pt-five-seeds');
  const box = await page.locator('pt-five-seeds').boundingBox();
  await page.mouse.click(box.x + 100, box.y + 100);
  const s = await on(page, 'pt-five-seeds', 'return { n: el.sampler.length, done: el.sampler.isDone, groups: new Set(el.sampler.groups).size, colours: el.colours }');
  // Grown by a share at once, not filled: later clicks still have room (pages.test.mjs).
  assert.ok(!s.done && s.n > 100 && s.groups === 1 && s.colours === 1, JSON.stringify(s));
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
      body: `<!doctype html><link rel="icon" href="data:,"><link rel="stylesheet" href="/style.css"><body class="explain"><script type="module" src="${MODULE(name)}"></script><${name}></${name}></body>`,
    });
    await ready(page, name);
    assert.ok(await inks(page, name, 200), `${name} alone drew nothing`);
    assert.deepEqual(problems, [], name);
    await context.close();
  }
});

test('a figure connected to a page is laid out and drawn in later tasks, not in the one that connected it (was: all in the task that defined it, the long tasks of a phone scrolling the explainer)', async () => {
  const { page, problems, context } = await open(env, 'explain.html');
  await page.locator('pt-bridson-steps').scrollIntoViewIfNeeded();
  await ready(page, 'pt-bridson-steps');
  const seen = await page.evaluate(async () => {
    const el = document.createElement('pt-bridson-steps');
    el.style.cssText = 'display:block;height:400px';
    // Whether the first draw runs before the layout's task ends (its microtasks run at its end).
    let layoutTask = false, drawnInIt = null;
    const { layout, draw } = el;
    el.layout = function () { layoutTask = true; queueMicrotask(() => (layoutTask = false)); return layout.call(this); };
    el.draw = function () { drawnInIt ??= layoutTask; return draw.call(this); };
    document.querySelector('main').prepend(el);
    // The sampler is loaded already: what connecting does now, its promise callbacks included.
    for (let i = 0; i < 50; i++) await null;
    const inTask = { laid: el.size.w, shown: el.shown, sampler: Boolean(el.sampler) };
    await new Promise((ok) => { const look = () => (el.shown ? ok() : setTimeout(look, 5)); look(); });
    const c = el.canvas, d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    let ink = 0;
    for (let i = 0; i < d.length; i += 4) if (d[i] + d[i + 1] + d[i + 2] > 150) ink++;
    return { inTask, drawnInIt, ink, iterations: el.sampler.iterations };
  });
  assert.deepEqual(seen.inTask, { laid: 0, shown: false, sampler: false }, 'laid out in the task that connected it');
  assert.equal(seen.drawnInIt, false, 'the first draw ran in the task of the first layout');
  assert.ok(seen.ink > 200 && seen.iterations > 0, JSON.stringify(seen));
  assert.deepEqual(problems, []);
  await context.close();
});

test('a figure\'s first layout runs a part a task, with the set a Reset makes; one removed part-way frees its sampler (was: pt-shape-fill\'s two fills and measures in one task, the longest of a phone scrolling the explainer)', async () => {
  const { page, problems, context } = await open(env, 'explain.html');
  await page.locator('pt-shape-fill').scrollIntoViewIfNeeded();
  await ready(page, 'pt-shape-fill');
  await page.locator('pt-dart-throwing').scrollIntoViewIfNeeded();
  await ready(page, 'pt-dart-throwing');
  const seen = await page.evaluate(async () => {
    const shown = (el) => new Promise((ok) => { const look = () => (el.shown ? ok() : setTimeout(look, 5)); look(); });
    // Every part its own task: count the tasks the layout's parts ran in.
    const Fill = customElements.get('pt-shape-fill');
    Fill.sliceMs = 0;
    const el = document.createElement('pt-shape-fill');
    el.style.cssText = 'display:block;height:420px';
    // A task's id: a new one once a microtask checkpoint (the end of a task) has passed.
    const tasks = new Set();
    let id = 0, now = 0;
    const task = () => now || ((now = ++id), queueMicrotask(() => (now = 0)), now);
    const { layout } = el;
    el.layout = function () {
      const parts = layout.call(this);
      return { next: () => { tasks.add(task()); return parts.next(); }, return: () => parts.return() };
    };
    document.querySelector('main').prepend(el);
    await shown(el);
    const sliced = { box: el.sets.box.kept.length, shape: el.sets.shape.points.length, share: el.sets.shape.share };
    el.restart();
    const whole = { box: el.sets.box.kept.length, shape: el.sets.shape.points.length, share: el.sets.shape.share };
    el.remove();
    // Removed part-way: the sampler its layout holds is freed.
    const Darts = customElements.get('pt-dart-throwing');
    Darts.sliceMs = 0;
    const d = document.createElement('pt-dart-throwing');
    d.style.cssText = 'display:block;height:400px';
    let real = null, made = 0, freed = 0;
    Object.defineProperty(d, 'Sampler', {
      get: () => real,
      set: (S) => { real = S && class extends S { constructor(o) { super(o); made++; } free() { freed++; return super.free(); } }; },
    });
    document.querySelector('main').prepend(d);
    await new Promise((ok) => { const look = () => (made ? ok() : setTimeout(look, 0)); look(); });
    const partWay = { made, freed, shown: d.shown };
    d.remove();
    return { tasks: tasks.size, sliced, whole, partWay, after: { made, freed } };
  });
  // Four parts and the end: five resumptions, each in a task of its own.
  assert.ok(seen.tasks >= 5, `the layout's parts ran in ${seen.tasks} tasks`);
  assert.deepEqual(seen.sliced, seen.whole, 'the sliced layout and a Reset gave different sets');
  assert.deepEqual(seen.partWay, { made: 1, freed: 0, shown: false }, 'removed before its layout was part-way');
  assert.deepEqual(seen.after, { made: 1, freed: 1 }, 'the layout dropped part-way kept its sampler');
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

test('Bridson playing: its timeline moves with the status, a few times a second, and stops on the step shown (was: a layout of the page every frame)', async () => {
  const { page, problems, context } = await open(env, 'explain.html');
  const name = 'pt-bridson-steps';
  await page.locator(name).scrollIntoViewIfNeeded();
  await ready(page, name);
  const seen = await on(page, name, `
    const speed = el.shadowRoot.querySelectorAll('input')[1];
    speed.value = '60';
    speed.dispatchEvent(new Event('input'));
    const from = el.sampler.iterations;
    el.animating = true;
    return new Promise((done) => {
      let n = 0;
      const watch = new MutationObserver(() => n++);
      watch.observe(el.timeline.shown, { childList: true, characterData: true, subtree: true });
      setTimeout(() => { watch.disconnect(); const steps = el.sampler.iterations - from; el.animating = false; done({ n, steps }); }, 2000);
    });`);
  assert.ok(seen.steps >= 60, `${seen.steps} steps played`);
  assert.ok(seen.n >= 2 && seen.n <= 10, `the timeline's number changed ${seen.n} times in 2 s`);
  // Paused, the last write lands: the thumb and its number are on the sampler's step.
  await page.waitForTimeout(400);
  const end = await on(page, name, 'return [el.timeline.value, el.timeline.shown.textContent, String(el.sampler.iterations)]');
  assert.deepEqual(end, [end[2], end[2], end[2]]);
  assert.deepEqual(problems, []);
  await context.close();
});

/** The figures' state, to compare across a resize: what each would lose if it restarted. */
const STATE = {
  'pt-random-vs-poisson': 'return el.counts.poisson',
  'pt-dart-throwing': 'return el.stats.attempts',
  'pt-grid-cell': 'return el.size.w',
  'pt-bridson-steps': 'return el.sampler.iterations',
  'pt-five-seeds': 'return el.sampler.length',
  'pt-voronoi': 'return el.panels[0].n',
  'pt-stipple': 'return [el.sampler.length, el.art.pw, el.art.ph]',
  'pt-spectrum': 'return el.curves?.poisson.join()',
  'pt-tiling': 'return el.tooClose',
  'pt-shape-fill': 'return [el.sets.box.kept.length, el.sets.shape.points.length, el.sets.pw]',
};

// A resize that keeps the figure's shape (within reshape's two thirds: a larger phone, a
// smaller one, and back); a change of shape (a phone turned) lays out anew, the test after.
test('every figure keeps its state through a resize that keeps its shape, and draws at the new size (was: any layout change restarted it)', async () => {
  const { page, problems, context } = await open(env, 'explain.html', { phone: true });
  const steps = page.locator('pt-bridson-steps button', { hasText: 'Step' });
  await page.locator('pt-bridson-steps').scrollIntoViewIfNeeded();
  await ready(page, 'pt-bridson-steps');
  for (let i = 0; i < 15; i++) await steps.tap();
  const five = page.locator('pt-five-seeds');
  await five.scrollIntoViewIfNeeded();
  await ready(page, 'pt-five-seeds');
  const b = await five.boundingBox();
  await page.touchscreen.tap(b.x + b.width / 2, b.y + 100);
  await page.waitForFunction(() => document.querySelector('pt-five-seeds').sampler.length > 20);
  await page.locator('pt-spectrum').scrollIntoViewIfNeeded();
  await page.waitForFunction(() => document.querySelector('pt-spectrum').curves);
  for (const name of NAMES) { await page.locator(name).scrollIntoViewIfNeeded(); await ready(page, name); }
  const snapshot = async () => Object.fromEntries(await Promise.all(NAMES.map(async (n) => [n, await on(page, n, `el.animating = false; ${STATE[n]}`)])));
  await page.evaluate(() => { window.__kept = [...document.querySelectorAll('*')].filter((e) => e.shadowRoot).map((e) => [e.sampler, e.panels, e.curves, e.bridson]); });
  const before = await snapshot();
  for (const [width, height] of [[430, 932], [360, 780], [390, 844]]) {
    await page.setViewportSize({ width, height });
    await page.waitForTimeout(250);
    const now = await snapshot();
    assert.deepEqual(now, before, `at ${width}×${height}`);
    const same = await page.evaluate(() => [...document.querySelectorAll('*')].filter((e) => e.shadowRoot).every((e, i) => [e.sampler, e.panels, e.curves, e.bridson].every((o, k) => o === window.__kept[i][k])));
    assert.ok(same, `at ${width}×${height}: a figure rebuilt its state`);
    // Drawn at the new size once it is on screen (off screen it is not painted, so not resized):
    // each backing store follows its canvas box.
    const sizes = [];
    for (const n of NAMES) {
      await page.locator(n).scrollIntoViewIfNeeded();
      await ready(page, n);
      await page.waitForTimeout(50);
      sizes.push(await on(page, n, 'const c = el.shadowRoot.querySelector("canvas"), r = c.getBoundingClientRect(); return [el.localName, Math.abs(c.width - Math.round(r.width) * Math.min(2, devicePixelRatio)) <= 3]'));
    }
    assert.ok(sizes.every(([, ok]) => ok), JSON.stringify(sizes));
    assert.deepEqual(await snapshot(), before, `at ${width}×${height}, after scrolling through`);
  }
  assert.deepEqual(problems, []);
  await context.close();
});

test('Bridson steps back: Back and the timeline replay to the same state as stepping forward', async () => {
  const { page, problems, context } = await open(env, 'explain.html', { phone: true });
  const name = 'pt-bridson-steps';
  await page.locator(name).scrollIntoViewIfNeeded();
  await ready(page, name);
  const state = `const s = el.sampler; return { it: s.iterations, xy: Array.from(s.positions).join(), active: Array.from(s.active).join(), text: el.status.textContent }`;
  await on(page, name, 'el.seek(0)');
  const at = [];
  at[0] = await on(page, name, state);
  for (let i = 1; i <= 12; i++) { await page.locator(`${name} button`, { hasText: 'Step' }).tap(); at[i] = await on(page, name, state); }
  for (let i = 11; i >= 8; i--) {
    await page.locator(`${name} button`, { hasText: 'Back' }).tap();
    assert.deepEqual(await on(page, name, state), at[i], `back to step ${i}`);
  }
  // The timeline: drag to any step, forward or back; its end is saturation.
  const slider = page.locator(`${name} input[type=range]`).first();
  for (const t of [3, 12, 0]) {
    await slider.fill(String(t));
    assert.deepEqual(await on(page, name, state), at[t], `timeline at ${t}`);
  }
  const end = await on(page, name, 'el.seek(el.total); return { done: el.sampler.isDone, it: el.sampler.iterations, total: el.total }');
  assert.ok(end.done && end.it === end.total && end.total > 100, JSON.stringify(end));
  assert.equal(await page.locator(`${name} button`, { hasText: 'Back' }).isDisabled(), false);
  await slider.fill('0');
  assert.equal(await page.locator(`${name} button`, { hasText: 'Back' }).isDisabled(), true, 'Back is disabled at step 0');
  assert.deepEqual(problems, []);
  await context.close();
});

test('Bridson: the picture built step by step on its cached layer is the one drawn from scratch, and Reset and a resize redraw it (the layer is not stale)', async () => {
  const { page, problems, context } = await open(env, 'explain.html', { viewport: { width: 1000, height: 800 } });
  const name = 'pt-bridson-steps';
  await page.locator(name).scrollIntoViewIfNeeded();
  await ready(page, name);
  // The canvas's pixels, kept in the page under `key` (a picture is megabytes: it stays there),
  // and how many pixels differ (any channel by more than 8) between two kept pictures.
  const snap = (key) => on(page, name, 'const c = el.canvas; const d = c.getContext("2d").getImageData(0, 0, c.width, c.height).data; (window.px ??= {})[a] = d; return d.length / 4', key);
  const differ = (a, b) => page.evaluate(([a, b]) => {
    const [p, q] = [window.px[a], window.px[b]];
    if (p.length !== q.length) throw new Error(`${a} and ${b} differ in size`);
    let n = 0; for (let i = 0; i < p.length; i += 4) if (Math.abs(p[i] - q[i]) > 8 || Math.abs(p[i + 1] - q[i + 1]) > 8 || Math.abs(p[i + 2] - q[i + 2]) > 8) n++; return n;
  }, [a, b]);
  // 120 steps one by one (the layer grows a point at a time), then the same step from scratch
  // (back one and forward again: a fresh sampler, so a fresh layer).
  // As the figure opens (partway through the run), then from step 0.
  await on(page, name, 'el.animating = false;');
  await snap('opened');
  await on(page, name, 'el.seek(0);');
  const size = await snap('empty');
  await on(page, name, 'for (let i = 0; i < 120; i++) el.step();');
  assert.equal(await snap('stepped'), size);
  await on(page, name, 'const t = el.sampler.iterations; el.seek(t - 1); el.seek(t);');
  assert.equal(await snap('fresh'), size);
  const n = await differ('stepped', 'fresh');
  // Only antialiased edges where a new edge passes a dot drawn before it may differ.
  assert.ok(n < size / 500, `${n} of ${size} pixels differ`);
  // Reset: back to the picture it opened with (no tree left over from the cached layer).
  assert.ok(await differ('empty', 'stepped') > 1000, 'the grown tree shows');
  assert.ok(await differ('opened', 'stepped') > 1000, 'the opening step is another picture');
  await page.locator(`${name} button`, { hasText: 'Reset' }).click();
  await snap('reset');
  assert.ok(await differ('opened', 'reset') < size / 500, 'after Reset, the picture it opened with');
  // A resize: the layer is rebuilt at the new size, and the picture is still drawn.
  await on(page, name, 'for (let i = 0; i < 80; i++) el.step();');
  await page.setViewportSize({ width: 700, height: 800 });
  await page.waitForFunction((nm) => document.querySelector(nm).canvas.width < 700, name);
  await page.waitForTimeout(200);
  const smaller = await snap('after');
  assert.ok(smaller < size, `${smaller} pixels after the resize, ${size} before`);
  await on(page, name, 'const t = el.sampler.iterations; el.seek(t - 1); el.seek(t);');
  await snap('redrawn');
  assert.ok(await differ('after', 'redrawn') < smaller / 500, 'after a resize the picture is the one drawn from scratch');
  assert.deepEqual(problems, []);
  await context.close();
});

test('dart throwing shows its misses and a rejection curve that climbs (was: accepted darts only, a number)', async () => {
  const { page, problems, context } = await open(env, 'explain.html');
  const name = 'pt-dart-throwing';
  await page.locator(name).scrollIntoViewIfNeeded();
  await ready(page, name);
  await page.waitForFunction(() => document.querySelector('pt-dart-throwing').stats.attempts > 400, null, { timeout: 20000, polling: 200 });
  const got = await on(page, name, `el.animating = false; el.draw();
    const c = el.canvas, d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    let red = 0; for (let i = 0; i < d.length; i += 4) if (d[i] > 180 && d[i + 1] < 140 && d[i + 2] < 140) red++;
    return { red, curve: el.curve, rate: el.rejectionRate, s: el.stats }`);
  assert.ok(got.red > 50, `misses drawn: ${got.red} red pixels`);
  const rates = got.curve.map((p) => p[1]);
  assert.ok(got.curve.length >= 20, `${got.curve.length} curve points`);
  assert.ok(rates.at(-1) > rates[2] + 0.2, `the rejection rate climbs: ${rates.map((v) => v.toFixed(2))}`);
  // Paced so the slowdown is felt: it is nowhere near done after a few seconds.
  assert.ok(got.curve.at(-1)[2] < 0.9, `points kept ÷ Bridson's: ${got.curve.at(-1)[2]}`);
  assert.deepEqual(problems, []);
  await context.close();
});

test('the grid cell: its diagonal is r, and the farthest spot of the cell from the point is never beyond r', async () => {
  const { page, problems, context } = await open(env, 'explain.html');
  const name = 'pt-grid-cell';
  await page.locator(name).scrollIntoViewIfNeeded();
  await ready(page, name);
  const seen = [];
  for (let t = 0; t < 12; t++) {
    seen.push(await on(page, name, 'return { p: el.point, far: el.farthest }'));
    await page.waitForTimeout(120);
  }
  assert.ok(seen.every((s) => s.far <= 1 + 1e-12 && s.far >= 0.5), JSON.stringify(seen));
  assert.ok(new Set(seen.map((s) => s.p.join())).size > 5, 'the point moves');
  // The pointer moves it. At a corner of the cell the farthest spot is the opposite corner: the
  // diagonal, exactly r; at the middle it is half of that.
  for (const [u, v, want] of [[0.001, 0.001, 1], [0.5, 0.5, 0.5], [0.999, 0.2, Math.hypot(0.999, 0.8) / Math.SQRT2]]) {
    const [x, y] = await on(page, name, 'return el.client(el.cell.x + a[0] * el.cell.size, el.cell.y + a[1] * el.cell.size)', [u, v]);
    await page.mouse.move(x, y);
    const far = await on(page, name, 'return el.farthest');
    assert.ok(Math.abs(far - want) < 0.02, `pointer at (${u}, ${v}) of the cell: farthest ${far}, want ${want}`);
  }
  assert.deepEqual(problems, []);
  await context.close();
});

test('five seeds has the figures\' Play/Pause: Pause stops the growth (from the keyboard too), a plant while paused waits for Play, Play on an empty canvas plants; reduced motion never starts it (was: 24 s of motion and no pause)', async () => {
  const name = 'pt-five-seeds';
  const { page, problems, context } = await open(env, 'explain.html');
  await page.locator(name).scrollIntoViewIfNeeded();
  await ready(page, name);
  const look = () => on(page, name, 'const b = [...el.shadowRoot.querySelectorAll("button")].find((x) => /^(Play|Pause)$/.test(x.textContent)); return { n: el.sampler.length, colours: el.colours, playing: el.animating, button: b?.textContent }');
  const canvas = await on(page, name, 'const r = el.canvas.getBoundingClientRect(); return [r.x, r.y, r.width, r.height]');
  const click = (fx, fy) => page.mouse.click(canvas[0] + fx * canvas[2], canvas[1] + fy * canvas[3]);
  assert.deepEqual(await look(), { n: 0, colours: 0, playing: false, button: 'Play' });
  await click(0.25, 0.4);
  await page.waitForTimeout(400);
  const growing = await look();
  assert.ok(growing.playing && growing.button === 'Pause' && growing.n > 5, JSON.stringify(growing));
  const play = page.locator(`${name} button`, { hasText: /^(Play|Pause)$/ });
  await play.focus();
  await page.keyboard.press('Enter');
  const paused = await look();
  assert.ok(!paused.playing && paused.button === 'Play', JSON.stringify(paused));
  await page.waitForTimeout(400);
  assert.equal((await look()).n, paused.n, 'paused: no growth');
  await click(0.8, 0.5);
  const planted = await look();
  assert.ok(planted.colours === 2 && planted.n > paused.n && planted.n <= paused.n + 5 && !planted.playing, `a plant while paused places its seeds only: ${JSON.stringify(planted)}`);
  await page.waitForTimeout(400);
  assert.equal((await look()).n, planted.n, 'still paused after the plant');
  await play.click();
  await page.waitForTimeout(400);
  const again = await look();
  assert.ok(again.playing && again.button === 'Pause' && again.n > planted.n, JSON.stringify(again));
  await page.locator(`${name} button`, { hasText: 'Clear' }).click();
  await play.click();
  const fresh = await look();
  assert.ok(fresh.colours === 1 && fresh.n > 0 && fresh.playing, `Play on an empty canvas plants: ${JSON.stringify(fresh)}`);
  await context.close();

  const still = await open(env, 'explain.html', { reducedMotion: 'reduce' });
  await still.page.locator(name).scrollIntoViewIfNeeded();
  await ready(still.page, name);
  const box = await still.page.locator(name).boundingBox();
  await still.page.mouse.click(box.x + 100, box.y + 100);
  const one = await on(still.page, name, 'return { n: el.sampler.length, playing: el.animating }');
  await still.page.waitForTimeout(400);
  const later = await on(still.page, name, 'return { n: el.sampler.length, playing: el.animating, button: [...el.shadowRoot.querySelectorAll("button")].map((b) => b.textContent) }');
  assert.ok(one.n > 100 && !one.playing && later.n === one.n && !later.playing && later.button.includes('Play'), JSON.stringify({ one, later }));
  assert.deepEqual([...problems, ...still.problems], []);
  await still.context.close();
});

test('the five-seed figure plants from the keyboard: focus it, Enter or Space plants a cross in a new colour (was: pointer only)', async () => {
  const { page, problems, context } = await open(env, 'explain.html');
  const name = 'pt-five-seeds';
  await page.locator(name).scrollIntoViewIfNeeded();
  await ready(page, name);
  await page.locator(`${name} canvas`).focus();
  for (const key of ['Enter', ' ']) await page.keyboard.press(key);
  const got = await on(page, name, 'return { colours: el.colours, groups: new Set(el.sampler.groups).size, n: el.sampler.length, focused: el.shadowRoot.activeElement === el.canvas }');
  assert.ok(got.focused && got.colours === 2 && got.groups === 2 && got.n >= 6, JSON.stringify(got));
  assert.deepEqual(problems, []);
  await context.close();
});

test('the tiling figure: with wrap the 3×3 tiling has no pair closer than r; with wrap off it has some, across the seams', async () => {
  const { page, problems, context } = await open(env, 'explain.html');
  const name = 'pt-tiling';
  await page.locator(name).scrollIntoViewIfNeeded();
  await ready(page, name);
  assert.equal(await on(page, name, 'return el.wrap && el.tooClose'), 0);
  await page.locator(`${name} button`, { hasText: 'Wrap' }).click();
  const off = await on(page, name, 'return { wrap: el.wrap, close: el.tooClose, pressed: el.wrapButton.getAttribute("aria-pressed") }');
  assert.ok(!off.wrap && off.close > 0 && off.pressed === 'false', JSON.stringify(off));
  assert.deepEqual(problems, []);
  await context.close();
});

test('Bridson, stepped one step at a time: each status names the verb, the candidate count and the point index that the trace shows (was: "accepted" and "retires" swapped, unnoticed)', async () => {
  const { page, problems, context } = await open(env, 'explain.html');
  const name = 'pt-bridson-steps';
  await page.locator(name).scrollIntoViewIfNeeded();
  await ready(page, name);
  const got = await on(page, name, `
    el.seek(0);
    const bad = [], seen = { accepted: 0, retired: 0, seed: 0 };
    for (let i = 0; i < 400 && el.step() !== 0; i++) {
      const s = el.sampler, T = s.traceCandidates, n = T.length / 4, text = el.status.textContent;
      const what = text.slice(text.indexOf('active. ') + 8);
      let want;
      if (s.traceActive < 0) { want = 'Step 1 places the first seed, at random.'; seen.seed++; }
      else if (T[4 * (n - 1) + 2] === 0) {
        // Accepted: the last candidate is the new point, the last one in the set.
        want = 'Accepted candidate ' + n + ' of at most ' + s.tries + ' as point ' + (s.length - 1) + '.';
        if (s.lastIndex !== s.length - 1) bad.push('step ' + s.iterations + ': lastIndex ' + s.lastIndex);
        seen.accepted++;
      } else {
        // Retired: every candidate failed; the point is the active one the trace tried around.
        want = 'All ' + n + ' candidates were too close: point ' + s.traceActive + ' retires.';
        seen.retired++;
      }
      if (what !== want) bad.push('step ' + s.iterations + ': "' + what + '", the trace says "' + want + '"');
    }
    return { bad: bad.slice(0, 5), seen };`);
  assert.deepEqual(got.bad, []);
  assert.ok(got.seen.seed === 1 && got.seen.accepted > 20 && got.seen.retired > 20, JSON.stringify(got.seen));
  assert.deepEqual(problems, []);
  await context.close();
});

test('stipple: a bad image property says which image and why, replacing the old status; a good one after it stipples again (was: "cannot be drawn at 600×305 px", or the old status left showing)', async () => {
  const { page, problems, context } = await open(env, 'explain.html');
  await page.locator('pt-stipple').scrollIntoViewIfNeeded();
  await ready(page, 'pt-stipple');
  const status = () => on(page, 'pt-stipple', 'return el.status.textContent');
  // Growing, the status is written at most twice a second (SAY_MS): the first may not be there yet.
  await page.waitForFunction(() => /dots/.test(document.querySelector('pt-stipple').status.textContent), null, { timeout: 5000 });
  assert.match(await status(), /dots/);
  await on(page, 'pt-stipple', 'el.image = { width: NaN, height: 2, data: new Uint8ClampedArray(8) }');
  assert.match(await status(), /^The image given as the image property cannot be stippled: .*width/);
  await on(page, 'pt-stipple', 'el.image = new ImageData(4, 4)');
  // Growing, the status is written at most twice a second (SAY_MS): wait for it.
  await page.waitForFunction(() => /dots/.test(document.querySelector('pt-stipple').status.textContent), null, { timeout: 5000 });
  await on(page, 'pt-stipple', 'el.image = { width: 3, height: 2, data: new Uint8ClampedArray(8) }');
  assert.match(await status(), /^The image given as the image property cannot be stippled: .*4 \* width \* height/);
  assert.deepEqual(problems, []);
  await context.close();
});

test('stipple: grows live under the pair rule, dots sized by radius, dense where the picture is dark; an image property re-stipples; a bad src says so, all of its URL, and still after a rotation', async () => {
  const { page, problems, context } = await open(env, 'explain.html', { phone: true });
  await page.locator('pt-stipple').scrollIntoViewIfNeeded();
  await ready(page, 'pt-stipple').catch(async (e) => {
    throw new Error(`${e.message}: ${JSON.stringify(await on(page, 'pt-stipple', 'return [el.status.textContent, el.size, !!el.Sampler, el.shadowRoot.querySelector("canvas").checkVisibility({ contentVisibilityAuto: true })]'))} ${problems}`);
  });
  const early = await on(page, 'pt-stipple', 'return el.sampler.length');
  await page.waitForTimeout(1500);
  const later = await on(page, 'pt-stipple', 'return [el.sampler.length, el.sampler.isDone, el.art.expected]');
  assert.ok(later[0] > early + 200 && !later[1], `grows over seconds, not at once: ${early} then ${later}`);
  // The pair rule on the element's own set, and each dot drawn at its radius's size.
  const check = `
    el.animating = false;
    const s = el.sampler, P = s.positions, R = s.radii, n = s.length;
    let bad = 0;
    for (let i = 0; i < n; i++) for (let j = i + 1; j < n; j++) if (Math.hypot(P[2 * i] - P[2 * j], P[2 * i + 1] - P[2 * j + 1]) < Math.max(R[i], R[j])) bad++;
    const sizes = [], arc = el.ctx.arc.bind(el.ctx);
    el.ctx.arc = (x, y, d, a, b) => { sizes.push(d); return arc(x, y, d, a, b); };
    el.draw();
    el.ctx.arc = arc;
    const order = [...R.keys()].sort((a, b) => R[a] - R[b]);
    return { n, bad, drawn: sizes.length, grows: sizes[order[0]] < sizes[order[n - 1]], min: Math.min(...R), max: Math.max(...R) };`;
  const got = await on(page, 'pt-stipple', check);
  assert.equal(got.bad, 0);
  assert.equal(got.drawn, got.n);
  assert.ok(got.grows && got.max > 3 * got.min, JSON.stringify(got));
  // An ImageData, dark on the left and light on the right: far more dots on the left.
  const halves = await on(page, 'pt-stipple', `
    const img = new ImageData(20, 10);
    for (let i = 0; i < 200; i++) { const v = i % 20 < 10 ? 0 : 255; img.data.set([v, v, v, 255], 4 * i); }
    el.image = img;
    el.sampler.fill();
    const P = el.sampler.positions, w = el.art.pw;
    let left = 0; for (let i = 0; i < P.length; i += 2) if (P[i] < w / 2) left++;
    return [left, el.sampler.length - left];`);
  assert.ok(halves[0] > 10 * halves[1], `dark half ${halves[0]} dots, light half ${halves[1]}`);
  // Play on the finished stipple plays it again (was: the button did nothing).
  const full = await on(page, 'pt-stipple', 'el.draw(); return [el.sampler.isDone, el.sampler.length]');
  await page.locator('pt-stipple button', { hasText: 'Play' }).tap();
  await page.waitForTimeout(400);
  const again = await on(page, 'pt-stipple', 'return [el.sampler.isDone, el.sampler.length, el.animating]');
  assert.ok(full[0] && !again[0] && again[1] < full[1] && again[2], `${full} then ${again}`);
  // A long URL, shown whole: the line wraps it and grows to fit (was: cut off at the right).
  await on(page, 'pt-stipple', 'el.setAttribute("src", "/pictures/of_the_sea/at_dusk/from_the_cliff_above_the_harbour/no_such_picture.png")');
  await page.waitForTimeout(500);
  const said = await on(page, 'pt-stipple', `return { text: el.status.textContent, cut: (${CUT})(el.status) }`);
  assert.match(said.text, /could not be loaded/);
  assert.ok(!said.cut, `cut off: ${said.text}`);
  // The phone turned: the redraw says it again (was: the progress line replaced it).
  await page.setViewportSize({ width: 844, height: 390 });
  await page.waitForTimeout(400);
  assert.match(await on(page, 'pt-stipple', 'return el.status.textContent'), /could not be loaded/);
  // The only problem is the 404 asked for.
  assert.deepEqual(problems.filter((p) => !/404/.test(p)), []);
  await context.close();

  // Reduced motion: the stipple is there at once, complete.
  const still = await open(env, 'explain.html', { reducedMotion: 'reduce' });
  await still.page.locator('pt-stipple').scrollIntoViewIfNeeded();
  await ready(still.page, 'pt-stipple');
  assert.deepEqual(await on(still.page, 'pt-stipple', 'return [el.sampler.isDone, el.animating]'), [true, false]);
  await still.context.close();
});

test('stipple under reduced motion: shown finished, Restart draws another set, Play grows a set dot by dot (was: Restart redrew the same dots, and Play only said the picture was finished, where other figures played)', async () => {
  const { page, problems, context } = await open(env, 'explain.html', { reducedMotion: 'reduce' });
  const name = 'pt-stipple';
  await page.locator(name).scrollIntoViewIfNeeded();
  await ready(page, name);
  const set = `return { done: el.sampler.isDone, playing: el.animating, n: el.sampler.length, xy: Array.from(el.sampler.positions).map(Math.round).join(), text: el.status.textContent }`;
  const one = await on(page, name, set);
  await page.locator(`${name} button`, { hasText: 'Restart' }).click();
  const two = await on(page, name, set);
  assert.ok(one.done && two.done && !two.playing, JSON.stringify([one.n, two.n]));
  assert.notEqual(two.xy, one.xy, 'Restart drew the same dots');
  assert.match(two.text, /shown finished; Play grows it dot by dot/);
  await page.locator(`${name} button`, { hasText: 'Play' }).click();
  // A new set, growing: part-way, its status saying so and no longer that it is still.
  await page.waitForFunction((n) => { const el = document.querySelector(n); return el.animating && el.sampler.length > 0 && !el.sampler.isDone; }, name);
  await page.locator(`${name} button`, { hasText: 'Pause' }).click();
  const three = await on(page, name, set);
  assert.ok(!three.done && three.n < two.n, JSON.stringify([three.n, two.n]));
  assert.match(three.text, /dots so far/);
  assert.doesNotMatch(three.text, /shown finished/);
  assert.deepEqual(problems, []);
  await context.close();
});

test('dart throwing under reduced motion: shown finished, Restart throws another set, Play throws one dart by dart (was: Play and Restart did nothing visible, then Play was off on the finished square)', async () => {
  const { page, problems, context } = await open(env, 'explain.html', { reducedMotion: 'reduce' });
  const name = 'pt-dart-throwing';
  await page.locator(name).scrollIntoViewIfNeeded();
  await ready(page, name);
  const look = `const b = [...el.shadowRoot.querySelectorAll('button')].find((x) => /^(Play|Pause)$/.test(x.textContent)); return { kept: el.stats.accepted, attempts: el.stats.attempts, text: el.status.textContent, play: b.disabled }`;
  const one = await on(page, name, look);
  assert.ok(one.attempts > 0 && !one.play, JSON.stringify(one));
  assert.match(one.text, /Motion is reduced, so it is shown finished; Play throws it dart by dart, Restart throws another set/);
  await page.locator(`${name} button`, { hasText: 'Restart' }).click();
  const two = await on(page, name, look);
  assert.ok(two.attempts > 0 && !two.play, JSON.stringify(two));
  assert.notDeepEqual([two.kept, two.attempts], [one.kept, one.attempts], 'Restart threw the same darts');
  // Play: a new square, thrown while the reader watches (fewer darts than the finished one).
  await page.locator(`${name} button`, { hasText: 'Play' }).click();
  await page.waitForFunction((n) => { const el = document.querySelector(n); return el.animating && el.stats.attempts > 0; }, name);
  await page.locator(`${name} button`, { hasText: 'Pause' }).click();
  const three = await on(page, name, look);
  assert.ok(three.attempts < two.attempts / 4, JSON.stringify([three, two]));
  assert.doesNotMatch(three.text, /shown finished/);
  assert.deepEqual(problems, []);
  await context.close();
});

test('five seeds: a plant that takes, after one with no room, says its counts at once (was: "No room there" stood 2.5 s over a new colour, for good while paused or under reduced motion)', async () => {
  const { page, problems, context } = await open(env, 'explain.html', { phone: true, reducedMotion: 'reduce' });
  const name = 'pt-five-seeds';
  await page.locator(name).scrollIntoViewIfNeeded();
  await ready(page, name);
  const box = await page.locator(`${name} canvas`).boundingBox();
  const at = (u, v) => [box.x + u * box.width, box.y + v * box.height];
  await page.touchscreen.tap(...at(0.2, 0.3));
  await page.touchscreen.tap(...at(0.2, 0.3));
  assert.match(await on(page, name, 'return el.status.textContent'), /^No room there/);
  const before = await on(page, name, 'return el.colours');
  await page.touchscreen.tap(...at(0.85, 0.8));
  const after = await on(page, name, 'return { colours: el.colours, text: el.status.textContent }');
  assert.equal(after.colours, before + 1, JSON.stringify(after));
  assert.doesNotMatch(after.text, /^No room there/);
  assert.match(after.text, new RegExp(`${after.colours} colours`));
  assert.deepEqual(problems, []);
  await context.close();
});
