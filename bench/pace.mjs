// `node bench/pace.mjs` (part of `make bench`): how long the hero's default pace takes to fill
// the demo page, at a desktop's 1440×900 and a phone's 390×844 (DPR 3), against the README's
// "about 14 s". Median of 3 runs each; seconds from reset() to the `saturated` event.
import { start, open } from '../tests/browser/helpers.mjs';

const env = await start();
try {
  for (const [name, opts] of [['1440×900', { viewport: { width: 1440, height: 900 } }], ['390×844, DPR 3', { phone: true }]]) {
    const runs = [];
    for (let i = 0; i < 3; i++) {
      const { page, context } = await open(env, 'index.html', opts);
      await page.waitForFunction(() => document.querySelector('poisson-tree')?.sampler);
      const s = await page.evaluate(() => new Promise((ok) => {
        const el = document.querySelector('poisson-tree');
        el.removeAttribute('loop');
        const t0 = performance.now();
        el.addEventListener('saturated', () => ok({ s: (performance.now() - t0) / 1000, n: el.sampler.length }), { once: true });
        el.reset();
      }));
      runs.push(s);
      await context.close();
    }
    const sorted = runs.map((r) => r.s).sort((a, b) => a - b);
    console.log(`hero default pace, ${name}: ${sorted[1].toFixed(1)} s to saturate (median of ${runs.map((r) => r.s.toFixed(1)).join(', ')}; ${runs[0].n} points); the README says about 14 s`);
  }
} finally {
  await env.close();
}
