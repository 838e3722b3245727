// The pages as readers and site owners meet them (issue 32): a swipe plants nothing, reduced
// motion still teaches, the controls say what they do, the hero themes from CSS and a light
// page, the README snippet works under the project's CSP, the hero's backing store is capped,
// a saturated click fades, a resize keeps every colour.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { start, open, ready, on } from './helpers.mjs';
import { CSP } from '../../tools/serve.mjs';

let env;
before(async () => { env = await start(); });
after(async () => { await env?.close(); });

const BODY = `<!doctype html><meta charset="utf-8"><body><script type="module" src="/js/poisson-tree.js"></script>`;

/** A hero alone in a page, `attrs` its attributes, `css` set on it through the CSSOM. */
async function hero(name, attrs = {}, options = {}, css = {}) {
  const o = await open(env, name, { body: BODY, ...options });
  await o.page.evaluate(([attrs, css]) => {
    const el = document.createElement('poisson-tree');
    Object.assign(el.style, { width: 'min(600px, 100vw)', height: '360px' });
    for (const [k, v] of Object.entries(css)) el.style.setProperty(k, v);
    for (const [k, v] of Object.entries(attrs)) el.setAttribute(k, v);
    document.body.style.margin = '0';
    document.body.append(el);
    window.el = el;
  }, [attrs, css]);
  await o.page.waitForFunction(() => el.sampler?.length > 0, null, { timeout: 15000 });
  return o;
}

/** A finger pressed at (x, y), moved by (dx, dy) in `steps`, and lifted: a swipe (CDP touch). */
async function swipe(page, x, y, dx, dy, steps = 8) {
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x, y }] });
  for (let k = 1; k <= steps; k++) {
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x: x + (dx * k) / steps, y: y + (dy * k) / steps }] });
  }
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  await cdp.detach();
}

/** The RGBA of the screen at (x, y), from a screenshot (what the reader sees, page and all). */
async function pixel(page, x, y) {
  const png = await page.screenshot({ clip: { x, y, width: 1, height: 1 } });
  return page.evaluate(async (b64) => {
    const img = new Image();
    img.src = `data:image/png;base64,${b64}`;
    await img.decode();
    const c = new OffscreenCanvas(1, 1), g = c.getContext('2d');
    g.drawImage(img, 0, 0);
    return [...g.getImageData(0, 0, 1, 1).data];
  }, png.toString('base64'));
}

test('a swipe over a figure or the hero plants nothing; a tap plants (was: planted on pointerdown, one swipe 26 points)', async () => {
  const { page, problems, context } = await open(env, 'explain.html', { phone: true });
  const name = 'pt-five-seeds';
  await page.locator(name).scrollIntoViewIfNeeded();
  await ready(page, name);
  const b = await page.locator(name).boundingBox();
  // Up the page, as a reader scrolls: the browser takes the touch over (pointercancel).
  await swipe(page, b.x + b.width / 2, b.y + 150, 0, -120);
  await page.waitForTimeout(200);
  assert.equal(await on(page, name, 'return el.sampler.length'), 0, 'a scrolling swipe planted');
  // Where the figure is once the scroll has settled (no scroll for 10 frames: a touch during a
  // fling only stops the fling, and a loaded machine flings for longer than any fixed wait);
  // the tap's click comes after its pointerup.
  await page.evaluate(() => new Promise((ok) => {
    let y = scrollY, still = 0;
    const look = () => { still = scrollY === y ? still + 1 : 0; y = scrollY; if (still >= 10) ok(); else requestAnimationFrame(look); };
    requestAnimationFrame(look);
  }));
  // Through the canvas's locator: Playwright taps once the canvas holds still and is what the
  // point hits (a tap at coordinates read before a late fling ended missed it on a loaded CI).
  const canvas = page.locator(`${name} canvas`), c = await canvas.boundingBox();
  await canvas.tap({ position: { x: c.width / 2, y: Math.min(120, c.height / 2) } });
  const planted = await page.waitForFunction((n) => document.querySelector(n).sampler.length >= 1, name, { timeout: 5000 }).then(() => true, () => false);
  assert.ok(planted, 'a tap plants');
  assert.deepEqual(problems, []);
  await context.close();

  // Sideways over the hero, which nothing scrolls: the finger moves past the slop, no cancel.
  const h = await hero('swipe.html', { seed: '4' }, { phone: true });
  await h.page.evaluate(() => el.pause());
  const before = await h.page.evaluate(() => ({ n: el.sampler.length, groups: new Set(el.sampler.groups).size }));
  await swipe(h.page, 60, 200, 200, 30);
  await h.page.waitForTimeout(100);
  assert.deepEqual(await h.page.evaluate(() => ({ n: el.sampler.length, groups: new Set(el.sampler.groups).size })), before);
  await h.page.touchscreen.tap(300, 300);
  assert.equal(await h.page.evaluate(() => new Set(el.sampler.groups).size), before.groups + 1, 'a tap on the hero plants a colour');
  assert.deepEqual(h.problems, []);
  await h.context.close();
});

