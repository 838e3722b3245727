//! Variable radius: a radius `r(x, y)` that varies over the domain between `r_min` and `r_max`,
//! for stippling and density maps.
//!
//! **The pair rule.** Every two points `p`, `q` are at least `max(r(p), r(q))` apart, where
//! `r(p)` is the radius at `p` when it was placed (kept in [`Sampler::radii`](crate::Sampler::radii)). A point's
//! candidates lie in `[r(p), 2r(p))` around it, uniform by area, as in classic Bridson.
//!
//! ```text
//!   grid cell = r_min/√2 (one point a cell, as every pair is ≥ r_min apart)
//!   a candidate q checks every cell within reach = max(r(q), R) of it, R the largest
//!   radius of any disc that reaches into q's cell (kept per cell as it is placed):
//!
//!      . . . . . . .      the cells that can hold a point within reach,
//!      . . . . . . .      nearest first (`variable/rings.rs`)
//!      . . . q . . .
//!      . . . . . . .      a point s there blocks q if |qs| < max(r(q), r(s))
//! ```
//!
//! **Gaps.** A candidate lies under `2r(p)` from its parent, so growth cannot cross into a region
//! where the radius is `2r(p)` or more (a raster with a hard edge, dark beside light): that
//! region would stay empty. So when the active list runs out, a sweep goes over the grid, cell
//! by cell, and tries one random spot in every empty cell that no point's disc wholly covers; a
//! spot that keeps the pair rule becomes a seed (group 0, no parent, like the automatic first
//! one) and Bridson grows from it. A step sweeps at most 4096 cells; one that finds no gap
//! returns [`Step::Swept`](crate::Step::Swept). The sweep is near-free where the radius is large: placing a point
//! marks the cells inside its disc, which also rejects candidates there at a glance.
//!
//! The step API is every [`Sampler`](crate::Sampler)'s: `step`, `step_traced`, `fill`, seeds with groups,
//! parents; without `non_crossing` (not built yet).
//!
//! **Schemes.** Both of the fixed radius's: classic, candidates uniform by area in
//! `[r(p), 2r(p))`, each drawn afresh; and dense ([`Scheme::Dense`](crate::Scheme::Dense)), candidates at
//! `r(p)(1 + ε)`, one turn of `2π/k` apart, with the stateful heading (`scheme/dense.rs`). Dense
//! candidates hug the point's disc, so its sets are larger (in points) for the same field, at
//! about classic's cost a point: the like of poisson-disk-sampling's variable mode, which puts
//! its candidates on the circle of the parent's radius (docs/performance.md, Variable radius).
//!
//! **Tiling.** With [`Options::wrap`](crate::Options::wrap) the domain is a torus, as for a fixed radius: distances are
//! the shortest way round, candidates that leave one side come in at the other, and the set
//! repeated every `width` and `height` keeps the pair rule across the seams (give a radius
//! field that is periodic too, or the density jumps at the seam; the rule holds either way).
//! Width and height must be at least `4 × r_max`. A candidate within reach of an edge is tested
//! at each of its images across the near edges, against the grid as it is.
//!
//! ```
//! use poisson_tree::{Options, Step};
//! // Radius 2 on the left, 8 on the right.
//! let mut s = Options::new(200.0, 100.0, 2.0).seed(1).variable(8.0, |x: f64, _y: f64| 2.0 + 6.0 * x / 200.0).build()?;
//! s.fill();
//! let (p, r) = (s.positions(), s.radii());
//! for i in 0..s.len() {
//!     for j in 0..i {
//!         let d = (p[2 * i] - p[2 * j]).hypot(p[2 * i + 1] - p[2 * j + 1]);
//!         assert!(d >= r[i].max(r[j]));
//!     }
//! }
//! # Ok::<(), poisson_tree::Error>(())
//! ```

use super::rings::Rings;
#[cfg(feature = "maximal")]
mod maximal;
use super::{Neighbourhood, Plane, sealed};
use crate::candidates::{Gen, Scheme};
use crate::domain::{Domain, fold};
use crate::error::Error;
use crate::grid::Grid;
use crate::math;
use crate::memory::{Plan, Reserved};
use crate::options::Options;
use crate::points::Points;
use crate::scheme::dense::Behind;
use crate::step::Gap;
use crate::trace::Outcome;
use alloc::boxed::Box;
use alloc::vec;
use alloc::vec::Vec;
use rand::Rng;

#[cfg(doc)]
use crate::Sampler;

#[cfg(test)]
#[path = "variable_tests.rs"]
mod tests;

/// Grids above this many cells outgrow the caches, and a classic step is long enough
/// to hide fetching the next one's neighbourhood: the step draws its next pick early and reads
/// the cells around it (`touch`): faster in wasm for a grid laid out row by row (this one; the
/// fixed radius's grid is banded and goes without: docs/history.md, sessions 7 and 15).
const LOOK_AHEAD_CELLS: usize = 1 << 20;

