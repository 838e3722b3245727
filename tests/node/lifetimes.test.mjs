// Lifetimes and option names: each test is named after what a user hit (issues 10 and 13).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { setFlagsFromString } from 'node:v8';
import { runInNewContext } from 'node:vm';
import { execFileSync } from 'node:child_process';
import { initSync, poissonDisc, Sampler } from '../../js/index.js';
import { validate } from './validate.mjs';

const bytes = readFileSync(new URL('../../pkg/poisson_tree_bg.wasm', import.meta.url));
const ok = { width: 300, height: 200, radius: 6, seed: 1 };

test('new Sampler with no init() loads the wasm itself, from either entry (was: reading rawsampler_check of undefined)', () => {
  // A fresh process: nothing has loaded the module before the first use.
  for (const entry of ['index.js', 'slim.js']) {
    const url = new URL(`../../js/${entry}`, import.meta.url).href;
    const out = execFileSync(process.execPath, ['--input-type=module', '-e', `
      const { init, Sampler, poissonDisc } = await import(${JSON.stringify(url)});
      const s = new Sampler({ width: 100, height: 100, radius: 5, seed: 1 });
      console.log(s.fill(), poissonDisc({ width: 100, height: 100, radius: 5, seed: 1 }).length / 2);`], { encoding: 'utf8' });
    const [a, b] = out.trim().split(' ').map(Number);
    assert.ok(a > 200 && a === b, `${entry}: ${out}`);
  }
});

test('await init() in node, from either entry, loads the module (was: "fetch failed" with the npm README\'s await init())', () => {
  for (const entry of ['index.js', 'slim.js']) {
    const url = new URL(`../../js/${entry}`, import.meta.url).href;
    const out = execFileSync(process.execPath, ['--input-type=module', '-e', `
      const { init, Sampler } = await import(${JSON.stringify(url)});
      const wasm = await init();
      console.log(wasm.memory instanceof WebAssembly.Memory, (await init()) === wasm, new Sampler({ width: 100, height: 100, radius: 5, seed: 1 }).fill());`], { encoding: 'utf8' });
    assert.match(out, /^true true \d{3}/, `${entry}: ${out}`);
  }
});

test('wrap: in poisson-tree (the inlined wasm has it); poisson-tree/slim leaves it out and says which entry has it', () => {
  const out = {};
  for (const entry of ['index.js', 'slim.js']) {
    const url = new URL(`../../js/${entry}`, import.meta.url).href;
    out[entry] = execFileSync(process.execPath, ['--input-type=module', '-e', `
      const { Sampler } = await import(${JSON.stringify(url)});
      try { const s = new Sampler({ width: 100, height: 100, radius: 5, seed: 1, wrap: true }); console.log(s.wrap, s.fill()); }
      catch (e) { console.log('threw', e.message); }`], { encoding: 'utf8' }).trim();
  }
  assert.match(out['index.js'], /^true \d{3}$/);
  assert.equal(out['slim.js'], 'threw wrap is not in this build (Cargo feature `wrap`); poisson-tree/slim leaves it out: import "poisson-tree" for it');
});

test('initSync() without bytes: the entry\'s own (was: "Argument 0 must be a buffer source")', () => {
  const wasm = initSync();
  assert.ok(wasm.memory instanceof WebAssembly.Memory);
  // Once loaded, any form returns the same instance: one module per page, whatever is passed.
  assert.equal(initSync({ module: bytes }), wasm);
});

const wasm = initSync({ module: bytes });

test('a misspelt option throws and names it (was: silently ignored)', () => {
  for (const bad of ['radious', 'mode', 'nonCrosing', 'Width', 'k']) {
    assert.throws(() => new Sampler({ ...ok, [bad]: 1 }), { name: 'Error', message: new RegExp(`has no option "${bad}"[:;] .*the options are width, height, depth, radius, radii, tries, seed, scheme, nonCrossing, wrap`, 'i') });
  }
  // Every known option together is fine.
  new Sampler({ ...ok, tries: 5, scheme: 'dense', nonCrossing: false }).free();
});

test('inherited properties are not options (was: Object.prototype.tries was used)', () => {
  try {
    Object.prototype.tries = 1;
    Object.prototype.scheme = 'dense';
    const s = new Sampler(ok);
    assert.equal(s.tries, 30);
    assert.equal(s.scheme, 'classic');
    s.free();
    // An options object with a prototype of its own: only its own properties count.
    const s2 = new Sampler(Object.assign(Object.create({ radius: 99 }), { width: 10, height: 10, radius: 1 }));
    assert.equal(s2.radius, 1);
    s2.free();
  } finally {
    delete Object.prototype.tries;
    delete Object.prototype.scheme;
  }
});

