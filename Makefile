# poisson-tree. The two commands: `make demo` and `make test`; both set up what is missing.
SHELL := bash
.SHELLFLAGS := -euo pipefail -c
.DEFAULT_GOAL := help
WASM := target/wasm32-unknown-unknown/release/poisson_tree.wasm
WASM_OPT := node_modules/binaryen/bin/wasm-opt
PORT ?= 8080
FUZZ_SECONDS ?= 1800

.PHONY: help setup setup-browser pkg package demo test test-native test-wasm test-node test-browser test-package test-crate lint bench size picture mutants

help:
	@echo "make demo   build the wasm package and serve the widgets on http://127.0.0.1:$(PORT)/"
	@echo "make test   every test: fmt, clippy, native, wasm (node), node and browser tests"
	@echo "make pkg | package | bench | size | picture | mutants"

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
	    cargo +nightly rustc --release --target wasm32-unknown-unknown --lib --crate-type cdylib --features small-alloc \
	    -Zbuild-std=std,panic_abort --target-dir target/nightly; \
	  cp target/nightly/wasm32-unknown-unknown/release/poisson_tree.wasm target/pkg.wasm; \
	else \
	  echo "pkg: stable build"; \
	  cargo rustc --release --target wasm32-unknown-unknown --lib --crate-type cdylib --features small-alloc; \
	  cp $(WASM) target/pkg.wasm; \
	fi
	rm -rf pkg
	wasm-bindgen --target web --out-dir pkg --out-name poisson_tree_raw target/pkg.wasm
	# One name for the .wasm (the glue's default URL follows), none for its internal typings.
	mv pkg/poisson_tree_raw_bg.wasm pkg/poisson_tree_bg.wasm
	sed -i 's/poisson_tree_raw_bg\.wasm/poisson_tree_bg.wasm/' pkg/poisson_tree_raw.js
	rm -f pkg/poisson_tree_raw_bg.wasm.d.ts
	node $(WASM_OPT) -O3 --enable-simd --enable-bulk-memory --enable-nontrapping-float-to-int \
	  --enable-sign-ext --enable-mutable-globals --enable-reference-types --enable-multivalue \
	  --strip-producers --strip-target-features pkg/poisson_tree_bg.wasm -o pkg/poisson_tree_bg.wasm
	# The public module (argument checks, typed-array views) beside the wasm-bindgen glue, both
	# minified; the docs stay in poisson_tree.d.ts.
	node node_modules/terser/bin/terser pkg/poisson_tree_raw.js --module --compress --mangle -o pkg/poisson_tree_raw.js
	node node_modules/terser/bin/terser src/js/poisson_tree.js --module --compress --mangle -o pkg/poisson_tree.js
	cp src/js/poisson_tree.d.ts pkg/poisson_tree.d.ts

# The npm package: dist/ staged, then npm pack -> poisson-tree-<version>.tgz.
package: pkg
	rm -f poisson-tree-*.tgz
	node tools/package.mjs

demo: pkg
	node tools/serve.mjs --port $(PORT)

lint: setup
	cargo fmt --check
	cargo clippy --all-targets -- -D warnings
	cargo clippy --target wasm32-unknown-unknown --lib --test web --features small-alloc -- -D warnings

test-native: setup
	cargo test --profile test-native

test-wasm: setup
	cargo test --target wasm32-unknown-unknown --test web --features small-alloc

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

# Planted bugs: how many the native suite catches, and by which test (about a minute each; not
# part of `make test`). Writes docs/mutants.md.
mutants: setup
	node tools/mutants.mjs

# Fuzzing (nightly): `make fuzz FUZZ_SECONDS=1800`; make test runs a 60 s smoke of it.
fuzz: setup
	@tools/fuzz.sh $(FUZZ_SECONDS)

fuzz-smoke: setup
	@tools/fuzz.sh 60
