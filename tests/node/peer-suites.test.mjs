// The peers' suites in tests/peer-suites/ are theirs, unchanged: every file is the one recorded
// in SHA256SUMS (and, where ../shared/peer-suites/ is beside the repository, the same bytes as
// there), and nothing was added to or left out of the two folders. tests/package runs them.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { createHash } from 'node:crypto';
import { existsSync, readdirSync, readFileSync, statSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = fileURLToPath(new URL('../peer-suites/', import.meta.url));
const shared = fileURLToPath(new URL('../../../shared/peer-suites/', import.meta.url));
const files = (dir, under = '') => readdirSync(join(dir, under)).flatMap((f) => {
  const rel = under ? `${under}/${f}` : f;
  return statSync(join(dir, rel)).isDirectory() ? files(dir, rel) : [rel];
});

test('tests/peer-suites/{pds,f2d} are byte for byte the files SHA256SUMS records, no more and no fewer', () => {
  const recorded = new Map(readFileSync(join(here, 'SHA256SUMS'), 'utf8').trim().split('\n').map((l) => {
    const [hash, file] = l.split(/ +/);
    return [file, hash];
  }));
  const vendored = ['pds', 'f2d'].flatMap((s) => files(here, s)).sort();
  assert.deepEqual(vendored, [...recorded.keys()].sort());
  for (const f of vendored) assert.equal(createHash('sha256').update(readFileSync(join(here, f))).digest('hex'), recorded.get(f), `${f} was changed`);
  // Both suites and their licences are there.
  for (const f of ['pds/LICENSE', 'pds/test/fixed-density.js', 'pds/test/variable-density.js', 'f2d/LICENSE', 'f2d/test/fixed-density.js']) assert.ok(recorded.has(f), f);
});

test('where ../shared/peer-suites/ exists, the vendored suites are its files', { skip: !existsSync(shared) && 'no ../shared/peer-suites beside the repository' }, () => {
  for (const s of ['pds', 'f2d']) {
    assert.deepEqual(files(here, s).sort(), files(shared, s).sort(), s);
    for (const f of files(shared, s)) assert.ok(readFileSync(join(here, f)).equals(readFileSync(join(shared, f))), `${f} differs from shared/`);
  }
});
