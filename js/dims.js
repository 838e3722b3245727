// The `depth` option (a box in 3-D), for "poisson-tree/variable" only: the entry hands `create`
// to js/load.js (which js/sampler.js asks), so "poisson-tree" and "poisson-tree/slim" carry
// neither these checks nor the 3-D sampler's wasm (docs/performance.md, Size).
import { fail } from './check.js';
import { oom, said } from './sampler.js';
import { Extent, TooManyCells, Wrap } from '../pkg/messages.js';

/** The options a sampler in 3-D takes; the others are the plane's. */
const PLANE = "is the plane's: a sampler with depth takes width, height, depth, radius, tries, seed, scheme and wrap";

/** A sampler for the checked options `o` with a depth: its address (`pt_create3`). */
export function create(wasm, o, seed) {
  const { width, height, depth, radius, tries, dense, wrap } = o;
  for (const name of ['radii', 'nonCrossing', 'maximal', 'polygon', 'mask', 'count']) if (o[name]) fail(name, PLANE);
  const code = wasm.pt_check3(width, height, depth, radius, tries, wrap);
  const box = `${width} x ${height} x ${depth}, radius ${radius}`;
  if (code === Extent) fail('depth', 'must be a finite number > 0', depth);
  if (code === TooManyCells) fail('radius', `too small for this box: its grid of cells of radius/sqrt(3), two more round each side, would exceed the cap of 8388608 cells; use a larger radius or a smaller box (got ${box})`);
  if (code === Wrap) fail('wrap', `needs width, height and depth of at least 4 x radius (got ${box})`);
  if (code) throw new Error(said(code, width, height, radius));
  return wasm.pt_create3(width, height, depth, tries, seed, dense ? 1 : 0, wrap, radius) || oom('a sampler of this width, height, depth and radius');
}
