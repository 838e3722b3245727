//! Variable radius: a radius `r(x, y)` that varies over the domain between `r_min` and `r_max`,
//! for stippling and density maps.
//!
//! **The pair rule.** Every two points `p`, `q` are at least `max(r(p), r(q))` apart, where
//! `r(p)` is the radius at `p` when it was placed (kept in [`VariableSampler::radii`]). A point's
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
//! returns [`Step::Swept`]. The sweep is near-free where the radius is large: placing a point
//! marks the cells inside its disc, which also rejects candidates there at a glance.
//!
//! The step API is the fixed-radius sampler's: [`step`](VariableSampler::step),
//! [`step_traced`](VariableSampler::step_traced), [`fill`](VariableSampler::fill), seeds with
//! groups, parents; without `non_crossing` (not built yet).
//!
//! **Schemes.** Both of the fixed radius's: classic, candidates uniform by area in
//! `[r(p), 2r(p))`, each drawn afresh; and dense ([`Scheme::Dense`]), candidates at
//! `r(p)(1 + ε)`, one turn of `2π/k` apart, with the stateful heading (`scheme/dense.rs`). Dense
//! candidates hug the point's disc, so its sets are about 30 % larger (in points) for the same
//! field, at about classic's cost a point: the like of poisson-disk-sampling's variable mode,
//! which puts its candidates on the circle of the parent's radius (docs/performance.md).
//!
//! **Tiling.** With [`Options::wrap`] the domain is a torus, as for a fixed radius: distances are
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

mod rings;
#[cfg(test)]
mod tests;

use crate::candidates::{self, Compass, Gen, Rotation, Scheme};
use crate::frontier::Frontier;
use crate::grid::Grid;
use crate::sampler::{
    NO_PARENT, Point, Step, accept, below, fold, iterate, max_points, next_point,
};
use crate::scheme::{classic, dense};
use crate::trace::{Outcome, Tracer};
use crate::{Error, Options, SeedError, math};
use alloc::vec;
use alloc::vec::Vec;
use rand::{Rng, SeedableRng};
use rings::Rings;

/// Grids above this many cells outgrow the caches, and a classic step is long enough
/// to hide fetching the next one's neighbourhood: the step draws its next pick early and reads
/// the cells around it (`touch`). Measured for the fixed radius's grid in wasm at 4000², r = 2,
/// 9.5 % faster when it was laid out row by row; that grid is banded now (src/grid.rs) and
/// goes without.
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

/// The steps of a cell's reach code (see `VariableSampler::reach`): `r_max` in 255 steps.
const REACH_STEPS: f64 = 255.0;
/// The most cells one step's gap sweep looks at.
const SWEEP: usize = 4096;

/// A radius that varies over the domain. Any `Fn(f64, f64) -> f64` is one; so is a [`Raster`].
/// Values are clamped to `[r_min, r_max]`; NaN counts as `r_max`.
pub trait RadiusField {
    /// The radius at `(x, y)`, a point of the domain.
    fn radius(&self, x: f64, y: f64) -> f64;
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
    cols: usize,
    rows: usize,
    data: Vec<f32>,
    sx: f64,
    sy: f64,
    min: f64,
    max: f64,
}

impl Raster {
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
    #[inline]
    fn radius(&self, x: f64, y: f64) -> f64 {
        // `as` saturates: a NaN or negative coordinate gives 0, one past the end the last pixel.
        let i = ((x * self.sx) as usize).min(self.cols - 1);
        let j = ((y * self.sy) as usize).min(self.rows - 1);
        f64::from(self.data[j * self.cols + i])
    }
}

/// How to build a [`VariableSampler`]: [`Options`] (its `radius` is `r_min`) with `r_max` and the
/// field. Made by [`Options::variable`] or [`Options::raster`].
#[must_use]
#[derive(Clone)]
pub struct VariableOptions<F> {
    options: Options,
    r_max: f64,
    field: F,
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

impl<F> core::fmt::Debug for VariableSampler<F> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("VariableSampler")
            .field("size", &(self.width, self.height))
            .field("radius_range", &(self.r_min, self.r_max))
            .field("len", &self.parents.len())
            .field("active", &self.frontier.active().len())
            .finish_non_exhaustive()
    }
}

