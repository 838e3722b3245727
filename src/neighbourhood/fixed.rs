//! One radius: the `r/√2` grid (src/grid.rs) with each point's offset in its cell, the
//! classic and dense steps over it, the non-crossing test, seam steps on a torus, and the
//! maximal pass (src/maximal.rs).

use alloc::boxed::Box;
use rand::SeedableRng;

use super::{Neighbourhood, sealed};
use crate::candidates::{self, DENSE_EPSILON, Scheme};
use crate::domain::below;
use crate::frontier::{Heading, Pick};
use crate::grid::{EMPTY, Grid, Near};
use crate::maximal::Gaps;
use crate::scheme::{classic, dense};
use crate::step::{NO_PARENT, Point, Step};
use crate::trace::{Outcome, Tracer};
use crate::{Error, Options, Sampler, SeedError, memory};

#[cfg(test)]
#[path = "fixed_tests.rs"]
mod tests;

/// One radius for every point: [`Sampler`]'s default neighbourhood.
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
}

impl sealed::Sealed for Fixed {}

impl Neighbourhood for Fixed {
    #[inline]
    fn step(s: &mut Sampler<Fixed>) -> Step {
        s.step_with(None)
    }

    fn step_traced<T: Tracer>(s: &mut Sampler<Fixed>, tracer: &mut T) -> Step {
        s.traced(tracer)
    }

    fn admits(s: &Sampler<Fixed>, x: f64, y: f64) -> Result<f64, SeedError> {
        s.admits_at(x, y).map(|()| s.nb.radius)
    }

    #[inline]
    fn insert(&mut self, x: f64, y: f64, _r: f64, index: u32) {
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
        !(cfg!(feature = "maximal") && self.maximal) || self.gaps.over(points)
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

    fn grid_size(&self) -> (usize, usize) {
        (self.grid.cols(), self.grid.rows())
    }

    fn cell_of(&self, x: f64, y: f64) -> (usize, usize) {
        self.grid.cell_of(x, y)
    }

    fn nearest(s: &Sampler<Fixed>, x: f64, y: f64) -> Option<u32> {
        crate::nearest::nearest(&s.nb.grid, &s.points, &s.domain, x, y)
    }
}

/// Where a step's candidates begin, saved for [`Sampler::replay`].
struct Start {
    rng: candidates::Gen,
    parent: u32,
    heading: Heading,
}

/// A dense step with at most this many tries left tests each candidate in the grid's 4 × 4
/// window instead of gathering the 7 × 7 cells around its point first: the gather pays only
/// over more candidates than such a step tests (bench/ab.mjs chose 16 against 10 and 30;
/// docs/history.md, session 12). The point itself never sends a candidate to the exact test
/// (`DENSE_EPSILON`).
const DIRECT_TRIES: u32 = 16;

impl Sampler<Fixed> {
    /// The sampler for checked options `o`, its generator seeded with `seed`.
    pub(crate) fn new(o: &Options, seed: u64) -> Result<Sampler, Error> {
        Sampler::with_rng(o, candidates::Gen::seed_from_u64(seed))
    }

    /// The sampler for checked options `o`, drawing from `rng`.
    pub(crate) fn with_rng(o: &Options, rng: candidates::Gen) -> Result<Sampler, Error> {
        let cells = Grid::cells_for(o.width, o.height, o.radius, o.max_cells)?;
        let (_, cols, rows) = Grid::shape(o.width, o.height, o.radius, o.max_cells)?;
        let domain = crate::domain::Domain {
            width: o.width,
            height: o.height,
            wrap: o.wrap,
        };
        let most = domain.max_points(o.radius, cols as usize * rows as usize);
        let dense = o.scheme == Scheme::Dense;
        let grid = 4 * cells; // `cells_for` checked 12 · cells fits
        let shared = Sampler::<Fixed>::parts_bytes(most, dense);
        memory::reserve([grid, grid, grid, size_of::<Near>()].iter().chain(&shared))?;
        let grid = Grid::new(o.width, o.height, o.radius, o.max_cells)?;
        let nb = Fixed {
            grid,
            radius: o.radius,
            r2: o.radius * o.radius,
            non_crossing: o.non_crossing && o.scheme == Scheme::Classic && !o.wrap,
            near: Box::new(Near::new()),
            maximal: cfg!(feature = "maximal") && o.maximal,
            gaps: Gaps::default(),
        };
        // No look-ahead (the variable radius's): on the banded grid (grid.rs) reading the next
        // pick's neighbourhood early made classic slower (docs/performance.md).
        Ok(Sampler::parts(o, most, false, rng, nb))
    }

