//! The background grid: square cells `r/√2` wide, so a cell's diagonal is `r` and a cell can hold
//! at most one point. Each cell stores the index of its point, or [`EMPTY`].
//!
//! A candidate in cell `C` can only conflict with points in the 5×5 block around `C`: a point
//! three cells away is at least `2·r/√2 = 1.41r` away. Which half of `C` the candidate is in
//! trims that to 4×4: left of `C`'s middle, column +2 is at least `1.5·r/√2 = 1.06r` away;
//! right of it, column −2 is. Rows likewise. So the check reads 16 cells, never 25.
//!
//! ```text
//!   candidate in the lower-right quarter of C:
//!       -2  -1   0  +1  +2
//!   -2   .   .   .   .   .        # : checked (4 rows of 4 contiguous cells)
//!   -1   .   #   #   #   #        . : at least 1.06r away, skipped
//!    0   .   #   C*  #   #        C : occupied => blocked at once (a cell's diagonal is < r)
//!   +1   .   #   #   #   #
//!   +2   .   #   #   #   #
//! ```
//!
//! Each cell stores its point's offset inside the cell, in cell units, as two `f32` (+∞ when
//! empty), in separate x and y arrays: a row of the window is one 4-lane SIMD load per axis,
//! and the check is branch-free arithmetic on contiguous memory (`(∞ - x)²` is never small).
//! `f32` is good to ~2e-6 relative here, so the fast test answers "surely closer than r" below
//! `(r/cell)²(1 − 1e-5)` and "surely not" above `(r/cell)²(1 + 1e-5)`; only in between (rare)
//! does the exact `f64` test on the stored positions decide, so answers are exactly those of
//! an all-`f64` grid at 12 bytes a cell instead of 20. The grid is padded by 3 empty cells on
//! each side, so no window needs bounds checks; a large grid is held in vertical bands, each
//! with copies of its neighbours' 3 nearest columns (`BAND`), so a window's rows share memory
//! pages (13 bytes a cell then, at most 15). The cell is shrunk by a relative 1e-12, so two
//! points in one cell are always closer than `r` and the distance test alone keeps "one point
//! per cell" true.

use crate::Error;
use crate::math;
use alloc::{vec, vec::Vec};

#[cfg(all(test, feature = "bands"))]
mod bands;
#[cfg(test)]
mod exactness;
mod lanes;

/// Marks an empty cell (and, in the parent array, "no parent").
pub const EMPTY: u32 = u32::MAX;

/// The most grid cells (`ceil(w/cell) × ceil(h/cell)`, before padding) a sampler may allocate
/// unless [`Options::max_cells`](crate::Options::max_cells) says otherwise (the wasm build
/// keeps it). A cell is 12 bytes (its point's index and `f32` offsets), so the grid is at most
/// 96 MiB (plus padding); points cost 28 bytes each, at most one per cell (a saturated set holds
/// fewer: docs/performance.md, Memory). A 3840×2160 canvas at `r = 2` needs 4.2 M cells.
///
/// ```
/// use poisson_tree::{Error, MAX_CELLS, Options};
/// assert_eq!(MAX_CELLS, 8_388_608);
/// assert!(matches!(Options::new(7680.0, 4320.0, 2.0).build(), Err(Error::TooManyCells(c)) if c > MAX_CELLS as f64));
/// ```
pub const MAX_CELLS: u64 = 1 << 23;

/// The highest cap [`Options::max_cells`](crate::Options::max_cells) accepts: a point's index
/// is a `u32` and [`NO_PARENT`](crate::NO_PARENT) takes the last value, so a grid (at most one
/// point a cell) may have up to `2³² − 2` cells.
pub const CELL_LIMIT: u64 = u32::MAX as u64 - 1;

/// Empty cells around the grid: 3, the dense gather's reach, so no window needs clamping.
const PAD: usize = 3;

/// Whether large grids are held in bands (the `bands` feature, default; `poisson-tree/slim`
/// goes without, for its size budget).
const BANDED: bool = cfg!(feature = "bands");

