// The worker of "poisson-tree/worker" (js/worker.js starts it): one fill, stepped in chunks of
// `stepPoints` points, a progress message after each, then the arrays, transferred. One job a
// worker: js/worker.js terminates it when the set arrives or the job is cancelled.
//
// Messages in: `{ options, stepPoints, parents, groups }` (the options checked already).
// Out: `{ points }` after each chunk; `{ positions, parents?, groups? }` at the end; or
// `{ error }`, the message of what the sampler threw (its option checks, out of memory).
import { Sampler } from './index.js';

// A browser's worker scope, or node's worker_threads: no import of node's module, so bundlers
// see nothing to resolve.
const port = globalThis.process?.getBuiltinModule?.('node:worker_threads')?.parentPort;
const post = port ? (m, transfer) => port.postMessage(m, transfer) : (m, transfer) => globalThis.postMessage(m, transfer);

function fill({ options, stepPoints, parents, groups }) {
  let s;
  try {
    s = new Sampler(options);
    while (!s.isDone) {
      s.stepPoints(stepPoints);
      post({ points: s.length });
    }
    // Copies the worker owns (the getters'), so their buffers can be transferred.
    const set = { positions: s.positions };
    if (parents) set.parents = s.parents;
    if (groups) set.groups = s.groups;
    post(set, Object.values(set).map((a) => a.buffer));
  } catch (e) {
    post({ error: e?.message ?? String(e) });
  } finally {
    s?.free();
  }
}

if (port) port.once('message', fill);
else globalThis.onmessage = ({ data }) => fill(data);
