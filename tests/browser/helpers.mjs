// Shared by the browser tests: serve the widgets on 127.0.0.1, drive Debian's Chromium with
// playwright-core, and record console errors and any request that leaves the origin.
import { chromium } from 'playwright-core';
import { serve, CSP } from '../../tools/serve.mjs';

export const FLAGS = [
  '--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update',
  '--disable-sync', '--no-first-run', '--disable-quic', '--headless=new',
];

/** Serve `path` with its bundles swapped for the source modules they name (`data-source`). */
export function sourced(page, path) {
  return page.route(`**/${path}`, async (route) => {
    const html = (await (await route.fetch()).text()).replace(/src="[^"]*" data-source="([^"]*)"/g, 'src="$1"');
    route.fulfill({ contentType: 'text/html', headers: { 'content-security-policy': CSP }, body: html });
  });
}

/** The explainer defines each figure as it nears the viewport: bring each near, until defined. */
export async function defineAll(page) {
  const names = await page.locator('main *').evaluateAll((els) => [...new Set(els.map((e) => e.localName).filter((n) => n.startsWith('pt-')))]);
  for (const name of names) {
    await page.locator(name).first().scrollIntoViewIfNeeded();
    await page.evaluate((n) => customElements.whenDefined(n), name);
  }
}

/** The explainer's figures (poisson-tree/explain's elements, and pt-stipple). */
export const FIGURES = ['pt-random-vs-poisson', 'pt-dart-throwing', 'pt-grid-cell', 'pt-bridson-steps', 'pt-five-seeds', 'pt-voronoi', 'pt-spectrum', 'pt-stipple', 'pt-shape-fill', 'pt-tiling'];

/** Page-side source: whether a status line `s` hides any of its text (either axis). */
export const CUT = '(s) => s.scrollHeight > s.clientHeight + 1 || s.scrollWidth > s.clientWidth + 1';

/** Run `src`, a function body of `el` (the page's first `name` element) and `a`, in the page. */
export const on = (page, name, src, arg) => page.evaluate(([n, s, a]) => new Function('el', 'a', s)(document.querySelector(n), a), [name, src, arg]);

/**
 * An explainer figure laid out, drawn (its first layout and draw come in tasks after it
 * connects: `shown`), and rendered: a figure far off screen is skipped (content-visibility:
 * auto) and its canvas takes no clicks until the page paints it.
 */
export const ready = (page, name) => page.waitForFunction((n) => {
  const e = document.querySelector(n);
  return e?.shown && e.shadowRoot.querySelector('canvas').checkVisibility({ contentVisibilityAuto: true });
}, name);

/**
 * The browser and server of a test file: under tests/browser/run.mjs (make test-browser), the
 * suite's one Chromium (PT_BROWSER, a Playwright browser server's endpoint) and one server
 * (PT_SERVER), its contexts closed and the connection dropped when the file is done; run alone,
 * a Chromium and a server of its own.
 */
export async function start() {
  if (process.env.PT_BROWSER && process.env.PT_SERVER) {
    const browser = await chromium.connect(process.env.PT_BROWSER);
    return { url: process.env.PT_SERVER, browser, close: () => browser.close() };
  }
  const { server, url } = await serve({ port: 0 });
  const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: FLAGS });
  return {
    url,
    browser,
    async close() {
      await browser.close();
      await new Promise((ok) => server.close(ok));
    },
  };
}

/**
 * A new page that records problems: console errors, page errors, requests to other origins.
 * With `body`, `path` is served as that HTML (under the server's CSP) instead of a file of www/.
 * `colorScheme`: the reader's; `setup(page)`: runs before the page loads (routes, say);
 * `source`: the page's bundles swapped for the source modules they name (`data-source`), for a
 * test that reads a module the element uses (wasm memory).
 */
export async function open(env, path, { reducedMotion = 'no-preference', viewport = { width: 960, height: 540 }, body, phone = false, colorScheme = 'dark', setup, source = false } = {}) {
  // `phone`: a 390×844 touch screen at DPR 3, as the explainer's readers on phones have.
  const device = phone ? { viewport: { width: 390, height: 844 }, deviceScaleFactor: 3, isMobile: true, hasTouch: true } : { viewport, deviceScaleFactor: 1 };
  const context = await env.browser.newContext({ ...device, reducedMotion, colorScheme });
  const page = await context.newPage();
  if (body !== undefined) {
    await page.route(`**/${path}`, (route) =>
      route.fulfill({ contentType: 'text/html', headers: { 'content-security-policy': CSP }, body }));
  }
  if (source) await sourced(page, path);
  const problems = [];
  const origin = new URL(env.url).origin;
  page.on('console', (m) => {
    if (m.type() === 'error') problems.push(`console: ${m.text()}`);
  });
  page.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
  page.on('request', (r) => {
    const u = r.url();
    if (!u.startsWith(origin) && !u.startsWith('data:') && !u.startsWith('blob:')) problems.push(`external request: ${u}`);
  });
  await setup?.(page);
  await page.goto(env.url + path);
  return { page, context, problems };
}
