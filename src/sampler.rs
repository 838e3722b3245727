//! The sampler: one type for every mode, [`Sampler<N>`](Sampler), generic over its
//! neighbourhood `N`, the grid that answers "is this candidate free, and with what radius":
//! [`Fixed`] (one radius; the default) or [`Variable`] (a radius field). It is the public face
//! of two parts: the driver (src/driver.rs: the state every sampler shares and the one step)
//! and the neighbourhood (src/neighbourhood/). Every method is written here once.

use alloc::vec::Vec;
use core::fmt;

use crate::candidates::Scheme;
use crate::driver::{Driver, Pt};
use crate::error::{Error, SeedError};
use crate::neighbourhood::{
    BoxRadius, Dims, Field, Fixed, Neighbourhood, Plane, RadiusField, Variable,
};
use crate::step::{NO_PARENT, Step, accept, iterate, next_point};
use crate::trace::Tracer;

#[cfg(doc)]
use crate::Options;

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
///
/// `Sampler` alone is `Sampler<Fixed>`, one radius; a radius field gives a
/// `Sampler<Variable<F>>` ([`Options::variable`], [`Options::raster`]), with the same methods.
#[derive(Clone)]
pub struct Sampler<N: Neighbourhood = Fixed> {
    /// The domain, the settings, the points, the frontier, the generator and the
    /// neighbourhood, and the step (src/driver.rs).
    pub(crate) run: Driver<N>,
}

impl<N: Neighbourhood> fmt::Debug for Sampler<N> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Sampler")
            .field("size", &(self.run.domain.width, self.run.domain.height))
            .field(
                "radius_range",
                &(self.run.nb.radius(), self.run.nb.max_radius()),
            )
            .field("scheme", &self.run.scheme)
            .field("wrap", &self.run.domain.wrap)
            .field("len", &self.len())
            .field("active", &self.run.frontier.active().len())
            .finish_non_exhaustive()
    }
}

impl<N: Neighbourhood> Sampler<N> {
    /// One iteration of Bridson's step 2: pick a uniformly random active point, try up to `k`
    /// candidates around it, and accept the first that fits or retire the point. With no points
    /// at all, the first call places a seed uniformly at random instead (group 0). With no
    /// point active, a gap pass may still run (with [`Options::maximal`], or always for a
    /// variable radius): [`Step::Swept`] while it finds no gap.
    ///
    /// ```
    /// use poisson_tree::{Options, Step};
    /// let mut s = Options::new(10.0, 10.0, 1.0).seed(5).build().unwrap();
    /// assert!(matches!(s.step(), Step::Accepted(p) if p.is_seed()));
    /// while s.step() != Step::Done {}
    /// assert!(s.is_done() && s.active().is_empty());
    /// ```
    #[inline]
    pub fn step(&mut self) -> Step<Pt<N>> {
        self.run.step()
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

    /// A point at `at`: the checks of [`add_point`](Sampler::add_point), once for every
    /// dimension.
    pub(crate) fn add_at(&mut self, at: N::P, group: u32, parent: u32) -> Result<u32, SeedError> {
        if parent != NO_PARENT && parent as usize >= self.len() {
            return Err(SeedError::NoSuchParent);
        }
        if !self.run.nb.in_bounds(&self.run.domain, at) {
            return Err(SeedError::OutOfBounds);
        }
        let r = self.run.nb.admits(&self.run.points, &self.run.domain, at)?;
        self.run.frontier.forget_pick();
        self.run.push((at, r), parent, group, (0.0, 0.0));
        Ok(self.len() as u32 - 1)
    }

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
        self.run.reset();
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
        &self.run.points.positions
    }

