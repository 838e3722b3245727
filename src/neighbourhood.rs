//! Neighbourhoods: the grid a [`Sampler`](crate::Sampler) tests its candidates against, and what
//! else the mode keeps. [`Fixed`] holds one radius (src/neighbourhood/fixed.rs), [`Variable`] a
//! radius field (src/neighbourhood/variable.rs). Each answers the one driver's questions
//! (src/driver.rs): the radius a point keeps, whether a candidate is free and where it goes,
//! the exact test, and its gap pass. Nothing here knows the sampler: a neighbourhood is given
//! the point store and the domain it needs.

mod fixed;
mod rings;
pub mod variable;

pub use fixed::Fixed;
pub use variable::{RadiusField, Raster, Variable, VariableOptions};

use crate::candidates::Gen;
use crate::domain::Domain;
use crate::error::SeedError;
use crate::points::Points;
use crate::scheme::dense::Behind;
use crate::step::Gap;
use crate::trace::Outcome;

mod sealed {
    pub trait Sealed {}
}

/// What a [`Sampler`](crate::Sampler)'s mode supplies: [`Fixed`] or [`Variable`]. Sealed: its
/// methods are the driver's questions, asked through the sampler's own methods.
pub trait Neighbourhood: sealed::Sealed + Sized {
    /// What a step works out once for its candidates (where its point is, what it gathered).
    #[doc(hidden)]
    type Probe;

    /// The radius a point placed at `(x, y)` keeps (in bounds).
    #[doc(hidden)]
    fn radius_at(&self, x: f64, y: f64) -> f64;
    /// The radius of point `i`: its candidates lie in `[r, 2r)`.
    #[doc(hidden)]
    fn radius_of(&self, i: u32) -> f64;
    /// A step around the point at `p` begins; `dense`: its tries left and its parent's test.
    #[doc(hidden)]
    fn probe(
        &mut self,
        points: &Points,
        domain: &Domain,
        p: (f64, f64),
        dense: Option<(u32, Behind)>,
    ) -> Self::Probe;
    /// The fast test of the candidate at offset `o` from `p`: where it goes (in the domain) and
    /// its radius, or `None`. The same answer as [`exact`](Neighbourhood::exact), faster.
    #[doc(hidden)]
    fn fits<const DENSE: bool>(
        &self,
        probe: &Self::Probe,
        points: &Points,
        domain: &Domain,
        p: (f64, f64),
        o: (f64, f64),
    ) -> Option<(f64, f64, f64)>;
    /// The exact test of `(x, y)`, in bounds, against points `0..end`: too close to which
    /// point, crossing which edge (when `parent`, the position of a candidate's parent, is
    /// given), or accepted. The trace's and the seeds' test.
    #[doc(hidden)]
    fn exact(
        &self,
        points: &Points,
        domain: &Domain,
        at: (f64, f64),
        end: u32,
        parent: Option<(f64, f64)>,
    ) -> Outcome;
    /// The next step will grow point `q` (an early pick): fetch what it will read.
    #[doc(hidden)]
    #[inline(always)]
    fn early(&mut self, _points: &Points, _q: u32) {}
    /// Whether a gap pass runs once nothing is active.
    #[doc(hidden)]
    fn gap_pass(&self) -> bool;
    /// One step of the gap pass.
    #[doc(hidden)]
    fn gap(&mut self, points: &Points, domain: &Domain, rng: &mut Gen) -> Gap;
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
    fn nearest(&self, points: &Points, domain: &Domain, x: f64, y: f64) -> Option<u32>;

    /// The test of a point placed from outside a step at `(x, y)`: its radius, or why not.
    /// The exact test, once for every neighbourhood.
    #[doc(hidden)]
    fn admits(&self, points: &Points, domain: &Domain, x: f64, y: f64) -> Result<f64, SeedError> {
        if !domain.in_bounds(x, y) {
            return Err(SeedError::OutOfBounds);
        }
        if !domain.inside(x, y) {
            return Err(SeedError::OutsideShape);
        }
        match self.exact(points, domain, (x, y), u32::MAX, None) {
            Outcome::TooClose(j) => Err(SeedError::TooClose(j)),
            _ => Ok(self.radius_at(x, y)),
        }
    }
}
