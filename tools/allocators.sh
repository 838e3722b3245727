#!/usr/bin/env bash
# `tools/allocators.sh`: the slim .wasm (std only, no wrap/bands/variable) built with each
# allocator, for tools/fragmentation.mjs's table: src/heap.rs (`small-alloc`, what ships),
# talc (the crate, its documented wasm setup) and std's dlmalloc (neither). A scratch copy of
# the crate in target/allocators/ gets talc as a dependency and its global allocator; the
# repository's files are not touched. Writes target/allocators/{heap,talc,dlmalloc}.wasm
# (wasm-opt -O3, as tools/build-pkg.sh), then runs the table.
set -euo pipefail
cd "$(dirname "$0")/.."
out=target/allocators
rm -rf "$out/crate"
mkdir -p "$out/crate"
cp -r Cargo.toml Cargo.lock README.md src benches "$out/crate/"
cat >> "$out/crate/Cargo.toml" <<'TOML'

[target.'cfg(target_arch = "wasm32")'.dependencies.talc]
version = "5"
optional = true
TOML
sed -i 's/^small-alloc = \[\]$/small-alloc = []\ntalc = ["dep:talc"]/' "$out/crate/Cargo.toml"
cat >> "$out/crate/src/lib.rs" <<'RS'

#[cfg(all(feature = "talc", target_arch = "wasm32", not(target_feature = "atomics")))]
#[global_allocator]
static TALC: talc::wasm::WasmDynamicTalc = talc::wasm::new_wasm_dynamic_allocator();
RS
for a in heap:std,small-alloc talc:std,talc dlmalloc:std; do
  name=${a%%:*} features=${a#*:}
  (cd "$out/crate" && cargo rustc --release --target wasm32-unknown-unknown --lib --crate-type cdylib \
    --no-default-features --features "$features" --target-dir ../target)
  node node_modules/binaryen/bin/wasm-opt -O3 --converge --enable-bulk-memory --enable-nontrapping-float-to-int \
    --enable-sign-ext --enable-mutable-globals --enable-reference-types --enable-multivalue \
    --strip-debug --strip-producers --strip-target-features "$out/target/wasm32-unknown-unknown/release/poisson_tree.wasm" -o "$out/$name.wasm"
done
node tools/fragmentation.mjs --allocators "$out"