    /// The points placed so far, in order, without stepping (the [`Iterator`] impl steps).
    ///
    /// ```
    /// # let mut s = poisson_tree::Options::new(100.0, 100.0, 5.0).seed(1).build().unwrap();
    /// s.fill();
    /// assert_eq!(s.points().count(), s.len());
    /// assert!(s.points().all(|p| p.is_seed() || p.parent < p.index));
    /// ```
    pub fn points(&self) -> impl ExactSizeIterator<Item = Pt<N>> + '_ {
        (0..self.len()).map(|i| self.run.points.get::<N::P>(i).expect("i < len"))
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
        &self.run.points.parents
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
        &self.run.points.groups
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
        self.run.frontier.active()
    }

    /// Point `i`, or `None` past the end.
    ///
    /// ```
    /// # let mut s = poisson_tree::Options::new(100.0, 100.0, 2.0).seed(1).build().unwrap();
    /// s.add_seed(1.0, 2.0, 9).unwrap();
    /// let p = s.point(0).unwrap();
    /// assert_eq!((p.x, p.y, p.parent, p.group), (1.0, 2.0, poisson_tree::NO_PARENT, 9));
    /// assert!(s.point(1).is_none());
    /// ```
    #[must_use]
    pub fn point(&self, i: usize) -> Option<Pt<N>> {
        self.run.points.get::<N::P>(i)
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
        self.run.points.len()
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
        self.run.points.len() == 0
    }

    /// Nothing is active, there are points, and no gap pass has work left:
    /// [`step`](Sampler::step) returns [`Step::Done`].
    ///
    /// ```
    /// # let mut s = poisson_tree::Options::new(100.0, 100.0, 5.0).seed(1).build().unwrap();
    /// assert!(!s.is_done()); // empty: the first step seeds
    /// s.fill();
    /// assert!(s.is_done());
    /// ```
    #[must_use]
    pub fn is_done(&self) -> bool {
        self.run.grown() && self.run.nb.gaps_over(self.len())
    }

    /// Whether the set is made maximal ([`Options::maximal`]): the gap-filling pass runs once
    /// Bridson is done.
    #[must_use]
    pub fn maximal(&self) -> bool {
        self.run.nb.maximal()
    }

    /// Steps that accepted, retired or swept since construction or [`reset`](Sampler::reset).
    ///
    /// ```
    /// # let mut s = poisson_tree::Options::new(100.0, 100.0, 5.0).seed(1).build().unwrap();
    /// s.add_seed(50.0, 50.0, 0).unwrap();
    /// s.fill();
    /// assert_eq!(s.iterations(), 2 * s.len() as u64 - 1);
    /// ```
    #[must_use]
    pub fn iterations(&self) -> u64 {
        self.run.iterations
    }

    /// Minimum distance between points: the radius, or for a variable radius its smallest
    /// value `r_min` (the grid is built for it).
    ///
    /// ```
    /// # let s = poisson_tree::Options::new(100.0, 60.0, 5.0).build().unwrap();
    /// assert_eq!(s.radius(), 5.0);
    /// ```
    #[must_use]
    pub fn radius(&self) -> f64 {
        self.run.nb.radius()
    }

    /// `(r_min, r_max)`: for one radius, `(radius, radius)`.
    ///
    /// ```
    /// # let s = poisson_tree::Options::new(100.0, 60.0, 5.0).build().unwrap();
    /// assert_eq!(s.radius_range(), (5.0, 5.0));
    /// ```
    #[must_use]
    pub fn radius_range(&self) -> (f64, f64) {
        (self.run.nb.radius(), self.run.nb.max_radius())
    }

    /// Candidates per active point (`k`).
    ///
    /// ```
    /// # let s = poisson_tree::Options::new(100.0, 60.0, 5.0).tries(12).build().unwrap();
    /// assert_eq!(s.tries(), 12);
    /// ```
    #[must_use]
    pub fn tries(&self) -> u32 {
        self.run.tries
    }

    /// The candidate scheme.
    ///
    /// ```
    /// # let s = poisson_tree::Options::new(100.0, 60.0, 5.0).build().unwrap();
    /// assert_eq!(s.scheme(), poisson_tree::Scheme::Classic);
    /// ```
    #[must_use]
    pub fn scheme(&self) -> Scheme {
        self.run.scheme
    }

    /// Whether crossing edges are rejected (always `false` for the dense scheme, which cannot
    /// cross, on a torus, and for a variable radius).
    ///
    /// ```
    /// # let s = poisson_tree::Options::new(100.0, 60.0, 5.0).build().unwrap();
    /// assert!(!s.non_crossing());
    /// ```
    #[must_use]
    pub fn non_crossing(&self) -> bool {
        self.run.nb.non_crossing()
    }

    /// Whether the domain is a torus ([`Options::wrap`]).
    ///
    /// ```
    /// let s = poisson_tree::Options::new(40.0, 40.0, 2.0).wrap(true).build().unwrap();
    /// assert!(s.wrap() && !s.non_crossing());
    /// ```
    #[must_use]
    pub fn wrap(&self) -> bool {
        self.run.domain.wrap
    }

    /// Side of a grid cell: `radius / √2` (`r_min / √2` for a variable radius), shrunk by a
    /// relative 1e-12 so that two points in one cell are always closer than `radius`.
    ///
    /// ```
    /// # let s = poisson_tree::Options::new(100.0, 50.0, 2.0).seed(1).build().unwrap();
    /// assert!((s.cell_size() - 2.0 / 2f64.sqrt()).abs() < 1e-9);
    /// assert_eq!(s.grid_size(), (71, 36));
    /// ```
    #[must_use]
    pub fn cell_size(&self) -> f64 {
        self.run.nb.cell_size()
    }

    /// Bytes held by the grid, the point arrays and the frontier (their capacity), the memory
    /// that scales with the canvas: all of it taken when the sampler is built, for the most
    /// points the domain can hold, so it never changes (docs/performance.md, Memory, has the
    /// bytes a cell and a point). Bounded by the grid cap: see [`MAX_CELLS`](crate::MAX_CELLS).
    ///
    /// ```
    /// # let mut s = poisson_tree::Options::new(100.0, 100.0, 5.0).seed(1).build().unwrap();
    /// let built = s.memory_bytes();
    /// s.fill();
    /// assert_eq!(s.memory_bytes(), built);
    /// let (cols, rows) = s.grid_size();
    /// assert!(built < 12 * (cols + 6) * (rows + 6) + 28 * cols * rows + 8192);
    /// ```
    #[must_use]
    pub fn memory_bytes(&self) -> usize {
        self.run.bytes()
    }
}