test('reduced motion: two taps give two colours that grow at once, in the figure and the hero (was: the first tap filled the canvas, the second had no room)', async () => {
  const { page, problems, context } = await open(env, 'explain.html', { phone: true, reducedMotion: 'reduce' });
  const name = 'pt-five-seeds';
  await page.locator(name).scrollIntoViewIfNeeded();
  await ready(page, name);
  const b = await page.locator(name).boundingBox();
  await page.touchscreen.tap(b.x + 0.25 * b.width, b.y + 80);
  const one = await on(page, name, 'return { n: el.sampler.length, done: el.sampler.isDone, playing: el.animating }');
  assert.ok(one.n > 50 && !one.done && !one.playing, `one tap: grown at once, not full, still ${JSON.stringify(one)}`);
  await page.touchscreen.tap(b.x + 0.75 * b.width, b.y + 200);
  const two = await on(page, name, 'return { n: el.sampler.length, groups: new Set(el.sampler.groups).size, colours: el.colours }');
  assert.ok(two.groups === 2 && two.colours === 2 && two.n > one.n, JSON.stringify(two));
  // The animated figures show a still end state: dart throwing has thrown its darts.
  await page.locator('pt-dart-throwing').scrollIntoViewIfNeeded();
  await ready(page, 'pt-dart-throwing');
  const darts = await on(page, 'pt-dart-throwing', 'return { attempts: el.stats.attempts, kept: el.stats.accepted, playing: el.animating, text: el.status.textContent }');
  assert.ok(darts.attempts > 1000 && darts.kept > 50 && !darts.playing && !/^0 darts/.test(darts.text), JSON.stringify(darts));
  assert.deepEqual(problems, []);
  await context.close();

  const h = await hero('reduced.html', { seed: '2' }, { reducedMotion: 'reduce' });
  const first = await h.page.evaluate(() => ({ state: el.state, n: el.sampler.length, groups: [...new Set(el.sampler.groups)] }));
  assert.ok(first.state === 'growing' && first.n > 100 && first.groups.length === 1, JSON.stringify(first));
  // Near the corner farthest from the first region's seed (clear of the Pause button).
  const [cx, cy] = await h.page.evaluate(() => { const P = el.sampler.positions; return [P[0] < 300 ? 480 : 60, P[1] < 180 ? 320 : 60]; });
  await h.page.mouse.click(cx, cy);
  const after = await h.page.evaluate(() => ({ n: el.sampler.length, groups: [...new Set(el.sampler.groups)], first: el.sampler.groups[0] }));
  assert.ok(after.groups.length === 2 && after.first === 0 && after.n > first.n, `the click's colour beside the first, not a swapped picture: ${JSON.stringify(after)}`);
  assert.deepEqual(h.problems, []);
  await h.context.close();
});

