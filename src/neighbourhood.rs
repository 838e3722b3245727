//! Neighbourhoods: the grid a [`Sampler`](crate::Sampler) tests its candidates against, and what
//! else the mode keeps. [`Fixed`] holds one radius (src/neighbourhood/fixed.rs), [`Variable`] a
//! radius field (src/neighbourhood/variable.rs). Each answers the one driver's questions
//! (src/driver.rs): the radius a point keeps, whether a candidate is free and where it goes,
//! the exact test, and its gap pass. Nothing here knows the sampler: a neighbourhood is given
//! the point store and the domain it needs.

mod dims;
mod fixed;
mod rings;
pub mod variable;

pub use dims::{BoxRadius, Dims, DimsOptions, DimsVariableOptions, Field, Uniform};
pub use fixed::Fixed;
pub use variable::{RadiusField, Raster, Variable, VariableOptions};

use crate::candidates::{self, Gen};
use crate::coords::Coords;
use crate::domain::{Domain, below};
use crate::error::SeedError;
use crate::points::Points;
use crate::scheme::dense::Behind;
use crate::step::Gap;
use crate::trace::Outcome;

mod sealed {
    pub trait Sealed {}
}

/// What a [`Sampler`](crate::Sampler)'s mode supplies: [`Fixed`] or [`Variable`] in the plane,
/// [`Dims`] in a box of any dimension. Sealed: its methods are the driver's questions, asked
/// through the sampler's own methods. The defaults are the plane's.
pub trait Neighbourhood: sealed::Sealed + Sized {
    /// A position: `(f64, f64)` in the plane, `[f64; D]` in `D` dimensions (src/coords.rs).
    #[doc(hidden)]
    type P: Coords;
    /// What a step works out once for its candidates (where its point is, what it gathered).
    #[doc(hidden)]
    type Probe;
    /// Whether the dense scheme keeps a heading per active point (the plane's walk,
    /// src/scheme/dense.rs); without, its candidates are a sphere's, afresh each pick
    /// (src/coords.rs, `Sphere`).
    #[doc(hidden)]
    const WALKS: bool = true;

    /// The radius a point placed at `at` keeps (in bounds).
    #[doc(hidden)]
    fn radius_at(&self, at: Self::P) -> f64;
    /// The radius of point `i`: its candidates lie in `[r, 2r)`.
    #[doc(hidden)]
    fn radius_of(&self, i: u32) -> f64;
    /// A step around the point at `p` begins; `dense`: its tries left and its parent's test.
    #[doc(hidden)]
    fn probe(
        &mut self,
        points: &Points,
        domain: &Domain,
        p: Self::P,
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
        p: Self::P,
        o: Self::P,
    ) -> Option<(Self::P, f64)>;
    /// The exact test of `at`, in bounds, against points `0..end`: too close to which
    /// point, crossing which edge (when `parent`, the position of a candidate's parent, is
    /// given), or accepted. The trace's and the seeds' test.
    #[doc(hidden)]
    fn exact(
        &self,
        points: &Points,
        domain: &Domain,
        at: Self::P,
        end: u32,
        parent: Option<Self::P>,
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
    fn gap(&mut self, points: &Points, domain: &Domain, rng: &mut Gen) -> Gap<Self::P>;
    /// Record point `index` at `at` with radius `r` (already in the store).
    #[doc(hidden)]
    fn insert(&mut self, at: Self::P, r: f64, index: u32);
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

    /// Whether `at` is in the domain's bounds (the plane's: `[0, width) × [0, height)`).
    #[doc(hidden)]
    #[inline(always)]
    fn in_bounds(&self, domain: &Domain, at: Self::P) -> bool {
        let (x, y) = at.plane();
        domain.in_bounds(x, y)
    }

    /// In bounds and inside the shape, if any: where a point may go.
    #[doc(hidden)]
    #[inline(always)]
    fn inside(&self, domain: &Domain, at: Self::P) -> bool {
        let (x, y) = at.plane();
        domain.inside(x, y)
    }

    /// The automatic first seed's spot: uniform over the domain (the plane's: `x`, then `y`).
    #[doc(hidden)]
    fn uniform(&self, domain: &Domain, rng: &mut Gen) -> Self::P {
        let (w, h) = (domain.width, domain.height);
        let x = below(candidates::unit(rng) * w, w);
        let y = below(candidates::unit(rng) * h, h);
        Self::P::from_plane((x, y))
    }

    /// The test of a point placed from outside a step at `at`: its radius, or why not.
    /// The exact test, once for every neighbourhood.
    #[doc(hidden)]
    fn admits(&self, points: &Points, domain: &Domain, at: Self::P) -> Result<f64, SeedError> {
        if !self.in_bounds(domain, at) {
            return Err(SeedError::OutOfBounds);
        }
        if !self.inside(domain, at) {
            return Err(SeedError::OutsideShape);
        }
        match self.exact(points, domain, at, u32::MAX, None) {
            Outcome::TooClose(j) => Err(SeedError::TooClose(j)),
            _ => Ok(self.radius_at(at)),
        }
    }
}

/// A neighbourhood of the plane ([`Fixed`], [`Variable`]): its grid (its columns and rows, and
/// the cells the nearest-point search reads: src/nearest.rs), which is the plane's.
pub trait Plane: Neighbourhood<P = (f64, f64)> {
    /// The grid as the nearest-point search reads it.
    #[doc(hidden)]
    type Cells: crate::nearest::Cells;
    #[doc(hidden)]
    fn cells(&self) -> &Self::Cells;
    /// Column and row of an in-bounds position.
    #[doc(hidden)]
    fn cell_of(&self, x: f64, y: f64) -> (usize, usize);
    #[doc(hidden)]
    fn grid_size(&self) -> (usize, usize) {
        use crate::nearest::Cells;
        (self.cells().cols(), self.cells().rows())
    }
    #[doc(hidden)]
    fn nearest(&self, points: &Points, domain: &Domain, x: f64, y: f64) -> Option<u32> {
        crate::nearest::nearest(self.cells(), points, domain, x, y)
    }
    /// A tile of the nearest-point map into `out`, rows `stride` apart (src/nearest/map.rs).
    #[doc(hidden)]
    fn nearest_tile(
        &self,
        points: &Points,
        domain: &Domain,
        tile: crate::nearest::Tile,
        out: &mut [u32],
        stride: usize,
    ) -> Result<(), crate::Error> {
        crate::nearest::tile(self.cells(), points, domain, tile, out, stride)
    }
}