test('a second free() is a no-op and any use after free() says it was freed (was: null pointer passed to rust)', () => {
  const s = new Sampler(ok);
  s.fill();
  s.free();
  s.free();
  s[Symbol.dispose]?.();
  const freed = { name: 'Error', message: 'Sampler was freed (free() was called): make a new Sampler' };
  const calls = {
    step: () => s.step(), stepPoints: () => s.stepPoints(1), stepIterations: () => s.stepIterations(1), fill: () => s.fill(),
    reset: () => s.reset(), addSeed: () => s.addSeed(1, 1), nearest: () => s.nearest(1, 1),
    nearestMap: () => s.nearestMap(1, 1, new Uint32Array(1)), setTracing: () => s.setTracing(true),
  };
  for (const [name, call] of Object.entries(calls)) assert.throws(call, freed, name);
  for (const g of ['positions', 'parents', 'groups', 'active', 'traceCandidates', 'length', 'isDone', 'width', 'radius', 'scheme', 'gridCols']) {
    assert.throws(() => s[g], freed, g);
  }
});

test('using: Symbol.dispose frees the sampler', { skip: !Symbol.dispose && 'no Symbol.dispose in this node' }, () => {
  const s = new Sampler(ok);
  s[Symbol.dispose]();
  assert.throws(() => s.length, /was freed/);
});

test('a sampler the program forgets is freed by the garbage collector', async () => {
  setFlagsFromString('--expose-gc');
  const gc = runInNewContext('gc');
  // 24 MB of grid each; 40 of them kept would need about 1 GB of wasm memory.
  const big = { width: 2000, height: 2000, radius: 2, seed: 1 };
  const one = new Sampler(big);
  const each = one.memoryBytes;
  one.free();
  for (let i = 0; i < 40; i++) {
    new Sampler(big).stepPoints(10);
    gc();
    await new Promise((r) => setImmediate(r));
  }
  const held = wasm.memory.buffer.byteLength;
  assert.ok(held < 8 * each, `wasm memory ${held >> 20} MiB after 40 forgotten samplers of ${each >> 20} MiB`);
});

test('poissonDisc returns the whole set as an array the caller owns (was: fill() returned a count)', () => {
  const xy = poissonDisc(ok);
  const s = new Sampler(ok);
  s.fill();
  assert.deepEqual([...xy], [...s.positions], 'the same points as a Sampler with the same seed');
  s.free();
  assert.ok(xy.length > 200 && xy.buffer !== wasm.memory.buffer, 'a copy, not a view into wasm memory');
  // It stays right after wasm memory grows and other samplers reuse the memory.
  const before = [...xy];
  poissonDisc({ width: 2000, height: 2000, radius: 2, seed: 2 });
  assert.deepEqual([...xy], before);
  assert.throws(() => poissonDisc({ ...ok, radious: 3 }), /has no option "radious"/);
  assert.throws(() => poissonDisc({ width: 1, height: 1, radius: -1 }), /radius must be/);
});

test('nearestMap is bounded: a huge raster is refused, not a trap, and no memory is kept (was: RuntimeError: unreachable, 513 MiB kept)', () => {
  const s = new Sampler(ok);
  s.fill();
  const before = wasm.memory.buffer.byteLength;
  // Passes every argument check of old: a Uint32Array of exactly cols * rows.
  assert.throws(() => s.nearestMap(2 ** 30, 1, new Uint32Array(2 ** 30)), { name: 'Error', message: /maps at most 4096 x 4096 pixels a call: map tiles/ });
  // The sampler is fine afterwards, and a wide raster runs in spans of bounded memory.
  const wide = new Uint32Array(2 ** 20);
  s.nearestMap(2 ** 20, 1, wide);
  assert.ok(wide.every((k) => k < s.length));
  assert.equal(wasm.memory.buffer.byteLength, before, 'no wasm memory grown for the map');
  s.free();
});

test('nearestMap refuses an out that lives in wasm memory (was: the active list overwritten)', () => {
  const s = new Sampler(ok);
  s.stepPoints(50);
  const active = s.active;
  // The getter is a copy now, so passing it is harmless; the zero-copy view is refused.
  s.nearestMap(active.length, 1, s.active);
  assert.throws(() => s.nearestMap(active.length, 1, s.views().active), { name: 'Error', message: /out must not be a view of wasm memory/ });
  assert.deepEqual(s.active, active, 'unchanged');
  s.free();
});