impl<F: RadiusField> VariableOptions<F> {
    /// Check the options ([`Options::check`] with `radius = r_min`, then [`Error::RadiusRange`]
    /// unless `r_min ≤ r_max ≤ MAX_RADIUS`, [`Error::Wrap`] with `wrap` on a side under
    /// `4 × r_max`, [`Error::VariableUnsupported`] with `non_crossing`,
    /// [`Error::Maximal`] with `maximal`) and build, seeded as [`Options::build`] is.
    pub fn build(self) -> Result<VariableSampler<F>, Error> {
        #[cfg(feature = "getrandom")]
        let entropy = || getrandom::u64().unwrap_or(crate::FIXED_SEED);
        #[cfg(not(feature = "getrandom"))]
        let entropy = || crate::FIXED_SEED;
        let seed = self.options.seed.unwrap_or_else(entropy);
        self.build_seeded(seed)
    }

    /// [`build`](VariableOptions::build) with the generator's seed given.
    pub fn build_seeded(self, seed: u64) -> Result<VariableSampler<F>, Error> {
        let o = self.options;
        o.check()?;
        if !(self.r_max >= o.radius && self.r_max <= crate::MAX_RADIUS) {
            return Err(Error::RadiusRange(self.r_max));
        }
        if o.wrap && (o.width < 4.0 * self.r_max || o.height < 4.0 * self.r_max) {
            return Err(Error::Wrap);
        }
        if o.non_crossing {
            return Err(Error::VariableUnsupported);
        }
        if o.maximal {
            return Err(Error::Maximal);
        }
        VariableSampler::new(&o, self.r_max, self.field, Gen::seed_from_u64(seed))
    }
}

/// A Poisson-disc sampler whose radius varies over the domain (see the [`variable`](crate::variable)
/// module). The same step API and flat arrays as [`Sampler`](crate::Sampler), plus
/// [`radii`](VariableSampler::radii).
#[derive(Clone)]
pub struct VariableSampler<F> {
    width: f64,
    height: f64,
    r_min: f64,
    r_max: f64,
    /// The largest radius placed so far, at most `r_max`: how near an edge a candidate on a
    /// torus must be for its images across it to be tested.
    r_seen: f64,
    tries: u32,
    scheme: Scheme,
    /// The dense scheme's turn from one candidate to the next.
    rotation: Rotation,
    /// The domain is a torus (see the module docs).
    wrap: bool,
    field: F,
    compass: Compass,
    cell: f64,
    inv_cell: f64,
    cols: usize,
    rows: usize,
    /// One point index per cell, or `EMPTY`, or `COVERED` (no point, inside a point's disc),
    /// or `HINT | s` (no point, and a point likely to block a spot there).
    cells: Vec<u32>,
    /// The gap sweep's next cell (see the module docs); `cells.len()` when it is over.
    sweep: usize,
    /// Per cell, a bound on the largest radius of any point whose disc reaches into it, in
    /// steps of `reach_unit` (0: none), rounded up: a candidate there is within that point's
    /// radius of it, so the candidate need look only that far, not `r_max` (one byte a cell).
    reach: Vec<u8>,
    reach_unit: f64,
    /// The blocker's rings as flat offsets, for searches away from the edges.
    rings: Rings,
    positions: Vec<f64>,
    radii: Vec<f64>,
    parents: Vec<u32>,
    groups: Vec<u32>,
    frontier: Frontier,
    /// Where the look-ahead's reads go (see [`touch`](VariableSampler::touch)).
    sink: u32,
    iterations: u64,
    rng: Gen,
}