/// The plane's methods: positions as `(x, y)`, the trace, the grid's columns and rows and the
/// nearest point (a sampler in `D` dimensions has its own: src/neighbourhood/dims.rs).
impl<N: Plane> Sampler<N> {
    /// [`step`](Sampler::step), reporting the active point and every candidate to `tracer`,
    /// with the outcome of the exact test for each.
    ///
    /// ```
    /// # let mut s = poisson_tree::Options::new(100.0, 100.0, 5.0).seed(1).build().unwrap();
    /// let mut t = poisson_tree::Trace::default();
    /// s.step_traced(&mut t); // the automatic first seed
    /// assert_eq!((t.active, t.tried.len()), (None, 1));
    /// ```
    pub fn step_traced<T: Tracer>(&mut self, tracer: &mut T) -> Step {
        self.run.traced(tracer)
    }

    /// Place a seed at `(x, y)` in `group`, unless it is out of bounds or too close to a point
    /// (closer than `radius`; for a variable radius, by the pair rule). Works at any time:
    /// before the first step, mid-run, or after saturation (the seed becomes active, so
    /// stepping resumes). Returns the new point's index.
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
    /// one the tree then has (or [`NO_PARENT`], a seed). The same checks (bounds, clear of
    /// every point) and the point is active. How a set is carried to another sampler, a canvas
    /// to its new size: add its points in order, each with its parent's new index. The edge
    /// itself is the caller's: it is not held to `[r, 2r)` or the crossing rule, which a set
    /// carried over already kept.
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
        self.add_at((x, y), group, parent)
    }

    /// Positions as `[x, y]` pairs: the same memory as [`positions`](Sampler::positions).
    ///
    /// ```
    /// # let mut s = poisson_tree::Options::new(100.0, 100.0, 5.0).seed(1).build().unwrap();
    /// s.add_seed(3.0, 4.0, 0).unwrap();
    /// s.add_seed(30.0, 40.0, 0).unwrap();
    /// assert_eq!(s.positions_xy(), &[[3.0, 4.0], [30.0, 40.0]]);
    /// ```
    #[must_use]
    pub fn positions_xy(&self) -> &[[f64; 2]] {
        let flat = &self.run.points.positions;
        // SAFETY: `[f64; 2]` has `f64`'s alignment and twice its size, and `flat` holds two
        // values a point, so its first `len / 2` pairs are exactly its elements.
        unsafe { core::slice::from_raw_parts(flat.as_ptr().cast::<[f64; 2]>(), flat.len() / 2) }
    }

    /// Domain width.
    ///
    /// ```
    /// # let s = poisson_tree::Options::new(100.0, 60.0, 5.0).build().unwrap();
    /// assert_eq!(s.width(), 100.0);
    /// ```
    #[must_use]
    pub fn width(&self) -> f64 {
        self.run.domain.width
    }

    /// Domain height.
    ///
    /// ```
    /// # let s = poisson_tree::Options::new(100.0, 60.0, 5.0).build().unwrap();
    /// assert_eq!(s.height(), 60.0);
    /// ```
    #[must_use]
    pub fn height(&self) -> f64 {
        self.run.domain.height
    }

    /// Grid columns and rows (without padding).
    #[must_use]
    pub fn grid_size(&self) -> (usize, usize) {
        self.run.nb.grid_size()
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
        self.run
            .domain
            .in_bounds(x, y)
            .then(|| self.run.nb.cell_of(x, y))
    }

    /// The point nearest to `(x, y)`, found through the grid by searching rings of cells
    /// outward; ties go to the lower index. Any finite position: off the domain, by plain
    /// distance; on a torus, `(x, y)` modulo the periods, the distance the shortest way round.
    /// `None` when there are no points or a coordinate is NaN or infinite.
    ///
    /// ```
    /// # let mut s = poisson_tree::Options::new(100.0, 100.0, 2.0).seed(1).build().unwrap();
    /// assert_eq!(s.nearest(5.0, 5.0), None);
    /// s.add_seed(10.0, 10.0, 0).unwrap();
    /// s.add_seed(90.0, 90.0, 0).unwrap();
    /// assert_eq!(s.nearest(20.0, 30.0), Some(0));
    /// assert_eq!(s.nearest(1e9, 1e9), Some(1));
    /// assert_eq!(s.nearest(f64::NAN, 5.0), None);
    /// ```
    #[must_use]
    pub fn nearest(&self, x: f64, y: f64) -> Option<u32> {
        self.run
            .nb
            .nearest(&self.run.points, &self.run.domain, x, y)
    }

    /// For each pixel of a `cols × rows` raster over the domain (pixel centres), the index of
    /// the nearest point, row by row: a Voronoi map, each pixel what [`nearest`] gives at its
    /// centre; [`NO_PARENT`] everywhere when there are no points. The work grows with the
    /// pixels and the points near the cells' edges, not with the empty space between points
    /// (src/nearest/map.rs). [`Error::OutOfMemory`] when the map or its working list cannot be
    /// allocated.
    ///
    /// [`nearest`]: Sampler::nearest
    ///
    /// ```
    /// # let mut s = poisson_tree::Options::new(100.0, 100.0, 2.0).seed(1).build().unwrap();
    /// s.add_seed(10.0, 10.0, 0).unwrap();
    /// s.add_seed(90.0, 90.0, 0).unwrap();
    /// let map = s.nearest_map(4, 4)?;
    /// assert_eq!(map[0], 0); // the pixel centred at (12.5, 12.5)
    /// assert_eq!(map[15], 1); // (87.5, 87.5)
    /// assert_eq!(map[3], s.nearest(87.5, 12.5).unwrap());
    /// # Ok::<(), poisson_tree::Error>(())
    /// ```
    pub fn nearest_map(&self, cols: u32, rows: u32) -> Result<Vec<u32>, Error> {
        let n = (cols as usize)
            .checked_mul(rows as usize)
            .ok_or(Error::OutOfMemory(usize::MAX))?;
        let mut map = Vec::new();
        map.try_reserve_exact(n)
            .map_err(|_| Error::OutOfMemory(4 * n))?;
        map.resize(n, NO_PARENT);
        // Tiles of at most 2^16 pixels (the wasm binding's size), about square in the domain
        // (a cut's first sites are those within its diagonal): each starts from its own sites.
        let (tw, th) = crate::nearest::tile_shape(cols, rows, self.width(), self.height(), 1 << 16);
        for j0 in (0..rows).step_by(th as usize) {
            for i0 in (0..cols).step_by(tw as usize) {
                let tile = crate::nearest::Tile {
                    cols,
                    rows,
                    i0,
                    j0,
                    w: (cols - i0).min(tw),
                    h: (rows - j0).min(th),
                };
                let at = j0 as usize * cols as usize + i0 as usize;
                self.nearest_tile(tile, &mut map[at..], cols as usize)?;
            }
        }
        Ok(map)
    }

    /// One tile of [`nearest_map`](Sampler::nearest_map) into `out`, rows `stride` apart.
    #[doc(hidden)]
    pub fn nearest_tile(
        &self,
        tile: crate::nearest::Tile,
        out: &mut [u32],
        stride: usize,
    ) -> Result<(), Error> {
        self.run
            .nb
            .nearest_tile(&self.run.points, &self.run.domain, tile, out, stride)
    }
}

