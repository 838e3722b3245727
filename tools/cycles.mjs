// No import cycle in src/: every `use crate::…` and `crate::…` path in code (not comments, not
// `#[cfg(doc)]` imports, not tests) is an edge from its module to the module that defines it
// (through lib.rs's re-exports); the graph must have no cycle. A module's own files (its
// children, `use super::…`) are part of it, as rand's `distr/` uses its parent's trait.
// `node tools/cycles.mjs` (make lint); `-v` prints the edges.
import { readFileSync, readdirSync, statSync } from 'node:fs';
import { join, relative } from 'node:path';

const root = new URL('../src/', import.meta.url).pathname;
const files = [];
const walk = (dir) => {
  for (const f of readdirSync(dir)) {
    const p = join(dir, f);
    if (statSync(p).isDirectory()) walk(p);
    else if (f.endsWith('.rs')) files.push(p);
  }
};
walk(root);

// `a/b.rs` and `a/b/mod.rs` are module `a::b`; lib.rs is the crate root. White-box test files
// (`*_tests.rs`) belong to no module graph.
const modOf = (p) => {
  const r = relative(root, p).replace(/\.rs$/, '').replace(/\/mod$/, '');
  return r === 'lib' ? '' : r.split('/').join('::');
};
const code = (src) =>
  src
    .replace(/#\[cfg\(test\)\][^;{]*?mod \w+(;|\s*\{[\s\S]*$)/g, '')
    .replace(/#\[cfg\(doc\)\]\s*use [^;]+;/g, '')
    .split('\n')
    .filter((l) => !/^\s*\/\//.test(l))
    .join('\n');
const sources = new Map(files.filter((p) => !p.endsWith('_tests.rs')).map((p) => [modOf(p), code(readFileSync(p, 'utf8'))]));
const names = new Set(sources.keys());

// lib.rs's `pub use a::b::{X, Y}`: X resolves to a::b.
const reexport = new Map();
for (const m of sources.get('').matchAll(/pub use ([\w:]+?)::\{?([\w,\s]+)\}?;/g)) {
  for (const n of m[2].split(',')) reexport.set(n.trim(), m[1]);
}
const resolve = (path) => {
  const parts = path.split('::');
  for (let i = parts.length; i > 0; i--) {
    const m = parts.slice(0, i).join('::');
    if (names.has(m) && m !== '') return m;
  }
  if (reexport.has(parts[0])) return resolve(reexport.get(parts[0]));
  return null;
};
// Expand `use crate::a::{b, c::{D, E}}` to paths.
const expand = (body) => {
  const open = body.indexOf('{');
  if (open < 0) return [body.trim()];
  const pre = body.slice(0, open);
  const inner = body.slice(open + 1, body.lastIndexOf('}'));
  const items = [];
  let depth = 0, start = 0;
  for (let i = 0; i <= inner.length; i++) {
    const ch = inner[i];
    if (ch === '{') depth++;
    if (ch === '}') depth--;
    if ((ch === ',' && depth === 0) || i === inner.length) {
      const item = inner.slice(start, i).trim();
      if (item) items.push(...expand(item).map((x) => pre + x));
      start = i + 1;
    }
  }
  return items;
};
const within = (a, b) => a === b || a.startsWith(b + '::') || b.startsWith(a + '::');
const edges = new Map();
for (const [m, src] of sources) {
  const deps = new Set();
  for (const u of src.matchAll(/use crate::([^;]+);/g)) for (const p of expand(u[1])) deps.add(p.split(' as ')[0].replace(/::self$/, ''));
  for (const u of src.matchAll(/crate::((?:\w+::)*\w+)/g)) deps.add(u[1]);
  const out = new Set();
  for (const d of deps) {
    const r = resolve(d);
    if (r && !within(r, m)) out.add(r);
  }
  edges.set(m, out);
}
// A module and its children are one node.
const top = (m) => m.split('::')[0];
const graph = new Map();
for (const [m, out] of edges) {
  if (m === '') continue;
  const t = top(m);
  if (!graph.has(t)) graph.set(t, new Set());
  for (const o of out) if (top(o) !== t) graph.get(t).add(top(o));
}
if (process.argv.includes('-v')) for (const [m, out] of [...graph].sort()) console.log(m, '->', [...out].sort().join(' '));

// Tarjan's strongly connected components.
let index = 0;
const idx = new Map(), low = new Map(), stack = [], on = new Set(), cycles = [];
const connect = (v) => {
  idx.set(v, index); low.set(v, index++); stack.push(v); on.add(v);
  for (const w of graph.get(v) ?? []) {
    if (!idx.has(w)) { connect(w); low.set(v, Math.min(low.get(v), low.get(w))); }
    else if (on.has(w)) low.set(v, Math.min(low.get(v), idx.get(w)));
  }
  if (low.get(v) === idx.get(v)) {
    const c = [];
    let w;
    do { w = stack.pop(); on.delete(w); c.push(w); } while (w !== v);
    if (c.length > 1) cycles.push(c);
  }
};
for (const v of graph.keys()) if (!idx.has(v)) connect(v);
if (cycles.length) {
  for (const c of cycles) console.error(`import cycle in src/: ${c.sort().join(' <-> ')}`);
  process.exit(1);
}
console.log(`src/: ${graph.size} modules, no import cycle`);
