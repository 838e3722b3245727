#!/usr/bin/env bash
# Idempotent set-up for a fresh machine of the `rust` kind: installs only what is missing.
#   tools/setup.sh          everything `make demo` needs (wasm target, wasm-bindgen CLI for the
#                           wasm tests' runner, npm ci)
#   tools/setup.sh browser  also Chromium, for the browser tests and benches
set -euo pipefail
cd "$(dirname "$0")/.."
say() { printf 'setup: %s\n' "$*"; }

if ! rustup target list --installed | grep -qx wasm32-unknown-unknown; then
  say "adding the wasm32-unknown-unknown target"
  rustup target add wasm32-unknown-unknown
fi
for c in rustfmt clippy; do
  rustup component list --installed | grep -q "^$c" || rustup component add "$c"
done

# Smaller release wasm: nightly can rebuild std with panic=immediate-abort (no panic formatting
# machinery, about 4 KB gzipped less). Optional: without nightly, `make pkg` uses stable.
if rustup toolchain list | grep -q '^nightly' && ! rustup +nightly component list --installed | grep -q '^rust-src'; then
  say "adding rust-src to nightly (for the size-optimised wasm build)"
  rustup component add rust-src --toolchain nightly || say "no rust-src: make pkg will use stable"
fi

# The CLI must equal the wasm-bindgen crate in Cargo.lock (its schema version is checked).
want=$(awk '/^name = "wasm-bindgen"$/ { getline; gsub(/version = |"/, ""); print; exit }' Cargo.lock)
have=$(wasm-bindgen --version 2>/dev/null | awk '{ print $2 }' || true)
if [ "$have" != "$want" ]; then
  say "installing wasm-bindgen-cli $want (found '${have:-none}'; about 3 minutes)"
  cargo install wasm-bindgen-cli --version "$want"
fi

# node_modules matches package-lock.json when npm's own record of it is newer than the lock.
if [ ! -f node_modules/.package-lock.json ] || [ package-lock.json -nt node_modules/.package-lock.json ]; then
  say "npm ci"
  npm ci --no-audit --no-fund
fi

if [ "${1:-}" = browser ] && ! [ -x /usr/bin/chromium ]; then
  say "installing Debian's chromium"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq chromium >/dev/null
fi
say "ready"
