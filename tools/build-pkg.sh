#!/usr/bin/env bash
# `make pkg`: the wasm in pkg/, which the JS sources in js/ import: the .wasm itself
# (poisson-tree/slim) and inlined in a module (poisson-tree).
#   release build (the binding is plain extern "C": src/wasm.rs) -> wasm-opt -O3.
# With nightly and rust-src (tools/setup.sh adds it), std is rebuilt with panic=immediate-abort:
# same code, no panic formatting machinery, ~4 KB gzipped smaller. Otherwise the stable build.
# The crate stays a plain rlib for its dependents; the cdylib is asked for here, on the command line.
set -euo pipefail
cd "$(dirname "$0")/.."
if rustup +nightly component list --installed 2>/dev/null | grep -q '^rust-src'; then
  echo "pkg: nightly build-std (panic=immediate-abort)"
  RUSTFLAGS="-C target-feature=+simd128 -Zunstable-options -Cpanic=immediate-abort" \
    cargo +nightly rustc --release --target wasm32-unknown-unknown --lib --crate-type cdylib --no-default-features --features std,small-alloc \
    -Zbuild-std=std,panic_abort --target-dir target/nightly
  cp target/nightly/wasm32-unknown-unknown/release/poisson_tree.wasm target/pkg.wasm
else
  echo "pkg: stable build"
  cargo rustc --release --target wasm32-unknown-unknown --lib --crate-type cdylib --no-default-features --features std,small-alloc
  cp target/wasm32-unknown-unknown/release/poisson_tree.wasm target/pkg.wasm
fi
rm -rf pkg
mkdir pkg
node node_modules/binaryen/bin/wasm-opt -O3 --enable-simd --enable-bulk-memory --enable-nontrapping-float-to-int \
  --enable-sign-ext --enable-mutable-globals --enable-reference-types --enable-multivalue \
  --strip-debug --strip-producers --strip-target-features target/pkg.wasm -o pkg/poisson_tree_bg.wasm
node tools/inline-wasm.mjs pkg/poisson_tree_bg.wasm pkg/poisson_tree_bytes.js
