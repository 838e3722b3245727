//! One radius: the `r/√2` grid (src/grid.rs) with each point's offset in its cell, the fast
//! test of both schemes' candidates over it, the non-crossing test, seam steps on a torus, and
//! the maximal pass (src/maximal.rs) as its gap pass.

use alloc::boxed::Box;

use super::{Neighbourhood, Plane, sealed};
use crate::candidates::{DENSE_EPSILON, Gen, Scheme};
use crate::domain::Domain;
use crate::error::Error;
use crate::grid::{Grid, Near, SETTLED_EPSILON};
use crate::maximal::{self, Gaps};
use crate::memory::Plan;
use crate::options::Options;
use crate::points::Points;
use crate::scheme::dense::Behind;
use crate::step::{Gap, NO_PARENT};
use crate::trace::Outcome;

#[cfg(test)]
#[path = "fixed_tests.rs"]
mod tests;

/// One radius for every point: [`Sampler`](crate::Sampler)'s default neighbourhood.
#[derive(Debug, Clone)]
pub struct Fixed {
    pub(crate) grid: Grid,
    pub(crate) radius: f64,
    pub(crate) r2: f64,
    pub(crate) non_crossing: bool,
    /// Scratch for the dense step: the points near the active point (boxed: 620 bytes, reused).
    pub(crate) near: Box<Near>,
    /// Whether the gap-filling pass runs when the active list empties (`Options::maximal`).
    pub(crate) maximal: bool,
    /// The pass's progress (src/maximal.rs).
    pub(crate) gaps: Gaps,
    /// Dense with an ε under the settled one (`Options::dense_epsilon`): a candidate is tested
    /// against its own point alone and exactly, and against the rest in the gathered list,
    /// which leaves that point out (src/grid.rs, `SETTLED_EPSILON`).
    pub(crate) own_exactly: bool,
    /// The most tries left for which a dense step tests in the grid, not the gathered list:
    /// [`DIRECT_TRIES`], or 0 with `own_exactly` (the grid's window holds the point itself).
    direct_tries: u32,
}

/// What a step of the fixed radius works out once for its candidates.
#[doc(hidden)]
#[derive(Clone, Copy)]
pub struct Probe {
    /// The point is 2.5r inside every edge: its candidates (under 2r(1+ε) out) are in bounds.
    interior: bool,
    /// On a torus, the point is within 3.5r of an edge: its candidates may wrap, or lie within
    /// r of an edge where neighbours across it count, and each is tested the slow, exact way.
    seam: bool,
    /// Dense: each candidate is tested in the grid (few tries left), not against the points
    /// gathered round the point.
    direct: bool,
    /// Dense: the point's own parent's test (scheme/dense.rs).
    behind: Behind,
    /// Dense with an unsettled ε: the candidate's test against its own point, exact (`Fixed::own_exactly`).
    own: bool,
}

/// A dense step with at most this many tries left tests each candidate in the grid's 4 × 4
/// window instead of gathering the 7 × 7 cells around its point first: the gather pays only
/// over more candidates than such a step tests (bench/ab.mjs chose 16 against 10 and 30;
/// docs/history.md, session 12). The point itself never sends a candidate to the exact test
/// (`DENSE_EPSILON`).
const DIRECT_TRIES: u32 = 16;

impl sealed::Sealed for Fixed {}

impl Fixed {
    /// What the neighbourhood for checked options `o` will allocate, and the most points.
    #[cfg_attr(pt_size, optimize(size))]
    pub(crate) fn plan(o: &Options) -> Result<Plan, Error> {
        let cells = Grid::cells_for(o.width, o.height, o.radius, o.max_cells)?;
        let (_, cols, rows) = Grid::shape(o.width, o.height, o.radius, o.max_cells)?;
        let domain = o.domain();
        let grid = 4 * cells; // `cells_for` checked 12 · cells fits
        Ok(Plan {
            most: domain.max_points(o.radius, cols as usize * rows as usize),
            bytes: [grid, grid, grid, size_of::<Near>(), 0, 0],
            // No look-ahead (the variable radius's): on the banded grid (grid.rs) reading the
            // next pick's neighbourhood early made classic slower (docs/performance.md).
            look_ahead: false,
        })
    }