test('Play/Pause says what a press does and carries no inverted aria-pressed; the status is live only when still; slider names hold no values (was: "Play", pressed; 10 announcements in 5 s; "r 24")', async () => {
  const { page, problems, context } = await open(env, 'explain.html');
  const name = 'pt-dart-throwing';
  await page.locator(name).scrollIntoViewIfNeeded();
  await ready(page, name);
  const play = page.locator(`${name} button`, { hasText: /^(Play|Pause)$/ });
  const state = () => play.evaluate((b) => ({ text: b.textContent, pressed: b.getAttribute('aria-pressed') }));
  assert.deepEqual(await state(), { text: 'Pause', pressed: null }, 'playing');
  // Count what a screen reader would hear: changes of the status while it is a live region.
  await on(page, name, `window.heard = 0; new MutationObserver(() => { if (el.status.getAttribute('aria-live') !== 'off') window.heard++; })
    .observe(el.status, { childList: true, characterData: true, subtree: true });`);
  await page.waitForTimeout(1500);
  assert.equal(await page.evaluate(() => window.heard), 0, 'nothing announced while it plays');
  await play.click();
  assert.deepEqual(await state(), { text: 'Play', pressed: null }, 'paused');
  await page.waitForTimeout(100);
  assert.ok((await page.evaluate(() => window.heard)) >= 1, 'the pause is announced');
  assert.equal(await on(page, name, 'return el.status.getAttribute("aria-live")'), 'polite');
  await page.locator('pt-bridson-steps').scrollIntoViewIfNeeded();
  await ready(page, 'pt-bridson-steps');
  // The names Chromium gives a screen reader (its accessibility tree, through CDP).
  const cdp = await context.newCDPSession(page);
  const { nodes } = await cdp.send('Accessibility.getFullAXTree');
  const sliders = nodes.filter((n) => n.role?.value === 'slider').map((n) => n.name?.value);
  for (const slider of ['step', 'steps/s', 'r', 'k']) assert.ok(sliders.includes(slider), `a slider named "${slider}": ${JSON.stringify(sliders)}`);
  assert.deepEqual(problems, []);
  await context.close();
});

test('the hero from the keyboard: a focus ring inside its box, arrow keys move where Enter plants, and the plant is announced (was: ring clipped, a random spot, silence)', async () => {
  const { page, problems, context } = await hero('keys.html', { seed: '3' });
  await page.evaluate(() => el.pause());
  await page.keyboard.press('Tab');
  assert.equal(await page.evaluate(() => el.shadowRoot.activeElement?.localName), 'canvas');
  // The ring: the focus colour (#58a6ff) along the inside of the box's left edge, at mid height.
  const [r, g, b] = await pixel(page, 2, 180);
  assert.ok(Math.abs(r - 0x58) < 40 && Math.abs(g - 0xa6) < 40 && Math.abs(b - 0xff) < 40, `no focus ring inside the box: ${[r, g, b]}`);
  for (const key of ['ArrowRight', 'ArrowRight', 'ArrowDown']) await page.keyboard.press(key);
  await page.keyboard.press('Enter');
  const got = await page.evaluate(() => {
    const s = el.sampler, g = s.groups, P = s.positions, mine = [];
    for (let i = 0; i < s.length; i++) if (g[i] === g[s.length - 1]) mine.push([P[2 * i], P[2 * i + 1]]);
    return { mine, group: g[s.length - 1] };
  });
  // From the centre (300, 180), two steps right and one down of 4r (r = 8): a cross at (364, 212),
  // arms 1.2r (paused: nothing grew from it).
  const cross = [[0, 0], [1, 0], [-1, 0], [0, 1], [0, -1]].map(([dx, dy]) => [364 + 9.6 * dx, 212 + 9.6 * dy]);
  assert.ok(got.group > 0 && got.mine.length > 0, JSON.stringify(got));
  for (const [x, y] of got.mine) assert.ok(cross.some(([cx, cy]) => Math.hypot(x - cx, y - cy) < 0.01), `a seed at ${x}, ${y}, not on the cursor's cross`);
  await page.waitForFunction(() => /planted/.test([...el.shadowRoot.querySelectorAll('[aria-live]')].map((e) => e.textContent).join(' ')));
  assert.deepEqual(problems, []);
  await context.close();
});

