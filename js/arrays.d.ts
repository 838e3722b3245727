import type { SamplerBase } from './sampler.js';

/**
 * Calls `fn` for each parent->child edge of points [from, length), over copies taken first (what
 * `fn` does to the sampler changes none of the edges it is given). In 3-D (`depth`): the edge's
 * x and y; its z is `positions[3 * child + 2]` (its parent's, `3 * parents[child] + 2`).
 */
export function forEachEdge(
  sampler: SamplerBase,
  fn: (x0: number, y0: number, x1: number, y1: number, group: number, child: number) => void,
  from?: number,
): void;
