// "poisson-tree/worker" in node (worker_threads): fillInWorker's checks say what `new Sampler`
// says, at the call for what js/check.js checks and as the job's rejection for what the core
// checks; its own options get the same kind of messages; a small fill is the sampler's set; a
// cancelled, aborted or failed job leaves no worker running. The 2 M fill from a page, its main
// thread free, is in tests/package (from the tarball, in Chromium).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { fillInWorker } from '../../js/worker.js';
import { Sampler } from '../../js/index.js';

const ok = { width: 300, height: 200, radius: 5, seed: 1 };
const thrown = (f) => {
  try {
    f();
  } catch (e) {
    assert.ok(e instanceof Error, String(e));
    return e.message;
  }
  assert.fail('did not throw');
};
// Every worker js/worker.js starts, watched: node's Worker, wrapped (js/worker.js takes it from
// the module at each start). Its exit code says how it ended: 1 terminated, 0 run to its end.
const threads = process.getBuiltinModule('node:worker_threads');
const started = [];
threads.Worker = class extends threads.Worker {
  constructor(...args) {
    super(...args);
    started.push(new Promise((r) => this.once('exit', r)));
  }
};
/** The exit codes of the workers started since the last call, once all have exited. */
const exits = () => Promise.all(started.splice(0));

test('a bad option throws at the call, before any worker starts, with new Sampler\'s message (js/check.js, one copy)', () => {
  const cases = [{ radius: '5' }, { radius: undefined }, { width: null }, { tries: 0 }, { seed: -1 }, { scheme: 'Dense' }, { wrap: 1 },
    { radious: 5 }, { minDistance: 5 }, { radius: 5, radii: { data: [1], cols: 1, rows: 1 } }];
  for (const o of cases) {
    const options = { ...ok, ...o };
    assert.equal(thrown(() => fillInWorker(options)), thrown(() => new Sampler(options)), JSON.stringify(o));
  }
  assert.equal(thrown(() => fillInWorker(5)), 'options must be an object like { width, height, radius } (got 5)');
  assert.equal(started.length, 0, 'a worker was started for options that throw');
});

test('polygon, mask, count and depth are refused at the call, not dropped (was: the worker filled the whole rectangle, in 2-D)', () => {
  for (const o of [{ polygon: [[[1, 1], [9, 1], [9, 9]]] }, { mask: { data: [1], cols: 1, rows: 1 } }, { count: 5 }, { depth: 5 }]) {
    const [k] = Object.keys(o);
    assert.equal(thrown(() => fillInWorker({ ...ok, ...o })), `${k} is not in fillInWorker, whose worker runs "poisson-tree": fill a Sampler of "poisson-tree/variable" instead`);
  }
  assert.equal(started.length, 0, 'a worker was started for options that throw');
});

test('what only the core checks (ranges, the grid cap, a mode not built) rejects the job with new Sampler\'s message, and leaves no worker', async () => {
  const cases = [{ radius: -1 }, { width: 0 }, { width: 1e300 }, { wrap: true, width: 10 }, { maximal: true }, { radius: undefined, radii: { data: [1, 2], cols: 2, rows: 1 } }];
  for (const o of cases) {
    const options = { ...ok, ...o };
    const want = thrown(() => new Sampler(options));
    await assert.rejects(fillInWorker(options), (e) => e instanceof Error && e.message === want, JSON.stringify(o));
  }
  assert.equal((await exits()).length, cases.length, 'a worker a job, each gone');
});

