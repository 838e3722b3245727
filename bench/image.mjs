// `node bench/image.mjs`: an 8000 × 8000 image to a sampler (`radii: { image, min, max, gamma }`,
// poisson-tree/variable), main-thread seconds from `new Sampler` to its return, gamma 1 and
// gamma 1.4 (the gamma table, js/radii.js), against the per-pixel Math.pow loop it replaced as
// the peer, timed in the same process on the same pixels. Medians of RUNS (3) interleaved runs.
// The image: a gradient with noise, every pixel opaque and different from its neighbours.
import { initSync, Sampler } from '../js/variable.js';

initSync();
const W = Number(process.env.SIDE ?? 8000), H = W, RUNS = Number(process.env.RUNS ?? 3);
const data = new Uint8ClampedArray(4 * W * H);
let seed = 1;
for (let j = 0, q = 0; j < H; j++) for (let i = 0; i < W; i++, q += 4) {
  seed = (Math.imul(seed, 1664525) + 1013904223) >>> 0;
  const v = (255 * (i + j)) / (W + H) + (seed >>> 28) - 8;
  data[q] = v; data[q + 1] = v + (seed & 15); data[q + 2] = v - ((seed >>> 8) & 15); data[q + 3] = 255;
}
const image = { width: W, height: H, data };
const median = (a) => [...a].sort((x, y) => x - y)[a.length >> 1];
const time = (f) => { const t = performance.now(); f(); return (performance.now() - t) / 1000; };
const sampler = (gamma) => time(() => new Sampler({ width: 2000, height: 2000, radii: { image, min: 3, max: 12, gamma } }).free());
// The loop js/radii.js ran before the table (issue 34, F7): Math.pow on every pixel.
const peer = (gamma) => time(() => {
  const out = new Float32Array(W * H);
  for (let i = 0, j = 0; i < out.length; i++, j += 4) {
    const a = data[j + 3] / 255, lum = (0.2126 * data[j] + 0.7152 * data[j + 1] + 0.0722 * data[j + 2]) / 255;
    out[i] = 3 + 9 * Math.pow(lum * a + 1 - a, gamma);
  }
});
const t = { one: [], table: [], pow: [] };
for (let r = 0; r < RUNS; r++) {
  t.one.push(sampler(1));
  t.table.push(sampler(1.4));
  t.pow.push(peer(1.4));
}
const s = (k) => median(t[k]).toFixed(2);
console.log(`node ${process.version}; a ${W}² image to a sampler, main-thread s, medians of ${RUNS}`);
console.log('| gamma 1 | gamma 1.4 (table) | the Math.pow loop alone (peer) | peer ÷ gamma 1.4 |');
console.log('| --- | --- | --- | --- |');
console.log(`| ${s('one')} | ${s('table')} | ${s('pow')} | ${(median(t.pow) / median(t.table)).toFixed(1)}× |`);
