// One version for the crate and the npm package.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';

test('Cargo.toml and package.json share one version, and the changelog names it', () => {
  const read = (f) => readFileSync(new URL(`../../${f}`, import.meta.url), 'utf8');
  const cargo = read('Cargo.toml').match(/^version = "([^"]+)"/m)[1];
  const npm = JSON.parse(read('package.json')).version;
  assert.equal(cargo, npm);
  assert.match(read('CHANGELOG.md'), new RegExp(`## ${cargo.replaceAll('.', '\\.')}`));
});