/// A grid of more than this many cells is held in vertical bands of `BAND` columns (below),
/// unless that takes over 5/4 of its memory (a narrow grid); a smaller one is one band, row by
/// row, as without the feature: where the plain layout's pages already fit the TLB, banding
/// gains nothing (bench/matrix.mjs; docs/performance.md, Large grids: the banded layout).
const BANDED_CELLS: usize = 1 << 19;

/// Columns of a band. Each band also keeps copies of its neighbours' nearest 3 columns (where a
/// one-band grid has its padding), so every window a test reads lies inside one band, whose
/// rows are `BAND + 6` cells, 280 bytes an array: a 4 KB page holds 14 rows of a band, and a
/// window's rows share pages. In a grid of whole rows, each row of a window sat on its own page,
/// and a large grid's time went to TLB misses (docs/performance.md, Large grids).
///
/// ```text
///            band b − 1                          band b
///   ┌───┬─────── 64 of its own ───────┬───┐
///   │ 3 │                             │ 3 │ ← copies of band b's first 3 columns
///   └───┴─────────────────────────────┴───┘
///                                   ┌───┬─────── 64 of its own ───────┬───┐
///     copies of b − 1's last 3 →    │ 3 │                             │ 3 │
///                                   └───┴─────────────────────────────┴───┘
/// ```
const BAND: usize = 64;

/// The most points a [`Grid::gather7`] window gives (its 7 × 7 cells but the centre), and room
/// for the `FAR` padding after them that the four-lane tests read.
pub(crate) const NEAR_CAP: usize = 7 * 7 - 1 + 3;

/// Relative margin of the f32 test: `f32` distances in cell units are good to ~2e-6 relative,
/// so below `(r/cell)²·(1 − 1e-5)` a pair is surely closer than `r`, at or above
/// `(r/cell)²·(1 + 1e-5)` surely not; in between (rare), the exact `f64` test decides.
const MARGIN: f64 = 1e-5;

/// The least dense ε whose candidates the f32 test settles against their own point: a dense
/// candidate is `r(1 + ε)` from it, and `(1 + ε)²` must clear the margin with room for the f32
/// error. Below it (`Options::dense_epsilon`), the point would send every candidate it tested
/// on to the exact test: the fixed radius then leaves the point out of the fast test and tests
/// it exactly, alone (src/neighbourhood/fixed.rs).
pub(crate) const SETTLED_EPSILON: f64 = 0.75 * MARGIN;

// The default ε is settled (`DENSE_EPSILON`).
const _: () = assert!(crate::candidates::DENSE_EPSILON >= SETTLED_EPSILON);

/// The points near one active point, as `f32` offsets from it in cell units (with their
/// indices, for the exact test), structure-of-arrays so the test vectorises.
#[derive(Clone)]
pub(crate) struct Near {
    xs: [f32; NEAR_CAP],
    ys: [f32; NEAR_CAP],
    ids: [u32; NEAR_CAP],
    len: usize,
}

impl core::fmt::Debug for Near {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        write!(f, "Near({} points)", self.len)
    }
}

