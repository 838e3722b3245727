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

test('a mask from JS raises wasm memory by the sampler and one copy of its bytes, no more (was: a copy more, and a table of 4 bytes a pixel while it was laid out: 33.3 MiB for a 2048² mask, now 13.3)', () => {
  // A fresh process: wasm memory's high-water mark from an empty module.
  const entry = new URL('../../js/variable.js', import.meta.url).href;
  const out = JSON.parse(execFileSync(process.execPath, ['--input-type=module', '-e', `
    const { init, Sampler } = await import(${JSON.stringify(entry)});
    const wasm = await init(), n = 2048, before = wasm.memory.buffer.byteLength;
    const data = new Uint8Array(n * n).fill(255);
    for (let i = 0; i < n; i++) data[i * n + (i >> 1)] = 0;
    const s = new Sampler({ width: n, height: n, radius: 8, seed: 1, mask: { data, cols: n, rows: n } });
    console.log(JSON.stringify({ grew: wasm.memory.buffer.byteLength - before, sampler: s.memoryBytes, mask: n * n }));
    s.free();`], { encoding: 'utf8' }));
  assert.ok(out.sampler > out.mask, `the sampler holds the mask's table (${out.sampler} bytes)`);
  assert.ok(out.grew <= out.sampler + out.mask + 2 ** 21, `wasm memory grew by ${(out.grew / 2 ** 20).toFixed(1)} MiB for a sampler of ${(out.sampler / 2 ** 20).toFixed(1)} MiB and a mask of ${(out.mask / 2 ** 20).toFixed(1)} MiB`);
});