/// A cell with no point.
const EMPTY: u32 = u32::MAX;
/// A cell with no point that lies wholly inside some point's disc: nothing can go there.
const COVERED: u32 = u32::MAX - 1;
/// A cell with no point, with a hint: `HINT | s`, the disc of point `s` (the last placed of
/// those) holds the cell's centre, so `s` likely blocks a spot there. Points from `HINT - 2` on
/// leave no hint. A cell value below `HINT` is a point.
const HINT: u32 = 1 << 31;
/// Whether a cell with value `c` is open: no point, and not wholly inside a disc.
#[inline(always)]
fn open(c: u32) -> bool {
    c >= HINT && c != COVERED
}

/// The codes of a cell's reach (see `Variable::reach`): 0 (none), then 255 steps of a
/// geometric scale from `r_min` to `r_max`.
const REACH_CODES: usize = 256;
/// The side of a block of cells (`Variable::blocks`), in cells.
const BLOCK: usize = 16;
/// A search reaching farther than this many cells goes block by block: where the radius is
/// large and the points are far apart, a cell-by-cell search read thousands of empty cells
/// before its first point, so one `stepIterations(2000)` could run for seconds (docs/
/// performance.md, Radius ratio).
const WIDE: f64 = 24.0;
/// The most cells one step's gap sweep looks at.
const SWEEP: usize = 4096;

/// A radius that varies over the domain. Any `Fn(f64, f64) -> f64` is one; so is a [`Raster`].
/// Values are clamped to `[r_min, r_max]`; NaN counts as `r_max`.
pub trait RadiusField {
    /// The radius at `(x, y)`, a point of the domain.
    fn radius(&self, x: f64, y: f64) -> f64;

    /// Heap bytes the field holds, which [`Sampler::memory_bytes`] counts (0 for a closure; a
    /// [`Raster`]'s values).
    fn bytes(&self) -> usize {
        0
    }

    /// The field as a raster, if it is one: constant over each pixel, which is what lets the
    /// maximal pass prove a gap closed (a closure's radius is known only where it is asked).
    #[doc(hidden)]
    fn raster(&self) -> Option<&Raster> {
        None
    }
}

impl<F: Fn(f64, f64) -> f64> RadiusField for F {
    #[inline]
    fn radius(&self, x: f64, y: f64) -> f64 {
        self(x, y)
    }
}

/// A raster of radii, `cols × rows`, row-major, stretched over the domain `width × height`:
/// pixel `(i, j)` gives the radius on `[i·width/cols, (i+1)·width/cols) × [j·height/rows, …)`.
///
/// ```
/// use poisson_tree::{Options, Raster};
/// let radii = Raster::new(100.0, 100.0, 2, 1, vec![2.0, 6.0])?; // left half 2, right half 6
/// assert_eq!((radii.min(), radii.max()), (2.0, 6.0));
/// let mut s = Options::new(100.0, 100.0, radii.min()).seed(3).raster(radii).build()?;
/// s.fill();
/// assert!(s.radii().iter().all(|&r| r == 2.0 || r == 6.0));
/// # Ok::<(), poisson_tree::Error>(())
/// ```
#[derive(Debug, Clone)]
pub struct Raster {
    pub(crate) cols: usize,
    rows: usize,
    data: Vec<f32>,
    sx: f64,
    sy: f64,
    min: f64,
    max: f64,
}

impl Raster {
    /// Its columns and rows, and pixels a unit of the domain along each axis: pixel `(i, j)`
    /// spans `[i / sx, (i + 1) / sx) × [j / sy, (j + 1) / sy)`.
    #[cfg_attr(not(feature = "maximal"), allow(dead_code))]
    pub(crate) fn pixels(&self) -> (usize, usize, f64, f64) {
        (self.cols, self.rows, self.sx, self.sy)
    }

    /// The radius of pixel `(i, j)`.
    #[cfg_attr(not(feature = "maximal"), allow(dead_code))]
    pub(crate) fn at(&self, i: usize, j: usize) -> f64 {
        f64::from(self.data[j * self.cols + i])
    }

    /// The raster, or [`Error::Raster`] when `data` is not `cols × rows` long (both ≥ 1) or a
    /// value is not a finite number > 0, and [`Error::Width`] / [`Error::Height`] for the domain.
    pub fn new(
        width: f64,
        height: f64,
        cols: usize,
        rows: usize,
        data: Vec<f32>,
    ) -> Result<Raster, Error> {
        if !(width.is_finite() && width > 0.0) {
            return Err(Error::Width(width));
        }
        if !(height.is_finite() && height > 0.0) {
            return Err(Error::Height(height));
        }
        let (min, max) = Raster::check(cols, rows, &data)?;
        Ok(Raster {
            cols,
            rows,
            data,
            sx: cols as f64 / width,
            sy: rows as f64 / height,
            min,
            max,
        })
    }

