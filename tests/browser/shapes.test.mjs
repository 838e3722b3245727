// The hero with a shape (issue 31 item 7): text, mask-polygon and mask grow inside the shape
// only, every letter gets points, a click outside plants nothing and says why.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { start, open, ready } from './helpers.mjs';

let env;
before(async () => { env = await start(); });
after(async () => { await env?.close(); });

const BODY = `<!doctype html><meta charset="utf-8"><body><script type="module" src="/js/poisson-tree.js"></script>`;

/** An 800 × 240 hero in a heavy sans-serif with `attrs`, once its sampler has points. */
async function hero(name, attrs, options = {}) {
  const o = await open(env, name, { ...options, body: BODY });
  await o.page.evaluate((attrs) => {
    document.body.style.margin = '0';
    window.el = Object.assign(document.createElement('poisson-tree'), { id: 'shaped' });
    Object.assign(el.style, { width: '800px', height: '240px', fontFamily: 'sans-serif', fontWeight: '900' });
    for (const [k, v] of Object.entries(attrs)) el.setAttribute(k, v);
    document.body.append(el);
  }, attrs);
  await o.page.waitForFunction(() => el.sampler?.length > 0, null, { timeout: 20000 });
  return o;
}

/**
 * The mask's 4-connected pieces of at least `min` cells, found here (not by the core), and for
 * each how many of the sampler's points fall in it; and every point's cell is inside.
 */
const pieces = (page, min) => page.evaluate((min) => {
  const { data, cols, rows, threshold } = el.shape.mask.image ? { ...el.shape.mask, ...(() => {
    const { image } = el.shape.mask, v = new Uint8Array(image.width * image.height);
    for (let i = 0; i < v.length; i++) v[i] = Math.round(image.data[4 * i + 3] * (1 - (0.2126 * image.data[4 * i] + 0.7152 * image.data[4 * i + 1] + 0.0722 * image.data[4 * i + 2]) / 255));
    return { data: v, cols: image.width, rows: image.height };
  })() } : el.shape.mask;
  const label = new Int32Array(cols * rows).fill(-1), sizes = [];
  for (let start = 0; start < label.length; start++) {
    if (label[start] >= 0 || data[start] < threshold) continue;
    const id = sizes.length, stack = [start];
    label[start] = id;
    let n = 0;
    while (stack.length) {
      const c = stack.pop(), x = c % cols, y = (c - x) / cols;
      n++;
      for (const [nx, ny] of [[x - 1, y], [x + 1, y], [x, y - 1], [x, y + 1]]) {
        const k = ny * cols + nx;
        if (nx >= 0 && ny >= 0 && nx < cols && ny < rows && label[k] < 0 && data[k] >= threshold) { label[k] = id; stack.push(k); }
      }
    }
    sizes.push(n);
  }
  const s = el.sampler, P = s.positions, sx = cols / s.width, sy = rows / s.height, hits = sizes.map(() => 0);
  let outside = 0;
  for (let i = 0; i < s.length; i++) {
    const c = Math.floor(P[2 * i + 1] * sy) * cols + Math.floor(P[2 * i] * sx);
    if (label[c] < 0) outside++;
    else hits[label[c]]++;
  }
  return { big: sizes.map((n, i) => ({ n, hits: hits[i] })).filter((p) => p.n >= min), outside, points: s.length };
}, min);

test('text="poisson-tree": every letter (each piece of the rendered mask) holds points, none lies outside', async () => {
  const { page, context, problems } = await hero('shape-text.html', { text: 'poisson-tree', seed: '5', speed: '1000000', radius: '4' });
  await page.waitForFunction(() => el.state === 'saturated', null, { timeout: 30000 });
  // A piece that holds a disc of the radius at least (the backing scale is 1 here).
  const got = await pieces(page, Math.PI * 16);
  // p o i (stem, dot) s s o n - t r e e: 14 pieces.
  assert.ok(got.big.length >= 13, `the letters' pieces: ${got.big.length}`);
  assert.deepEqual(got.big.filter((p) => p.hits === 0), [], 'no letter empty');
  assert.equal(got.outside, 0, 'no point outside the letters');
  assert.deepEqual(problems, []);
  await context.close();
});

