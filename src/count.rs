//! An exact count: `n` points, spread as evenly as a Poisson-disc set of that density.
//!
//! Stopping a fill at `n` points would leave part of the domain empty (the set grows from its
//! seeds outward), so the count is reached the other way round: a whole dense fill at a radius
//! whose saturated sets hold a little more than `n`, then points taken out, at random among the
//! leaves of the tree (so every point left keeps its parent), until `n` are left:
//!
//! ```text
//!   r² = 0.75 A / n    a dense fill holds about 0.87 A / r² = 1.16 n (fewer near the edges);
//!                      if it holds fewer than n, the radius shrinks by 5 % and it fills again
//!   thin to n          the M − n taken out are uniform over the leaves, so over the domain
//! ```
//!
//! Every pair stays at least `r` apart, so the spacing measure `ρ = r·sqrt(n·√3 / (2A))` is
//! 0.81 where the first fill suffices (a saturated classic set is 0.73, a dense one 0.87). The
//! cost is one fill of about 1.16 n points and a copy of n: tests/count.rs bounds the steps.

use alloc::vec::Vec;

use rand::SeedableRng;

use crate::candidates::{Gen, Scheme};
use crate::error::Error;
use crate::options::Options;
use crate::sampler::Sampler;
use crate::step::NO_PARENT;

/// The fill's squared radius, as a multiple of `A / n`: its saturated sets hold a little more
/// than `n` on all but small or thin domains.
const SPACING: f64 = 0.75;
/// How much smaller the radius of each further fill is, when one held fewer than `n`.
const SHRINK: f64 = 0.95;

impl Options {
    /// A sampler holding exactly `n` points over the domain, spread as a Poisson-disc set of
    /// that density: every two at least [`radius`](Sampler::radius) apart, the radius chosen
    /// from `n` and the area (a dense fill thinned to `n`, src/count.rs; the options' own
    /// `radius` and `scheme` are not used), each point with its parent. Seeded as
    /// [`build`](Options::build) is: the same seed, the same points. Every point is active, so
    /// stepping the sampler further adds points past `n`.
    ///
    /// [`Error::Count`] when `n` is 0 or needs a grid past the cell cap.
    ///
    /// ```
    /// let s = poisson_tree::Options::new(300.0, 200.0, 1.0).seed(7).build_exactly(500)?;
    /// assert_eq!(s.len(), 500);
    /// let r = s.radius();
    /// let p = s.positions();
    /// for i in 0..500 {
    ///     for j in 0..i {
    ///         assert!((p[2 * i] - p[2 * j]).hypot(p[2 * i + 1] - p[2 * j + 1]) >= r);
    ///     }
    /// }
    /// # Ok::<(), poisson_tree::Error>(())
    /// ```
    pub fn build_exactly(self, n: u32) -> Result<Sampler, Error> {
        let seed = self.seed.unwrap_or_else(crate::build::entropy);
        self.exactly(n, seed)
    }

    /// [`build_exactly`](Options::build_exactly)'s points, as `[x, y]` pairs.
    ///
    /// ```
    /// let points = poisson_tree::Options::new(100.0, 100.0, 1.0).seed(1).points_exactly(64)?;
    /// assert_eq!(points.len(), 64);
    /// # Ok::<(), poisson_tree::Error>(())
    /// ```
    pub fn points_exactly(self, n: u32) -> Result<Vec<[f64; 2]>, Error> {
        Ok(self.build_exactly(n)?.positions_xy().to_vec())
    }

    /// [`build_exactly`](Options::build_exactly) with the generator's seed given.
    pub(crate) fn exactly(self, n: u32, seed: u64) -> Result<Sampler, Error> {
        if n == 0 {
            return Err(Error::Count(0));
        }
        let mut r = crate::math::sqrt(SPACING * self.width * self.height / f64::from(n));
        if self.wrap {
            // A torus needs sides of 4 r: a few points on one are spaced by its sides.
            r = r.min(0.25 * self.width.min(self.height));
        }
        let full = loop {
            let mut s = self.spaced(r, n, seed)?;
            if s.fill() >= n {
                break s;
            }
            r *= SHRINK;
        };
        let keep = thin(full.parents(), n as usize, seed);
        // The points kept, in order, each with its parent's new index (a parent is kept
        // whenever a child is: only leaves are taken out).
        let mut at = alloc::vec![NO_PARENT; full.len()];
        let mut s = self.spaced(r, n, seed)?;
        // Placed without the seeds' test: a subset of a set `r` apart is `r` apart.
        let (xy, parents, groups) = (full.positions(), full.parents(), full.groups());
        for (new, &old) in keep.iter().enumerate() {
            let parent = match parents[old] {
                NO_PARENT => NO_PARENT,
                p => at[p as usize],
            };
            let p = (xy[2 * old], xy[2 * old + 1], r);
            s.run.push(p, parent, groups[old], (0.0, 0.0));
            at[old] = new as u32;
        }
        Ok(s)
    }

    /// An empty dense sampler of radius `r` for the count `n`: a radius too small for the grid
    /// (or the range) is a count too large for it. Out of line: the fills and the copy share it.
    #[inline(never)]
    fn spaced(self, r: f64, n: u32, seed: u64) -> Result<Sampler, Error> {
        let o = Options {
            radius: r,
            scheme: Scheme::Dense,
            ..self
        };
        o.build_seeded(seed).map_err(|e| match e {
            Error::Radius(_) | Error::TooManyCells(_) => Error::Count(n),
            e => e,
        })
    }
}

/// The indices (ascending) of `n` of the points whose parents are `parents` (`n` at most their
/// number), the others taken out uniformly at random among the leaves: the points in one
/// random order, a leaf taken out where it comes, round after round (a point is taken out only
/// once it has no child left).
#[inline(never)]
fn thin(parents: &[u32], n: usize, seed: u64) -> Vec<usize> {
    let mut rng = Gen::seed_from_u64(seed ^ 0x7468_696e); // "thin"
    let len = parents.len();
    let mut children = alloc::vec![0u32; len];
    for &p in parents {
        if p != NO_PARENT {
            children[p as usize] += 1;
        }
    }
    let mut order: Vec<usize> = (0..len).collect();
    for k in (1..len).rev() {
        order.swap(k, crate::candidates::below(&mut rng, k as u32 + 1) as usize);
    }
    let mut kept = alloc::vec![true; len];
    let mut left = len;
    while left > n {
        for &i in &order {
            if left > n && kept[i] && children[i] == 0 {
                kept[i] = false;
                left -= 1;
                if let Some(c) = children.get_mut(parents[i] as usize) {
                    *c -= 1;
                }
            }
        }
    }
    (0..len).filter(|&i| kept[i]).collect()
}
