// Wasm memory over a page's life: what comes back when samplers come and go (issue 13).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';

test('large samplers coming and going between kept small ones: wasm memory within 2x of the peak live set (was: 74.6 MiB for about 16 MiB)', () => {
  // A fresh process: the pattern must start from an empty module.
  const tool = new URL('../../tools/fragmentation.mjs', import.meta.url).href;
  const out = JSON.parse(execFileSync(process.execPath, ['--input-type=module', '-e', `
    const { interleave } = await import(${JSON.stringify(tool)});
    console.log(JSON.stringify(interleave({ rounds: 12 })));`], { encoding: 'utf8' }));
  assert.ok(out.peakLive > 40 * 2 ** 20, `the pattern is large enough to matter (${out.peakLive} bytes)`);
  assert.ok(out.ratio <= 2, `${(out.wasm / 2 ** 20).toFixed(1)} MiB of wasm memory for a peak live set of ${(out.peakLive / 2 ** 20).toFixed(1)} MiB`);
});

test('a freed sampler\'s hole fits its twin, first, middle or last: memory grows by < 1 MiB below the 4 GiB ceiling, and the twin fits at it (was: the first one\'s twin grew memory by a whole sampler, and at the ceiling did not fit)', () => {
  const tool = new URL('../../tools/fragmentation.mjs', import.meta.url).href;
  // Each pattern in a fresh process: below the ceiling, then from empty up to it.
  const run = (o) => JSON.parse(execFileSync(process.execPath, ['--input-type=module', '-e', `
    const { twins } = await import(${JSON.stringify(tool)});
    console.log(JSON.stringify(twins(${JSON.stringify(o)})));`], { encoding: 'utf8', maxBuffer: 1 << 24 }));
  const below = run({ ceiling: false });
  assert.equal(below.below.length, 3);
  for (const t of below.below) assert.ok(t.fits && t.grew < 2 ** 20, `below the ceiling, sampler ${t.which} freed: its twin grew memory by ${t.grew} bytes`);
  const out = run({ below: 0 });
  assert.ok(out.wasm > 4 * 2 ** 30 - 2 ** 28 && out.samplers >= 17, `the ceiling was reached: ${out.samplers} samplers in ${out.wasm} bytes`);
  for (const t of out.ceiling) assert.ok(t.fits, `at the ceiling (${out.samplers} samplers), sampler ${t.which} freed: its twin did not fit`);
});
