// Plants each bug in MUTANTS into the core, one at a time, runs the native suite
// (`cargo test --profile test-native --tests`: unit and integration tests; doc-tests are left
// out for time), and reports which tests caught it. A bug in the JS (js/, which the node and
// browser tests import as it is, no build) names the test files to run instead (`tests`:
// node's runner, TAP output; they need `make pkg`, and the browser ones chromium). A bug caught only by the golden hashes counts as
// missed: those hashes fail on any change of output and are re-recorded whenever the stream
// changes on purpose. Writes docs/mutants.md; exits 1 if a bug is missed.
//
//   node tools/mutants.mjs            every mutant (about a minute each on 2 cores)
//   node tools/mutants.mjs 3 5        only mutants 3 and 5 (numbers as in the table)
//
// Each edit must match its file exactly as often as it says, so a stale entry fails loudly
// instead of testing nothing. The source files are restored after every run, and on a signal.
import { spawnSync } from 'node:child_process';
import { readFileSync, writeFileSync } from 'node:fs';

const MUTANTS = [
  {
    what: 'the active point is picked with `below(n - 1)` (the last slot is never picked)',
    file: 'src/frontier.rs',
    edits: [['            candidates::below(rng, n)\n', '            candidates::below(rng, n - 1)\n']],
  },
  {
    what: 'the look-ahead (the variable sampler\'s) forgets that `swap_remove` moved the last active point',
    file: 'src/frontier.rs',
    edits: [['        } else if pick.ahead == n - 1 {\n            pick.slot as u32\n', '']],
  },
  {
    what: 'dense retires after k − 1 tries, in both step and replay',
    file: 'src/scheme/dense.rs',
    edits: [['(self.spent < self.tries).then_some(', '(self.spent + 1 < self.tries).then_some(']],
  },
  {
    what: 'the f32 "unsure" band narrowed from 1e-5 to 1e-8',
    file: 'src/grid.rs',
    edits: [['const MARGIN: f64 = 1e-5;', 'const MARGIN: f64 = 1e-8;']],
  },
  {
    what: 'the f32 "unsure" band removed (0)',
    file: 'src/grid.rs',
    edits: [['const MARGIN: f64 = 1e-5;', 'const MARGIN: f64 = 0.0;']],
  },
  {
    what: "the classic window's outer rows lose their \"unsure\" flags",
    file: 'src/grid.rs',
    edits: [['(a.1 | b.1 | c.1 | d.1 && self.exact(', '(a.1 | b.1 && self.exact(']],
  },
  {
    what: 'the crossing search reach cut from 5 cells to 2',
    file: 'src/sampler.rs',
    edits: [['self.grid.find_near(mx, my, 5, |b| {', 'self.grid.find_near(mx, my, 2, |b| {']],
  },
  {
    what: 'the crossing search reach cut from 5 cells to 3 (expected to survive: 3 suffices, see docs/mutants.md)',
    file: 'src/sampler.rs',
    edits: [['self.grid.find_near(mx, my, 5, |b| {', 'self.grid.find_near(mx, my, 3, |b| {']],
    equivalent: true,
  },
  {
    what: 'a banded grid does not write the copy of a column next to a band\'s edge',
    file: 'src/grid.rs',
    edits: [['            (self.cells[copy], self.lx[copy], self.ly[copy]) = (index, fx, fy);\n', '']],
  },
  {
    what: 'a banded grid copies a band\'s last 2 columns to the next band, not 3',
    file: 'src/grid.rs',
    edits: [['            c if c >= BAND - PAD => s.wrapping_add(self.shift),', '            c if c > BAND - PAD => s.wrapping_add(self.shift),']],
  },
  {
    what: '`segments_cross` checks one orientation only',
    file: 'src/geometry.rs',
    edits: [['\n        && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0))', '']],
  },
  {
    what: "the step's interior margin is 1.5r instead of 2.5r",
    file: 'src/sampler.rs',
    edits: [['let margin = 2.5 * self.radius;', 'let margin = 1.5 * self.radius;']],
  },
  {
    what: 'the interior test forgets the margin at the far edge (`py < height`)',
    file: 'src/sampler.rs',
    edits: [['py < self.height - margin;', 'py < self.height;']],
  },
  {
    what: 'the bounds test admits `x == width`',
    file: 'src/sampler.rs',
    edits: [['x >= 0.0 && x < self.width && y >= 0.0', 'x >= 0.0 && x <= self.width && y >= 0.0']],
  },
  {
    what: 'variable radius: the parent turns away candidates under 1.5 r(c)² from it, not r(c)²',
    file: 'src/variable.rs',
    edits: [['        if dx * dx + dy * dy < r * r {\n', '        if dx * dx + dy * dy < 1.5 * r * r {\n']],
  },
  {
    what: 'variable radius: the cover marks one cell past the end of each row\'s run',
    file: 'src/variable.rs',
    edits: [['let b = (((x + h) * self.inv_cell) as usize).min(i1 + 1);', 'let b = (((x + h) * self.inv_cell) as usize + 1).min(i1 + 1);']],
  },
  {
    what: 'variable radius: a cell\'s reach is rounded down, not up',
    file: 'src/variable.rs',
    edits: [['let code = math::ceil(out / self.reach_unit).min(REACH_STEPS) as u8;', 'let code = (out / self.reach_unit).min(REACH_STEPS) as u8;']],
  },
  {
    what: 'dense: the parent test loses its margin (the truncated direction may block a candidate r or more from the parent)',
    file: 'src/scheme/dense.rs',
    edits: [[' - 1.0 - 1e-4;', ' - 1.0;']],
  },
  {
    what: 'dense: a point keeps the direction it grew in negated (the parent test looks ahead, not behind)',
    file: 'src/frontier.rs',
    edits: [['back: [(u.0 * 32767.0) as i32 as i16, (u.1 * 32767.0) as i32 as i16],', 'back: [(-u.0 * 32767.0) as i32 as i16, (-u.1 * 32767.0) as i32 as i16],']],
  },
  {
    what: '`Grid::clear` keeps the old cells (a reset sampler still sees its forgotten points)',
    file: 'src/grid.rs',
    edits: [['        self.cells.fill(EMPTY);\n        self.lx.fill(FAR);\n', '        self.lx.fill(FAR);\n']],
  },
  {
    what: 'js/wasm.js without its `if (!input.ok)` check (a 404 for slim\'s .wasm becomes a CompileError)',
    file: 'js/wasm.js',
    edits: [["    if (!input.ok) throw new Error(", "    if (false) throw new Error("]],
    tests: ['tests/node/loading.test.mjs'],
  },
  {
    what: 'the Bridson figure says "accepted" for a retirement and "retires" for an acceptance',
    file: 'js/explain/bridson-steps.js',
    edits: [[': last.kind === 1 ? accepted(tried, s.tries, last.index) : retired(tried, last.index);', ': last.kind === 2 ? accepted(tried, s.tries, last.index) : retired(tried, last.index);']],
    tests: ['tests/browser/explain.test.mjs'],
  },
  {
    what: 'a click on a saturated hero (normal motion) no longer starts a fresh canvas',
    file: 'js/poisson-tree.js',
    edits: [["    if (this.#state !== 'growing') {\n      s.reset();", "    if (this.#state === 'fading') {\n      s.reset();"]],
    tests: ['tests/browser/clicks.test.mjs'],
  },
  {
    what: 'carry() links a carried point to its parent\'s old index (wrong after a shrinking resize)',
    file: 'js/core/carry.js',
    edits: [['p >= 0 && moved[p] >= 0 ? moved[p] : undefined', 'p >= 0 && moved[p] >= 0 ? p : undefined']],
    tests: ['tests/node/sampler.test.mjs'],
  },
];