    /// The traced step: the step itself runs untraced; the trace is then replayed from the
    /// generator state and heading saved when the candidates began: the same candidates, in
    /// order, with outcomes from the exact test. So there is one stepping routine, and tracing
    /// costs the hot loop nothing.
    fn traced<T: Tracer>(&mut self, tracer: &mut T) -> Step {
        let mut start = Start {
            rng: self.rng.clone(),
            parent: NO_PARENT,
            heading: Heading::new((0.0, 0.0)),
        };
        let step = self.step_with(Some(&mut start));
        self.replay(&start, step, tracer);
        step
    }

    /// The step. `start`, when given, receives the state the candidates begin from.
    #[inline(never)]
    fn step_with(&mut self, start: Option<&mut Start>) -> Step {
        if self.frontier.active().is_empty() {
            if !self.is_empty() {
                if self.gap_pass() {
                    self.iterations += 1;
                    return self.fill_gap();
                }
                return Step::Done;
            }
            let x = below(
                candidates::unit(&mut self.rng) * self.domain.width,
                self.domain.width,
            );
            let y = below(
                candidates::unit(&mut self.rng) * self.domain.height,
                self.domain.height,
            );
            self.iterations += 1;
            return Step::Accepted(self.push(x, y, self.nb.radius, NO_PARENT, 0, (0.0, 0.0)));
        }
        self.iterations += 1;
        let pick = self.frontier.pick(&mut self.rng);
        let parent = self.frontier.point(pick.slot);
        if let Some(start) = start {
            start.rng = self.rng.clone();
            start.parent = parent;
            if self.scheme == Scheme::Dense {
                start.heading = self.frontier.heading(pick.slot);
            }
        }
        let (px, py) = self.points.xy(parent);
        // Candidates lie under 2r(1+ε) from p; with p 2.5r inside every edge, so do they, and
        // the step skips the per-candidate bounds test (most steps, on any sizeable domain).
        let margin = 2.5 * self.nb.radius;
        let interior = px >= margin
            && px < self.domain.width - margin
            && py >= margin
            && py < self.domain.height - margin;
        // On a torus, a step within 3.5r of an edge is a seam step: its candidates may wrap, or
        // lie within r of an edge where neighbours across it count; each is tested the slow,
        // exact way (`conflict_wrapped`). Farther in, a step is an ordinary one.
        let seam = self.domain.torus() && {
            let m = 3.5 * self.nb.radius;
            !(px >= m && px < self.domain.width - m && py >= m && py < self.domain.height - m)
        };
        let step = match self.scheme {
            Scheme::Classic => self.step_classic(parent, (px, py), interior, seam),
            Scheme::Dense => self.step_dense(pick, parent, (px, py), interior, seam),
        };
        match step {
            Step::Retired(_) => self.frontier.retire(pick),
            _ => self.frontier.grew(pick),
        }
        step
    }

    /// Whether `(x, y)`, a candidate around `(px, py)`, may be placed: in bounds (known when
    /// the step is `interior`), clear by the scheme's fast test `blocked`, and, when asked,
    /// crossing no edge.
    #[inline(always)]
    fn fits(
        &self,
        (px, py): (f64, f64),
        (x, y): (f64, f64),
        interior: bool,
        blocked: impl FnOnce(&Self) -> bool,
    ) -> bool {
        (interior || self.domain.in_bounds(x, y))
            && !blocked(self)
            && !(self.nb.non_crossing && self.crossing(px, py, x, y).is_some())
    }

    /// Classic Bridson: up to `k` candidates uniform by area in the annulus, then retire.
    #[inline(always)]
    fn step_classic(
        &mut self,
        parent: u32,
        (px, py): (f64, f64),
        interior: bool,
        seam: bool,
    ) -> Step {
        let mut c = classic::Candidates::new(self.tries);
        while let Some((dx, dy)) = c.next(&self.compass, &mut self.rng, self.nb.radius) {
            // On a seam step, brought into the domain, and then also tested across the edges
            // (once it passed the fast test: rarely, and out of the hot closure's way).
            let (x, y) = self.wrapped(px + dx, py + dy, seam);
            if self.fits((px, py), (x, y), interior, |s| {
                s.nb.grid.blocked(x, y, &s.points.positions)
            }) && !(seam && self.seam_blocked(x, y))
            {
                let group = self.points.groups[parent as usize];
                return Step::Accepted(self.push(x, y, self.nb.radius, parent, group, (0.0, 0.0)));
            }
        }
        Step::Retired(parent)
    }