impl Near {
    /// The gathered points: `(x, y)` from the gathering point in cell units, and the index.
    pub(crate) fn points(&self) -> impl Iterator<Item = (f32, f32, u32)> + '_ {
        (0..self.len).map(|k| (self.xs[k], self.ys[k], self.ids[k]))
    }

    pub(crate) fn new() -> Near {
        Near {
            xs: [0.0; NEAR_CAP],
            ys: [0.0; NEAR_CAP],
            ids: [EMPTY; NEAR_CAP],
            len: 0,
        }
    }

    /// Whether some gathered point is closer than `sqrt(d2)` to `(x, y)` (cell units, from the
    /// gathering point), in `f32`.
    #[inline]
    pub(crate) fn holds(&self, (x, y): (f32, f32), d2: f32) -> bool {
        (0..self.len)
            .step_by(4)
            .any(|b| self.four(b, (x, y), d2, d2).0 != 0)
    }

    /// [`lanes::four`] on the gathered points `b..b + 4` (`b` a multiple of 4 below `len`: the
    /// gather left `FAR` in the slots after the last point up to a multiple of 4).
    #[inline(always)]
    fn four(&self, b: usize, c: (f32, f32), lo: f32, hi: f32) -> (u32, u32) {
        assert!(b + 4 <= NEAR_CAP);
        // SAFETY: asserted just above.
        let (xs, ys) = unsafe {
            (
                &*(self.xs.as_ptr().add(b) as *const [f32; 4]),
                &*(self.ys.as_ptr().add(b) as *const [f32; 4]),
            )
        };
        lanes::four(xs, ys, c, lo, hi)
    }

    /// Whether a gathered point is closer than `r` to the candidate at offset `(ox, oy)` from the
    /// active point (`(x, y)` absolute).
    #[inline]
    pub(crate) fn blocked(
        &self,
        grid: &Grid,
        (ox, oy): (f64, f64),
        (x, y): (f64, f64),
        positions: &[f64],
    ) -> bool {
        let c = ((ox * grid.inv_cell) as f32, (oy * grid.inv_cell) as f32);
        // Four at a time (grid/lanes.rs), in the gather's order. Trying first the point that
        // blocked the previous candidate (one neighbour blocks an arc of the walk) paid while
        // this was a scalar loop; with four lanes it cost more than it saved, in time and bytes
        // (docs/history.md, session 10).
        let mut unsure = false;
        for b in (0..self.len).step_by(4) {
            let (sure, maybe) = self.four(b, c, grid.lo, grid.hi);
            if sure != 0 {
                return true;
            }
            unsure |= maybe != 0;
        }
        // The exact test over this list, not the grid's 5×5 block: the list is in cache, and
        // the grid's version was slower for the dense scheme (same answers; docs/history.md).
        unsure
            && self.ids[..self.len].iter().any(|&j| {
                let (dx, dy) = (
                    positions[2 * j as usize] - x,
                    positions[2 * j as usize + 1] - y,
                );
                dx * dx + dy * dy < grid.r2
            })
    }
}

/// Local coordinate of an empty cell: every distance to it is infinite, in `f32`.
/// (Not ∞ but the largest f32 whose 4 bytes are equal, so filling the arrays is a `memset`:
/// offsets this large square to +∞ all the same.)
const FAR: f32 = f32::from_bits(0x7f7f_7f7f);

#[derive(Debug, Clone)]
#[doc(hidden)]
pub struct Grid {
    /// Point index per cell, `EMPTY` if none.
    cells: Vec<u32>,
    /// Each point's offset inside its cell, in cell units (`[0, 1]`), `FAR` if none: what the
    /// hot check reads. `f32`, so a cell costs 8 bytes there and a SIMD op tests 4 cells.
    lx: Vec<f32>,
    ly: Vec<f32>,
    /// Cells from a row of a band to the next: `BAND + 6`, or `cols + 6` for one band.
    stride: usize,
    /// Cells from a column to its copy in the next band (0 for one band).
    shift: usize,
    cols: usize,
    rows: usize,
    inv_cell: f64,
    /// `2 / cell`: half-cell units, for the window choice.
    inv_half: f64,
    cell: f64,
    r2: f64,
    /// `(r/cell)²·(1 ∓ MARGIN)`: the f32 test's sure-blocked and sure-clear bounds.
    lo: f32,
    hi: f32,
}

impl Grid {
    /// Cell side, columns and rows for a domain, or the cap's error; allocates nothing.
    pub(crate) fn shape(
        width: f64,
        height: f64,
        radius: f64,
        max_cells: u64,
    ) -> Result<(f64, f64, f64), Error> {
        let cell = radius / core::f64::consts::SQRT_2 * (1.0 - 1e-12);
        let cols = math::ceil(width / cell).max(1.0);
        let rows = math::ceil(height / cell).max(1.0);
        let total = cols * rows;
        if total > max_cells as f64 {
            return Err(Error::TooManyCells(total));
        }
        Ok((cell, cols, rows))
    }

