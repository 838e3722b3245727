//! An exact count: `n` points, spread as evenly as a Poisson-disc set of that density.
//!
//! Stopping a fill at `n` points would leave part of the domain empty (the set grows from its
//! seeds outward), so the count is reached the other way round: a whole fill at a radius whose
//! sets hold a little more than `n`, then points taken out at random until `n` are left:
//!
//! ```text
//!   r² = 0.75 A / n    a dense, maximal fill holds about 1.16 n (fewer near the edges); on a
//!                      domain thinner than that r, r = 0.85 L / n along its length L instead;
//!                      if it holds fewer than n, the radius shrinks by 5 % and it fills again
//!   thin to n          the M − n taken out are a uniform random subset, so spread over the
//!                      domain; a point whose parent was taken out becomes a root of its group
//! ```
//!
//! The fill is maximal (the gap pass, src/maximal.rs), so it never stops short where growth
//! could not reach (a narrow domain, or `tries` of 1, where a dense tree is one chain). Every
//! pair stays at least `r` apart, so the spacing measure `ρ = r·sqrt(n·√3 / (2A))` is 0.81
//! where the first fill suffices. The cost is one fill of about 1.16 n points and a copy of n:
//! tests/native/count.rs bounds the fills.

use alloc::vec::Vec;
use rand::SeedableRng;

use crate::candidates::{Gen, Scheme};
use crate::error::Error;
use crate::options::Options;
use crate::sampler::Sampler;
use crate::shape::Region;
use crate::step::NO_PARENT;

/// The fill's squared radius, as a multiple of `A / n`: its saturated sets hold a little more
/// than `n` on all but small or thin domains.
const SPACING: f64 = 0.75;
/// The spacing along a domain thinner than `SPACING`'s radius, as a multiple of its length
/// over `n`: a maximal set along a line at spacing `r` holds between `L / 2r` and `L / r`.
const LINE: f64 = 0.85;
/// How much smaller the radius of each further fill is, when one held fewer than `n`.
const SHRINK: f64 = 0.95;

