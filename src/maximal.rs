//! Maximal sets: after Bridson, a gap-filling pass so that every point of the domain lies within
//! `r` of a sample (no gap where another point would fit).
//!
//! Bridson stops when every active point has failed `k` times; at k = 30 that leaves about
//! 0.13 % of the area uncovered, in small holes. The pass goes over the grid cell by cell. A
//! cell that holds a point is covered (its diagonal is `r`). An empty one is split, quadtree
//! fashion, into squares, each one settled in one of three ways:
//!
//! ```text
//!   +-------+-------+   covered: one disc of radius r holds the whole square (its
//!   |  c    |  c    |            farthest corner within r of a point): nothing fits there
//!   +---+---+-------+   free:    the square's centre is at least r + (half its diagonal)
//!   | c | f |  c    |            from every point: the whole square is a gap; a seed goes
//!   +---+---+-------+            at its centre
//!   |       |  ...  |   else:    split in four, down to 2^-16 of a cell, where the centre
//!   +-------+-------+            is tried as it is
//! ```
//!
//! A seed (group 0, no parent, like the automatic first one) becomes active and Bridson grows
//! from it; the pass then goes on from the next cell. Squares are clipped to the domain, so its
//! edges are covered too. The pass is part of the step: `Step::Swept` while a step's 4096 cells
//! held no gap, `Step::Done` once the whole grid is settled. tests/maximal.rs proves the result
//! another way: every Delaunay triangle's circumradius is at most `r`, and every point of the
//! domain's border is within `r` of a sample.

use crate::math;
use crate::sampler::{NO_PARENT, Sampler, Step};
use alloc::vec::Vec;

/// Quadtree depth below a cell: squares down to 2⁻¹⁶ of its side.
const DEPTH: u32 = 16;
/// The most cells one step's pass looks at.
const CELLS_A_STEP: usize = 4096;

/// The pass's state: the next cell, and the points near the cell being settled (scratch).
#[derive(Debug, Clone, Default)]
pub(crate) struct Gaps {
    next: usize,
    near: Vec<(f64, f64)>,
}

impl Gaps {
    /// Whether every cell is settled.
    pub(crate) fn over(&self, cells: usize) -> bool {
        self.next >= cells
    }

    pub(crate) fn clear(&mut self) {
        self.next = 0;
        self.near.clear();
    }
}

/// A spot in the rectangle `[x0, x1) × [y0, y1)` at least `r` from every point of `near`, or
/// `None` where the rectangle is covered (to the depth limit).
fn gap(
    near: &[(f64, f64)],
    r: f64,
    (x0, y0, x1, y1): (f64, f64, f64, f64),
    depth: u32,
) -> Option<(f64, f64)> {
    let r2 = r * r;
    // Covered by one disc: its farthest corner is within r (a hair inside, against rounding).
    let covered = near.iter().any(|&(px, py)| {
        let dx = (px - x0).abs().max((px - x1).abs());
        let dy = (py - y0).abs().max((py - y1).abs());
        dx * dx + dy * dy < r2 * (1.0 - 1e-12)
    });
    if covered {
        return None;
    }
    let (mx, my) = ((x0 + x1) * 0.5, (y0 + y1) * 0.5);
    let d2 = near
        .iter()
        .map(|&(px, py)| (px - mx) * (px - mx) + (py - my) * (py - my))
        .fold(f64::INFINITY, f64::min);
    let half = 0.5 * math::sqrt((x1 - x0) * (x1 - x0) + (y1 - y0) * (y1 - y0));
    // Free: the centre is so far from every point that the whole rectangle is.
    if d2 >= (r + half) * (r + half) || (depth == 0 && d2 >= r2) {
        return Some((mx, my));
    }
    if depth == 0 {
        return None;
    }
    let quarters = [
        (x0, y0, mx, my),
        (mx, y0, x1, my),
        (x0, my, mx, y1),
        (mx, my, x1, y1),
    ];
    quarters
        .into_iter()
        .find_map(|q| gap(near, r, q, depth - 1))
}

impl Sampler {
    /// One step of the pass (module docs): a seed in the first gap found within the next 4096
    /// cells, `Swept` when there was none, `Done` once every cell is settled.
    #[inline(never)]
    pub(crate) fn fill_gap(&mut self) -> Step {
        let (cols, rows) = self.grid_size();
        let cells = cols * rows;
        let (c, r) = (self.cell_size(), self.radius());
        let (w, h) = (self.width(), self.height());
        let end = (self.gaps.next + CELLS_A_STEP).min(cells);
        while self.gaps.next < end {
            let k = self.gaps.next;
            self.gaps.next += 1;
            let (i, j) = (k % cols, k / cols);
            if self.grid_occupied(i, j) {
                continue;
            }
            // The cell, clipped to the domain.
            let (x0, y0) = (i as f64 * c, j as f64 * c);
            let (x1, y1) = ((x0 + c).min(w), (y0 + c).min(h));
            if x0 >= w || y0 >= h {
                continue;
            }
            // Every point that can cover part of it: within r + the cell's diagonal (= 2r) of its
            // corner, so within 3 cells (2r / (r/√2) = 2.83).
            let mut near = core::mem::take(&mut self.gaps.near);
            near.clear();
            self.grid_points_near((x0 + x1) * 0.5, (y0 + y1) * 0.5, 3, &mut near);
            let found = gap(&near, r, (x0, y0, x1, y1), DEPTH);
            self.gaps.near = near;
            if let Some((x, y)) = found {
                // Inside the domain by construction (the centre of a clipped rectangle), and at
                // least r from every point that could be near.
                if let Ok(index) = self.add_point(x, y, 0, NO_PARENT) {
                    return Step::Accepted(self.point(index as usize).expect("just added"));
                }
            }
        }
        if self.gaps.over(cells) {
            Step::Done
        } else {
            Step::Swept
        }
    }
}