const GOLDEN = /golden_hash/;
// A target directory of its own, so the mutated builds never mix with the real ones.
const env = { ...process.env, CARGO_TARGET_DIR: 'target/mutants' };

/** The JS test files `files` under node's runner: which tests failed (TAP's `not ok`). */
function runNode(files) {
  const t0 = Date.now();
  const r = spawnSync(process.execPath, ['--test', '--test-concurrency=1', '--test-reporter=tap', ...files], {
    encoding: 'utf8', timeout: 20 * 60 * 1000, maxBuffer: 1 << 28,
  });
  const out = `${r.stdout ?? ''}${r.stderr ?? ''}`;
  const failed = [...out.matchAll(/^\s*not ok \d+ - (.+)$/gm)].map((m) => `${files.join(',')}::${m[1].slice(0, 80)}`)
    .filter((t) => !/\.test\.mjs$/.test(t.split('::')[1]));
  return { failed, built: true, timedOut: r.error?.code === 'ETIMEDOUT', seconds: (Date.now() - t0) / 1000, out };
}

const suite = (m) => (m.tests ? runNode(m.tests) : runSuite());

function runSuite() {
  const t0 = Date.now();
  // One stream, in order: cargo's "Running <binary>" lines go to stderr, the results to stdout.
  const r = spawnSync('sh', ['-c', 'cargo test --profile test-native --tests --no-fail-fast 2>&1'], {
    env, encoding: 'utf8', timeout: 20 * 60 * 1000, maxBuffer: 1 << 28,
  });
  const out = r.stdout ?? '';
  const failed = [];
  let binary = '?';
  for (const line of out.split('\n')) {
    const run = line.match(/Running (?:unittests )?(\S+)/);
    if (run) binary = run[1].replace(/^tests\//, '').replace(/\.rs$/, '').replace(/^src\/lib$/, 'lib').replace(/\/main$/, '');
    const f = line.match(/^test (\S+) \.\.\. FAILED$/);
    if (f) failed.push(`${binary}::${f[1]}`);
  }
  const built = !/error(\[E\d+\])?: could not compile|error: aborting/.test(out);
  return { failed, built, timedOut: r.error?.code === 'ETIMEDOUT', seconds: (Date.now() - t0) / 1000, out };
}

const originals = new Map();
const restore = () => { for (const [f, text] of originals) writeFileSync(f, text); };
for (const sig of ['SIGINT', 'SIGTERM', 'SIGHUP']) process.on(sig, () => { restore(); process.exit(130); });

function plant(m) {
  const text = originals.get(m.file) ?? readFileSync(m.file, 'utf8');
  originals.set(m.file, text);
  let mutated = text;
  for (const [from, to, count = 1] of m.edits) {
    const n = mutated.split(from).length - 1;
    if (n !== count) throw new Error(`${m.file}: expected ${count} of ${JSON.stringify(from)}, found ${n}`);
    mutated = mutated.split(from).join(to);
  }
  writeFileSync(m.file, mutated);
}

const pick = process.argv.slice(2).map(Number);
const chosen = MUTANTS.map((m, i) => ({ ...m, n: i + 1 })).filter((m) => !pick.length || pick.includes(m.n));

console.log('mutants: the unmutated suites first');
let base;
for (const key of new Set(chosen.map((m) => JSON.stringify(m.tests ?? null)))) {
  const tests = JSON.parse(key), r = tests ? runNode(tests) : runSuite();
  if (!r.built || r.failed.length) {
    console.error(r.out.slice(-4000));
    throw new Error(`the unmutated suite (${tests?.join(' ') ?? 'native'}) must pass first (failed: ${r.failed.join(', ') || 'build'})`);
  }
  if (!tests) base = r;
  console.log(`mutants: baseline ${tests?.join(' ') ?? 'native'} passes in ${r.seconds.toFixed(0)} s`);
}
base ??= { seconds: 0 };

const rows = [];
for (const m of chosen) {
  try {
    plant(m);
    const r = suite(m);
    const other = r.failed.filter((t) => !GOLDEN.test(t));
    const golden = r.failed.filter((t) => GOLDEN.test(t));
    const verdict = !r.built ? 'did not build' : r.timedOut ? 'caught (suite timed out)'
      : other.length ? 'caught' : golden.length ? 'golden hashes only' : 'not caught';
    rows.push({ ...m, verdict, other, golden, seconds: r.seconds });
    console.log(`mutants: ${m.n}. ${verdict} (${r.seconds.toFixed(0)} s): ${other.join(', ') || '-'}`);
  } finally {
    restore();
  }
}

const real = rows.filter((r) => !r.equivalent);
const caught = real.filter((r) => r.verdict.startsWith('caught')).length;
const table = rows.map((r) => `| ${r.n} | ${r.what} | \`${r.file}\` | ${r.verdict} | ${r.other.map((t) => `\`${t}\``).join('<br>') || '—'} | ${r.golden.length} |`).join('\n');
const md = `# Planted bugs (\`make mutants\`)

