// Long tasks while a reader scrolls the explainer on a phone (390×844, DPR 3) with every figure
// running, and every frame or resize of a figure that took over 10 ms: which work a long task
// belongs to. `node bench/long.mjs [tag]` stops that one figure first (e.g. pt-voronoi).
import { start, open } from '../tests/browser/helpers.mjs';
const env = await start();
const NAMES = ['pt-random-vs-poisson', 'pt-dart-throwing', 'pt-grid-cell', 'pt-bridson-steps', 'pt-five-seeds', 'pt-voronoi', 'pt-spectrum', 'pt-stipple', 'pt-tiling'];
for (let run = 0; run < 2; run++) {
  const { page, context } = await open(env, 'explain.html', { phone: true });
  await page.waitForTimeout(1500);
  await page.evaluate((only) => { window.__only = only; }, process.argv[2] || null);
  await page.evaluate(() => {
    window.__long = [];
    new PerformanceObserver((l) => l.getEntries().forEach((e) => window.__long.push([Math.round(e.startTime), Math.round(e.duration)]))).observe({ type: 'longtask' });
    window.__slow = [];
    if (window.__only) { const v = document.querySelector(window.__only); v.animating = false; v.surface.schedule = () => {}; }
    for (const e of document.querySelectorAll('*')) if (e.shadowRoot && e.surface) {
      // Time every callback of the element: frames, resizes (layout + draw), observers.
      const s = e.surface, m = s.measure.bind(s);
      s.measure = (f) => { const t = performance.now(); const r = m(f); const d = performance.now() - t; if (d > 10) window.__slow.push([e.localName, 'measure', Math.round(t), Math.round(d)]); return r; };
      s.frameTimes = [];
      const push = s.frameTimes.push.bind(s.frameTimes);
      s.frameTimes.push = (d) => { if (d > 10) window.__slow.push([e.localName, 'frame', Math.round(performance.now()), Math.round(d)]); return push(d); };
    }
  });
  const at = [];
  for (const n of NAMES) { at.push([n, Math.round(await page.evaluate(() => performance.now()))]); await page.locator(n).scrollIntoViewIfNeeded(); await page.waitForTimeout(800); }
  console.log(JSON.stringify(at));
  console.log('run', run, await page.evaluate(() => JSON.stringify({ long: window.__long, slow: window.__slow })));
  await context.close();
}
await env.close();
