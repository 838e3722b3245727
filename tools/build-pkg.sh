#!/usr/bin/env bash
# `make pkg`: the wasm in pkg/, which the JS sources in js/ import: the .wasm itself
# (poisson-tree/slim) and inlined in a module (poisson-tree).
#   release build (the binding is plain extern "C": src/wasm.rs) -> wasm-opt -O3, run to a
#   fixed point (--converge: smaller than one pass, the same speed; docs/performance.md, Size).
# With nightly and rust-src (tools/setup.sh adds it), std is rebuilt with panic=immediate-abort:
# same code, no panic formatting machinery, kilobytes smaller (docs/performance.md, Size).
# Otherwise the stable build.
# The crate stays a plain rlib for its dependents; the cdylib is asked for here, on the command line.
set -euo pipefail
cd "$(dirname "$0")/.."
# Four builds of the same crate: with `wrap` (tileable sets) for the inlined `poisson-tree` entry;
# with `wrap`, `variable` (the variable radius), `maximal`, `shape` (polygons, masks) and `dims`
# (the 3-D box, `depth`) for `poisson-tree/variable`; with `wrap` and `dims` for
# `poisson-tree/pds` (poisson-disk-sampling in 2-D and 3-D); with none of them for
# `poisson-tree/slim`, whose .wasm is most of its budget (tools/size.mjs).
#   build FEATURES OUT: the optimised .wasm for those features at OUT.
build() {
  if rustup +nightly component list --installed 2>/dev/null | grep -q '^rust-src'; then
    echo "pkg: nightly build-std (panic=immediate-abort), features $1"
    RUSTFLAGS="-C target-feature=+simd128 -Zunstable-options -Cpanic=immediate-abort --cfg pt_size" \
      cargo +nightly rustc --release --target wasm32-unknown-unknown --lib --crate-type cdylib --no-default-features --features "$1" \
      -Zbuild-std=std,panic_abort --target-dir target/nightly
    cp target/nightly/wasm32-unknown-unknown/release/poisson_tree.wasm target/pkg.wasm
  else
    echo "pkg: stable build, features $1"
    cargo rustc --release --target wasm32-unknown-unknown --lib --crate-type cdylib --no-default-features --features "$1"
    cp target/wasm32-unknown-unknown/release/poisson_tree.wasm target/pkg.wasm
  fi
  node node_modules/binaryen/bin/wasm-opt -O3 --converge --enable-simd --enable-bulk-memory --enable-nontrapping-float-to-int \
    --enable-sign-ext --enable-mutable-globals --enable-reference-types --enable-multivalue \
    --strip-debug --strip-producers --strip-target-features target/pkg.wasm -o "$2"
}
# `tools/build-pkg.sh one FEATURES OUT`: just that build (tools/feature-sizes.sh).
if [ "${1:-}" = one ]; then
  build "$2" "$3"
  exit 0
fi
rm -rf pkg
mkdir pkg
build std,small-alloc,wrap,bands target/pkg-wrap.wasm
node tools/inline-wasm.mjs target/pkg-wrap.wasm pkg/poisson_tree_bytes.js
build std,small-alloc,wrap,variable,maximal,bands,shape,dims target/pkg-variable.wasm
node tools/inline-wasm.mjs target/pkg-variable.wasm pkg/poisson_tree_variable_bytes.js
build std,small-alloc,wrap,bands,dims target/pkg-pds.wasm
node tools/inline-wasm.mjs target/pkg-pds.wasm pkg/poisson_tree_pds_bytes.js
build std,small-alloc pkg/poisson_tree_bg.wasm
node tools/state-table.mjs
node tools/messages-table.mjs
