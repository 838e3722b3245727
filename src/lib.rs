//! Poisson-disc (blue-noise) sampling with Bridson's algorithm, one step at a time.
//!
//! Every point is at least `radius` from every other, yet the set stays random. The sampler
//! keeps each point's parent, so the accepted points form a spanning forest: draw each point
//! with a line from its parent and the sampler grows a visible tree.
//!
//! The whole set in one line ([`Options`] holds every setting, checked once at `build`):
//!
//! ```
//! let points: Vec<[f64; 2]> = poisson_tree::Options::new(640.0, 360.0, 8.0).seed(7).points()?;
//! # assert!(points.len() > 1000);
//! # Ok::<(), poisson_tree::Error>(())
//! ```
//!
//! Or one step at a time, with seeds, groups and the tree:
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
//! **Cargo features.** `std` (default; without it the crate is `no_std` + `alloc`), `getrandom`
//! (default: entropy for a sampler built without [`Options::seed`]; without it such a sampler
//! uses [`FIXED_SEED`], so it gives the same points every run), `wrap` (default:
//! [`Options::wrap`]; without it [`Error::WrapNotBuilt`]), `maximal` (default:
//! [`Options::maximal`]; without it [`Error::Maximal`]), `bands` (default: large grids in
//! vertical bands, faster on big canvases, the same points), `variable` (default: the wasm
//! binding's `radii`; [`Options::variable`] is always there), `serde` (`Serialize` and
//! `Deserialize` for [`Options`], [`Point`], [`Scheme`]), `small-alloc` (the wasm build's own
//! allocator; off for a library's users).
//!
//! A radius that varies over the domain is the same [`Sampler`] with another neighbourhood:
//! [`Options::variable`] (any `Fn(x, y) -> f64`) or [`Options::raster`] give a
//! `Sampler<Variable<F>>`, with every method above and [`Sampler::radii`]; the pair rule is in
//! the [`variable`] module.
//!
//! **Any dimension.** [`Options::depth`] (3-D) and [`DimsOptions`] (1 to 5 dimensions) give a
//! `Sampler<Dims<D>>`: the same one step, through the same driver, with positions `D` to a
//! point and [`PointD`] steps; seeds, groups, the tree, both schemes and `wrap`. A radius that
//! varies there is [`DimsOptions::variable`] (any `Fn([f64; D]) -> f64`, the plane's pair
//! rule): a `Sampler<Dims<D, Field<F>>>`, the same sampler with [`Sampler::radii`].
//!
//! ```
//! let mut s = poisson_tree::DimsOptions::new([30.0, 20.0, 10.0], 2.0).seed(4).build()?;
//! s.fill();
//! assert_eq!(s.positions().len(), 3 * s.len());
//! # Ok::<(), poisson_tree::Error>(())
//! ```

#![warn(missing_docs)]
// `make pkg`'s nightly build (`--cfg pt_size`): the cold code that lays out a shape is
// optimised for size, the step for speed.
#![cfg_attr(pt_size, feature(optimize_attribute))]
// Without `std` (a default feature) the crate is `no_std` + `alloc`, and its two float
// functions come from libm (`math`); `getrandom` (default) seeds unseeded samplers.
#![cfg_attr(not(feature = "std"), no_std)]

extern crate alloc;

// Layout (one idea a file; the data flows options → build → driver + neighbourhood → points):
// options (the settings and their checks), build (checked options into a sampler: the one
// reservation, then its parts), count (an exact count: a dense fill thinned to n), sampler (the one Sampler type: every method, once), driver (the
// one step for every neighbourhood, its trace by replay, and the state it drives), step (Step,
// Point, the loops around the step), points (the one point store), domain (bounds, torus
// folding, Oler's bound; its shape), shape (domains of any shape: the cell table, pieces, the
// outline's test), memory (the one up-front reservation), nearest (the one nearest-point
// search), neighbourhood/ (the driver's questions; fixed.rs: one radius; variable.rs: a radius
// field; variable/maximal.rs: its maximal pass under the pair rule; rings.rs: its search order;
// dims.rs: a box of D dimensions; dims/field.rs: a radius field there), maximal (the fixed
// radius's gap pass: a function of the grid, the points and the domain), grid/ (the r/√2 grid, its lanes, bands and exactness),
// frontier (the active list and dense headings), candidates + scheme/ (classic annulus and dense
// Roberts candidates, the random numbers), coords (a position in the plane or in D dimensions:
// what the driver does with one, the shell and the sphere's candidates), trace (what a step
// did), geometry, math, error; heap
// (the wasm allocator) and wasm/ (wasm32 only: mod.rs, the one module that knows about
// JavaScript; state.rs, the state block JS reads). No import cycle (`node tools/cycles.mjs`).
mod build;
mod candidates;
mod coords;
mod count;
mod domain;
mod driver;
mod error;
mod frontier;
mod geometry;
mod grid;
#[cfg(any(test, all(target_arch = "wasm32", feature = "small-alloc")))]
mod heap;
mod math;
mod maximal;
mod memory;
mod nearest;
mod neighbourhood;
mod options;
mod points;
mod sampler;
mod scheme;
#[cfg_attr(not(feature = "shape"), allow(dead_code))]
mod shape;
mod step;
mod trace;
#[cfg(target_arch = "wasm32")]
pub mod wasm;

pub use candidates::{DENSE_EPSILON, DefaultRng, Scheme};
pub use coords::PointD;
pub use error::{Error, SeedError};
pub use geometry::segments_cross;
pub use grid::{CELL_LIMIT, MAX_CELLS};
pub use neighbourhood::{
    BoxRadius, Dims, DimsOptions, DimsVariableOptions, Field, Fixed, Neighbourhood, Plane,
    RadiusField, Raster, Uniform, Variable, VariableOptions, variable,
};
pub use options::{FIXED_SEED, MAX_RADIUS, MAX_TRIES, MIN_RADIUS, Options};
/// The `rand` this crate uses: its `Rng` trait is what [`Options::build_from_rng`] takes.
pub use rand;
pub use sampler::Sampler;
pub use shape::Shape;
pub use step::{NO_PARENT, Point, Step};
pub use trace::{NoTrace, Outcome, Trace, Tracer, Tried};

/// The sampler a radius field builds: [`Sampler`] with the [`Variable`] neighbourhood.
pub type VariableSampler<F> = Sampler<Variable<F>>;

/// The README's Rust examples, compiled and run as doc-tests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;
