//! One radius in a box of `D` dimensions, `[0, e₀) × … × [0, e_{D−1})` (1 ≤ D ≤ 5), or the torus
//! on it: the grid of `r/√D` cells, at most one point a cell, and its test.
//!
//! ```text
//!   cell i of a position x:  i_k = ⌊x_k / c⌋, c = r/√D (less 1e-12, as the plane's grid)
//!   the padded grid:         P = ⌊√D⌋ + 1 empty cells round each side, flat, axis 0 fastest:
//!                            cell (i_0, …, i_{D−1}) at Σ (i_k + P) · stride_k
//!   a point within r of x:   in a cell δ away with Σ max(|δ_k| − 1, 0)² · c² < r², |δ_k| ≤ P
//!                            (3-D: all 125 cells of the 5 × 5 × 5 block), nearest first
//! ```
//!
//! Each cell keeps its point's offset from the cell's corner in `f32` and its index, and a
//! bitmap says which cells hold one: the test of a candidate reads the bitmap a row of near cells
//! at a time (25 rows in 3-D) and measures only the points there, in `f32` with a margin, and in `f64` from the point store within it. Memory: `4D + 4`
//! bytes and a bit a padded cell (16 in 3-D), all taken at the build. On a torus, a point near a face is also
//! written, shifted by the periods, into the padding beyond the opposite face (every image of it
//! that the padding holds, up to `3^D − 1` in a corner): so a candidate's test is the same
//! everywhere, and a plain distance there is the distance the shortest way round.
//! The dense scheme's candidates are a sphere's, drawn afresh at each pick (src/coords.rs);
//! `non_crossing`, `maximal` and shapes are the plane's ([`Error::PlaneOnly`]). A radius field
//! ([`Field`], src/neighbourhood/dims/field.rs) keeps this grid, for its smallest radius, and
//! pads it as far as its largest reaches.

use alloc::vec;
use alloc::vec::Vec;

mod field;

use field::Varies;
pub use field::{BoxRadius, DimsVariableOptions, Field, Uniform};

use super::{Neighbourhood, sealed};
use crate::candidates::{self, Gen, Scheme};
use crate::domain::{Domain, below, fold, modulo, shortest};
use crate::error::Error;
use crate::math;
use crate::memory::Plan;
use crate::options::Options;
use crate::points::Points;
use crate::scheme::dense::Behind;
use crate::step::Gap;
use crate::trace::Outcome;

#[cfg(doc)]
use crate::{Sampler, SeedError};

/// A box of `D` dimensions: the neighbourhood of a [`Sampler`] built by [`Options::depth`]
/// (3-D) or [`DimsOptions`] (any `D` from 1 to 5), with one radius ([`Uniform`], the default)
/// or a field's ([`Field`], from [`DimsOptions::variable`]).
#[derive(Debug, Clone)]
pub struct Dims<const D: usize, R = Uniform> {
    pub(crate) extent: [f64; D],
    wrap: bool,
    radius: f64,
    r2: f64,
    cell: f64,
    inv: f64,
    /// `r²` in cells: `D` over the cell's shrink, squared (the fast test's units).
    r2_cells: f32,
    /// Cells an axis (without padding).
    pub(crate) n: [usize; D],
    /// The padded grid's strides.
    stride: [usize; D],
    /// Each cell's point, as its offset from the cell's corner in `f32`, in cells (what the
    /// fast test reads: half the bytes of `f64`, and the test has its margin; in cells, so that
    /// any radius from `MIN_RADIUS` to `MAX_RADIUS` keeps `f32` in its normal range); stale
    /// where empty.
    at: Vec<[f32; D]>,
    /// Each cell's point index, `EMPTY` where empty.
    index: Vec<u32>,
    /// One bit a cell: it holds a point (the fast test reads only those cells).
    occupied: Vec<u64>,
    /// The near cells (those that can hold a point within `r` of a point of the centre cell),
    /// as rows along axis 0, nearest rows first.
    rows: Vec<Row<D>>,
    /// Empty cells round each side: `⌊√D⌋ + 1` for one radius, as far as the largest radius
    /// reaches for a field (src/neighbourhood/dims/field.rs).
    pad: usize,
    /// The radius: one ([`Uniform`]) or a field's ([`Field`]).
    pub(crate) var: R,
}

