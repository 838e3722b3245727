// The floor under the figures' whole-frame times: what a full-viewport canvas that draws one
// short line a frame costs Chromium's main thread, by how it is drawn: a 2D context on the main
// thread (by backing scale and context attributes) or a worker's OffscreenCanvas. Per frame is
// ProxyMain::BeginMainFrame from a trace (as bench/figures.mjs reads it); busy is every task the
// main thread ran, per second, so work moved out of the frame still counts; lit is how many
// pixels of a screenshot the lines lit, so a way of drawing that never reaches the screen shows.
// Same flags as the browser tests (--disable-gpu: software raster and compositing). Reported,
// never asserted. `node bench/floor.mjs` (RUNS=2 by default).
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { serve } from '../tools/serve.mjs';
import { FLAGS } from '../tests/browser/helpers.mjs';

const here = dirname(fileURLToPath(import.meta.url));
const q = (a, p) => { const s = [...a].sort((x, y) => x - y); return s.length ? s[Math.min(s.length - 1, Math.floor(p * s.length))] : NaN; };
const f = (v) => (Number.isFinite(v) ? v.toFixed(2) : '-');
const runs = Number(process.env.RUNS ?? 2);
const attrs = (o) => `&opts=${encodeURIComponent(JSON.stringify(o))}`;
const devices = [
  ['1440×900', { viewport: { width: 1440, height: 900 }, deviceScaleFactor: 1 }, [1, 2]],
  ['390×844', { viewport: { width: 390, height: 844 }, deviceScaleFactor: 3, isMobile: true, hasTouch: true }, [2, 3]],
];

/** One page for 2 s under a trace: main-thread frame times, busy ms a second, lit pixels. */
async function measure(browser, url, opts, query) {
  const context = await browser.newContext(opts);
  const page = await context.newPage();
  await page.goto(`${url}floor.html?${query}`);
  await page.waitForTimeout(1000);
  const cdp = await context.newCDPSession(page), events = [];
  cdp.on('Tracing.dataCollected', (d) => events.push(...d.value));
  const done = new Promise((ok) => cdp.once('Tracing.tracingComplete', ok));
  await cdp.send('Tracing.start', { categories: 'cc,toplevel', transferMode: 'ReportEvents' });
  await page.waitForTimeout(2000);
  await cdp.send('Tracing.end');
  await done;
  const main = events.find((e) => e.name === 'thread_name' && e.args?.name === 'CrRendererMain');
  const mine = events.filter((e) => e.pid === main.pid && e.tid === main.tid && e.dur);
  const stamps = events.filter((e) => e.ts > 0).map((e) => e.ts);
  const span = (Math.max(...stamps) - Math.min(...stamps)) / 1e6;
  const busy = mine.filter((e) => e.name === 'ThreadControllerImpl::RunTask').reduce((a, e) => a + e.dur / 1000, 0) / span;
  const png = (await page.screenshot()).toString('base64');
  const lit = await page.evaluate(async (b64) => {
    const img = new Image();
    img.src = `data:image/png;base64,${b64}`;
    await img.decode();
    const g = new OffscreenCanvas(img.width, img.height).getContext('2d');
    g.drawImage(img, 0, 0);
    const d = g.getImageData(0, 0, img.width, img.height).data;
    let n = 0;
    for (let i = 0; i < d.length; i += 4) if (d[i] + d[i + 1] + d[i + 2] > 150) n++;
    return n;
  }, png);
  await context.close();
  return { frames: mine.filter((e) => e.name === 'ProxyMain::BeginMainFrame').map((e) => e.dur / 1000), busy, lit };
}

const { server, url } = await serve({ port: 0, dirs: [['/', join(here, 'floor')]] });
const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: FLAGS });
console.log(`a full-viewport canvas drawing one short line a frame; ${runs} runs of 2 s each, pooled`);
console.log('| viewport | canvas | main-thread frames | frame median (ms) | frame p95 (ms) | busy (ms/s, median of runs) | lit pixels |\n| --- | --- | ---: | ---: | ---: | ---: | ---: |');
try {
  for (const [device, opts, scales] of devices) {
    const top = scales.at(-1);
    const cases = [
      ...scales.flatMap((s) => [[`main thread, ${s}×`, `mode=main&scale=${s}`], [`main thread, ${s}×, desynchronized`, `mode=main&scale=${s}${attrs({ desynchronized: true })}`]]),
      [`main thread, ${top}×, alpha: false`, `mode=main&scale=${top}${attrs({ alpha: false })}`],
      [`worker (OffscreenCanvas), ${top}×`, `mode=worker&scale=${top}`],
    ];
    for (const [name, query] of cases) {
      const all = [], busy = [], lit = [];
      for (let run = 0; run < runs; run++) {
        const m = await measure(browser, url, opts, query);
        all.push(...m.frames); busy.push(m.busy); lit.push(m.lit);
      }
      console.log(`| ${device} | ${name} | ${all.length} | ${f(q(all, 0.5))} | ${f(q(all, 0.95))} | ${f(q(busy, 0.5))} | ${Math.min(...lit)} |`);
    }
  }
} finally {
  await browser.close();
  server.close();
}