    /// Cells of the grid for these options, padding included (each array has one entry a cell).
    /// Past what the address space can hold (a raised cap on a 32-bit target), out of memory.
    pub(crate) fn cells_for(
        width: f64,
        height: f64,
        radius: f64,
        max_cells: u64,
    ) -> Result<usize, Error> {
        let (_, cols, rows) = Grid::shape(width, height, radius, max_cells)?;
        let side = |n: f64| usize::try_from(n as u64).ok();
        side(cols)
            .zip(side(rows))
            .and_then(|(c, r)| {
                let (bands, stride) = Grid::layout(c, r);
                bands
                    .checked_mul(stride)?
                    .checked_mul(r.checked_add(2 * PAD)?)?
                    .checked_add(1)
            })
            .filter(|n| n.checked_mul(12).is_some())
            .ok_or(Error::OutOfMemory(usize::MAX))
    }

    /// Bands and stride for a grid of `cols × rows` (`rows ≥ 1`). The arrays hold
    /// `bands · stride · (rows + 6) + 1` cells: one slot past the last band, for gather7's eighth
    /// column there.
    fn layout(cols: usize, rows: usize) -> (usize, usize) {
        let bands = cols.div_ceil(BAND);
        // Banded when large, and when a row of all the bands (each with its copies, the last one
        // partly empty) is at most 5/4 of a plain row: a grid 65 columns wide stays plain, where
        // two bands would double its memory. (In u64: no overflow on 32-bit targets.)
        let wide = 4 * bands as u64 * (BAND + 2 * PAD) as u64 <= 5 * (cols + 2 * PAD) as u64;
        if BANDED && cols > BANDED_CELLS / rows && wide {
            (bands, BAND + 2 * PAD)
        } else {
            (1, cols + 2 * PAD)
        }
    }

    /// The grid; `cells_for` must have said yes to the same arguments.
    pub(crate) fn new(width: f64, height: f64, radius: f64, max_cells: u64) -> Result<Grid, Error> {
        let (cell, cols, rows) = Grid::shape(width, height, radius, max_cells)?;
        let (cols, rows) = (cols as usize, rows as usize);
        let (bands, stride) = Grid::layout(cols, rows);
        let band = stride * (rows + 2 * PAD);
        // `cells_for` said yes to these: no overflow.
        let n = bands * band + 1;
        let rc2 = (radius / cell) * (radius / cell);
        Ok(Grid {
            cells: vec![EMPTY; n],
            lx: vec![FAR; n],
            ly: vec![FAR; n],
            stride,
            shift: if bands > 1 { band - BAND } else { 0 },
            cols,
            rows,
            inv_cell: 1.0 / cell,
            inv_half: 2.0 / cell,
            cell,
            r2: radius * radius,
            lo: (rc2 * (1.0 - MARGIN)) as f32,
            hi: (rc2 * (1.0 + MARGIN)) as f32,
        })
    }

    /// Column and row of an in-bounds position.
    #[inline]
    pub(crate) fn cell_of(&self, x: f64, y: f64) -> (usize, usize) {
        // `as` saturates, and `min` guards x*inv_cell rounding up to `cols` when x is just below w.
        let i = ((x * self.inv_cell) as usize).min(self.cols - 1);
        let j = ((y * self.inv_cell) as usize).min(self.rows - 1);
        (i, j)
    }

    /// Index of cell `(i, j)` (in the grid) in the padded arrays.
    #[inline]
    fn slot(&self, i: usize, j: usize) -> usize {
        debug_assert!(i < self.cols && j < self.rows);
        // Band `i / BAND` begins `shift` cells on from where the one before it would have
        // continued (a shift, BAND being a power of two; `shift` is 0 for one band).
        let first = if BANDED {
            i + PAD + i / BAND * self.shift
        } else {
            i + PAD
        };
        first + (j + PAD) * self.stride
    }