test('text: a resize draws the letters anew for the new size, every letter seeded again; reduced motion grows a share at once, inside', async () => {
  for (const reducedMotion of ['no-preference', 'reduce']) {
    const { page, context, problems } = await hero(`shape-resize-${reducedMotion}.html`, { text: 'poisson-tree', seed: '4', speed: '1000000', radius: '4' }, { reducedMotion });
    if (reducedMotion === 'reduce') {
      const still = await pieces(page, Math.PI * 16);
      assert.ok(still.points > 100 && still.outside === 0, `a share grown at once, inside: ${still.points} points, ${still.outside} outside`);
      assert.equal(await page.evaluate(() => el.state), 'growing');
    }
    await page.evaluate(() => (el.style.width = '520px'));
    await page.waitForFunction(() => el.shape?.mask.image.width === 520, null, { timeout: 10000 });
    // Filled here: the pieces are what the core seeds, whatever the pace.
    await page.evaluate(() => el.sampler.fill());
    const got = await pieces(page, Math.PI * 16);
    assert.ok(got.big.length >= 13, `the letters' pieces at 520 px: ${got.big.length}`);
    assert.deepEqual(got.big.filter((p) => p.hits === 0), [], 'no letter empty after the resize');
    assert.equal(got.outside, 0, 'no point outside the refitted letters');
    assert.deepEqual(problems, []);
    await context.close();
  }
});

test('text: a click outside the letters shows a ring, says why, and plants nothing (growing and saturated)', async () => {
  const { page, context, problems } = await hero('shape-click.html', { text: 'poisson-tree', seed: '6', radius: '6' });
  const box = await page.locator('poisson-tree').boundingBox();
  for (const saturate of [false, true]) {
    if (saturate) {
      await page.evaluate(() => el.setAttribute('speed', '1000000'));
      await page.waitForFunction(() => el.state === 'saturated', null, { timeout: 30000 });
    }
    await page.evaluate(() => el.pause());
    const before = await page.evaluate(() => ({ n: el.sampler.length, groups: new Set(el.sampler.groups).size }));
    // The top-left corner: the text is fitted with a margin, so nothing is drawn there.
    await page.mouse.click(box.x + 6, box.y + 6);
    const ring = await page.waitForFunction(() => el.shadowRoot.querySelector('[part=ring]') !== null, null, { timeout: 5000 });
    assert.ok(ring, 'a ring shows the click');
    const said = await page.waitForFunction(() => el.shadowRoot.querySelector('[aria-live]').textContent, null, { timeout: 5000 });
    assert.match(await said.jsonValue(), /outside the letters/i);
    const after = await page.evaluate(() => ({ n: el.sampler.length, groups: new Set(el.sampler.groups).size, state: el.state }));
    assert.deepEqual({ n: after.n, groups: after.groups }, before, 'nothing planted, the picture kept');
    if (saturate) assert.equal(after.state, 'saturated', 'the finished picture stays');
    await page.evaluate(() => el.play());
  }
  assert.deepEqual(problems, []);
  await context.close();
});

test('text: a click inside a letter plants there, in a new colour', async () => {
  const { page, context, problems } = await hero('shape-inside.html', { text: 'poisson-tree', seed: '7', radius: '6' });
  await page.evaluate(() => el.pause());
  // The middle row's longest run of ink: inside a letter, away from its edges.
  const at = await page.evaluate(() => {
    const m = el.shape.mask.image, r = el.getBoundingClientRect(), y = Math.floor(m.height / 2);
    let best = [0, 0], run = 0;
    for (let x = 0; x < m.width; x++) {
      run = m.data[4 * (y * m.width + x) + 3] > 200 ? run + 1 : 0;
      if (run > best[1]) best = [x - run / 2, run];
    }
    return [r.x + (best[0] * r.width) / m.width, r.y + r.height / 2];
  });
  const before = await page.evaluate(() => Math.max(...el.sampler.groups));
  await page.mouse.click(...at);
  const got = await page.evaluate(() => ({ top: Math.max(...el.sampler.groups), said: el.shadowRoot.querySelector('[aria-live]').textContent }));
  assert.ok(got.top > before, `a new colour planted (groups up to ${before} -> ${got.top})`);
  assert.deepEqual(problems, []);
  await context.close();
});