    /// Dense: the point's walk of candidates (scheme/dense.rs). A step with more than
    /// [`DIRECT_TRIES`] tries left tests them against the few points near it, gathered once;
    /// one with fewer (every step when `k` ≤ 16) tests each in the grid, as classic does.
    #[inline(always)]
    fn step_dense(
        &mut self,
        pick: Pick,
        parent: u32,
        (px, py): (f64, f64),
        interior: bool,
        seam: bool,
    ) -> Step {
        let h = self.frontier.heading(pick.slot);
        let left = self.tries.saturating_sub(h.spent);
        // A seam step's candidates may lie off the domain, where the grid has no cells: those
        // steps always gather.
        let direct = !seam && left <= DIRECT_TRIES;
        if !direct && left != 0 {
            // A point that can reject a candidate lies within r(2+ε) of p, at most 3 cells away.
            // Gather those (~10) once; each candidate then tests that list, not 16 cells. The
            // 1e-9 margin keeps it conservative.
            let reach = 2.0 + DENSE_EPSILON;
            let max_d2 = self.nb.r2 * reach * reach * (1.0 + 1e-9);
            self.nb.grid.gather7(px, py, max_d2, &mut self.nb.near);
        }
        let mut walk =
            dense::Walk::start(&self.compass, &mut self.rng, h, self.nb.radius, self.tries);
        // The parent's arc, tested before the grid (scheme/dense.rs); a gathered step's list
        // holds the parent already, and there the test gained nothing (docs/history.md, session 17).
        let behind = walk.behind();
        let mut found = None;
        while let Some((ox, oy)) = walk.current() {
            let (x, y) = (px + ox, py + oy);
            let near = &self.nb.near;
            // The gathered points test the candidate where it is (off the domain, on a seam
            // step); across the edges it is tested once it passed, and placed inside.
            if self.fits((px, py), (x, y), interior || seam, |s| {
                if direct {
                    behind.blocks((ox, oy)) || s.nb.grid.blocked(x, y, &s.points.positions)
                } else {
                    near.blocked(&s.nb.grid, (ox, oy), (x, y), &s.points.positions)
                }
            }) && !(seam && self.seam_blocked(x, y))
            {
                found = Some((x, y));
                break;
            }
            walk.miss(&self.rotation);
        }
        // Accepted once, after the loop: with the push inside it, the wasm was larger.
        let Some((x, y)) = found else {
            return Step::Retired(parent);
        };
        let group = self.points.groups[parent as usize];
        let (x, y) = self.wrapped(x, y, seam);
        let child = self.push(x, y, self.nb.radius, parent, group, walk.u);
        let next = walk.accepted(&self.compass, &mut self.rng);
        self.frontier.set_heading(pick.slot, next);
        Step::Accepted(child)
    }

    /// Report the step just taken to `tracer`: regenerate its candidates from `start` and give
    /// each the outcome of the exact test. The state is the one after the step, which differs
    /// only by the accepted point: the replay stops at it (same arithmetic, same position), its
    /// edge shares the parent with every candidate's so none properly crosses it, and the
    /// closeness test leaves it out. An earlier candidate may well be within `r` of it, but was
    /// rejected for another reason (a crossing), which is the one to report.
    fn replay<T: Tracer>(&self, start: &Start, step: Step, tracer: &mut T) {
        let accepted = match step {
            Step::Done | Step::Swept => return,
            Step::Accepted(p) if p.parent.is_none() => {
                tracer.begin(None);
                tracer.tried(p.x, p.y, Outcome::Accepted);
                return;
            }
            Step::Accepted(p) => Some((p.x, p.y)),
            Step::Retired(_) => None,
        };
        tracer.begin(Some(start.parent));
        let (px, py) = self.points.xy(start.parent);
        // The points the candidates were tested against: all but the one this step accepted.
        let before = match step {
            Step::Accepted(p) => p.index,
            _ => self.len() as u32,
        };
        let mut rng = start.rng.clone();
        let mut report = |x: f64, y: f64| {
            // As the step saw it: on a torus, brought into the domain.
            let (x, y) = self.wrapped(x, y, self.domain.torus());
            if accepted == Some((x, y)) {
                tracer.tried(x, y, Outcome::Accepted);
                return true;
            }
            let outcome = if !self.domain.in_bounds(x, y) {
                Outcome::OutOfBounds
            } else if let Some(j) = self.conflict(x, y, before) {
                Outcome::TooClose(if T::DETAIL { j } else { NO_PARENT })
            } else if let Some(b) = self
                .nb
                .non_crossing
                .then(|| self.crossing(px, py, x, y))
                .flatten()
            {
                Outcome::Crosses(b)
            } else {
                // Unreachable: the step accepts the first candidate that fits.
                Outcome::Accepted
            };
            tracer.tried(x, y, outcome);
            false
        };
        // The same generators the step drove, from the same state.
        match self.scheme {
            Scheme::Classic => {
                let mut c = classic::Candidates::new(self.tries);
                while let Some((dx, dy)) = c.next(&self.compass, &mut rng, self.nb.radius) {
                    if report(px + dx, py + dy) {
                        return;
                    }
                }
            }
            Scheme::Dense => {
                let mut walk = dense::Walk::start(
                    &self.compass,
                    &mut rng,
                    start.heading,
                    self.nb.radius,
                    self.tries,
                );
                while let Some((ox, oy)) = walk.current() {
                    if report(px + ox, py + oy) {
                        return;
                    }
                    walk.miss(&self.rotation);
                }
            }
        }
    }

