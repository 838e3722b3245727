// The hero's clicks (issue 11): each is seen, none silently does nothing.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { start, open, defineAll } from './helpers.mjs';

let env;
before(async () => { env = await start(); });
after(async () => { await env?.close(); });

const BODY = `<!doctype html><meta charset="utf-8"><body><script type="module" src="/js/poisson-tree.js"></script>`;

async function hero(name, attrs, options = {}) {
  const o = await open(env, name, { body: BODY, ...options });
  await o.page.evaluate((attrs) => {
    const el = document.createElement('poisson-tree');
    // The width of the viewport up to 600 px: the same element on a phone and a desktop.
    Object.assign(el.style, { width: 'min(600px, 100vw)', height: '360px' });
    for (const [k, v] of Object.entries(attrs)) el.setAttribute(k, v);
    document.body.style.margin = '0';
    document.body.append(el);
    window.el = el;
  }, attrs);
  await o.page.waitForFunction(() => el.sampler?.length > 0, null, { timeout: 15000 });
  return o;
}

/** A real click (desktop) or tap (phone) at (x, y) in the page. */
const press = (page, phone, x, y) => (phone ? page.touchscreen.tap(x, y) : page.mouse.click(x, y));

for (const phone of [false, true]) {
  const at = phone ? 'on a 390×844 phone (tap)' : 'at 960×540 (click)';

  test(`reduced motion: a click plants the clicked colour ${at} (was: regrown in the first colour, the cross rejected)`, async () => {
    const { page, context, problems } = await hero('clicks-reduced.html', { seed: '2' }, { reducedMotion: 'reduce', phone });
    // A still picture at once: a share of the canvas grown, no frames running.
    assert.equal(await page.evaluate(() => el.state), 'growing');
    const box = await page.locator('poisson-tree').boundingBox();
    // The spot farthest from the first region's seed, where there is room.
    const [fx, fy] = await page.evaluate(() => { const P = el.sampler.positions, r = el.getBoundingClientRect(); return [P[0] < r.width / 2 ? 0.9 : 0.1, P[1] < r.height / 2 ? 0.9 : 0.1]; });
    const n0 = await page.evaluate(() => el.sampler.length);
    await press(page, phone, box.x + fx * box.width, box.y + fy * box.height);
    const got = await page.evaluate(() => {
      const g = [...el.sampler.groups];
      return { n: g.length, groups: [...new Set(g)], last: g.at(-1) };
    });
    assert.ok(got.n > n0 + 100, `grown at once: ${n0} -> ${got.n} points`);
    assert.equal(got.groups.length, 2, 'two regions: the first and the click');
    assert.ok(got.groups.includes(0) && got.groups.some((g) => g >= 1), `the click's group beside the automatic seed's 0 (${got.groups})`);
    assert.deepEqual(problems, []);
    await context.close();
  });

  test(`normal motion: a click on a saturated canvas starts a fresh one from the spot, in the clicked colour, which grows to saturation again ${at} (was: only the reduced-motion test covered it)`, async () => {
    const { page, context, problems } = await hero('clicks-saturated.html', { seed: '3', speed: '100000' }, { phone });
    await page.waitForFunction(() => el.state === 'saturated', null, { timeout: 20000 });
    // Paused, so that the fresh canvas is seen as the click left it (at this pace it would
    // saturate again within a frame or two); the click itself works the same paused.
    const before = await page.evaluate(() => (el.pause(), { n: el.sampler.length, cycles: el.cycles }));
    const box = await page.locator('poisson-tree').boundingBox();
    const [cx, cy] = [box.width / 3, box.height / 2];
    await press(page, phone, box.x + cx, box.y + cy);
    const got = await page.evaluate(() => {
      const s = el.sampler, P = s.positions;
      return { state: el.state, n: s.length, first: [P[0], P[1]], parent0: s.parents[0], groups: [...new Set(s.groups)], r: s.radius };
    });
    assert.equal(got.state, 'growing', 'growing again');
    assert.ok(got.n < before.n / 2, `a fresh canvas: ${got.n} points, was ${before.n}`);
    assert.ok(Math.hypot(got.first[0] - cx, got.first[1] - cy) < 3 * got.r, `the first seed at the click: ${got.first} vs ${[cx, cy]}`);
    assert.equal(got.parent0, -1);
    assert.equal(got.groups.length, 1, 'one region: the click');
    assert.ok(got.groups[0] >= 1, `the click's group, not the automatic seed's 0 (${got.groups})`);
    await page.evaluate(() => el.play());
    await page.waitForFunction(() => el.state === 'saturated', null, { timeout: 20000 });
    const after = await page.evaluate(() => ({ n: el.sampler.length, groups: [...new Set(el.sampler.groups)], cycles: el.cycles }));
    assert.ok(after.n > 0.9 * before.n, `saturated again: ${after.n} points, was ${before.n}`);
    assert.deepEqual(after.groups, got.groups);
    assert.deepEqual(problems, []);
    await context.close();
  });

  test(`a click on grown canvas shows a ring and uses no colour ${at} (was: nothing happened)`, async () => {
    const { page, context, problems } = await hero('clicks-grown.html', { seed: '5', speed: '4000' }, { phone });
    // Paused in the same task that sees 500 points: still growing, not yet saturated (a click on
    // a saturated canvas starts a fresh one, which is another test; under load a separate pause
    // had come after saturation).
    await page.waitForFunction(() => el.sampler.length > 500 && (el.pause(), true), null, { timeout: 15000 });
    assert.equal(await page.evaluate(() => el.state), 'growing');
    // A real click on the first seed's spot, long since packed.
    const [x, y] = await page.evaluate(() => { const r = el.getBoundingClientRect(), p = el.sampler.positions; return [r.left + p[0], r.top + p[1]]; });
    const before = await page.evaluate(() => ({ n: el.sampler.length, groups: [...new Set(el.sampler.groups)] }));
    await press(page, phone, x, y);
    const got = await page.evaluate(() => {
      const ring = el.shadowRoot.querySelector('[part=ring]'), n = el.sampler.length;
      const w = el.getBoundingClientRect().width;
      const next = el.addSeeds(w - 2, 2) > 0 ? el.sampler.groups[el.sampler.length - 1] : null;
      return { n, ring: !!ring, animating: ring?.getAnimations().length, colour: ring && getComputedStyle(ring).borderTopColor, next };
    });
    assert.equal(got.n, before.n, 'the click placed nothing');
    assert.ok(got.ring && got.animating === 1, 'a ring, animating');
    assert.match(got.colour, /^rgb/);
    // The failed click took no group: the next one that lands is group 1 or the next free colour.
    assert.deepEqual(before.groups, [0]);
    if (got.next !== null) assert.ok(got.next >= 1 && got.next <= 7, `next group ${got.next}`);
    await page.waitForFunction(() => el.shadowRoot.querySelectorAll('[part=ring]').length === 0, null, { timeout: 10000 });
    assert.deepEqual(problems, []);
    await context.close();
  });
}

