//! The native integration tests: one file a concern, one binary (one compile and one link, and
//! their tests run side by side; as twenty binaries they linked one after another and each
//! ran its slowest test alone). The shared `validate()` is tests/common.
#[path = "../common/mod.rs"]
mod common;

mod annulus;
mod bounds;
mod closeness;
mod count;
mod crossing_oracle;
mod determinism;
mod dims;
mod dims_variable;
mod errors;
mod features;
mod iterations;
mod maximal;
mod maximal_variable;
mod nearest;
mod non_crossing;
mod props;
mod regressions;
mod resize;
mod scale;
mod schedule;
mod seeds;
mod shape;
mod trace_reasons;
mod variable;
mod wrap;