    /// What [`new`](Raster::new) would say about `data` as `cols × rows` radii, without taking
    /// it: the smallest and largest value, or [`Error::Raster`].
    #[cfg_attr(pt_size, optimize(size))]
    pub fn check(cols: usize, rows: usize, data: &[f32]) -> Result<(f64, f64), Error> {
        if cols == 0 || rows == 0 || cols.checked_mul(rows) != Some(data.len()) {
            return Err(Error::Raster);
        }
        let (mut min, mut max) = (f64::INFINITY, 0.0f64);
        for &v in data {
            let v = f64::from(v);
            if !(v.is_finite() && v > 0.0) {
                return Err(Error::Raster);
            }
            min = min.min(v);
            max = max.max(v);
        }
        Ok((min, max))
    }

    /// The smallest radius in the raster.
    #[must_use]
    pub fn min(&self) -> f64 {
        self.min
    }

    /// The largest radius in the raster.
    #[must_use]
    pub fn max(&self) -> f64 {
        self.max
    }
}

impl RadiusField for Raster {
    fn bytes(&self) -> usize {
        self.data.capacity() * size_of::<f32>()
    }

    fn raster(&self) -> Option<&Raster> {
        Some(self)
    }

    #[inline]
    fn radius(&self, x: f64, y: f64) -> f64 {
        // `as` saturates: a NaN or negative coordinate gives 0, one past the end the last pixel.
        let i = ((x * self.sx) as usize).min(self.cols - 1);
        let j = ((y * self.sy) as usize).min(self.rows - 1);
        f64::from(self.data[j * self.cols + i])
    }
}

/// How to build a variable-radius [`Sampler`]: [`Options`] (its `radius` is `r_min`) with `r_max` and the
/// field. Made by [`Options::variable`] or [`Options::raster`].
#[must_use]
#[derive(Clone)]
pub struct VariableOptions<F> {
    pub(crate) options: Options,
    pub(crate) r_max: f64,
    pub(crate) field: F,
}

impl Options {
    /// A variable radius from `field`, between this options' `radius` (`r_min`) and `r_max`.
    /// See the [`variable`](crate::variable) module for the pair rule.
    pub fn variable<F: RadiusField>(self, r_max: f64, field: F) -> VariableOptions<F> {
        VariableOptions {
            options: self,
            r_max,
            field,
        }
    }

    /// A variable radius from a [`Raster`]; `r_max` is the raster's largest value.
    pub fn raster(self, raster: Raster) -> VariableOptions<Raster> {
        let r_max = raster.max();
        self.variable(r_max, raster)
    }
}

// By hand: a closure field has no `Debug`, and `unwrap_err` on a build wants one.
impl<F> core::fmt::Debug for VariableOptions<F> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("VariableOptions")
            .field("options", &self.options)
            .field("r_max", &self.r_max)
            .finish_non_exhaustive()
    }
}

/// A radius that varies over the domain: the neighbourhood of a [`Sampler`] built from
/// [`Options::variable`] or [`Options::raster`] (module docs).
#[derive(Clone)]
pub struct Variable<F> {
    field: F,
    r_min: f64,
    r_max: f64,
    /// The largest radius placed so far, at most `r_max`: how near an edge a candidate on a
    /// torus must be for its images across it to be tested.
    r_seen: f64,
    pub(crate) cell: f64,
    inv_cell: f64,
    pub(crate) cols: usize,
    rows: usize,
    /// One point index per cell, or `EMPTY`, or `COVERED` (no point, inside a point's disc),
    /// or `HINT | s` (no point, and a point likely to block a spot there).
    pub(crate) cells: Vec<u32>,
    /// Points per block of `BLOCK × BLOCK` cells, row by row (`bcols` blocks a row): a search
    /// wider than `WIDE` cells goes block by block, skipping the empty ones (see `blocker`).
    blocks: Vec<u32>,
    bcols: usize,
    /// The gap sweep's next cell (see the module docs); `cells.len()` when it is over.
    sweep: usize,
    /// The point that blocked the sweep's last blocked spot (`EMPTY`: none yet).
    last: u32,
    /// Per cell, a bound on the largest radius of any point whose disc reaches into it, as a
    /// code into `reach_of` (0: none), rounded up: a candidate there is within that point's
    /// radius of it, so the candidate need look only that far, not `r_max` (one byte a cell).
    pub(crate) reach: Vec<u8>,
    /// What each reach code stands for: 0, then `r_min` to `r_max` in 255 geometric steps,
    /// each a hair over its radius. Geometric, not linear: on a linear scale (`r_max / 255` a
    /// step) every small disc at a ratio of 10⁶ reached as far as 3,900 of its radii, and each
    /// candidate beside one searched most of the grid (issue 34, F1); on this one a disc's reach
    /// is at most `(r_max / r_min)^(1/256)` of its radius (5.5 % at 10⁶).
    pub(crate) reach_of: Box<[f64; REACH_CODES]>,
    /// The blocker's rings as flat offsets, for searches away from the edges.
    rings: Rings,
    /// Each point's radius, by point.
    radii: Reserved<f64>,
    /// Where the look-ahead's reads go (see `touch`).
    sink: u32,
    /// Whether the maximal pass runs after the sweep (`variable/maximal.rs`; a raster only).
    /// Last, with the pass's state: the step reads none of it.
    maximal: bool,
    /// The maximal pass's next cell; `cells.len()` when it is over.
    pass: usize,
    /// The spots the maximal pass tried by the exact test this step (its bound on a step).
    #[cfg_attr(not(feature = "maximal"), allow(dead_code))]
    spots: core::cell::Cell<usize>,
    /// The cells `blocker` read (the white-box tests bound the work with it).
    #[cfg(test)]
    pub(crate) visited: core::cell::Cell<u64>,
}

