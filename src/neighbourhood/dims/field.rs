//! A radius that varies over a box of `D` dimensions: the same grid as one radius
//! (src/neighbourhood/dims.rs), with cells of `r_min/√D`, so that at most one point a cell still
//! holds, and the pair rule of the plane's field (src/neighbourhood/variable.rs): every two
//! points `p`, `q` at least `max(r(p), r(q))` apart.
//!
//! ```text
//!   reach[c]   the largest radius of any point whose ball meets cell c, in cells (negative
//!              where one ball holds all of c: nothing can go there), kept as points are placed
//!   a candidate x of radius r(x) in cell c is free when no point q with
//!              |xq| < max(r(x), r(q)) lies within s = max(r(x), |reach[c]| c) of it:
//!              a q with r(q) > r(x) that is too close has x in its ball, so its ball meets c
//!   the search reads the cells that can hold a point within s, a row along axis 0 at a
//!              time through the occupancy bitmap; the grid is padded as far as r_max reaches
//! ```
//!
//! A candidate in a cell that one ball holds whole is rejected at a glance; then the smallest
//! radius's fast test (`Dims::blocked`): closer than `r_min` is too close for every pair; then
//! the search. Growth cannot cross into a region where the radius is `2r(p)` or more
//! (a candidate lies under `2r(p)` from its parent), so once nothing is active a sweep goes over
//! the cells, as in the plane, and tries one random spot in each empty cell that no ball holds;
//! a spot that keeps the pair rule becomes a seed (group 0, no parent). A step sweeps at most
//! [`SWEEP`] cells. The cost of a wide search grows as `(r(x)/r_min)^D` cells: meant for fields
//! whose largest radius is a few times the smallest (docs/performance.md, Variable radius).

use alloc::vec;
use alloc::vec::Vec;

use super::{Dims, DimsOptions, EMPTY};
use crate::candidates::{self, Gen};
use crate::math;
use crate::memory::Reserved;
use crate::neighbourhood::sealed;
use crate::points::Points;
use crate::step::Gap;

/// The most cells one step's gap sweep looks at (as the plane's field).
const SWEEP: usize = 4096;

/// A reach is kept a hair over its radius (`f32` rounds either way).
const OVER: f64 = 1.0 + 1e-6;

/// What a box's radius is: one ([`Uniform`], a [`Dims`]'s default) or a field's ([`Field`]).
/// Sealed.
pub trait BoxRadius<const D: usize>: sealed::Sealed {
    /// Whether the radius varies (a constant, so that code behind a call not inlined, such as
    /// a torus's images, carries no field code for one radius).
    #[doc(hidden)]
    const VARIES: bool;
    /// The field's state; `None` for one radius, known where the step is compiled, so its step
    /// carries none of a field's code.
    #[doc(hidden)]
    fn varies(&self) -> Option<&Varies>;
    #[doc(hidden)]
    fn varies_mut(&mut self) -> Option<&mut Varies>;
    /// The field at `at`, before the clamp to `[r_min, r_max]`.
    #[doc(hidden)]
    fn value(&self, at: &[f64; D]) -> f64;
}

/// One radius: the box's default.
#[derive(Debug, Clone, Copy, Default)]
pub struct Uniform;

impl sealed::Sealed for Uniform {}

impl<const D: usize> BoxRadius<D> for Uniform {
    const VARIES: bool = false;

    #[inline(always)]
    fn varies(&self) -> Option<&Varies> {
        None
    }

    #[inline(always)]
    fn varies_mut(&mut self) -> Option<&mut Varies> {
        None
    }

    #[inline(always)]
    fn value(&self, _: &[f64; D]) -> f64 {
        f64::NAN
    }
}

/// A radius field over a box: any `Fn([f64; D]) -> f64`, clamped to `[r_min, r_max]` (NaN
/// counts as `r_max`, as in the plane). Made by [`DimsOptions::variable`].
#[derive(Clone)]
pub struct Field<F> {
    field: F,
    state: Varies,
}

impl<F> core::fmt::Debug for Field<F> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("Field")
            .field("r_max", &self.state.r_max)
            .finish_non_exhaustive()
    }
}

impl<F> sealed::Sealed for Field<F> {}

impl<const D: usize, F: Fn([f64; D]) -> f64> BoxRadius<D> for Field<F> {
    const VARIES: bool = true;