impl<F: RadiusField> VariableSampler<F> {
    fn new(o: &Options, r_max: f64, field: F, rng: Gen) -> Result<Self, Error> {
        let (cell, cols, rows) = Grid::shape(o.width, o.height, o.radius, o.max_cells)?;
        let (cols, rows) = (cols as usize, rows as usize);
        let cells = cols
            .checked_mul(rows)
            .filter(|n| n.checked_mul(4).is_some())
            .ok_or(Error::OutOfMemory(usize::MAX))?;
        // Every pair is ≥ r_min apart: at most Oler's bound for r_min (or one a cell).
        let most = max_points(o.width, o.height, o.radius, cells);
        // Taken once, as the fixed-radius sampler does: if it fits, the arrays below fit. The
        // frontier's active list and (dense) headings are its own count.
        let dense = o.scheme == Scheme::Dense;
        let [active, headings] = Frontier::bytes_for(most, dense);
        let need = cells
            .saturating_mul(4)
            .saturating_add(cells)
            .saturating_add(Rings::MOST_BYTES)
            .saturating_add(most.saturating_mul(2 * 8 + 8 + 4 + 4))
            .saturating_add(active)
            .saturating_add(headings);
        Vec::<u8>::new()
            .try_reserve_exact(need)
            .map_err(|_| Error::OutOfMemory(need))?;
        Ok(VariableSampler {
            width: o.width,
            height: o.height,
            r_min: o.radius,
            r_max,
            r_seen: o.radius,
            tries: o.tries,
            scheme: o.scheme,
            rotation: Rotation::new(o.tries),
            wrap: o.wrap,
            field,
            compass: Compass::new(),
            cell,
            inv_cell: 1.0 / cell,
            cols,
            rows,
            cells: vec![EMPTY; cells],
            sweep: 0,
            reach: vec![0; cells],
            // As far as a reach of r_max needs (see `blocker`), and a cell more.
            rings: Rings::new(cols, (r_max / cell) as usize + 2),
            // A hair over r_max / 255, so that 255 steps are ≥ r_max after rounding.
            reach_unit: r_max * (1.0 + 1e-9) / REACH_STEPS,
            positions: Vec::with_capacity(2 * most),
            radii: Vec::with_capacity(most),
            parents: Vec::with_capacity(most),
            groups: Vec::with_capacity(most),
            // As the fixed-radius sampler: on a grid past the caches, each step draws the next
            // step's point early and reads its neighbourhood, so it arrives while this step runs.
            frontier: Frontier::with_capacity(most, dense, !dense && cells > LOOK_AHEAD_CELLS),
            sink: 0,
            iterations: 0,
            rng,
        })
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

    #[inline]
    fn cell_of(&self, x: f64, y: f64) -> (usize, usize) {
        (
            ((x * self.inv_cell) as usize).min(self.cols - 1),
            ((y * self.inv_cell) as usize).min(self.rows - 1),
        )
    }

    /// `wrap`, known false at compile time without the feature, so no torus code is built.
    #[inline(always)]
    fn torus(&self) -> bool {
        cfg!(feature = "wrap") && self.wrap
    }

    /// The first point that `(x, y)` (in bounds) with radius `r` would be too close to by the
    /// pair rule: across the edges too on a torus.
    #[inline]
    fn blocked(&self, x: f64, y: f64, r: f64) -> Option<u32> {
        if self.torus() {
            self.blocked_wrapped(x, y, r)
        } else {
            self.blocker(x, y, r)
        }
    }

    /// [`blocked`](VariableSampler::blocked) on a torus: `(x, y)` itself, then each image of it
    /// across an edge within reach (`r` or the largest radius placed): the grid clamps an image
    /// outside it to the edge cells, and the ring bound still holds there (an image is no
    /// nearer a ring than its clamped cell is), as does the clamped cell's reach (a disc's
    /// square of cells is clamped to the grid the same way, axis by axis, when it is marked).
    /// Sides ≥ `4 r_max`: one image an axis suffices.
    #[inline(never)]
    fn blocked_wrapped(&self, x: f64, y: f64, r: f64) -> Option<u32> {
        if let Some(s) = self.blocker(x, y, r) {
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
        let (sx, sy) = (shift(x, self.width), shift(y, self.height));
        // Each image once: a zero shift is no image.
        let images = [
            (sx != 0.0, sx, 0.0),
            (sy != 0.0, 0.0, sy),
            (sx != 0.0 && sy != 0.0, sx, sy),
        ];
        images
            .into_iter()
            .filter(|&(on, _, _)| on)
            .find_map(|(_, dx, dy)| self.blocker(x + dx, y + dy, r))
    }

    /// Whether point `s` is too close to `(x, y)` with radius `r`, by the pair rule.
    #[inline(always)]
    fn blocks(&self, s: u32, x: f64, y: f64, r: f64) -> bool {
        let (sx, sy) = (
            self.positions[2 * s as usize],
            self.positions[2 * s as usize + 1],
        );
        let d2 = (sx - x) * (sx - x) + (sy - y) * (sy - y);
        let rs = self.radii[s as usize];
        d2 < (r * r).max(rs * rs)
    }

    /// The first point that `(x, y)` with radius `r` would be too close to, by the pair rule.
    /// Nearest cells first, so that the point that rejects a candidate (nearly always a near
    /// one) is met early, and no farther than the reach: away from the edges a prefix of one
    /// list of offsets (`variable/rings.rs`), near them rings of cells clipped to the grid.
    /// Out of line: the step, the seeds and the sweep share one copy (the `.wasm` size).
    #[inline(never)]
    fn blocker(&self, x: f64, y: f64, r: f64) -> Option<u32> {
        let (cx, cy) = self.cell_of(x, y);
        let k = cy * self.cols + cx;
        // A point s blocks when |qs| < max(r, r(s)): within r, or within r(s) when its disc
        // reaches into this cell, and the cell's reach bounds every such r(s).
        let reach = r.max(f64::from(self.reach[k]) * self.reach_unit);
        let test = |at: usize| -> Option<u32> {
            let s = self.cells[at];
            (s < HINT && self.blocks(s, x, y, r)).then_some(s)
        };
        let (last_col, last_row) = (self.cols - 1, self.rows - 1);
        let t = reach * self.inv_cell;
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

    #[inline]
    fn in_bounds(&self, x: f64, y: f64) -> bool {
        x >= 0.0 && x < self.width && y >= 0.0 && y < self.height
    }

    #[inline(never)]
    fn push(
        &mut self,
        x: f64,
        y: f64,
        r: f64,
        parent: u32,
        group: u32,
        heading: (f64, f64),
    ) -> Point {
        let index = self.parents.len() as u32;
        let (cx, cy) = self.cell_of(x, y);
        self.cells[cy * self.cols + cx] = index;
        self.positions.extend_from_slice(&[x, y]);
        self.radii.push(r);
        self.parents.push(parent);
        self.groups.push(group);
        self.frontier.add(index, heading);
        self.r_seen = self.r_seen.max(r);
        self.cover(x, y, r, index);
        Point {
            index,
            x,
            y,
            parent: (parent != NO_PARENT).then_some(parent),
            group,
        }
    }

    /// Read one cell from each cache line of the cells within `3 r(q)` of point `q` (where its
    /// candidates and their neighbours lie) and return their sum: the next step's point, so
    /// those lines arrive while this step computes (wasm has no prefetch instruction).
    #[inline(never)]
    fn touch(&self, q: u32) -> u32 {
        let (x, y) = (
            self.positions[2 * q as usize],
            self.positions[2 * q as usize + 1],
        );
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
        sum
    }

    /// Mark the empty cells wholly inside the disc of radius `r` around `(x, y)`: every spot in
    /// them is under `r` from this point, so nothing can go there. Over a fill this writes each
    /// cell about once where the radius is large, and skips where it is small (a cell's
    /// diagonal is `r_min`): linear in the cells. And raise the reach of every cell the disc
    /// may reach into (its bounding square), which [`blocker`](VariableSampler::blocker) reads,
    /// and leave point `index` as the hint of the empty cells whose centre the disc holds.
    fn cover(&mut self, x: f64, y: f64, r: f64, index: u32) {
        let c = self.cell;
        // A hair outside the disc for the reach (a cell it reaches is surely marked), and a
        // hair inside for the cover (a cell marked is surely inside), against rounding.
        let out = r * (1.0 + 1e-9);
        let code = math::ceil(out / self.reach_unit).min(REACH_STEPS) as u8;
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
    fn hinted(&self, c: u32, x: f64, y: f64, r: f64) -> bool {
        (HINT..COVERED).contains(&c) && self.blocks(c & !HINT, x, y, r)
    }

    /// The gap sweep (module docs): up to [`SWEEP`] cells from where it stopped; a seed in the
    /// first gap found, `Swept` when none was, `Done` once the grid is swept.
    #[inline(never)]
    fn sweep<T: Tracer>(&mut self, tracer: &mut T) -> Step {
        let end = (self.sweep + SWEEP).min(self.cells.len());
        while self.sweep < end {
            let k = self.sweep;
            self.sweep += 1;
            let c = self.cells[k];
            if !open(c) {
                continue;
            }
            let (i, j) = (k % self.cols, k / self.cols);
            let bits = self.rng.next_u64();
            let (u, v) = (f64::from(bits as u32), f64::from((bits >> 32) as u32));
            let x = (i as f64 + u * (1.0 / 4_294_967_296.0)) * self.cell;
            let y = (j as f64 + v * (1.0 / 4_294_967_296.0)) * self.cell;
            if !self.in_bounds(x, y) {
                continue;
            }
            let r = self.r_at(x, y);
            if self.hinted(c, x, y, r) {
                continue;
            }
            if self.blocked(x, y, r).is_none() {
                tracer.begin(None);
                tracer.tried(x, y, Outcome::Accepted);
                return Step::Accepted(self.push(x, y, r, NO_PARENT, 0, (0.0, 0.0)));
            }
        }
        if self.sweep < self.cells.len() {
            Step::Swept
        } else {
            Step::Done
        }
    }

    /// One step: pick a random active point `p`, try up to `k` candidates in `[r(p), 2r(p))`,
    /// accept the first that keeps the pair rule, or retire `p`. The first call on an empty
    /// sampler places a seed uniformly at random (group 0). With no point active, the gap
    /// sweep (module docs): a seed in a gap, [`Step::Swept`], or [`Step::Done`].
    pub fn step(&mut self) -> Step {
        self.step_traced(&mut crate::NoTrace)
    }

    /// [`step`](VariableSampler::step), reporting the active point and every candidate to
    /// `tracer` as it goes.
    pub fn step_traced<T: Tracer>(&mut self, tracer: &mut T) -> Step {
        self.step_with(tracer)
    }

    /// The step, one copy per tracer type (and out of line, so `fill`, `step_points` and the
    /// rest call it rather than each carry a copy).
    #[inline(never)]
    fn step_with<T: Tracer>(&mut self, tracer: &mut T) -> Step {
        if self.frontier.active().is_empty() {
            if !self.positions.is_empty() {
                self.iterations += 1;
                return self.sweep(tracer);
            }
            let x = below(candidates::unit(&mut self.rng) * self.width, self.width);
            let y = below(candidates::unit(&mut self.rng) * self.height, self.height);
            self.iterations += 1;
            tracer.begin(None);
            tracer.tried(x, y, Outcome::Accepted);
            let r = self.r_at(x, y);
            return Step::Accepted(self.push(x, y, r, NO_PARENT, 0, (0.0, 0.0)));
        }
        self.iterations += 1;
        let pick = self.frontier.pick(&mut self.rng);
        if let Some(q) = self.frontier.early(pick) {
            self.sink = self.touch(q);
        }
        let parent = self.frontier.point(pick.slot);
        tracer.begin(Some(parent));
        let (px, py) = (
            self.positions[2 * parent as usize],
            self.positions[2 * parent as usize + 1],
        );
        let rp = self.radii[parent as usize];
        let group = self.groups[parent as usize];
        // A loop for each scheme, each testing its candidates with `candidate`: one loop over an
        // enum of both was 440 B smaller, but its call a candidate cost classic 5-9 % in wasm.
        if self.scheme == Scheme::Dense {
            // The walk round the point (scheme/dense.rs).
            let h = self.frontier.heading(pick.slot);
            let mut walk = dense::Walk::start(&self.compass, &mut self.rng, h, rp, self.tries);
            while let Some((dx, dy)) = walk.current() {
                if let Some((x, y, r)) = self.candidate(tracer, parent, (px, py), (dx, dy)) {
                    let child = self.push(x, y, r, parent, group, walk.u);
                    let next = walk.accepted(&self.compass, &mut self.rng);
                    self.frontier.set_heading(pick.slot, next);
                    self.frontier.grew(pick);
                    return Step::Accepted(child);
                }
                walk.miss(&self.rotation);
            }
        } else {
            let mut tries = classic::Candidates::new(self.tries);
            while let Some((dx, dy)) = tries.next(&self.compass, &mut self.rng, rp) {
                if let Some((x, y, r)) = self.candidate(tracer, parent, (px, py), (dx, dy)) {
                    self.frontier.grew(pick);
                    return Step::Accepted(self.push(x, y, r, parent, group, (0.0, 0.0)));
                }
            }
        }
        self.frontier.retire(pick);
        Step::Retired(parent)
    }

    /// The candidate at offset `(dx, dy)` from `parent` (at `(px, py)`): brought into the
    /// domain on a torus, tested, and reported to `tracer`; where it goes and its radius if it
    /// keeps the pair rule.
    #[inline(always)]
    fn candidate<T: Tracer>(
        &self,
        tracer: &mut T,
        parent: u32,
        (px, py): (f64, f64),
        (dx, dy): (f64, f64),
    ) -> Option<(f64, f64, f64)> {
        let (mut x, mut y) = (px + dx, py + dy);
        if self.torus() {
            (x, y) = (fold(x, self.width), fold(y, self.height));
        }
        if !self.in_bounds(x, y) {
            tracer.tried(x, y, Outcome::OutOfBounds);
            return None;
        }
        let c = if T::DETAIL { EMPTY } else { self.cell_at(x, y) };
        if c == COVERED {
            tracer.tried(x, y, Outcome::TooClose(NO_PARENT));
            return None;
        }
        let r = self.r_at(x, y);
        // The parent first, with no search: the candidate is at least r(p) from it, so it is
        // too close when nearer than its own radius (uphill, where the radius grows).
        if dx * dx + dy * dy < r * r {
            tracer.tried(x, y, Outcome::TooClose(parent));
            return None;
        }
        // The cell's hint, a disc that holds its centre, blocks about half of the blocked
        // candidates that reach here (and four in five of the sweep's spots), no search.
        if self.hinted(c, x, y, r) {
            tracer.tried(x, y, Outcome::TooClose(NO_PARENT));
            return None;
        }
        match self.blocked(x, y, r) {
            Some(s) => {
                tracer.tried(
                    x,
                    y,
                    Outcome::TooClose(if T::DETAIL { s } else { NO_PARENT }),
                );
                None
            }
            None => {
                tracer.tried(x, y, Outcome::Accepted);
                Some((x, y, r))
            }
        }
    }

    /// Step until `n` more points are accepted or the sampler is done; how many were.
    pub fn step_points(&mut self, n: u32) -> u32 {
        accept(n, || self.step())
    }

    /// Step until done; how many points were accepted.
    pub fn fill(&mut self) -> u32 {
        self.step_points(u32::MAX)
    }

    /// A seed at `(x, y)` in `group`, active, with the radius there; refused (nothing changes)
    /// out of bounds or where the pair rule fails.
    pub fn add_seed(&mut self, x: f64, y: f64, group: u32) -> Result<u32, SeedError> {
        self.add_point(x, y, group, NO_PARENT)
    }

    /// [`add_seed`](VariableSampler::add_seed) with a parent (an earlier point, or
    /// [`NO_PARENT`]), as [`Sampler::add_point`](crate::Sampler::add_point): how a set is
    /// carried to another sampler with its tree. The pair rule holds; the edge is the caller's.
    pub fn add_point(&mut self, x: f64, y: f64, group: u32, parent: u32) -> Result<u32, SeedError> {
        if parent != NO_PARENT && parent as usize >= self.len() {
            return Err(SeedError::NoSuchParent);
        }
        if !self.in_bounds(x, y) {
            return Err(SeedError::OutOfBounds);
        }
        let r = self.r_at(x, y);
        if let Some(s) = self.blocked(x, y, r) {
            return Err(SeedError::TooClose(s));
        }
        self.frontier.forget_pick();
        Ok(self.push(x, y, r, parent, group, (0.0, 0.0)).index)
    }

    /// Run up to `n` iterations (or until done); how many points were accepted.
    pub fn step_iterations(&mut self, n: u32) -> u32 {
        iterate(n, || self.step())
    }

    /// The point nearest to `(x, y)` (clamped to the domain), or `None` when there are none:
    /// rings of cells outward from `(x, y)`'s cell until the ring is farther than the best
    /// found. On a torus, the shortest way round: the images of `(x, y)` one period away
    /// are looked up too, those nearer the domain than the best found.
    #[must_use]
    pub fn nearest(&self, x: f64, y: f64) -> Option<u32> {
        if self.is_empty() {
            return None;
        }
        let (x, y) = (x.clamp(0.0, self.width), y.clamp(0.0, self.height));
        let mut best = self.nearest_from(x, y, (None, f64::INFINITY));
        if self.torus() {
            let (w, h) = (self.width, self.height);
            for (dx, dy) in [(-w, 0.0), (w, 0.0), (0.0, -h), (0.0, h)]
                .into_iter()
                .chain([(-w, -h), (-w, h), (w, -h), (w, h)])
            {
                let (ix, iy) = (x + dx, y + dy);
                // The image's distance to the domain: no point of it is nearer.
                let gx = (-ix).max(ix - w).max(0.0);
                let gy = (-iy).max(iy - h).max(0.0);
                if gx * gx + gy * gy < best.1 {
                    best = self.nearest_from(ix, iy, best);
                }
            }
        }
        best.0
    }

    /// [`nearest`](VariableSampler::nearest)'s ring search from `(x, y)` (in the domain or
    /// outside it), improving on `best` (an index and its squared distance). Out of line: one
    /// copy for the point and its images (the `.wasm` size).
    #[inline(never)]
    fn nearest_from(&self, x: f64, y: f64, best: (Option<u32>, f64)) -> (Option<u32>, f64) {
        let (cx, cy) = self.cell_of(x, y);
        let (mut best, mut best_d2) = best;
        for ring in 0..self.cols.max(self.rows) {
            // Every cell of this ring is at least (ring - 1) cells from (x, y).
            let gap = (ring as f64 - 1.0).max(0.0) * self.cell;
            if gap * gap > best_d2 {
                break;
            }
            let (x0, x1) = (cx as isize - ring as isize, cx as isize + ring as isize);
            let (y0, y1) = (cy as isize - ring as isize, cy as isize + ring as isize);
            for j in y0..=y1 {
                if j < 0 || j as usize >= self.rows {
                    continue;
                }
                let step = if j == y0 || j == y1 {
                    1
                } else {
                    (x1 - x0).max(1) as usize
                };
                for i in (x0..=x1).step_by(step) {
                    if i < 0 || i as usize >= self.cols {
                        continue;
                    }
                    let s = self.cells[j as usize * self.cols + i as usize];
                    if s >= HINT {
                        continue;
                    }
                    let (sx, sy) = (
                        self.positions[2 * s as usize],
                        self.positions[2 * s as usize + 1],
                    );
                    let d2 = (sx - x) * (sx - x) + (sy - y) * (sy - y);
                    if d2 < best_d2 {
                        (best, best_d2) = (Some(s), d2);
                    }
                }
            }
        }
        (best, best_d2)
    }

    /// Forget every point; the radius field, options and generator state stay.
    pub fn reset(&mut self) {
        self.cells.fill(EMPTY);
        self.reach.fill(0);
        self.sweep = 0;
        self.positions.clear();
        self.radii.clear();
        self.parents.clear();
        self.groups.clear();
        self.frontier.clear();
        self.r_seen = self.r_min;
        self.iterations = 0;
    }

    /// Flat `[x0, y0, x1, y1, …]`, as [`Sampler::positions`](crate::Sampler::positions).
    #[must_use]
    pub fn positions(&self) -> &[f64] {
        &self.positions
    }

    /// Each point's radius `r(p)`, the one the pair rule uses.
    #[must_use]
    pub fn radii(&self) -> &[f64] {
        &self.radii
    }

    /// Each point's parent ([`NO_PARENT`] for seeds).
    #[must_use]
    pub fn parents(&self) -> &[u32] {
        &self.parents
    }

    /// Each point's group.
    #[must_use]
    pub fn groups(&self) -> &[u32] {
        &self.groups
    }

    /// The active points' indices.
    #[must_use]
    pub fn active(&self) -> &[u32] {
        self.frontier.active()
    }

    /// How many points.
    #[must_use]
    pub fn len(&self) -> usize {
        self.parents.len()
    }

    /// Whether there are none.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.parents.is_empty()
    }

    /// Whether it is saturated: no point active, the gap sweep over, and at least one point.
    #[must_use]
    pub fn is_done(&self) -> bool {
        self.frontier.active().is_empty()
            && !self.parents.is_empty()
            && self.sweep >= self.cells.len()
    }

    /// Steps taken.
    #[must_use]
    pub fn iterations(&self) -> u64 {
        self.iterations
    }

    /// The domain's width.
    #[must_use]
    pub fn width(&self) -> f64 {
        self.width
    }

    /// The domain's height.
    #[must_use]
    pub fn height(&self) -> f64 {
        self.height
    }

    /// The smallest radius, `r_min` (the grid is built for it).
    #[must_use]
    pub fn radius(&self) -> f64 {
        self.r_min
    }

    /// Candidates tried per step before a point retires.
    #[must_use]
    pub fn tries(&self) -> u32 {
        self.tries
    }

    /// The candidate scheme (see the module docs).
    #[must_use]
    pub fn scheme(&self) -> candidates::Scheme {
        self.scheme
    }

    /// Always `false` (not built for variable radius yet).
    #[must_use]
    pub fn non_crossing(&self) -> bool {
        false
    }

    /// Whether the domain is a torus ([`Options::wrap`]).
    #[must_use]
    pub fn wrap(&self) -> bool {
        self.wrap
    }

    /// Always `false`: [`Options::maximal`] is for one radius ([`Error::Maximal`] here).
    #[must_use]
    pub fn maximal(&self) -> bool {
        false
    }

    /// The grid's columns and rows.
    #[must_use]
    pub fn grid_size(&self) -> (usize, usize) {
        (self.cols, self.rows)
    }

    /// `(r_min, r_max)`.
    #[must_use]
    pub fn radius_range(&self) -> (f64, f64) {
        (self.r_min, self.r_max)
    }

    /// The grid's cell side, `r_min/√2`.
    #[must_use]
    pub fn cell_size(&self) -> f64 {
        self.cell
    }

    /// Bytes held: every array at its capacity, which never changes after `build`.
    #[must_use]
    pub fn memory_bytes(&self) -> usize {
        self.cells.capacity() * 4
            + self.reach.capacity()
            + self.rings.bytes()
            + self.positions.capacity() * 8
            + self.radii.capacity() * 8
            + (self.parents.capacity() + self.groups.capacity()) * 4
            + self.frontier.bytes()
    }
}

impl<F: RadiusField> Iterator for VariableSampler<F> {
    type Item = Point;
    fn next(&mut self) -> Option<Point> {
        next_point(|| self.step())
    }
}