impl<F> sealed::Sealed for Variable<F> {}

impl<F> crate::nearest::Cells for Variable<F> {
    fn cols(&self) -> usize {
        self.cols
    }

    fn rows(&self) -> usize {
        self.rows
    }

    fn cell_size(&self) -> f64 {
        self.cell
    }

    #[inline]
    fn point_in(&self, i: usize, j: usize) -> Option<u32> {
        let s = self.cells[j * self.cols + i];
        (s < HINT).then_some(s)
    }
}

/// How many blocks of `BLOCK × BLOCK` cells cover a grid of `cols × rows`.
fn blocks(cols: usize, rows: usize) -> usize {
    cols.div_ceil(BLOCK) * rows.div_ceil(BLOCK)
}

/// The radius each reach code stands for (`Variable::reach_of`): a geometric scale from
/// `r_min`, a step of `(r_max / r_min)^(1/256)` (eight square roots: `pow` would put its
/// kilobyte and a half in the `.wasm`), each a hair over, monotone, the last `r_max` and a hair.
/// A code only bounds a search, so the sets do not depend on the scale's rounding.
fn reach_codes(r_min: f64, r_max: f64) -> Box<[f64; REACH_CODES]> {
    let mut table = Box::new([0.0; REACH_CODES]);
    let top = r_max * (1.0 + 1e-9);
    let step = (0..8).fold(r_max / r_min, |v, _| math::sqrt(v));
    let mut b = r_min * (1.0 + 1e-9);
    for code in &mut table[1..] {
        *code = b.min(top);
        b *= step;
    }
    table[REACH_CODES - 1] = top;
    table
}

impl<F> Variable<F> {
    #[inline]
    fn cell_of(&self, x: f64, y: f64) -> (usize, usize) {
        (
            ((x * self.inv_cell) as usize).min(self.cols - 1),
            ((y * self.inv_cell) as usize).min(self.rows - 1),
        )
    }

    /// Mark the empty cells wholly inside the disc of radius `r` around `(x, y)`: every spot in
    /// them is under `r` from this point, so nothing can go there. Over a fill this writes each
    /// cell about once where the radius is large, and skips where it is small (a cell's
    /// diagonal is `r_min`): linear in the cells. And raise the reach of every cell the disc
    /// may reach into (its bounding square), which `blocker` reads,
    /// and leave point `index` as the hint of the empty cells whose centre the disc holds.
    fn cover(&mut self, x: f64, y: f64, r: f64, index: u32) {
        let c = self.cell;
        // A hair outside the disc for the reach (a cell it reaches is surely marked), and a
        // hair inside for the cover (a cell marked is surely inside), against rounding.
        let out = r * (1.0 + 1e-9);
        // The least code that stands for `out` or more (the last stands for r_max or more).
        let code = self
            .reach_of
            .partition_point(|&b| b < out)
            .min(REACH_CODES - 1) as u8;
        let r2 = r * r * (1.0 - 1e-9);
        let (i0, j0) = self.cell_of(x - out, y - out);
        let (i1, j1) = self.cell_of(x + out, y + out);
        let hint = if index < HINT - 2 {
            HINT | index
        } else {
            EMPTY
        };
        for j in j0..=j1 {
            let (top, bottom) = (j as f64 * c, (j + 1) as f64 * c);
            let dy = (y - top).abs().max((bottom - y).abs());
            let row = j * self.cols;
            for reach in &mut self.reach[row + i0..=row + i1] {
                *reach = (*reach).max(code);
            }
            // The hints, without a branch: the run of cells whose centre the disc holds (to
            // the nearest cell: a hint need not be exact).
            let oy = (j as f64 + 0.5) * c - y;
            let half = math::sqrt((r * r - oy * oy).max(0.0));
            let ha = (((x - half) * self.inv_cell + 0.5) as usize).clamp(i0, i1 + 1);
            let hb = (((x + half) * self.inv_cell + 0.5) as usize).clamp(ha, i1 + 1);
            for cell in &mut self.cells[row..][ha..hb] {
                *cell = if open(*cell) { hint } else { *cell };
            }
            // The cells wholly inside, those whose far side is within h of x: a run of the row.
            let h2 = r2 - dy * dy;
            if h2 <= 0.0 {
                continue;
            }
            let h = math::sqrt(h2);
            let a = (math::ceil((x - h) * self.inv_cell).max(0.0) as usize).max(i0);
            let b = (((x + h) * self.inv_cell) as usize).min(i1 + 1);
            for cell in self.cells[row..][a..b.max(a)].iter_mut() {
                // Without a branch (it is taken at random).
                *cell = if *cell >= HINT { COVERED } else { *cell };
            }
        }
    }
}

