//! The domain: `[0, width) × [0, height)`, or the torus on it (`wrap`), or a shape inside it
//! (src/shape.rs). Bounds, folding a position back into it, and the most points it can hold.

#[cfg(feature = "shape")]
use alloc::boxed::Box;

use crate::math;
use crate::shape::Region;

#[derive(Clone)]
#[doc(hidden)]
pub struct Domain {
    pub(crate) width: f64,
    pub(crate) height: f64,
    /// The domain is a torus (see [`Options::wrap`](crate::Options::wrap)).
    pub(crate) wrap: bool,
    /// The shape it holds, if any ([`Options::build_within`](crate::Options::build_within)).
    /// Only with the `shape` feature: without it a sampler holds no shape to drop.
    #[cfg(feature = "shape")]
    pub(crate) region: Option<Box<Region>>,
}

pub(crate) use crate::math::below;

/// `v` modulo `side`, in `[0, side)`, from any finite `v` (a query far off a torus): by `floor`
/// (one wasm instruction) rather than `rem_euclid`, whose `fmod` links over 2 KB into the
/// `.wasm`. Far from the domain the product rounds, and the result is brought back into
/// `[0, side)`.
pub(crate) fn modulo(v: f64, side: f64) -> f64 {
    let m = v - math::floor(v / side) * side;
    if m < 0.0 {
        below(m + side, side)
    } else {
        below(m, side)
    }
}

/// `v`, from at most one period outside `[0, side)`, brought into it (a torus's coordinate).
#[inline]
pub(crate) fn fold(v: f64, side: f64) -> f64 {
    if v < 0.0 {
        // -tiny + side rounds to side itself: keep it inside.
        below(v + side, side)
    } else if v >= side {
        v - side
    } else {
        v
    }
}

/// A coordinate difference `d` (within a period of 0) the shortest way round a side `side`.
#[inline]
pub(crate) fn shortest(d: f64, side: f64) -> f64 {
    if d > 0.5 * side {
        d - side
    } else if d < -0.5 * side {
        d + side
    } else {
        d
    }
}

impl Domain {
    /// `wrap`, known false at compile time without the feature, so no torus code is built.
    #[inline(always)]
    pub(crate) fn torus(&self) -> bool {
        cfg!(feature = "wrap") && self.wrap
    }

    #[inline]
    pub(crate) fn in_bounds(&self, x: f64, y: f64) -> bool {
        // Written so that NaN fails every comparison and lands out of bounds.
        x >= 0.0 && x < self.width && y >= 0.0 && y < self.height
    }

    /// The shape, if any: none at compile time without the `shape` feature, so a build
    /// without it carries no shape test.
    #[inline(always)]
    pub(crate) fn shape(&self) -> Option<&Region> {
        #[cfg(feature = "shape")]
        return self.region.as_deref();
        #[cfg(not(feature = "shape"))]
        None
    }

    /// In bounds and inside the shape (if any): where a point may go.
    #[inline]
    pub(crate) fn inside(&self, x: f64, y: f64) -> bool {
        match self.shape() {
            Some(g) => g.contains(x, y),
            None => self.in_bounds(x, y),
        }
    }

    /// `(x, y)`, from at most one period outside the domain, brought into it. Out of line: on
    /// a torus only steps near an edge need it.
    #[inline(never)]
    pub(crate) fn folded(&self, x: f64, y: f64) -> (f64, f64) {
        (fold(x, self.width), fold(y, self.height))
    }

    /// `(x, y)` brought into the domain when `on` (a torus step that may have left it: see
    /// `folded`), else as it is.
    #[inline(always)]
    pub(crate) fn wrapped(&self, x: f64, y: f64, on: bool) -> (f64, f64) {
        if on { self.folded(x, y) } else { (x, y) }
    }

    /// The most points a set with minimum distance `r` can have in the domain, so that a
    /// sampler can take all the room it will ever need when it is built, and never
    /// reallocate: Oler's inequality (1961) for points at mutual distance ≥ r in a convex
    /// region of area A and perimeter P, `N ≤ 2A / (√3 r²) + P / (2r) + 1`, or one per grid
    /// cell if that is fewer. (On a torus the same bound holds: a set of the torus is one of
    /// the rectangle, its pairs across the seams only further constrained.)
    ///
    /// ```text
    ///   a saturated set ≈ 0.62 / r² (classic), 0.87 / r² (dense)  ≤  2 / (√3 r²) = 1.155 / r²
    /// ```
    pub(crate) fn max_points(&self, r: f64, cells: usize) -> usize {
        let (a, b) = (self.width / r, self.height / r);
        let oler = 2.0 / math::sqrt(3.0) * a * b + (a + b) + 1.0;
        // A hair over, against the rounding of the four operations above; `as` saturates.
        let n = (oler * (1.0 + 1e-9)) as usize + 1;
        n.min(cells)
    }
}