impl<F: RadiusField> Sampler<Variable<F>> {
    /// Each point's radius `r(p)`, the one the pair rule uses.
    ///
    /// ```
    /// let mut s = poisson_tree::Options::new(100.0, 100.0, 2.0).seed(1).variable(4.0, |x: f64, _: f64| 2.0 + x / 50.0).build()?;
    /// s.fill();
    /// assert_eq!(s.radii().len(), s.len());
    /// assert!(s.radii().iter().all(|&r| (2.0..=4.0).contains(&r)));
    /// # Ok::<(), poisson_tree::Error>(())
    /// ```
    #[must_use]
    pub fn radii(&self) -> &[f64] {
        self.run.nb.radii()
    }
}

impl<const D: usize, F: Fn([f64; D]) -> f64> Sampler<Dims<D, Field<F>>> {
    /// Each point's radius `r(p)`, the one the pair rule uses (as the plane's field's).
    ///
    /// ```
    /// let o = poisson_tree::DimsOptions::new([20.0, 20.0], 1.0).seed(2);
    /// let mut s = o.variable(2.0, |p: [f64; 2]| 1.0 + p[0] / 20.0).build()?;
    /// s.fill();
    /// assert_eq!(s.radii().len(), s.len());
    /// assert!(s.radii().iter().all(|&r| (1.0..=2.0).contains(&r)));
    /// # Ok::<(), poisson_tree::Error>(())
    /// ```
    #[must_use]
    pub fn radii(&self) -> &[f64] {
        &self.run.nb.var.varies().expect("a field").radii
    }
}

