// "poisson-tree/worker": `fillInWorker(options, { onProgress, stepPoints, parents, groups, signal })`,
// a set of any size filled off the main thread. The main thread checks the options (js/check.js,
// the sampler's own checks and messages), starts js/fill-worker.js and hands back its arrays,
// transferred; it never loads the wasm. What only the core checks (ranges, the grid cap, a mode
// not built) comes back from the worker's `new Sampler` as the promise's rejection, in the same
// words. One worker a job, terminated when the set arrives, on cancel() and on abort.
import { bool, fail, read, show, U32_MAX, options as checked } from './check.js';

const JOB = ['onProgress', 'stepPoints', 'parents', 'groups', 'signal'];
const SECOND = "fillInWorker's second argument";

/** The second argument, checked, defaults filled. */
function job(o) {
  if (o === undefined) o = {};
  else if (o === null || typeof o !== 'object') fail(SECOND, `must be an object like { ${JOB.join(', ')} }`, o);
  const { onProgress, stepPoints = 50000, parents = false, groups = false, signal } = read(o, JOB, SECOND);
  if (onProgress !== undefined && typeof onProgress !== 'function') fail('onProgress', 'must be a function, called with { points } after each chunk', onProgress);
  // At least 1: a chunk that may accept nothing would never end the fill.
  if (!(typeof stepPoints === 'number' && stepPoints >= 1 && (Number.isInteger(stepPoints) || stepPoints === Infinity))) {
    fail('stepPoints', 'must be a whole number >= 1, the points between two progress reports (Infinity: one at the end)', stepPoints);
  }
  if (signal !== undefined && !(typeof signal?.aborted === 'boolean' && typeof signal.addEventListener === 'function')) fail('signal', 'must be an AbortSignal (new AbortController().signal)', signal);
  return { onProgress, stepPoints: Math.min(stepPoints, U32_MAX), parents: bool(parents, 'parents'), groups: bool(groups, 'groups'), signal };
}

/** A job option given with the sampler's options: the name, to say where it goes. */
const misplaced = (o) => {
  try {
    return o !== null && typeof o === 'object' ? JOB.find((k) => Object.hasOwn(o, k)) : undefined;
  } catch {
    return undefined; // an unreadable object: checked() says so
  }
};

/**
 * The worker, as `{ post, listen(got, lost), kill }`: a module `Worker` where there is one (a
 * browser), else node's worker_threads.
 */
function spawn() {
  if (typeof Worker === 'function') {
    // This literal form is what Vite, webpack 5 and Parcel look for: they bundle fill-worker.js
    // (with the sampler) and rewrite the URL.
    const w = new Worker(new URL('./fill-worker.js', import.meta.url), { type: 'module' });
    return {
      post: (m) => w.postMessage(m),
      listen(got, lost) {
        w.onmessage = (e) => got(e.data);
        w.onmessageerror = () => lost('sent a message that could not be read');
        w.onerror = (e) => {
          e.preventDefault();
          lost(e.message ? `failed: ${e.message}` : "could not load fill-worker.js, which must be served beside worker.js (Vite's dev server: optimizeDeps.exclude ['poisson-tree/worker']; esbuild: a second entry; see docs/frameworks.md)");
        };
      },
      kill: () => w.terminate(),
    };
  }
  const threads = globalThis.process?.getBuiltinModule?.('node:worker_threads');
  if (!threads) fail('fillInWorker', 'needs a module Worker (a browser\'s) or node\'s worker_threads (node >= 20.16), and there is neither here');
  // Not `new URL('./fill-worker.js', import.meta.url)`, which a bundler would copy again as an
  // asset, nor `import.meta.url`, which webpack writes into a page's bundle as the build's path.
  const w = new threads.Worker(`${import.meta.dirname}/fill-worker.js`);
  return {
    post: (m) => w.postMessage(m),
    listen(got, lost) {
      w.on('message', got);
      w.on('error', (e) => lost(`failed: ${e?.message ?? e}`));
      w.on('exit', (code) => lost(`exited (code ${code}) before the set was done`));
    },
    kill: () => void w.terminate(),
  };
}

/**
 * Fill a sampler of `options` (those of `new Sampler`, from "poisson-tree") in a worker: a
 * promise of `{ positions, parents?, groups? }`, the arrays transferred from the worker, with
 * `cancel(reason?)`.
 */
export function fillInWorker(options, fill) {
  const wrong = misplaced(options);
  if (wrong) fail('options', `has no option ${show(wrong)}: it goes in the second argument, fillInWorker(options, { ${wrong} })`);
  const o = checked(options);
  // The worker runs "poisson-tree", which has none of these: refused here, not dropped.
  for (const k of ['polygon', 'mask', 'count', 'depth']) if (o[k] !== undefined) fail(k, `is not in fillInWorker, whose worker runs "poisson-tree": fill a Sampler of "poisson-tree/variable" instead`);
  const { width, height, radius, radii, tries, seed, dense, nonCrossing, wrap, maximal } = o;
  const { onProgress, stepPoints, parents, groups, signal } = job(fill);
  // What the worker's `new Sampler` is given: the values read here, once (a getter ran once).
  const sent = { width, height, ...(radii === undefined ? { radius } : { radii }), tries, seed, scheme: dense ? 'dense' : 'classic', nonCrossing, wrap, maximal };
  let stop;
  const promise = new Promise((resolve, reject) => {
    if (signal?.aborted) return reject(signal.reason);
    const worker = spawn();
    let done = false;
    const abort = () => stop(signal.reason);
    const finish = (settle, value) => {
      if (done) return;
      done = true;
      worker.kill();
      signal?.removeEventListener('abort', abort);
      settle(value);
    };
    stop = (reason) => finish(reject, reason);
    worker.listen((m) => {
      if (m.error !== undefined) finish(reject, new Error(m.error));
      else if (m.positions) finish(resolve, m);
      else if (onProgress && !done) {
        try {
          onProgress({ points: m.points });
        } catch (e) {
          finish(reject, e); // the caller's error, and the worker stopped
        }
      }
    }, (why) => finish(reject, new Error(`fillInWorker: the worker ${why}`)));
    signal?.addEventListener('abort', abort);
    try {
      worker.post({ options: sent, stepPoints, parents, groups });
    } catch (e) {
      finish(reject, new Error(`fillInWorker: the options could not be sent to the worker (${e.message}): pass plain data`));
    }
  });
  promise.cancel = (reason = new DOMException('fillInWorker() was cancelled', 'AbortError')) => stop?.(reason);
  return promise;
}