/// A row of near cells along axis 0: the flat offset of its first cell, its length, and its
/// first cell's corner from the centre cell's, in cells.
#[derive(Debug, Clone, Copy)]
struct Row<const D: usize> {
    start: isize,
    len: u32,
    corner: [f32; D],
}

/// The fast test's margin on `d²`, relative to `r²`: it decides where `d²` in `f32` is more than
/// this off `r²`, and the exact test in `f64` decides the rest. In cells, `r²` is about `D` and
/// the `f32` error on `d²` under 3e-6 of it (offsets within a cell, corners within 3 cells,
/// 24-bit mantissas), whatever the radius: in lengths, an `r²` under 1e-38 or over 3e38 would
/// leave `f32`'s normal range.
const MARGIN: f32 = 1e-5;

const EMPTY: u32 = u32::MAX;

/// How many cells away, along each axis, `nearest` reads before it falls back to every point.
const NEAREST_SHELLS: usize = 3;

/// How to build a [`Sampler`] in `D` dimensions: the box `[0, e₀) × … × [0, e_{D−1})`, the
/// radius, and the settings that mean something there. Made by [`Options::depth`] (3-D, the
/// plane's width and height and a depth) or [`DimsOptions::new`] (any `D` from 1 to 5).
///
/// ```
/// use poisson_tree::{DimsOptions, Scheme};
/// let mut s = DimsOptions::new([40.0, 30.0, 20.0, 10.0], 3.0).seed(2).scheme(Scheme::Dense).build()?;
/// s.fill();
/// let p = s.positions_d();
/// for i in 0..p.len() {
///     for j in 0..i {
///         let d2: f64 = (0..4).map(|k| (p[i][k] - p[j][k]).powi(2)).sum();
///         assert!(d2 >= 9.0);
///     }
/// }
/// # Ok::<(), poisson_tree::Error>(())
/// ```
#[must_use]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DimsOptions<const D: usize> {
    pub(crate) options: Options,
    pub(crate) extent: [f64; D],
}

impl Options {
    /// The same settings in three dimensions: the box `[0, width) × [0, height) × [0, depth)`,
    /// points `[x, y, z]` ([`DimsOptions`]). `non_crossing` and `maximal` are the plane's.
    ///
    /// ```
    /// let mut s = poisson_tree::Options::new(20.0, 20.0, 2.0).seed(1).depth(20.0).build()?;
    /// s.fill();
    /// let p = s.positions(); // x, y, z of point i at 3i, 3i + 1, 3i + 2
    /// assert_eq!(p.len(), 3 * s.len());
    /// assert!(s.len() > 300 && p.iter().all(|&c| (0.0..20.0).contains(&c)));
    /// # Ok::<(), poisson_tree::Error>(())
    /// ```
    pub fn depth(self, depth: f64) -> DimsOptions<3> {
        DimsOptions {
            options: self,
            extent: [self.width, self.height, depth],
        }
    }
}

impl<const D: usize> DimsOptions<D> {
    /// The box `[0, extent[0]) × … × [0, extent[D − 1])` and the minimum distance; the other
    /// settings as [`Options::new`]'s.
    pub fn new(extent: [f64; D], radius: f64) -> DimsOptions<D> {
        let side = |k: usize| extent.get(k).copied().unwrap_or(1.0);
        DimsOptions {
            options: Options::new(side(0), side(1), radius),
            extent,
        }
    }

    /// As [`Options::tries`].
    pub fn tries(mut self, tries: u32) -> Self {
        self.options = self.options.tries(tries);
        self
    }

    /// As [`Options::seed`].
    pub fn seed(mut self, seed: u64) -> Self {
        self.options = self.options.seed(seed);
        self
    }

    /// As [`Options::scheme`]: the dense scheme's candidates lie on the sphere of radius
    /// `r(1 + ε)`, `k` of them covering it (3-D: a spherical Fibonacci lattice), turned at
    /// random at each pick.
    pub fn scheme(mut self, scheme: Scheme) -> Self {
        self.options = self.options.scheme(scheme);
        self
    }

    /// As [`Options::wrap`]: the torus in `D` dimensions (every side at least `4 × radius`).
    pub fn wrap(mut self, on: bool) -> Self {
        self.options = self.options.wrap(on);
        self
    }

