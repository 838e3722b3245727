// The hero under ordinary misuse (issue 13's table): hidden and shown, moved into an iframe that
// is then removed, bad and huge attributes, no size at all. Each test is named after what broke.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { start, open } from './helpers.mjs';

let env;
before(async () => { env = await start(); });
after(async () => { await env?.close(); });

const BODY = `<!doctype html><meta charset="utf-8"><body><script type="module" src="/js/poisson-tree.js"></script>`;

/** A page with one hero of `w`×`h` CSS px (CSSOM, as the CSP wants), growing slowly. */
async function hero(name, { w = '400px', h = '200px', attrs = {} } = {}) {
  const env2 = await open(env, name, { body: BODY });
  await env2.page.evaluate(({ w, h, attrs }) => {
    const el = document.createElement('poisson-tree');
    // No display here: an inline display would outrank [hidden], as on any element.
    Object.assign(el.style, { width: w, height: h });
    for (const [k, v] of Object.entries(attrs)) el.setAttribute(k, v);
    document.body.append(el);
    window.el = el;
  }, { w, h, attrs });
  return env2;
}

test('hidden pauses and keeps the tree (was: thrown away and restarted when shown)', async () => {
  const { page, context, problems } = await hero('misuse-hidden.html', { attrs: { speed: '300', seed: '4' } });
  await page.waitForFunction(() => el.sampler?.length > 30, null, { timeout: 15000 });
  // Polled, not timed: on a loaded machine the observers may take a while to report.
  const before = await page.evaluate(async () => {
    el.hidden = true;
    // Hidden: wait (up to 10 s) until two reads 300 ms apart agree: it has stopped.
    for (let i = 0, last = -1; i < 30 && el.sampler.length !== last; i++) {
      last = el.sampler.length;
      await new Promise((r) => setTimeout(r, 300));
    }
    return { sampler: el.sampler, n: el.sampler.length, first: [...el.sampler.positions.slice(0, 20)] };
  });
  const hiddenGrowth = await page.evaluate(async (n) => {
    await new Promise((r) => setTimeout(r, 400));
    return el.sampler.length - n;
  }, before.n);
  assert.equal(hiddenGrowth, 0, 'no growth while hidden');
  const after = await page.evaluate(async (n) => {
    const s = el.sampler;
    el.hidden = false;
    // Shown: wait (up to 10 s) for it to grow on.
    for (let i = 0; i < 100 && el.sampler.length <= n; i++) await new Promise((r) => setTimeout(r, 100));
    return { same: s === el.sampler, n: el.sampler.length, first: [...el.sampler.positions.slice(0, 20)] };
  }, before.n);
  assert.ok(after.same, 'the same sampler');
  assert.deepEqual(after.first, before.first, 'the same first points');
  assert.ok(after.n > before.n, 'and it grows on once shown');
  assert.deepEqual(problems, []);
  await context.close();
});

test('an element whose iframe is removed stops its loop and frees its sampler (was: kept animating)', async () => {
  const { page, context, problems } = await open(env, 'misuse-iframe.html', { body: BODY });
  const result = await page.evaluate(async () => {
    const frame = document.createElement('iframe');
    document.body.append(frame);
    const el = document.createElement('poisson-tree');
    Object.assign(el.style, { display: 'block', width: '250px', height: '120px' });
    el.setAttribute('speed', '200');
    el.frameStats = [];
    frame.contentDocument.body.append(el);
    const until = async (f) => { for (let i = 0; i < 300 && !f(); i++) await new Promise((r) => setTimeout(r, 20)); return f(); };
    const grew = await until(() => el.frameStats.length > 5);
    frame.remove();
    await new Promise((r) => setTimeout(r, 100));
    const frames = el.frameStats.length;
    await new Promise((r) => setTimeout(r, 800));
    return { grew, moreFrames: el.frameStats.length - frames, sampler: el.sampler };
  });
  assert.ok(result.grew, 'it grew inside the iframe');
  assert.equal(result.moreFrames, 0, 'no frames after the iframe went away');
  assert.equal(result.sampler, null, 'the sampler was freed');
  assert.deepEqual(problems, []);
  await context.close();
});

test('a bad attribute warns once, however many valid changes follow (was: a warning per change)', async () => {
  const { page, context } = await hero('misuse-warn.html', { attrs: { radius: 'huge' } });
  const warnings = [];
  page.on('console', (m) => m.type() === 'warning' && warnings.push(m.text()));
  await page.waitForFunction(() => el.sampler, null, { timeout: 15000 });
  await page.evaluate(async () => {
    for (let i = 0; i < 10; i++) el.setAttribute('tries', String(10 + i));
    await new Promise((r) => setTimeout(r, 200));
  });
  // The first warning came before the listener; none since.
  assert.deepEqual(warnings, []);
  await page.evaluate(() => el.setAttribute('radius', 'still bad'));
  await page.waitForTimeout(100);
  assert.equal(warnings.length, 1, 'a new bad value warns once');
  assert.match(warnings[0], /ignoring radius="still bad".*; using 8$/);
  // Issue 34 (F9): the fallback as it is, not its stand-in value (was: "using undefined", "using 0").
  await page.evaluate(() => { el.setAttribute('seed', '-1'); el.setAttribute('speed', 'fast'); });
  await page.waitForTimeout(100);
  assert.match(warnings[1] ?? '', /ignoring seed="-1".*; using a random seed$/);
  assert.match(warnings[2] ?? '', /ignoring speed="fast".*; using auto$/);
  await context.close();
});

