//! Neighbourhoods: the grid a [`Sampler`] tests its candidates against, and what else the mode
//! keeps. [`Fixed`] holds one radius (src/neighbourhood/fixed.rs), [`Variable`] a radius field
//! (src/neighbourhood/variable.rs). Each supplies the step and the exact test; everything else
//! is [`Sampler`]'s, written once.

mod fixed;
mod rings;
pub mod variable;

pub use fixed::Fixed;
pub use variable::{RadiusField, Raster, Variable, VariableOptions};

use crate::step::Step;
use crate::trace::Tracer;
use crate::{Sampler, SeedError};

mod sealed {
    pub trait Sealed {}
}

/// What a [`Sampler`]'s mode supplies: [`Fixed`] or [`Variable`]. Sealed: its methods are the
/// sampler's machinery, called through [`Sampler`]'s own methods.
pub trait Neighbourhood: sealed::Sealed + Sized {
    #[doc(hidden)]
    fn step(s: &mut Sampler<Self>) -> Step;
    #[doc(hidden)]
    fn step_traced<T: Tracer>(s: &mut Sampler<Self>, tracer: &mut T) -> Step;
    /// The exact test of a point placed from outside a step at `(x, y)` (in bounds): its
    /// radius, or the point it is too close to.
    #[doc(hidden)]
    fn admits(s: &Sampler<Self>, x: f64, y: f64) -> Result<f64, SeedError>;
    /// Record point `index` at `(x, y)` with radius `r` (already in the store).
    #[doc(hidden)]
    fn insert(&mut self, x: f64, y: f64, r: f64, index: u32);
    #[doc(hidden)]
    fn clear(&mut self);
    /// Bytes held (capacity).
    #[doc(hidden)]
    fn bytes(&self) -> usize;
    /// Whether the gap pass (if any) is over for a set of `points` points.
    #[doc(hidden)]
    fn gaps_over(&self, points: usize) -> bool;
    #[doc(hidden)]
    fn radius(&self) -> f64;
    #[doc(hidden)]
    fn max_radius(&self) -> f64;
    #[doc(hidden)]
    fn non_crossing(&self) -> bool;
    #[doc(hidden)]
    fn maximal(&self) -> bool;
    #[doc(hidden)]
    fn cell_size(&self) -> f64;
    #[doc(hidden)]
    fn grid_size(&self) -> (usize, usize);
    /// Column and row of an in-bounds position.
    #[doc(hidden)]
    fn cell_of(&self, x: f64, y: f64) -> (usize, usize);
    #[doc(hidden)]
    fn nearest(s: &Sampler<Self>, x: f64, y: f64) -> Option<u32>;
}
