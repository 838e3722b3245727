# poisson-tree. The two commands: `make demo` and `make test`; both set up what is missing.
SHELL := bash
.SHELLFLAGS := -euo pipefail -c
.DEFAULT_GOAL := help
WASM := target/wasm32-unknown-unknown/release/poisson_tree.wasm
WASM_OPT := node_modules/binaryen/bin/wasm-opt
PORT ?= 8080
FUZZ_SECONDS ?= 1800

.PHONY: help setup setup-browser pkg demo test test-native test-wasm test-node test-browser lint bench size picture

help:
	@echo "make demo   build the wasm package and serve the widgets on http://127.0.0.1:$(PORT)/"
	@echo "make test   every test: fmt, clippy, native, wasm (node), node and browser tests"
	@echo "make pkg | bench | size | picture"

setup:
	@tools/setup.sh

setup-browser:
	@tools/setup.sh browser

# Release build -> wasm-bindgen --target web -> wasm-opt -O3 (binaryen from npm).
pkg: setup
	cargo build --release --target wasm32-unknown-unknown --lib
	wasm-bindgen --target web --out-dir pkg --out-name poisson_tree $(WASM)
	node $(WASM_OPT) -O3 --enable-simd --enable-bulk-memory --enable-nontrapping-float-to-int \
	  --enable-sign-ext --enable-mutable-globals --enable-reference-types --enable-multivalue \
	  pkg/poisson_tree_bg.wasm -o pkg/poisson_tree_bg.wasm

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

test: lint test-native test-wasm test-node test-browser

bench: pkg setup-browser
	node bench/node.mjs
	cargo bench --bench native

size: pkg
	@node tools/size.mjs

picture: pkg setup-browser
	node tools/screenshot.mjs docs/hero.png