/// The methods of a sampler in `D` dimensions that take or give a position.
impl<const D: usize, R: BoxRadius<D>> Sampler<Dims<D, R>> {
    /// The box's sides.
    #[must_use]
    pub fn extent(&self) -> [f64; D] {
        self.run.nb.extent
    }

    /// Positions as `[f64; D]` arrays: the same memory as [`positions`](Sampler::positions).
    ///
    /// ```
    /// let mut s = poisson_tree::Options::new(10.0, 10.0, 2.0).seed(1).depth(10.0).build()?;
    /// s.add_seed([1.0, 2.0, 3.0], 0).unwrap();
    /// assert_eq!(s.positions_d(), &[[1.0, 2.0, 3.0]]);
    /// # Ok::<(), poisson_tree::Error>(())
    /// ```
    #[must_use]
    pub fn positions_d(&self) -> &[[f64; D]] {
        let flat = &self.run.points.positions;
        // SAFETY: `[f64; D]` has `f64`'s alignment and `D` times its size, and `flat` holds `D`
        // values a point, so its first `len / D` arrays are exactly its elements.
        unsafe { core::slice::from_raw_parts(flat.as_ptr().cast::<[f64; D]>(), flat.len() / D) }
    }

    /// [`Sampler::add_seed`] in `D` dimensions: a seed at `at` in `group`, unless out of bounds
    /// or closer than `radius` to a point (with a radius field, by the pair rule; on a torus,
    /// the shortest way round).
    ///
    /// ```
    /// use poisson_tree::SeedError;
    /// let mut s = poisson_tree::Options::new(10.0, 10.0, 2.0).depth(10.0).build()?;
    /// assert_eq!(s.add_seed([5.0, 5.0, 5.0], 3), Ok(0));
    /// assert_eq!(s.add_seed([5.0, 5.0, 6.0], 3), Err(SeedError::TooClose(0)));
    /// assert_eq!(s.add_seed([5.0, 5.0, 10.0], 3), Err(SeedError::OutOfBounds));
    /// # Ok::<(), poisson_tree::Error>(())
    /// ```
    pub fn add_seed(&mut self, at: [f64; D], group: u32) -> Result<u32, SeedError> {
        self.add_at(at, group, crate::NO_PARENT)
    }