    /// Offset of `(x, y)` inside cell `(i, j)`, in cell units.
    #[inline]
    fn local(&self, x: f64, y: f64, i: usize, j: usize) -> (f32, f32) {
        (
            (x * self.inv_cell - i as f64) as f32,
            (y * self.inv_cell - j as f64) as f32,
        )
    }

    #[inline]
    pub(crate) fn insert(&mut self, x: f64, y: f64, index: u32) {
        let (i, j) = self.cell_of(x, y);
        let (fx, fy) = self.local(x, y, i, j);
        self.set(i, j, (index, fx, fy));
    }

    /// Write cell `(i, j)`: in its band, and in the neighbour band that keeps a copy of it.
    #[inline]
    fn set(&mut self, i: usize, j: usize, (index, fx, fy): (u32, f32, f32)) {
        let s = self.slot(i, j);
        (self.cells[s], self.lx[s], self.ly[s]) = (index, fx, fy);
        // One band (`shift` 0) keeps no copies: a branch, so those grids pay nothing more.
        if !BANDED || self.shift == 0 {
            return;
        }
        // The copy's slot: `shift` cells back (one of a band's first 3 columns) or on (its last
        // 3). Before the first band the difference wraps below 0, and after the last the sum
        // passes the arrays' end (by 3 rows and more): no copy there.
        let copy = match i % BAND {
            c if c < PAD => s.wrapping_sub(self.shift),
            c if c >= BAND - PAD => s.wrapping_add(self.shift),
            _ => return,
        };
        if copy < self.cells.len() {
            (self.cells[copy], self.lx[copy], self.ly[copy]) = (index, fx, fy);
        }
    }

    pub(crate) fn clear(&mut self) {
        self.cells.fill(EMPTY);
        self.lx.fill(FAR);
        self.ly.fill(FAR);
    }

    /// Copy into `near` every point other than the one at `(x, y)` (in bounds) that lies
    /// within `sqrt(max_d2)` of it, from the 7×7 cells around its cell. One pass per step; the
    /// candidates then test only this list.
    #[inline]
    pub(crate) fn gather7(&self, x: f64, y: f64, max_d2: f64, near: &mut Near) {
        // A row is read 8 cells wide, two 4-lane ops (grid/lanes.rs): the window's 7 and one past
        // it, whose bit is dropped. That eighth may be the next row's padding, and the arrays
        // have one slot more at the end for the last row's.
        let (i, j) = self.cell_of(x, y);
        let (px, py) = self.local(x, y, i, j);
        let max = (max_d2 * self.inv_cell * self.inv_cell * (1.0 + MARGIN)) as f32;
        let st = self.stride;
        // The window's top-left cell: 3 up and 3 left of (i, j), inside the padding.
        let origin = self.slot(i, j) - 3 * st - 3;
        assert!(
            origin + 6 * st + 8 <= self.lx.len()
                && self.ly.len() == self.lx.len()
                && self.cells.len() == self.lx.len()
        );
        let cols: [f32; 8] = core::array::from_fn(|k| k as f32 - 3.0 - px);
        let (mut ox, mut oy) = ([0.0; 8], [0.0; 8]);
        let mut len = 0;
        for row in 0..7 {
            let from = origin + row * st;
            // SAFETY: asserted above: every row of the window is inside the arrays.
            let (rx, ry, ids) = unsafe {
                (
                    &*(self.lx.as_ptr().add(from) as *const [f32; 8]),
                    &*(self.ly.as_ptr().add(from) as *const [f32; 8]),
                    &*(self.cells.as_ptr().add(from) as *const [u32; 8]),
                )
            };
            let dy = row as f32 - 3.0 - py;
            let mut keep = lanes::row((rx, ry), &cols, dy, max, (&mut ox, &mut oy)) & 0x7f;
            if row == 3 {
                // The centre cell: the point at (x, y) itself.
                keep &= !(1 << 3);
            }
            // About 3 of a row's cells are kept: a loop over the set bits costs less than
            // writing all seven (measured, and the branch is cheap at these counts).
            while keep != 0 {
                let k = keep.trailing_zeros() as usize;
                keep &= keep - 1;
                // SAFETY: k < 7, and at most 48 cells are kept (NEAR_CAP).
                unsafe {
                    *near.xs.get_unchecked_mut(len) = *ox.get_unchecked(k);
                    *near.ys.get_unchecked_mut(len) = *oy.get_unchecked(k);
                    *near.ids.get_unchecked_mut(len) = *ids.get_unchecked(k);
                }
                len += 1;
            }
        }
        // Pad to a multiple of 4 with points that are nowhere, for the four-lane tests.
        for k in len..len + 3 {
            near.xs[k] = FAR;
            near.ys[k] = FAR;
        }
        near.len = len;
    }