test('a new colour differs from the colours near the click (was: the palette cycled, neighbours could match)', async () => {
  // Three colours: plain cycling would soon give a click the colour of a region beside it.
  // speed 1: next to nothing grows before the pause, so every run starts from the same state.
  const { page, context, problems } = await hero('clicks-colours.html', { seed: '9', radius: '6', palette: 'red lime blue', speed: '1' });
  const clashes = await page.evaluate(() => {
    // Paused, and grown by hand between clicks: the same run whatever the machine's load.
    el.pause();
    const s = () => el.sampler, L = el.palette.length;
    const out = [];
    let landed = 0;
    for (let k = 0; k < 20; k++) {
      const x = 40 + ((k * 173) % 520), y = 30 + ((k * 97) % 300);
      const P = s().positions, g = s().groups, r = s().radius;
      const near = new Set();
      for (let i = 0; i < s().length; i++) if ((P[2 * i] - x) ** 2 + (P[2 * i + 1] - y) ** 2 < (8 * r) ** 2) near.add(g[i] % L);
      const before = s().length;
      if (el.addSeeds(x, y) === 0) continue;
      landed++;
      const colour = s().groups[before] % L;
      if (near.has(colour) && near.size < L) out.push({ k, colour, near: [...near] });
      s().stepPoints(80);
    }
    return { out, landed, n: s().length };
  });
  assert.ok(clashes.landed >= 10, `${clashes.landed} clicks landed (${clashes.n} points)`);
  assert.deepEqual(clashes.out, []);
  assert.deepEqual(problems, []);
  await context.close();
});

