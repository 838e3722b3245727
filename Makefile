# poisson-tree. The two commands: `make demo` and `make test`; both set up what is missing.
SHELL := bash
.SHELLFLAGS := -euo pipefail -c
.DEFAULT_GOAL := help
WASM := target/wasm32-unknown-unknown/release/poisson_tree.wasm
WASM_OPT := node_modules/binaryen/bin/wasm-opt
PORT ?= 8080
FUZZ_SECONDS ?= 1800

.PHONY: help setup setup-rust setup-node setup-browser pkg package demo test test-slow test-native test-wasm test-node test-browser test-package test-crate lint bench size picture mutants msrv fuzz fuzz-smoke soak

help:
	@echo "make demo   build the wasm package and serve the widgets on http://127.0.0.1:$(PORT)/"
	@echo "make test   every test: fmt, clippy, native, wasm (node), node, browser, package and crate tests (phases timed)"
	@echo "make test-slow   the long runs: the fuzz smoke, the MSRV build (CI runs it after make test)"
	@echo "make pkg | package | bench | size | picture | mutants"

setup:
	@tools/setup.sh

# The three parts of the set-up, which `make test` runs side by side (tools/setup.sh says each).
setup-rust:
	@tools/setup.sh rust
setup-node:
	@tools/setup.sh node
setup-browser:
	@tools/setup.sh browser

# The wasm, its glue and its inlined copy in pkg/ (tools/build-pkg.sh says how): built once, and
# again only when a source it is built from changed (so every phase of a run shares one build).
PKG_SOURCES := $(shell find src -name '*.rs') Cargo.toml Cargo.lock .cargo/config.toml tools/build-pkg.sh tools/inline-wasm.mjs tools/state-table.mjs tools/messages-table.mjs
pkg: setup pkg/.built
pkg/.built: $(PKG_SOURCES)
	@tools/build-pkg.sh
	@touch $@

# The npm package: dist/ staged, then npm pack -> poisson-tree-<version>.tgz; once a run, as pkg.
PACKAGE_SOURCES := $(shell find js -type f) tools/package.mjs package.json LICENSE
package: pkg dist/.packed
dist/.packed: pkg/.built $(PACKAGE_SOURCES)
	rm -f poisson-tree-*.tgz
	node tools/package.mjs
	@touch $@

demo: pkg
	node tools/serve.mjs --port $(PORT)

lint: setup
	cargo fmt --check
	node tools/cycles.mjs
	cargo clippy --all-targets -- -D warnings
	cargo clippy --target wasm32-unknown-unknown --lib --test web --no-default-features --features std,small-alloc,wrap,variable,maximal,shape,dims -- -D warnings

test-native: setup
	cargo test --profile test-native --features serde

# Without `bands`: the plain grid in wasm (as poisson-tree/slim ships it); tests/node checks the
# banded wasm of poisson-tree against the large grid's golden hash.
test-wasm: setup
	cargo test --target wasm32-unknown-unknown --test web --no-default-features --features std,small-alloc,wrap,variable,maximal,shape,dims

test-node: pkg
	node --test tests/node/

# One Chromium and one server for each suite (tests/browser/run.mjs), every file connected to it.
# The browser suite's files run two at a time: they wait on frames and timers more than they
# compute (about half a core each), so two share the two cores without racing.
test-browser: pkg setup-browser
	node tests/browser/run.mjs --test-concurrency=2 tests/browser/

test-package: package setup-browser
	node tests/browser/run.mjs --test-concurrency=1 tests/package/

# crates.io readiness: docs build without warnings; the packaged crate builds on its own, with
# no std, and on the Rust it declares (rust-version).
test-crate: setup
	RUSTDOCFLAGS="-D warnings" cargo doc --no-deps
	cargo publish --dry-run --allow-dirty
	@tools/no-std.sh

# Every test, in timed phases (tools/phases.sh): the set-up's three parts side by side; the
# wasm builds beside the lint (each about 1.3 cores alone); the suites that compute (cargo's,
# node's and the tarball's) together; the browser suite alone, since beside the native tests'
# compile its frame-timed tests raced (three different ones failed in three runs); and the two
# short cargo ones together at the end.
test:
	@tools/phases.sh "setup-rust setup-node setup-browser" "package lint" "test-node test-native test-package" "test-browser" "test-wasm test-crate"

# The long runs, which CI also runs (after make test): the fuzz smoke, the declared MSRV and the
# soak at 10x the counts.
test-slow:
	@tools/phases.sh "setup-rust setup-node" "package" "fuzz-smoke" "msrv" "soak"

# The declared rust-version (Cargo.toml): the lib builds on it (tools/msrv.sh fetches it once).
msrv: setup-rust
	@tools/msrv.sh

# The soak, at 10× `make test`'s counts (issue 34): the invariant sweep (the property tests),
# the allocator's random churn, and the bad-input matrix through every entry; each says how many
# cases it ran. Not part of `make test` (minutes).
SOAK := 10
soak: pkg
	POISSON_TREE_SOAK=$(SOAK) cargo test --profile test-native --test native -- --nocapture \
	  invariants_hold the_pair_rule_holds_for a_3x3_tiling_keeps_the_pair_rule a_maximal_set_leaves_no_gap
	POISSON_TREE_SOAK=$(SOAK) cargo test --profile test-native --lib heap::tests -- --nocapture
	node tools/soak.mjs --times $(SOAK)

bench: pkg setup-browser
	node bench/node.mjs
	node bench/matrix.mjs
	node bench/variable.mjs
	cargo bench --bench native
	node bench/hero.mjs
	node bench/pace.mjs
	node bench/figures.mjs
	node bench/floor.mjs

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