    /// A seed of the gap pass at `(x, y)`, if [`admits_at`](Sampler::admits_at) says yes: group 0, no
    /// parent, and not active.
    pub(crate) fn add_settled(&mut self, x: f64, y: f64) -> Option<Point> {
        self.admits_at(x, y).ok()?;
        Some(self.store(x, y, self.nb.radius, NO_PARENT, 0))
    }

    /// The exact test of a point placed from outside a step: in bounds, and `r` from every point.
    fn admits_at(&self, x: f64, y: f64) -> Result<(), SeedError> {
        if !self.domain.in_bounds(x, y) {
            return Err(SeedError::OutOfBounds);
        }
        match self.conflict(x, y, EMPTY) {
            Some(j) => Err(SeedError::TooClose(j)),
            None => Ok(()),
        }
    }

    /// On a torus (`on`), `(x, y)` brought into the domain from at most one period outside it;
    /// otherwise as it is.
    #[inline]
    fn wrapped(&self, x: f64, y: f64, on: bool) -> (f64, f64) {
        if on { self.domain.folded(x, y) } else { (x, y) }
    }

    /// A seam step's test: a point closer than `r` to `(x, y)` (up to one period outside the
    /// domain) directly or across an edge.
    #[cold]
    #[inline(never)]
    fn seam_blocked(&self, x: f64, y: f64) -> bool {
        let (x, y) = self.domain.folded(x, y);
        self.conflict(x, y, EMPTY).is_some()
    }

    /// The lowest-indexed point below `end` closer than `r` to `(x, y)` (in bounds): across
    /// the edges too on a torus. The exact, cold test: seeds, the trace, seam steps.
    fn conflict(&self, x: f64, y: f64, end: u32) -> Option<u32> {
        if self.domain.torus() {
            let side = (self.domain.width, self.domain.height);
            self.nb
                .grid
                .conflict_wrapped((x, y), side, self.nb.r2, &self.points.positions, end)
        } else {
            self.nb
                .grid
                .conflict_before(x, y, self.nb.r2, &self.points.positions, end)
        }
    }

    /// `maximal`, known false at compile time without the feature, so a build without it
    /// links none of the pass.
    #[inline(always)]
    pub(crate) fn gap_pass(&self) -> bool {
        cfg!(feature = "maximal") && self.nb.maximal
    }

    /// The child end of an existing edge that the edge `p → c` would properly cross.
    ///
    /// A crossing point X lies on `p → c`, within `|pc|/2 < r` of its midpoint m, and within
    /// `|ab| < 2r` of the child b of the crossed edge `a → b`; so b is within `3r` of m, at most
    /// 5 cells (`3r / (r/√2) = 4.24`, plus the cell m sits in) from m's cell.
    fn crossing(&self, px: f64, py: f64, cx: f64, cy: f64) -> Option<u32> {
        let (mx, my) = ((px + cx) * 0.5, (py + cy) * 0.5);
        self.nb.grid.find_near(mx, my, 5, |b| {
            let a = self.points.parents[b as usize];
            if a == NO_PARENT {
                return false;
            }
            let (ax, ay) = self.points.xy(a);
            let (bx, by) = self.points.xy(b);
            crate::geometry::segments_cross((px, py), (cx, cy), (ax, ay), (bx, by))
        })
    }
}
