//! The one step, for every neighbourhood, and the state it drives.
//!
//! [`Driver::step`] is Bridson's step once: the first seed, the frontier's pick and retire, the
//! classic and dense candidates, the accept. It asks the neighbourhood (src/neighbourhood/)
//! only what differs between one radius and a radius field: the radius a point keeps, "is this
//! candidate free, and where does it go" ([`Neighbourhood::fits`]), and, once nothing is
//! active, its gap pass. Generic over the neighbourhood and monomorphised: no per-candidate
//! dynamic call.
//!
//! The trace is one strategy for every neighbourhood: the step runs untraced, then
//! [`Driver::traced`] replays its candidates from the generator state and heading saved where
//! they began, each with the outcome of the neighbourhood's exact test against the points
//! placed before the step ([`Neighbourhood::exact`]). So the step has one routine, and tracing
//! costs its hot loop nothing.

use crate::candidates::{Compass, Gen, Rotation, Scheme};
use crate::coords::Coords;
use crate::domain::Domain;
use crate::frontier::{Frontier, Heading};
use crate::neighbourhood::Neighbourhood;
use crate::options::Options;
use crate::points::Points;
use crate::scheme::{classic, dense};
#[cfg(feature = "shape")]
use crate::shape::Region;
use crate::shape::Shape;
use crate::step::{Gap, NO_PARENT, Step};
use crate::trace::{Outcome, Tracer};

/// What a sampler holds: the domain, the settings, the point store, the frontier, the
/// generator, and the neighbourhood (one struct, so that the step reaches all of it from one
/// pointer: split in two, the step held two base pointers and spilled registers; docs/
/// performance.md, Speed of the shared core).
/// `repr(C)`, in this order: what the step reads most comes first, at the shortest offsets in
/// the `.wasm`'s loads (a smaller `.wasm`, the same speed: docs/performance.md, Size).
#[derive(Clone)]
#[repr(C)]
pub(crate) struct Driver<N> {
    pub(crate) rng: Gen,
    /// Direction table for candidates (4 KiB).
    pub(crate) compass: Compass,
    pub(crate) points: Points,
    /// The active list and the dense headings (frontier.rs).
    pub(crate) frontier: Frontier,
    pub(crate) iterations: u64,
    pub(crate) tries: u32,
    pub(crate) scheme: Scheme,
    /// The dense scheme's ε: candidates sit `r(1 + ε)` out (`Options::dense_epsilon`).
    pub(crate) epsilon: f64,
    /// The dense scheme's turn from one candidate to the next.
    pub(crate) rotation: Rotation,
    /// The grid and what else the neighbourhood keeps (src/neighbourhood/).
    pub(crate) nb: N,
    pub(crate) domain: Domain,
    /// Which pieces of the shape have points (src/shape.rs), when the domain has one.
    #[cfg(feature = "shape")]
    pub(crate) pieces: Pieces,
}

/// The shape's pieces as the automatic seeds reach them: each piece without a point gets a seed
/// once nothing is active, if the sampler began with the automatic first seed (no caller's).
#[cfg(feature = "shape")]
#[derive(Clone, Default)]
pub(crate) struct Pieces {
    /// Whether the automatic seeds are on: the first step found the sampler empty.
    auto: bool,
    /// Per piece: a point lies in it.
    reached: alloc::vec::Vec<bool>,
    /// Points looked at so far (their pieces marked).
    scanned: usize,
    /// The next piece to look at (past the pieces: the next polygon, piece count on).
    next: usize,
}

#[cfg(feature = "shape")]
impl Pieces {
    fn clear(&mut self) {
        self.auto = false;
        self.reached.fill(false);
        self.scanned = 0;
        self.next = 0;
    }
}

/// Spots tried in a piece for its seed before it is left to the growth around it.
#[cfg(feature = "shape")]
const PIECE_TRIES: u32 = 32;

/// The most pieces and polygons one step tries for a seed (a step's work stays bounded in a
/// shape of a great many: the rest in the steps after, each `Step::Swept` until one takes).
#[cfg(feature = "shape")]
const PIECES_A_STEP: usize = 64;

/// The point a driver's steps report: [`Point`] in the plane, `PointD` in `D` dimensions.
pub(crate) type Pt<N> = <<N as Neighbourhood>::P as Coords>::Point;

/// Where a step's candidates began, saved for the replay.
struct Start {
    rng: Gen,
    parent: u32,
    heading: Heading,
}