test('the keyboard plants seeds too: focus the hero, press Enter (was: mouse only)', async () => {
  const { page, context, problems } = await hero('clicks-keys.html', { seed: '3' });
  await page.evaluate(() => el.pause());
  await page.keyboard.press('Tab');
  const focused = await page.evaluate(() => el.shadowRoot.activeElement?.localName);
  assert.equal(focused, 'canvas', 'Tab reaches the canvas');
  let planted = 0;
  for (let i = 0; i < 5; i++) {
    const before = await page.evaluate(() => el.sampler.length);
    await page.keyboard.press(i % 2 ? ' ' : 'Enter');
    const got = await page.evaluate((n) => ({ n: el.sampler.length - n, rings: el.shadowRoot.querySelectorAll('[part=ring]').length }), before);
    assert.ok(got.n > 0 || got.rings > 0, `press ${i}: no seeds and no ring`);
    planted += got.n;
  }
  assert.ok(planted > 0, 'some presses planted seeds');
  assert.deepEqual(problems, []);
  await context.close();
});

test('every canvas on both pages has a role and a label saying what it shows (was: none), and the lifecycle\'s context', async () => {
  for (const path of ['index.html', 'explain.html']) {
    const { page, context, problems } = await open(env, path);
    await defineAll(page);
    // getContext on a canvas that has one returns it: its attributes are the ones it was made with.
    const labels = await page.evaluate(() => [...document.querySelectorAll('*')].filter((e) => e.shadowRoot)
      .flatMap((e) => [...e.shadowRoot.querySelectorAll('canvas')].map((c) => ({ tag: e.localName, role: c.getAttribute('role'), label: c.getAttribute('aria-label') ?? '', desynchronized: c.getContext('2d').getContextAttributes().desynchronized }))));
    assert.ok(labels.length >= 1, path);
    for (const l of labels) {
      assert.equal(l.role, 'img', `${path} ${l.tag}`);
      assert.ok(l.label.length > 40, `${path} ${l.tag}: "${l.label}"`);
      // Made by the Surface (CONTEXT in js/core/surface.js), not by the element: without the
      // attribute a full-screen canvas costs the main thread a copy of itself every frame.
      assert.equal(l.desynchronized, true, `${path} ${l.tag}: its own context, not the Surface's`);
    }
    assert.deepEqual(problems, []);
    await context.close();
  }
});

test('on a phone the hero page says "tap", and its text panel keeps clear of the edges and most of the screen (was: 28 %, flush right, "Click")', async () => {
  const { page, context, problems } = await open(env, 'index.html', { viewport: { width: 390, height: 844 } });
  const box = await page.evaluate(() => {
    const p = document.querySelector('.hero-text'), r = p.getBoundingClientRect();
    return { left: r.left, right: innerWidth - r.right, bottom: innerHeight - r.bottom, share: r.height / innerHeight, text: p.textContent };
  });
  assert.ok(box.left >= 8 && box.right >= 8 && box.bottom >= 8, JSON.stringify(box));
  assert.ok(box.share <= 0.25, `the panel takes ${(100 * box.share).toFixed(0)} % of the screen`);
  assert.match(box.text, /tap/);
  assert.deepEqual(problems, []);
  await context.close();
});
