//! Classic Bridson: up to `k` candidates uniform by area in the annulus `[r, 2r)` around the
//! active point, each drawn afresh.

use crate::candidates::{Compass, Gen};

/// The candidates of one classic step.
pub(crate) struct Candidates {
    left: u32,
}

impl Candidates {
    #[inline(always)]
    pub(crate) fn new(tries: u32) -> Candidates {
        Candidates { left: tries }
    }

    /// The next candidate's offset from the active point, or `None` after `k`.
    #[inline(always)]
    pub(crate) fn next(
        &mut self,
        compass: &Compass,
        rng: &mut Gen,
        radius: f64,
    ) -> Option<(f64, f64)> {
        if self.left == 0 {
            return None;
        }
        self.left -= 1;
        Some(compass.annulus(rng, radius))
    }
}
