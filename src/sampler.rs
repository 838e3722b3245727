//! The sampler: the step, the batch helpers built on it, seeds and groups. Its options are in
//! `options.rs`.

use alloc::{boxed::Box, vec::Vec};
use rand::SeedableRng;

use crate::candidates::{self, Compass, DENSE_EPSILON, Rotation, Scheme};
use crate::frontier::{Frontier, Heading, Pick};
use crate::grid::{EMPTY, Grid, Near};
use crate::math;
use crate::scheme::{classic, dense};
use crate::trace::{Outcome, Tracer};
use crate::{Error, Options, SeedError};

#[cfg(test)]
mod tests;

/// A point the sampler placed.
///
/// ```
/// # let mut s = poisson_tree::Options::new(100.0, 100.0, 5.0).seed(1).build().unwrap();
/// let p = s.next().unwrap();
/// assert_eq!((p.index, p.parent), (0, None));
/// assert_eq!(s.point(0), Some(p));
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Point {
    /// Its index in [`Sampler::positions`] (`x` at `2·index`, `y` at `2·index + 1`).
    pub index: u32,
    /// Position.
    pub x: f64,
    /// Position.
    pub y: f64,
    /// The active point it grew from; `None` for a seed.
    pub parent: Option<u32>,
    /// Inherited from the parent; a seed's group is the one it was added with.
    pub group: u32,
}

/// A point's position as `[x, y]`.
///
/// ```
/// # let mut s = poisson_tree::Options::new(100.0, 100.0, 5.0).seed(1).build().unwrap();
/// let p = s.next().unwrap();
/// let [x, y]: [f64; 2] = p.into();
/// assert_eq!((x, y), (p.x, p.y));
/// ```
impl From<Point> for [f64; 2] {
    fn from(p: Point) -> [f64; 2] {
        [p.x, p.y]
    }
}

/// A point's position as `(x, y)`.
impl From<Point> for (f64, f64) {
    fn from(p: Point) -> (f64, f64) {
        (p.x, p.y)
    }
}

/// What one call of [`Sampler::step`] did.
///
/// ```
/// use poisson_tree::{Options, Step};
/// let mut s = Options::new(10.0, 10.0, 4.0).seed(2).build().unwrap();
/// let mut kinds = (0, 0);
/// loop {
///     match s.step() {
///         Step::Accepted(_) => kinds.0 += 1,
///         Step::Retired(_) => kinds.1 += 1,
///         Step::Done => break,
///         _ => unreachable!(), // `Step` is `#[non_exhaustive]`: later versions may add kinds
///     }
/// }
/// assert_eq!(kinds, (s.len(), s.len()));
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum Step {
    /// A point was placed: a candidate around an active point, or the automatic first seed.
    Accepted(Point),
    /// The active point with this index failed `k` times and left the active list.
    Retired(u32),
    /// The active list is empty: nothing more fits (until a seed is added).
    Done,
    /// A variable-radius sampler's gap sweep looked at part of its grid and found no gap yet
    /// (see [`VariableSampler::step`](crate::VariableSampler::step)); keep stepping.
    Swept,
}

/// An incremental Bridson sampler over `[0, width) × [0, height)`.
///
/// State lives in flat arrays, indexed by point:
///
/// ```
/// use poisson_tree::Options;
/// let mut s = Options::new(100.0, 100.0, 4.0).seed(1).build().unwrap();
/// s.fill();
/// let (pos, parents, groups) = (s.positions(), s.parents(), s.groups());
/// for i in 0..s.len() {
///     let (x, y) = (pos[2 * i], pos[2 * i + 1]);
///     let parent = parents[i]; // poisson_tree::NO_PARENT (u32::MAX; -1 in JS's Int32Array) for seeds
///     assert!(x < 100.0 && y < 100.0 && groups[i] == 0);
///     assert!(parent == poisson_tree::NO_PARENT || (parent as usize) < i);
/// }
/// ```
#[derive(Debug, Clone)]
pub struct Sampler {
    width: f64,
    height: f64,
    radius: f64,
    r2: f64,
    tries: u32,
    scheme: Scheme,
    non_crossing: bool,
    /// The domain is a torus (see [`Options::wrap`]).
    wrap: bool,
    rotation: Rotation,
    /// Direction table for candidates (4 KiB).
    compass: Compass,
    grid: Grid,
    positions: Vec<f64>,
    parents: Vec<u32>,
    groups: Vec<u32>,
    /// The active list and the dense headings (frontier.rs).
    frontier: Frontier,
    iterations: u64,
    rng: candidates::Gen,
    /// Scratch for the step: the points near the active point (boxed: 620 bytes, reused).
    near: Box<Near>,
    /// Whether the gap-filling pass runs when the active list empties (`Options::maximal`).
    maximal: bool,
    /// The pass's progress (src/maximal.rs).
    pub(crate) gaps: crate::maximal::Gaps,
}

/// Where a step's candidates begin, saved for [`Sampler::replay`].
struct Start {
    rng: candidates::Gen,
    parent: u32,
    heading: Heading,
}