impl<F: RadiusField> Variable<F> {
    /// What the neighbourhood for checked options `o` (`radius` is `r_min`) will allocate.
    #[cfg_attr(pt_size, optimize(size))]
    pub(crate) fn plan(o: &Options) -> Result<Plan, Error> {
        let (_, cols, rows) = Grid::shape(o.width, o.height, o.radius, o.max_cells)?;
        let cells = (cols as usize)
            .checked_mul(rows as usize)
            .filter(|n| n.checked_mul(4).is_some())
            .ok_or(Error::OutOfMemory(usize::MAX))?;
        let domain = o.domain();
        // Every pair is ≥ r_min apart: at most Oler's bound for r_min (or one a cell).
        let most = domain.max_points(o.radius, cells);
        Ok(Plan {
            most,
            bytes: [
                4 * cells,
                4 * blocks(cols as usize, rows as usize),
                cells,
                Rings::MOST_BYTES,
                most.saturating_mul(size_of::<f64>()),
                size_of::<[f64; REACH_CODES]>(),
            ],
            // On a grid past the caches, each classic step draws the next step's point early
            // and reads its neighbourhood, so it arrives while this step runs.
            look_ahead: o.scheme == Scheme::Classic && cells > LOOK_AHEAD_CELLS,
        })
    }

    /// The neighbourhood for checked options `o`, with room for `most` points' radii.
    #[cfg_attr(pt_size, optimize(size))]
    pub(crate) fn new(o: &Options, r_max: f64, field: F, most: usize) -> Result<Self, Error> {
        let (cell, cols, rows) = Grid::shape(o.width, o.height, o.radius, o.max_cells)?;
        let (cols, rows) = (cols as usize, rows as usize);
        let cells = cols * rows; // `plan` checked it
        Ok(Variable {
            field,
            r_min: o.radius,
            r_max,
            r_seen: o.radius,
            cell,
            inv_cell: 1.0 / cell,
            cols,
            rows,
            cells: vec![EMPTY; cells],
            blocks: vec![0; blocks(cols, rows)],
            bcols: cols.div_ceil(BLOCK),
            sweep: 0,
            last: EMPTY,
            maximal: o.maximal,
            pass: 0,
            spots: core::cell::Cell::new(0),
            reach: vec![0; cells],
            // As far as a reach of r_max needs (see `blocker`), and a cell more.
            rings: Rings::new(cols, (r_max / cell) as usize + 2),
            reach_of: reach_codes(o.radius, r_max),
            radii: Reserved(Vec::with_capacity(most)),
            sink: 0,
            #[cfg(test)]
            visited: core::cell::Cell::new(0),
        })
    }

    /// Each point's radius `r(p)`, the one the pair rule uses.
    pub(crate) fn radii(&self) -> &[f64] {
        &self.radii
    }

    /// The radius at `(x, y)`, clamped to `[r_min, r_max]` (NaN: `r_max`).
    #[inline]
    fn r_at(&self, x: f64, y: f64) -> f64 {
        let v = self.field.radius(x, y);
        if v <= self.r_min {
            self.r_min
        } else if v <= self.r_max {
            v
        } else {
            self.r_max
        }
    }

    /// The first point below `end` that `(x, y)` with radius `r` would be too close to, by
    /// the pair rule: across the edges too on a torus.
    #[inline]
    fn blocked(
        &self,
        pos: &[f64],
        domain: &Domain,
        (x, y): (f64, f64),
        r: f64,
        end: u32,
    ) -> Option<u32> {
        if domain.torus() {
            self.blocked_wrapped(pos, domain, x, y, r, end)
        } else {
            self.blocker(pos, x, y, r, end)
        }
    }

