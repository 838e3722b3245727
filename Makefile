# poisson-tree. The two commands: `make demo` and `make test`; both set up what is missing.
SHELL := bash
.SHELLFLAGS := -euo pipefail -c
.DEFAULT_GOAL := help
WASM := target/wasm32-unknown-unknown/release/poisson_tree.wasm
WASM_OPT := node_modules/binaryen/bin/wasm-opt
PORT ?= 8080
FUZZ_SECONDS ?= 1800

.PHONY: help setup setup-browser pkg package demo test test-native test-wasm test-node test-browser test-package test-crate lint bench size picture

help:
	@echo "make demo   build the wasm package and serve the widgets on http://127.0.0.1:$(PORT)/"
	@echo "make test   every test: fmt, clippy, native, wasm (node), node and browser tests"
	@echo "make pkg | package | bench | size | picture"

setup:
	@tools/setup.sh

setup-browser:
	@tools/setup.sh browser

# Release build -> wasm-bindgen --target web -> wasm-opt -O3 (binaryen from npm). With nightly and
# rust-src (tools/setup.sh adds it), std is rebuilt with panic=immediate-abort: same code, no panic
# formatting machinery, ~4 KB gzipped smaller. Otherwise the stable build.
pkg: setup
	@if rustup +nightly component list --installed 2>/dev/null | grep -q '^rust-src'; then \
	  echo "pkg: nightly build-std (panic=immediate-abort)"; \
	  RUSTFLAGS="-C target-feature=+simd128 -Zunstable-options -Cpanic=immediate-abort" \
	    cargo +nightly build --release --target wasm32-unknown-unknown --lib \
	    -Zbuild-std=std,panic_abort --target-dir target/nightly; \
	  cp target/nightly/wasm32-unknown-unknown/release/poisson_tree.wasm target/pkg.wasm; \
	else \
	  echo "pkg: stable build"; \
	  cargo build --release --target wasm32-unknown-unknown --lib; \
	  cp $(WASM) target/pkg.wasm; \
	fi
	wasm-bindgen --target web --out-dir pkg --out-name poisson_tree target/pkg.wasm
	node $(WASM_OPT) -O3 --enable-simd --enable-bulk-memory --enable-nontrapping-float-to-int \
	  --enable-sign-ext --enable-mutable-globals --enable-reference-types --enable-multivalue \
	  pkg/poisson_tree_bg.wasm -o pkg/poisson_tree_bg.wasm
	# Minify the glue (the docs stay in poisson_tree.d.ts): about 5.2 -> 2.5 KB gzipped.
	node node_modules/terser/bin/terser pkg/poisson_tree.js --module --compress --mangle -o pkg/poisson_tree.js

# The npm package: dist/ staged, then npm pack -> poisson-tree-<version>.tgz.
package: pkg
	rm -f poisson-tree-*.tgz
	node tools/package.mjs

demo: pkg
	node tools/serve.mjs --port $(PORT)

lint: setup
	cargo fmt --check
	cargo clippy --all-targets -- -D warnings
	cargo clippy --target wasm32-unknown-unknown --lib --test web -- -D warnings

test-native: setup
	cargo test --release

test-wasm: setup
	cargo test --target wasm32-unknown-unknown --test web

test-node: pkg
	node --test tests/node/

test-browser: pkg setup-browser
	node --test --test-concurrency=1 tests/browser/

test-package: package setup-browser
	node --test --test-concurrency=1 tests/package/

# crates.io readiness: docs build without warnings; the packaged crate builds on its own.
test-crate: setup
	RUSTDOCFLAGS="-D warnings" cargo doc --no-deps
	cargo publish --dry-run --allow-dirty

test: lint test-native test-wasm test-node test-browser test-package test-crate fuzz-smoke

bench: pkg setup-browser
	node bench/node.mjs
	cargo bench --bench native
	node bench/hero.mjs

size: package
	@node tools/size.mjs

picture: pkg setup-browser
	node tools/screenshot.mjs docs/hero.png

# Fuzzing (nightly): `make fuzz FUZZ_SECONDS=1800`; make test runs a 60 s smoke of it.
fuzz: setup
	@tools/fuzz.sh $(FUZZ_SECONDS)

fuzz-smoke: setup
	@tools/fuzz.sh 60