impl<N: Neighbourhood> Driver<N> {
    /// Whether a shape can be laid over the domain: in the plane (`shapes`). Known at compile
    /// time, so a driver in other dimensions carries none of the shapes' seeding.
    const SHAPED: bool = N::P::D == 2;

    /// The state for checked options `o`, with room for `most` points.
    #[cfg_attr(pt_size, optimize(size))]
    pub(crate) fn new(o: &Options, most: usize, look_ahead: bool, rng: Gen, nb: N) -> Self {
        let dense = o.scheme == Scheme::Dense;
        Driver {
            domain: o.domain(),
            tries: o.tries,
            scheme: o.scheme,
            rotation: dense::rotation(o.tries, o.dense_epsilon),
            epsilon: o.dense_epsilon,
            compass: Compass::new(),
            points: Points::with_capacity(most, N::P::D),
            frontier: Frontier::with_capacity(most, dense && N::WALKS, look_ahead),
            iterations: 0,
            rng,
            nb,
            #[cfg(feature = "shape")]
            pieces: Pieces::default(),
        }
    }

    /// Lay `shape` over the domain (an empty sampler's: the build's last part). Refused on a
    /// torus (it has no outline), and for a closure's shape with the gap pass (whose outline
    /// it cannot follow: `maximal`).
    pub(crate) fn shape(&mut self, shape: &Shape) -> Result<(), crate::error::Error> {
        self.shapes(shape.is_fn())?;
        #[cfg(feature = "shape")]
        self.lay(Region::new(
            shape,
            self.domain.width,
            self.domain.height,
            self.nb.radius(),
            self.nb.max_radius(),
        )?)?;
        Ok(())
    }

    /// Whether this sampler takes a shape (a closure's, `is_fn`): in the plane, not on a torus,
    /// nor a closure's with the gap pass.
    fn shapes(&self, is_fn: bool) -> Result<(), crate::error::Error> {
        if !cfg!(feature = "shape")
            || !Self::SHAPED
            || self.domain.torus()
            || (is_fn && self.nb.maximal())
        {
            return Err(crate::error::Error::ShapeUnsupported);
        }
        Ok(())
    }

    /// `shape` for a mask of `cols × rows` bytes, borrowed (the wasm binding's, which JS wrote:
    /// laid out where they are, with no copy).
    #[cfg(all(feature = "shape", target_arch = "wasm32"))]
    pub(crate) fn mask(
        &mut self,
        (cols, rows): (usize, usize),
        data: &[u8],
        threshold: u8,
    ) -> Result<(), crate::error::Error> {
        self.shapes(false)?;
        let wh = (self.domain.width, self.domain.height);
        self.lay(Region::mask(
            cols,
            rows,
            data,
            threshold,
            wh,
            self.nb.max_radius(),
        )?)
    }

    /// Whether a step has nothing left to grow or seed before the gap pass: no point active,
    /// and in a shape that seeds itself every piece and polygon tried (so a shape with no room
    /// at all is done with no point); elsewhere, some point placed.
    pub(crate) fn grown(&self) -> bool {
        if !self.frontier.active().is_empty() {
            return false;
        }
        #[cfg(feature = "shape")]
        if self.pieces.auto {
            return self
                .domain
                .shape()
                .is_none_or(|g| self.pieces.next >= g.pieces_len() + g.polygons_len());
        }
        self.points.len() > 0
    }

    /// Lay a region (a shape laid out) over the domain.
    #[cfg(feature = "shape")]
    #[cfg_attr(pt_size, optimize(size))]
    pub(crate) fn lay(&mut self, region: Region) -> Result<(), crate::error::Error> {
        let mut reached = alloc::vec::Vec::new();
        reached
            .try_reserve_exact(region.pieces_len())
            .map_err(|_| crate::error::Error::OutOfMemory(region.pieces_len()))?;
        reached.resize(region.pieces_len(), false);
        self.pieces.reached = reached;
        self.domain.region = Some(alloc::boxed::Box::new(region));
        Ok(())
    }

    /// The bytes [`new`](Driver::new) allocates for `most` points, one entry an allocation
    /// (for `memory::reserve`).
    pub(crate) fn bytes_for(most: usize, dense: bool) -> [usize; 6] {
        let [positions, parents, groups] = Points::bytes_for(most, N::P::D);
        let [active, headings] = Frontier::bytes_for(most, dense && N::WALKS);
        [positions, parents, groups, active, headings, Compass::BYTES]
    }

