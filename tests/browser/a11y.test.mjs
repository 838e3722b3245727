// Accessibility: axe-core (through @axe-core/playwright) on both pages, at a desktop's 1440×900
// and a phone's 390×844, once the figures have drawn. Zero violations, whatever their impact.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { AxeBuilder } from '@axe-core/playwright';
import { start, open, defineAll } from './helpers.mjs';

let env;
before(async () => { env = await start(); });
after(async () => { await env?.close(); });

// The profiles: desktop; phone; phone with reduced motion and a light colour scheme.
const PROFILES = [{ phone: false }, { phone: true }, { phone: true, reducedMotion: 'reduce', colorScheme: 'light' }];
for (const path of ['index.html', 'explain.html']) {
  for (const profile of PROFILES) {
    test(`axe: no violations on ${path} at ${profile.phone ? '390×844' : '1440×900'}${profile.colorScheme ? ', reduced motion, light' : ''}`, async () => {
      const { page, context, problems } = await open(env, path, { ...profile, viewport: { width: 1440, height: 900 } });
      await defineAll(page);
      // Let the elements lay out and draw (the hero has a sampler; every figure has a status).
      await page.waitForFunction(() => [...document.querySelectorAll('*')].filter((e) => e.shadowRoot)
        .every((e) => e.sampler || e.shadowRoot.querySelector('output')?.textContent), null, { timeout: 20000 });
      const { violations } = await new AxeBuilder({ page }).analyze();
      const summary = violations.map((v) => `${v.id} (${v.impact}): ${v.help}; ${v.nodes.map((n) => n.target.join(' ')).slice(0, 4).join(', ')}`);
      assert.deepEqual(summary, []);
      assert.deepEqual(problems, []);
      await context.close();
    });
  }
}
