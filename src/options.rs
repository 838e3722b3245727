//! The settings of a [`Sampler`](crate::Sampler): the domain, the radius and the options, and
//! their checks (src/build.rs turns checked options into a sampler).

use crate::candidates::{DENSE_EPSILON, Scheme};
use crate::domain::Domain;
use crate::error::Error;
use crate::grid::{CELL_LIMIT, Grid, MAX_CELLS};

#[cfg(doc)]
use crate::Sampler;

/// The largest `tries` (`k`) accepted. One step tries at most this many candidates, so a single
/// call can never stall a frame.
///
/// ```
/// use poisson_tree::{Options, MAX_TRIES};
/// assert!(Options::new(9.0, 9.0, 1.0).tries(MAX_TRIES).build().is_ok());
/// assert!(Options::new(9.0, 9.0, 1.0).tries(MAX_TRIES + 1).build().is_err());
/// ```
pub const MAX_TRIES: u32 = 10_000;
/// The smallest radius accepted (`r²` must stay a normal float).
///
/// ```
/// use poisson_tree::{Options, MIN_RADIUS};
/// assert!(Options::new(1e-99, 1e-99, MIN_RADIUS).build().is_ok());
/// assert!(Options::new(1.0, 1.0, MIN_RADIUS / 2.0).build().is_err());
/// ```
pub const MIN_RADIUS: f64 = 1e-100;
/// The largest radius accepted (`4r²` must stay finite).
///
/// ```
/// use poisson_tree::{Options, MAX_RADIUS};
/// assert!(Options::new(1.0, 1.0, MAX_RADIUS).build().is_ok());
/// assert!(Options::new(1.0, 1.0, MAX_RADIUS * 2.0).build().is_err());
/// ```
pub const MAX_RADIUS: f64 = 1e100;

/// The seed of an unseeded sampler where there is no entropy: without the `getrandom` feature,
/// or on a platform whose entropy source fails.
pub const FIXED_SEED: u64 = 0x9e37_79b9_7f4a_7c15;

/// How to build a [`Sampler`]: the domain `[0, width) × [0, height)`, the minimum distance
/// `radius`, and the optional settings. Chain the setters, then [`build`](Options::build).
///
/// ```
/// use poisson_tree::{Options, Scheme};
/// let mut s = Options::new(200.0, 100.0, 5.0)
///     .tries(30)
///     .seed(42)
///     .scheme(Scheme::Classic)
///     .non_crossing(true)
///     .build()?;
/// assert!(s.fill() > 100);
/// # Ok::<(), poisson_tree::Error>(())
/// ```
#[must_use]
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Options {
    pub(crate) width: f64,
    pub(crate) height: f64,
    pub(crate) radius: f64,
    pub(crate) tries: u32,
    pub(crate) seed: Option<u64>,
    pub(crate) scheme: Scheme,
    pub(crate) non_crossing: bool,
    #[cfg_attr(feature = "serde", serde(default = "default_max_cells"))]
    pub(crate) max_cells: u64,
    #[cfg_attr(feature = "serde", serde(default))]
    pub(crate) wrap: bool,
    #[cfg_attr(feature = "serde", serde(default))]
    pub(crate) maximal: bool,
    #[cfg_attr(feature = "serde", serde(default = "default_dense_epsilon"))]
    pub(crate) dense_epsilon: f64,
}

#[cfg(feature = "serde")]
fn default_max_cells() -> u64 {
    MAX_CELLS
}

#[cfg(feature = "serde")]
fn default_dense_epsilon() -> f64 {
    DENSE_EPSILON
}

impl Options {
    /// The domain these options describe: the one construction of it (driver, neighbourhoods).
    pub(crate) fn domain(&self) -> Domain {
        Domain {
            width: self.width,
            height: self.height,
            wrap: self.wrap,
            #[cfg(feature = "shape")]
            region: None,
        }
    }

    /// Domain size and minimum distance; `tries = 30`, classic scheme, edges may cross, and
    /// entropy from the operating system (or `crypto.getRandomValues` in wasm).
    ///
    /// ```
    /// let s = poisson_tree::Options::new(64.0, 32.0, 2.0).build().unwrap();
    /// assert_eq!((s.width(), s.height(), s.radius(), s.tries()), (64.0, 32.0, 2.0, 30));
    /// ```
    pub fn new(width: f64, height: f64, radius: f64) -> Options {
        Options {
            width,
            height,
            radius,
            tries: 30,
            seed: None,
            scheme: Scheme::Classic,
            non_crossing: false,
            max_cells: MAX_CELLS,
            wrap: false,
            maximal: false,
            dense_epsilon: DENSE_EPSILON,
        }
    }

    /// `k`: candidates tried around an active point before it retires (1 to [`MAX_TRIES`]).
    ///
    /// ```
    /// let s = poisson_tree::Options::new(9.0, 9.0, 1.0).tries(5).build().unwrap();
    /// assert_eq!(s.tries(), 5);
    /// ```
    pub fn tries(mut self, tries: u32) -> Options {
        self.tries = tries;
        self
    }