    /// `blocked` on a torus: `(x, y)` itself, then each image of it
    /// across an edge within reach (`r` or the largest radius placed): the grid clamps an image
    /// outside it to the edge cells, and the ring bound still holds there (an image is no
    /// nearer a ring than its clamped cell is), as does the clamped cell's reach (a disc's
    /// square of cells is clamped to the grid the same way, axis by axis, when it is marked).
    /// Sides ≥ `4 r_max`: one image an axis suffices.
    #[inline(never)]
    fn blocked_wrapped(
        &self,
        pos: &[f64],
        domain: &Domain,
        x: f64,
        y: f64,
        r: f64,
        end: u32,
    ) -> Option<u32> {
        if let Some(s) = self.blocker(pos, x, y, r, end) {
            return Some(s);
        }
        let reach = r.max(self.r_seen);
        let shift = |v: f64, side: f64| {
            if v < reach {
                side
            } else if v >= side - reach {
                -side
            } else {
                0.0
            }
        };
        let (sx, sy) = (shift(x, domain.width), shift(y, domain.height));
        // Each image once: a zero shift is no image.
        let images = [
            (sx != 0.0, sx, 0.0),
            (sy != 0.0, 0.0, sy),
            (sx != 0.0 && sy != 0.0, sx, sy),
        ];
        images
            .into_iter()
            .filter(|&(on, _, _)| on)
            .find_map(|(_, dx, dy)| self.blocker(pos, x + dx, y + dy, r, end))
    }

    /// Whether point `s` is too close to `(x, y)` with radius `r`, by the pair rule.
    #[inline(always)]
    fn blocks(&self, pos: &[f64], s: u32, x: f64, y: f64, r: f64) -> bool {
        let (sx, sy) = (pos[2 * s as usize], pos[2 * s as usize + 1]);
        let d2 = (sx - x) * (sx - x) + (sy - y) * (sy - y);
        let rs = self.radii[s as usize];
        d2 < (r * r).max(rs * rs)
    }

    /// The first point below `end` that `(x, y)` with radius `r` would be too close to, by the
    /// pair rule. Nearest cells first, so that the point that rejects a candidate (nearly
    /// always a near one) is met early, and no farther than the reach: away from the edges a
    /// prefix of one list of offsets (`variable/rings.rs`), near them rings of cells clipped to
    /// the grid. Out of line: the step, the seeds and the sweep share one copy (the `.wasm`
    /// size).
    #[inline(never)]
    fn blocker(&self, pos: &[f64], x: f64, y: f64, r: f64, end: u32) -> Option<u32> {
        let (cx, cy) = self.cell_of(x, y);
        let k = cy * self.cols + cx;
        // A point s blocks when |qs| < max(r, r(s)): within r, or within r(s) when its disc
        // reaches into this cell, and the cell's reach bounds every such r(s).
        let reach = r.max(self.reach_of[usize::from(self.reach[k])]);
        // A cell value below HINT is a point; the trace leaves out those from `end` on.
        let below = end.min(HINT);
        let test = |at: usize| -> Option<u32> {
            #[cfg(test)]
            self.visited.set(self.visited.get() + 1);
            let s = self.cells[at];
            (s < below && self.blocks(pos, s, x, y, r)).then_some(s)
        };
        let (last_col, last_row) = (self.cols - 1, self.rows - 1);
        let t = reach * self.inv_cell;
        if t > WIDE {
            return self.wide(cx, cy, reach, test);
        }
        if let Some((offsets, far)) = self.rings.within(t * t) {
            if cx >= far && cx + far <= last_col && cy >= far && cy + far <= last_row {
                return offsets.iter().find_map(|&o| test(k.wrapping_add_signed(o)));
            }
        }
        if let Some(s) = test(k) {
            return Some(s);
        }
        // Near an edge, or past the list: rings of cells one at a time, clipped to the grid.
        for m in 1..=self.cols.max(self.rows) {
            // Every cell of ring m is at least (m - 1) cells from (x, y).
            if (m - 1) as f64 * self.cell >= reach {
                break;
            }
            let (x0, x1) = (cx.saturating_sub(m), (cx + m).min(last_col));
            // The ring's top and bottom rows, where they are on the grid.
            for j in [cy.checked_sub(m), (cy + m <= last_row).then_some(cy + m)]
                .into_iter()
                .flatten()
            {
                for i in x0..=x1 {
                    if let Some(s) = test(j * self.cols + i) {
                        return Some(s);
                    }
                }
            }
            // Its left and right columns, between those rows.
            let (y0, y1) = (cy.saturating_sub(m - 1), (cy + m - 1).min(last_row));
            for i in [cx.checked_sub(m), (cx + m <= last_col).then_some(cx + m)]
                .into_iter()
                .flatten()
            {
                for j in y0..=y1 {
                    if let Some(s) = test(j * self.cols + i) {
                        return Some(s);
                    }
                }
            }
        }
        None
    }

