#!/usr/bin/env bash
# What each Cargo feature costs the shipped .wasm: the release build of tools/build-pkg.sh (same
# flags, wasm-opt) for each feature set, gzipped -9. docs/performance.md (Size) has the table.
set -euo pipefail
cd "$(dirname "$0")/.."
base=std,small-alloc
mkdir -p target/sizes
gz() { node -e "console.log(require('zlib').gzipSync(require('fs').readFileSync('$1'), { level: 9 }).length)"; }
printf '%-44s %8s %8s\n' features bytes gzipped
for extra in "" ",wrap" ",bands" ",maximal" ",variable" ",shape" ",maximal,shape" ",wrap,bands" ",wrap,variable,maximal,bands" ",wrap,variable,maximal,bands,shape"; do
  f="$base$extra"
  out="target/sizes/${f//,/-}.wasm"
  tools/build-pkg.sh one "$f" "$out" >/dev/null 2>&1
  printf '%-44s %8d %8d\n' "$f" "$(stat -c %s "$out")" "$(gz "$out")"
done