/// A dense step with at most this many tries left tests each candidate in the grid's 4 × 4
/// window instead of gathering the 7 × 7 cells around its point first: the gather pays only
/// over more candidates than such a step tests. The point itself never sends a candidate to the
/// exact test (`DENSE_EPSILON`). wasm, same-process A/B against the gather on every step:
/// 0.66–0.73× the time at k = 5, 0.81–0.87× at k = 10, 0.98× at k = 30; 10 here in place of 16
/// gave 0.98–0.99× at k = 30, 30 gave 1.15–1.17× (the long walks of retiring points).
const DIRECT_TRIES: u32 = 16;

/// `v` if it is below `edge` (> 0), else the float just below `edge`. `u · edge` with `u < 1`
/// rounds below `edge` for every normal `edge` (`u ≤ 1 − 2⁻³²`, far more than an ulp), but for a
/// subnormal one it can round up to `edge` itself, outside `[0, edge)`.
#[inline]
pub(crate) fn below(v: f64, edge: f64) -> f64 {
    if v < edge {
        v
    } else {
        f64::from_bits(edge.to_bits() - 1)
    }
}

/// `v`, from at most one period outside `[0, side)`, brought into it (a torus's coordinate).
#[inline]
pub(crate) fn fold(v: f64, side: f64) -> f64 {
    if v < 0.0 {
        // -tiny + side rounds to side itself: keep it inside.
        below(v + side, side)
    } else if v >= side {
        v - side
    } else {
        v
    }
}

/// The most points a set with minimum distance `r` can have in a `w × h` rectangle, so that a
/// sampler can take all the room it will ever need when it is built, and never reallocate:
/// Oler's inequality (1961) for points at mutual distance ≥ r in a convex region of area A and
/// perimeter P, `N ≤ 2A / (√3 r²) + P / (2r) + 1`, or one per grid cell if that is fewer. About
/// 1.9× a saturated classic set and 1.35× a dense one on a large canvas; the same for small
/// ones, where the perimeter term counts.
///
/// ```text
///   a saturated set ≈ 0.62 / r² (classic), 0.87 / r² (dense)  ≤  2 / (√3 r²) = 1.155 / r²
/// ```
pub(crate) fn max_points(w: f64, h: f64, r: f64, cells: usize) -> usize {
    let (a, b) = (w / r, h / r);
    let oler = 2.0 / math::sqrt(3.0) * a * b + (a + b) + 1.0;
    // A hair over, against the rounding of the four operations above; `as` saturates.
    let n = (oler * (1.0 + 1e-9)) as usize + 1;
    n.min(cells)
}

// The three loops that wrap the step, once for both samplers (`Sampler`, `VariableSampler`).

/// Step until `n` more points were accepted or it is done; how many were.
#[inline(always)]
pub(crate) fn accept(n: u32, mut step: impl FnMut() -> Step) -> u32 {
    let mut accepted = 0;
    while accepted < n {
        match step() {
            Step::Accepted(_) => accepted += 1,
            Step::Retired(_) | Step::Swept => {}
            Step::Done => break,
        }
    }
    accepted
}

/// Step up to `n` times, or until it is done; how many points were accepted.
#[inline(always)]
pub(crate) fn iterate(n: u32, mut step: impl FnMut() -> Step) -> u32 {
    let mut accepted = 0;
    for _ in 0..n {
        match step() {
            Step::Accepted(_) => accepted += 1,
            Step::Retired(_) | Step::Swept => {}
            Step::Done => break,
        }
    }
    accepted
}

/// Step until a point is accepted (`Some`) or it is done (`None`): the iterators' `next`.
#[inline(always)]
pub(crate) fn next_point(mut step: impl FnMut() -> Step) -> Option<Point> {
    loop {
        match step() {
            Step::Accepted(p) => return Some(p),
            Step::Retired(_) | Step::Swept => {}
            Step::Done => return None,
        }
    }
}

/// The parent of a seed in [`Sampler::parents`].
///
/// ```
/// let mut s = poisson_tree::Options::new(100.0, 100.0, 5.0).seed(1).build().unwrap();
/// s.add_seed(50.0, 50.0, 0).unwrap();
/// assert_eq!(s.parents()[0], poisson_tree::NO_PARENT);
/// ```
pub const NO_PARENT: u32 = EMPTY;

impl Sampler {
    /// The sampler for checked options `o` (see [`Options::build`]), its generator seeded with `seed`.
    pub(crate) fn new(o: &Options, seed: u64) -> Result<Sampler, Error> {
        Sampler::with_rng(o, candidates::Gen::seed_from_u64(seed))
    }