\`tools/mutants.mjs\` plants each bug below into the core, one at a time, runs the native suite
(\`cargo test --profile test-native --tests\`: release optimisation without LTO; unit and
integration tests, no doc-tests), or for a bug in js/ the node or browser test files it names,
and lists the tests
that failed. A bug that only the golden hashes catch counts as missed: they fail on any change
of output and are re-recorded whenever the stream changes on purpose.

Last run: ${new Date().toISOString().slice(0, 10)}, ${caught} of ${real.length} planted bugs caught by a test other than the golden hashes${rows.length < MUTANTS.length ? ` (a partial run: ${rows.map((r) => r.n).join(', ')})` : ''}. The unmutated suite took ${base.seconds.toFixed(0)} s (build included).

| # | planted bug | file | verdict | caught by (not golden) | golden tests failing |
| --- | --- | --- | --- | --- | --- |
${table}

## The reach of the crossing search

The search for an edge that a candidate edge \`p → c\` would cross starts from the midpoint \`m\`
of \`p → c\` and looks at the cells within a reach of \`m\`'s cell. The code uses 5, from the
bound \`|mb| < |pc|/2 + |ab| < 3r\` (\`b\` the crossed edge's child), which needs no spacing
argument. With the spacing rules it is below \`2r\`. Let X be the crossing point, \`t = |Xp|\`,
\`u = |Xc|\`, \`t ≤ u\` (else swap p and c), so \`L = t + u = |pc| < 2r\`. The points a and p are
at least \`r\` apart, so \`|aX| ≥ r − t\`, and \`|bX| = |ab| − |aX| < 2r − (r − t) = r + t\`. X is
\`L/2 − t\` from m. So \`|mb| ≤ |bX| + |Xm| < r + t + L/2 − t = r + L/2 < 2r\`, under
\`2√2 ≈ 2.83\` cells, and \`b\`'s cell is at most 3 cells from \`m\`'s on each axis. (A
hill-climbed random search over crossing configurations agrees: at most 1.998r.) So mutant 8
(reach 3) changes no answer: it is equivalent, not a bug, and surviving it is correct. Reach 2
is a bug, and \`sampler::tests::the_crossing_search_reaches_every_edge_the_spacing_rules_allow\`
catches it: it builds 20,000 crossing configurations favouring the far cases, and requires some
at 3 cells. The code keeps 5, the bound that needs no spacing argument; 3 would search 49 cells instead of
121 for every classic candidate with the crossing rule, with the same answers.
`;
writeFileSync('docs/mutants.md', md);
console.log(`mutants: ${caught} of ${real.length} caught by a test other than the golden hashes; docs/mutants.md written`);
process.exit(caught === real.length ? 0 : 1);