impl Options {
    /// A sampler holding exactly `n` points over the domain, spread as a Poisson-disc set of
    /// that density: every two at least [`radius`](Sampler::radius) apart, the radius chosen
    /// from `n` and the area (a dense, maximal fill thinned to `n`, src/count.rs; the options'
    /// own `radius`, `scheme` and `maximal` are not used), each point with its parent, or a
    /// root of its group where the parent was taken out. Needs the `maximal` feature (default). Seeded as
    /// [`build`](Options::build) is: the same seed, the same points. The sampler is done: none
    /// of its points is active, so stepping or [`fill`](Sampler::fill) adds none past `n`
    /// ([`reset`](Sampler::reset) starts an ordinary fill at its radius).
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
        self.exactly(n, seed, None, false)
    }

    /// [`build_exactly`](Options::build_exactly) inside `shape` (as
    /// [`build_within`](Options::build_within)): the radius chosen from `n` and the shape's area.
    ///
    /// ```
    /// use poisson_tree::{Options, Shape};
    /// let triangle = Shape::polygon(vec![vec![[0.0, 0.0], [300.0, 0.0], [0.0, 200.0]]]);
    /// let s = Options::new(300.0, 200.0, 1.0).seed(2).build_exactly_within(400, &triangle)?;
    /// assert_eq!(s.len(), 400);
    /// assert!(s.positions_xy().iter().all(|&[x, y]| x / 300.0 + y / 200.0 < 1.0));
    /// # Ok::<(), poisson_tree::Error>(())
    /// ```
    #[cfg(feature = "shape")]
    pub fn build_exactly_within(self, n: u32, shape: &crate::Shape) -> Result<Sampler, Error> {
        let seed = self.seed.unwrap_or_else(crate::build::entropy);
        let r = crate::math::sqrt(self.width * self.height / f64::from(n.max(1)));
        // Laid out for a radius no smaller than the fills' (their reach only shrinks with it).
        let region = Region::new(shape, self.width, self.height, r, r)?;
        self.exactly(n, seed, Some(&region), false)
    }

    /// Exactly `n` points at least the options' `radius` apart: a dense, maximal fill at that
    /// radius thinned to `n`, or [`Error::Count`] when no such set holds `n` (the count does not
    /// fit at that spacing). Thinning spreads the `n` evenly, but a count far under what the
    /// radius holds leaves them farther apart than `radius`, and less even than
    /// [`build_exactly`](Options::build_exactly)'s.
    ///
    /// ```
    /// use poisson_tree::{Error, Options};
    /// let s = Options::new(100.0, 100.0, 5.0).seed(3).build_exactly_spaced(200)?;
    /// assert_eq!(s.len(), 200);
    /// assert_eq!(Options::new(100.0, 100.0, 5.0).build_exactly_spaced(2000).unwrap_err(), Error::Count(2000));
    /// # Ok::<(), poisson_tree::Error>(())
    /// ```
    pub fn build_exactly_spaced(self, n: u32) -> Result<Sampler, Error> {
        let seed = self.seed.unwrap_or_else(crate::build::entropy);
        self.exactly(n, seed, None, true)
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

    /// [`build_exactly`](Options::build_exactly) with the generator's seed given, in `region`
    /// if any; `spaced`: at the options' radius (else one chosen from `n` and the area).
    #[cfg_attr(pt_size, optimize(size))]
    pub(crate) fn exactly(
        self,
        n: u32,
        seed: u64,
        region: Option<&Region>,
        spaced: bool,
    ) -> Result<Sampler, Error> {
        if n == 0 {
            return Err(Error::Count(0));
        }
        if spaced {
            let mut s = self.spaced(self.radius, n, seed, region)?;
            if s.fill() < n {
                return Err(Error::Count(n));
            }
            return self.thinned(s, self.radius, n, seed, region);
        }
        let area = region.map_or(self.width * self.height, Region::area);
        let mut r = crate::math::sqrt(SPACING * area / f64::from(n));
        if r > self.width.min(self.height) {
            // Thinner than the spacing: the points lie along the domain's length.
            r = LINE * self.width.max(self.height) / f64::from(n);
        }
        if self.wrap {
            // A torus needs sides of 4 r: a few points on one are spaced by its sides.
            r = r.min(0.25 * self.width.min(self.height));
        }
        // No finer than the grid's cap of cells allows over the domain: a shape far smaller than
        // the domain spaced by its own area needed more cells than that, and a count of 1 in a
        // triangle of side 1e-3 was refused. At this radius the fill holds the count or, past
        // it, the count does not fit.
        r = r.max(1.05 * crate::math::sqrt(2.0 * self.width * self.height / self.max_cells as f64));
        // More than any set that far apart holds (Oler's bound on the domain): no fill at all.
        if r.is_finite() && n as usize > self.domain().max_points(r, usize::MAX) {
            return Err(Error::Count(n));
        }
        let full = loop {
            let mut s = self.spaced(r, n, seed, region)?;
            if s.fill() >= n {
                break s;
            }
            r *= SHRINK;
        };
        self.thinned(full, r, n, seed, region)
    }

    /// `n` of the points of `full` (a fill at radius `r`), a uniform random subset, in a new
    /// sampler that is done: its points placed, none active, no gap pass (what a caller asked
    /// for is the count; a `fill()` after it added points past it).
    #[cfg_attr(pt_size, optimize(size))]
    fn thinned(
        self,
        full: Sampler,
        r: f64,
        n: u32,
        seed: u64,
        region: Option<&Region>,
    ) -> Result<Sampler, Error> {
        let keep = thin(full.len(), n as usize, seed);
        // The points kept, in order, each with its parent's new index, or none when the parent
        // was taken out.
        let mut at = alloc::vec![NO_PARENT; full.len()];
        let mut s = self.spaced(r, n, seed, region)?;
        // Placed without the seeds' test: a subset of a set `r` apart is `r` apart.
        let (xy, parents, groups) = (full.positions(), full.parents(), full.groups());
        for (new, &old) in keep.iter().enumerate() {
            let parent = match parents[old] {
                NO_PARENT => NO_PARENT,
                p => at[p as usize],
            };
            let p = ((xy[2 * old], xy[2 * old + 1]), r);
            s.run.push(p, parent, groups[old], (0.0, 0.0));
            at[old] = new as u32;
        }
        // Done: none active, and no gap pass to add past the count.
        s.run.frontier.clear();
        s.run.nb.maximal = false;
        Ok(s)
    }

    /// An empty dense, maximal sampler of radius `r` for the count `n`: a radius too small for
    /// the grid (or the range) is a count too large for it. Out of line: the fills and the copy
    /// share it.
    #[inline(never)]
    #[cfg_attr(pt_size, optimize(size))]
    fn spaced(self, r: f64, n: u32, seed: u64, region: Option<&Region>) -> Result<Sampler, Error> {
        let o = Options {
            radius: r,
            scheme: Scheme::Dense,
            maximal: true,
            ..self
        };
        let s = o.build_seeded(seed).map_err(|e| match e {
            Error::Radius(_) | Error::TooManyCells(_) => Error::Count(n),
            e => e,
        });
        #[cfg(feature = "shape")]
        if let Some(g) = region {
            let mut s = s?;
            s.run.lay(g.clone())?;
            return Ok(s);
        }
        #[cfg(not(feature = "shape"))]
        let _ = region;
        s
    }
}

/// The indices (ascending) of `n` of `len` points, a uniform random subset (Floyd's
/// algorithm: `n` draws, whatever `len`).
#[inline(never)]
#[cfg_attr(pt_size, optimize(size))]
fn thin(len: usize, n: usize, seed: u64) -> Vec<usize> {
    let mut rng = Gen::seed_from_u64(seed ^ 0x7468_696e); // "thin"
    let mut kept = alloc::vec![false; len];
    for j in len - n..len {
        let t = crate::candidates::below(&mut rng, j as u32 + 1) as usize;
        let pick = if kept[t] { j } else { t };
        kept[pick] = true;
    }
    (0..len).filter(|&i| kept[i]).collect()
}
