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
log="target/fuzz-${seconds}s-$$.log"
mkdir -p target
cargo +nightly fuzz run ops fuzz/corpus/ops -- -max_total_time="$seconds" -rss_limit_mb=2048 -max_len=4096 >"$log" 2>&1 || true
# A target that does not build prints nothing the grep below knows: show the log's end instead.
grep -aE "^#[0-9]+.*(DONE|pulse)|Done [0-9]+ runs|ERROR|panicked|Slowest unit" "$log" | tail -n 5 || tail -n 30 "$log"
echo "fuzz: full log in $log"
# A crash (panic, sanitizer report) fails the run; so does a run that never finished.
! grep -aqE "panicked|ERROR: (libFuzzer|AddressSanitizer)" "$log" && grep -aq "Done [0-9]* runs" "$log"
