// docs/performance.md's memory table: wasm memory for common canvases at r = 2, 6, 12, each case in a
// fresh node process (wasm memory never shrinks, so cases must not share an instance).
import { execFileSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';

const [, , w, h, r] = process.argv;
if (w) {
  const { initSync, Sampler } = await import('../js/index.js');
  const wasm = initSync();
  const base = wasm.memory.buffer.byteLength;
  let out;
  try {
    const s = new Sampler({ width: +w, height: +h, radius: +r, seed: 1, nonCrossing: true });
    s.fill();
    out = { n: s.length, cells: s.gridCols * s.gridRows, own: s.memoryBytes, wasm: wasm.memory.buffer.byteLength, base };
  } catch (e) {
    out = { error: e.message };
  }
  console.log(JSON.stringify(out));
} else {
  const mb = (b) => (b / 2 ** 20).toFixed(1) + ' MiB';
  console.log('| canvas | r | points | grid cells | sampler arrays | wasm memory |');
  console.log('| --- | --- | --- | --- | --- | --- |');
  const cases = [['1080p', 1920, 1080], ['4K', 3840, 2160], ['8K', 7680, 4320]].flatMap((c) => [2, 6, 12].map((r) => [...c, r]));
  cases.push(['largest admitted', 5760, 2880, 2]); // 4073 × 2037 = 8.30 M cells of the 8.39 M cap
  {
    for (const [name, W, H, r] of cases) {
      const res = JSON.parse(execFileSync(process.execPath, [fileURLToPath(import.meta.url), W, H, r]).toString());
      if (res.error) console.log(`| ${name} ${W}×${H} | ${r} | refused: \`TooManyCells\` | > 2²³ | | |`);
      else console.log(`| ${name} ${W}×${H} | ${r} | ${res.n.toLocaleString('en')} | ${res.cells.toLocaleString('en')} | ${mb(res.own)} | ${mb(res.wasm)} |`);
    }
  }
}
