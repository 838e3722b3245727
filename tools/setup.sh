#!/usr/bin/env bash
# Idempotent set-up for a fresh machine of the `rust` kind: installs only what is missing.
#   tools/setup.sh          everything `make demo` needs: the Rust part and the node part
#   tools/setup.sh rust     the wasm target, rustfmt and clippy, nightly's rust-src, and the wasm
#                           tests' runner (wasm-bindgen-test-runner)
#   tools/setup.sh node     npm ci
#   tools/setup.sh browser  Chromium, for the browser tests and benches (alone: `make test` runs
#                           the three side by side)
set -euo pipefail
cd "$(dirname "$0")/.."
say() { printf 'setup: %s\n' "$*"; }

rust_part() {
if ! rustup target list --installed | grep -qx wasm32-unknown-unknown; then
  say "adding the wasm32-unknown-unknown target"
  rustup target add wasm32-unknown-unknown
fi
for c in rustfmt clippy; do
  rustup component list --installed | grep -q "^$c" || rustup component add "$c"
done

# Smaller release wasm: nightly can rebuild std with panic=immediate-abort (no panic formatting
# machinery: docs/performance.md, Size). Optional: without nightly, `make pkg` uses stable.
if rustup toolchain list | grep -q '^nightly' && ! rustup +nightly component list --installed | grep -q '^rust-src'; then
  say "adding rust-src to nightly (for the size-optimised wasm build)"
  rustup component add rust-src --toolchain nightly || say "no rust-src: make pkg will use stable"
fi

# The wasm tests' runner must equal the wasm-bindgen crate in Cargo.lock (its schema version is
# checked). Only the runner, and without TLS (the default feature, which builds aws-lc-rs from C
# to download browser drivers the node runner never needs): 150 crates, none of them C.
want=$(awk '/^name = "wasm-bindgen"$/ { getline; gsub(/version = |"/, ""); print; exit }' Cargo.lock)
have=$(wasm-bindgen-test-runner --version 2>/dev/null | awk '{ print $2 }' || true)
if [ "$have" != "$want" ]; then
  say "installing wasm-bindgen-test-runner $want (found '${have:-none}')"
  # Unoptimised: the runner only turns a test .wasm into JS for node, so its compile is most of
  # what it costs (docs/reliability.md, The test run, has both times).
  CARGO_PROFILE_RELEASE_OPT_LEVEL=0 CARGO_PROFILE_RELEASE_LTO=off CARGO_PROFILE_RELEASE_DEBUG=0 \
    CARGO_PROFILE_RELEASE_CODEGEN_UNITS=256 \
    cargo install wasm-bindgen-cli --version "$want" --no-default-features --bin wasm-bindgen-test-runner
fi
}

node_part() {
# node_modules matches package-lock.json when npm's own record of it is newer than the lock.
if [ ! -f node_modules/.package-lock.json ] || [ package-lock.json -nt node_modules/.package-lock.json ]; then
  say "npm ci"
  npm ci --no-audit --no-fund
fi
}

browser_part() {
if ! [ -x /usr/bin/chromium ]; then
  say "installing Debian's chromium"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq chromium >/dev/null
fi
}

case "${1:-all}" in
  all) rust_part; node_part ;;
  rust) rust_part ;;
  node) node_part ;;
  browser) browser_part ;;
  *) echo "setup: no part '$1' (all, rust, node, browser)"; exit 2 ;;
esac
say "ready"
