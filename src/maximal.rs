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
//!   |       |  ...  |   else:    split in four, down to 2^-6 of a cell, where an exact
//!   +-------+-------+            test settles it (`vertex_gap`)
//! ```
//!
//! The exact test is why the set is maximal and not nearly so: a gap thinner than any square
//! (where three discs almost meet, or a disc almost reaches an edge) still has a vertex of the
//! arrangement of circles and edges on its border, and a spot just off that vertex is tried
//! (moved at least 1e-11 r, so "maximal" is to within rounding: the proof allows 1e-9 r).
//! Before any of it, an empty cell that one disc holds whole is settled from the 3×3 block of
//! cells around it: about a third of them after classic Bridson at k = 30.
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

/// Quadtree depth below a cell before the exact test: squares down to 2⁻⁶ of its side.
const DEPTH: u32 = 6;
/// The most cells one step's pass looks at.
const CELLS_A_STEP: usize = 4096;
/// How far (× r) a vertex of the arrangement is moved into the free side to be tried: the
/// first distance whose spot is free wins, so a gap far thinner than the largest is found.
const NUDGES: [f64; 3] = [1e-5, 1e-8, 1e-11];

/// The pass's state: the next cell, and the points near the cell being settled (scratch).
#[derive(Debug, Clone, Default)]
pub(crate) struct Gaps {
    next: usize,
    near: Vec<Near>,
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

/// A rectangle `[x0, x1) × [y0, y1)`.
type Rect = (f64, f64, f64, f64);

/// A point near the cell: `(x, y)` from the grid's `f32` offsets, within [`SLOP`] of the true
/// position, and its index (for the true position, where it matters).
type Near = (f64, f64, u32);

/// How far (× r) a point read from the grid's offsets can be from the true one: 1e-7 cells
/// (`Grid::near_approx`), with room to spare. The quadtree's verdicts keep this margin, so they
/// hold for the true positions; the exact test reads the true ones.
const SLOP: f64 = 1e-6;

/// A spot in the rectangle at least `r` from every point of `near`, or `None` where the
/// rectangle is covered. `near` is reordered (the set stays), which is how each level keeps
/// only the discs that reach into its square, without a copy: they are moved to the front.
fn gap(
    near: &mut [Near],
    positions: &[f64],
    r: f64,
    (x0, y0, x1, y1): Rect,
    depth: u32,
) -> Option<(f64, f64)> {
    // Sure bounds for the true positions: a disc surely holds a square if its farthest corner
    // is within r − slop, and surely misses it past r + slop.
    let (inner, outer) = (r * (1.0 - SLOP), r * (1.0 + SLOP));
    let (in2, out2) = (inner * inner, outer * outer);
    let mut m = 0;
    for k in 0..near.len() {
        let (px, py, _) = near[k];
        let dx = (x0 - px).max(px - x1).max(0.0);
        let dy = (y0 - py).max(py - y1).max(0.0);
        if dx * dx + dy * dy < out2 {
            let fx = (px - x0).abs().max((px - x1).abs());
            let fy = (py - y0).abs().max((py - y1).abs());
            if fx * fx + fy * fy < in2 {
                return None;
            }
            near.swap(k, m);
            m += 1;
        }
    }
    // The others are r or more from every spot of the rectangle.
    let near = &mut near[..m];
    let (mx, my) = ((x0 + x1) * 0.5, (y0 + y1) * 0.5);
    let d2 = near
        .iter()
        .map(|&(px, py, _)| (px - mx) * (px - mx) + (py - my) * (py - my))
        .fold(f64::INFINITY, f64::min);
    let half = 0.5 * math::sqrt((x1 - x0) * (x1 - x0) + (y1 - y0) * (y1 - y0));
    // Free: the centre is so far from every point that the whole rectangle is.
    if d2 >= (outer + half) * (outer + half) {
        return Some((mx, my));
    }
    if depth == 0 {
        // The true positions of the few discs left (at most the 25 of the 5×5 block).
        let mut exact = [(0.0, 0.0); 25];
        let n = near.len().min(exact.len());
        for (e, &(_, _, p)) in exact.iter_mut().zip(near.iter()) {
            *e = (positions[2 * p as usize], positions[2 * p as usize + 1]);
        }
        return vertex_gap(&exact[..n], r, (x0, y0, x1, y1));
    }
    let quarters = [
        (x0, y0, mx, my),
        (mx, y0, x1, my),
        (x0, my, mx, y1),
        (mx, my, x1, y1),
    ];
    quarters
        .into_iter()
        .find_map(|q| gap(near, positions, r, q, depth - 1))
}

/// The first spot free of every disc (and in the rectangle), moved from the vertex `v` along
/// `u` (a unit vector) by each of [`NUDGES`] in turn. Out of line: one copy for every vertex.
#[inline(never)]
fn nudged(
    near: &[(f64, f64)],
    r: f64,
    (x0, y0, x1, y1): Rect,
    (vx, vy): (f64, f64),
    (ux, uy): (f64, f64),
) -> Option<(f64, f64)> {
    let r2 = r * r;
    NUDGES
        .iter()
        .map(|&e| (vx + e * r * ux, vy + e * r * uy))
        .find(|&(x, y)| {
            x >= x0
                && x < x1
                && y >= y0
                && y < y1
                && near
                    .iter()
                    .all(|&(px, py)| (px - x) * (px - x) + (py - y) * (py - y) >= r2)
        })
}

/// The exact test, for a square the quadtree left undecided. The part of the rectangle outside
/// every disc, if there is any, is bounded by arcs and edges, so its closure holds a vertex of
/// the arrangement: a corner, a circle meeting an edge, or two circles meeting (one piece of
/// boundary alone cannot close it). Each vertex in the rectangle is tried, moved a little into
/// the side outside the circles and inside the rectangle through it:
///
/// ```text
///        \  free  /       two circles meet at v: the free side is along the
///         \   ↑  /        bisector of their outward normals, which is the
///    disc  \  v /  disc   chord's perpendicular, away from its midpoint
///           \  /
/// ```
fn vertex_gap(near: &[(f64, f64)], r: f64, rect: Rect) -> Option<(f64, f64)> {
    let (x0, y0, x1, y1) = rect;
    let r2 = r * r;
    let try_at = |v: (f64, f64), u: (f64, f64)| nudged(near, r, rect, v, u);
    let unit = |x: f64, y: f64| {
        let n = math::sqrt(x * x + y * y);
        if n > 0.0 { (x / n, y / n) } else { (0.0, 0.0) }
    };
    let h = core::f64::consts::FRAC_1_SQRT_2;
    let corners = [
        ((x0, y0), (h, h)),
        ((x1, y0), (-h, h)),
        ((x0, y1), (h, -h)),
        ((x1, y1), (-h, -h)),
    ];
    if let Some(p) = corners.into_iter().find_map(|(v, u)| try_at(v, u)) {
        return Some(p);
    }
    for &(px, py) in near {
        // Where this circle meets each edge: the free side is its outward normal plus the
        // edge's inward one.
        for (horizontal, at, inward) in [
            (true, y0, 1.0),
            (true, y1, -1.0),
            (false, x0, 1.0),
            (false, x1, -1.0),
        ] {
            let off = if horizontal { at - py } else { at - px };
            if off * off >= r2 {
                continue;
            }
            let along = math::sqrt(r2 - off * off);
            for sign in [-1.0, 1.0] {
                let (vx, vy) = if horizontal {
                    (px + sign * along, at)
                } else {
                    (at, py + sign * along)
                };
                let (nx, ny) = ((vx - px) / r, (vy - py) / r);
                let u = if horizontal {
                    unit(nx, ny + inward)
                } else {
                    unit(nx + inward, ny)
                };
                if let Some(p) = try_at((vx, vy), u) {
                    return Some(p);
                }
            }
        }
    }
    for (k, &(ax, ay)) in near.iter().enumerate() {
        for &(bx, by) in &near[k + 1..] {
            let (dx, dy) = (bx - ax, by - ay);
            let d2 = dx * dx + dy * dy;
            if d2 >= 4.0 * r2 || d2 == 0.0 {
                continue;
            }
            let (mx, my) = ((ax + bx) * 0.5, (ay + by) * 0.5);
            let half = math::sqrt((r2 - d2 * 0.25).max(0.0));
            let (px, py) = unit(-dy, dx);
            for sign in [-1.0, 1.0] {
                let v = (mx + sign * half * px, my + sign * half * py);
                if let Some(p) = try_at(v, (sign * px, sign * py)) {
                    return Some(p);
                }
            }
        }
    }
    None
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
            // An occupied cell is covered (its diagonal is r); so is an empty one that one disc
            // holds whole, settled from the 3×3 block's offsets (about a third of them).
            if self.grid_occupied(i, j) || self.grid_cell_covered(i, j) {
                continue;
            }
            // The cell, clipped to the domain.
            let (x0, y0) = (i as f64 * c, j as f64 * c);
            let (x1, y1) = ((x0 + c).min(w), (y0 + c).min(h));
            if x0 >= w || y0 >= h {
                continue;
            }
            // Every point that can reach into it: within r (√2 cells) of the cell, so in the
            // 5×5 block; the others are farther than r from all of it.
            let mut near = core::mem::take(&mut self.gaps.near);
            near.clear();
            self.grid_near_approx(i, j, 2, &mut near);
            let found = gap(&mut near, self.positions(), r, (x0, y0, x1, y1), DEPTH);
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
