// `node tools/fragmentation.mjs`: how much wasm memory a page keeps when large samplers come and
// go between long-lived small ones (issue 13's pattern), against the most memory the samplers
// alive at any one time held (their `memoryBytes`). Prints both and the ratio; one fresh
// process, so nothing else shares the module. Also imported by tests/node/memory.test.mjs.
import { initSync, Sampler } from '../js/index.js';

/** Runs the pattern; returns { wasm, peakLive, ratio } in bytes. */
export function interleave({ rounds = 24 } = {}) {
  const wasm = initSync();
  const kept = [];
  let peakLive = 0;
  const live = (extra) => kept.reduce((a, s) => a + s.memoryBytes, extra);
  for (let i = 0; i < rounds; i++) {
    // Large canvases of varying size (so holes and requests do not match by luck), each filled,
    // then a small sampler made while the large one is alive, kept for good; the large one freed.
    const big = new Sampler({ width: 1200 + 160 * (i % 5), height: 900 + 90 * (i % 3), radius: 2, seed: i, scheme: i % 2 ? 'dense' : 'classic' });
    big.fill();
    const small = new Sampler({ width: 300, height: 200, radius: 2, seed: i });
    small.fill();
    kept.push(small);
    peakLive = Math.max(peakLive, live(big.memoryBytes));
    big.free();
  }
  const bytes = wasm.memory.buffer.byteLength;
  for (const s of kept) s.free();
  return { wasm: bytes, peakLive, ratio: bytes / peakLive };
}

if (import.meta.url === `file://${process.argv[1]}`) {
  const { wasm, peakLive, ratio } = interleave();
  const mib = (n) => (n / 2 ** 20).toFixed(1) + ' MiB';
  console.log(`wasm memory ${mib(wasm)}, peak live set ${mib(peakLive)}: ${ratio.toFixed(2)}x`);
}
