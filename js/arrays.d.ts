import type { SamplerBase } from './sampler.js';

/** Calls `fn` for each parent->child edge of points [from, length). */
export function forEachEdge(
  sampler: SamplerBase,
  fn: (x0: number, y0: number, x1: number, y1: number, group: number, child: number) => void,
  from?: number,
): void;
