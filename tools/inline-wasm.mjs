// `node tools/inline-wasm.mjs in.wasm out.js`: the .wasm as an ES module of a string, one char
// per byte, and a rotation ROT: char code c stands for byte (c - ROT) & 255 (js/load.js `inlined` decodes
// it). Printable ASCII stands for itself and every other code is a \xNN escape, so the file is
// pure ASCII: no charset, minifier or bundler can re-encode it wrongly. Escapes cost gzip, so
// ROT is the rotation that gzips smallest (most of the wasm's frequent bytes, 0x00 above all,
// land on printable codes): see docs/performance.md, Size, for what each encoding costs.
import { readFileSync, writeFileSync } from 'node:fs';
import { gzipSync } from 'node:zlib';

const [input, output] = process.argv.slice(2);
const bytes = readFileSync(input);
const encode = (rot) => {
  let s = '';
  for (const b of bytes) {
    const c = (b + rot) & 255;
    if (c === 0x5c) s += '\\\\';
    else if (c === 0x22) s += '\\"';
    else if (c >= 0x20 && c < 0x7f) s += String.fromCharCode(c);
    else s += '\\x' + c.toString(16).padStart(2, '0');
  }
  return s;
};
let best = null;
for (let rot = 0; rot < 256; rot++) {
  const s = encode(rot);
  const n = gzipSync(s, { level: 9 }).length;
  if (!best || n < best.n) best = { rot, s, n };
}
const js = `// ${bytes.length} bytes of ${input.split('/').pop()}, written by tools/inline-wasm.mjs.\nexport const ROT = ${best.rot};\nexport default "${best.s}";\n`;
// The round trip, checked here rather than trusted.
const m = await import('data:text/javascript;base64,' + Buffer.from(js).toString('base64'));
if (m.default.length !== bytes.length || [...bytes].some((b, i) => ((m.default.charCodeAt(i) - m.ROT) & 255) !== b)) throw new Error('inline-wasm: the string does not decode to the bytes');
writeFileSync(output, js);
console.log(`inline-wasm: ${output}, rotation ${best.rot}, ${best.n} B gzipped`);
