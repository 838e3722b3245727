// `make bench` (browser part): main-thread time per frame, and long tasks, for the hero and for
// each explainer figure in view, at a desktop's 1440×900 and a phone's 390×844 (DPR 3), in
// headless Chromium. Per frame is the element's frame callback (the Surface's frameTimes; the
// hero's sampling + drawing), median and p95 over about 3 s of use; long tasks (> 50 ms) come
// from a PerformanceObserver over the same time, Re-roll / Reset / Clear clicks included (their
// own cost is timed around the click). "Whole frame" is Chromium's main-thread frame from a trace
// (ProxyMain::BeginMainFrame: the callbacks, style, paint, and the commit in which the canvases'
// recorded drawing is rastered, which the callback's own time does not see). Timings are
// reported, never asserted.
import { loadavg } from 'node:os';
import { start, open } from '../tests/browser/helpers.mjs';

const q = (a, p) => { const s = [...a].sort((x, y) => x - y); return s.length ? s[Math.min(s.length - 1, Math.floor(p * s.length))] : NaN; };
const f = (v) => (Number.isFinite(v) ? v.toFixed(2) : '-').padStart(6);
const WATCH_MS = 3000;
// Traced after the watch, not during it: starting and stopping a trace is itself a long task.
const TRACE_MS = 1500;

/** What a reader does with each figure while it is measured. */
const USE = {
  'pt-bridson-steps': async (page, el) => { await el.evaluate((e) => { e.shadowRoot.querySelectorAll('input')[1].value = '60'; e.shadowRoot.querySelectorAll('input')[1].dispatchEvent(new Event('input')); }); await el.locator('button', { hasText: 'Play' }).click(); },
  'pt-five-seeds': async (page, el) => { const b = await el.boundingBox(); for (const fx of [0.2, 0.5, 0.8]) await page.mouse.click(b.x + fx * b.width, b.y + 60); },
};
/**
 * What a reader does again while the whole frame is traced, after the Re-roll / Reset / Clear
 * click: the figures that go still after it (the five seeds cleared, the spectrum's sums done)
 * would otherwise be traced still, with no frame to measure.
 */
const AGAIN = {
  'pt-five-seeds': USE['pt-five-seeds'],
  'pt-spectrum': (page, el) => el.locator('button', { hasText: 'Re-roll' }).click(),
};
const CLICK = { 'pt-stipple': 'Restart', 'pt-tiling': 'Re-roll', 'pt-random-vs-poisson': 'Re-roll', 'pt-spectrum': 'Re-roll', 'pt-bridson-steps': 'Reset', 'pt-five-seeds': 'Clear', 'pt-dart-throwing': 'Restart' };

/** Run `during` under a Chromium trace; the main thread's whole-frame durations in ms. */
async function frames(context, page, during) {
  const cdp = await context.newCDPSession(page), events = [];
  cdp.on('Tracing.dataCollected', (d) => events.push(...d.value));
  const done = new Promise((ok) => cdp.once('Tracing.tracingComplete', ok));
  await cdp.send('Tracing.start', { categories: 'cc,toplevel', transferMode: 'ReportEvents' });
  await during();
  await cdp.send('Tracing.end');
  await done;
  await cdp.detach();
  const main = events.find((e) => e.name === 'thread_name' && e.args?.name === 'CrRendererMain');
  return events.filter((e) => e.pid === main.pid && e.tid === main.tid && e.name === 'ProxyMain::BeginMainFrame' && e.dur).map((e) => e.dur / 1000);
}