    /// As [`Options::max_cells`] (the cap counts the padded grid's cells).
    pub fn max_cells(mut self, cells: u64) -> Self {
        self.options = self.options.max_cells(cells);
        self
    }

    /// As [`Options::dense_epsilon`].
    pub fn dense_epsilon(mut self, epsilon: f64) -> Self {
        self.options = self.options.dense_epsilon(epsilon);
        self
    }
}

/// `⌊√D⌋ + 1`: the most cells away, along one axis, that a point within `r` can lie.
const fn reach(d: usize) -> usize {
    let mut s = 0;
    while (s + 1) * (s + 1) <= d {
        s += 1;
    }
    s + 1
}

/// The volume of the unit ball in `d` dimensions.
fn unit_ball(d: usize) -> f64 {
    let (mut a, mut b) = (1.0, 2.0); // V₀, V₁
    for k in 2..=d {
        (a, b) = (b, a * core::f64::consts::TAU / k as f64);
    }
    if d == 0 { a } else { b }
}

impl<const D: usize, R> sealed::Sealed for Dims<D, R> {}

impl<const D: usize> Dims<D> {
    /// The padding of one radius: the near cells' reach.
    pub(crate) const PAD: usize = reach(D);

    /// Cells an axis, and the padded grid's cells (`TooManyCells` past the cap).
    pub(crate) fn sides(o: &DimsOptions<D>) -> Result<([usize; D], usize), Error> {
        Self::padded(o, Self::PAD)
    }

    /// What the grid will allocate, and the most points (see [`Dims::plan_padded`]).
    pub(crate) fn plan(o: &DimsOptions<D>) -> Result<Plan, Error> {
        Self::plan_padded(o, Self::PAD)
    }

    pub(crate) fn new(o: &DimsOptions<D>) -> Dims<D> {
        Dims::with(o, Self::PAD, Uniform)
    }
}

impl<const D: usize, R> Dims<D, R> {
    pub(crate) fn cell_for(radius: f64) -> f64 {
        radius / math::sqrt(D as f64) * (1.0 - 1e-12)
    }

    /// Cells an axis, and the cells of the grid padded by `pad` round each side
    /// (`TooManyCells` past the cap).
    pub(crate) fn padded(o: &DimsOptions<D>, pad: usize) -> Result<([usize; D], usize), Error> {
        let cell = Self::cell_for(o.options.radius);
        let n: [f64; D] = core::array::from_fn(|k| math::ceil(o.extent[k] / cell).max(1.0));
        let padded: f64 = n.iter().map(|&c| c + 2.0 * pad as f64).product();
        if padded > o.options.max_cells as f64 || padded > (isize::MAX / 64) as f64 {
            return Err(Error::TooManyCells(padded));
        }
        Ok((core::array::from_fn(|k| n[k] as usize), padded as usize))
    }

    /// What the grid will allocate, and the most points: one a cell, and no more than balls of
    /// radius `r/2` (disjoint) fill of the box grown by `r/2` round.
    #[inline(never)]
    #[cfg_attr(pt_size, optimize(size))]
    pub(crate) fn plan_padded(o: &DimsOptions<D>, pad: usize) -> Result<Plan, Error> {
        let (n, padded) = Self::padded(o, pad)?;
        let r = o.options.radius;
        let room: f64 = o.extent.iter().map(|&e| e + r).product();
        let ball = unit_ball(D) * (0..D).map(|_| 0.5 * r).product::<f64>();
        // Past what a usize holds (or 0/0 and ∞/∞ at the radius range's ends), the cells bound.
        let packing = room / ball * (1.0 + 1e-9);
        let packing = if packing.is_finite() {
            packing as usize
        } else {
            usize::MAX
        };
        let packing = packing.saturating_add(1);
        let cells: usize = n.iter().product();
        Ok(Plan {
            most: packing.min(cells),
            bytes: [
                padded * size_of::<[f32; D]>(),
                padded * size_of::<u32>(),
                Self::rows(&n, pad).len() * size_of::<Row<D>>(),
                Self::words(padded) * size_of::<u64>(),
                0,
                0,
            ],
            look_ahead: false,
        })
    }

