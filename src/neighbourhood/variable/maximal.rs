//! Maximal sets under the pair rule, for a radius raster: after the gap sweep, a pass that
//! leaves no spot of the domain where a point could be added, that is no `x` with
//! `|x − q| ≥ max(r(x), r(q))` for every sample `q`.
//!
//! A raster's radius is constant over each pixel. So in a region where it is `c`, each sample
//! `q` rules out the disc of radius `R = max(c, r(q))` round it, and what is left free there is
//! the region less a union of discs: if anything is left, its boundary has a vertex, where two
//! of those circles cross, where one crosses the region's edge, or a corner of the region. The
//! fixed radius's pass (src/maximal.rs) tries the same vertices with one `R` for every disc;
//! here `R` depends on the pixel as well as on the point, so the pass goes region by region:
//!
//! ```text
//!   each grid cell with no point in it and not wholly inside a disc (`open`), cut by the
//!   pixels it overlaps into regions of one radius c:
//!     a sample whose disc (R = max(c, r(q))) holds the region, checked from its centre: done
//!     else the circles that cross it (from the cells within max(c, the cell's reach));
//!       their crossings with each other and with its edges, and its corners, each tried
//!       just off the vertex, outside both discs and into the region, by the exact test a
//!       seed gets (in the domain, the pair rule against every point)
//! ```
//!
//! A cell that holds a point is covered (its diagonal is `r_min`, and every disc is at least
//! that), as is one the fill marked covered. A region crossed by more circles than a step keeps
//! is cut in four. A seed is not made active, as in the fixed radius's pass: the region is then
//! tried again with it. A step visits at most [`CELLS_A_STEP`] cells (`Step::Swept` when it
//! found no gap). A closure field has no pixels, so `maximal` takes a raster
//! ([`Error::MaximalField`](crate::Error::MaximalField)).

use super::{EMPTY, HINT, RadiusField, Variable, open};
use crate::domain::{Domain, shortest};
use crate::math;
use crate::maximal::{corner_ways, unit};

/// The most grid cells one step of the pass visits.
const CELLS_A_STEP: usize = 256;
/// The most spots one step tries by the exact test, give or take a region's (a shape's dense
/// outline crosses a region many times: src/maximal.rs `SPOTS_A_STEP`).
const SPOTS_A_STEP: usize = 1 << 14;
/// How far (× c) a vertex is moved into the free side to be tried (src/maximal.rs `NUDGES`).
const NUDGES: [f64; 3] = [1e-5, 1e-8, 1e-11];
/// How deep (× R) inside a disc a vertex is settled without its nudges being tried.
const DEEP: f64 = 1e-4;
/// The most circles a region is tried with; more, and it is cut in four.
const MOST: usize = 48;
/// How many times a region may be cut (a region 2^-6 of a cell is crossed by few circles).
const CUTS: u32 = 6;

/// A circle that crosses a region: its centre (the image nearest the region, on a torus) and
/// radius.
type Circle = (f64, f64, f64);

/// A region being tried: the points, the domain, the region `[x0, y0, x1, y1]`, the circles
/// that cross it, and its radius.
#[derive(Clone, Copy)]
struct Patch<'a> {
    pos: &'a [f64],
    domain: &'a Domain,
    rect: [f64; 4],
    circles: &'a [Circle],
    c: f64,
}

/// The parts of `[lo, hi]` in `[0, side)`: on a torus the part past an edge comes in at the
/// other (the window is narrower than a side: at most one edge is passed).
fn spans(lo: f64, hi: f64, side: f64, torus: bool) -> [(f64, f64); 2] {
    if !torus {
        [(lo.max(0.0), hi.min(side)), (1.0, 0.0)]
    } else if lo < 0.0 {
        [(lo + side, side), (0.0, hi)]
    } else if hi > side {
        [(lo, side), (0.0, hi - side)]
    } else {
        [(lo, hi), (1.0, 0.0)]
    }
}

impl<F: RadiusField> Variable<F> {
    /// One step of the pass (module docs): a seed in the first gap found in the next
    /// [`CELLS_A_STEP`] cells; `Some(None)` when none was yet, `None` once every cell is done.
    #[cfg_attr(pt_size, optimize(size))]
    pub(super) fn pair_gap(&mut self, pos: &[f64], domain: &Domain) -> Option<Option<(f64, f64)>> {
        let end = (self.pass + CELLS_A_STEP).min(self.cells.len());
        self.spots.set(0);
        while self.pass < end && self.spots.get() < SPOTS_A_STEP {
            let k = self.pass;
            if let Some(at) = self.cell_gap(pos, domain, k) {
                // The seed holds that spot, not necessarily the whole cell: tried again.
                return Some(Some(at));
            }
            self.pass += 1;
        }
        (self.pass < self.cells.len()).then_some(None)
    }