test('mask-polygon (0..1 of the box): points only inside the polygon, hole included, both pieces grown', async () => {
  // Two squares, the left with a square hole.
  const polygon = [[[[0.05, 0.1], [0.45, 0.1], [0.45, 0.9], [0.05, 0.9]], [[0.15, 0.3], [0.35, 0.3], [0.35, 0.7], [0.15, 0.7]]], [[[0.6, 0.2], [0.9, 0.2], [0.9, 0.8], [0.6, 0.8]]]];
  const { page, context, problems } = await hero('shape-polygon.html', { 'mask-polygon': JSON.stringify(polygon), seed: '8', speed: '1000000', radius: '5' });
  await page.waitForFunction(() => el.state === 'saturated', null, { timeout: 30000 });
  const got = await page.evaluate((polygon) => {
    const s = el.sampler, P = s.positions, w = s.width, h = s.height;
    const inRect = (x, y, [[x0, y0], , [x1, y1]]) => x >= x0 * w && x <= x1 * w && y >= y0 * h && y <= y1 * h;
    let bad = 0, left = 0, right = 0;
    for (let i = 0; i < s.length; i++) {
      const x = P[2 * i], y = P[2 * i + 1];
      const inLeft = inRect(x, y, polygon[0][0]) && !inRect(x, y, polygon[0][1]), inRight = inRect(x, y, polygon[1][0]);
      if (inLeft) left++; else if (inRight) right++; else bad++;
    }
    return { bad, left, right, polygon: el.shape.polygon[1][0][2] };
  }, polygon);
  assert.equal(got.bad, 0, 'no point outside the polygon or in its hole');
  assert.ok(got.left > 50 && got.right > 50, `both pieces grown: ${got.left}, ${got.right}`);
  assert.deepEqual(got.polygon, [0.9 * 800, 0.8 * 240], 'the polygon in CSS pixels of the box');
  assert.deepEqual(problems, []);
  await context.close();
});

test('the site\'s bundle (pages/hero.js): a hero without a shape never fetches the shape sampler; with text= it fetches pages/variable.js and grows inside the letters', async () => {
  for (const text of [null, 'poisson-tree']) {
    const body = `<!doctype html><meta charset="utf-8"><body><script type="module" src="/pages/hero.js"></script>`;
    const o = await open(env, `shape-bundle-${Boolean(text)}.html`, { body });
    const urls = [];
    o.page.on('request', (r) => urls.push(new URL(r.url()).pathname));
    await o.page.evaluate((text) => {
      window.el = document.createElement('poisson-tree');
      if (text) el.setAttribute('text', text);
      document.body.append(el);
    }, text);
    await o.page.waitForFunction(() => el.sampler?.length > 0, null, { timeout: 20000 });
    const shaped = await o.page.evaluate(() => Boolean(el.shape?.mask));
    assert.equal(shaped, Boolean(text), 'a mask exactly when there is text');
    assert.deepEqual(urls.filter((u) => u.includes('variable')), text ? ['/pages/variable.js'] : [], 'the shape sampler fetched only for a shape');
    assert.deepEqual(o.problems, []);
    await o.context.close();
  }
});