test('huge attributes and palettes are refused before parsing (was: setAttribute blocked 8.3 s)', async () => {
  const { page, context, problems } = await hero('misuse-huge.html', { attrs: { seed: '1' } });
  const warnings = [];
  page.on('console', (m) => m.type() === 'warning' && warnings.push(m.text()));
  await page.waitForFunction(() => el.sampler, null, { timeout: 15000 });
  const got = await page.evaluate(() => {
    el.setAttribute('palette', 'red '.repeat(250_000));
    const huge = el.palette.length;
    el.setAttribute('palette', Array.from({ length: 300 }, (_, i) => `#${(i + 256).toString(16)}`).join(' '));
    const many = el.palette.length;
    el.setAttribute('palette', 'red blue');
    return { huge, many, ok: el.palette };
  });
  assert.equal(got.huge, 7, 'the default palette');
  assert.equal(got.many, 7, 'the default palette');
  assert.deepEqual(got.ok, ['red', 'blue']);
  assert.ok(warnings.some((w) => /at most 4096 characters/.test(w) && w.length < 400), warnings.join('\n'));
  assert.ok(warnings.some((w) => /up to 256 CSS colours/.test(w)), warnings.join('\n'));
  assert.deepEqual(problems, []);
  await context.close();
});

test('a canvas too large for its radius says so: state "error" and an error event naming the grid cap; a resize that fits grows (was: "idle" for good, a console warning only)', async () => {
  const { page, context } = await open(env, 'misuse-cap.html', { body: BODY });
  const got = await page.evaluate(async () => {
    const el = document.createElement('poisson-tree');
    Object.assign(el.style, { display: 'block', width: '3200px', height: '3200px' });
    el.setAttribute('radius', '1');
    const events = [];
    el.addEventListener('error', (e) => events.push(e.message));
    document.body.append(el);
    window.el = el;
    for (let i = 0; i < 300 && !events.length; i++) await new Promise((r) => setTimeout(r, 20));
    return { events, state: el.state, sampler: el.sampler };
  });
  assert.equal(got.state, 'error');
  assert.equal(got.sampler, null);
  assert.equal(got.events.length, 1);
  assert.match(got.events[0], /cells/);
  await page.evaluate(() => Object.assign(el.style, { width: '300px', height: '200px' }));
  await page.waitForFunction(() => el.sampler?.length > 0 && el.state === 'growing', null, { timeout: 15000 });
  await context.close();
});

test('no size at all degrades quietly, and a later size starts the tree', async () => {
  const { page, context, problems } = await hero('misuse-zero.html', { w: '0px', h: '0px' });
  await page.waitForTimeout(500);
  assert.equal(await page.evaluate(() => el.sampler), null);
  await page.evaluate(() => Object.assign(el.style, { width: '120px', height: '80px' }));
  await page.waitForFunction(() => el.sampler?.length > 0, null, { timeout: 15000 });
  assert.deepEqual(problems, []);
  await context.close();
});

test('every element renders or degrades quietly at any size, past the canvas limits too (was: uncaught errors, blank figures)', async () => {
  const { page, context, problems } = await open(env, 'misuse-sizes.html', {
    body: `<!doctype html><meta charset="utf-8"><body>
<script type="module" src="/js/poisson-tree.js"></script><script type="module" src="/js/explain.js"></script>`,
  });
  const tags = ['poisson-tree', 'pt-random-vs-poisson', 'pt-dart-throwing', 'pt-grid-cell', 'pt-bridson-steps', 'pt-five-seeds', 'pt-voronoi', 'pt-spectrum', 'pt-tiling'];
  const sizes = [[0, 0], [1, 1], [8, 400], [400, 60], [4000, 3000], [70000, 50]];
  const seen = await page.evaluate(async ({ tags, sizes }) => {
    const out = [];
    // A tag's six sizes side by side (each element is on its own), given two frames and a
    // quarter of a second to size and draw.
    for (const tag of tags) {
      const els = sizes.map(([w, h]) => {
        const el = document.createElement(tag);
        Object.assign(el.style, { width: `${w}px`, height: `${h}px` });
        document.body.append(el);
        return el;
      });
      await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
      await new Promise((r) => setTimeout(r, 250));
      els.forEach((el, i) => {
        const c = el.shadowRoot.querySelector('canvas');
        out.push({ tag, w: sizes[i][0], h: sizes[i][1], cw: c.width, ch: c.height });
        el.remove();
      });
    }
    return out;
  }, { tags, sizes });
  // Each drew at a size it can hold within that time (so the limits below are not read off
  // canvases never sized).
  for (const s of seen.filter((s) => s.w === 4000)) assert.equal(s.cw, 4000, `${s.tag} at 4000x3000: a ${s.cw}x${s.ch} canvas`);
  for (const s of seen) {
    assert.ok(s.cw <= 16384 && s.ch <= 16384 && s.cw * s.ch <= 2 ** 25, `${s.tag} at ${s.w}x${s.h}: a ${s.cw}x${s.ch} canvas`);
  }
  assert.deepEqual(problems, []);
  await context.close();
});