    fn strides(n: &[usize; D], pad: usize) -> [usize; D] {
        let mut stride = [1; D];
        for k in 1..D {
            stride[k] = stride[k - 1] * (n[k - 1] + 2 * pad);
        }
        stride
    }

    /// Words of the bitmap of `padded` cells (one spare, which a row's read may touch).
    fn words(padded: usize) -> usize {
        padded / 64 + 2
    }

    /// The near cells as rows along axis 0, nearest rows first. A cell `δ` away is near when
    /// `Σ max(|δ_k| − 1, 0)² · c² < r²`, with `c² = r²/D` less a hair: when that sum is at most
    /// `D`. Along axis 0 that is `|δ_0| ≤ a` for the row's `a`.
    #[cfg_attr(pt_size, optimize(size))]
    fn rows(n: &[usize; D], pad: usize) -> Vec<Row<D>> {
        let stride = Self::strides(n, pad);
        let p = reach(D) as isize;
        let side = 2 * p + 1;
        let gap = |d: isize| d.unsigned_abs().saturating_sub(1).pow(2);
        let mut rows: Vec<(usize, isize, u32, [isize; D])> = Vec::new();
        for c in 0..side.pow(D as u32 - 1) {
            let (mut rest, mut sum, mut far, mut flat) = (c, 0usize, 0usize, 0isize);
            let mut deltas = [0isize; D];
            for (k, &s) in stride.iter().enumerate().skip(1) {
                let d = rest % side - p;
                rest /= side;
                sum += gap(d);
                far += d.unsigned_abs().pow(2);
                flat += d * s as isize;
                deltas[k] = d;
            }
            if sum <= D {
                let a = (0..=p).rev().find(|&d| sum + gap(d) <= D).unwrap_or(0);
                rows.push((far, flat, a as u32, deltas));
            }
        }
        // Nearest rows first: a candidate's blocker is most often there. An insertion sort, once a
        // build: the slice sorts are kilobytes of `.wasm`.
        for i in 1..rows.len() {
            let mut j = i;
            while j > 0 && (rows[j].0, rows[j].1) < (rows[j - 1].0, rows[j - 1].1) {
                rows.swap(j, j - 1);
                j -= 1;
            }
        }
        rows.into_iter()
            .map(|(_, flat, a, deltas)| Row {
                start: flat - a as isize,
                len: 2 * a + 1,
                corner: core::array::from_fn(|k| {
                    if k == 0 {
                        -(a as f32)
                    } else {
                        deltas[k] as f32
                    }
                }),
            })
            .collect()
    }

    /// The grid of planned options `o`, padded by `pad`, with the radius `var`.
    #[inline(never)]
    #[cfg_attr(pt_size, optimize(size))]
    pub(crate) fn with(o: &DimsOptions<D>, pad: usize, var: R) -> Dims<D, R> {
        let (n, padded) = Self::padded(o, pad).expect("planned");
        let cell = Self::cell_for(o.options.radius);
        Dims {
            extent: o.extent,
            wrap: cfg!(feature = "wrap") && o.options.wrap,
            radius: o.options.radius,
            r2: o.options.radius * o.options.radius,
            cell,
            inv: 1.0 / cell,
            r2_cells: ((o.options.radius / cell) * (o.options.radius / cell)) as f32,
            n,
            stride: Self::strides(&n, pad),
            at: vec![[0.0; D]; padded],
            index: vec![EMPTY; padded],
            occupied: vec![0; Self::words(padded)],
            rows: Self::rows(&n, pad),
            pad,
            var,
        }
    }

    /// Each axis's cell of an in-bounds position.
    #[inline(always)]
    fn cell(&self, at: &[f64; D]) -> [usize; D] {
        core::array::from_fn(|k| ((at[k] * self.inv) as usize).min(self.n[k] - 1))
    }

    /// The padded grid's flat index of a cell.
    #[inline(always)]
    fn flat(&self, cell: &[usize; D]) -> usize {
        (0..D).map(|k| (cell[k] + self.pad) * self.stride[k]).sum()
    }

    /// Squared distance, the shortest way round on a torus.
    #[inline(always)]
    fn d2(&self, a: &[f64; D], b: &[f64; D]) -> f64 {
        (0..D)
            .map(|k| {
                let d = a[k] - b[k];
                let d = if self.wrap {
                    shortest(d, self.extent[k])
                } else {
                    d
                };
                d * d
            })
            .sum()
    }