    /// `blocker`'s search past `WIDE` cells: rings of blocks outward from the block of cell
    /// `(cx, cy)`, each block with a point read cell by cell, the empty ones skipped; the first
    /// point `test` takes (not always the nearest: any that blocks will do), none once the
    /// rings are farther than `reach`.
    #[inline(never)]
    fn wide(
        &self,
        cx: usize,
        cy: usize,
        reach: f64,
        test: impl Fn(usize) -> Option<u32>,
    ) -> Option<u32> {
        let (bx, by) = (cx / BLOCK, cy / BLOCK);
        let brows = self.blocks.len() / self.bcols;
        let side = BLOCK as f64 * self.cell;
        let look = |i: usize, j: usize| {
            if self.blocks[j * self.bcols + i] == 0 {
                return None;
            }
            let (x1, y1) = (
                ((i + 1) * BLOCK).min(self.cols),
                ((j + 1) * BLOCK).min(self.rows),
            );
            (j * BLOCK..y1).find_map(|y| (i * BLOCK..x1).find_map(|x| test(y * self.cols + x)))
        };
        for m in 0..=self.bcols.max(brows) {
            // Every block of ring m is at least (m - 1) blocks from (x, y).
            if m > 0 && (m - 1) as f64 * side >= reach {
                break;
            }
            let (i0, i1) = (bx.saturating_sub(m), (bx + m).min(self.bcols - 1));
            let (j0, j1) = (by.saturating_sub(m), (by + m).min(brows - 1));
            for j in j0..=j1 {
                if j.abs_diff(by) == m {
                    // The ring's top or bottom row: all its blocks.
                    if let Some(s) = (i0..=i1).find_map(|i| look(i, j)) {
                        return Some(s);
                    }
                    continue;
                }
                // Between them, its two ends, where they are on the grid.
                let ends = [bx.checked_sub(m), (bx + m < self.bcols).then_some(bx + m)];
                if let Some(s) = ends.into_iter().flatten().find_map(|i| look(i, j)) {
                    return Some(s);
                }
            }
        }
        None
    }

    /// What the cell of `(x, y)` holds (`COVERED`: surely too close to some point).
    #[inline]
    fn cell_at(&self, x: f64, y: f64) -> u32 {
        let (cx, cy) = self.cell_of(x, y);
        self.cells[cy * self.cols + cx]
    }

    /// Whether the hint `c` (a cell's value) names a point that blocks `(x, y)` with radius `r`:
    /// the exact test, so a hint only saves a search, and on a torus too (a plain distance is
    /// never less than the torus's).
    #[inline(always)]
    fn hinted(&self, pos: &[f64], c: u32, x: f64, y: f64, r: f64) -> bool {
        (HINT..COVERED).contains(&c) && self.blocks(pos, c & !HINT, x, y, r)
    }
}

impl<F: RadiusField> Neighbourhood for Variable<F> {
    type P = (f64, f64);
    type Probe = ();

    #[inline]
    fn radius_at(&self, (x, y): (f64, f64)) -> f64 {
        self.r_at(x, y)
    }

    #[inline(always)]
    fn radius_of(&self, i: u32) -> f64 {
        self.radii[i as usize]
    }

    #[inline(always)]
    fn probe(&mut self, _: &Points, _: &Domain, _: (f64, f64), _: Option<(u32, Behind)>) {}

    /// Brought into the domain on a torus, in bounds, not in a covered cell, then the parent
    /// (the candidate is at least `r(p)` from it, so too close only when nearer than its own
    /// radius, uphill, with no search), the cell's hint (a disc that holds its centre: about
    /// half of the blocked candidates that reach here, and four in five of the sweep's spots,
    /// no search), and the search.
    #[inline(always)]
    fn fits<const DENSE: bool>(
        &self,
        _: &(),
        points: &Points,
        domain: &Domain,
        (px, py): (f64, f64),
        (dx, dy): (f64, f64),
    ) -> Option<((f64, f64), f64)> {
        let (mut x, mut y) = (px + dx, py + dy);
        if domain.torus() {
            (x, y) = (fold(x, domain.width), fold(y, domain.height));
        }
        if !domain.in_bounds(x, y) {
            return None;
        }
        let c = self.cell_at(x, y);
        if c == COVERED {
            return None;
        }
        let r = self.r_at(x, y);
        let pos = &points.positions;
        if dx * dx + dy * dy < r * r || self.hinted(pos, c, x, y, r) {
            return None;
        }
        match self.blocked(pos, domain, (x, y), r, u32::MAX) {
            Some(_) => None,
            None => Some(((x, y), r)),
        }
    }

    fn exact(
        &self,
        points: &Points,
        domain: &Domain,
        (x, y): (f64, f64),
        end: u32,
        _parent: Option<(f64, f64)>,
    ) -> Outcome {
        let r = self.r_at(x, y);
        match self.blocked(&points.positions, domain, (x, y), r, end) {
            Some(j) => Outcome::TooClose(j),
            None => Outcome::Accepted,
        }
    }

