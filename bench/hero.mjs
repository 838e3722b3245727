// `make bench` (browser part): the hero in headless Chromium at 1920x1080, r = 6.
// 1. Frame cost while growing at the default pace: median and p95 main-thread time per frame,
//    split into sampling and drawing; long tasks (> 50 ms); first vs last tenth of the run.
// 2. Time to saturate stepping as fast as possible, ours (dense, wasm) vs the same drawing code
//    (draw.js drawPoints) fed by fast-2d-poisson-disk-sampling@1.0.3, median of 5 runs each.
import { readFileSync } from 'node:fs';
import { start, open } from '../tests/browser/helpers.mjs';

const q = (a, p) => { const s = [...a].sort((x, y) => x - y); return s[Math.min(s.length - 1, Math.floor(p * s.length))]; };
const f = (v) => v.toFixed(2).padStart(6);
const env = await start();
try {
  const { page, problems, context } = await open(env, 'index.html', { viewport: { width: 1920, height: 1080 } });
  await page.evaluate(() => {
    window.__long = [];
    new PerformanceObserver((l) => l.getEntries().forEach((e) => window.__long.push(e.duration))).observe({ type: 'longtask', buffered: false });
    const el = document.querySelector('poisson-tree');
    el.removeAttribute('loop');
    el.setAttribute('radius', '6');
  });
  await page.waitForFunction(() => document.querySelector('poisson-tree').sampler?.radius === 6);
  await page.evaluate(() => { const el = document.querySelector('poisson-tree'); el.frameStats = []; el.reset(); });
  await page.waitForFunction(() => document.querySelector('poisson-tree').state === 'saturated', null, { timeout: 120000, polling: 500 });
  const { stats, long, n } = await page.evaluate(() => {
    const el = document.querySelector('poisson-tree');
    return { stats: el.frameStats, long: window.__long, n: el.sampler.length };
  });
  const total = stats.map((s) => s.sample + s.draw);
  const tenth = Math.max(1, Math.floor(stats.length / 10));
  const mean = (a) => a.reduce((x, y) => x + y, 0) / a.length;
  console.log(`hero, Chromium headless, 1920x1080, r = 6, default pace: ${n} points in ${stats.length} frames`);
  console.log(`  per frame (ms)    median    p95`);
  console.log(`  sampling          ${f(q(stats.map((s) => s.sample), 0.5))} ${f(q(stats.map((s) => s.sample), 0.95))}`);
  console.log(`  drawing           ${f(q(stats.map((s) => s.draw), 0.5))} ${f(q(stats.map((s) => s.draw), 0.95))}`);
  console.log(`  total             ${f(q(total, 0.5))} ${f(q(total, 0.95))}`);
  console.log(`  first tenth mean ${f(mean(total.slice(0, tenth)))} ms, last tenth mean ${f(mean(total.slice(-tenth)))} ms (flat if the frame cost does not grow with the tree)`);
  console.log(`  long tasks (> 50 ms) during the run: ${long.length} (target 0)`);
  if (problems.length) console.log('  problems:', problems);
  await context.close();

  // The race, in a context that lets the bench inject the CommonJS peer.
  const race = await env.browser.newContext({ viewport: { width: 800, height: 600 }, bypassCSP: true });
  const p2 = await race.newPage();
  await p2.goto(env.url + 'index.html');
  const src = (f) => readFileSync(new URL(`../node_modules/fast-2d-poisson-disk-sampling/src/${f}`, import.meta.url), 'utf8');
  await p2.addScriptTag({ content: `(() => { const mods = {};
    const def = (name, body) => { const module = { exports: {} }; body(module, module.exports, (n) => mods[n.replace('./', '')]); mods[name] = module.exports; };
    def('tiny-ndarray', function (module, exports, require) { ${src('tiny-ndarray.js')} });
    def('fast-poisson-disk-sampling', function (module, exports, require) { ${src('fast-poisson-disk-sampling.js')} });
    window.FastPoissonDiskSampling = mods['fast-poisson-disk-sampling']; })();` });
  const result = await p2.evaluate(async () => {
    const { load } = await import('/js/core/load.js');
    const { drawPoints } = await import('/js/core/draw.js');
    const Sampler = await load();
    const W = 1920, H = 1080, r = 6, chunk = 2000;
    const ctx = new OffscreenCanvas(W, H).getContext('2d');
    const runOurs = () => {
      let sample = 0, draw = 0, drawn = 0;
      const s = new Sampler({ width: W, height: H, radius: r, tries: 30, scheme: 'dense' });
      while (!s.isDone) {
        const t0 = performance.now();
        s.stepPoints(chunk);
        const t1 = performance.now();
        drawPoints(ctx, s.views().positions, drawn, s.length, '#fff', 1);
        drawn = s.length;
        draw += performance.now() - t1;
        sample += t1 - t0;
      }
      s.free();
      return { sample, draw, n: drawn };
    };
    const runPeer = () => {
      let sample = 0, draw = 0;
      const f = new window.FastPoissonDiskSampling({ shape: [W, H], radius: r, tries: 30 });
      const flat = new Float64Array(2 * W * H / (r * r));
      let n = 0, done = false;
      const t = performance.now();
      const first = f.addRandomPoint(); // its fill() starts the same way
      flat[0] = first[0]; flat[1] = first[1]; n = 1;
      sample += performance.now() - t;
      while (!done) {
        const t0 = performance.now();
        const from = n;
        for (let i = 0; i < chunk; i++) {
          const p = f.next();
          if (p === null) { done = true; break; }
          flat[2 * n] = p[0]; flat[2 * n + 1] = p[1]; n++;
        }
        const t1 = performance.now();
        drawPoints(ctx, flat, from, n, '#fff', 1);
        draw += performance.now() - t1;
        sample += t1 - t0;
      }
      return { sample, draw, n };
    };
    const ours = [], peer = [];
    for (let i = 0; i < 5; i++) { ours.push(runOurs()); peer.push(runPeer()); }
    return { ours, peer };
  });
  const med = (runs, k) => q(runs.map((x) => x[k]), 0.5);
  console.log(`\nsaturate 1920x1080 at r = 6 as fast as possible, Chromium, median of 5 interleaved runs (draw.js drawPoints for both)`);
  for (const [name, runs] of [['poisson-tree dense (wasm)', result.ours], ['fast-2d-poisson-disk-sampling 1.0.3', result.peer]]) {
    console.log(`  ${name.padEnd(36)} ${String(runs[0].n).padStart(7)} pts  sampling ${f(med(runs, 'sample'))} ms  drawing ${f(med(runs, 'draw'))} ms  total ${f(med(runs, 'sample') + med(runs, 'draw'))} ms`);
  }
  const so = med(result.ours, 'sample'), sp = med(result.peer, 'sample');
  const to = so + med(result.ours, 'draw'), tp = sp + med(result.peer, 'draw');
  console.log(`  sampling: ours ${(sp / so).toFixed(2)}x faster (target 2x); overall ${(tp / to).toFixed(2)}x`);
  await race.close();
} finally {
  await env.close();
}
