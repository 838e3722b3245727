// The explainer's arithmetic, apart from any canvas so that node can test it
// (tests/node/maths.test.mjs): the random points the figures draw beside the sampler's, the
// periodogram of the spectrum figure, and the cell-area statistics of the Voronoi figure.

/** A small deterministic generator for the JS-side random points (white noise, darts). */
export function mulberry32(seed) {
  return () => {
    seed = (seed + 0x6d2b79f5) | 0;
    let t = Math.imul(seed ^ (seed >>> 15), 1 | seed);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** P(f) = |Σ exp(-2πi f·x)|² / N over integer f with |f| < F, radially averaged by |f|. */
export function spectrum(sets, F = 40) {
  const sum = new Float64Array(F), count = new Float64Array(F);
  for (const xy of sets) {
    const n = xy.length / 2;
    const re = new Float64Array((2 * F + 1) * (F + 1)), im = new Float64Array(re.length);
    const cx = new Float64Array(2 * F + 1), sx = new Float64Array(2 * F + 1), cy = new Float64Array(F + 1), sy = new Float64Array(F + 1);
    for (let i = 0; i < n; i++) {
      const ax = -2 * Math.PI * xy[2 * i], ay = -2 * Math.PI * xy[2 * i + 1];
      for (let f = -F; f <= F; f++) { cx[f + F] = Math.cos(ax * f); sx[f + F] = Math.sin(ax * f); }
      for (let f = 0; f <= F; f++) { cy[f] = Math.cos(ay * f); sy[f] = Math.sin(ay * f); }
      for (let fy = 0; fy <= F; fy++) for (let fx = -F; fx <= F; fx++) {
        const k = fy * (2 * F + 1) + fx + F;
        re[k] += cx[fx + F] * cy[fy] - sx[fx + F] * sy[fy];
        im[k] += cx[fx + F] * sy[fy] + sx[fx + F] * cy[fy];
      }
    }
    for (let fy = 0; fy <= F; fy++) for (let fx = -F; fx <= F; fx++) {
      if (fy === 0 && fx <= 0) continue; // half plane: P(f) = P(-f); skip f = 0
      const b = Math.round(Math.hypot(fx, fy));
      if (b >= F) continue;
      const k = fy * (2 * F + 1) + fx + F;
      sum[b] += (re[k] ** 2 + im[k] ** 2) / n;
      count[b]++;
    }
  }
  return Array.from(sum, (s, b) => (count[b] ? s / count[b] : NaN));
}

/** Counts of `values` in `bins` equal bins over [0, max); larger values go in the last bin. */
export function histogram(values, bins, max) {
  const out = new Array(bins).fill(0);
  for (const v of values) out[Math.min(bins - 1, Math.floor((v / max) * bins))]++;
  return out;
}

/** The coefficient of variation of `values`: their standard deviation over their mean. */
export function spread(values) {
  let sum = 0;
  for (const v of values) sum += v;
  const mean = sum / values.length;
  let sq = 0;
  for (const v of values) sq += (v - mean) ** 2;
  return Math.sqrt(sq / values.length) / mean;
}