    #[inline(always)]
    fn varies(&self) -> Option<&Varies> {
        Some(&self.state)
    }

    #[inline(always)]
    fn varies_mut(&mut self) -> Option<&mut Varies> {
        Some(&mut self.state)
    }

    #[inline(always)]
    fn value(&self, at: &[f64; D]) -> f64 {
        (self.field)(*at)
    }
}

/// What a field keeps beside the grid.
#[doc(hidden)]
#[derive(Debug, Clone)]
pub struct Varies {
    pub(crate) r_max: f64,
    /// Per padded cell: the largest radius of a ball that meets it (see the module docs), in
    /// cells and a hair over; negative where one ball holds the whole cell. In cells, so that
    /// `f32` holds it for every radius from `MIN_RADIUS` to `MAX_RADIUS` (in lengths, a radius
    /// under 1e-45 was 0 and one over 3e38 infinite).
    reach: Vec<f32>,
    /// Each point's radius, by point.
    pub(crate) radii: Reserved<f64>,
    /// The gap sweep's next cell (in-bounds cells, axis 0 fastest).
    pub(crate) sweep: usize,
    /// The point that blocked the sweep's last blocked spot (`EMPTY`: none yet): one point
    /// blocks a run of cells.
    last: u32,
}

impl Varies {
    pub(crate) fn clear(&mut self) {
        self.reach.fill(0.0);
        self.radii.clear();
        self.sweep = 0;
        self.last = EMPTY;
    }

    /// Whether one ball holds the whole of padded cell `i`: nothing can go there.
    #[inline(always)]
    pub(crate) fn covered(&self, i: usize) -> bool {
        self.reach[i] < 0.0
    }

    pub(crate) fn bytes(&self) -> usize {
        self.reach.capacity() * size_of::<f32>() + self.radii.capacity() * size_of::<f64>()
    }
}

/// How to build a [`Sampler`](crate::Sampler) in `D` dimensions whose radius varies:
/// [`DimsOptions`] (its radius is `r_min`), `r_max` and the field. Made by
/// [`DimsOptions::variable`].
#[must_use]
#[derive(Clone)]
pub struct DimsVariableOptions<const D: usize, F> {
    pub(crate) dims: DimsOptions<D>,
    pub(crate) r_max: f64,
    pub(crate) field: F,
}

impl<const D: usize, F> core::fmt::Debug for DimsVariableOptions<D, F> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("DimsVariableOptions")
            .field("dims", &self.dims)
            .field("r_max", &self.r_max)
            .finish_non_exhaustive()
    }
}

impl<const D: usize> DimsOptions<D> {
    /// A radius that varies over the box: `field` at a point, clamped to
    /// `[radius, r_max]` (this options' radius is `r_min`), under the plane's pair rule (every
    /// two points at least `max(r(p), r(q))` apart; [`Sampler::radii`](crate::Sampler::radii)
    /// gives each point's, [`Sampler::radius_range`](crate::Sampler::radius_range) the pair
    /// `(r_min, r_max)`). Call it last: the box's other settings (`seed`, `wrap`, `scheme`, …)
    /// come before, as what it returns takes only `build`, `check` and `points`. On a torus
    /// give a field that is periodic too, or the density jumps at the seams (the rule holds
    /// either way).
    ///
    /// ```
    /// // Radius 1 at the bottom of the box, 3 at the top.
    /// let opts = poisson_tree::DimsOptions::new([20.0, 20.0, 20.0], 1.0).seed(5);
    /// let mut s = opts.variable(3.0, |p: [f64; 3]| 1.0 + p[2] / 10.0).build()?;
    /// s.fill();
    /// let (p, r) = (s.positions_d(), s.radii());
    /// for i in 0..s.len() {
    ///     for j in 0..i {
    ///         let d2: f64 = (0..3).map(|k| (p[i][k] - p[j][k]).powi(2)).sum();
    ///         assert!(d2 >= r[i].max(r[j]).powi(2));
    ///     }
    /// }
    /// # Ok::<(), poisson_tree::Error>(())
    /// ```
    pub fn variable<F: Fn([f64; D]) -> f64>(
        self,
        r_max: f64,
        field: F,
    ) -> DimsVariableOptions<D, F> {
        DimsVariableOptions {
            dims: self,
            r_max,
            field,
        }
    }
}