    /// The sampler for checked options `o`, drawing from `rng`.
    pub(crate) fn with_rng(o: &Options, rng: candidates::Gen) -> Result<Sampler, Error> {
        let cells = Grid::cells_for(o.width, o.height, o.radius, o.max_cells)?;
        let (_, cols, rows) = Grid::shape(o.width, o.height, o.radius, o.max_cells)?;
        let most = max_points(o.width, o.height, o.radius, cols as usize * rows as usize);
        let dense = o.scheme == Scheme::Dense;
        // Every allocation this sampler will make, asked for at once: if it fits, it is freed and
        // the arrays below are carved from the block it leaves (one thread, and a first-fit free
        // list in wasm, src/heap.rs), so none of them can fail; if not, the error, and nothing
        // was allocated. One fallible call instead of eight kept the cleanup code of seven
        // partial failures out of the `.wasm` (about 1 KB). The sum is exact (each allocation
        // rounded to 8 bytes, as src/heap.rs does), so a freed sampler's hole fits the next one of
        // its size: an estimate with slack would not fit, and memory would grow instead.
        let r8 = |bytes: usize| bytes.saturating_add(7) & !7;
        let [active, headings] = Frontier::bytes_for(most, dense);
        let need = [
            r8(4 * cells) + 2 * r8(cells * size_of::<f32>()),
            r8(most.saturating_mul(2 * size_of::<f64>())),
            2 * r8(most.saturating_mul(size_of::<u32>())),
            r8(active),
            r8(headings),
            r8(256 * size_of::<[f64; 2]>()),
            r8(size_of::<Near>()),
        ]
        .iter()
        .fold(0usize, |a, &b| a.saturating_add(b));
        Vec::<u8>::new()
            .try_reserve_exact(need)
            .map_err(|_| Error::OutOfMemory(need))?;
        let grid = Grid::new(o.width, o.height, o.radius, o.max_cells)?;
        Ok(Sampler {
            width: o.width,
            height: o.height,
            radius: o.radius,
            r2: o.radius * o.radius,
            tries: o.tries,
            scheme: o.scheme,
            non_crossing: o.non_crossing && o.scheme == Scheme::Classic && !o.wrap,
            wrap: o.wrap,
            rotation: Rotation::new(o.tries),
            compass: Compass::new(),
            grid,
            positions: Vec::with_capacity(2 * most),
            parents: Vec::with_capacity(most),
            groups: Vec::with_capacity(most),
            // No look-ahead (the variable sampler's): on the banded grid (grid.rs) reading the
            // next pick's neighbourhood early made classic slower, 1.05–1.09× the time at 4000².
            frontier: Frontier::with_capacity(most, dense, false),
            iterations: 0,
            rng,
            near: Box::new(Near::new()),
            maximal: cfg!(feature = "maximal") && o.maximal,
            gaps: crate::maximal::Gaps::default(),
        })
    }

    /// One iteration of Bridson's step 2: pick a uniformly random active point, try up to `k`
    /// candidates around it, and accept the first that fits or retire the point. With no points
    /// at all, the first call places a seed uniformly at random instead (group 0).
    ///
    /// ```
    /// use poisson_tree::{Options, Step};
    /// let mut s = Options::new(10.0, 10.0, 1.0).seed(5).build().unwrap();
    /// assert!(matches!(s.step(), Step::Accepted(p) if p.parent.is_none()));
    /// while s.step() != Step::Done {}
    /// assert!(s.is_done() && s.active().is_empty());
    /// ```
    #[inline]
    pub fn step(&mut self) -> Step {
        self.step_with(None)
    }