    /// Seed the generator: the same seed gives the same points, natively and in wasm.
    ///
    /// ```
    /// use poisson_tree::Options;
    /// let (mut a, mut b) = (Options::new(50.0, 50.0, 2.0).seed(9).build().unwrap(), Options::new(50.0, 50.0, 2.0).seed(9).build().unwrap());
    /// a.fill();
    /// b.fill();
    /// assert_eq!(a.positions(), b.positions());
    /// ```
    pub fn seed(mut self, seed: u64) -> Options {
        self.seed = Some(seed);
        self
    }

    /// The candidate scheme; [`Scheme::Classic`] by default.
    ///
    /// ```
    /// use poisson_tree::{Options, Scheme};
    /// let s = Options::new(9.0, 9.0, 1.0).scheme(Scheme::Dense).build().unwrap();
    /// assert_eq!(s.scheme(), Scheme::Dense);
    /// ```
    pub fn scheme(mut self, scheme: Scheme) -> Options {
        self.scheme = scheme;
        self
    }

    /// Reject a classic candidate whose edge to its parent would properly cross an existing
    /// edge, so the forest is planar. The dense scheme never crosses and ignores this.
    ///
    /// ```
    /// use poisson_tree::{Options, Scheme};
    /// assert!(Options::new(9.0, 9.0, 1.0).non_crossing(true).build().unwrap().non_crossing());
    /// assert!(!Options::new(9.0, 9.0, 1.0).non_crossing(true).scheme(Scheme::Dense).build().unwrap().non_crossing());
    /// ```
    pub fn non_crossing(mut self, on: bool) -> Options {
        self.non_crossing = on;
        self
    }

    /// The cap on grid cells, [`MAX_CELLS`] (2²³) unless raised: from 1 to [`CELL_LIMIT`]
    /// (2³² − 2). The default keeps a sampler's grid within 120 MiB, right for wasm memory (the
    /// npm package keeps it); a native program that wants tens of millions of points raises it.
    /// A sampler takes all its memory when it is built: about 13 bytes a cell and 28 bytes for
    /// each point the domain could hold (`docs/performance.md` has the measured cost per point),
    /// in one allocation, so a cap too high for the machine is an
    /// [`Error::OutOfMemory`] from [`build`](Options::build), never a failure later.
    ///
    /// ```
    /// use poisson_tree::{Error, MAX_CELLS, Options};
    /// let big = Options::new(8000.0, 8000.0, 2.0); // 32 M cells
    /// assert!(matches!(big.check(), Err(Error::TooManyCells(_))));
    /// assert_eq!(big.max_cells(1 << 25).check(), Ok(()));
    /// assert_eq!(Options::new(9.0, 9.0, 1.0).max_cells(0).check(), Err(Error::MaxCells(0)));
    /// # assert_eq!(MAX_CELLS, 1 << 23);
    /// ```
    pub fn max_cells(mut self, cells: u64) -> Options {
        self.max_cells = cells;
        self
    }

    /// Make the domain a torus: distances are measured across the edges (a point near `x = 0`
    /// is near one at `x = width`), candidates that leave one side come in at the other, and the
    /// set tiles the plane seamlessly when repeated every `width` and `height`. Both schemes;
    /// `width` and `height` must each be at least `4 × radius`. Edges are the shortest way
    /// round (a parent and child across a seam are `[r, 2r)` apart through it), and the
    /// non-crossing rule does not apply under wrap ([`Sampler::non_crossing`] reads false).
    /// Needs the `wrap` feature (default); without it, [`Error::WrapNotBuilt`].
    ///
    /// ```
    /// use poisson_tree::Options;
    /// let mut s = Options::new(60.0, 40.0, 3.0).seed(4).wrap(true).build()?;
    /// s.fill();
    /// let p = s.positions();
    /// // No two points closer than r, across the seams too.
    /// let d = |a: usize, b: usize| {
    ///     let dx = (p[2 * a] - p[2 * b]).abs().min(60.0 - (p[2 * a] - p[2 * b]).abs());
    ///     let dy = (p[2 * a + 1] - p[2 * b + 1]).abs().min(40.0 - (p[2 * a + 1] - p[2 * b + 1]).abs());
    ///     dx.hypot(dy)
    /// };
    /// assert!((0..s.len()).all(|a| (0..a).all(|b| d(a, b) >= 3.0)));
    /// # Ok::<(), poisson_tree::Error>(())
    /// ```
    pub fn wrap(mut self, on: bool) -> Options {
        self.wrap = on;
        self
    }