impl<F> Field<F> {
    /// The padding a field of largest radius `r_max` needs on a grid of `cell`: as far as a
    /// search or a torus's image reaches, and one cell more.
    pub(crate) fn pad(r_max: f64, cell: f64, least: usize) -> usize {
        let cells = math::ceil(r_max * OVER / cell);
        if cells.is_finite() && cells < (isize::MAX >> 8) as f64 {
            (cells as usize + 1).max(least)
        } else {
            isize::MAX as usize >> 8
        }
    }

    /// The field's state for a padded grid of `padded` cells and at most `most` points.
    pub(crate) fn new(field: F, r_max: f64, padded: usize, most: usize) -> Field<F> {
        Field {
            field,
            state: Varies {
                r_max,
                reach: vec![0.0; padded],
                radii: Reserved(Vec::with_capacity(most)),
                sweep: 0,
                last: EMPTY,
            },
        }
    }

    /// The bytes [`Field::new`] allocates (the reservation's two parts).
    pub(crate) fn bytes_for(padded: usize, most: usize) -> [usize; 2] {
        [
            padded.saturating_mul(size_of::<f32>()),
            most.saturating_mul(size_of::<f64>()),
        ]
    }
}

impl<const D: usize, R: BoxRadius<D>> Dims<D, R> {
    /// The radius a point at `at` keeps.
    #[inline(always)]
    pub(super) fn r_at(&self, at: &[f64; D]) -> f64 {
        let Some(v) = self.var.varies() else {
            return self.radius;
        };
        let r = self.var.value(at);
        if r <= self.radius {
            self.radius
        } else if r <= v.r_max {
            r
        } else {
            v.r_max
        }
    }

    /// Whether point `j` and `at` with radius `r` break the pair rule.
    #[inline(always)]
    fn breaks(&self, points: &Points, v: &Varies, j: u32, at: &[f64; D], r: f64) -> bool {
        let rr = r.max(v.radii[j as usize]);
        self.d2(&points.at(j), at) < rr * rr
    }

    /// The point below `end` that `at` (in `cell`) with radius `r` is too close to by the pair
    /// rule: the first found when `any`, else the lowest index.
    #[inline(never)]
    #[allow(clippy::too_many_arguments)]
    pub(super) fn wide(
        &self,
        points: &Points,
        v: &Varies,
        cell: &[usize; D],
        at: &[f64; D],
        r: f64,
        end: u32,
        any: bool,
    ) -> Option<u32> {
        let base = self.flat(cell);
        let s = r.max(f64::from(v.reach[base].abs()) * self.cell);
        let s2 = s * self.inv * (s * self.inv);
        let pad = self.pad as isize;
        // A point in a cell `δ` away along an axis is at least `max(|δ| − 1, 0)` cells away on
        // it; with `g` of the sum of those squares taken by other axes, this axis reaches `a`.
        let gap = |d: isize| {
            let g = (d.abs() - 1).max(0) as f64;
            g * g
        };
        let reach =
            |g: f64| (math::floor(math::sqrt((s2 - g).max(0.0)) + 1e-9) as isize + 1).min(pad);
        // The rows along axis 0, over axes 1 to D − 1 as an odometer, each axis as far as the
        // axes above it leave (`sum[k]`: the gaps of axes k and up), and from its centre out
        // (0, −1, 1, −2, 2, …: `u` counts, `zig` maps), so that the nearest rows, where a
        // blocker most often is, come first.
        let zig = |u: isize| if u % 2 == 1 { -(u + 1) / 2 } else { u / 2 };
        let mut u = [0isize; D];
        let mut lim = [0isize; D];
        let mut sum = [0.0f64; 6];
        for k in (1..D).rev() {
            lim[k] = 2 * reach(sum[k + 1]);
            sum[k] = sum[k + 1];
        }
        let mut best: Option<u32> = None;
        loop {
            let offset: isize = (1..D).map(|k| zig(u[k]) * self.stride[k] as isize).sum();
            let a = reach(if D > 1 { sum[1] } else { 0.0 });
            let start = (base as isize + offset - a) as usize;
            let len = (2 * a + 1) as usize;
            let mut t0 = 0;
            while t0 < len {
                let at0 = start + t0;
                let mut bits = self.occupancy(at0, (len - t0).min(64));
                while bits != 0 {
                    let i = at0 + bits.trailing_zeros() as usize;
                    bits &= bits - 1;
                    let j = self.index[i];
                    if j >= end || best.is_some_and(|b| j >= b) {
                        continue;
                    }
                    if self.breaks(points, v, j, at, r) {
                        if any {
                            return Some(j);
                        }
                        best = Some(j);
                    }
                }
                t0 += 64;
            }
            // The next row: the lowest axis with room steps, the axes below it start again.
            let mut k = 1;
            loop {
                if k >= D {
                    return best;
                }
                if u[k] < lim[k] {
                    u[k] += 1;
                    sum[k] = sum[k + 1] + gap(zig(u[k]));
                    break;
                }
                k += 1;
            }
            for j in (1..k).rev() {
                lim[j] = 2 * reach(sum[j + 1]);
                u[j] = 0;
                sum[j] = sum[j + 1];
            }
        }
    }