test('theming: --pt-background and --pt-palette are honoured and re-read when they change; a light page gets a light-safe default; attributes still win (was: attributes only, a dark slab)', async () => {
  const { page, problems, context } = await hero('theme.html', { seed: '1' }, {}, { '--pt-background': 'rgb(200, 30, 30)', '--pt-palette': '#000000 #0000ff' });
  await page.evaluate(() => el.pause());
  assert.deepEqual((await pixel(page, 2, 2)).slice(0, 3), [200, 30, 30]);
  assert.deepEqual(await page.evaluate(() => el.palette), ['#000000', '#0000ff']);
  await page.evaluate(() => el.style.setProperty('--pt-background', 'rgb(20, 120, 40)'));
  await page.waitForFunction(() => el.background === 'rgb(20, 120, 40)');
  await page.waitForTimeout(50);
  assert.deepEqual((await pixel(page, 2, 2)).slice(0, 3), [20, 120, 40], 'a changed property is re-read');
  await page.evaluate(() => el.setAttribute('background', 'rgb(0, 0, 90)'));
  await page.waitForTimeout(50);
  assert.deepEqual((await pixel(page, 2, 2)).slice(0, 3), [0, 0, 90], 'the attribute wins');
  assert.deepEqual(problems, []);
  await context.close();

  // A light page, the reader's scheme light, no theme at all: the page shows through, and the
  // palette has contrast on light.
  const light = await open(env, 'light.html', { body: BODY, colorScheme: 'light', viewport: { width: 600, height: 400 } });
  const p = light.page;
  await p.evaluate(() => {
    document.body.style.cssText = 'margin: 0; background: #ffffff';
    const el = document.createElement('poisson-tree');
    el.setAttribute('height', '300');
    document.body.append(el);
    window.el = el;
  });
  await p.waitForFunction(() => el.sampler?.length > 0);
  const corner = await pixel(p, 1, 1);
  assert.ok(corner[0] > 200 && corner[1] > 200 && corner[2] > 200, `the corner of a light page: ${corner}`);
  const palette = await p.evaluate(() => el.palette);
  const lum = (h) => { const c = [1, 3, 5].map((i) => parseInt(h.slice(i, i + 2), 16) / 255).map((v) => (v <= 0.03928 ? v / 12.92 : ((v + 0.055) / 1.055) ** 2.4)); return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2]; };
  for (const c of palette) assert.ok(1.05 / (lum(c) + 0.05) >= 3, `${c} has under 3:1 contrast on white`);
  assert.deepEqual(light.problems, []);
  await light.context.close();
});

test('the README snippet works as pasted under the project\'s CSP: 540 px tall (was: an inline style the policy blocks, 712 px)', async () => {
  const readme = readFileSync(join(import.meta.dirname, '../../README.md'), 'utf8');
  const snippet = readme.split('**In a page**')[1].match(/```html\n([\s\S]*?)```/)[1];
  // The page sits where node_modules/poisson-tree is the package: here, js/ (and pkg/ beside it).
  const root = join(import.meta.dirname, '../..');
  const setup = (page) => page.route('**/site/node_modules/**', (route) => {
    const path = new URL(route.request().url()).pathname.replace(/^\/site\/node_modules\/(poisson-tree\/)?/, '');
    const file = path.startsWith('pkg/') ? join(root, path) : join(root, 'js', path);
    route.fulfill({ contentType: 'text/javascript', headers: { 'content-security-policy': CSP }, body: readFileSync(file) });
  });
  const { page, problems, context } = await open(env, 'site/index.html', { body: `<!doctype html><meta charset="utf-8"><body>${snippet}`, setup, viewport: { width: 1424, height: 900 } });
  await page.waitForFunction(() => document.querySelector('poisson-tree')?.sampler?.length > 0, null, { timeout: 15000 });
  const box = await page.locator('poisson-tree').boundingBox();
  assert.equal(Math.round(box.height), 540);
  assert.deepEqual(problems, []);
  await context.close();
});

test('the hero on a DPR 3 phone: a backing store of 2× CSS pixels, 3× when asked (was: 3×, 1170×2532)', async () => {
  const { page, problems, context } = await open(env, 'index.html', { phone: true });
  await page.waitForFunction(() => document.querySelector('poisson-tree')?.sampler?.length > 0);
  const scale = () => on(page, 'poisson-tree', 'const c = el.shadowRoot.querySelector("canvas"); return [c.width / el.getBoundingClientRect().width, el.sampler.width]');
  assert.deepEqual(await scale(), [2, 390]);
  await on(page, 'poisson-tree', 'el.setAttribute("max-pixel-ratio", "3")');
  await page.waitForFunction(() => { const c = document.querySelector('poisson-tree').shadowRoot.querySelector('canvas'); return c.width === 3 * 390; });
  assert.equal((await on(page, 'poisson-tree', 'return el.sampler.length')) > 0, true, 'the tree carried over');
  assert.deepEqual(problems, []);
  await context.close();
});

