// The pages' weight and first frames as a phone reader meets them: 390×844 at DPR 3 with touch,
// Fast 3G (562.5 ms RTT, 1.6 Mbps down) and a CPU slowed 4× (CDP), through tools/serve.mjs
// (gzip, as a host serves them). A bench, not a test: it prints, and fails nothing.
//
//   node bench/pages.mjs [runs] [load|hero|scroll] [cpu]   (default 3 runs, every part, 4× CPU;
//                                                          medians; needs `make pkg` and Chromium)
//
// For each page: script requests and gzipped bytes before any scroll, DOMContentLoaded, and for
// the home page the first drawn point; then main-thread tasks over 50 ms while the hero grows
// (10 s) and while the explainer is scrolled through (4× CPU, no network throttling). The peer
// in the same run is the same page loading the source modules (`data-source`), as it did before
// the pages loaded bundles.
import { chromium } from 'playwright-core';
import { serve, CSP } from '../tools/serve.mjs';
import { FLAGS, sourced } from '../tests/browser/helpers.mjs';

const RUNS = Number(process.argv[2] ?? 3), ONLY = process.argv[3], CPU = Number(process.argv[4] ?? 4);
const part = (name) => !ONLY || ONLY === name;
const PHONE = { viewport: { width: 390, height: 844 }, deviceScaleFactor: 3, isMobile: true, hasTouch: true };
const FAST_3G = { offline: false, latency: 562.5, downloadThroughput: (1.6 * 1024 * 1024 / 8) * 0.9, uploadThroughput: (750 * 1024 / 8) * 0.9 };
const median = (xs) => { const s = [...xs].sort((a, b) => a - b); return s[Math.floor(s.length / 2)]; };

const { server, url } = await serve({ port: 0 });
const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: FLAGS });

/** A phone page with CDP throttling and long-task and first-point probes installed. */
async function phone(path, { source = false, network = true } = {}) {
  const context = await browser.newContext(PHONE);
  const page = await context.newPage();
  const cdp = await context.newCDPSession(page);
  await cdp.send('Network.enable');
  if (network) await cdp.send('Network.emulateNetworkConditions', FAST_3G);
  await cdp.send('Network.setCacheDisabled', { cacheDisabled: true });
  await cdp.send('Emulation.setCPUThrottlingRate', { rate: CPU });
  const requests = new Map();
  cdp.on('Network.requestWillBeSent', (e) => requests.set(e.requestId, { type: e.type, url: e.request.url, bytes: 0 }));
  cdp.on('Network.loadingFinished', (e) => { const r = requests.get(e.requestId); if (r) r.bytes = e.encodedDataLength; });
  await page.addInitScript(() => {
    window.longTasks = [];
    new PerformanceObserver((l) => { for (const e of l.getEntries()) window.longTasks.push(e.duration); }).observe({ type: 'longtask', buffered: true });
    const probe = () => {
      const el = document.querySelector('poisson-tree');
      if (el?.sampler?.length > 0) window.firstPoint = performance.now();
      else requestAnimationFrame(probe);
    };
    requestAnimationFrame(probe);
  });
  // The peer: the page as it was, source modules (the explainer: its two entries, all figures).
  if (source && path === 'explain.html') {
    await page.route(`**/${path}`, async (route) => route.fulfill({ response: await route.fetch(), headers: { 'content-type': 'text/html', 'content-security-policy': CSP },
      body: (await (await route.fetch()).text()).replace('<script type="module" src="pages/explain.js"></script>', '<script type="module" src="js/stipple.js"></script><script type="module" src="js/explain.js"></script>') }));
  } else if (source) await sourced(page, path);
  return { context, page, cdp, requests };
}

/** Scripts (and the whole page's bytes) fetched so far. */
const weight = (requests) => {
  const all = [...requests.values()], scripts = all.filter((r) => r.type === 'Script' || /\.m?js(\?|$)/.test(r.url));
  return { scripts: scripts.length, scriptKB: scripts.reduce((s, r) => s + r.bytes, 0) / 1024, totalKB: all.reduce((s, r) => s + r.bytes, 0) / 1024 };
};