    /// Bytes held (capacity).
    pub(crate) fn bytes(&self) -> usize {
        #[cfg(feature = "shape")]
        let shape = self
            .domain
            .shape()
            .map_or(0, |g| g.bytes() + self.pieces.reached.capacity());
        #[cfg(not(feature = "shape"))]
        let shape = 0;
        self.points.bytes() + self.frontier.bytes() + Compass::BYTES + self.nb.bytes() + shape
    }

    /// Forget every point; the generator goes on.
    pub(crate) fn reset(&mut self) {
        self.nb.clear();
        self.points.clear();
        self.frontier.clear();
        self.iterations = 0;
        #[cfg(feature = "shape")]
        self.pieces.clear();
    }

    /// Append a point with radius `r` and make it active; `heading` is the dense scheme's start
    /// direction (`(0, 0)`: a random one at its first pick). Out of line: the step's call sites
    /// and the seeds share one copy (the `.wasm` size; as fast).
    #[inline(never)]
    pub(crate) fn push(
        &mut self,
        (at, r): (N::P, f64),
        parent: u32,
        group: u32,
        heading: (f64, f64),
    ) -> Pt<N> {
        let index = self.store((at, r), parent, group);
        self.frontier.add(index, heading);
        at.point(index, parent, group)
    }

    /// A new point, not active; its index.
    #[inline]
    fn store(&mut self, (at, r): (N::P, f64), parent: u32, group: u32) -> u32 {
        let index = self.points.len() as u32;
        self.points.push(at, parent, group);
        self.nb.insert(at, r, index);
        index
    }

    /// The step, untraced.
    #[inline]
    pub(crate) fn step(&mut self) -> Step<Pt<N>> {
        self.step_from(None)
    }

    /// The step. `start`, when given, receives the state its candidates begin from.
    #[inline(never)]
    fn step_from(&mut self, start: Option<&mut Start>) -> Step<Pt<N>> {
        // A shape's pieces are seeded one a step from the first on, before any growth, so that
        // every letter of a word grows at once (seeded as each growth stopped, they filled one
        // after another).
        #[cfg(feature = "shape")]
        if Self::SHAPED && self.pieces.auto && self.pieces.next < self.pieces.reached.len() {
            if let Some(step) = self.seed_piece(false) {
                return step;
            }
        }
        if self.frontier.active().is_empty() {
            return if self.points.len() == 0 {
                self.first_seed()
            } else {
                self.gap()
            };
        }
        self.iterations += 1;
        let pick = self.frontier.pick(&mut self.rng);
        if let Some(q) = self.frontier.early(pick) {
            self.nb.early(&self.points, q);
        }
        let parent = self.frontier.point(pick.slot);
        if let Some(start) = start {
            start.rng = self.rng.clone();
            start.parent = parent;
            if self.scheme == Scheme::Dense {
                start.heading = self.frontier.heading(pick.slot);
            }
        }
        let p: N::P = self.points.at(parent);
        let r = self.nb.radius_of(parent);
        // A shape's test comes first: outside it, a candidate costs no look at the grid.
        // None where every candidate is inside (the point is deep in the shape: src/shape.rs).
        let region = self.domain.shape().filter(|g| !g.deep(p.plane(), r));
        let outside = |o: N::P| {
            region.is_some_and(|g| {
                let (x, y) = p.add(o).plane();
                !g.contains(x, y)
            })
        };
        // A loop for each scheme, each asking `fits` of its candidates; the accept after both,
        // once (with the push inside the loops, the `.wasm` was larger).
        let found = match self.scheme {
            Scheme::Classic => {
                let probe = self.nb.probe(&self.points, &self.domain, p, None);
                let mut c = classic::Candidates::new(self.tries);
                loop {
                    let Some(o) = c.next(&self.compass, &mut self.rng, r) else {
                        break None;
                    };
                    if outside(o) {
                        continue;
                    }
                    if let Some(at) =
                        self.nb
                            .fits::<false>(&probe, &self.points, &self.domain, p, o)
                    {
                        break Some((at, (0.0, 0.0)));
                    }
                }
            }
            Scheme::Dense if N::WALKS => {
                // The walk round the point (scheme/dense.rs).
                let h = self.frontier.heading(pick.slot);
                let mut walk = dense::Walk::start(
                    &self.compass,
                    &mut self.rng,
                    h,
                    r,
                    self.tries,
                    self.epsilon,
                );
                let left = self.tries.saturating_sub(h.spent);
                let probe =
                    self.nb
                        .probe(&self.points, &self.domain, p, Some((left, walk.behind())));
                loop {
                    let Some(o) = walk.current() else {
                        break None;
                    };
                    let o = N::P::from_plane(o);
                    if outside(o) {
                        walk.miss(&self.rotation);
                        continue;
                    }
                    if let Some(at) = self
                        .nb
                        .fits::<true>(&probe, &self.points, &self.domain, p, o)
                    {
                        let next = walk.accepted(&self.compass, &mut self.rng);
                        self.frontier.set_heading(pick.slot, next);
                        break Some((at, walk.u));
                    }
                    walk.miss(&self.rotation);
                }
            }
            Scheme::Dense => {
                // A sphere's candidates, afresh each pick (src/coords.rs).
                let probe = self.nb.probe(&self.points, &self.domain, p, None);
                let d = r * (1.0 + self.epsilon);
                let mut sphere = N::P::sphere(&self.compass, &mut self.rng, self.tries, d);
                loop {
                    let Some(o) = N::P::on_sphere(&mut sphere, &self.compass, &mut self.rng) else {
                        break None;
                    };
                    if let Some(at) =
                        self.nb
                            .fits::<false>(&probe, &self.points, &self.domain, p, o)
                    {
                        break Some((at, (0.0, 0.0)));
                    }
                }
            }
        };
        let Some((at, heading)) = found else {
            self.frontier.retire(pick);
            return Step::Retired(parent);
        };
        self.frontier.grew(pick);
        let group = self.points.groups[parent as usize];
        Step::Accepted(self.push(at, parent, group, heading))
    }