    /// The fast test: a point of the near cells closer than `r` to `at` (in cell `cell`), in
    /// `f32` from the offsets, and where that is too close to call, in `f64` from the points.
    /// Out of line: the classic and the dense loop share one copy (the `.wasm`'s size).
    #[inline(never)]
    pub(super) fn blocked(&self, points: &Points, cell: &[usize; D], at: &[f64; D]) -> bool {
        let base = self.flat(cell) as isize;
        let x: [f32; D] = core::array::from_fn(|k| (at[k] * self.inv - cell[k] as f64) as f32);
        let r2 = self.r2_cells;
        let (sure, unsure) = (r2 * (1.0 - MARGIN), r2 * (1.0 + MARGIN));
        self.rows.iter().any(|row| {
            let start = (base + row.start) as usize;
            // `occupancy`'s read, written out here: the one radius's step measured slower
            // through the helper (an A/B against the commit before, in one process).
            let (w, b) = (start / 64, start % 64);
            let mut bits = self.occupied[w] >> b;
            if b != 0 {
                bits |= self.occupied[w + 1] << (64 - b);
            }
            bits &= (1u64 << row.len) - 1;
            while bits != 0 {
                let t = bits.trailing_zeros();
                let q = &self.at[start + t as usize];
                let mut d2 = 0.0;
                for k in 0..D {
                    let corner = if k == 0 {
                        row.corner[0] + t as f32
                    } else {
                        row.corner[k]
                    };
                    let d = q[k] + corner - x[k];
                    d2 += d * d;
                }
                if d2 < sure || (d2 < unsure && self.exactly(points, start + t as usize, at)) {
                    return true;
                }
                bits &= bits - 1;
            }
            false
        })
    }

    /// The occupancy bits of the `len` cells (1 to 64) from flat cell `start`, the first lowest.
    #[inline(always)]
    pub(super) fn occupancy(&self, start: usize, len: usize) -> u64 {
        let (w, b) = (start / 64, start % 64);
        let mut bits = self.occupied[w] >> b;
        if b != 0 {
            bits |= self.occupied[w + 1] << (64 - b);
        }
        bits & (u64::MAX >> (64 - len))
    }

    /// The exact test of one cell's point against `at`, in `f64` (the shortest way round).
    #[cold]
    #[inline(never)]
    fn exactly(&self, points: &Points, i: usize, at: &[f64; D]) -> bool {
        let there: [f64; D] = points.at(self.index[i]);
        self.d2(&there, at) < self.r2
    }

    /// The exact test, for a seed and a trace: the lowest index below `end` of a point closer
    /// than `r` to `at` (on a torus, the shortest way round).
    #[inline(never)]
    #[cfg_attr(pt_size, optimize(size))]
    fn conflict(&self, points: &Points, at: &[f64; D], end: u32) -> Option<u32> {
        let base = self.flat(&self.cell(at)) as isize;
        let mut best: Option<u32> = None;
        for row in &self.rows {
            for d in 0..row.len as isize {
                let j = self.index[(base + row.start + d) as usize];
                if j != EMPTY && j < end && best.is_none_or(|b| j < b) {
                    let there: [f64; D] = points.at(j);
                    if self.d2(&there, at) < self.r2 {
                        best = Some(j);
                    }
                }
            }
        }
        best
    }