    /// A spot free by the pair rule in grid cell `k`, cut by the raster's pixels.
    #[cfg_attr(pt_size, optimize(size))]
    fn cell_gap(&self, pos: &[f64], domain: &Domain, k: usize) -> Option<(f64, f64)> {
        if !open(self.cells[k]) {
            return None;
        }
        let raster = self.field.raster()?;
        let (cols, rows, sx, sy) = raster.pixels();
        let c = self.cell;
        let (i, j) = (k % self.cols, k / self.cols);
        let (x0, x1) = (i as f64 * c, ((i + 1) as f64 * c).min(domain.width));
        let (y0, y1) = (j as f64 * c, ((j + 1) as f64 * c).min(domain.height));
        if x0 >= x1 || y0 >= y1 {
            return None;
        }
        let (pi0, pi1) = ((x0 * sx) as usize, ((x1 * sx) as usize).min(cols - 1));
        let (pj0, pj1) = ((y0 * sy) as usize, ((y1 * sy) as usize).min(rows - 1));
        for pj in pj0..=pj1 {
            let (ry0, ry1) = (y0.max(pj as f64 / sy), y1.min((pj + 1) as f64 / sy));
            for pi in pi0..=pi1 {
                let (rx0, rx1) = (x0.max(pi as f64 / sx), x1.min((pi + 1) as f64 / sx));
                if rx0 >= rx1 || ry0 >= ry1 {
                    continue;
                }
                let r = raster.at(pi, pj).clamp(self.r_min, self.r_max);
                let at = self.region_gap(pos, domain, k, [rx0, ry0, rx1, ry1], r, CUTS);
                if at.is_some() {
                    return at;
                }
            }
        }
        None
    }

    /// A free spot in the region `[x0, x1] × [y0, y1]` of cell `k`, where the radius is `c`.
    #[cfg_attr(pt_size, optimize(size))]
    fn region_gap(
        &self,
        pos: &[f64],
        domain: &Domain,
        k: usize,
        [x0, y0, x1, y1]: [f64; 4],
        c: f64,
        cuts: u32,
    ) -> Option<(f64, f64)> {
        let torus = domain.torus();
        let (w, h) = (domain.width, domain.height);
        let (mx, my) = (0.5 * (x0 + x1), 0.5 * (y0 + y1));
        let half = 0.5 * math::sqrt((x1 - x0) * (x1 - x0) + (y1 - y0) * (y1 - y0));
        // Offsets the shortest way round on a torus.
        let off = |qx: f64, qy: f64| {
            let (dx, dy) = (qx - mx, qy - my);
            if torus {
                (shortest(dx, w), shortest(dy, h))
            } else {
                (dx, dy)
            }
        };
        // Nearly always, the sample nearest the centre holds the whole region.
        if let Some(s) = self.blocked(pos, domain, (mx, my), c, u32::MAX) {
            let (dx, dy) = off(pos[2 * s as usize], pos[2 * s as usize + 1]);
            let big = c.max(self.radii[s as usize]);
            if math::sqrt(dx * dx + dy * dy) + half < big {
                return None;
            }
        }
        // The circles that cross the region: from every cell within the reach of a disc.
        let e = c.max(self.reach_of[usize::from(self.reach[k])]);
        let mut circles: [Circle; MOST] = [(0.0, 0.0, 0.0); MOST];
        let mut n = 0;
        let mut full = false;
        for (a, b) in spans(y0 - e, y1 + e, h, torus) {
            if a > b {
                continue;
            }
            let (j0, j1) = (
                (a * self.inv_cell) as usize,
                ((b * self.inv_cell) as usize).min(self.rows - 1),
            );
            for (l, m) in spans(x0 - e, x1 + e, w, torus) {
                if l > m {
                    continue;
                }
                let (i0, i1) = (
                    (l * self.inv_cell) as usize,
                    ((m * self.inv_cell) as usize).min(self.cols - 1),
                );
                for jj in j0..=j1 {
                    let row = jj * self.cols;
                    let brow = (jj / super::BLOCK) * self.bcols;
                    let mut ii = i0;
                    while ii <= i1 {
                        if self.blocks[brow + ii / super::BLOCK] == 0 {
                            ii = (ii / super::BLOCK + 1) * super::BLOCK;
                            continue;
                        }
                        let s = self.cells[row + ii];
                        ii += 1;
                        if s >= HINT || s == EMPTY {
                            continue;
                        }
                        let (dx, dy) = off(pos[2 * s as usize], pos[2 * s as usize + 1]);
                        let big = c.max(self.radii[s as usize]);
                        // The nearest and farthest spots of the region from the point.
                        let (qx, qy) = (mx + dx, my + dy);
                        let nx = qx.clamp(x0, x1) - qx;
                        let ny = qy.clamp(y0, y1) - qy;
                        let fx = (qx - x0).abs().max((qx - x1).abs());
                        let fy = (qy - y0).abs().max((qy - y1).abs());
                        if fx * fx + fy * fy < big * big {
                            return None;
                        }
                        if nx * nx + ny * ny < big * big {
                            if n == MOST {
                                full = true;
                            } else {
                                circles[n] = (qx, qy, big);
                                n += 1;
                            }
                        }
                    }
                }
            }
        }
        if full && cuts > 0 {
            let (cx, cy) = (mx, my);
            return [
                [x0, y0, cx, cy],
                [cx, y0, x1, cy],
                [x0, cy, cx, y1],
                [cx, cy, x1, y1],
            ]
            .into_iter()
            .find_map(|q| self.region_gap(pos, domain, k, q, c, cuts - 1));
        }
        let patch = Patch {
            pos,
            domain,
            rect: [x0, y0, x1, y1],
            circles: &circles[..n],
            c,
        };
        #[cfg(feature = "shape")]
        if let Some(g) = domain.shape() {
            if let Some(at) = self.outline_gap(&patch, g) {
                return at;
            }
        }
        // The corners, into the region; its edges (anticlockwise, so each one's left is in)
        // where circles cross them, into the region.
        let d = core::f64::consts::FRAC_1_SQRT_2;
        let corners = [(x0, y0), (x1, y0), (x1, y1), (x0, y1)];
        let inward = [(d, d), (-d, d), (-d, -d), (d, -d)];
        (0..4)
            .find_map(|e| self.vertex(&patch, corners[e], inward[e]))
            .or_else(|| {
                (0..4).find_map(|e| self.segment(&patch, corners[e], corners[(e + 1) % 4], &[1.0]))
            })
            .or_else(|| self.crossings(&patch))
    }

