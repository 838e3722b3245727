//! What one step did, candidate by candidate, for the step-by-step explainer.
//!
//! [`Sampler::step_traced`](crate::Sampler::step_traced) is generic over a [`Tracer`]; the plain
//! [`Sampler::step`](crate::Sampler::step) passes [`NoTrace`], whose empty methods inline away,
//! so tracing costs nothing when unused.

use alloc::vec::Vec;

/// What happened to one candidate.
///
/// ```
/// use poisson_tree::{Options, Outcome, Trace};
/// let mut s = Options::new(100.0, 100.0, 5.0).seed(3).build().unwrap();
/// s.add_seed(50.0, 50.0, 0).unwrap();
/// let mut t = Trace::default();
/// s.step_traced(&mut t);
/// assert!(t.tried.iter().all(|c| matches!(c.outcome, Outcome::Accepted | Outcome::OutOfBounds | Outcome::TooClose(_))));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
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
///
/// ```
/// use poisson_tree::{Options, Trace};
/// let mut s = Options::new(100.0, 100.0, 5.0).seed(3).build().unwrap();
/// s.add_seed(50.0, 50.0, 0).unwrap();
/// let mut t = Trace::default();
/// s.step_traced(&mut t);
/// let c = t.tried[0];
/// assert!(((c.x - 50.0).hypot(c.y - 50.0) - 7.5).abs() <= 2.5);
/// ```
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
///
/// ```
/// use poisson_tree::{Options, Outcome, Tracer};
/// struct Count(usize);
/// impl Tracer for Count {
///     const DETAIL: bool = false; // skip the look-up of which point rejected a candidate
///     fn begin(&mut self, _: Option<u32>) {}
///     fn tried(&mut self, _: f64, _: f64, _: Outcome) { self.0 += 1; }
/// }
/// let mut s = Options::new(50.0, 50.0, 5.0).seed(1).build().unwrap();
/// let mut c = Count(0);
/// while s.step_traced(&mut c) != poisson_tree::Step::Done {}
/// assert!(c.0 >= s.len() * 30);
/// ```
pub trait Tracer {
    /// Whether this tracer wants the index of the point that rejected a candidate. Finding it
    /// takes a second, slower look at the grid, so the no-op tracer says no; a tracer that says
    /// no still sees every candidate, with `Outcome::TooClose(NO_PARENT)`.
    const DETAIL: bool = true;
    /// A step starts; `active` is the active point it picked (`None` when it places the
    /// automatic first seed).
    fn begin(&mut self, active: Option<u32>);
    /// A candidate was tried.
    fn tried(&mut self, x: f64, y: f64, outcome: Outcome);
}

/// The tracer that records nothing.
///
/// ```
/// use poisson_tree::{NoTrace, Options};
/// let mut a = Options::new(50.0, 50.0, 5.0).seed(1).build().unwrap();
/// let mut b = a.clone();
/// for _ in 0..20 {
///     assert_eq!(a.step_traced(&mut NoTrace), b.step()); // `step` is exactly this
/// }
/// ```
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
///     _ => unreachable!(),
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