    /// [`step`](Sampler::step), reporting the active point and every candidate to `tracer`.
    ///
    /// The step itself runs untraced; the trace is then replayed from the generator state and
    /// heading saved when the candidates began: the same candidates, in order, with outcomes
    /// from the exact test. So there is one stepping routine, and tracing costs the hot loop
    /// nothing (the wasm build carries one copy of it).
    ///
    /// ```
    /// # let mut s = poisson_tree::Options::new(100.0, 100.0, 5.0).seed(1).build().unwrap();
    /// let mut t = poisson_tree::Trace::default();
    /// s.step_traced(&mut t); // the automatic first seed
    /// assert_eq!((t.active, t.tried.len()), (None, 1));
    /// ```
    pub fn step_traced<T: Tracer>(&mut self, tracer: &mut T) -> Step {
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
            if !self.positions.is_empty() {
                if self.gap_pass() {
                    self.iterations += 1;
                    return self.fill_gap();
                }
                return Step::Done;
            }
            let x = below(candidates::unit(&mut self.rng) * self.width, self.width);
            let y = below(candidates::unit(&mut self.rng) * self.height, self.height);
            self.iterations += 1;
            return Step::Accepted(self.push(x, y, NO_PARENT, 0, (0.0, 0.0)));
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
        let (px, py) = self.xy(parent);
        // Candidates lie under 2r(1+ε) from p; with p 2.5r inside every edge, so do they, and
        // the step skips the per-candidate bounds test (most steps, on any sizeable domain).
        let margin = 2.5 * self.radius;
        let interior =
            px >= margin && px < self.width - margin && py >= margin && py < self.height - margin;
        // On a torus, a step within 3.5r of an edge is a seam step: its candidates may wrap, or
        // lie within r of an edge where neighbours across it count; each is tested the slow,
        // exact way (`conflict_wrapped`). Farther in, a step is an ordinary one.
        let seam = self.torus() && {
            let m = 3.5 * self.radius;
            !(px >= m && px < self.width - m && py >= m && py < self.height - m)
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
        (interior || self.in_bounds(x, y))
            && !blocked(self)
            && !(self.non_crossing && self.crossing(px, py, x, y).is_some())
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
        while let Some((dx, dy)) = c.next(&self.compass, &mut self.rng, self.radius) {
            // On a seam step, brought into the domain, and then also tested across the edges
            // (once it passed the fast test: rarely, and out of the hot closure's way).
            let (x, y) = self.wrapped(px + dx, py + dy, seam);
            if self.fits((px, py), (x, y), interior, |s| {
                s.grid.blocked(x, y, &s.positions)
            }) && !(seam && self.seam_blocked(x, y))
            {
                let group = self.groups[parent as usize];
                return Step::Accepted(self.push(x, y, parent, group, (0.0, 0.0)));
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
            let max_d2 = self.r2 * reach * reach * (1.0 + 1e-9);
            self.grid.gather7(px, py, max_d2, &mut self.near);
        }
        let mut walk = dense::Walk::start(&self.compass, &mut self.rng, h, self.radius, self.tries);
        // The parent's arc, tested before the grid (scheme/dense.rs); a gathered step's list
        // holds the parent already, and there the test measured no gain (k = 30 and 60).
        let behind = walk.behind();
        let mut found = None;
        while let Some((ox, oy)) = walk.current() {
            let (x, y) = (px + ox, py + oy);
            let near = &self.near;
            // The gathered points test the candidate where it is (off the domain, on a seam
            // step); across the edges it is tested once it passed, and placed inside.
            if self.fits((px, py), (x, y), interior || seam, |s| {
                if direct {
                    behind.blocks((ox, oy)) || s.grid.blocked(x, y, &s.positions)
                } else {
                    near.blocked(&s.grid, (ox, oy), (x, y), &s.positions)
                }
            }) && !(seam && self.seam_blocked(x, y))
            {
                found = Some((x, y));
                break;
            }
            walk.miss(&self.rotation);
        }
        // Accepted once, after the loop: with the push inside it, the wasm was 86 B larger.
        let Some((x, y)) = found else {
            return Step::Retired(parent);
        };
        let group = self.groups[parent as usize];
        let (x, y) = self.wrapped(x, y, seam);
        let child = self.push(x, y, parent, group, walk.u);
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
        let (px, py) = self.xy(start.parent);
        // The points the candidates were tested against: all but the one this step accepted.
        let before = match step {
            Step::Accepted(p) => p.index,
            _ => self.len() as u32,
        };
        let mut rng = start.rng.clone();
        let mut report = |x: f64, y: f64| {
            // As the step saw it: on a torus, brought into the domain.
            let (x, y) = self.wrapped(x, y, self.torus());
            if accepted == Some((x, y)) {
                tracer.tried(x, y, Outcome::Accepted);
                return true;
            }
            let outcome = if !self.in_bounds(x, y) {
                Outcome::OutOfBounds
            } else if let Some(j) = self.conflict(x, y, before) {
                Outcome::TooClose(if T::DETAIL { j } else { NO_PARENT })
            } else if let Some(b) = self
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
                while let Some((dx, dy)) = c.next(&self.compass, &mut rng, self.radius) {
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
                    self.radius,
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

    /// Step until `n` more points were accepted or the sampler is done; returns how many were.
    ///
    /// ```
    /// # let mut s = poisson_tree::Options::new(100.0, 100.0, 2.0).seed(1).build().unwrap();
    /// assert_eq!(s.step_points(50), 50);
    /// assert_eq!(s.len(), 50);
    /// ```
    pub fn step_points(&mut self, n: u32) -> u32 {
        accept(n, || self.step())
    }

    /// Run up to `n` iterations (steps that accept or retire); returns how many points were
    /// accepted. Stops early when done.
    ///
    /// ```
    /// # let mut s = poisson_tree::Options::new(100.0, 100.0, 2.0).seed(1).build().unwrap();
    /// let accepted = s.step_iterations(100);
    /// assert_eq!(s.iterations(), 100);
    /// assert!(accepted > 0 && accepted <= 100);
    /// ```
    pub fn step_iterations(&mut self, n: u32) -> u32 {
        iterate(n, || self.step())
    }

    /// Step until done; returns how many points were accepted.
    ///
    /// ```
    /// # let mut s = poisson_tree::Options::new(100.0, 100.0, 2.0).seed(1).build().unwrap();
    /// let n = s.fill();
    /// assert_eq!(n as usize, s.len());
    /// assert!(s.is_done());
    /// ```
    pub fn fill(&mut self) -> u32 {
        self.step_points(u32::MAX)
    }

    /// Place a seed at `(x, y)` in `group`, unless it is out of bounds or closer than `radius`
    /// to a point. Works at any time: before the first step, mid-run, or after saturation
    /// (the seed becomes active, so stepping resumes). Returns the new point's index.
    ///
    /// ```
    /// # let mut s = poisson_tree::Options::new(100.0, 100.0, 2.0).seed(1).build().unwrap();
    /// s.fill();
    /// assert!(s.add_seed(50.0, 50.0, 7).is_err()); // saturated: every spot is within r of a point
    /// ```
    pub fn add_seed(&mut self, x: f64, y: f64, group: u32) -> Result<u32, SeedError> {
        self.add_point(x, y, group, NO_PARENT)
    }

    /// [`add_seed`](Sampler::add_seed) with a parent: an earlier point, whose edge to the new
    /// one the tree then has (or [`NO_PARENT`], a seed). The same checks (bounds, `radius`
    /// clear of every point) and the point is active. How a set is carried to another sampler,
    /// a canvas to its new size: add its points in order, each with its parent's new index. The
    /// edge itself is the caller's: it is not held to `[r, 2r)` or the crossing rule, which a
    /// set carried over already kept.
    ///
    /// ```
    /// use poisson_tree::{NO_PARENT, Options, SeedError};
    /// let mut s = Options::new(100.0, 100.0, 5.0).seed(1).build()?;
    /// let a = s.add_point(50.0, 50.0, 2, NO_PARENT).unwrap();
    /// let b = s.add_point(57.0, 50.0, 2, a).unwrap();
    /// assert_eq!(s.parents(), &[NO_PARENT, a]);
    /// assert_eq!(s.add_point(70.0, 50.0, 2, b + 1), Err(SeedError::NoSuchParent));
    /// # Ok::<(), poisson_tree::Error>(())
    /// ```
    pub fn add_point(&mut self, x: f64, y: f64, group: u32, parent: u32) -> Result<u32, SeedError> {
        if parent != NO_PARENT && parent as usize >= self.len() {
            return Err(SeedError::NoSuchParent);
        }
        self.admits(x, y)?;
        self.frontier.forget_pick();
        Ok(self.push(x, y, parent, group, (0.0, 0.0)).index)
    }

    /// A seed of the gap pass at `(x, y)`, if [`admits`](Sampler::admits) says yes: group 0, no
    /// parent, and not active.
    pub(crate) fn add_settled(&mut self, x: f64, y: f64) -> Option<Point> {
        self.admits(x, y).ok()?;
        Some(self.store(x, y, NO_PARENT, 0))
    }

    /// The exact test of a point placed from outside a step: in bounds, and `r` from every point.
    fn admits(&self, x: f64, y: f64) -> Result<(), SeedError> {
        if !self.in_bounds(x, y) {
            return Err(SeedError::OutOfBounds);
        }
        match self.conflict(x, y, EMPTY) {
            Some(j) => Err(SeedError::TooClose(j)),
            None => Ok(()),
        }
    }

    /// Does nothing, and is kept so that code written for earlier versions builds: a sampler
    /// takes room for every point it can ever hold when it is built (see [`Options::build`]),
    /// so stepping never reallocates.
    ///
    /// ```
    /// # let mut s = poisson_tree::Options::new(100.0, 100.0, 5.0).seed(1).build().unwrap();
    /// let built = s.memory_bytes();
    /// s.reserve(1000);
    /// s.fill();
    /// assert_eq!(s.memory_bytes(), built, "no reallocation while filling");
    /// ```
    pub fn reserve(&mut self, _additional: usize) {}

    /// Forget every point and start over with the same options. The generator is not reseeded,
    /// so the next run differs; the arrays keep their capacity, so a looping animation reuses
    /// its memory instead of growing.
    ///
    /// ```
    /// # let mut s = poisson_tree::Options::new(100.0, 100.0, 2.0).seed(1).build().unwrap();
    /// s.fill();
    /// s.reset();
    /// assert!(s.is_empty() && !s.is_done() && s.iterations() == 0);
    /// ```
    pub fn reset(&mut self) {
        self.grid.clear();
        self.gaps.clear();
        self.positions.clear();
        self.parents.clear();
        self.groups.clear();
        self.frontier.clear();
        self.iterations = 0;
    }

    /// Positions, flat: `[x0, y0, x1, y1, …]`.
    ///
    /// ```
    /// # let mut s = poisson_tree::Options::new(100.0, 100.0, 5.0).seed(1).build().unwrap();
    /// s.add_seed(3.0, 4.0, 0).unwrap();
    /// assert_eq!(s.positions(), &[3.0, 4.0]);
    /// ```
    #[must_use]
    pub fn positions(&self) -> &[f64] {
        &self.positions
    }

    /// Parent index of each point; [`NO_PARENT`] for seeds. A parent's index is always
    /// smaller than its child's, so the edges form a forest.
    ///
    /// ```
    /// # let mut s = poisson_tree::Options::new(100.0, 100.0, 5.0).seed(1).build().unwrap();
    /// s.step_points(3);
    /// assert_eq!(s.parents()[0], poisson_tree::NO_PARENT);
    /// assert!(s.parents()[1..].iter().all(|&p| p < 3));
    /// ```
    #[must_use]
    pub fn parents(&self) -> &[u32] {
        &self.parents
    }

    /// Group of each point (a seed's, inherited by its descendants).
    ///
    /// ```
    /// # let mut s = poisson_tree::Options::new(100.0, 100.0, 5.0).seed(1).build().unwrap();
    /// s.add_seed(50.0, 50.0, 6).unwrap();
    /// s.step_points(10);
    /// assert!(s.groups().iter().all(|&g| g == 6));
    /// ```
    #[must_use]
    pub fn groups(&self) -> &[u32] {
        &self.groups
    }

    /// The active list, in its internal order (retiring swaps the last entry into the gap).
    ///
    /// ```
    /// # let mut s = poisson_tree::Options::new(100.0, 100.0, 5.0).seed(1).build().unwrap();
    /// s.add_seed(50.0, 50.0, 0).unwrap();
    /// assert_eq!(s.active(), &[0]);
    /// s.fill();
    /// assert!(s.active().is_empty());
    /// ```
    #[must_use]
    pub fn active(&self) -> &[u32] {
        self.frontier.active()
    }

    /// Point `i`, or `None` past the end.
    ///
    /// ```
    /// # let mut s = poisson_tree::Options::new(100.0, 100.0, 2.0).seed(1).build().unwrap();
    /// s.add_seed(1.0, 2.0, 9).unwrap();
    /// let p = s.point(0).unwrap();
    /// assert_eq!((p.x, p.y, p.parent, p.group), (1.0, 2.0, None, 9));
    /// assert!(s.point(1).is_none());
    /// ```
    #[must_use]
    pub fn point(&self, i: usize) -> Option<Point> {
        let parent = *self.parents.get(i)?;
        Some(Point {
            index: i as u32,
            x: self.positions[2 * i],
            y: self.positions[2 * i + 1],
            parent: (parent != NO_PARENT).then_some(parent),
            group: self.groups[i],
        })
    }

    /// Number of points.
    ///
    /// ```
    /// # let mut s = poisson_tree::Options::new(100.0, 100.0, 5.0).seed(1).build().unwrap();
    /// assert_eq!(s.len(), 0);
    /// s.step_points(4);
    /// assert_eq!(s.len(), 4);
    /// ```
    #[must_use]
    pub fn len(&self) -> usize {
        self.parents.len()
    }

    /// No points yet.
    ///
    /// ```
    /// # let mut s = poisson_tree::Options::new(100.0, 100.0, 5.0).seed(1).build().unwrap();
    /// assert!(s.is_empty());
    /// s.step();
    /// assert!(!s.is_empty());
    /// ```
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.parents.is_empty()
    }

    /// Nothing is active and there are points: [`step`](Sampler::step) returns [`Step::Done`].
    ///
    /// ```
    /// # let mut s = poisson_tree::Options::new(100.0, 100.0, 5.0).seed(1).build().unwrap();
    /// assert!(!s.is_done()); // empty: the first step seeds
    /// s.fill();
    /// assert!(s.is_done());
    /// ```
    #[must_use]
    pub fn is_done(&self) -> bool {
        self.frontier.active().is_empty()
            && !self.positions.is_empty()
            // With the gap-filling pass, once it has visited every point and the corners.
            && (!self.gap_pass() || self.gaps.over(self.len()))
    }

    /// Whether the set is made maximal ([`Options::maximal`]): the gap-filling pass runs once
    /// Bridson is done.
    #[must_use]
    pub fn maximal(&self) -> bool {
        self.maximal
    }

    /// The points within `sqrt(max_d2)` of `(x, y)` but the one at it, into `near` (the dense
    /// scheme's gather: `f32` offsets from `(x, y)` in cells).
    pub(crate) fn gather(&self, x: f64, y: f64, max_d2: f64, near: &mut crate::grid::Near) {
        self.grid.gather7(x, y, max_d2, near);
    }

    /// Steps that accepted or retired since construction or [`reset`](Sampler::reset).
    ///
    /// ```
    /// # let mut s = poisson_tree::Options::new(100.0, 100.0, 5.0).seed(1).build().unwrap();
    /// s.add_seed(50.0, 50.0, 0).unwrap();
    /// s.fill();
    /// assert_eq!(s.iterations(), 2 * s.len() as u64 - 1);
    /// ```
    #[must_use]
    pub fn iterations(&self) -> u64 {
        self.iterations
    }

    /// Domain width.
    ///
    /// ```
    /// # let s = poisson_tree::Options::new(100.0, 60.0, 5.0).build().unwrap();
    /// assert_eq!(s.width(), 100.0);
    /// ```
    #[must_use]
    pub fn width(&self) -> f64 {
        self.width
    }

    /// Domain height.
    ///
    /// ```
    /// # let s = poisson_tree::Options::new(100.0, 60.0, 5.0).build().unwrap();
    /// assert_eq!(s.height(), 60.0);
    /// ```
    #[must_use]
    pub fn height(&self) -> f64 {
        self.height
    }

    /// Minimum distance between points.
    ///
    /// ```
    /// # let s = poisson_tree::Options::new(100.0, 60.0, 5.0).build().unwrap();
    /// assert_eq!(s.radius(), 5.0);
    /// ```
    #[must_use]
    pub fn radius(&self) -> f64 {
        self.radius
    }

    /// Candidates per active point (`k`).
    ///
    /// ```
    /// # let s = poisson_tree::Options::new(100.0, 60.0, 5.0).tries(12).build().unwrap();
    /// assert_eq!(s.tries(), 12);
    /// ```
    #[must_use]
    pub fn tries(&self) -> u32 {
        self.tries
    }

    /// The candidate scheme.
    ///
    /// ```
    /// # let s = poisson_tree::Options::new(100.0, 60.0, 5.0).build().unwrap();
    /// assert_eq!(s.scheme(), poisson_tree::Scheme::Classic);
    /// ```
    #[must_use]
    pub fn scheme(&self) -> Scheme {
        self.scheme
    }

    /// Whether crossing edges are rejected (always `false` for the dense scheme, which cannot
    /// cross).
    ///
    /// ```
    /// # let s = poisson_tree::Options::new(100.0, 60.0, 5.0).build().unwrap();
    /// assert!(!s.non_crossing());
    /// ```
    #[must_use]
    pub fn non_crossing(&self) -> bool {
        self.non_crossing
    }

    /// Side of a grid cell: `radius / √2`, shrunk by a relative 1e-12 so that two points in one
    /// cell are always closer than `radius`.
    ///
    /// ```
    /// # let s = poisson_tree::Options::new(100.0, 50.0, 2.0).seed(1).build().unwrap();
    /// assert!((s.cell_size() - 2.0 / 2f64.sqrt()).abs() < 1e-9);
    /// assert_eq!(s.grid_size(), (71, 36));
    /// ```
    #[must_use]
    pub fn cell_size(&self) -> f64 {
        self.grid.cell_size()
    }

    /// Grid columns and rows (without padding).
    #[must_use]
    pub fn grid_size(&self) -> (usize, usize) {
        (self.grid.cols(), self.grid.rows())
    }

    /// Column and row of the grid cell holding `(x, y)`, or `None` out of bounds.
    ///
    /// ```
    /// # let s = poisson_tree::Options::new(100.0, 50.0, 2.0).seed(1).build().unwrap();
    /// assert_eq!(s.cell_of(0.0, 0.0), Some((0, 0)));
    /// assert_eq!(s.cell_of(100.0, 0.0), None);
    /// ```
    #[must_use]
    pub fn cell_of(&self, x: f64, y: f64) -> Option<(usize, usize)> {
        self.in_bounds(x, y).then(|| self.grid.cell_of(x, y))
    }

    /// The point nearest to `(x, y)` (any position; ties go to the lower index), found through
    /// the grid by searching rings of cells outward. `None` when there are no points.
    ///
    /// ```
    /// # let mut s = poisson_tree::Options::new(100.0, 100.0, 2.0).seed(1).build().unwrap();
    /// assert_eq!(s.nearest(5.0, 5.0), None);
    /// s.add_seed(10.0, 10.0, 0).unwrap();
    /// s.add_seed(90.0, 90.0, 0).unwrap();
    /// assert_eq!(s.nearest(20.0, 30.0), Some(0));
    /// assert_eq!(s.nearest(1e9, 1e9), Some(1));
    /// ```
    #[must_use]
    pub fn nearest(&self, x: f64, y: f64) -> Option<u32> {
        self.grid.nearest(x, y, &self.positions)
    }

    /// Bytes held by the grid and the point arrays (their capacity), the memory that scales with
    /// the canvas: all of it taken when the sampler is built (12 bytes a cell, 13 to 15 in a
    /// grid of over 2¹⁹ cells, which is banded: src/grid.rs; and 28 a point,
    /// 44 dense, for the most points the domain can hold), so it never changes. Bounded by the
    /// grid cap: see [`MAX_CELLS`](crate::MAX_CELLS).
    ///
    /// ```
    /// # let mut s = poisson_tree::Options::new(100.0, 100.0, 5.0).seed(1).build().unwrap();
    /// let built = s.memory_bytes();
    /// s.fill();
    /// assert_eq!(s.memory_bytes(), built);
    /// let (cols, rows) = s.grid_size();
    /// assert!(built < 12 * (cols + 6) * (rows + 6) + 28 * cols * rows);
    /// ```
    #[must_use]
    pub fn memory_bytes(&self) -> usize {
        self.grid.bytes()
            + self.positions.capacity() * 8
            + (self.parents.capacity() + self.groups.capacity()) * 4
            + self.frontier.bytes()
    }

    /// On a torus (`on`), `(x, y)` brought into the domain from at most one period outside it;
    /// otherwise as it is.
    #[inline]
    fn wrapped(&self, x: f64, y: f64, on: bool) -> (f64, f64) {
        if on { self.folded(x, y) } else { (x, y) }
    }

    /// [`wrapped`](Sampler::wrapped)'s work, out of line: seam steps are few.
    #[inline(never)]
    fn folded(&self, x: f64, y: f64) -> (f64, f64) {
        (fold(x, self.width), fold(y, self.height))
    }

    /// A seam step's test: a point closer than `r` to `(x, y)` (up to one period outside the
    /// domain) directly or across an edge.
    #[cold]
    #[inline(never)]
    fn seam_blocked(&self, x: f64, y: f64) -> bool {
        let (x, y) = self.folded(x, y);
        self.conflict(x, y, EMPTY).is_some()
    }

    /// The lowest-indexed point below `end` closer than `r` to `(x, y)` (in bounds): across
    /// the edges too on a torus. The exact, cold test: seeds, the trace, seam steps.
    fn conflict(&self, x: f64, y: f64, end: u32) -> Option<u32> {
        if self.torus() {
            let side = (self.width, self.height);
            self.grid
                .conflict_wrapped((x, y), side, self.r2, &self.positions, end)
        } else {
            self.grid
                .conflict_before(x, y, self.r2, &self.positions, end)
        }
    }

    /// `maximal`, known false at compile time without the feature, so a build without it (the
    /// npm wasm but `poisson-tree/variable`'s) links none of the pass (1.3 KB gzipped).
    #[inline(always)]
    fn gap_pass(&self) -> bool {
        cfg!(feature = "maximal") && self.maximal
    }

    /// `wrap`, known false at compile time without the feature, so no torus code is built.
    #[inline(always)]
    fn torus(&self) -> bool {
        cfg!(feature = "wrap") && self.wrap
    }

    /// Whether the domain is a torus ([`Options::wrap`]).
    ///
    /// ```
    /// let s = poisson_tree::Options::new(40.0, 40.0, 2.0).wrap(true).build().unwrap();
    /// assert!(s.wrap() && !s.non_crossing());
    /// ```
    #[must_use]
    pub fn wrap(&self) -> bool {
        self.wrap
    }

    #[inline]
    fn in_bounds(&self, x: f64, y: f64) -> bool {
        // Written so that NaN fails every comparison and lands out of bounds.
        x >= 0.0 && x < self.width && y >= 0.0 && y < self.height
    }

    #[inline]
    fn xy(&self, i: u32) -> (f64, f64) {
        (
            self.positions[2 * i as usize],
            self.positions[2 * i as usize + 1],
        )
    }

    /// Append a point and make it active; `heading` is the dense scheme's start direction
    /// (`(0, 0)`: a random one at its first pick).
    fn push(&mut self, x: f64, y: f64, parent: u32, group: u32, heading: (f64, f64)) -> Point {
        let p = self.store(x, y, parent, group);
        self.frontier.add(p.index, heading);
        p
    }

    /// A new point, not active (the gap pass's seeds).
    fn store(&mut self, x: f64, y: f64, parent: u32, group: u32) -> Point {
        let index = self.parents.len() as u32;
        self.positions.extend_from_slice(&[x, y]);
        self.parents.push(parent);
        self.groups.push(group);
        self.grid.insert(x, y, index);
        Point {
            index,
            x,
            y,
            parent: (parent != NO_PARENT).then_some(parent),
            group,
        }
    }

    /// The child end of an existing edge that the edge `p → c` would properly cross.
    ///
    /// A crossing point X lies on `p → c`, within `|pc|/2 < r` of its midpoint m, and within
    /// `|ab| < 2r` of the child b of the crossed edge `a → b`; so b is within `3r` of m, at most
    /// 5 cells (`3r / (r/√2) = 4.24`, plus the cell m sits in) from m's cell.
    fn crossing(&self, px: f64, py: f64, cx: f64, cy: f64) -> Option<u32> {
        let (mx, my) = ((px + cx) * 0.5, (py + cy) * 0.5);
        self.grid.find_near(mx, my, 5, |b| {
            let a = self.parents[b as usize];
            if a == NO_PARENT {
                return false;
            }
            let (ax, ay) = self.xy(a);
            let (bx, by) = self.xy(b);
            crate::geometry::segments_cross((px, py), (cx, cy), (ax, ay), (bx, by))
        })
    }
}

/// Yields each accepted point, stepping as needed; ends when the sampler is done.
///
/// ```
/// use poisson_tree::Options;
/// let s = Options::new(50.0, 50.0, 3.0).seed(2).build().unwrap();
/// let points: Vec<_> = s.take(10).collect();
/// assert_eq!(points.len(), 10);
/// assert!(points.iter().all(|p| p.index < 10));
/// ```
impl Iterator for Sampler {
    type Item = Point;

    fn next(&mut self) -> Option<Point> {
        next_point(|| self.step())
    }
}
