//! Poisson-disc (blue-noise) sampling with Bridson's algorithm, one step at a time.
//!
//! Every point is at least `radius` from every other, yet the set stays random. The sampler
//! keeps each point's parent, so the accepted points form a spanning forest: draw each point
//! with a line from its parent and the sampler grows a visible tree.
//!
//! ```
//! use poisson_tree::{Options, Step};
//!
//! let mut sampler = Options::new(640.0, 360.0, 8.0).seed(7).build()?;
//! sampler.add_seed(320.0, 180.0, 1)?; // a seed in group 1; children inherit the group
//! loop {
//!     match sampler.step() {
//!         Step::Accepted(p) => assert_eq!(p.group, 1), // draw parent → p here
//!         Step::Retired(_) => {}                      // an active point gave up
//!         Step::Done => break,                        // saturated
//!         _ => {}                                     // Step may grow (non_exhaustive)
//!     }
//! }
//! assert!(sampler.len() > 1000);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! The step is the primitive; [`Sampler::step_points`], [`Sampler::step_iterations`],
//! [`Sampler::fill`] and the [`Iterator`] impl wrap it. State is exposed as flat arrays
//! ([`Sampler::positions`], [`Sampler::parents`], [`Sampler::groups`], [`Sampler::active`]).
//!
//! Layout: `options` (the builder and its checks), `sampler` (step, seeds), `grid` (the `r/√2` background grid),
//! `variable` (a radius that varies over the domain), `candidates` (classic annulus and dense Roberts schemes, the random numbers), `trace` (what a
//! step did, for the explainer), `geometry`, `error`; `wasm` (wasm32 only) is the one module
//! that knows about JavaScript.

#![warn(missing_docs)]
// Without `std` (a default feature) the crate is `no_std` + `alloc`, and its two float
// functions come from libm (`math`); `getrandom` (default) seeds unseeded samplers.
#![cfg_attr(not(feature = "std"), no_std)]

extern crate alloc;

mod candidates;
mod error;
mod frontier;
mod geometry;
mod grid;
#[cfg(any(test, all(target_arch = "wasm32", feature = "small-alloc")))]
mod heap;
mod math;
mod maximal;
mod options;
mod sampler;
mod scheme;
mod trace;
pub mod variable;
#[cfg(target_arch = "wasm32")]
pub mod wasm;

pub use candidates::{DENSE_EPSILON, DefaultRng, Scheme};
pub use error::{Error, SeedError};
pub use geometry::segments_cross;
pub use grid::{CELL_LIMIT, MAX_CELLS};
pub use options::{FIXED_SEED, MAX_RADIUS, MAX_TRIES, MIN_RADIUS, Options};
/// The `rand` this crate uses: its `Rng` trait is what [`Options::build_from_rng`] takes.
pub use rand;
pub use sampler::{NO_PARENT, Point, Sampler, Step};
pub use trace::{NoTrace, Outcome, Trace, Tracer, Tried};
pub use variable::{RadiusField, Raster, VariableOptions, VariableSampler};

/// The README's Rust examples, compiled and run as doc-tests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;