test('mask="disc.svg": the picture fitted to the box (contained, centred), points only where it is dark', async () => {
  // A black disc on a transparent square: contained in the 800 × 240 box, a disc of radius 110 at its centre.
  const svg = '<svg xmlns="http://www.w3.org/2000/svg" width="100" height="100"><circle cx="50" cy="50" r="46" fill="#000"/></svg>';
  const setup = (page) => page.route('**/disc.svg', (route) => route.fulfill({ contentType: 'image/svg+xml', body: svg }));
  const { page, context, problems } = await hero('shape-mask.html', { mask: '/disc.svg', seed: '9', speed: '1000000', radius: '5' }, { setup });
  await page.waitForFunction(() => el.state === 'saturated', null, { timeout: 30000 });
  const got = await page.evaluate(() => {
    const s = el.sampler, P = s.positions;
    let far = 0;
    for (let i = 0; i < s.length; i++) far = Math.max(far, Math.hypot(P[2 * i] - 400, P[2 * i + 1] - 120));
    return { far, n: s.length };
  });
  // r 46 of 100 at a scale of 2.4: 110.4 px, a pixel of antialiasing aside.
  assert.ok(got.far <= 111.5, `every point within the disc: the farthest ${got.far.toFixed(1)} px from its centre`);
  // A disc of 110 px at radius 5 holds several hundred points.
  assert.ok(got.n > 500, `the disc filled: ${got.n} points`);
  assert.deepEqual(problems, []);
  await context.close();
});

test('<pt-stipple mask="disc.svg">: dots only inside the mask (stretched over the picture); mask-alpha: only where the picture is opaque', async () => {
  const svg = '<svg xmlns="http://www.w3.org/2000/svg" width="100" height="100"><circle cx="50" cy="50" r="46" fill="#000"/></svg>';
  const setup = (page) => page.route('**/disc.svg', (route) => route.fulfill({ contentType: 'image/svg+xml', body: svg }));
  const body = `<!doctype html><meta charset="utf-8"><body><script type="module" src="/js/stipple.js"></script><pt-stipple></pt-stipple>`;
  const { page, context, problems } = await open(env, 'shape-stipple.html', { body, setup, reducedMotion: 'reduce' });
  await page.waitForFunction(() => document.querySelector('pt-stipple').sampler?.isDone, null, { timeout: 20000 });
  // A new sampler once the mask is read: the stipple laid out anew, filled at once (reduced motion).
  const next = () => page.evaluate(() => { const el = document.querySelector('pt-stipple'); window.old = el.sampler; return el.art.expected; });
  const done = () => page.waitForFunction(() => { const s = document.querySelector('pt-stipple').sampler; return s && s !== old && s.isDone; }, null, { timeout: 20000 });
  await next();
  await page.evaluate(() => document.querySelector('pt-stipple').setAttribute('mask', '/disc.svg'));
  await done();
  const disc = await page.evaluate(() => {
    const el = document.querySelector('pt-stipple'), s = el.sampler, P = s.positions, { pw, ph } = el.art;
    let worst = 0;
    for (let i = 0; i < s.length; i++) worst = Math.max(worst, Math.hypot((P[2 * i] - pw / 2) / (0.46 * pw), (P[2 * i + 1] - ph / 2) / (0.46 * ph)));
    return { worst, n: s.length };
  });
  // The ellipse's edge, a pixel of the 100 px picture's antialiasing aside.
  assert.ok(disc.worst <= 1.025, `every dot inside the disc stretched over the panel: the worst at ${disc.worst.toFixed(3)} of its radius`);
  assert.ok(disc.n > 500, `the disc stippled: ${disc.n} dots`);
  // The picture's own alpha: its left half transparent.
  await next();
  await page.evaluate(() => {
    const el = document.querySelector('pt-stipple'), w = 120, h = 60, data = new Uint8ClampedArray(4 * w * h);
    for (let i = 0; i < w * h; i++) data.set([60, 60, 60, i % w < w / 2 ? 0 : 255], 4 * i);
    el.removeAttribute('mask');
    el.setAttribute('mask-alpha', '');
    el.image = { data, width: w, height: h };
  });
  await done();
  const half = await page.evaluate(() => {
    const el = document.querySelector('pt-stipple'), s = el.sampler, P = s.positions;
    let left = Infinity;
    for (let i = 0; i < s.length; i++) left = Math.min(left, P[2 * i] / el.art.pw);
    return { left, n: s.length };
  });
  assert.ok(half.left >= 0.5 - 1 / 120, `no dot in the transparent half: the leftmost at ${half.left.toFixed(3)} of the width`);
  assert.ok(half.n > 500, `the opaque half stippled: ${half.n} dots`);
  assert.deepEqual(problems, []);
  await context.close();
});