test('a click on a saturated hero fades the old picture over the new trees (was: erased at once)', async () => {
  const { page, problems, context } = await hero('saturated.html', { seed: '6', speed: '100000' });
  await page.waitForFunction(() => el.state === 'saturated', null, { timeout: 20000 });
  await page.mouse.click(300, 180);
  const got = await page.evaluate(() => {
    const old = el.shadowRoot.querySelector('[part=fading]');
    const d = old?.getContext('2d').getImageData(0, 0, old.width, old.height).data;
    let inked = 0;
    if (d) for (let i = 0; i < d.length; i += 4) if (d[i] + d[i + 1] + d[i + 2] > 200) inked++;
    return { old: !!old, running: old?.getAnimations()[0]?.playState, inked, state: el.state, n: el.sampler.length, groups: [...new Set(el.sampler.groups)] };
  });
  assert.ok(got.old && got.running === 'running' && got.inked > 5000, `the old picture fading: ${JSON.stringify(got)}`);
  // The new tree is one new colour; at this speed it may already have filled the canvas.
  assert.ok(['growing', 'saturated'].includes(got.state) && got.groups.length === 1 && got.groups[0] > 0, JSON.stringify(got));
  await page.waitForFunction(() => !el.shadowRoot.querySelector('[part=fading]'), null, { timeout: 5000 });
  assert.deepEqual(problems, []);
  await context.close();
});

test('a resize keeps every colour: one planted near the right edge survives a narrower canvas (was: cropped from the top left, the colour gone)', async () => {
  const { page, problems, context } = await hero('resize.html', { seed: '8', speed: '100000' });
  await page.waitForFunction(() => el.state === 'saturated', null, { timeout: 20000 });
  await page.evaluate(() => { el.reset(); el.pause(); });
  const g = await page.evaluate(() => { el.addSeeds(585, 180); el.play(); return el.sampler.groups[el.sampler.length - 1]; });
  await page.waitForFunction(() => el.state === 'saturated', null, { timeout: 20000 });
  await page.evaluate(() => (el.style.width = '300px'));
  await page.waitForFunction(() => el.sampler.width === 300);
  const after = await page.evaluate(() => [...new Set(el.sampler.groups)]);
  assert.ok(after.includes(g) && after.includes(0), `colours after the resize: ${after} (the edge's: ${g})`);
  assert.deepEqual(problems, []);
  await context.close();
});

test('the explainer on a phone: the first figure within the first screen and a half, after the post\'s opening (was: its bottom at 1.6 screens)', async () => {
  const { page, problems, context } = await open(env, 'explain.html', { phone: true });
  const got = await page.evaluate(() => {
    const first = document.querySelector('main article > figure').firstElementChild.getBoundingClientRect();
    return { top: first.top, bottom: first.bottom, screen: innerHeight,
      // The opening section's text, all of it: its paragraphs before the next heading.
      paragraphs: [...document.querySelectorAll('#clumps ~ p')].filter((p) => p.compareDocumentPosition(document.querySelector('#darts')) & Node.DOCUMENT_POSITION_FOLLOWING).length };
  });
  assert.ok(got.top < got.screen && got.bottom <= 1.5 * got.screen, `the first figure's canvas from ${got.top} to ${got.bottom} px, the screen ${got.screen} px`);
  assert.equal(got.paragraphs, 2, 'the opening section keeps both its paragraphs');
  assert.deepEqual(problems, []);
  await context.close();
});

