#!/usr/bin/env bash
# `make test-crate`: the crate builds on the Rust it declares (Cargo.toml's `rust-version`), as a
# project that depends on it builds it: the lib with its default features, with none (no_std +
# alloc) and with all. The toolchain is fetched once (minimal profile: 496 MB on disk); where it
# cannot be fetched, the check is skipped with a message, as the fuzz smoke is.
set -euo pipefail
cd "$(dirname "$0")/.."
msrv=$(sed -n 's/^rust-version = "\(.*\)"$/\1/p' Cargo.toml)
[ -n "$msrv" ] || { echo "msrv: Cargo.toml declares no rust-version"; exit 1; }
if ! rustup run "$msrv" rustc --version >/dev/null 2>&1; then
  if ! rustup toolchain install "$msrv" --profile minimal >/dev/null 2>&1; then
    echo "msrv: skipped (Rust $msrv could not be installed here)"
    exit 0
  fi
fi
for features in "" "--no-default-features" "--all-features"; do
  # Each its own target dir: a feature change would otherwise rebuild the others' artefacts.
  cargo +"$msrv" check --lib --quiet $features --target-dir "target/msrv${features:+-${features#--}}"
done
echo "msrv: the lib builds on Rust $(rustup run "$msrv" rustc --version | cut -d' ' -f2) (default, no default and all features)"