for (const phone of [false, true]) {
  test(`the explainer's <pt-shape-fill> ${phone ? 'on a 390×844 phone, reduced motion (stacked, still)' : 'at 960×540'}: loaded as it nears the viewport, both halves drawn, the box filter with fewer points in the C's arms and more of the inside uncovered`, async () => {
    const { page, context, problems } = await open(env, 'explain.html', { phone, reducedMotion: phone ? 'reduce' : 'no-preference' });
    assert.equal(await page.evaluate(() => customElements.get('pt-shape-fill')), undefined, 'not loaded before it nears the viewport');
    await page.locator('pt-shape-fill').scrollIntoViewIfNeeded();
    await ready(page, 'pt-shape-fill');
    const got = await page.evaluate(() => {
      const el = document.querySelector('pt-shape-fill'), { pw, ph, stacked, box, shape } = el.sets;
      // The C's arms (0.3..0.6 across, the top and bottom bars), counted here.
      const inArms = (xy) => { let n = 0; for (let i = 0; i < xy.length; i += 2) { const x = xy[i] / pw, y = xy[i + 1] / ph; if (x >= 0.3 && x <= 0.6 && ((y >= 0.08 && y <= 0.3) || (y >= 0.7 && y <= 0.92))) n++; } return n; };
      // Each half's canvas pixels brighter than the page (drawn points), from the canvas itself.
      const c = el.shadowRoot.querySelector('canvas'), d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
      const lit = [0, 0];
      for (let y = 0; y < c.height; y++) for (let x = 0; x < c.width; x++) {
        const q = 4 * (y * c.width + x);
        if (d[q] + d[q + 1] + d[q + 2] > 500) lit[stacked ? (y < c.height / 2 ? 0 : 1) : (x < c.width / 2 ? 0 : 1)]++;
      }
      return { stacked, lit, arms: [inArms(box.kept), inArms(shape.points)], share: [box.share, shape.share], pieces: [0.2, 0.5, 0.8].map((f) => shape.points.some((v, i) => i % 2 === 0 && v / pw > 0.72 && Math.abs(shape.points[i + 1] / ph - f) < 0.3)), animating: el.animating };
    });
    assert.equal(got.stacked, phone, 'stacked on the phone, side by side on the desktop');
    assert.ok(got.lit[0] > 500 && got.lit[1] > 500, `both halves drawn: ${got.lit} bright pixels`);
    assert.ok(got.arms[0] < got.arms[1], `the box filter leaves fewer points in the C's arms: ${got.arms[0]} vs ${got.arms[1]}`);
    assert.ok(got.share[0] > 0.01, `the box filter leaves part of the inside uncovered: ${(100 * got.share[0]).toFixed(1)} %`);
    assert.equal(got.share[1], 0, 'in the step (maximal) no probe of the inside farther than r from a point');
    assert.ok(got.pieces.every(Boolean), 'the island (a piece apart) has points');
    assert.equal(got.animating, false, 'a still figure');
    assert.deepEqual(problems, []);
    await context.close();
  });
}

test('mask= an image that cannot be loaded: state "error", an error event naming the mask, and the page goes on', async () => {
  const o = await open(env, 'shape-mask-missing.html', { body: BODY });
  const got = await o.page.evaluate(() => new Promise((done) => {
    window.el = document.createElement('poisson-tree');
    el.setAttribute('mask', '/no-such-logo.png');
    el.addEventListener('error', (e) => done({ message: e.message, state: el.state }));
    document.body.append(el);
  }));
  assert.match(got.message, /mask=".*no-such-logo\.png" could not be loaded/);
  assert.equal(got.state, 'error');
  // The console error the element reports, and the 404 itself; nothing else.
  assert.ok(o.problems.every((p) => /could not load the sampler|404|Failed to load resource/.test(p)), o.problems.join('\n'));
  await o.context.close();
});
