// The messages of js/check.js as a user reads them: the value received, "is missing", "did you
// mean", the peers' names (poisson-disk-sampling's) pointed to ours, and a second argument refused.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { Sampler, poissonDisc } from '../../js/index.js';
import { nearestName, show } from '../../js/check.js';

const ok = { width: 100, height: 80, radius: 5, seed: 1 };
const message = (f) => {
  try {
    f();
  } catch (e) {
    assert.ok(e instanceof Error && !(e instanceof WebAssembly.RuntimeError), String(e));
    return e.message;
  }
  assert.fail('did not throw');
};

test('every option\'s error carries the value received (was: "radius must be a number" for "5" and for a missing radius alike)', () => {
  const cases = [
    [{ radius: '5' }, 'radius must be a number (got "5")'],
    [{ radius: 5n }, 'radius must be a number (got 5n)'],
    [{ radius: null }, 'radius must be a number (got null)'],
    // An array shows its items (was: "[object Array]"), nested ones one level deep.
    [{ radius: [5] }, 'radius must be a number (got [5])'],
    [{ radius: [[1, 2], 3, 4, 5, 6] }, 'radius must be a number (got [[...], 3, 4, 5, ...])'],
    [{ radius: new Float64Array(2) }, 'radius must be a number (got [object Float64Array])'],
    [{ radius: -1 }, 'radius must be a finite number from 1e-100 to 1e100 (got -1)'],
    [{ radius: NaN }, 'radius must be a finite number from 1e-100 to 1e100 (got NaN)'],
    [{ width: 0 }, 'width must be a finite number > 0 (got 0)'],
    [{ height: -Infinity }, 'height must be a finite number > 0 (got -Infinity)'],
    [{ width: 1e300 }, /^radius too small for this width and height \(.*8388608.*\); use a larger radius or a smaller size \(got 1e\+300 x 80, radius 5\)$/],
    [{ tries: 0 }, 'tries must be an integer from 1 to 10000 (got 0)'],
    [{ tries: '30' }, 'tries must be an integer from 1 to 10000 (got "30")'],
    [{ seed: -1 }, /^seed must be .* \(got -1\)$/],
    [{ seed: 2n ** 64n }, /^seed must be .* \(got 18446744073709551616n\)$/],
    [{ scheme: 'Dense' }, 'scheme must be "classic" or "dense" (got "Dense")'],
    [{ nonCrossing: 'yes' }, 'nonCrossing must be true or false (got "yes")'],
    [{ wrap: 1 }, 'wrap must be true or false (got 1)'],
    [{ maximal: {} }, 'maximal must be true or false (got [object Object])'],
  ];
  for (const [o, want] of cases) {
    const got = message(() => new Sampler({ ...ok, ...o }));
    if (typeof want === 'string') assert.equal(got, want);
    else assert.match(got, want);
  }
  assert.equal(message(() => new Sampler(5)), 'options must be an object like { width, height, radius } (got 5)');
  // A point passed as poisson-disk-sampling's addPoint takes it shows the array it was.
  const t = new Sampler(ok);
  assert.equal(message(() => t.addSeed([5, 5])), 'x must be a number (got [5, 5])');
  t.free();
  const s = new Sampler(ok);
  assert.equal(message(() => s.stepPoints(-1)), 'n must be a whole number >= 0 (or Infinity) (got -1)');
  assert.equal(message(() => s.addSeed('1', 2)), 'x must be a number (got "1")');
  assert.equal(message(() => s.addSeed(1, 2, 1.5)), 'group must be a whole number from 0 to 4294967295 (got 1.5)');
  assert.equal(message(() => s.addSeed(1, 2, 0, 7)), 'parent must be the index of an earlier point (there are 0) (got 7)');
  assert.equal(message(() => s.setTracing(1)), 'on must be true or false (got 1)');
  assert.equal(message(() => s.nearestMap(4, 4, new Uint32Array(3))), 'out must be a Uint32Array of cols * rows = 16 (got 3)');
  s.free();
});

