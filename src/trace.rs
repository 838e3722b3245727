//! What one step did, candidate by candidate, for the step-by-step explainer.
//!
//! [`Sampler::step_traced`](crate::Sampler::step_traced) is generic over a [`Tracer`]; the plain
//! [`Sampler::step`](crate::Sampler::step) passes [`NoTrace`], whose empty methods inline away,
//! so tracing costs nothing when unused.

/// What happened to one candidate.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Outcome {
    /// It fit and became a point.
    Accepted,
    /// It fell outside `[0, width) × [0, height)`.
    OutOfBounds,
    /// It was closer than `radius` to the point with this index.
    TooClose(u32),
    /// Its edge to the parent would cross the edge that ends at the point with this index
    /// (only with [`Options::non_crossing`](crate::Options::non_crossing)).
    Crosses(u32),
}

/// One candidate tried during a step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tried {
    /// Candidate position.
    pub x: f64,
    /// Candidate position.
    pub y: f64,
    /// What became of it.
    pub outcome: Outcome,
}

/// Receives the details of a step as it runs.
pub trait Tracer {
    /// Whether this tracer wants the index of the point that rejected a candidate. Finding it
    /// takes a second, slower look at the grid, so the no-op tracer says no.
    const DETAIL: bool = true;
    /// A step starts; `active` is the active point it picked (`None` when it places the
    /// automatic first seed).
    fn begin(&mut self, active: Option<u32>);
    /// A candidate was tried.
    fn tried(&mut self, x: f64, y: f64, outcome: Outcome);
}

/// The tracer that records nothing.
#[derive(Debug, Clone, Copy, Default)]
pub struct NoTrace;

impl Tracer for NoTrace {
    const DETAIL: bool = false;
    #[inline(always)]
    fn begin(&mut self, _: Option<u32>) {}
    #[inline(always)]
    fn tried(&mut self, _: f64, _: f64, _: Outcome) {}
}

/// The record of the last traced step. Reused across steps, so it allocates only when a step
/// tries more candidates than any before.
///
/// ```
/// use poisson_tree::{Options, Outcome, Step, Trace};
/// let mut s = Options::new(100.0, 100.0, 10.0).seed(7).build().unwrap();
/// s.add_seed(50.0, 50.0, 0).unwrap();
/// let mut t = Trace::default();
/// let step = s.step_traced(&mut t);
/// assert_eq!(t.active, Some(0));
/// match step {
///     Step::Accepted(p) => assert_eq!(t.tried.last().unwrap().outcome, Outcome::Accepted),
///     Step::Retired(_) => assert_eq!(t.tried.len(), 30),
///     Step::Done => unreachable!(),
/// }
/// ```
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Trace {
    /// The active point the step picked.
    pub active: Option<u32>,
    /// Every candidate tried, in order.
    pub tried: Vec<Tried>,
}

impl Tracer for Trace {
    fn begin(&mut self, active: Option<u32>) {
        self.active = active;
        self.tried.clear();
    }
    fn tried(&mut self, x: f64, y: f64, outcome: Outcome) {
        self.tried.push(Tried { x, y, outcome });
    }
}
