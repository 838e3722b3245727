// `make picture`: docs/hero.png, the README picture: the hero element grown from seed 7 with four
// coloured clicks, rendered by headless Chromium from the served page.
import { start, open } from '../tests/browser/helpers.mjs';

const out = process.argv[2] ?? 'docs/hero.png';
const env = await start();
try {
  const { page, problems } = await open(env, 'index.html?picture', { viewport: { width: 1200, height: 675 } });
  await page.evaluate(() => document.querySelector('.hero-text')?.remove());
  await page.evaluate(() => document.querySelector('poisson-tree').setAttribute('seed', '7'));
  await page.waitForFunction(() => document.querySelector('poisson-tree').sampler?.length > 10);
  for (const [x, y] of [[250, 250], [950, 450], [650, 120], [1000, 150]]) await page.mouse.click(x, y);
  await page.evaluate(() => document.querySelector('poisson-tree').setAttribute('speed', '20000'));
  await page.waitForFunction(() => document.querySelector('poisson-tree').state === 'saturated', null, { timeout: 30000 });
  await page.screenshot({ path: out });
  if (problems.length) throw new Error(problems.join('\n'));
  console.log(`wrote ${out}`);
} finally {
  await env.close();
}
