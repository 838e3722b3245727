import type { Sampler } from './sampler.js';

export interface Snapshot {
  positions: Float64Array;
  parents: Int32Array;
  groups: Uint32Array;
}

/** Copies of the flat arrays, safe to keep across calls. */
export function snapshot(sampler: Sampler): Snapshot;

/** Calls `fn` for each parent->child edge of points [from, length). */
export function forEachEdge(
  sampler: Sampler,
  fn: (x0: number, y0: number, x1: number, y1: number, group: number, child: number) => void,
  from?: number,
): void;