    /// Where the circles cross each other: off each crossing, outside both.
    #[cfg_attr(pt_size, optimize(size))]
    fn crossings(&self, patch: &Patch) -> Option<(f64, f64)> {
        let circles = patch.circles;
        for (a, &(qx, qy, big)) in circles.iter().enumerate() {
            for &(px, py, other) in &circles[a + 1..] {
                let (ex, ey) = (px - qx, py - qy);
                let d2 = ex * ex + ey * ey;
                let dd = math::sqrt(d2);
                if dd == 0.0 || dd >= big + other || dd <= (big - other).abs() {
                    continue;
                }
                let along = (big * big - other * other + d2) / (2.0 * dd);
                let hw = math::sqrt((big * big - along * along).max(0.0));
                let (bx, by) = (qx + along * ex / dd, qy + along * ey / dd);
                for sign in [-1.0, 1.0] {
                    let (vx, vy) = (bx - sign * hw * ey / dd, by + sign * hw * ex / dd);
                    let u = unit(
                        (vx - qx) / big + (vx - px) / other,
                        (vy - qy) / big + (vy - py) / other,
                    );
                    if let Some(at) = self.vertex(patch, (vx, vy), u) {
                        return Some(at);
                    }
                }
            }
        }
        None
    }

    /// Where the circles cross the segment `a → b`: off each crossing, outward from the circle
    /// and to each of `sides` of the segment (1: its left, -1: its right).
    #[cfg_attr(pt_size, optimize(size))]
    fn segment(
        &self,
        patch: &Patch,
        (ax, ay): (f64, f64),
        (bx, by): (f64, f64),
        sides: &[f64],
    ) -> Option<(f64, f64)> {
        let (ex, ey) = (bx - ax, by - ay);
        let (nx, ny) = unit(-ey, ex);
        for &(qx, qy, big) in patch.circles {
            // |a + t e - q| = R, t in [0, 1].
            let (fx, fy) = (ax - qx, ay - qy);
            let qa = ex * ex + ey * ey;
            let qb = 2.0 * (fx * ex + fy * ey);
            let disc = qb * qb - 4.0 * qa * (fx * fx + fy * fy - big * big);
            if qa == 0.0 || disc < 0.0 {
                continue;
            }
            let root = math::sqrt(disc);
            for t in [(-qb - root) / (2.0 * qa), (-qb + root) / (2.0 * qa)] {
                if !(0.0..=1.0).contains(&t) {
                    continue;
                }
                let (vx, vy) = (fx + t * ex, fy + t * ey);
                for &side in sides {
                    let u = unit(vx / big + side * nx, vy / big + side * ny);
                    if let Some(at) = self.vertex(patch, (qx + vx, qy + vy), u) {
                        return Some(at);
                    }
                }
            }
        }
        None
    }