    /// [`gather7`](Grid::gather7) on a torus of sides `side`, for a point near a seam: every
    /// point within `sqrt(max_d2)` (< half of each side) of `(x, y)` the shortest way round, but
    /// the one at it, as offsets in cell units. Cold (the maximal pass near seams), so by
    /// position, not by the `f32` offsets: the window wraps, ±4 cells (a last column or row
    /// narrower than a cell still leaves 3 whole ones, past `2r`), each cell once.
    #[cold]
    pub(crate) fn gather_torus(
        &self,
        x: f64,
        y: f64,
        max_d2: f64,
        (w, h): (f64, f64),
        positions: &[f64],
        near: &mut Near,
    ) {
        let (ci, cj) = self.cell_of(x, y);
        let span =
            |c: usize, n: usize| -> (usize, usize) { if n <= 9 { (0, n) } else { (c + n - 4, 9) } };
        let ((i0, ni), (j0, nj)) = (span(ci, self.cols), span(cj, self.rows));
        let mut len = 0;
        for dj in 0..nj {
            let j = (j0 + dj) % self.rows;
            for di in 0..ni {
                let i = (i0 + di) % self.cols;
                let p = self.cells[self.slot(i, j)];
                if p == EMPTY {
                    continue;
                }
                let dx = crate::domain::shortest(positions[2 * p as usize] - x, w);
                let dy = crate::domain::shortest(positions[2 * p as usize + 1] - y, h);
                let d2 = dx * dx + dy * dy;
                // Points r apart within 2r of one number at most 24: the list never fills.
                if d2 == 0.0 || d2 > max_d2 || len == NEAR_CAP - 3 {
                    continue;
                }
                near.xs[len] = (dx * self.inv_cell) as f32;
                near.ys[len] = (dy * self.inv_cell) as f32;
                near.ids[len] = p;
                len += 1;
            }
        }
        for k in len..len + 3 {
            near.xs[k] = FAR;
            near.ys[k] = FAR;
        }
        near.len = len;
    }

