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

use crate::candidates::{self, Compass, Gen, Rotation, Scheme};
use crate::domain::{Domain, below};
use crate::frontier::{Frontier, Heading};
use crate::neighbourhood::Neighbourhood;
use crate::options::Options;
use crate::points::Points;
use crate::scheme::{classic, dense};
use crate::step::{Gap, NO_PARENT, Point, Step};
use crate::trace::{Outcome, Tracer};

/// What a sampler holds: the domain, the settings, the point store, the frontier, the
/// generator, and the neighbourhood (one struct, so that the step reaches all of it from one
/// pointer: split in two, the step spilled more registers, and cost 6 % more instructions).
#[derive(Clone)]
pub(crate) struct Driver<N> {
    pub(crate) domain: Domain,
    pub(crate) tries: u32,
    pub(crate) scheme: Scheme,
    /// The dense scheme's turn from one candidate to the next.
    pub(crate) rotation: Rotation,
    /// Direction table for candidates (4 KiB).
    pub(crate) compass: Compass,
    pub(crate) points: Points,
    /// The active list and the dense headings (frontier.rs).
    pub(crate) frontier: Frontier,
    pub(crate) iterations: u64,
    pub(crate) rng: Gen,
    /// The grid and what else the neighbourhood keeps (src/neighbourhood/).
    pub(crate) nb: N,
}

/// Where a step's candidates began, saved for the replay.
struct Start {
    rng: Gen,
    parent: u32,
    heading: Heading,
}

impl<N: Neighbourhood> Driver<N> {
    /// The state for checked options `o`, with room for `most` points.
    pub(crate) fn new(o: &Options, most: usize, look_ahead: bool, rng: Gen, nb: N) -> Self {
        let dense = o.scheme == Scheme::Dense;
        Driver {
            domain: o.domain(),
            tries: o.tries,
            scheme: o.scheme,
            rotation: Rotation::new(o.tries),
            compass: Compass::new(),
            points: Points::with_capacity(most),
            frontier: Frontier::with_capacity(most, dense, look_ahead),
            iterations: 0,
            rng,
            nb,
        }
    }

    /// The bytes [`new`](Driver::new) allocates for `most` points, one entry an allocation
    /// (for `memory::reserve`).
    pub(crate) fn bytes_for(most: usize, dense: bool) -> [usize; 6] {
        let [positions, parents, groups] = Points::bytes_for(most);
        let [active, headings] = Frontier::bytes_for(most, dense);
        [positions, parents, groups, active, headings, Compass::BYTES]
    }

    /// Bytes held (capacity).
    pub(crate) fn bytes(&self) -> usize {
        self.points.bytes() + self.frontier.bytes() + Compass::BYTES + self.nb.bytes()
    }

    /// Forget every point; the generator goes on.
    pub(crate) fn reset(&mut self) {
        self.nb.clear();
        self.points.clear();
        self.frontier.clear();
        self.iterations = 0;
    }

    /// Append a point with radius `r` and make it active; `heading` is the dense scheme's start
    /// direction (`(0, 0)`: a random one at its first pick). Out of line: the step's call sites
    /// and the seeds share one copy (the `.wasm` size; as fast).
    #[inline(never)]
    pub(crate) fn push(
        &mut self,
        (x, y, r): (f64, f64, f64),
        parent: u32,
        group: u32,
        heading: (f64, f64),
    ) -> Point {
        let p = self.store((x, y, r), parent, group);
        self.frontier.add(p.index, heading);
        p
    }

    /// A new point, not active.
    #[inline]
    fn store(&mut self, (x, y, r): (f64, f64, f64), parent: u32, group: u32) -> Point {
        let p = self.points.push(x, y, parent, group);
        self.nb.insert(x, y, r, p.index);
        p
    }

    /// The step, untraced.
    #[inline]
    pub(crate) fn step(&mut self) -> Step {
        self.step_from(None)
    }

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

    /// The step. `start`, when given, receives the state its candidates begin from.
    #[inline(never)]
    fn step_from(&mut self, start: Option<&mut Start>) -> Step {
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
        let p = self.points.xy(parent);
        let r = self.nb.radius_of(parent);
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
                    if let Some(at) =
                        self.nb
                            .fits::<false>(&probe, &self.points, &self.domain, p, o)
                    {
                        break Some((at, (0.0, 0.0)));
                    }
                }
            }
            Scheme::Dense => {
                // The walk round the point (scheme/dense.rs).
                let h = self.frontier.heading(pick.slot);
                let mut walk = dense::Walk::start(&self.compass, &mut self.rng, h, r, self.tries);
                let left = self.tries.saturating_sub(h.spent);
                let probe =
                    self.nb
                        .probe(&self.points, &self.domain, p, Some((left, walk.behind())));
                loop {
                    let Some(o) = walk.current() else {
                        break None;
                    };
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
        };
        let Some((at, heading)) = found else {
            self.frontier.retire(pick);
            return Step::Retired(parent);
        };
        self.frontier.grew(pick);
        let group = self.points.groups[parent as usize];
        Step::Accepted(self.push(at, parent, group, heading))
    }

    /// The first point of an empty sampler: uniform over the domain, group 0.
    fn first_seed(&mut self) -> Step {
        let (w, h) = (self.domain.width, self.domain.height);
        let x = below(candidates::unit(&mut self.rng) * w, w);
        let y = below(candidates::unit(&mut self.rng) * h, h);
        self.iterations += 1;
        let r = self.nb.radius_at(x, y);
        Step::Accepted(self.push((x, y, r), NO_PARENT, 0, (0.0, 0.0)))
    }

    /// A step with nothing active: the neighbourhood's gap pass, if it has one.
    fn gap(&mut self) -> Step {
        if !self.nb.gap_pass() {
            return Step::Done;
        }
        self.iterations += 1;
        match self.nb.gap(&self.points, &self.domain, &mut self.rng) {
            Gap::Seed(at, true) => Step::Accepted(self.push(at, NO_PARENT, 0, (0.0, 0.0))),
            Gap::Seed(at, false) => Step::Accepted(self.store(at, NO_PARENT, 0)),
            Gap::Swept => Step::Swept,
            Gap::Done => Step::Done,
        }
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
            let outcome = if !self.domain.in_bounds(x, y) {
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
                while let Some(o) = c.next(&self.compass, &mut rng, r) {
                    if report(o) {
                        return;
                    }
                }
            }
            Scheme::Dense => {
                let mut walk =
                    dense::Walk::start(&self.compass, &mut rng, start.heading, r, self.tries);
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