    /// The first point of an empty sampler: uniform over the domain, group 0; in a shape, a
    /// seed in its first piece, the others' to come as the growth stops (`seed_piece`).
    fn first_seed(&mut self) -> Step<Pt<N>> {
        #[cfg(feature = "shape")]
        if Self::SHAPED && self.domain.shape().is_some() {
            self.pieces.auto = true;
            // No spot of the pieces took a seed: the gap pass's, if any (maximal finds one).
            return match self.seed_piece(false) {
                Some(step) => step,
                None => self.gap(),
            };
        }
        let at = self.nb.uniform(&self.domain, &mut self.rng);
        self.iterations += 1;
        let r = self.nb.radius_at(at);
        Step::Accepted(self.push((at, r), NO_PARENT, 0, (0.0, 0.0)))
    }

    /// A seed in the next piece of the shape that no point reached yet, if any will take one;
    /// with `polygons` (once the growth stopped), then in each polygon in turn while one fits.
    /// A piece is cells, and two polygons closer than a cell share one, so the growth of one
    /// may never reach the other (it jumps a gap narrower than `r` only by chance): each
    /// polygon gets a second chance, and is left after [`PIECE_TRIES`] misses in a row. At
    /// most [`PIECES_A_STEP`] pieces and polygons a call: `Swept` when they gave no seed and
    /// more are left.
    #[cfg(feature = "shape")]
    #[cfg_attr(pt_size, optimize(size))]
    fn seed_piece(&mut self, polygons: bool) -> Option<Step<Pt<N>>> {
        let g = self.domain.shape()?;
        let n = g.pieces_len();
        let end = if polygons { n + g.polygons_len() } else { n };
        let pieces = &mut self.pieces;
        while pieces.scanned < self.points.len() {
            let (x, y) = self.points.at::<N::P>(pieces.scanned as u32).plane();
            if let Some(reached) = pieces.reached.get_mut(g.piece_of(x, y) as usize) {
                *reached = true;
            }
            pieces.scanned += 1;
        }
        let mut budget = PIECES_A_STEP;
        while pieces.next < end {
            let k = pieces.next;
            if k < n && pieces.reached[k] {
                pieces.next += 1;
                continue;
            }
            if budget == 0 {
                self.iterations += 1;
                return Some(Step::Swept);
            }
            budget -= 1;
            // A piece is tried once; a polygon again after each seed it takes, until it takes none.
            if k < n {
                pieces.next += 1;
            }
            for _ in 0..PIECE_TRIES {
                let t = crate::candidates::unit(&mut self.rng);
                let uv = (
                    crate::candidates::unit(&mut self.rng),
                    crate::candidates::unit(&mut self.rng),
                );
                let (x, y) = if k < n {
                    g.spot(k, t, uv)
                } else {
                    g.polygon_spot(k - n, t, uv)
                };
                let at = N::P::from_plane((x, y));
                if let Ok(r) = self.nb.admits(&self.points, &self.domain, at) {
                    self.iterations += 1;
                    return Some(Step::Accepted(self.push((at, r), NO_PARENT, 0, (0.0, 0.0))));
                }
            }
            if k >= n {
                pieces.next += 1;
            }
        }
        None
    }