    /// Whether a point closer than `sqrt(r2)` is stored near `(x, y)` (in bounds): the classic
    /// scheme's hot path. An occupied centre cell blocks at once; then the 4×4 window that the
    /// candidate's half-cell selects (module docs), middle rows first, 4 cells per `f32` op.
    /// Only when some point is within the margin of `r` does the exact `f64` test run.
    #[inline]
    pub(crate) fn blocked(&self, x: f64, y: f64, positions: &[f64]) -> bool {
        // Half-cell coordinates: one float-to-int conversion gives the cell (>> 1) and which
        // half of it (& 1). The `min` guards rounding up at the far edge.
        // SAFETY: (x, y) is in bounds, so 0 <= x * 2/cell < 2·cols + 1 < 2³² (cells are capped).
        let (hx, hy) = unsafe {
            (
                (x * self.inv_half).to_int_unchecked::<u32>() as usize,
                (y * self.inv_half).to_int_unchecked::<u32>() as usize,
            )
        };
        let (hx, hy) = (hx.min(2 * self.cols - 1), hy.min(2 * self.rows - 1));
        let (i, j) = (hx >> 1, hy >> 1);
        let st = self.stride;
        let centre = self.slot(i, j);
        // Window origin: 2 cells up-left of C, or 1 when the candidate is in C's far half.
        let (si, sj) = (hx & 1, hy & 1);
        let origin = centre - (2 - sj) * st - (2 - si);
        // Rows j0..j0+4 and columns i0..i0+4 lie inside the 3-cell padding for any in-bounds
        // point (i < cols, j < rows), and the arrays never change size after `new`.
        debug_assert!(
            origin + 3 * st + 4 <= self.lx.len()
                && self.ly.len() == self.lx.len()
                && centre < self.lx.len()
        );
        // SAFETY: `centre` is in range (above).
        if unsafe { *self.lx.get_unchecked(centre) } != FAR {
            return true;
        }
        let (fx, fy) = self.local(x, y, i, j);
        // Column offsets of the window from C, minus the candidate's own offset.
        let c0 = si as f32 - 2.0 - fx;
        let cols = [c0, c0 + 1.0, c0 + 2.0, c0 + 3.0];
        let r0 = sj as f32 - 2.0 - fy;
        let (lx, ly) = (&self.lx, &self.ly);
        // (sure, unsure) for row k of the window.
        // SAFETY: every row read is [origin + k·st, origin + k·st + 4) for k ≤ 3, in range (above).
        let row = |k: usize| unsafe {
            let from = origin + k * st;
            let (rx, ry) = (
                &*(lx.as_ptr().add(from) as *const [f32; 4]),
                &*(ly.as_ptr().add(from) as *const [f32; 4]),
            );
            let dy = r0 + k as f32;
            let mut d2 = [0.0f32; 4];
            for c in 0..4 {
                let (ex, ey) = (rx[c] + cols[c], ry[c] + dy);
                d2[c] = ex * ex + ey * ey;
            }
            (
                d2.iter().fold(false, |h, &d| h | (d < self.lo)),
                d2.iter().fold(false, |h, &d| h | (d < self.hi)),
            )
        };
        let (a, b) = (row(1), row(2));
        if a.0 | b.0 {
            return true;
        }
        let (c, d) = (row(0), row(3));
        c.0 | d.0 || (a.1 | b.1 | c.1 | d.1 && self.exact(x, y, positions))
    }

    /// The exact `f64` test, for pairs the `f32` test could not settle: is a point closer than
    /// `r` to `(x, y)` (in bounds)?
    #[cold]
    fn exact(&self, x: f64, y: f64, positions: &[f64]) -> bool {
        self.conflict(x, y, self.r2, positions).is_some()
    }

    /// The point closer than `sqrt(r2)` to `(x, y)` (in bounds), if any: the lowest index
    /// among them. The cold path, for reports ([`Outcome::TooClose`](crate::Outcome), seeds).
    pub(crate) fn conflict(&self, x: f64, y: f64, r2: f64, positions: &[f64]) -> Option<u32> {
        self.conflict_before(x, y, r2, positions, EMPTY)
    }

    /// [`conflict_before`](Grid::conflict_before) on a torus `w × h`: the point closer than
    /// `sqrt(r2)` to `(x, y)` (in bounds) directly or across an edge, lowest index first. Each
    /// image of `(x, y)` within `r` of the domain is looked up around its cell, clamped to the
    /// grid: 3 cells reach every point within `r` of an image up to `r` outside (module docs).
    #[inline(never)]
    pub(crate) fn conflict_wrapped(
        &self,
        (x, y): (f64, f64),
        (w, h): (f64, f64),
        r2: f64,
        positions: &[f64],
        end: u32,
    ) -> Option<u32> {
        let r = math::sqrt(r2);
        // The images' shifts on one axis: none, and the period the way of a near edge.
        let shifts = |v: f64, side: f64| {
            let s = if v < r {
                side
            } else if v >= side - r {
                -side
            } else {
                0.0
            };
            [0.0, s]
        };
        let (sx, sy) = (shifts(x, w), shifts(y, h));
        let mut found: Option<u32> = None;
        for (k, dx) in sx.into_iter().enumerate() {
            for (l, dy) in sy.into_iter().enumerate() {
                // A zero second shift is no image: each is looked up once.
                if (k == 1 && dx == 0.0) || (l == 1 && dy == 0.0) {
                    continue;
                }
                if let Some(j) = self.conflict_within(x + dx, y + dy, 3, r2, positions, end) {
                    found = Some(found.map_or(j, |f| f.min(j)));
                }
            }
        }
        found
    }