async function load(path, source) {
  const { context, page, requests } = await phone(path, { source });
  await page.goto(url + path, { waitUntil: 'domcontentloaded', timeout: 120000 });
  if (path === 'index.html') await page.waitForFunction(() => window.firstPoint, null, { timeout: 120000, polling: 100 });
  else await page.waitForLoadState('load', { timeout: 120000 });
  await page.waitForTimeout(1500); // what else comes before any scroll
  const t = await page.evaluate(() => ({ dcl: performance.getEntriesByType('navigation')[0].domContentLoadedEventEnd, first: window.firstPoint ?? null, longest: Math.max(0, ...window.longTasks) }));
  const w = weight(requests);
  await context.close();
  return { ...w, ...t };
}

/** Long tasks while the hero grows for 10 s (4× CPU, page already loaded). */
async function heroGrowing(source) {
  const { context, page } = await phone('index.html', { source, network: false });
  await page.goto(url + 'index.html');
  await page.waitForFunction(() => window.firstPoint);
  await page.evaluate(() => (window.longTasks = []));
  await page.waitForTimeout(10000);
  const t = await page.evaluate(() => ({ over50: window.longTasks.length, max: Math.max(0, ...window.longTasks), points: document.querySelector('poisson-tree').sampler.length }));
  await context.close();
  return t;
}

/** Long tasks while the explainer is scrolled through, a screen every 600 ms (4× CPU). */
async function explainScrolled() {
  const { context, page } = await phone('explain.html', { network: false });
  await page.goto(url + 'explain.html', { waitUntil: 'load' });
  await page.waitForTimeout(1000);
  await page.evaluate(() => (window.longTasks = []));
  const height = await page.evaluate(() => document.documentElement.scrollHeight);
  for (let y = 0; y < height; y += 700) {
    await page.mouse.wheel(0, 700);
    await page.waitForTimeout(600);
  }
  const t = await page.evaluate(() => ({ over50: window.longTasks.length, over100: window.longTasks.filter((d) => d > 100).length, max: Math.max(0, ...window.longTasks) }));
  await context.close();
  return t;
}

const row = (label, runs, keys) => console.log(`${label.padEnd(34)} ${keys.map(([k, unit, digits = 0]) => `${k} ${median(runs.map((r) => r[k])).toFixed(digits)}${unit}`).join('  ')}`);

console.log(`phone 390×844 DPR 3, Fast 3G + ${CPU}× CPU, medians of ${RUNS}`);
for (const path of part('load') ? ['index.html', 'explain.html'] : []) {
  for (const source of [false, true]) {
    const runs = [];
    for (let i = 0; i < RUNS; i++) runs.push(await load(path, source));
    row(`${path} (${source ? 'source modules' : 'bundles'})`, runs, [['scripts', ''], ['scriptKB', ' KB gz', 1], ['totalKB', ' KB all', 1], ['dcl', ' ms DCL'],
      ...(path === 'index.html' ? [['first', ' ms first point']] : []), ['longest', ' ms longest task']]);
  }
}
console.log(`${CPU}× CPU, no network throttling`);
for (const source of part('hero') ? [false, true] : []) {
  const runs = [];
  for (let i = 0; i < RUNS; i++) runs.push(await heroGrowing(source));
  row(`hero growing 10 s (${source ? 'source' : 'bundles'})`, runs, [['over50', ' tasks > 50 ms'], ['max', ' ms max'], ['points', ' points']]);
}
if (part('scroll')) {
  const runs = [];
  for (let i = 0; i < RUNS; i++) runs.push(await explainScrolled());
  row('explainer scrolled through', runs, [['over50', ' tasks > 50 ms'], ['over100', ' > 100 ms'], ['max', ' ms max']]);
}
await browser.close();
server.close();