    /// The neighbourhood for checked options `o`.
    #[cfg_attr(pt_size, optimize(size))]
    pub(crate) fn new(o: &Options) -> Result<Fixed, Error> {
        Ok(Fixed {
            grid: Grid::new(o.width, o.height, o.radius, o.max_cells)?,
            radius: o.radius,
            r2: o.radius * o.radius,
            non_crossing: o.non_crossing && o.scheme == Scheme::Classic && !o.wrap,
            near: Box::new(Near::new()),
            maximal: cfg!(feature = "maximal") && o.maximal,
            gaps: Gaps::default(),
            own_exactly: o.dense_epsilon < SETTLED_EPSILON,
            direct_tries: if o.dense_epsilon < SETTLED_EPSILON {
                0
            } else {
                DIRECT_TRIES
            },
        })
    }

    /// A seam step's test: a point closer than `r` to `(x, y)` (up to one period outside the
    /// domain) directly or across an edge.
    #[cold]
    #[inline(never)]
    fn seam_blocked(&self, points: &Points, domain: &Domain, x: f64, y: f64) -> bool {
        let (x, y) = domain.folded(x, y);
        let pos = &points.positions;
        self.grid
            .conflict_in(domain, x, y, self.r2, pos, u32::MAX)
            .is_some()
    }

    /// Whether the candidate at `c` is closer than `r` to its own point `p`: the exact test, as
    /// [`exact`](Neighbourhood::exact) makes it, for an unsettled ε (`own_exactly`). Out of line:
    /// inlined, it kept `p` and `r²` in registers through the whole candidate loop, which cost
    /// every dense fill, the default ε's too (docs/performance.md, Drop-ins: the tiny ε).
    #[inline(never)]
    fn own_blocks(&self, (x, y): (f64, f64), (px, py): (f64, f64)) -> bool {
        (x - px) * (x - px) + (y - py) * (y - py) < self.r2
    }

    /// `own_blocks` on a torus, for a folded candidate: its offset to `p` the shortest way round.
    #[inline(never)]
    fn own_blocks_round(&self, domain: &Domain, (x, y): (f64, f64), (px, py): (f64, f64)) -> bool {
        let dx = crate::domain::shortest(x - px, domain.width);
        let dy = crate::domain::shortest(y - py, domain.height);
        dx * dx + dy * dy < self.r2
    }

    /// The child end of an existing edge that the edge `p → c` would properly cross.
    ///
    /// A crossing point X lies on `p → c`, within `|pc|/2 < r` of its midpoint m, and within
    /// `|ab| < 2r` of the child b of the crossed edge `a → b`; so b is within `3r` of m, at most
    /// 5 cells (`3r / (r/√2) = 4.24`, plus the cell m sits in) from m's cell. Out of line:
    /// inlined, it took the classic loop's registers whether the rule was on or not.
    #[inline(never)]
    fn crossing(&self, points: &Points, (px, py): (f64, f64), (cx, cy): (f64, f64)) -> Option<u32> {
        let (mx, my) = ((px + cx) * 0.5, (py + cy) * 0.5);
        self.grid.find_near(mx, my, 5, |b| {
            let a = points.parents[b as usize];
            if a == NO_PARENT {
                return false;
            }
            let (a, b) = (points.xy(a), points.xy(b));
            crate::geometry::segments_cross((px, py), (cx, cy), a, b)
        })
    }
}

impl Neighbourhood for Fixed {
    type P = (f64, f64);
    type Probe = Probe;

    #[inline(always)]
    fn radius_at(&self, _at: (f64, f64)) -> f64 {
        self.radius
    }

    #[inline(always)]
    fn radius_of(&self, _i: u32) -> f64 {
        self.radius
    }

    #[inline(always)]
    fn probe(
        &mut self,
        _points: &Points,
        domain: &Domain,
        (px, py): (f64, f64),
        dense: Option<(u32, Behind)>,
    ) -> Probe {
        let inside = |m: f64| px >= m && px < domain.width - m && py >= m && py < domain.height - m;
        let interior = inside(2.5 * self.radius);
        let seam = domain.torus() && !inside(3.5 * self.radius);
        let Some((left, behind)) = dense else {
            return Probe {
                interior,
                seam,
                direct: true,
                behind: Behind::NONE,
                own: false,
            };
        };
        // A seam step's candidates may lie off the domain, where the grid has no cells: those
        // steps always gather, and so do all with an unsettled ε, whose point the grid's
        // window holds (the gather leaves it out: `direct_tries`).
        let direct = !seam && left <= self.direct_tries;
        if !direct && left != 0 {
            // A point that can reject a candidate lies within r(2+ε) of p, at most 3 cells away.
            // Gather those (~10) once; each candidate then tests that list, not 16 cells. The
            // 1e-9 margin keeps it conservative.
            let reach = 2.0 + DENSE_EPSILON;
            let max_d2 = self.r2 * reach * reach * (1.0 + 1e-9);
            self.grid.gather7(px, py, max_d2, &mut self.near);
        }
        Probe {
            interior,
            seam,
            direct,
            behind,
            own: self.own_exactly,
        }
    }