test('out of memory is an Error that says so, with the bytes asked for; the module and other samplers go on (was: RuntimeError: unreachable, then borrow errors)', () => {
  // A fresh process whose wasm memory is grown to the 4 GiB ceiling first (address space only:
  // the pages are never touched), so the next large allocation must fail.
  const url = new URL('../../js/index.js', import.meta.url).href;
  const out = JSON.parse(execFileSync(process.execPath, ['--input-type=module', '-e', `
    const { initSync, Sampler } = await import(${JSON.stringify(url)});
    const wasm = initSync();
    const small = new Sampler({ width: 300, height: 200, radius: 5, seed: 1, tries: 10000 });
    wasm.memory.grow(65536 - wasm.memory.buffer.byteLength / 65536);
    const tryIt = (f) => { try { f(); return 'ok'; } catch (e) { return (e instanceof WebAssembly.RuntimeError ? 'TRAP ' : '') + e.message; } };
    const big = tryIt(() => new Sampler({ width: 4000, height: 4000, radius: 2 }));
    const tracing = tryIt(() => small.setTracing(true));
    const filled = small.fill();
    const again = tryIt(() => new Sampler({ width: 4000, height: 4000, radius: 2 }));
    const fits = tryIt(() => new Sampler({ width: 50, height: 50, radius: 5 }).fill());
    const tracingOff = small.tracing === false;
    small.free();
    console.log(JSON.stringify({ big, tracing, filled, tracingOff, again, fits }));`], { encoding: 'utf8' }));
  assert.match(out.big, /^out of memory: a sampler of this width, height and radius needs \d{8,} more bytes and wasm memory \(4294967296 bytes\) cannot grow/);
  assert.match(out.tracing, /^out of memory: setTracing\(\) needs \d+ more bytes/);
  assert.ok(out.filled > 1000, 'the sampler that was there fills');
  assert.equal(out.tracingOff, true, 'a refused setTracing(true) leaves tracing off');
  assert.equal(out.again, out.big, 'the same answer again: nothing was poisoned');
  assert.equal(out.fits, 'ok', 'what fits in the free list is still made');
});

test('a trap marks that sampler dead with a message that says so; later calls and free() say the same (was: "recursive use of an object detected")', () => {
  const s = new Sampler(ok);
  const other = new Sampler(ok);
  s.stepPoints(20);
  // No checked call traps any more; a write through a view, which the docs forbid, still can:
  // an active list pointing past the points makes the step index out of bounds in Rust.
  s.views().active.fill(0x7fffffff);
  assert.throws(() => s.step(), (e) => e instanceof Error && !(e instanceof WebAssembly.RuntimeError)
    && /^Sampler is unusable: the wasm module trapped in step\(\) \(unreachable\); make a new Sampler$/.test(e.message)
    && e.cause instanceof WebAssembly.RuntimeError);
  assert.throws(() => s.fill(), { message: /trapped in step\(\)/ });
  assert.throws(() => s.length, { message: /trapped in step\(\)/ });
  s.free(); // quiet: what cannot be released is not tried
  s.free();
  other.fill();
  validate(other);
  const third = new Sampler(ok);
  assert.ok(third.fill() > 100, 'the module goes on');
  other.free();
  third.free();
});

test('radii: in poisson-tree/variable; poisson-tree and poisson-tree/slim leave it out and say which entry has it', () => {
  const out = {};
  for (const entry of ['variable.js', 'index.js', 'slim.js']) {
    const url = new URL(`../../js/${entry}`, import.meta.url).href;
    out[entry] = execFileSync(process.execPath, ['--input-type=module', '-e', `
      const { Sampler } = await import(${JSON.stringify(url)});
      try { const s = new Sampler({ width: 100, height: 100, radii: { data: new Float32Array([2, 6]), cols: 2, rows: 1 }, seed: 1 }); console.log(s.fill() > 100 ? 'filled' : 'few'); s.free(); }
      catch (e) { console.log('threw', e.message); }`], { encoding: 'utf8' }).trim();
  }
  assert.equal(out['variable.js'], 'filled');
  const not = "threw radii is in poisson-tree/variable, not this entry: import { Sampler } from 'poisson-tree/variable'";
  assert.equal(out['index.js'], not);
  assert.equal(out['slim.js'], not);
});

test('two init() at once, or initSync() while init() compiles, give one module (was: the second replaced the first, and samplers made in between trapped)', () => {
  const url = new URL('../../js/index.js', import.meta.url).href;
  const out = execFileSync(process.execPath, ['--input-type=module', '-e', `
    const { init, initSync, Sampler } = await import(${JSON.stringify(url)});
    const first = init(), second = init();
    const sync = initSync();
    const s = new Sampler({ width: 200, height: 200, radius: 4, seed: 1 });
    const [a, b] = await Promise.all([first, second]);
    // Both promises and initSync() name the same instance, and the sampler made before they
    // resolved still works in it.
    console.log(a === b && a === sync, s.fill() > 500, s.length === new Sampler({ width: 200, height: 200, radius: 4, seed: 1 }).fill());`], { encoding: 'utf8' }).trim();
  assert.equal(out, 'true true true');
});
