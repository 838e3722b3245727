export { default as init, initSync, Sampler, StepKind } from './pkg/poisson_tree.js';
export type { InitInput, InitOutput, SyncInitInput } from './pkg/poisson_tree.js';
import type { Sampler } from './pkg/poisson_tree.js';

/** Options accepted by `new Sampler(options)`. */
export interface SamplerOptions {
  width: number;
  height: number;
  radius: number;
  /** Candidates per active point, 1 to 10000. Default 30. */
  tries?: number;
  /** Integer up to 2^53, or a BigInt up to 2^64 - 1. Default: crypto.getRandomValues. */
  seed?: number | bigint | null;
  /** "classic" (Bridson, area-uniform annulus) or "dense" (Roberts). Default "classic". */
  scheme?: 'classic' | 'dense';
  /** Reject classic candidates whose edge to the parent would cross an existing edge. */
  nonCrossing?: boolean;
}

/** What `addSeed` returns. */
export type SeedResult =
  | { placed: true; index: number }
  | { placed: false; reason: 'outOfBounds' }
  | { placed: false; reason: 'tooClose'; conflict: number };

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