    /// Classic: brought into the domain on a seam step, then in bounds (known on an interior
    /// step), clear in the grid, crossing no edge (when asked), and clear across the edges (a
    /// seam step; once it passed the fast test, rarely, out of the hot path's way). Dense: the
    /// parent's arc and the grid (few tries left) or the gathered points, where the candidate
    /// is (off the domain, on a seam step), then across the edges, placed inside.
    #[inline(always)]
    fn fits<const DENSE: bool>(
        &self,
        probe: &Probe,
        points: &Points,
        domain: &Domain,
        (px, py): (f64, f64),
        (ox, oy): (f64, f64),
    ) -> Option<((f64, f64), f64)> {
        let pos = &points.positions;
        let (x, y) = (px + ox, py + oy);
        if DENSE {
            // The bounds first: the grid's test reads only cells of in-bounds positions.
            let free = (probe.interior || probe.seam || domain.in_bounds(x, y))
                && !if probe.direct {
                    probe.behind.blocks((ox, oy)) || self.grid.blocked(x, y, pos)
                } else {
                    self.near.blocked(&self.grid, (ox, oy), (x, y), pos)
                        || (probe.own && self.own_blocks((x, y), (px, py)))
                };
            if !free || (probe.seam && self.seam_blocked(points, domain, x, y)) {
                return None;
            }
            let (x, y) = domain.wrapped(x, y, probe.seam);
            // Folded, a coordinate rounds by up to half a unit in its last place, more than an
            // unsettled ε: the own point again, the shortest way round, as the torus measures it.
            if probe.own && probe.seam && self.own_blocks_round(domain, (x, y), (px, py)) {
                return None;
            }
            Some(((x, y), self.radius))
        } else {
            let (x, y) = domain.wrapped(x, y, probe.seam);
            ((probe.interior || domain.in_bounds(x, y))
                && !self.grid.blocked(x, y, pos)
                && !(self.non_crossing && self.crossing(points, (px, py), (x, y)).is_some())
                && !(probe.seam && self.seam_blocked(points, domain, x, y)))
            .then_some(((x, y), self.radius))
        }
    }

    fn exact(
        &self,
        points: &Points,
        domain: &Domain,
        (x, y): (f64, f64),
        end: u32,
        parent: Option<(f64, f64)>,
    ) -> Outcome {
        let pos = &points.positions;
        if let Some(j) = self.grid.conflict_in(domain, x, y, self.r2, pos, end) {
            return Outcome::TooClose(j);
        }
        match parent.filter(|_| self.non_crossing) {
            Some(p) => self
                .crossing(points, p, (x, y))
                .map_or(Outcome::Accepted, Outcome::Crosses),
            None => Outcome::Accepted,
        }
    }

    /// `maximal`, known false at compile time without the feature, so a build without it
    /// links none of the pass.
    #[inline(always)]
    fn gap_pass(&self) -> bool {
        cfg!(feature = "maximal") && self.maximal
    }

    fn gap(&mut self, points: &Points, domain: &Domain, _rng: &mut Gen) -> Gap {
        maximal::step(&self.grid, points, domain, self.radius, &mut self.gaps)
    }

    #[inline]
    fn insert(&mut self, (x, y): (f64, f64), _r: f64, index: u32) {
        self.grid.insert(x, y, index);
    }

    fn clear(&mut self) {
        self.grid.clear();
        self.gaps.clear();
    }

    fn bytes(&self) -> usize {
        self.grid.bytes() + size_of::<Near>()
    }

    fn gaps_over(&self, points: usize) -> bool {
        !self.gap_pass() || self.gaps.over(points)
    }

    fn radius(&self) -> f64 {
        self.radius
    }

    fn max_radius(&self) -> f64 {
        self.radius
    }

    fn non_crossing(&self) -> bool {
        self.non_crossing
    }

    fn maximal(&self) -> bool {
        self.maximal
    }

    fn cell_size(&self) -> f64 {
        self.grid.cell_size()
    }
}

impl Plane for Fixed {
    type Cells = crate::grid::Grid;

    fn cells(&self) -> &crate::grid::Grid {
        &self.grid
    }

    fn cell_of(&self, x: f64, y: f64) -> (usize, usize) {
        self.grid.cell_of(x, y)
    }
}
