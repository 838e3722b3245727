//! Dense (Roberts, with fast-2d-poisson-disk-sampling's stateful angle): each active point keeps
//! a heading and a count of tries spent (see [`Scheme::Dense`](crate::Scheme::Dense)). Its
//! candidates sit at `r(1 + ε)`, one rotation apart; an accepted child sends the heading on by
//! 60° and a jitter, and spends a sixth of `k`.

#[cfg(test)]
use core::f64::consts::TAU;
use rand::Rng;

use crate::candidates::{Compass, DENSE_EPSILON, Gen, Rotation};
use crate::frontier::Heading;
use crate::grid::SETTLED_EPSILON;
use crate::math;

/// `(cos 60°, sin 60°)`.
const SIXTY_DEGREES: (f64, f64) = (0.5, 0.866_025_403_784_438_6);

/// Complex product: `v` turned by the angle of the unit vector `by`.
#[inline]
fn rotate((x, y): (f64, f64), (c, s): (f64, f64)) -> (f64, f64) {
    (x * c - y * s, x * s + y * c)
}

/// `v` scaled to length 1, to the last place.
#[inline]
fn normalized((x, y): (f64, f64)) -> (f64, f64) {
    let n = math::sqrt(x * x + y * y);
    (x / n, y / n)
}

/// The turn from one candidate to the next for `tries` and the dense ε: [`Rotation::new`]'s,
/// with `(cos, sin)` made of length 1 to the last place below the settled ε (the doublings leave
/// it off by about 3e-14, which a walk of many misses adds up, and a tiny ε cannot take that:
/// `Walk::start`). Out of line: once a sampler.
#[inline(never)]
pub(crate) fn rotation(tries: u32, epsilon: f64) -> Rotation {
    let r = Rotation::new(tries);
    if epsilon < SETTLED_EPSILON {
        let (cos, sin) = normalized((r.cos, r.sin));
        Rotation { cos, sin }
    } else {
        r
    }
}

/// A candidate's test against its point's own parent, before the grid (a fixed radius). A point
/// `p` grew from its parent `g` along the unit vector `w` ([`Heading::back`]), so
/// `g = p − d·w` with `d = r(1 + ε)`, and a candidate `c = p + o` (`|o| = d`) lies within `r`
/// of `g` exactly when `o·w` is below `d·BEHIND`:
///
/// ```text
///          c         |c − g|² = |o + d·w|² = 2d² + 2d (o·w) < r²
///       o /            ⟺  o·w < d (r²/2d² − 1) = d · BEHIND (less a margin)
///        /
///  g ─── p           the candidates g blocks: an arc of ±60° round −w, a third of the
///   d·w              circle, which most points' walks cross; there the grid goes untested
/// ```
///
/// The margin, 1e-4 of `d`, covers `w` truncated to 1/32767ths (4.4e-5 at most) and the
/// rounding of positions on any domain under 10¹⁰ r across (a grid that wide would take a
/// terabyte), so `blocks` holds only where the grid test would: the sets are the same.
#[doc(hidden)]
#[derive(Clone, Copy)]
pub struct Behind {
    /// `w` in 1/32767ths, as floats; `(0, 0)` when the parent is not known (a seed).
    back: (f64, f64),
    /// `d · BEHIND`, in the same units.
    limit: f64,
}

/// `r²/2d² − 1` for `d = r(1 + ε)`, less the margin, at the default ε: the largest one
/// (`Options::dense_epsilon`), whose arc is the narrowest, so a smaller ε's test stays inside
/// its own arc too.
const BEHIND: f64 = 1.0 / (2.0 * (1.0 + DENSE_EPSILON) * (1.0 + DENSE_EPSILON)) - 1.0 - 1e-4;

impl Behind {
    /// The test of a step with no parent's arc to skip (the classic scheme's): blocks nothing.
    pub(crate) const NONE: Behind = Behind {
        back: (0.0, 0.0),
        limit: 0.0,
    };

    /// For a point that grew along `back` ([`Heading::back`]), whose candidates sit `d` out.
    fn new(back: [i16; 2], d: f64) -> Behind {
        Behind {
            back: (f64::from(back[0]), f64::from(back[1])),
            limit: d * 32767.0 * BEHIND,
        }
    }

