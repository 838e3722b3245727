// "poisson-tree/worker": a set of any size filled in a worker (js/worker.js), the main thread free.
import type { SlimOptions } from './sampler.js';

/** What the worker's sampler (that of "poisson-tree") runs: one radius, either scheme, `wrap`. */
export type WorkerOptions = SlimOptions & {
  /** A torus: the set tiles every width and height (each at least 4 × radius). */
  wrap?: boolean;
};

/** How the job runs, and what it hands back besides the positions. */
export interface FillOptions {
  /** Called on the main thread after each chunk, with the points so far (monotone; the last is the set's length). */
  onProgress?: (progress: { points: number }) => void;
  /** Points a chunk, between two progress reports: a whole number ≥ 1, or `Infinity` (one report, at the end). Default 50000. */
  stepPoints?: number;
  /** Also hand back the parents (`Int32Array`, -1 for seeds). Default false. */
  parents?: boolean;
  /** Also hand back the groups (`Uint32Array`). Default false. */
  groups?: boolean;
  /**
   * Aborting it terminates the worker and rejects the job with `signal.reason`: an `AbortSignal`,
   * typed by what the job reads of it, so a project with neither the DOM lib nor node's types
   * compiles too.
   */
  signal?: {
    readonly aborted: boolean;
    readonly reason?: unknown;
    addEventListener(type: 'abort', listener: () => void, options?: { once?: boolean }): void;
    removeEventListener(type: 'abort', listener: () => void): void;
  };
}

/** The set: arrays transferred from the worker, yours to keep (`positions[2i], positions[2i+1]` is point i). */
export interface FillResult {
  positions: Float64Array;
  /** With `parents: true`. */
  parents?: Int32Array;
  /** With `groups: true`. */
  groups?: Uint32Array;
}

/** The job: a promise of the set, and `cancel()`. */
export interface FillJob extends Promise<FillResult> {
  /**
   * Terminate the worker and reject the job with `reason` (by default a `DOMException` named
   * `"AbortError"`); nothing once the job has settled.
   */
  cancel(reason?: unknown): void;
}

/**
 * Fill a sampler of `options` in a worker (a module `Worker`, or node's `worker_threads`): the
 * options are checked here, with the sampler's messages (a bad one throws, as `new Sampler`
 * does; what only the wasm checks, ranges and the grid cap, rejects the job in the same words).
 */
export function fillInWorker(options: WorkerOptions, fill?: FillOptions): FillJob;
