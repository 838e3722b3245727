// The hero as frameworks use it: events that reach a listener anywhere, attributes reflected as
// properties, and a failed wasm load that says so (state "error" and an `error` event).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { start, open } from './helpers.mjs';

let env;
before(async () => { env = await start(); });
after(async () => { await env?.close(); });

// No inline styles: the server's CSP (style-src 'self') would refuse them.
const page = (inner) => `<!doctype html><meta charset="utf-8"><body>${inner}
<script type="module" src="/js/poisson-tree.js"></script>`;

test('saturated bubbles and is composed: a listener on document hears it from inside a shadow root (was: not bubbling)', async () => {
  const { page: p, context, problems } = await open(env, 'fw-events.html', {
    body: page(`<div id="host"></div>`),
  });
  // The hero inside another component's shadow root.
  await p.evaluate(() => {
    const root = document.getElementById('host').attachShadow({ mode: 'open' });
    const el = document.createElement('poisson-tree');
    Object.assign(el.style, { display: 'block', width: '200px', height: '120px' });
    el.setAttribute('radius', '20');
    el.setAttribute('speed', '100000');
    window.heard = [];
    document.addEventListener('saturated', (e) => window.heard.push({ bubbles: e.bubbles, composed: e.composed, target: e.target.localName }));
    root.append(el);
  });
  await p.waitForFunction(() => window.heard.length > 0, null, { timeout: 15000 });
  const [e] = await p.evaluate(() => window.heard);
  // Retargeted to the shadow host, as composed events are.
  assert.deepEqual(e, { bubbles: true, composed: true, target: 'div' });
  assert.deepEqual(problems, []);
  await context.close();
});

test('attributes are reflected as properties (was: el.radius = 6 did nothing)', async () => {
  const { page: p, context, problems } = await open(env, 'fw-props.html', {
    body: page(''),
  });
  await p.evaluate(() => {
    const el = document.createElement('poisson-tree');
    Object.assign(el.style, { display: 'block', width: '300px', height: '150px' });
    el.setAttribute('seed', '3');
    document.body.append(el);
  });
  await p.waitForFunction(() => document.querySelector('poisson-tree')?.sampler, null, { timeout: 15000 });
  const got = await p.evaluate(() => {
    const el = document.querySelector('poisson-tree');
    const before = { radius: el.radius, tries: el.tries, seed: el.seed, scheme: el.scheme, loop: el.loop, lineWidth: el.lineWidth, hold: el.hold };
    el.radius = 12;
    el.lineWidth = 2;
    el.loop = true;
    el.scheme = 'dense';
    el.palette = ['red', 'blue'];
    el.seed = null;
    const after = {
      radius: el.radius, attr: el.getAttribute('radius'), lineWidth: el.getAttribute('line-width'), loop: el.hasAttribute('loop'),
      scheme: el.scheme, samplerScheme: el.sampler.scheme, samplerRadius: el.sampler.radius, palette: el.palette, seed: el.hasAttribute('seed'),
    };
    el.loop = false;
    const detached = document.createElement('poisson-tree');
    return { before, after, loopOff: el.hasAttribute('loop'), detachedRadius: detached.radius };
  });
  assert.deepEqual(got.before, { radius: 8, tries: 30, seed: 3, scheme: 'classic', loop: false, lineWidth: 1.25, hold: 2.5 });
  assert.deepEqual(got.after, {
    radius: 12, attr: '12', lineWidth: '2', loop: true, scheme: 'dense', samplerScheme: 'dense', samplerRadius: 12,
    palette: ['red', 'blue'], seed: false,
  });
  assert.equal(got.loopOff, false);
  assert.equal(got.detachedRadius, 8, 'an element not yet in the page reads its defaults');
  assert.deepEqual(problems, []);
  await context.close();
});

test('a failed wasm load sets state "error" and dispatches an error event with the cause (was: silent, state idle)', async () => {
  const context = await env.browser.newContext({ viewport: { width: 400, height: 300 } });
  const p = await context.newPage();
  // What a site with a strict policy that forgot 'wasm-unsafe-eval' sees: the inlined bytes are
  // there, but the browser refuses to compile them.
  await p.route('**/index.html', async (route) => {
    const res = await route.fetch();
    route.fulfill({ response: res, headers: { ...res.headers(), 'content-security-policy': "default-src 'self'; style-src 'self'" } });
  });
  const logged = [];
  p.on('console', (m) => m.type() === 'error' && logged.push(m.text()));
  // A capture listener on window sees the element's (non-bubbling) error event, whenever it comes.
  await p.addInitScript(() => {
    window.errors = [];
    addEventListener('error', (e) => {
      if (e.target?.localName === 'poisson-tree') window.errors.push({ message: e.message, cause: String(e.error) });
    }, true);
  });
  await p.goto(`${env.url}/index.html`);
  await p.waitForFunction(() => document.querySelector('poisson-tree')?.state === 'error', null, { timeout: 15000 });
  const errors = await p.evaluate(() => window.errors);
  assert.equal(errors.length, 1);
  assert.match(errors[0].message, /could not load the sampler/);
  assert.match(errors[0].cause, /CompileError.*(unsafe-eval|Content Security Policy)/);
  assert.ok(logged.some((m) => m.includes('could not load the sampler')), logged.join('\n'));
  await context.close();
});

test('out of memory in the hero: state "error", an error event that says so, and removal is quiet (was: "unreachable", then a throw on removal)', async () => {
  const { page: p, context, problems } = await open(env, 'fw-oom.html', { body: page('') });
  const got = await p.evaluate(async () => {
    // Fill the module's address space first (pages reserved, never touched), as 27 full-screen
    // heroes would.
    const wasm = await (await import('/js/index.js')).init();
    wasm.memory.grow(65536 - wasm.memory.buffer.byteLength / 65536);
    const el = document.createElement('poisson-tree');
    Object.assign(el.style, { display: 'block', width: '1200px', height: '800px' });
    el.setAttribute('radius', '1.5');
    const heard = new Promise((ok) => el.addEventListener('error', (e) => ok(e.message)));
    document.body.append(el);
    const message = await heard;
    const state = el.state;
    el.remove();
    await new Promise((ok) => setTimeout(ok, 100));
    return { message, state };
  });
  assert.equal(got.state, 'error');
  assert.match(got.message, /^out of memory: a sampler of this width, height and radius needs \d+ more bytes/);
  // The one warning the element logs, and nothing else.
  assert.deepEqual(problems, []);
  await context.close();
});