    /// A point of radius `r` at `at` (or its image on a torus): the reach of every in-bounds
    /// cell its ball meets.
    #[inline(never)]
    pub(super) fn cover(&mut self, at: [f64; D], r: f64) {
        let (cell, inv) = (self.cell, self.inv);
        let lo: [isize; D] =
            core::array::from_fn(|k| (math::floor((at[k] - r) * inv) as isize).max(0));
        let hi: [isize; D] = core::array::from_fn(|k| {
            (math::floor((at[k] + r) * inv) as isize).min(self.n[k] as isize - 1)
        });
        if (0..D).any(|k| lo[k] > hi[k]) {
            return;
        }
        let (r2, mark) = (r * r, (r * inv * OVER) as f32);
        let mut c = lo;
        loop {
            let (mut near, mut far) = (0.0, 0.0);
            for k in 0..D {
                let (a, b) = (c[k] as f64 * cell, (c[k] + 1) as f64 * cell);
                let n = (a - at[k]).max(at[k] - b).max(0.0);
                let f = (at[k] - a).abs().max((b - at[k]).abs());
                near += n * n;
                far += f * f;
            }
            if near < r2 {
                let i = self.flat(&core::array::from_fn(|k| c[k] as usize));
                let v = self.var.varies_mut().expect("a field");
                let old = v.reach[i];
                let reach = old.abs().max(mark);
                v.reach[i] = if old < 0.0 || far < r2 { -reach } else { reach };
            }
            // The next cell of the block, axis 0 fastest.
            let mut k = 0;
            loop {
                if k == D {
                    return;
                }
                if c[k] < hi[k] {
                    c[k] += 1;
                    break;
                }
                c[k] = lo[k];
                k += 1;
            }
        }
    }

    /// The gap sweep (module docs): up to [`SWEEP`] cells from where it stopped; a seed (active)
    /// in the first gap found, `Swept` when none was, `Done` once every cell is swept.
    #[inline(never)]
    pub(super) fn sweep(&mut self, points: &Points, rng: &mut Gen) -> Gap<[f64; D]> {
        let total: usize = self.n.iter().product();
        let Some(v) = self.var.varies() else {
            return Gap::Done;
        };
        let (mut k, mut last) = (v.sweep, v.last);
        let end = (k + SWEEP).min(total);
        let mut found = None;
        while k < end {
            let mut rest = k;
            k += 1;
            let cell: [usize; D] = core::array::from_fn(|a| {
                let c = rest % self.n[a];
                rest /= self.n[a];
                c
            });
            let i = self.flat(&cell);
            if self.index[i] != EMPTY || v.covered(i) {
                continue;
            }
            // Within the box's part of the cell: the last cell of an axis may be short.
            let spot: [f64; D] = core::array::from_fn(|a| {
                let corner = cell[a] as f64 * self.cell;
                let side = (self.extent[a] - corner).min(self.cell);
                corner + candidates::unit(rng) * side
            });
            if !(0..D).all(|a| spot[a] < self.extent[a]) {
                continue;
            }
            let r = self.r_at(&spot);
            if last != EMPTY && self.breaks(points, v, last, &spot, r) {
                continue;
            }
            if self.blocked(points, &cell, &spot) {
                continue;
            }
            match self.wide(points, v, &cell, &spot, r, u32::MAX, true) {
                Some(j) => last = j,
                None => {
                    found = Some((spot, r));
                    break;
                }
            }
        }
        let v = self.var.varies_mut().expect("a field");
        (v.sweep, v.last) = (k, last);
        match found {
            Some(seed) => Gap::Seed(seed, true),
            None if k < total => Gap::Swept,
            None => Gap::Done,
        }
    }
}