test('fillInWorker\'s own options: each bad one named with the value received; a misspelt one gets "did you mean"; one given with the sampler\'s options is told where it goes', () => {
  const cases = [
    [{ onProgress: 5 }, 'onProgress must be a function, called with { points } after each chunk (got 5)'],
    [{ stepPoints: 0 }, 'stepPoints must be a whole number >= 1, the points between two progress reports (Infinity: one at the end) (got 0)'],
    [{ stepPoints: 2.5 }, /^stepPoints must .* \(got 2\.5\)$/],
    [{ stepPoints: '100' }, /^stepPoints must .* \(got "100"\)$/],
    [{ stepPoints: NaN }, /^stepPoints must .* \(got NaN\)$/],
    [{ parents: 'yes' }, 'parents must be true or false (got "yes")'],
    [{ groups: 1 }, 'groups must be true or false (got 1)'],
    [{ signal: {} }, 'signal must be an AbortSignal (new AbortController().signal) (got [object Object])'],
    [{ onprogress() {} }, /^fillInWorker's second argument has no option "onprogress": did you mean "onProgress"\? The options are onProgress, stepPoints, parents, groups, signal$/],
    [{ chunk: 100 }, /^fillInWorker's second argument has no option "chunk"; the options are onProgress,/],
  ];
  for (const [fill, want] of cases) {
    const got = thrown(() => fillInWorker(ok, fill));
    if (typeof want === 'string') assert.equal(got, want);
    else assert.match(got, want);
  }
  assert.match(thrown(() => fillInWorker(ok, () => {})), /^fillInWorker's second argument must be an object like \{ onProgress, stepPoints, parents, groups, signal \} \(got a function\)$/);
  assert.equal(thrown(() => fillInWorker({ ...ok, onProgress() {} })), 'options has no option "onProgress": it goes in the second argument, fillInWorker(options, { onProgress })');
  assert.equal(started.length, 0);
});

test('a fill in worker_threads is the sampler\'s set, parents and groups included, with progress after each chunk up to its length', async () => {
  const progress = [];
  const job = fillInWorker(ok, { onProgress: ({ points }) => progress.push(points), stepPoints: 200, parents: true, groups: true });
  assert.equal(typeof job.cancel, 'function');
  const { positions, parents, groups } = await job;
  const s = new Sampler(ok);
  s.fill();
  assert.deepEqual([positions, parents, groups], [s.positions, s.parents, s.groups]);
  assert.ok(positions.buffer.byteLength === positions.byteLength, 'the positions in a buffer of their own');
  assert.ok(progress.length >= 5 && progress.every((p, i) => p > (progress[i - 1] ?? 0) && p <= (i + 1) * 200), `progress ${progress}`);
  assert.equal(progress.at(-1), s.length);
  s.free();
  // Nothing asked for, nothing sent.
  assert.deepEqual(Object.keys(await fillInWorker(ok)), ['positions']);
  assert.equal((await exits()).length, 2);
});

test('cancel() midway rejects with an AbortError and terminates the worker; an AbortSignal does the same with its reason; one aborted already starts none; an error in onProgress stops it', async () => {
  // About 600,000 points: each job is stopped at its first report of 1,000, long before its end.
  const big = { width: 2000, height: 2000, radius: 2, seed: 1 };
  const job = fillInWorker(big, { stepPoints: 1000, onProgress: () => job.cancel() });
  await assert.rejects(job, (e) => e instanceof Error && e.name === 'AbortError' && /cancelled/.test(e.message));
  job.cancel(); // settled: nothing

  const controller = new AbortController();
  const why = new Error('the user left');
  await assert.rejects(fillInWorker(big, { stepPoints: 1000, signal: controller.signal, onProgress: () => controller.abort(why) }), (e) => e === why);
  const mistake = new Error('a bug in the page');
  await assert.rejects(fillInWorker(big, { stepPoints: 1000, onProgress: () => { throw mistake; } }), (e) => e === mistake);
  assert.deepEqual(await exits(), [1, 1, 1], 'each worker terminated (exit code 1), not run to its end (0)');

  await assert.rejects(fillInWorker(big, { signal: AbortSignal.abort() }), (e) => e.name === 'AbortError');
  assert.equal(started.length, 0, 'a worker started for a signal aborted already');
});
