//! The one nearest-point search, for every neighbourhood's grid: rings of cells outward from
//! the query's cell, one tie rule (the lower index), one torus meaning (the shortest way
//! round, the query taken modulo the periods), and a non-finite query has no nearest point.

use crate::domain::{Domain, modulo};
use crate::points::Points;

/// A grid as the search reads it: its shape, and the point a cell holds.
pub(crate) trait Cells {
    fn cols(&self) -> usize;
    fn rows(&self) -> usize;
    fn cell_size(&self) -> f64;
    /// The point in cell `(i, j)` (in the grid), if any.
    fn point_in(&self, i: usize, j: usize) -> Option<u32>;
}

/// The point nearest to `(x, y)`: `None` when there are no points or a coordinate is not
/// finite. Any finite position counts: off the domain, the nearest by plain distance; on a
/// torus, `(x, y)` modulo the periods and the distance the shortest way round.
pub(crate) fn nearest(
    grid: &impl Cells,
    points: &Points,
    domain: &Domain,
    x: f64,
    y: f64,
) -> Option<u32> {
    if points.len() == 0 || !(x.is_finite() && y.is_finite()) {
        return None;
    }
    if !domain.torus() {
        return from(grid, points, x, y, None).map(|(_, i)| i);
    }
    let (w, h) = (domain.width, domain.height);
    let (x, y) = (modulo(x, w), modulo(y, h));
    let mut best = from(grid, points, x, y, None);
    // The 8 images one period away, nearer the domain than the best found (a loop, not a list:
    // the `.wasm` size).
    for k in 0..9 {
        let (ix, iy) = (x + (k % 3 - 1) as f64 * w, y + (k / 3 - 1) as f64 * h);
        // The image's distance to the domain: no point of it is nearer.
        let gx = (-ix).max(ix - w).max(0.0);
        let gy = (-iy).max(iy - h).max(0.0);
        if k != 4 && best.is_none_or(|(b, _)| gx * gx + gy * gy <= b) {
            best = from(grid, points, ix, iy, best);
        }
    }
    best.map(|(_, i)| i)
}

/// The ring search from `(x, y)` (finite; in the domain or outside it), improving on `best`
/// (a squared distance and an index). A point in ring `d` is at least `(d - 1)·cell` away, so
/// the search stops once the best distance is within `d·cell`. Out of line: one copy for the
/// point and its images.
#[inline(never)]
fn from(
    grid: &impl Cells,
    points: &Points,
    x: f64,
    y: f64,
    mut best: Option<(f64, u32)>,
) -> Option<(f64, u32)> {
    let (cols, rows, cell) = (grid.cols(), grid.rows(), grid.cell_size());
    let clamp = |v: f64, n: usize| ((v / cell).max(0.0) as usize).min(n - 1) as isize;
    let (ci, cj) = (clamp(x, cols), clamp(y, rows));
    let consider = |i: isize, j: isize, best: &mut Option<(f64, u32)>| {
        if i < 0 || j < 0 || i >= cols as isize || j >= rows as isize {
            return;
        }
        let Some(p) = grid.point_in(i as usize, j as usize) else {
            return;
        };
        let (px, py) = points.xy(p);
        let d2 = (px - x) * (px - x) + (py - y) * (py - y);
        if best.is_none_or(|(b, bi)| d2 < b || (d2 == b && p < bi)) {
            *best = Some((d2, p));
        }
    };
    for d in 0..=cols.max(rows) as isize {
        // Walk ring d clockwise from its top-left corner, turning every 2d cells: one call
        // site, so the check is compiled once.
        let (mut i, mut j, mut di, mut dj) = (ci - d, cj - d, 1, 0);
        let mut left = 2 * d;
        for _ in 0..(8 * d).max(1) {
            consider(i, j, &mut best);
            (i, j) = (i + di, j + dj);
            left -= 1;
            if left == 0 {
                (di, dj, left) = (-dj, di, 2 * d);
            }
        }
        if let Some((b, _)) = best {
            // Measured from the query's cell, the query clamped onto the grid: no point is
            // nearer to the query than to that (the grid is convex).
            let reach = d as f64 * cell;
            if b <= reach * reach {
                break;
            }
        }
    }
    best
}