    /// [`Sampler::add_point`] in `D` dimensions: [`add_seed`](Sampler::add_seed) with a
    /// parent, an earlier point.
    pub fn add_point(&mut self, at: [f64; D], group: u32, parent: u32) -> Result<u32, SeedError> {
        self.add_at(at, group, parent)
    }

    /// [`Sampler::nearest`] in `D` dimensions: the point nearest to `at` (any finite position:
    /// off the box by plain distance; on a torus, modulo the periods and the shortest way
    /// round), ties to the lower index; `None` with no points or a coordinate not finite.
    ///
    /// ```
    /// let mut s = poisson_tree::Options::new(10.0, 10.0, 2.0).depth(10.0).build()?;
    /// s.add_seed([1.0, 1.0, 1.0], 0).unwrap();
    /// s.add_seed([8.0, 8.0, 8.0], 0).unwrap();
    /// assert_eq!(s.nearest([2.0, 3.0, 1.0]), Some(0));
    /// assert_eq!(s.nearest([1e9, 1e9, 1e9]), Some(1));
    /// assert_eq!(s.nearest([f64::NAN, 0.0, 0.0]), None);
    /// # Ok::<(), poisson_tree::Error>(())
    /// ```
    #[must_use]
    pub fn nearest(&self, at: [f64; D]) -> Option<u32> {
        self.run.nb.nearest(&self.run.points, at)
    }

    /// Grid cells along each axis (without padding).
    #[must_use]
    pub fn grid_size(&self) -> [usize; D] {
        self.run.nb.n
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
impl<N: Neighbourhood> Iterator for Sampler<N> {
    type Item = Pt<N>;

    fn next(&mut self) -> Option<Pt<N>> {
        next_point(|| self.step())
    }
}
