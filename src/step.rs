//! What a step reports ([`Step`], [`Point`], [`NO_PARENT`]) and the loops that wrap the step:
//! the step is the primitive, and `step_points`, `step_iterations`, `fill` and the iterator are
//! these loops around it, written once for every kind of sampler.

/// A point the sampler placed.
///
/// ```
/// # let mut s = poisson_tree::Options::new(100.0, 100.0, 5.0).seed(1).build().unwrap();
/// let p = s.next().unwrap();
/// assert_eq!((p.index, p.parent), (0, poisson_tree::NO_PARENT));
/// assert!(p.is_seed());
/// assert_eq!(s.point(0), Some(p));
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Point {
    /// Its index in [`Sampler::positions`](crate::Sampler::positions) (`x` at `2·index`, `y` at `2·index + 1`).
    pub index: u32,
    /// Position.
    pub x: f64,
    /// Position.
    pub y: f64,
    /// The active point it grew from; [`NO_PARENT`] for a seed (the one convention: the same
    /// value [`Sampler::parents`](crate::Sampler::parents) holds and
    /// [`Sampler::add_point`](crate::Sampler::add_point) takes).
    pub parent: u32,
    /// Inherited from the parent; a seed's group is the one it was added with.
    pub group: u32,
}

impl Point {
    /// Whether it is a seed: placed with no parent ([`NO_PARENT`]).
    #[must_use]
    pub fn is_seed(&self) -> bool {
        self.parent == NO_PARENT
    }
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

/// What one call of [`Sampler::step`](crate::Sampler::step) did. `P` is the point it reports:
/// [`Point`] in the plane, [`PointD`](crate::PointD) in `D` dimensions.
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
pub enum Step<P = Point> {
    /// A point was placed: a candidate around an active point, or the automatic first seed.
    Accepted(P),
    /// The active point with this index failed `k` times and left the active list.
    Retired(u32),
    /// The active list is empty: nothing more fits (until a seed is added).
    Done,
    /// A gap pass looked at part of the set and found no gap yet; keep stepping. Four passes
    /// report it: the fixed radius's [`Options::maximal`](crate::Options::maximal) pass
    /// (src/maximal.rs: the vertices of the points' circles, then the corners), the variable
    /// radius's sweep (src/neighbourhood/variable.rs: one spot in every open cell, which seeds
    /// regions the growth could not cross into), its `maximal` pass after the sweep
    /// (src/neighbourhood/variable/maximal.rs: the pair rule's gaps, pixel by pixel), and a
    /// shape's seeds (src/driver.rs: its pieces and polygons that no growth reached).
    Swept,
}

/// The parent of a seed in [`Sampler::parents`](crate::Sampler::parents).
///
/// ```
/// let mut s = poisson_tree::Options::new(100.0, 100.0, 5.0).seed(1).build().unwrap();
/// s.add_seed(50.0, 50.0, 0).unwrap();
/// assert_eq!(s.parents()[0], poisson_tree::NO_PARENT);
/// ```
pub const NO_PARENT: u32 = u32::MAX;

/// What a gap pass's step found ([`Neighbourhood::gap`](crate::Neighbourhood::gap)).
#[doc(hidden)]
pub enum Gap<P = (f64, f64)> {
    /// A seed at a position with radius `r`; active or not, as the pass decides.
    Seed((P, f64), bool),
    /// Part of the set looked at, no gap found yet.
    Swept,
    /// The pass is over.
    Done,
}

// The three loops that wrap the step, once for every neighbourhood.

/// Step until `n` more points were accepted or it is done; how many were.
#[inline(always)]
pub(crate) fn accept<P>(n: u32, mut step: impl FnMut() -> Step<P>) -> u32 {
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
pub(crate) fn iterate<P>(n: u32, mut step: impl FnMut() -> Step<P>) -> u32 {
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
pub(crate) fn next_point<P>(mut step: impl FnMut() -> Step<P>) -> Option<P> {
    loop {
        match step() {
            Step::Accepted(p) => return Some(p),
            Step::Retired(_) | Step::Swept => {}
            Step::Done => return None,
        }
    }
}
