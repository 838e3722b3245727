// `make picture`: the README's pictures, rendered by headless Chromium from the served pages.
//   docs/hero.png           the hero grown from seed 7 with four coloured clicks
//   docs/explain-<name>.png each explainer element
//   docs/page-<hero|explain>-<desktop|phone>.png  both pages as a reader sees them, at
//                           1440×900 and at a phone's 390×844 (DPR 3); the explainer scrolled
//                           to its step-by-step figure, a few steps in
//   docs/before/            the same pictures from before the explainer became a blog post
//                           (kept by hand, for the record; not regenerated)
import { start, open } from '../tests/browser/helpers.mjs';

const env = await start();
try {
  const { page, problems } = await open(env, 'index.html', { viewport: { width: 1200, height: 675 } });
  await page.evaluate(() => document.querySelector('.hero-text')?.remove());
  await page.evaluate(() => document.querySelector('poisson-tree').setAttribute('seed', '7'));
  await page.waitForFunction(() => document.querySelector('poisson-tree').sampler?.length > 10);
  for (const [x, y] of [[250, 250], [950, 450], [650, 120], [1000, 150]]) await page.mouse.click(x, y);
  await page.evaluate(() => document.querySelector('poisson-tree').setAttribute('speed', '20000'));
  await page.waitForFunction(() => document.querySelector('poisson-tree').state === 'saturated', null, { timeout: 30000 });
  await page.screenshot({ path: 'docs/hero.png' });

  const ex = await open(env, 'explain.html', { viewport: { width: 1000, height: 900 } });
  for (const name of ['pt-random-vs-poisson', 'pt-dart-throwing', 'pt-grid-cell', 'pt-bridson-steps', 'pt-five-seeds', 'pt-voronoi', 'pt-spectrum', 'pt-stipple', 'pt-tiling']) {
    const el = ex.page.locator(name);
    await el.scrollIntoViewIfNeeded();
    await ex.page.waitForFunction((n) => document.querySelector(n)?.size.w > 0 && document.querySelector(n).Sampler, name);
    if (name === 'pt-bridson-steps') for (let i = 0; i < 60; i++) await el.locator('button', { hasText: 'Step' }).click();
    if (name === 'pt-five-seeds') {
      const b = await el.boundingBox();
      for (const [x, y] of [[180, 120], [560, 90], [380, 230]]) { await ex.page.mouse.click(b.x + x, b.y + y); await ex.page.waitForTimeout(500); }
      await ex.page.waitForTimeout(9000);
    }
    // The stipple, once it is full.
    if (name === 'pt-stipple') await ex.page.waitForFunction(() => document.querySelector('pt-stipple').sampler?.isDone, null, { timeout: 30000 });
    await ex.page.waitForTimeout(name === 'pt-dart-throwing' ? 6000 : 1200);
    await el.screenshot({ path: `docs/explain-${name.slice(3)}.png` });
  }
  const all = [...problems, ...ex.problems];
  for (const [w, h, dpr, device] of [[1440, 900, 1, 'desktop'], [390, 844, 3, 'phone']]) {
    const context = await env.browser.newContext({ viewport: { width: w, height: h }, deviceScaleFactor: dpr });
    const page = await context.newPage();
    page.on('pageerror', (e) => all.push(e.message));
    await page.goto(`${env.url}/index.html`);
    await page.evaluate(() => document.querySelector('poisson-tree').setAttribute('seed', '7'));
    await page.mouse.click(w * 0.7, h * 0.3);
    await page.waitForTimeout(4000);
    await page.screenshot({ path: `docs/page-hero-${device}.png` });
    await page.goto(`${env.url}/explain.html`);
    const steps = page.locator('pt-bridson-steps');
    await page.evaluate(() => document.querySelector('#steps').scrollIntoView());
    await page.waitForFunction(() => document.querySelector('pt-bridson-steps').size.w > 0);
    for (let i = 0; i < 40; i++) await steps.locator('button', { hasText: 'Step' }).click();
    await page.waitForTimeout(500);
    await page.screenshot({ path: `docs/page-explain-${device}.png` });
    await context.close();
  }
  if (all.length) throw new Error(all.join('\n'));
  console.log('wrote docs/hero.png, docs/explain-*.png and docs/page-*.png');
} finally {
  await env.close();
}