    /// The point nearest to `at` (any finite position: off the box by plain distance; on a
    /// torus, modulo the periods and the shortest way round), ties to the lower index: the
    /// cells up to `NEAREST_SHELLS` away first (343 in 3-D), then, if nothing lies nearer than
    /// they reach, every point (a query far off the points; one pass over them).
    #[inline(never)]
    #[cfg_attr(pt_size, optimize(size))]
    pub(crate) fn nearest(&self, points: &Points, at: [f64; D]) -> Option<u32> {
        if points.len() == 0 || !at.iter().all(|v| v.is_finite()) {
            return None;
        }
        let q: [f64; D] = if self.wrap {
            core::array::from_fn(|k| modulo(at[k], self.extent[k]))
        } else {
            at
        };
        let centre: [isize; D] = core::array::from_fn(|k| {
            ((q[k] * self.inv).max(0.0) as isize).min(self.n[k] as isize - 1)
        });
        let mut best: Option<(f64, u32)> = None;
        let consider = |j: u32, best: &mut Option<(f64, u32)>| {
            let d2 = self.d2(&points.at(j), &q);
            if best.is_none_or(|(b, i)| d2 < b || (d2 == b && j < i)) {
                *best = Some((d2, j));
            }
        };
        let (s, side) = (NEAREST_SHELLS as isize, 2 * NEAREST_SHELLS as isize + 1);
        'cells: for c in 0..side.pow(D as u32) {
            let mut rest = c;
            let mut cell = [0usize; D];
            for k in 0..D {
                let n = self.n[k] as isize;
                let i = centre[k] + rest % side - s;
                rest /= side;
                cell[k] = if self.wrap {
                    i.rem_euclid(n) as usize
                } else if (0..n).contains(&i) {
                    i as usize
                } else {
                    continue 'cells;
                };
            }
            let j = self.index[self.flat(&cell)];
            if j != EMPTY {
                consider(j, &mut best);
            }
        }
        // A point beyond the shells is `NEAREST_SHELLS` cells away or more (one less on a torus,
        // whose last cell of an axis may be short): nearer than that, the best is the nearest.
        let reach = (NEAREST_SHELLS - usize::from(self.wrap)) as f64 * self.cell;
        if best.is_none_or(|(d2, _)| d2 >= reach * reach) {
            for j in 0..points.len() as u32 {
                consider(j, &mut best);
            }
        }
        best.map(|(_, j)| j)
    }

    /// Write the point `index` at `at` (a position or, on a torus, an image of one in the
    /// padding) into cell `i`.
    #[inline(always)]
    fn put(&mut self, i: usize, corner: [f64; D], at: [f64; D], index: u32) {
        self.at[i] = core::array::from_fn(|k| ((at[k] - corner[k]) * self.inv) as f32);
        self.index[i] = index;
        self.occupied[i / 64] |= 1 << (i % 64);
    }

    /// The torus's images of `at` that the padding holds: `f(self, flat cell, the cell's
    /// corner, the image)` for each (up to `3^D − 1`).
    #[inline(never)]
    #[cfg_attr(pt_size, optimize(size))]
    fn images(&mut self, at: [f64; D], mut f: impl FnMut(&mut Self, usize, [f64; D], [f64; D])) {
        let pad = self.pad as f64 * self.cell;
        for m in 0..3usize.pow(D as u32) {
            let mut rest = m;
            let mut image = at;
            let (mut shifted, mut held) = (false, true);
            for (k, v) in image.iter_mut().enumerate() {
                let s = (rest % 3) as f64 - 1.0;
                rest /= 3;
                if s != 0.0 {
                    shifted = true;
                    *v += s * self.extent[k];
                    let top = self.n[k] as f64 * self.cell + pad;
                    held &= *v >= -pad && *v < top;
                }
            }
            if shifted && held {
                let cell: [isize; D] = core::array::from_fn(|k| {
                    let c = math::floor(image[k] * self.inv) as isize + self.pad as isize;
                    c.clamp(0, (self.n[k] + 2 * self.pad) as isize - 1)
                });
                let i = (0..D).map(|k| cell[k] as usize * self.stride[k]).sum();
                let corner =
                    core::array::from_fn(|k| (cell[k] - self.pad as isize) as f64 * self.cell);
                f(self, i, corner, image);
            }
        }
    }
}

impl<const D: usize, R: BoxRadius<D>> Neighbourhood for Dims<D, R> {
    type P = [f64; D];
    type Probe = ();
    const WALKS: bool = false;

    #[inline(always)]
    fn radius_at(&self, at: [f64; D]) -> f64 {
        self.r_at(&at)
    }

    #[inline(always)]
    fn radius_of(&self, i: u32) -> f64 {
        self.var
            .varies()
            .map_or(self.radius, |v| v.radii[i as usize])
    }

    #[inline(always)]
    fn probe(&mut self, _: &Points, _: &Domain, _: [f64; D], _: Option<(u32, Behind)>) {}

