#!/usr/bin/env bash
# Run the `ops` fuzz target for N seconds. Needs nightly and cargo-fuzz; installs cargo-fuzz if
# nightly is there, and skips with a clear message where nightly is missing.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
if ! rustup toolchain list | grep -q '^nightly'; then
  echo "fuzz: SKIPPED - no nightly toolchain on this machine (cargo fuzz needs one)"
  exit 0
fi
command -v cargo-fuzz >/dev/null || cargo install cargo-fuzz
mkdir -p fuzz/corpus/ops
cargo +nightly fuzz run ops fuzz/corpus/ops -- -max_total_time="$seconds" -rss_limit_mb=2048 -max_len=4096 2>&1 |
  tee target/fuzz-last.log | grep -E "^#[0-9]+.*(DONE|pulse|NEW)|Done|ERROR|panicked" | tail -n 5
grep -q "Done [0-9]* runs" target/fuzz-last.log