test('the explainer\'s first figure loads in one round of requests: each module it waits for is preloaded from the page\'s head (was: four levels of imports one after another, its first frame at 3.3 s on Fast 3G and a 4x slower CPU, now 2.1 s)', async () => {
  const { page, problems, context } = await open(env, 'explain.html', { phone: true });
  // The order of events, not their times: each preload is asked for before the page's script
  // has even arrived, where an import is asked for only once the module importing it ran.
  const events = [];
  page.on('request', (r) => events.push(['asked', new URL(r.url()).pathname]));
  page.on('requestfinished', (r) => events.push(['got', new URL(r.url()).pathname]));
  await page.reload();
  await page.waitForFunction(() => customElements.get('pt-random-vs-poisson') && document.querySelector('pt-random-vs-poisson').status?.textContent);
  const preloaded = await page.evaluate(() => [...document.querySelectorAll('link[rel=modulepreload]')].map((l) => new URL(l.href).pathname));
  assert.ok(preloaded.length >= 3, JSON.stringify(preloaded));
  const arrived = events.findIndex(([e, f]) => e === 'got' && f === '/pages/explain.js');
  for (const f of preloaded) {
    const asked = events.findIndex(([e, g]) => e === 'asked' && g === f);
    assert.ok(asked >= 0 && asked < arrived, `${f}: asked at event ${asked}, the page's script arrived at ${arrived}`);
  }
  // Each is what the figure runs: the sampler's chunk (its wasm) among them.
  const used = await page.evaluate(() => performance.getEntriesByType('resource').map((e) => new URL(e.name).pathname));
  assert.ok(preloaded.every((f) => used.includes(f)), JSON.stringify({ preloaded, used }));
  assert.deepEqual(problems, []);
  await context.close();
});

test('the hero on a phone: three colours from the first frame, a hint that a tap plants until one does, a panel over at most 19 % of the screen upright and turned (was: one colour alone for 5 s, no hint, 22 % and 34 %)', async () => {
  const { page, problems, context } = await open(env, 'index.html', { phone: true });
  await page.waitForFunction(() => document.querySelector('poisson-tree')?.sampler?.length > 0);
  const first = await on(page, 'poisson-tree', 'const h = el.shadowRoot.querySelector("[part=hint]"); return { groups: new Set(el.sampler.groups).size, n: el.sampler.length, hint: h ? h.checkVisibility() && h.textContent : null }');
  assert.ok(first.groups === 3 && /^Tap\b/.test(first.hint), JSON.stringify(first));
  const covered = () => page.evaluate(() => { const r = document.querySelector('.hero-text').getBoundingClientRect(); return (r.width * r.height) / (innerWidth * innerHeight); });
  assert.ok((await covered()) <= 0.19, `upright: ${await covered()}`);
  await page.touchscreen.tap(195, 300);
  await page.waitForFunction(() => document.querySelector('poisson-tree').shadowRoot.querySelector('[part=hint]').hidden, null, { timeout: 5000 });
  assert.equal(await on(page, 'poisson-tree', 'return new Set(el.sampler.groups).size'), 4, 'the tap planted a fourth colour');
  await page.setViewportSize({ width: 844, height: 390 });
  await page.waitForFunction(() => innerWidth === 844);
  assert.ok((await covered()) <= 0.19, `turned: ${await covered()}`);
  assert.deepEqual(problems, []);
  await context.close();
});

test('a light colour scheme on the site\'s dark pages: the pages say they are dark, the hero keeps the dark palette on the dark page, the stipple\'s margin is the page (was: the hero took the light pages\' palette, dim on the dark page)', async () => {
  const { page, problems, context } = await open(env, 'index.html', { colorScheme: 'light', viewport: { width: 600, height: 400 } });
  await page.waitForFunction(() => document.querySelector('poisson-tree')?.sampler?.length > 0);
  const got = await on(page, 'poisson-tree', 'return { scheme: getComputedStyle(document.documentElement).colorScheme, first: el.palette[0], background: el.background }');
  assert.deepEqual(got, { scheme: 'dark', first: '#ff6b6b', background: '#0d1117' });
  assert.deepEqual((await pixel(page, 300, 2)).slice(0, 3), [13, 17, 23], 'the hero is the page\'s colour');
  await context.close();
  const ex = await open(env, 'explain.html', { colorScheme: 'light', viewport: { width: 800, height: 700 }, reducedMotion: 'reduce' });
  await ex.page.locator('pt-stipple').scrollIntoViewIfNeeded();
  await ready(ex.page, 'pt-stipple');
  const b = await ex.page.locator('pt-stipple').boundingBox();
  // Beside the figure and in its canvas's margin: the one dark of the page.
  assert.deepEqual((await pixel(ex.page, 4, b.y + 40)).slice(0, 3), [13, 17, 23]);
  assert.deepEqual((await pixel(ex.page, b.x + 2, b.y + 2)).slice(0, 3), [13, 17, 23]);
  assert.deepEqual([...problems, ...ex.problems], []);
  await ex.context.close();
});