    #[inline(always)]
    fn fits<const DENSE: bool>(
        &self,
        _: &(),
        points: &Points,
        _: &Domain,
        p: [f64; D],
        o: [f64; D],
    ) -> Option<([f64; D], f64)> {
        let mut c: [f64; D] = core::array::from_fn(|k| p[k] + o[k]);
        if self.wrap {
            for (v, &e) in c.iter_mut().zip(&self.extent) {
                *v = fold(*v, e);
            }
        }
        if !(0..D).all(|k| c[k] >= 0.0 && c[k] < self.extent[k]) {
            return None;
        }
        let cell = self.cell(&c);
        // A field's cell held whole by one ball takes no point: rejected at a glance.
        if self
            .var
            .varies()
            .is_some_and(|v| v.covered(self.flat(&cell)))
        {
            return None;
        }
        // Closer than the smallest radius is too close for any: the fast test first.
        if self.blocked(points, &cell, &c) {
            return None;
        }
        match self.var.varies() {
            None => Some((c, self.radius)),
            Some(v) => {
                let r = self.r_at(&c);
                self.wide(points, v, &cell, &c, r, u32::MAX, true)
                    .is_none()
                    .then_some((c, r))
            }
        }
    }

    fn exact(
        &self,
        points: &Points,
        _: &Domain,
        at: [f64; D],
        end: u32,
        _parent: Option<[f64; D]>,
    ) -> Outcome {
        match self.var.varies() {
            None => self.conflict(points, &at, end),
            Some(v) => self.wide(points, v, &self.cell(&at), &at, self.r_at(&at), end, false),
        }
        .map_or(Outcome::Accepted, Outcome::TooClose)
    }

    #[inline(always)]
    fn gap_pass(&self) -> bool {
        self.var.varies().is_some()
    }

    fn gap(&mut self, points: &Points, _: &Domain, rng: &mut Gen) -> Gap<[f64; D]> {
        if self.var.varies().is_none() {
            return Gap::Done;
        }
        self.sweep(points, rng)
    }

    #[inline]
    fn insert(&mut self, at: [f64; D], r: f64, index: u32) {
        let cell = self.cell(&at);
        let corner = core::array::from_fn(|k| cell[k] as f64 * self.cell);
        self.put(self.flat(&cell), corner, at, index);
        if let Some(v) = self.var.varies_mut() {
            v.radii.push(r);
            self.cover(at, r);
        }
        if self.wrap {
            self.images(at, |grid, i, corner, image| {
                grid.put(i, corner, image, index);
                if R::VARIES {
                    grid.cover(image, r);
                }
            });
        }
    }

    fn clear(&mut self) {
        self.index.fill(EMPTY);
        self.occupied.fill(0);
        if let Some(v) = self.var.varies_mut() {
            v.clear();
        }
    }

    fn bytes(&self) -> usize {
        self.at.capacity() * size_of::<[f32; D]>()
            + self.index.capacity() * size_of::<u32>()
            + self.occupied.capacity() * size_of::<u64>()
            + self.rows.capacity() * size_of::<Row<D>>()
            + self.var.varies().map_or(0, Varies::bytes)
    }

    fn gaps_over(&self, _points: usize) -> bool {
        self.var
            .varies()
            .is_none_or(|v| v.sweep >= self.n.iter().product())
    }

    fn radius(&self) -> f64 {
        self.radius
    }

    fn max_radius(&self) -> f64 {
        self.var.varies().map_or(self.radius, |v| v.r_max)
    }

    fn non_crossing(&self) -> bool {
        false
    }

    fn maximal(&self) -> bool {
        false
    }

    fn cell_size(&self) -> f64 {
        self.cell
    }

    #[inline(always)]
    fn in_bounds(&self, _: &Domain, at: [f64; D]) -> bool {
        // Written so that NaN fails every comparison and lands out of bounds.
        (0..D).all(|k| at[k] >= 0.0 && at[k] < self.extent[k])
    }

    #[inline(always)]
    fn inside(&self, domain: &Domain, at: [f64; D]) -> bool {
        self.in_bounds(domain, at)
    }

    fn uniform(&self, _: &Domain, rng: &mut Gen) -> [f64; D] {
        core::array::from_fn(|k| {
            let e = self.extent[k];
            below(candidates::unit(rng) * e, e)
        })
    }
}
