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
//! Each cell stores its point's coordinates (+∞ when empty), in separate x and y arrays, so the
//! check is branch-free arithmetic on contiguous memory: `(∞ - x)²` is never `< r²`. The grid
//! is padded by 2 empty cells on each side, so the window needs no bounds checks. The cell is
//! shrunk by a relative 1e-12, so two points in one cell are always closer than `r` and the
//! distance test alone keeps "one point per cell" true.

use crate::Error;

/// Marks an empty cell (and, in the parent array, "no parent").
pub const EMPTY: u32 = u32::MAX;

/// The most grid cells (`ceil(w/cell) × ceil(h/cell)`, before padding) a sampler may allocate.
/// A cell is 20 bytes (its point's `f64` coordinates and index), so the grid is at most
/// 160 MiB; points cost 28 bytes each, at most one per cell (in practice 0.31 per cell
/// classic, 0.44 dense). A 3840×2160 canvas at `r = 2` needs 4.2 M cells.
///
/// ```
/// use poisson_tree::{Error, MAX_CELLS, Options};
/// assert_eq!(MAX_CELLS, 8_388_608);
/// assert!(matches!(Options::new(7680.0, 4320.0, 2.0).build(), Err(Error::TooManyCells(c)) if c > MAX_CELLS as f64));
/// ```
pub const MAX_CELLS: u64 = 1 << 23;

const PAD: usize = 2;

/// The most cells a [`Grid::gather`] window holds (11 × 11), plus the one slot the branch-free
/// append writes past the end.
pub(crate) const NEAR_CAP: usize = 11 * 11 + 1;

/// The points near one active point, structure-of-arrays so the test vectorises.
#[derive(Clone)]
pub(crate) struct Near {
    xs: [f64; NEAR_CAP],
    ys: [f64; NEAR_CAP],
    len: usize,
}

impl core::fmt::Debug for Near {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        write!(f, "Near({} points)", self.len)
    }
}

impl Near {
    pub(crate) fn new() -> Near {
        Near {
            xs: [0.0; NEAR_CAP],
            ys: [0.0; NEAR_CAP],
            len: 0,
        }
    }

    /// Whether any gathered point is closer than `sqrt(r2)` to `(x, y)`. `hint` is the point
    /// that blocked the previous candidate: the dense scheme walks round the circle, and one
    /// neighbour blocks an arc spanning several candidates, so it is tried first. The answer
    /// is the same either way; only the work differs.
    #[inline]
    pub(crate) fn blocked(&self, x: f64, y: f64, r2: f64, hint: &mut usize) -> bool {
        let close = |i: usize| {
            let (dx, dy) = (self.xs[i] - x, self.ys[i] - y);
            dx * dx + dy * dy < r2
        };
        if *hint < self.len && close(*hint) {
            return true;
        }
        match (0..self.len).find(|&i| close(i)) {
            Some(i) => {
                *hint = i;
                true
            }
            None => false,
        }
    }
}

/// Coordinate of an empty cell: every distance to it is infinite.
const FAR: f64 = f64::INFINITY;

#[derive(Debug, Clone)]
pub(crate) struct Grid {
    /// Point index per cell, `EMPTY` if none.
    cells: Vec<u32>,
    /// Point coordinates per cell, `FAR` if none: what the hot check reads.
    xs: Vec<f64>,
    ys: Vec<f64>,
    stride: usize,
    cols: usize,
    rows: usize,
    inv_cell: f64,
    cell: f64,
}

