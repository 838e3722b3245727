// The explainer on a phone, in headless Chromium: 390×844 at DPR 3 with touch (and 320 px,
// and turned to landscape): taps, statuses and canvas text that fit, legends clear of the
// points. The rest of the explainer: explain.test.mjs.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { start, open, ready, on, FIGURES as NAMES, CUT } from './helpers.mjs';

let env;
before(async () => (env = await start()));
after(async () => env?.close());

test('phone, 390×844 at DPR 3: each tap on Step steps, and the figure never resets (was: the status wrapped, the canvas shrank, the figure restarted)', async () => {
  const { page, problems, context } = await open(env, 'explain.html', { phone: true });
  const name = 'pt-bridson-steps';
  await page.locator(name).scrollIntoViewIfNeeded();
  await ready(page, name);
  const step = page.locator(`${name} button`, { hasText: 'Step' });
  const first = await on(page, name, 'return { it: el.sampler.iterations, h: el.canvas.getBoundingClientRect().height }');
  assert.ok(first.it > 10, `the figure opens partway, not empty (step ${first.it})`);
  for (let i = 1; i <= 12; i++) {
    await step.tap();
    await page.waitForTimeout(60); // room for a resize to land, were there one
    const now = await on(page, name, 'return { it: el.sampler.iterations, h: el.canvas.getBoundingClientRect().height, text: el.status.textContent }');
    assert.equal(now.it, first.it + i, `tap ${i}: ${now.text}`);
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

test('no status is cut off, on a 320 px or a 390 px phone or at 1440 px, and a new status never moves its canvas (was: at 390 px five statuses ended after two lines, "Bridson fills this square with")', async () => {
  const views = [{ viewport: { width: 320, height: 640 } }, { phone: true }, { viewport: { width: 1440, height: 900 } }];
  await Promise.all(views.map(async (view) => {
    const { page, problems, context } = await open(env, 'explain.html', view);
    const where = JSON.stringify(view);
    let changed = 0;
    for (const name of NAMES) {
      await page.locator(name).scrollIntoViewIfNeeded();
      await ready(page, name);
      // Every text the status shows from here on, as it shows it: cut off or not, and the
      // canvas's height then.
      await on(page, name, `
        const cut = ${CUT};
        const look = () => ({ text: el.status.textContent, cut: cut(el.status), h: el.canvas.getBoundingClientRect().height, laid: el.size.h });
        el.look = look;
        el.seen = [look()];
        new MutationObserver(() => el.seen.push(look())).observe(el.status, { childList: true, characterData: true, subtree: true });`);
      // What a reader does: each button once, a tap on the canvas, a moment to watch.
      const buttons = page.locator(`${name} button`);
      for (let i = 0; i < await buttons.count(); i++) if (await buttons.nth(i).isEnabled()) await buttons.nth(i).click();
      const box = await page.locator(name).boundingBox();
      await page.mouse.click(box.x + box.width / 2, box.y + box.height / 3);
      await page.waitForTimeout(700);
      const seen = await on(page, name, 'return [...el.seen, el.look()]');
      changed += seen.some((s) => s.text !== seen[0].text);
      for (const s of seen) {
        assert.ok(!s.cut, `${where} ${name}: "${s.text}" is cut off`);
        // Moved, or laid out for a canvas it no longer has: a text longer than its static
        // statuses allowed for, whose line grew after the figure was laid out.
        assert.ok(s.h === seen[0].h && Math.round(s.h) === s.laid, `${where} ${name}: the canvas moved for "${s.text}" (${s.h} px, laid out at ${s.laid}; is its longest text missing from its static statuses?)`);
      }
    }
    assert.ok(changed >= 6, `${where}: only ${changed} statuses changed as they were used`);
    assert.deepEqual(problems, [], where);
    await context.close();
  }));
});

test('a phone turned to landscape: the figures use the canvas\'s width, and keep what the reader did: five seeds its colours (full, still full), Bridson its share of the run, the darts and the stipple their stage, a paused figure its pause (was: the portrait layout letterboxed into 38-56 % of the width; the darts and the stipple started over, a full five seeds counted every point active again, the grid cell and the Voronoi played again)', async () => {
  const { page, problems, context } = await open(env, 'explain.html', { phone: true });
  const names = ['pt-random-vs-poisson', 'pt-bridson-steps', 'pt-five-seeds', 'pt-dart-throwing', 'pt-stipple', 'pt-grid-cell', 'pt-voronoi'];
  for (const n of names) { await page.locator(n).scrollIntoViewIfNeeded(); await ready(page, n); }
  await on(page, 'pt-bridson-steps', 'el.seek(Math.round(0.4 * el.total))');
  await on(page, 'pt-five-seeds', 'el.scrollIntoView({ block: "center" })');
  const b = await page.locator('pt-five-seeds').boundingBox();
  await page.touchscreen.tap(b.x + 0.3 * b.width, b.y + 100);
  await page.touchscreen.tap(b.x + 0.7 * b.width, b.y + 220);
  await page.waitForFunction(() => document.querySelector('pt-five-seeds').sampler.length > 30);
  const kept = { five: 'el.animating = false; return { colours: el.colours, groups: [...new Set(el.sampler.groups)].sort().join() }', steps: 'return Math.round(100 * el.sampler.iterations / el.total)' };
  const five = await on(page, 'pt-five-seeds', kept.five), steps = await on(page, 'pt-bridson-steps', kept.steps);
  assert.equal(five.colours, 2);
  await on(page, 'pt-five-seeds', 'el.sampler.fill(); el.draw()');
  // The darts and the stipple part-way, stopped there: a share of Bridson's points in darts, of the expected dots.
  const stage = { darts: 'return el.stats.attempts / el.bridson.points', stipple: 'return el.sampler.length / el.art.expected' };
  const darts = await on(page, 'pt-dart-throwing', `el.animating = false; for (let i = 0; i < 80; i++) el.throw(); ${stage.darts}`);
  const stipple = await on(page, 'pt-stipple', `el.animating = false; el.sampler.stepPoints(300); el.draw(); ${stage.stipple}`);
  assert.ok(stipple < 0.9, `the stipple ${stipple} done`);
  const paused = ['pt-dart-throwing', 'pt-stipple', 'pt-grid-cell', 'pt-voronoi'];
  for (const n of paused.slice(2)) assert.equal(await on(page, n, 'const was = el.animating; el.animating = false; return was'), true, `${n} played`);
  // The share of the canvas's width and height the figure's model fills, scaled to fit.
  const fill = 'const { w, h } = el.surface, s = Math.min(w / el.size.w, h / el.size.h); return [s * el.size.w / w, s * el.size.h / h].map((f) => Math.round(100 * f))';
  await page.setViewportSize({ width: 844, height: 390 });
  for (const n of names) {
    await page.locator(n).scrollIntoViewIfNeeded();
    await page.waitForFunction((n) => document.querySelector(n).surface.w > 700, n);
    await ready(page, n);
    const [fw, fh] = await on(page, n, fill);
    assert.ok(fw >= 90 && fh >= 90, `${n} fills ${fw} % of the width, ${fh} % of the height`);
  }
  const after = await on(page, 'pt-five-seeds', 'return { colours: el.colours, groups: [...new Set(el.sampler.groups)].sort().join() }');
  assert.deepEqual(after, { colours: 2, groups: five.groups }, 'five seeds kept its colours');
  assert.match(await on(page, 'pt-five-seeds', 'return el.sampler.isDone && el.status.textContent'), /^Full: /);
  const darts2 = await on(page, 'pt-dart-throwing', stage.darts), stipple2 = await on(page, 'pt-stipple', stage.stipple);
  assert.ok(Math.abs(darts2 - darts) < 0.01, `darts a Bridson point: ${darts} upright, ${darts2} turned`);
  assert.ok(stipple2 >= stipple && stipple2 < stipple + 0.05, `the stipple's share of its dots: ${stipple} upright, ${stipple2} turned`);
  // Paused, they stay paused (was: the grid cell and the Voronoi played again).
  assert.deepEqual(await Promise.all(paused.map((n) => on(page, n, 'return el.animating'))), paused.map(() => false));
  assert.equal(await on(page, 'pt-bridson-steps', kept.steps), steps, 'Bridson kept its share of the run');
  assert.deepEqual(problems, []);
  await context.close();
});

test('five seeds, three taps on a phone: the regions grow slowly and at least two colours meet (was: full in a second, colours never met)', async () => {
  const { page, problems, context } = await open(env, 'explain.html', { phone: true });
  const name = 'pt-five-seeds';
  await page.locator(name).scrollIntoViewIfNeeded();
  await ready(page, name);
  const b = await page.locator(name).boundingBox();
  for (const [fx, fy] of [[0.2, 0.25], [0.75, 0.3], [0.45, 0.6]]) {
    await page.touchscreen.tap(b.x + fx * b.width, b.y + fy * (b.height - 150));
    await page.waitForTimeout(300);
  }
  const early = await on(page, name, 'return { n: el.sampler.length, colours: el.colours, done: el.sampler.isDone, groups: new Set(el.sampler.groups).size }');
  assert.equal(early.colours, 3, JSON.stringify(early));
  assert.equal(early.groups, 3, JSON.stringify(early));
  assert.ok(!early.done, 'not full a second after the taps');
  // Meeting: two points of different colours within 2r of each other (neighbours across a border).
  const meet = `const s = el.sampler, P = s.positions, g = s.groups, r2 = (2 * s.radius) ** 2; let pairs = 0;
    for (let i = 0; i < s.length; i++) for (let j = i + 1; j < s.length; j++) if (g[i] !== g[j] && (P[2*i] - P[2*j]) ** 2 + (P[2*i+1] - P[2*j+1]) ** 2 < r2) pairs++;
    return pairs`;
  let pairs = 0;
  for (const until = Date.now() + 30000; Date.now() < until && !pairs;) { pairs = await on(page, name, meet); await page.waitForTimeout(250); }
  assert.ok(pairs > 0, 'two colours met within 30 s');
  // Colours meet but never mix: every point's parent has its colour.
  const mixed = await on(page, name, 'const s = el.sampler, p = s.parents, g = s.groups; let bad = 0; for (let i = 0; i < s.length; i++) if (p[i] >= 0 && g[p[i]] !== g[i]) bad++; return bad');
  assert.equal(mixed, 0);
  assert.deepEqual(problems, []);
  await context.close();
});

test('the grid cell on a phone: a tap places the point, and it stays there until Play (was: gone along its path at once)', async () => {
  const { page, problems, context } = await open(env, 'explain.html', { phone: true });
  const name = 'pt-grid-cell';
  await page.locator(name).scrollIntoViewIfNeeded();
  await ready(page, name);
  const [x, y] = await on(page, name, 'return el.client(el.cell.x + 0.9 * el.cell.size, el.cell.y + 0.1 * el.cell.size)');
  await page.touchscreen.tap(x, y);
  await page.waitForTimeout(600);
  const held = await on(page, name, 'return { p: el.point, far: el.farthest, playing: el.animating, text: el.status.textContent }');
  assert.ok(Math.abs(held.p[0] - 0.9) < 0.02 && Math.abs(held.p[1] - 0.1) < 0.02, JSON.stringify(held));
  assert.ok(!held.playing && Math.abs(held.far - Math.hypot(0.9, 0.9) / Math.SQRT2) < 0.02 && held.text.includes(held.far.toFixed(2)), JSON.stringify(held));
  await page.locator(`${name} button`, { hasText: 'Play' }).tap();
  await page.waitForTimeout(400);
  const moved = await on(page, name, 'return el.point');
  assert.ok(Math.hypot(moved[0] - 0.9, moved[1] - 0.1) > 0.01, `Play did not move the point on: ${moved}`);
  assert.deepEqual(problems, []);
  await context.close();
});

test('Bridson on a phone: the legend sits above the square, clear of every point, the chosen one and the 5×5 block; its text is 14 px; the points near the active one show their exclusion discs of radius r (was: the legend wrapped over the square, no discs)', async () => {
  const { page, problems, context } = await open(env, 'explain.html', { phone: true });
  const name = 'pt-bridson-steps';
  await page.locator(name).scrollIntoViewIfNeeded();
  await ready(page, name);
  // Every fillRect, fillText and arc of one draw, in the figure's px (the canvas's transform undone).
  const drawn = await on(page, name, `
    el.animating = false;
    const ctx = el.ctx, calls = { rects: [], texts: [], arcs: [], strokes: [] };
    const at = (x, y) => { const m = ctx.getTransform(), base = el.canvas.width / el.canvas.getBoundingClientRect().width, p = new DOMPoint(x, y).matrixTransform(m); return [p.x / base, p.y / base]; };
    const spy = (k, fn) => { const o = ctx[k]; ctx[k] = function (...a) { fn(a); return o.apply(this, a); }; };
    spy('fillRect', (a) => calls.rects.push([...at(a[0], a[1]), ...at(a[0] + a[2], a[1] + a[3]), ctx.fillStyle]));
    spy('strokeRect', (a) => calls.strokes.push([...at(a[0], a[1]), ...at(a[0] + a[2], a[1] + a[3])]));
    spy('fillText', (a) => calls.texts.push([a[0], ctx.font]));
    spy('arc', (a) => calls.arcs.push([...at(a[0], a[1]), a[2], ctx.strokeStyle]));
    el.draw();
    for (const k of ['fillRect', 'strokeRect', 'fillText', 'arc']) delete ctx[k];
    const s = el.sampler, P = s.views().positions, pts = [];
    for (let i = 0; i < s.length; i++) pts.push(at(P[2 * i], P[2 * i + 1] + (el.top ?? 0)));
    const act = el.last.active;
    return { calls, pts, r: s.radius, active: act >= 0 ? pts[act] : null, scale: el.canvas.width / el.canvas.getBoundingClientRect().width };`);
  const { calls, pts, active } = drawn;
  // The legend's backing: the dark box drawn at (4, 4).
  const box = calls.rects.find((q) => /0\.82/.test(q[4]));
  assert.ok(box, 'a legend backing is drawn');
  const below = box[3];
  assert.ok(active, 'the figure opens on a step with a chosen point');
  assert.ok(active[1] > below, `the chosen point (y ${active[1].toFixed(1)}) lies below the legend (bottom ${below.toFixed(1)})`);
  const under = pts.filter(([, y]) => y < below);
  assert.deepEqual(under, [], 'no point under the legend');
  // The dashed 5×5 block and the 4×4 cells checked, drawn (clipped to the square, below the legend).
  assert.ok(calls.strokes.length >= 2, 'the block is drawn');
  // The legend's text is at least 14 px, and names the retired grey and the discs.
  const px = calls.texts.map(([, f]) => parseFloat(f));
  assert.ok(Math.min(...px) >= 14, `canvas text sizes ${[...new Set(px)]}`);
  const words = calls.texts.map(([t]) => t).join(' ');
  assert.match(words, /retired/);
  assert.match(words, /exclusion/);
  // The discs: arcs of radius r around points (not the active one alone), every one within 3r of it.
  const discs = calls.arcs.filter(([, , rr]) => Math.abs(rr - drawn.r) < 1e-9);
  const centres = discs.filter(([x, y]) => Math.hypot(x - active[0], y - active[1]) > 1e-6);
  assert.ok(centres.length >= 2, `${centres.length} exclusion discs besides the annulus`);
  for (const [x, y] of centres) assert.ok(Math.hypot(x - active[0], y - active[1]) <= 3 * drawn.r * (1 + 1e-9) + 1, 'a disc within 3r of the active point');
  assert.deepEqual(problems, []);
  await context.close();
});

test('the grid cell on a touch phone: its hint says tap, not "move the pointer"; its legend\'s farthest distance is the status\'s, while it moves; its text is 14 px (was: "move the pointer" on touch, 0.82 r beside 0.78 r)', async () => {
  const { page, problems, context } = await open(env, 'explain.html', { phone: true });
  const name = 'pt-grid-cell';
  await page.locator(name).scrollIntoViewIfNeeded();
  await ready(page, name);
  // What each frame writes, with the status at that moment, for a second and a half of motion.
  await on(page, name, `
    window.seen = [];
    const ctx = el.ctx, o = ctx.fillText;
    ctx.fillText = function (t, ...a) { window.seen.push([t, ctx.font, el.status.textContent]); return o.call(this, t, ...a); };`);
  await page.waitForTimeout(1500);
  const seen = await page.evaluate(() => window.seen);
  assert.ok(seen.length > 10, `${seen.length} texts drawn: the figure moves`);
  const texts = new Set(seen.map(([t]) => t));
  assert.ok([...texts].some((t) => /^tap /.test(t)), [...texts].join(' | '));
  assert.ok(![...texts].some((t) => /pointer/.test(t)), [...texts].join(' | '));
  const sizes = new Set(seen.map(([, f]) => parseFloat(f)));
  assert.ok(Math.min(...sizes) >= 14, `canvas text sizes ${[...sizes]}`);
  // The frames drawn once the status gives the distance (before its first say, it holds the
  // figure's opening line).
  const far = seen.filter(([t, , status]) => /^farthest spot/.test(t) && /is [\d.]+ r/.test(status));
  assert.ok(far.length > 10, `${far.length} frames with the distance in both`);
  const values = new Set();
  for (const [t, , status] of far) {
    const legendSays = t.match(/([\d.]+) r/)[1], statusSays = status.match(/is ([\d.]+) r/)[1];
    assert.equal(legendSays, statusSays, `legend "${t}", status "${status}"`);
    values.add(legendSays);
  }
  assert.ok(values.size >= 2, `the distance changed while it moved: ${[...values]}`);
  assert.deepEqual(problems, []);
  await context.close();
});

test('on a phone every figure\'s canvas text is at least 14 px and ends inside its canvas (was: 11 to 13 px; the Voronoi histogram\'s "3×" and dart throwing\'s "200" cut off at the edge)', async () => {
  const setup = (page) => page.addInitScript(() => {
    window.texts = [];
    const o = CanvasRenderingContext2D.prototype.fillText;
    CanvasRenderingContext2D.prototype.fillText = function (t, x, y, ...rest) {
      const m = this.getTransform(), wd = this.measureText(t).width, k = { left: 0, center: 0.5, right: 1, start: 0, end: 1 }[this.textAlign];
      // The text's left and right ends in the canvas's pixels (unrotated text only).
      const ends = m.b === 0 && m.c === 0 ? [m.a * (x - k * wd) + m.e, m.a * (x + (1 - k) * wd) + m.e] : null;
      window.texts.push({ t: String(t), font: this.font, ends, width: this.canvas.width, host: this.canvas.getRootNode().host?.localName });
      return o.call(this, t, x, y, ...rest);
    };
  });
  const { page, problems, context } = await open(env, 'explain.html', { phone: true, setup });
  for (const name of NAMES) {
    await page.locator(name).scrollIntoViewIfNeeded();
    await ready(page, name);
    await page.waitForTimeout(name === 'pt-voronoi' ? 800 : 150);
  }
  const texts = await page.evaluate(() => window.texts);
  const hosts = new Set(texts.map((x) => x.host));
  for (const name of ['pt-dart-throwing', 'pt-grid-cell', 'pt-bridson-steps', 'pt-voronoi', 'pt-spectrum']) assert.ok(hosts.has(name), `${name} drew text`);
  const small = [...new Set(texts.filter((x) => parseFloat(x.font) < 14).map((x) => `${x.host} "${x.t}" ${x.font}`))];
  assert.deepEqual(small, []);
  const out = [...new Set(texts.filter((x) => x.ends && (x.ends[0] < -0.5 || x.ends[1] > x.width + 0.5)).map((x) => `${x.host} "${x.t}" ${x.ends.map(Math.round)} of ${x.width}`))];
  assert.deepEqual(out, []);
  assert.deepEqual(problems, []);
  await context.close();
});

test('five seeds on a phone: "No room there" stays up about 2 s while the regions keep growing (was: overwritten by the counts within 0.5 s)', async () => {
  const { page, problems, context } = await open(env, 'explain.html', { phone: true });
  const name = 'pt-five-seeds';
  await page.locator(name).scrollIntoViewIfNeeded();
  await ready(page, name);
  const box = await page.locator(`${name} canvas`).boundingBox();
  const [x, y] = [box.x + box.width / 2, box.y + box.height / 2];
  await page.touchscreen.tap(x, y);
  await page.waitForFunction((n) => document.querySelector(n).sampler.length > 60, name);
  // The same spot again: taken by now, while the growth goes on elsewhere.
  await page.touchscreen.tap(x, y);
  const seen = await on(page, name, `return new Promise((done) => {
    const t0 = performance.now(), out = [];
    const look = () => { out.push([Math.round(performance.now() - t0), el.status.textContent, el.animating, el.sampler.length]);
      if (performance.now() - t0 < 3200) setTimeout(look, 100); else done(out); };
    look();
  });`);
  const room = seen.filter(([, t]) => /^No room there/.test(t));
  assert.ok(room.length, JSON.stringify(seen.slice(0, 5)));
  const first = room[0][0], gone = seen.find(([ms, t]) => ms > first && !/^No room there/.test(t));
  assert.ok(gone === undefined || gone[0] - first >= 1800, `"No room there" replaced after ${gone?.[0] - first} ms: ${gone?.[1]}`);
  assert.ok(seen.at(-1)[3] > seen[0][3], 'the regions grew meanwhile');
  assert.ok(gone, 'and the counts came back after it');
  assert.deepEqual(problems, []);
  await context.close();
});

test('on a phone the panel titles of random vs Poisson and Voronoi sit in a band above their dots (was: over the dots)', async () => {
  const setup = (page) => page.addInitScript(() => {
    window.marks = [];
    const P = CanvasRenderingContext2D.prototype, rect = P.fillRect, arc = P.arc;
    const host = (c) => c.canvas.getRootNode().host?.localName;
    P.fillRect = function (x, y, w, h) {
      // A title's backing (draw.js's title), in the canvas's pixels.
      if (String(this.fillStyle).includes('0.85')) { const m = this.getTransform(); window.marks.push({ host: host(this), title: [m.a * x + m.e, m.d * y + m.f, m.a * (x + w) + m.e, m.d * (y + h) + m.f] }); }
      return rect.call(this, x, y, w, h);
    };
    P.arc = function (x, y, r, ...rest) {
      const m = this.getTransform();
      if (r <= 3) window.marks.push({ host: host(this), dot: [m.a * x + m.e, m.d * y + m.f, m.a * r] });
      return arc.call(this, x, y, r, ...rest);
    };
  });
  const { page, problems, context } = await open(env, 'explain.html', { phone: true, setup });
  for (const name of ['pt-random-vs-poisson', 'pt-voronoi']) {
    await page.locator(name).scrollIntoViewIfNeeded();
    await ready(page, name);
    await page.waitForTimeout(300);
    const marks = await page.evaluate((n) => window.marks.filter((m) => m.host === n), name);
    const titles = marks.filter((m) => m.title).map((m) => m.title), dots = marks.filter((m) => m.dot).map((m) => m.dot);
    assert.ok(titles.length >= 2 && dots.length > 100, `${name}: ${titles.length} titles, ${dots.length} dots`);
    // A dot whose centre is under a title's backing (one on the panel's top edge may touch it).
    const under = dots.filter(([x, y]) => titles.some(([x0, y0, x1, y1]) => x > x0 && x < x1 && y > y0 && y < y1 - 0.5));
    assert.equal(under.length, 0, `${name}: ${under.length} dots under a title`);
  }
  assert.deepEqual(problems, []);
  await context.close();
});