    /// Read one cell from each cache line of the cells within `3 r(q)` of point `q` (where its
    /// candidates and their neighbours lie), keeping their sum: the next step's point, so
    /// those lines arrive while this step computes (wasm has no prefetch instruction).
    #[inline(never)]
    fn early(&mut self, points: &Points, q: u32) {
        let (x, y) = points.xy(q);
        let (cx, cy) = self.cell_of(x, y);
        let w = (3.0 * self.radii[q as usize] * self.inv_cell) as usize + 1;
        let (x0, x1) = (cx.saturating_sub(w), (cx + w).min(self.cols - 1));
        let mut sum = 0u32;
        for j in cy.saturating_sub(w)..=(cy + w).min(self.rows - 1) {
            let row = &self.cells[j * self.cols..][..=x1];
            // 16 cells of 4 bytes a 64-byte line.
            for &c in row[x0..].iter().step_by(16) {
                sum = sum.wrapping_add(c);
            }
            sum = sum.wrapping_add(row[x1]);
        }
        self.sink = sum;
    }

    #[inline(always)]
    fn gap_pass(&self) -> bool {
        true
    }

    /// The gap sweep (module docs): up to [`SWEEP`] cells from where it stopped; a seed
    /// (active) in the first gap found, `Swept` when none was, `Done` once the grid is swept.
    /// Then, with `maximal`, the pass of `variable/maximal.rs`: a seed (not active) in each gap
    /// left.
    #[inline(never)]
    fn gap(&mut self, points: &Points, domain: &Domain, rng: &mut Gen) -> Gap {
        let pos = &points.positions;
        #[cfg(feature = "maximal")]
        if self.maximal && self.sweep >= self.cells.len() {
            return match self.pair_gap(pos, domain) {
                Some(Some(at)) => {
                    let r = self.r_at(at.0, at.1);
                    Gap::Seed((at, r), false)
                }
                Some(None) => Gap::Swept,
                None => Gap::Done,
            };
        }
        let end = (self.sweep + SWEEP).min(self.cells.len());
        while self.sweep < end {
            let k = self.sweep;
            self.sweep += 1;
            let c = self.cells[k];
            if !open(c) {
                continue;
            }
            let (i, j) = (k % self.cols, k / self.cols);
            let bits = rng.next_u64();
            let (u, v) = (f64::from(bits as u32), f64::from((bits >> 32) as u32));
            let x = (i as f64 + u * (1.0 / 4_294_967_296.0)) * self.cell;
            let y = (j as f64 + v * (1.0 / 4_294_967_296.0)) * self.cell;
            if !domain.inside(x, y) {
                continue;
            }
            let r = self.r_at(x, y);
            if self.hinted(pos, c, x, y, r) {
                continue;
            }
            // The point that blocked the spot before, in the cell before: one point blocks a
            // run of them, and where the radius is large a search finds it only after
            // thousands of empty cells (a spot's nearest point is about r away).
            let last = self.last;
            if last != EMPTY && self.blocks(pos, last, x, y, r) {
                continue;
            }
            match self.blocked(pos, domain, (x, y), r, u32::MAX) {
                Some(s) => self.last = s,
                None => return Gap::Seed(((x, y), r), true),
            }
        }
        // With `maximal`, the pass comes next.
        if self.sweep < self.cells.len() || self.maximal {
            Gap::Swept
        } else {
            Gap::Done
        }
    }

    #[inline(never)]
    fn insert(&mut self, (x, y): (f64, f64), r: f64, index: u32) {
        let (cx, cy) = self.cell_of(x, y);
        self.cells[cy * self.cols + cx] = index;
        self.blocks[(cy / BLOCK) * self.bcols + cx / BLOCK] += 1;
        self.radii.push(r);
        self.r_seen = self.r_seen.max(r);
        self.cover(x, y, r, index);
    }

    fn clear(&mut self) {
        self.cells.fill(EMPTY);
        self.blocks.fill(0);
        self.reach.fill(0);
        self.sweep = 0;
        self.last = EMPTY;
        self.pass = 0;
        self.radii.clear();
        self.r_seen = self.r_min;
    }

    fn bytes(&self) -> usize {
        self.field.bytes()
            + (self.cells.capacity() + self.blocks.capacity()) * size_of::<u32>()
            + self.reach.capacity()
            + self.rings.bytes()
            + self.radii.capacity() * size_of::<f64>()
            + size_of::<[f64; REACH_CODES]>()
    }

    fn gaps_over(&self, _points: usize) -> bool {
        self.sweep >= self.cells.len() && (!self.maximal || self.pass >= self.cells.len())
    }

    fn radius(&self) -> f64 {
        self.r_min
    }

    fn max_radius(&self) -> f64 {
        self.r_max
    }

    fn non_crossing(&self) -> bool {
        false
    }

    fn maximal(&self) -> bool {
        self.maximal
    }

    fn cell_size(&self) -> f64 {
        self.cell
    }
}

impl<F: RadiusField> Plane for Variable<F> {
    type Cells = Self;

    fn cells(&self) -> &Self {
        self
    }

    fn cell_of(&self, x: f64, y: f64) -> (usize, usize) {
        Variable::cell_of(self, x, y)
    }
}
