// `node tools/soak.mjs [--times N]`: the bad-input matrix as a soak (`make test-slow`, N = 10).
// Random hostile values (the matrix's kinds: NaN, infinities, zero, negatives, huge, strings,
// null, objects, arrays, BigInts, booleans, getters that throw) put into every option and
// method argument of each entry, 500 × N calls an entry, each entry in a fresh process
// (js/sampler.js is one module per process). Every call either returns or throws an Error with
// a message, never a wasm trap (WebAssembly.RuntimeError) or a non-Error; every 25 calls a
// fresh sampler fills and keeps the rules (tests/node/validate.mjs). Prints the counts; exits 1
// on the first failure.
import { execFileSync } from 'node:child_process';

const ENTRIES = ['index.js', 'slim.js', 'variable.js'];
const BASE = 500;

async function run(entry, calls, seed) {
  const { Sampler } = await import(`../js/${entry}`);
  const { validate } = await import('../tests/node/validate.mjs');
  let state = seed >>> 0 || 1;
  const rnd = () => ((state = (Math.imul(state, 1664525) + 1013904223) >>> 0) / 2 ** 32);
  const pick = (a) => a[Math.floor(rnd() * a.length)];
  const thrower = { get width() { throw new Error('a getter that throws'); } };
  const BAD = [NaN, Infinity, -Infinity, 0, -0, -1, 1e300, -1e300, 1e-300, 2 ** 32, 2 ** 53 + 2, 1.5, '5', '', undefined, null, {}, [], [1, 2], 5n, -1n, 2n ** 64n, true, false, () => 1, Symbol('s'), thrower];
  const GOOD = { width: [1, 7.5, 50, 300], height: [1, 9, 60, 200], radius: [0.8, 3, 12, 40], tries: [1, 5, 30, 60], seed: [0, 1, 2 ** 53, 7n] };
  const value = (key) => (rnd() < 0.6 ? pick(BAD) : pick(GOOD[key] ?? BAD));
  const RADII = [
    { data: [1, 2], cols: 2, rows: 1 }, { data: [NaN, 2], cols: 2, rows: 1 }, { data: [1, 2], cols: 3, rows: 1 }, { data: new Float32Array([0, 1]), cols: 2, rows: 1 },
    { data: [1e-300], cols: 1, rows: 1 }, { data: [3.5e38], cols: 1, rows: 1 }, { data: [2], cols: 1e9, rows: 1e9 }, { data: [2, 3, 4], cols: NaN, rows: 1 },
    { image: { width: 2, height: 1, data: new Uint8ClampedArray(8) }, min: 1, max: 4 }, { image: { width: NaN, height: 1, data: new Uint8ClampedArray(8) }, min: 1, max: 4 },
    { image: { width: 2, height: 1, data: new Uint8ClampedArray(8) }, min: 1e-50, max: 4, gamma: 1.4 }, { image: { width: 2, height: 1, data: new Uint8ClampedArray(8) }, min: 4, max: 1 },
    { image: null, min: 1, max: 2 }, { data: [1], cols: 1, rows: 1, gamma: 2 }, null, 5, 'x', [],
  ];
  const METHODS = [
    (s) => s.step(), (s) => s.stepPoints(value('n')), (s) => s.stepIterations(value('n')), (s) => s.fill(), (s) => s.reset(),
    (s) => s.addSeed(value('x'), value('y'), rnd() < 0.5 ? undefined : value('g'), rnd() < 0.7 ? undefined : value('p')),
    (s) => s.nearest(value('x'), value('y')), (s) => s.nearestMap(value('c'), value('r'), rnd() < 0.5 ? new Uint32Array(16) : value('o')),
    (s) => s.setTracing(rnd() < 0.5 ? rnd() < 0.5 : value('on')), (s) => s.views(), (s) => [s.positions, s.parents, s.groups, s.radii, s.traceCandidates, s.memoryBytes],
  ];
  let made = 0, threw = 0, returned = 0;
  const odd = new Map(); // Errors that are not plain Errors (a TypeError from a Symbol, say)
  // A valid sampler's options with one or two of them made hostile (or none, a quarter of the
  // time, so that the methods get real samplers to be called on).
  const KEYS = ['width', 'height', 'radius', 'tries', 'seed', 'scheme', 'nonCrossing', 'wrap', 'maximal', 'radii', 'radious'];
  const hostile = (key) => (key === 'scheme' ? pick(['fast', 1, null, '', 'Classic']) : ['nonCrossing', 'wrap', 'maximal'].includes(key) ? pick([1, 'yes', null, {}])
    : key === 'radii' ? pick(RADII) : pick(BAD));
  const sampler = () => {
    const o = { width: pick(GOOD.width), height: pick(GOOD.height), tries: pick(GOOD.tries), seed: pick(GOOD.seed), scheme: pick(['classic', 'dense']) };
    if (entry === 'variable.js' && rnd() < 0.5) o.radii = { data: [pick(GOOD.radius), pick(GOOD.radius)], cols: 2, rows: 1 };
    else o.radius = pick(GOOD.radius);
    if (rnd() < 0.2) o.nonCrossing = true;
    const n = rnd() < 0.25 ? 0 : rnd() < 0.8 ? 1 : 2;
    for (let i = 0; i < n; i++) {
      const key = pick(KEYS);
      o[key] = hostile(key);
    }
    return o;
  };
  const attempt = (f) => {
    try {
      f();
      returned++;
    } catch (e) {
      if (e instanceof WebAssembly.RuntimeError || !(e instanceof Error) || !e.message) {
        throw new Error(`${entry}: ${e instanceof Error ? `${e.constructor.name}: ${e.message}` : `a non-Error: ${String(e)}`}`);
      }
      threw++;
      if (e.constructor !== Error) odd.set(`${e.constructor.name}: ${e.message.slice(0, 90)}`, (odd.get(`${e.constructor.name}: ${e.message.slice(0, 90)}`) ?? 0) + 1);
    }
  };
  let s = null;
  for (let i = 0; i < calls; i++) {
    if (!s || rnd() < 0.15) {
      s?.free();
      s = null;
      const o = sampler();
      attempt(() => { s = new Sampler(o); made++; });
    } else attempt(() => pick(METHODS)(s));
    if (i % 25 === 24) {
      const ok = new Sampler({ width: 80, height: 60, radius: 4, seed: i });
      ok.fill();
      validate(ok);
      ok.free();
    }
  }
  s?.free();
  return { entry, calls, made, threw, returned, odd: [...odd] };
}

if (process.argv[2] === '--child') {
  const [entry, calls, seed] = process.argv.slice(3);
  console.log(JSON.stringify(await run(entry, Number(calls), Number(seed))));
} else {
  const at = process.argv.indexOf('--times'), times = at > 0 ? Number(process.argv[at + 1]) : 1;
  let total = 0;
  for (const [i, entry] of ENTRIES.entries()) {
    const out = JSON.parse(execFileSync(process.execPath, [new URL(import.meta.url).pathname, '--child', entry, String(BASE * times), String(i + 1)], { encoding: 'utf8' }));
    total += out.calls;
    console.log(`soak: bad-input matrix, ${entry}: ${out.calls} calls (${out.made} samplers made, ${out.threw} Errors, ${out.returned} returned), 0 traps`);
    for (const [what, n] of out.odd) console.log(`  not a plain Error (${n}×): ${what}`);
  }
  console.log(`soak: bad-input matrix: ${total} calls in ${ENTRIES.length} entries (${BASE} × ${times} each), 0 traps`);
}