    /// A step with nothing active: a seed for a piece of the shape no point reached, or for a
    /// polygon of it with room left, else the neighbourhood's gap pass, if it has one.
    fn gap(&mut self) -> Step<Pt<N>> {
        #[cfg(feature = "shape")]
        if Self::SHAPED && self.pieces.auto {
            if let Some(step) = self.seed_piece(true) {
                return step;
            }
        }
        if !self.nb.gap_pass() {
            return Step::Done;
        }
        self.iterations += 1;
        match self.nb.gap(&self.points, &self.domain, &mut self.rng) {
            Gap::Seed(at, true) => Step::Accepted(self.push(at, NO_PARENT, 0, (0.0, 0.0))),
            Gap::Seed(at, false) => {
                let index = self.store(at, NO_PARENT, 0);
                Step::Accepted(at.0.point(index, NO_PARENT, 0))
            }
            Gap::Swept => Step::Swept,
            Gap::Done => Step::Done,
        }
    }
}

/// The trace, the plane's: its candidates are reported as `(x, y)`.
impl<N: Neighbourhood<P = (f64, f64)>> Driver<N> {
    /// The step, reported to `tracer`: run, then replayed (module docs).
    pub(crate) fn traced<T: Tracer>(&mut self, tracer: &mut T) -> Step {
        let mut start = Start {
            rng: self.rng.clone(),
            parent: NO_PARENT,
            heading: Heading::new((0.0, 0.0)),
        };
        let step = self.step_from(Some(&mut start));
        self.replay(&start, step, tracer);
        step
    }

    /// Report the step just taken to `tracer`: regenerate its candidates from `start` and give
    /// each the outcome of the exact test. The state is the one after the step, which differs
    /// only by the accepted point: the replay stops at it (same arithmetic, same position), the
    /// exact test leaves it out (`end`), and its edge shares the parent with every candidate's,
    /// so none properly crosses it. An earlier candidate may well be within `r` of it, but was
    /// rejected for another reason (a crossing), which is the one to report.
    fn replay<T: Tracer>(&self, start: &Start, step: Step, tracer: &mut T) {
        let accepted = match step {
            Step::Done | Step::Swept => return,
            // The first seed, or a gap pass's: no candidates, one spot.
            Step::Accepted(p) if p.is_seed() => {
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
        let end = match step {
            Step::Accepted(p) => p.index,
            _ => self.points.len() as u32,
        };
        let torus = self.domain.torus();
        let mut report = |(ox, oy): (f64, f64)| {
            let (x, y) = (px + ox, py + oy);
            // As the step saw it: on a torus, brought into the domain.
            let (x, y) = self.domain.wrapped(x, y, torus);
            if accepted == Some((x, y)) {
                tracer.tried(x, y, Outcome::Accepted);
                return true;
            }
            let outcome = if !self.domain.inside(x, y) {
                Outcome::OutOfBounds
            } else {
                match self
                    .nb
                    .exact(&self.points, &self.domain, (x, y), end, Some((px, py)))
                {
                    Outcome::TooClose(_) if !T::DETAIL => Outcome::TooClose(NO_PARENT),
                    // Accepted is unreachable: the step accepts the first candidate that fits.
                    o => o,
                }
            };
            tracer.tried(x, y, outcome);
            false
        };
        // The same generators the step drove, from the same state.
        let mut rng = start.rng.clone();
        let r = self.nb.radius_of(start.parent);
        match self.scheme {
            Scheme::Classic => {
                let mut c = classic::Candidates::new(self.tries);
                while let Some(o) = c.next::<(f64, f64)>(&self.compass, &mut rng, r) {
                    if report(o) {
                        return;
                    }
                }
            }
            Scheme::Dense => {
                let mut walk = dense::Walk::start(
                    &self.compass,
                    &mut rng,
                    start.heading,
                    r,
                    self.tries,
                    self.epsilon,
                );
                while let Some(o) = walk.current() {
                    if report(o) {
                        return;
                    }
                    walk.miss(&self.rotation);
                }
            }
        }
    }
}