    /// Make the set maximal: once Bridson is done, a gap-filling pass (src/maximal.rs) plants a
    /// seed wherever another point would still fit, so that every point of the domain ends
    /// within `radius` of a sample. Steps of the pass that find no gap return
    /// [`Step::Swept`](crate::Step::Swept). With `wrap`, maximal on the torus: no gap across the
    /// seams either. In a build without the `maximal` feature it is [`Error::Maximal`].
    ///
    /// ```
    /// let mut s = poisson_tree::Options::new(200.0, 100.0, 5.0).seed(3).maximal(true).build()?;
    /// s.fill();
    /// assert!(s.is_done() && s.maximal());
    /// # Ok::<(), poisson_tree::Error>(())
    /// ```
    pub fn maximal(mut self, on: bool) -> Options {
        self.maximal = on;
        self
    }

    /// The dense scheme's ε: its candidates sit at `r·(1 + ε)` from their point, for `ε` in
    /// `(0, DENSE_EPSILON]` ([`DENSE_EPSILON`], 1e-5, by default). The classic scheme's
    /// candidates do not use it, but a value outside that range is [`Error::DenseEpsilon`]
    /// with either scheme, so that a switch of scheme never meets a bad ε late. A smaller ε
    /// puts every point's nearest neighbour nearer `r`: at a few units in the last place of the
    /// coordinates (`(max(width, height) + r)·2⁻⁵¹ / r`, say) each child is at `r` within
    /// 1e-13 or so of it, as fast-2d-poisson-disk-sampling places them
    /// (`poisson-tree/f2d` uses this). Below that, rounding puts some candidates within `r` of
    /// their own point, and those are refused, as any point closer than `r` is: the set thins,
    /// it never breaks the distance. A set at the default ε is the same as before the option.
    ///
    /// ```
    /// use poisson_tree::{Options, Scheme};
    /// let eps = (50.0 + 4.0) * 2f64.powi(-51) / 4.0;
    /// let mut s = Options::new(50.0, 50.0, 4.0).scheme(Scheme::Dense).dense_epsilon(eps).seed(1).build()?;
    /// s.fill();
    /// let p = s.positions();
    /// let d = |i: usize, j: usize| (p[2 * i] - p[2 * j]).hypot(p[2 * i + 1] - p[2 * j + 1]);
    /// // Each point's nearest neighbour is r away, to within 5e-14.
    /// for i in 0..s.len() {
    ///     let near = (0..s.len()).filter(|&j| j != i).map(|j| d(i, j)).fold(f64::MAX, f64::min);
    ///     assert!((near - 4.0).abs() < 5e-14, "{near}");
    /// }
    /// assert!(Options::new(9.0, 9.0, 1.0).dense_epsilon(0.0).build().is_err());
    /// # Ok::<(), poisson_tree::Error>(())
    /// ```
    pub fn dense_epsilon(mut self, epsilon: f64) -> Options {
        self.dense_epsilon = epsilon;
        self
    }

    /// What [`build`](Options::build) would say about these options, without allocating.
    ///
    /// ```
    /// use poisson_tree::{Error, Options};
    /// assert_eq!(Options::new(100.0, 100.0, 2.0).check(), Ok(()));
    /// assert!(matches!(Options::new(7680.0, 4320.0, 2.0).check(), Err(Error::TooManyCells(_))));
    /// ```
    #[cfg_attr(pt_size, optimize(size))]
    pub fn check(&self) -> Result<(), Error> {
        let positive = |v: f64| v.is_finite() && v > 0.0;
        if !positive(self.width) {
            return Err(Error::Width(self.width));
        }
        if !positive(self.height) {
            return Err(Error::Height(self.height));
        }
        self.check_settings()?;
        // Not `!(… >= …)`-style: width and height are already known finite and positive.
        if self.wrap && (self.width < 4.0 * self.radius || self.height < 4.0 * self.radius) {
            return Err(Error::Wrap);
        }
        Grid::shape(self.width, self.height, self.radius, self.max_cells).map(|_| ())
    }

    /// The checks of every setting but the domain's sides (a sampler in `D` dimensions checks
    /// its own: src/neighbourhood/dims.rs).
    pub(crate) fn check_settings(&self) -> Result<(), Error> {
        if !(self.radius >= MIN_RADIUS && self.radius <= MAX_RADIUS) {
            return Err(Error::Radius(self.radius));
        }
        if self.tries == 0 || self.tries > MAX_TRIES {
            return Err(Error::Tries(self.tries));
        }
        if self.max_cells == 0 || self.max_cells > CELL_LIMIT {
            return Err(Error::MaxCells(self.max_cells));
        }
        if self.wrap && !cfg!(feature = "wrap") {
            return Err(Error::WrapNotBuilt);
        }
        if self.maximal && !cfg!(feature = "maximal") {
            return Err(Error::Maximal);
        }
        if !(self.dense_epsilon > 0.0 && self.dense_epsilon <= DENSE_EPSILON) {
            return Err(Error::DenseEpsilon(self.dense_epsilon));
        }
        Ok(())
    }
}