impl Grid {
    pub(crate) fn new(width: f64, height: f64, radius: f64) -> Result<Grid, Error> {
        let cell = radius / core::f64::consts::SQRT_2 * (1.0 - 1e-12);
        let cols = (width / cell).ceil().max(1.0);
        let rows = (height / cell).ceil().max(1.0);
        let total = cols * rows;
        if total > MAX_CELLS as f64 {
            return Err(Error::TooManyCells(total));
        }
        let (cols, rows) = (cols as usize, rows as usize);
        let stride = cols + 2 * PAD;
        Ok(Grid {
            cells: vec![EMPTY; stride * (rows + 2 * PAD)],
            xs: vec![FAR; stride * (rows + 2 * PAD)],
            ys: vec![FAR; stride * (rows + 2 * PAD)],
            stride,
            cols,
            rows,
            inv_cell: 1.0 / cell,
            cell,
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

    #[inline]
    fn slot(&self, x: f64, y: f64) -> usize {
        let (i, j) = self.cell_of(x, y);
        (j + PAD) * self.stride + i + PAD
    }

    #[inline]
    pub(crate) fn insert(&mut self, x: f64, y: f64, index: u32) {
        let s = self.slot(x, y);
        self.cells[s] = index;
        self.xs[s] = x;
        self.ys[s] = y;
    }

    pub(crate) fn clear(&mut self) {
        self.cells.fill(EMPTY);
        self.xs.fill(FAR);
        self.ys.fill(FAR);
    }

    /// Copy into `near` every point within `sqrt(max_d2)` of `(x, y)` among the cells at most
    /// `reach` away. One pass per step; the candidates then test only this short list.
    #[inline]
    pub(crate) fn gather(&self, x: f64, y: f64, reach: usize, max_d2: f64, near: &mut Near) {
        let (i, j) = self.cell_of(x, y);
        let (i0, i1) = (i.saturating_sub(reach), (i + reach).min(self.cols - 1));
        let (j0, j1) = (j.saturating_sub(reach), (j + reach).min(self.rows - 1));
        assert!(reach <= 5, "the gather window is at most 11 x 11 cells");
        let mut len = 0;
        for row in j0..=j1 {
            let base = (row + PAD) * self.stride + PAD;
            let row_x = &self.xs[base + i0..=base + i1];
            let row_y = &self.ys[base + i0..=base + i1];
            for (&cx, &cy) in row_x.iter().zip(row_y) {
                let (dx, dy) = (cx - x, cy - y);
                // Branch-free append: always write, advance only when it is in range.
                // SAFETY: the window has at most 11 × 11 = NEAR_CAP - 1 cells (asserted above),
                // so `len` < NEAR_CAP here.
                unsafe {
                    *near.xs.get_unchecked_mut(len) = cx;
                    *near.ys.get_unchecked_mut(len) = cy;
                }
                len += usize::from(dx * dx + dy * dy < max_d2);
            }
        }
        near.len = len;
    }

    /// Whether a point closer than `sqrt(r2)` is stored near `(x, y)` (in bounds): the classic
    /// scheme's hot path. An occupied centre cell blocks at once; then the 4×4 window that the
    /// candidate's half-cell selects (module docs), middle rows first, each row branch-free.
    #[inline]
    pub(crate) fn blocked(&self, x: f64, y: f64, r2: f64) -> bool {
        let (fx, fy) = (x * self.inv_cell, y * self.inv_cell);
        let i = (fx as usize).min(self.cols - 1);
        let j = (fy as usize).min(self.rows - 1);
        let st = self.stride;
        let centre = (j + PAD) * st + i + PAD;
        // Window origin: 2 cells up-left of C, or 1 when the candidate is in C's far half.
        let i0 = i + PAD - 2 + usize::from(fx - i as f64 >= 0.5);
        let j0 = j + PAD - 2 + usize::from(fy - j as f64 >= 0.5);
        let origin = j0 * st + i0;
        // Rows j0..j0+4 and columns i0..i0+4 lie inside the padding for any in-bounds point;
        // checked once here, not per cell.
        assert!(
            origin + 3 * st + 4 <= self.xs.len()
                && self.ys.len() == self.xs.len()
                && centre < self.cells.len()
        );
        let (xs, ys) = (&self.xs, &self.ys);
        // SAFETY: every row read is [origin + k·st, origin + k·st + 4) for k ≤ 3, asserted in range.
        let row = |k: usize| unsafe {
            let from = origin + k * st;
            let (rx, ry) = (
                xs.get_unchecked(from..from + 4),
                ys.get_unchecked(from..from + 4),
            );
            rx.iter().zip(ry).fold(false, |hit, (&cx, &cy)| {
                let (dx, dy) = (cx - x, cy - y);
                hit | (dx * dx + dy * dy < r2)
            })
        };
        // SAFETY: `centre` asserted in range.
        if unsafe { *self.cells.get_unchecked(centre) } != EMPTY {
            return true;
        }
        if row(1) | row(2) {
            return true;
        }
        row(0) | row(3)
    }

    /// The point closer than `sqrt(r2)` to `(x, y)` (in bounds), if any: the lowest index
    /// among them. The cold path, for reports ([`Outcome::TooClose`](crate::Outcome), seeds).
    pub(crate) fn conflict(&self, x: f64, y: f64, r2: f64, positions: &[f64]) -> Option<u32> {
        let mut found = None;
        self.find_near(x, y, 2, |j| {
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
            let base = (row + PAD) * self.stride + PAD;
            for &p in &self.cells[base + i0..=base + i1] {
                if p != EMPTY && f(p) {
                    return Some(p);
                }
            }
        }
        None
    }

    /// The stored point nearest to `(x, y)`, any position (ties: lower index). Searches square
    /// rings of cells outward from the query's (clamped) cell; a point in ring `d` is at least
    /// `(d - 1)·cell` away, so the search stops once the best distance is within `d·cell`.
    pub(crate) fn nearest(&self, x: f64, y: f64, positions: &[f64]) -> Option<u32> {
        if positions.is_empty() {
            return None;
        }
        let clamp = |v: f64, n: usize| {
            if v.is_nan() {
                0
            } else {
                ((v * self.inv_cell).max(0.0) as usize).min(n - 1)
            }
        };
        let (ci, cj) = (clamp(x, self.cols) as isize, clamp(y, self.rows) as isize);
        let mut best: Option<(f64, u32)> = None;
        let consider = |i: isize, j: isize, best: &mut Option<(f64, u32)>| {
            if i < 0 || j < 0 || i >= self.cols as isize || j >= self.rows as isize {
                return;
            }
            let p = self.cells[(j as usize + PAD) * self.stride + i as usize + PAD];
            if p == EMPTY {
                return;
            }
            let dx = positions[2 * p as usize] - x;
            let dy = positions[2 * p as usize + 1] - y;
            let d2 = dx * dx + dy * dy;
            if best.is_none_or(|(b, bi)| d2 < b || (d2 == b && p < bi)) {
                *best = Some((d2, p));
            }
        };
        let last = self.cols.max(self.rows) as isize;
        for d in 0..=last {
            if d == 0 {
                consider(ci, cj, &mut best);
            } else {
                for k in -d..=d {
                    consider(ci + k, cj - d, &mut best);
                    consider(ci + k, cj + d, &mut best);
                }
                for k in 1 - d..d {
                    consider(ci - d, cj + k, &mut best);
                    consider(ci + d, cj + k, &mut best);
                }
            }
            if let Some((b, _)) = best {
                let reach = d as f64 * self.cell;
                if b <= reach * reach {
                    break;
                }
            }
        }
        best.map(|(_, i)| i)
    }

    pub(crate) fn cell_size(&self) -> f64 {
        self.cell
    }

    pub(crate) fn cols(&self) -> usize {
        self.cols
    }

    pub(crate) fn rows(&self) -> usize {
        self.rows
    }

    /// Bytes held by the cell array.
    pub(crate) fn bytes(&self) -> usize {
        self.cells.len() * 4
    }
}