test('a missing width, height or radius says "is missing" and what to give', () => {
  assert.equal(message(() => new Sampler({ width: 10, height: 10 })), 'radius is missing: give the smallest distance between points, { width, height, radius: 10 } (or count: 500 for exactly that many)');
  assert.equal(message(() => new Sampler({ height: 10, radius: 1 })), 'width is missing: give { width, height, radius }');
  assert.match(message(() => new Sampler({ width: 10, radius: 1 })), /^height is missing/);
  assert.match(message(() => new Sampler({})), /^width is missing/);
});

test('a misspelt option: "did you mean" the nearest by edit distance (a slip, a swap, a letter missing, the case), and none for a name far from every option', () => {
  for (const [bad, want] of [['radus', 'radius'], ['raduis', 'radius'], ['radious', 'radius'], ['Width', 'width'], ['hieght', 'height'],
    ['nonCrosing', 'nonCrossing'], ['noncrossing', 'nonCrossing'], ['seeds', 'seed'], ['trys', 'tries'], ['shceme', 'scheme'], ['maxmal', 'maximal']]) {
    assert.match(message(() => new Sampler({ ...ok, [bad]: 1 })), new RegExp(`^options has no option "${bad}": did you mean "${want}"\\? The options are width, height, depth, radius,`), bad);
  }
  for (const bad of ['k', 'mode', 'density', 'x'.repeat(10000)]) {
    const m = message(() => new Sampler({ ...ok, [bad]: 1 }));
    assert.doesNotMatch(m, /did you mean/, bad);
    assert.match(m, /; the options are width, height, depth, radius, radii, tries, seed, scheme, nonCrossing, wrap, maximal, polygon, mask, count$/);
    assert.ok(m.length < 200, 'a long name is cut');
  }
  assert.equal(nearestName('radiu', ['radius', 'radii']), 'radius');
  assert.equal(nearestName('wrapp', ['width', 'wrap']), 'wrap');
});

test('poisson-disk-sampling\'s names point to ours and to the README\'s "Coming from poisson-disk-sampling"', () => {
  for (const [name, ours] of [['shape', 'width and height'], ['minDistance', 'radius'], ['maxDistance', 'left out (candidates fall within 2 x radius), or radii for a distance that varies'], ['distanceFunction', 'radii'], ['bias', 'radii']]) {
    const m = message(() => new Sampler({ width: 1, height: 1, radius: 1, [name]: 1 }));
    assert.equal(m, `options has no option "${name}": poisson-disk-sampling's ${name} is ${ours} here; coming from poisson-disk-sampling? see "Coming from poisson-disk-sampling" in the README`);
  }
});

test('a second argument (poisson-disk-sampling\'s rng) is refused, pointing to seed (was: silently ignored)', () => {
  for (const f of [() => new Sampler(ok, Math.random), () => poissonDisc(ok, Math.random)]) {
    assert.match(message(f), /^(Sampler|poissonDisc) takes one argument, the options \(got a second: a function\); for a repeatable set give \{ seed: 42 \} in them, not a random generator; coming from poisson-disk-sampling\? see "Coming from poisson-disk-sampling" in the README$/);
  }
  assert.match(message(() => new Sampler(ok, 7)), /got a second: 7/);
  // An explicit undefined is no second argument (a wrapper passing its own optional one on).
  new Sampler(ok, undefined).free();
  assert.ok(poissonDisc(ok, undefined).length > 10);
});

test('show(): a value as a message prints it, briefly, whatever it is (a Proxy that traps included)', () => {
  assert.equal(show('x'.repeat(100)), JSON.stringify('x'.repeat(40)));
  assert.equal(show(undefined), 'undefined');
  assert.equal(show(Symbol('s')), 'Symbol(s)');
  assert.equal(show(new Map()), '[object Map]');
  assert.equal(show(Object.create(null)), '[object Object]');
  assert.equal(show(() => { /* a long body */ }), 'a function');
  assert.equal(show(new Proxy({}, { get() { throw new Error('trap'); } })), 'an object');
  assert.match(message(() => new Sampler({ ...ok, radius: new Proxy({}, { get() { throw new Error('trap'); } }) })), /^radius must be a number \(got an object\)$/);
});