    /// [`conflict`](Grid::conflict) among the points with an index below `end` only: what the
    /// state held before a step added point `end` (for the trace's replay).
    pub(crate) fn conflict_before(
        &self,
        x: f64,
        y: f64,
        r2: f64,
        positions: &[f64],
        end: u32,
    ) -> Option<u32> {
        self.conflict_within(x, y, 2, r2, positions, end)
    }

    /// The lowest-indexed point below `end` closer than `r` (`r2 = r²`) to `(x, y)` (in
    /// bounds), across the edges too on a torus: the exact, cold test of seeds, the trace,
    /// seam steps and the maximal pass.
    pub(crate) fn conflict_in(
        &self,
        domain: &crate::domain::Domain,
        x: f64,
        y: f64,
        r2: f64,
        positions: &[f64],
        end: u32,
    ) -> Option<u32> {
        if domain.torus() {
            let side = (domain.width, domain.height);
            self.conflict_wrapped((x, y), side, r2, positions, end)
        } else {
            self.conflict_before(x, y, r2, positions, end)
        }
    }

    /// [`conflict_before`](Grid::conflict_before) over the cells within `reach` of `(x, y)`'s
    /// cell (clamped to the grid, so `(x, y)` may lie a little outside it).
    #[inline(never)]
    fn conflict_within(
        &self,
        x: f64,
        y: f64,
        reach: usize,
        r2: f64,
        positions: &[f64],
        end: u32,
    ) -> Option<u32> {
        let mut found = None;
        self.find_near(x, y, reach, |j| {
            if j >= end {
                return false;
            }
            let (dx, dy) = (
                positions[2 * j as usize] - x,
                positions[2 * j as usize + 1] - y,
            );
            if dx * dx + dy * dy < r2 && found.is_none_or(|f| j < f) {
                found = Some(j);
            }
            false
        });
        found
    }

    /// The first point index stored within `reach` cells of the cell of `(x, y)` for which `f`
    /// says yes. Bounds-checked: it is for the rare path (the edge-crossing test).
    pub(crate) fn find_near(
        &self,
        x: f64,
        y: f64,
        reach: usize,
        mut f: impl FnMut(u32) -> bool,
    ) -> Option<u32> {
        let (i, j) = self.cell_of(x, y);
        let (i0, i1) = (i.saturating_sub(reach), (i + reach).min(self.cols - 1));
        let (j0, j1) = (j.saturating_sub(reach), (j + reach).min(self.rows - 1));
        for row in j0..=j1 {
            for i in i0..=i1 {
                let p = self.cells[self.slot(i, row)];
                if p != EMPTY && f(p) {
                    return Some(p);
                }
            }
        }
        None
    }

    pub(crate) fn cell_size(&self) -> f64 {
        self.cell
    }

    /// Bytes held by the grid: 12 per cell (index and two `f32` offsets), padding and a banded
    /// grid's copies included.
    pub(crate) fn bytes(&self) -> usize {
        (self.cells.len() + self.lx.len() + self.ly.len()) * 4
    }
}

impl crate::nearest::Cells for Grid {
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
        let p = self.cells[self.slot(i, j)];
        (p != EMPTY).then_some(p)
    }
}
