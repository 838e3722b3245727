// `node tools/fragmentation.mjs`: how much wasm memory a page keeps when large samplers come and
// go between long-lived small ones (issue 13's pattern), against the most memory the samplers
// alive at any one time held (their `memoryBytes`). Prints both and the ratio; one fresh
// process, so nothing else shares the module. Also imported by tests/node/memory.test.mjs.
// `--twins`: issue 34's pattern (below). `--allocators DIR`: both patterns, and the .wasm's
// size, for each allocator tools/allocators.sh built into DIR, one fresh process each.
import { execFileSync } from 'node:child_process';
import { readFileSync } from 'node:fs';
import * as inlined from '../js/index.js';

/** Runs the pattern; returns { wasm, peakLive, ratio } in bytes. */
export function interleave({ rounds = 24, lib = inlined } = {}) {
  const { Sampler } = lib, wasm = lib.initSync();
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

/**
 * Issue 34's pattern: samplers of one size (2000² at radius 1, 225 MiB each) made until wasm
 * memory is full, with one freed, first, middle or last, and its twin made. `below` of them
 * first, where memory can still grow: how much it grew for each twin. Then (`ceiling`) the rest
 * up to the 4 GiB ceiling: whether each twin fitted. A fresh process for each (nothing else
 * sharing the module): `below: 0` for the ceiling alone, `ceiling: false` for below alone.
 */
export function twins({ below = 6, ceiling = true, options = { width: 2000, height: 2000, radius: 1, seed: 1 }, lib = inlined } = {}) {
  const { Sampler } = lib, wasm = lib.initSync();
  const made = [], make = () => new Sampler(options);
  const swap = (i) => {
    made[i].free();
    try {
      made[i] = make();
      return true;
    } catch (e) {
      if (!/out of memory/.test(e.message)) throw e;
      made[i] = null;
      return false;
    }
  };
  for (let i = 0; i < below; i++) made.push(make());
  const grew = (below ? [0, below >> 1, below - 1] : []).map((i) => {
    const before = wasm.memory.buffer.byteLength;
    const fits = swap(i);
    return { which: i, fits, grew: wasm.memory.buffer.byteLength - before };
  });
  for (; ceiling;) {
    try {
      made.push(make());
    } catch (e) {
      if (!/out of memory/.test(e.message)) throw e;
      break;
    }
  }
  const n = made.length;
  const at = (ceiling ? [0, n >> 1, n - 1] : []).map((i) => ({ which: i, fits: made[i] !== null && swap(i) }));
  const bytes = wasm.memory.buffer.byteLength;
  for (const s of made) s?.free();
  return { below: grew, samplers: n, wasm: bytes, ceiling: at };
}

const ALLOCATORS = { heap: 'src/heap.rs (small-alloc)', talc: 'talc (the crate)', dlmalloc: "std's dlmalloc" };
const mib = (n) => (n / 2 ** 20).toFixed(1) + ' MiB';

/** One allocator's row, run in this (fresh) process on the slim entry with `file` as its .wasm. */
async function row(file, phase) {
  const lib = await import('../js/slim.js');
  lib.initSync({ module: readFileSync(file) });
  return phase === 'interleave' ? interleave({ lib }) : twins({ lib, below: phase === 'below' ? 6 : 0, ceiling: phase === 'ceiling' });
}

if (import.meta.url === `file://${process.argv[1]}`) {
  const arg = (name) => process.argv[process.argv.indexOf(name) + 1];
  if (process.argv.includes('--row')) {
    console.log(JSON.stringify(await row(arg('--row'), arg('--phase'))));
    process.exit(0);
  }
  if (process.argv.includes('--twins')) {
    console.log(JSON.stringify(twins()));
    process.exit(0);
  }
  if (process.argv.includes('--allocators')) {
    const dir = arg('--allocators');
    console.log('| allocator | .wasm bytes (gzip) | interleaved: wasm memory ÷ peak live | twin, below the ceiling: memory grown (first, middle, last) | twin at the 4 GiB ceiling (first, middle, last) |');
    console.log('| --- | --- | --- | --- | --- |');
    const { gzipSync } = await import('node:zlib');
    for (const [name, label] of Object.entries(ALLOCATORS)) {
      const file = `${dir}/${name}.wasm`, bytes = readFileSync(file);
      const run = (phase) => JSON.parse(execFileSync(process.execPath, [new URL(import.meta.url).pathname, '--row', file, '--phase', phase], { encoding: 'utf8', maxBuffer: 1 << 24 }));
      const frag = run('interleave'), below = run('below'), top = run('ceiling');
      const grown = below.below.map((t) => (t.fits ? mib(t.grew) : 'no')).join(', ');
      const fits = top.ceiling.map((t) => (t.fits ? 'fits' : 'no')).join(', ');
      console.log(`| ${label} | ${bytes.length} (${gzipSync(bytes, { level: 9 }).length}) | ${mib(frag.wasm)} ÷ ${mib(frag.peakLive)} = ${frag.ratio.toFixed(2)}× | ${grown} | ${fits} (${top.samplers} samplers) |`);
    }
    process.exit(0);
  }
  const { wasm, peakLive, ratio } = interleave();
  console.log(`wasm memory ${mib(wasm)}, peak live set ${mib(peakLive)}: ${ratio.toFixed(2)}x`);
}