    /// Whether the parent surely blocks the candidate at offset `o` from the point.
    #[inline(always)]
    pub(crate) fn blocks(&self, (ox, oy): (f64, f64)) -> bool {
        ox * self.back.0 + oy * self.back.1 < self.limit
    }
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
    /// The point's [`Heading::back`], carried to the heading it leaves.
    back: [i16; 2],
}

impl Walk {
    /// Where a step's candidates start. A point picked for the first time turns the direction it
    /// grew in by up to ±120° (a third of the circle each side), or, for a seed, takes a random
    /// one; a point picked again goes on from where it stopped. Candidates sit `r(1 + epsilon)`
    /// out ([`Options::dense_epsilon`](crate::Options::dense_epsilon)). Once a step, not a candidate:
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
        epsilon: f64,
    ) -> Walk {
        let u = if h.spent != 0 {
            h.u
        } else if h.u == (0.0, 0.0) {
            compass.direction(rng)
        } else {
            let a = ((u64::from(rng.next_u32()) * 2_863_311_531) >> 32) as u32;
            rotate(h.u, compass.unit_vector(a.wrapping_sub(1_431_655_765)))
        };
        // With an ε under the settled one, a child lies r(1 + ε) from its point to a few units
        // in the last place, and the direction must be of length 1 to better than that: the
        // table's series is good to 3e-13, and a heading turned again and again drifts. Made
        // unit once a step (the driver's rotation is too: [`rotation`]); the default ε
        // needs neither, and its sets stay as they were.
        let u = if epsilon < SETTLED_EPSILON {
            normalized(u)
        } else {
            u
        };
        Walk {
            u,
            spent: h.spent,
            tries,
            d: radius * (1.0 + epsilon),
            back: h.back,
        }
    }

    /// The parent's test for this walk's candidates (a fixed radius; [`Behind`]).
    #[inline(always)]
    pub(crate) fn behind(&self) -> Behind {
        Behind::new(self.back, self.d)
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
            back: self.back,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::candidates::unit;
    use rand::SeedableRng;

    /// `Behind::blocks` against the exact test, near the arc's edge (60° from `−w`), where
    /// `w`'s truncation and the rounding of far-off positions matter: it never blocks what is
    /// `r` or more from the parent, and blocks all that is clearly nearer.
    #[test]
    fn the_parent_test_blocks_only_what_is_nearer_than_r() {
        let mut rng = Gen::seed_from_u64(11);
        let (mut near_edge, mut blocked) = (0, 0);
        for i in 0..200_000 {
            let r = [0.5, 2.0, 7.0][i % 3];
            let d = r * (1.0 + DENSE_EPSILON);
            // The parent anywhere up to 10⁷ out, the point grown from it along `w`.
            let (g, a) = (
                (unit(&mut rng) * 1e7, unit(&mut rng) * 1e7),
                unit(&mut rng) * TAU,
            );
            let w = (a.cos(), a.sin());
            let p = (g.0 + w.0 * d, g.1 + w.1 * d);
            // A candidate at θ from `−w`: within 2e-3 rad of the edge, or anywhere.
            let edge = core::f64::consts::FRAC_PI_3;
            let theta = if i % 2 == 0 {
                edge + (unit(&mut rng) - 0.5) * 4e-3
            } else {
                unit(&mut rng) * TAU
            };
            let v = (
                -w.0 * theta.cos() + w.1 * theta.sin(),
                -w.1 * theta.cos() - w.0 * theta.sin(),
            );
            let o = (v.0 * d, v.1 * d);
            let c = (p.0 + o.0, p.1 + o.1);
            let (dx, dy) = (g.0 - c.0, g.1 - c.1);
            let nearer = dx * dx + dy * dy < r * r;
            let behind = Behind::new(Heading::new(w).back, d);
            let says = behind.blocks(o);
            assert!(
                !says || nearer,
                "blocked at {theta} rad, {} from the parent (r = {r})",
                (dx * dx + dy * dy).sqrt()
            );
            let clear = theta.cos() > (edge - 1e-3).cos();
            assert!(says || !clear, "missed at {theta} rad (r = {r})");
            near_edge += usize::from((theta - edge).abs() < 1e-4);
            blocked += usize::from(says);
        }
        // Enough of each case to mean something: the edge itself, and the third blocked.
        assert!(
            near_edge > 4_000 && blocked > 70_000,
            "{near_edge} at the edge, {blocked} blocked"
        );
    }
}
