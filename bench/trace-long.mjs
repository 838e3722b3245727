// What the main thread does in the longest tasks while a reader scrolls the explainer on a phone
// (390×844, DPR 3) with every figure running: a Chromium trace of the scroll, then per run the
// longest tasks, the longest compositor commit (LayerTreeHost::DoUpdateLayers, where recorded
// canvas drawing is rastered and handed over), how many canvases each commit handed over, and
// the largest events inside any task over OVER ms (default 50).
// `node bench/trace-long.mjs [runs]`; ONLY=pt-voronoi scrolls to that figure alone.
import { start, open } from '../tests/browser/helpers.mjs';
const env = await start();
const NAMES = process.env.ONLY ? process.env.ONLY.split(',') : ['pt-random-vs-poisson', 'pt-dart-throwing', 'pt-grid-cell', 'pt-bridson-steps', 'pt-five-seeds', 'pt-voronoi', 'pt-spectrum', 'pt-stipple', 'pt-tiling'];
const runs = Number(process.argv[2] || 4), over = Number(process.env.OVER || 50);
const within = (e, t) => e.ts >= t.ts && e.ts + e.dur <= t.ts + t.dur;
for (let run = 0; run < runs; run++) {
  const { page, context } = await open(env, 'explain.html', { phone: true });
  await page.waitForTimeout(1500);
  const cdp = await context.newCDPSession(page);
  const events = [];
  cdp.on('Tracing.dataCollected', (d) => events.push(...d.value));
  const done = new Promise((ok) => cdp.once('Tracing.tracingComplete', ok));
  await cdp.send('Tracing.start', { categories: 'devtools.timeline,disabled-by-default-devtools.timeline,v8,blink,cc,toplevel', transferMode: 'ReportEvents' });
  for (const n of NAMES) { await page.locator(n).scrollIntoViewIfNeeded(); await page.waitForTimeout(800); }
  await cdp.send('Tracing.end');
  await done;
  const main = events.find((e) => e.name === 'thread_name' && e.args?.name === 'CrRendererMain');
  const on = events.filter((e) => e.pid === main.pid && e.tid === main.tid && e.ph === 'X' && e.dur);
  const tasks = on.filter((e) => e.name === 'RunTask').sort((a, b) => b.dur - a.dur);
  const commits = on.filter((e) => e.name === 'LayerTreeHost::DoUpdateLayers');
  const handed = commits.map((c) => on.filter((e) => e.name === 'Canvas2DResourceProvider::ProduceCanvasResource' && within(e, c)).length);
  const ms = (e) => (e.dur / 1000).toFixed(1);
  console.log(`run ${run}: longest tasks ${tasks.slice(0, 3).map(ms).join(', ')} ms; longest commit ${ms(commits.sort((a, b) => b.dur - a.dur)[0])} ms; canvases handed over per commit: at most ${Math.max(...handed)}, median ${handed.sort((a, b) => a - b)[handed.length >> 1]}`);
  for (const t of tasks.filter((e) => e.dur > over * 1000)) {
    console.log(`  task ${ms(t)} ms:`);
    for (const k of on.filter((e) => e !== t && within(e, t) && e.dur > 2000).sort((a, b) => b.dur - a.dur).slice(0, 10)) console.log(`    ${ms(k).padStart(6)} ms  ${k.name}`);
  }
  await context.close();
}
await env.close();
