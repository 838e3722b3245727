//! The one nearest-point search, for every neighbourhood's grid: rings of cells outward from
//! the query's cell, one tie rule (the lower index), one torus meaning (the shortest way
//! round, the query taken modulo the periods), and a non-finite query has no nearest point.

use crate::domain::{Domain, modulo};
use crate::points::Points;

mod map;
pub use map::Tile;
pub(crate) use map::{tile, tile_shape};

#[cfg(test)]
std::thread_local! {
    /// Cells and points the searches read on this thread: the work tests' count.
    static READS: core::cell::Cell<u64> = const { core::cell::Cell::new(0) };
}

/// The sides of no torus: the plane's distances.
const PLANE: (f64, f64) = (f64::INFINITY, f64::INFINITY);

/// A grid as the search reads it: its shape, and the point a cell holds. (Public in a private
/// module: [`crate::Plane`] names it.)
#[doc(hidden)]
pub trait Cells {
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
    nearest_within(grid, points, domain, x, y, &mut { usize::MAX })
}

/// [`nearest`], reading at most about `limit` cells, less those it reads: once past it, the
/// search stops and leaves `limit` at 0 (what it returns then means nothing). Out of line: one
/// copy for the query and the map.
#[inline(never)]
pub(crate) fn nearest_within(
    grid: &impl Cells,
    points: &Points,
    domain: &Domain,
    x: f64,
    y: f64,
    limit: &mut usize,
) -> Option<u32> {
    if points.len() == 0 || !(x.is_finite() && y.is_finite()) {
        return None;
    }
    if !domain.torus() {
        return from(grid, points, x, y, None, PLANE, limit)
            .0
            .map(|(_, i)| i);
    }
    let (w, h) = (domain.width, domain.height);
    let (x, y) = (modulo(x, w), modulo(y, h));
    let (mut best, every) = from(grid, points, x, y, None, (w, h), limit);
    if every {
        // Every point was read, the shortest way round: no image can be nearer.
        return best.map(|(_, i)| i);
    }
    // The 8 images one period away, nearer the domain than the best found (a loop, not a list:
    // the `.wasm` size).
    for k in 0..9 {
        let (ix, iy) = (x + (k % 3 - 1) as f64 * w, y + (k / 3 - 1) as f64 * h);
        // The image's distance to the domain: no point of it is nearer.
        let gx = (-ix).max(ix - w).max(0.0);
        let gy = (-iy).max(iy - h).max(0.0);
        if k != 4 && best.is_none_or(|(b, _)| gx * gx + gy * gy <= b) {
            best = from(grid, points, ix, iy, best, PLANE, limit).0;
        }
    }
    best.map(|(_, i)| i)
}

/// The ring search from `(x, y)` (finite; in the domain or outside it), improving on `best`
/// (a squared distance and an index). A point in ring `d` is at least `(d - 1)·cell` away, so
/// the search stops once the best distance is within `d·cell`; and whether it read every point
/// instead (the shortest way round the torus of sides `torus`; `PLANE`'s are infinite). Out of line: one copy
/// for the point and its images.
#[inline(never)]
fn from(
    grid: &impl Cells,
    points: &Points,
    x: f64,
    y: f64,
    mut best: Option<(f64, u32)>,
    torus: (f64, f64),
    limit: &mut usize,
) -> (Option<(f64, u32)>, bool) {
    let (cols, rows, cell) = (grid.cols(), grid.rows(), grid.cell_size());
    let clamp = |v: f64, n: usize| ((v / cell).max(0.0) as usize).min(n - 1) as isize;
    let (ci, cj) = (clamp(x, cols), clamp(y, rows));
    let offer = |p: u32, best: &mut Option<(f64, u32)>, round: (f64, f64)| {
        #[cfg(test)]
        READS.with(|t| t.set(t.get() + 1));
        let (px, py) = points.xy(p);
        // The shortest way round a torus of sides `round` (both in [0, side): the nearer of
        // the two ways); infinite sides are the plane.
        let (dx, dy) = ((px - x).abs(), (py - y).abs());
        let (dx, dy) = (dx.min(round.0 - dx), dy.min(round.1 - dy));
        let d2 = dx * dx + dy * dy;
        if best.is_none_or(|(b, bi)| d2 < b || (d2 == b && p < bi)) {
            *best = Some((d2, p));
        }
    };
    let consider = |i: isize, j: isize, best: &mut Option<(f64, u32)>| {
        #[cfg(test)]
        READS.with(|t| t.set(t.get() + 1));
        if i < 0 || j < 0 || i >= cols as isize || j >= rows as isize {
            return;
        }
        if let Some(p) = grid.point_in(i as usize, j as usize) {
            offer(p, best, PLANE);
        }
    };
    // The rings read about as many cells as there are points at most: past that, every point is
    // read instead (as cheap a read as a cell's), so a query costs O(min(cells to the nearest,
    // points)): a sparse set on a large grid (or a query far off it) no longer reads the grid.
    let budget = points.len() + 8;
    let mut read = 0;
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
        read += (8 * d).max(1) as usize;
        if read > *limit {
            *limit = 0;
            return (best, false);
        }
        if read > budget {
            for p in 0..points.len() as u32 {
                offer(p, &mut best, torus);
            }
            *limit = limit.saturating_sub(read + points.len());
            return (best, true);
        }
    }
    *limit = limit.saturating_sub(read);
    (best, false)
}

#[cfg(test)]
mod tests {
    use super::*;
    use core::cell::Cell;

    /// A grid of `n × n` cells that counts the cells the search reads.
    struct Counted {
        n: usize,
        points: alloc::vec::Vec<(usize, usize, u32)>,
        read: Cell<usize>,
    }

    impl Cells for Counted {
        fn cols(&self) -> usize {
            self.n
        }
        fn rows(&self) -> usize {
            self.n
        }
        fn cell_size(&self) -> f64 {
            1.0
        }
        fn point_in(&self, i: usize, j: usize) -> Option<u32> {
            self.read.set(self.read.get() + 1);
            self.points
                .iter()
                .find(|p| (p.0, p.1) == (i, j))
                .map(|p| p.2)
        }
    }

    /// A sparse set on a large grid (or a query far off it): the search reads at most about a
    /// cell a point before it reads the points (was: the whole grid, 8 M cells a query).
    #[test]
    fn a_sparse_grid_is_searched_in_work_bounded_by_its_points() {
        let mut points = Points::with_capacity(4, 2);
        let grid = Counted {
            n: 2900,
            points: alloc::vec![(1, 1, 0)],
            read: Cell::new(0),
        };
        points.push((1.5, 1.5), u32::MAX, 0);
        for (x, y) in [(2899.0, 2899.0), (1e9, -1e9), (1500.0, 3.0)] {
            grid.read.set(0);
            assert_eq!(
                from(&grid, &points, x, y, None, PLANE, &mut { usize::MAX })
                    .0
                    .map(|b| b.1),
                Some(0)
            );
            assert!(
                grid.read.get() <= 1 + 8 + 8 * 3,
                "{} cells read for one point",
                grid.read.get()
            );
        }
        // A near query still stops at its ring, as before.
        grid.read.set(0);
        assert_eq!(
            from(&grid, &points, 3.0, 2.0, None, PLANE, &mut { usize::MAX })
                .0
                .map(|b| b.1),
            Some(0)
        );
        assert!(grid.read.get() <= 25);
    }
}