    /// The vertices a shape's outline adds in the region (src/maximal.rs does the same for one
    /// radius): where an edge crosses a circle or the region's edges, each tried off it on both
    /// sides of the edge, and the edges' ends inside the region, tried in eight directions and
    /// along each edge turned a hair either way. A region no edge passes near is wholly inside
    /// or wholly outside: outside, it has no gap. `Some` ends the region's search: with the
    /// seed found, or with none (outside); `None` goes on to the region's own vertices.
    #[cfg(feature = "shape")]
    #[cfg_attr(pt_size, optimize(size))]
    fn outline_gap(&self, patch: &Patch, g: &crate::shape::Region) -> Option<Option<(f64, f64)>> {
        let [x0, y0, x1, y1] = patch.rect;
        let (mx, my) = (0.5 * (x0 + x1), 0.5 * (y0 + y1));
        let half = 0.5 * (x1 - x0).max(y1 - y0) * (1.0 + 1e-9);
        let mut found = None;
        let mut near = false;
        g.edges_near((mx, my), half, |edge| {
            near = true;
            found = found.or_else(|| self.edge_gap(patch, edge));
        });
        if found.is_some() || (!near && !patch.domain.inside(mx, my)) {
            return Some(found);
        }
        None
    }

    /// One outline edge's vertices in the region (`outline_gap`).
    #[cfg(feature = "shape")]
    #[cfg_attr(pt_size, optimize(size))]
    fn edge_gap(&self, patch: &Patch, [ax, ay, bx, by]: [f64; 4]) -> Option<(f64, f64)> {
        let [x0, y0, x1, y1] = patch.rect;
        let (ex, ey) = (bx - ax, by - ay);
        let (nx, ny) = unit(-ey, ex);
        if let Some(at) = self.segment(patch, (ax, ay), (bx, by), &[1.0, -1.0]) {
            return Some(at);
        }
        // Where it crosses the region's edges: into the region, either side of the edge.
        for (horizontal, at, inward) in [
            (true, y0, 1.0),
            (true, y1, -1.0),
            (false, x0, 1.0),
            (false, x1, -1.0),
        ] {
            let (along, d) = if horizontal {
                (ey, at - ay)
            } else {
                (ex, at - ax)
            };
            let t = d / along;
            if along == 0.0 || !(0.0..=1.0).contains(&t) {
                continue;
            }
            let v = (ax + t * ex, ay + t * ey);
            let (ix, iy) = if horizontal {
                (0.0, inward)
            } else {
                (inward, 0.0)
            };
            for side in [1.0, -1.0] {
                if let Some(at) = self.vertex(patch, v, unit(ix + side * nx, iy + side * ny)) {
                    return Some(at);
                }
            }
        }
        // Its ends in the region.
        for (v, w) in [((ax, ay), (bx, by)), ((bx, by), (ax, ay))] {
            if v.0 < x0 || v.0 > x1 || v.1 < y0 || v.1 > y1 {
                continue;
            }
            let found = corner_ways(v, w)
                .into_iter()
                .find_map(|u| self.vertex(patch, v, u));
            if found.is_some() {
                return found;
            }
        }
        None
    }

    /// A seed just off vertex `v` along `u`: in the region (closed), outside every circle,
    /// then the exact test a seed gets, at the first of [`NUDGES`] that passes.
    #[inline(never)]
    fn vertex(
        &self,
        patch: &Patch,
        (vx, vy): (f64, f64),
        (ux, uy): (f64, f64),
    ) -> Option<(f64, f64)> {
        let Patch {
            pos,
            domain,
            rect: [x0, y0, x1, y1],
            circles,
            c,
        } = *patch;
        let slack = DEEP * c;
        if vx < x0 - slack || vx > x1 + slack || vy < y0 - slack || vy > y1 + slack {
            return None;
        }
        let deep = |x: f64, y: f64, f: f64| {
            circles
                .iter()
                .any(|&(qx, qy, big)| (x - qx) * (x - qx) + (y - qy) * (y - qy) < big * big * f)
        };
        if deep(vx, vy, (1.0 - DEEP) * (1.0 - DEEP)) {
            return None;
        }
        let torus = domain.torus();
        self.spots.set(self.spots.get() + 1);
        NUDGES.iter().find_map(|&e| {
            if e * c < 8.0 * f64::EPSILON * vx.abs().max(vy.abs()) {
                return None;
            }
            let (x, y) = (vx + e * c * ux, vy + e * c * uy);
            if x < x0 || x > x1 || y < y0 || y > y1 || deep(x, y, 1.0) {
                return None;
            }
            let (x, y) = domain.wrapped(x, y, torus);
            let r = self.r_at(x, y);
            // The grid's test first: it refuses nearly every spot, and costs less than a
            // shape's outline test.
            (self.blocked(pos, domain, (x, y), r, u32::MAX).is_none() && domain.inside(x, y))
                .then_some((x, y))
        })
    }
}
