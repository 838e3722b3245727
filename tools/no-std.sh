#!/usr/bin/env bash
# `make test-crate`: the crate with `default-features = false` builds for a target that has no
# std at all (thumbv7em-none-eabihf: core and alloc only), serde included. Nightly's build-std
# compiles core and alloc from rust-src, so no target needs downloading; without nightly and
# rust-src this check is skipped with a message, as the fuzz smoke is.
set -euo pipefail
cd "$(dirname "$0")/.."
if ! rustup +nightly component list --installed 2>/dev/null | grep -q '^rust-src'; then
  echo "no-std: skipped (needs nightly with rust-src)"
  exit 0
fi
cargo +nightly check --lib --no-default-features --features serde --target thumbv7em-none-eabihf \
  -Zbuild-std=core,alloc --target-dir target/nostd --quiet
# And with every mode on (their code is compiled either way; a std-only float method slipped in).
cargo +nightly check --lib --no-default-features --features serde,wrap,variable,maximal,bands,shape \
  --target thumbv7em-none-eabihf -Zbuild-std=core,alloc --target-dir target/nostd --quiet
echo "no-std: builds for thumbv7em-none-eabihf (core + alloc, no std)"
