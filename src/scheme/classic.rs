//! Classic Bridson: up to `k` candidates uniform by area in the annulus `[r, 2r)` around the
//! active point (by volume in the shell, in `D` dimensions), each drawn afresh.

use crate::candidates::{Compass, Gen};
use crate::coords::Coords;

/// The candidates of one classic step.
pub(crate) struct Candidates {
    left: u32,
}

impl Candidates {
    #[inline(always)]
    pub(crate) fn new(tries: u32) -> Candidates {
        Candidates { left: tries }
    }

    /// The next candidate's offset from the active point, or `None` after `k`: uniform by
    /// area in the plane, by volume in `D` dimensions (src/coords.rs).
    #[inline(always)]
    pub(crate) fn next<P: Coords>(
        &mut self,
        compass: &Compass,
        rng: &mut Gen,
        radius: f64,
    ) -> Option<P> {
        if self.left == 0 {
            return None;
        }
        self.left -= 1;
        Some(P::shell(compass, rng, radius))
    }
}
