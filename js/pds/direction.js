// A uniformly random direction in d dimensions, from the sampler's generator `draw` (u in
// [0, 1)), into `out[0…d)`: ±1 on a line, an angle in the plane, in space Marsaglia's map of a
// point of the unit disc, and past that d normal deviates (Box–Muller, two from each pair of
// draws) scaled to length 1, which is uniform on the sphere since the normal distribution in d
// dimensions is round.
const TAU = 2 * Math.PI;
/** Rejected rounds of draws before a direction is taken as fixed (uniform draws need about 1.3). */
const TRIES = 64;

export function direction(d, draw, out) {
  if (d === 1) {
    out[0] = draw() < 0.5 ? -1 : 1;
    return;
  }
  if (d === 2) {
    const a = TAU * draw();
    out[0] = Math.cos(a);
    out[1] = Math.sin(a);
    return;
  }
  if (d === 3) return sphere(draw, out, 0);
  // A generator whose draws keep failing (a constant one, as a mocked Math.random returning 0)
  // gets the first axis after TRIES rounds, where the loops ran for ever (here and in `sphere`).
  let norm = 0;
  for (let t = 0; norm === 0; t++) {
    if (t === TRIES) {
      out.fill(0, 0, d);
      out[0] = norm = 1;
      break;
    }
    for (let i = 0; i < d; i += 2) {
      // 1 − u is in (0, 1], so the logarithm is finite.
      const m = Math.sqrt(-2 * Math.log(1 - draw())), a = TAU * draw();
      out[i] = m * Math.cos(a);
      if (i + 1 < d) out[i + 1] = m * Math.sin(a);
    }
    norm = 0;
    for (let i = 0; i < d; i++) norm += out[i] * out[i];
  }
  const scale = 1 / Math.sqrt(norm);
  for (let i = 0; i < d; i++) out[i] *= scale;
}

/**
 * A uniformly random direction in space into `out[at…at+3)`: Marsaglia (1972), a point uniform
 * in the unit disc mapped to one uniform on the sphere, with no sine or cosine (which were most
 * of what a direction cost).
 */
export function sphere(draw, out, at) {
  let u, v, q;
  let t = 0;
  do {
    u = 2 * draw() - 1;
    v = 2 * draw() - 1;
    q = u * u + v * v;
  } while ((q >= 1 || q === 0) && ++t < TRIES);
  if (t === TRIES) u = v = q = 0; // the pole (0, 0, 1)
  const s = 2 * Math.sqrt(1 - q);
  out[at] = s * u;
  out[at + 1] = s * v;
  out[at + 2] = 1 - 2 * q;
}