// `ONLY=pt-voronoi,hero node bench/figures.mjs`: those rows alone (for work on one figure).
const ONLY = process.env.ONLY?.split(',');
const wanted = (name) => !ONLY || ONLY.includes(name);
const env = await start();
const rows = [];
try {
  for (const [device, opts] of [['1440×900', { viewport: { width: 1440, height: 900 } }], ['390×844', { phone: true }]]) {
    // The hero.
    if (wanted('hero')) {
      const { page, context } = await open(env, 'index.html', opts);
      await page.waitForFunction(() => document.querySelector('poisson-tree').sampler);
      await page.evaluate(() => { window.__long = []; new PerformanceObserver((l) => l.getEntries().forEach((e) => window.__long.push(e.duration))).observe({ type: 'longtask' }); document.querySelector('poisson-tree').frameStats = []; });
      await page.mouse.click(300, 300);
      await page.waitForTimeout(WATCH_MS);
      const { t, long } = await page.evaluate(() => ({ t: document.querySelector('poisson-tree').frameStats.map((s) => s.sample + s.draw), long: window.__long }));
      const whole = await frames(context, page, () => page.waitForTimeout(TRACE_MS));
      rows.push({ device, name: 'hero (poisson-tree)', frames: t.length, median: q(t, 0.5), p95: q(t, 0.95), wMedian: q(whole, 0.5), wP95: q(whole, 0.95), long: long.length, click: NaN });
      await context.close();
    }
    const { page, context, problems } = await open(env, 'explain.html', opts);
    for (const name of ['pt-random-vs-poisson', 'pt-dart-throwing', 'pt-grid-cell', 'pt-bridson-steps', 'pt-five-seeds', 'pt-voronoi', 'pt-spectrum', 'pt-stipple', 'pt-tiling'].filter(wanted)) {
      const el = page.locator(name);
      await el.scrollIntoViewIfNeeded();
      await page.waitForFunction((n) => document.querySelector(n)?.size.w > 0, name);
      await page.evaluate((n) => { window.__long = []; window.__obs?.disconnect(); window.__obs = new PerformanceObserver((l) => l.getEntries().forEach((e) => window.__long.push(e.duration))); window.__obs.observe({ type: 'longtask' }); document.querySelector(n).surface.frameTimes = []; }, name);
      await USE[name]?.(page, el);
      await page.waitForTimeout(WATCH_MS);
      // The button that lays the figure out anew: its cost, timed around the click.
      const click = CLICK[name] ? await page.evaluate(([n, text]) => {
        const b = [...document.querySelector(n).shadowRoot.querySelectorAll('button')].find((x) => x.textContent === text), t0 = performance.now();
        b.click();
        return performance.now() - t0;
      }, [name, CLICK[name]]) : NaN;
      await page.waitForTimeout(500);
      const { t, long } = await page.evaluate((n) => ({ t: document.querySelector(n).surface.frameTimes, long: window.__long }), name);
      const whole = await frames(context, page, async () => { await AGAIN[name]?.(page, el); await page.waitForTimeout(TRACE_MS); });
      rows.push({ device, name, frames: t.length, median: q(t, 0.5), p95: q(t, 0.95), wMedian: q(whole, 0.5), wP95: q(whole, 0.95), long: long.length, click });
      if (long.length) console.log(`${device} ${name}: long tasks of ${long.map((d) => d.toFixed(0)).join(", ")} ms`);
    }
    if (problems.length) console.log('problems:', problems);
    await context.close();
  }
} finally {
  await env.close();
}
// The machine's load beside the table: on a shared 2-core VM the tail of the whole frame moves
// with it (a p95 of 2.5 ms quiet was 3.6 to 5 ms with another tenant busy, same code).
console.log(`main-thread ms per frame (the frame callback, and the whole frame from a trace), long tasks (> 50 ms) while in use, Chromium headless; load average ${loadavg().map((v) => v.toFixed(2)).join(' ')}`);
console.log('| viewport | element | frames | callback median | callback p95 | whole frame median | whole frame p95 | long tasks | Re-roll/Reset click (ms) |');
console.log('| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |');
for (const r of rows) console.log(`| ${r.device} | ${r.name} | ${r.frames} | ${f(r.median)} | ${f(r.p95)} | ${f(r.wMedian)} | ${f(r.wP95)} | ${r.long} | ${f(r.click)} |`);
