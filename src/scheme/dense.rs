//! Dense (Roberts, with fast-2d-poisson-disk-sampling's stateful angle): each active point keeps
//! a heading and a count of tries spent (see [`Scheme::Dense`](crate::Scheme::Dense)). Its
//! candidates sit at `r(1 + ε)`, one rotation apart; an accepted child sends the heading on by
//! 60° and a jitter, and spends a sixth of `k`.

use rand::Rng;

use crate::candidates::{Compass, DENSE_EPSILON, Gen, Rotation};
use crate::frontier::Heading;

/// `(cos 60°, sin 60°)`.
const SIXTY_DEGREES: (f64, f64) = (0.5, 0.866_025_403_784_438_6);

/// Complex product: `v` turned by the angle of the unit vector `by`.
#[inline]
fn rotate((x, y): (f64, f64), (c, s): (f64, f64)) -> (f64, f64) {
    (x * c - y * s, x * s + y * c)
}

/// The candidates of one dense step: from the point's heading, turning by one rotation a miss,
/// until its `k` tries are spent.
pub(crate) struct Walk {
    /// The current candidate's direction.
    pub(crate) u: (f64, f64),
    /// Tries spent, counting the current candidate's as not yet spent.
    pub(crate) spent: u32,
    tries: u32,
    d: f64,
}

impl Walk {
    /// Where a step's candidates start. A point picked for the first time turns the direction it
    /// grew in by up to ±120° (a third of the circle each side), or, for a seed, takes a random
    /// one; a point picked again goes on from where it stopped. Once a step, not a candidate:
    /// out of line where two samplers use it (the `variable` build), so they share one copy in
    /// the `.wasm`; inlined where one does (smaller there).
    #[cfg_attr(feature = "variable", inline(never))]
    #[cfg_attr(not(feature = "variable"), inline(always))]
    pub(crate) fn start(
        compass: &Compass,
        rng: &mut Gen,
        h: Heading,
        radius: f64,
        tries: u32,
    ) -> Walk {
        let u = if h.spent != 0 {
            h.u
        } else if h.u == (0.0, 0.0) {
            compass.direction(rng)
        } else {
            let a = ((u64::from(rng.next_u32()) * 2_863_311_531) >> 32) as u32;
            rotate(h.u, compass.unit_vector(a.wrapping_sub(1_431_655_765)))
        };
        Walk {
            u,
            spent: h.spent,
            tries,
            d: radius * (1.0 + DENSE_EPSILON),
        }
    }

    /// The current candidate's offset from the active point, or `None` when the tries are spent.
    #[inline(always)]
    pub(crate) fn current(&self) -> Option<(f64, f64)> {
        (self.spent < self.tries).then_some((self.u.0 * self.d, self.u.1 * self.d))
    }

    /// The current candidate missed: turn to the next.
    #[inline(always)]
    pub(crate) fn miss(&mut self, rotation: &Rotation) {
        self.u = rotation.apply(self.u);
        self.spent += 1;
    }

    /// The point's heading once the current candidate was accepted: on by 60° and a jitter of
    /// up to one rotation, a sixth of `k` (and the accepted try) spent. Inlined or not as `start`.
    #[cfg_attr(feature = "variable", inline(never))]
    #[cfg_attr(not(feature = "variable"), inline(always))]
    pub(crate) fn accepted(&self, compass: &Compass, rng: &mut Gen) -> Heading {
        let jitter = compass.unit_vector(rng.next_u32() / self.tries);
        Heading {
            u: rotate(rotate(self.u, SIXTY_DEGREES), jitter),
            spent: self.spent + self.tries / 6 + 1,
        }
    }
}
