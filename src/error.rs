//! The error types: why a sampler could not be built (or grow), and why a seed was refused.

use core::fmt;

/// Why a [`Sampler`](crate::Sampler) could not be built.
///
/// Options are checked once, in [`Options::build`](crate::Options::build); the step loop never
/// validates again. [`Error::message`] is a fixed sentence that names the bad option (the wasm
/// binding uses it, so no float formatting is linked into the `.wasm`); `Display` adds the value.
///
/// ```
/// use poisson_tree::{Error, Options};
/// let err = Options::new(100.0, 100.0, -1.0).build().unwrap_err();
/// assert_eq!(err, Error::Radius(-1.0));
/// assert!(err.to_string().contains("radius"));
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum Error {
    /// `width` is not a finite number > 0.
    Width(f64),
    /// `height` is not a finite number > 0.
    Height(f64),
    /// `radius` is not a finite number in [`MIN_RADIUS`](crate::MIN_RADIUS), [`MAX_RADIUS`](crate::MAX_RADIUS).
    Radius(f64),
    /// `tries` is not in `1..=`[`MAX_TRIES`](crate::MAX_TRIES).
    Tries(u32),
    /// The background grid would need more than [`MAX_CELLS`](crate::MAX_CELLS) cells (or the
    /// cap [`Options::max_cells`](crate::Options::max_cells) set): the radius is too small for
    /// the area. Holds the number of cells asked for.
    TooManyCells(f64),
    /// [`Options::max_cells`](crate::Options::max_cells) is not in `1..=`[`CELL_LIMIT`](crate::CELL_LIMIT).
    MaxCells(u64),
    /// [`Options::wrap`](crate::Options::wrap) on a domain narrower or shorter than `4 × radius`
    /// (`4 × r_max` with a variable radius).
    Wrap,
    /// [`Options::wrap`](crate::Options::wrap) in a build without the `wrap` feature (the npm
    /// package's `poisson-tree/slim`).
    WrapNotBuilt,
    /// A variable radius's `r_max` is not a finite number from `r_min` (the options' `radius`)
    /// to [`MAX_RADIUS`](crate::MAX_RADIUS).
    RadiusRange(f64),
    /// A [`Raster`](crate::Raster) whose data is not `cols × rows` long (both ≥ 1), or holds a
    /// value that is not a finite number > 0.
    Raster,
    /// Variable radius with `non_crossing`: not built yet.
    VariableUnsupported,
    /// A variable radius (`radii`) asked of a `.wasm` built without the `variable` feature
    /// (the npm package's `poisson-tree` and `poisson-tree/slim`: it is in `poisson-tree/variable`).
    VariableNotBuilt,
    /// [`Options::maximal`](crate::Options::maximal) in a build without the `maximal` feature.
    Maximal,
    /// [`Options::maximal`](crate::Options::maximal) with a variable radius given as a closure
    /// ([`Options::variable`](crate::Options::variable)): the pass proves each gap closed pixel
    /// by pixel, so it takes a [`Raster`](crate::Raster) ([`Options::raster`](crate::Options::raster)).
    MaximalField,
    /// [`Options::build_exactly`](crate::Options::build_exactly) with a count of 0, or one that
    /// needs a radius past the grid's cap of cells. Holds the count.
    Count(u32),
    /// [`Options::dense_epsilon`](crate::Options::dense_epsilon) outside `(0, DENSE_EPSILON]`.
    DenseEpsilon(f64),
    /// A polygon's vertex (ring, vertex: counted over all rings, from 0) is not a finite
    /// `[x, y]` inside `[0, width] × [0, height]`.
    PolygonVertex(u32, u32),
    /// A polygon's ring (counted over all rings, from 0) has fewer than three distinct vertices
    /// (or there is no ring).
    PolygonRing(u32),
    /// A polygon's ring encloses no area: its vertices are collinear.
    PolygonArea(u32),
    /// A hole (a ring after a polygon's first) has a vertex outside its polygon's outer ring.
    PolygonHole(u32),
    /// A mask whose data is not `cols × rows` values (both ≥ 1). Holds the data's length.
    Mask(u32),
    /// A mask with no value at or above its threshold: nothing to fill.
    MaskEmpty,
    /// A shape with `wrap` (a torus has no outline to hold it), `maximal` with a shape given
    /// as a closure (whose outline the gap pass cannot follow), or a build without the `shape`
    /// feature (the npm package's `poisson-tree` and `poisson-tree/slim`: it is in
    /// `poisson-tree/variable`).
    ShapeUnsupported,
    /// An allocation failed: the heap (wasm memory, in a browser) could not grow. Holds the
    /// bytes asked for. [`Options::build`](crate::Options::build) is the only call that can
    /// return it: a sampler takes all the memory it will ever need when it is built.
    OutOfMemory(usize),
    /// A side of a box in `D` dimensions past the first two (its axis, from 0, and its value)
    /// is not a finite number `> 0` ([`DimsOptions`](crate::DimsOptions)).
    Extent(u32, f64),
    /// `non_crossing` or `maximal` in `D` dimensions: they are the plane's.
    PlaneOnly,
}

impl Error {
    /// A fixed sentence naming the option and the rule it broke.
    ///
    /// ```
    /// # use poisson_tree::Error;
    /// assert_eq!(Error::Tries(0).message(), "tries must be an integer from 1 to 10000");
    /// ```
    #[must_use]
    pub fn message(&self) -> &'static str {
        match self {
            Error::Width(_) => "width must be a finite number > 0",
            Error::Height(_) => "height must be a finite number > 0",
            Error::Radius(_) => "radius must be a finite number from 1e-100 to 1e100",
            Error::Tries(_) => "tries must be an integer from 1 to 10000",
            Error::TooManyCells(_) => {
                "radius too small for this width and height (its grid of radius/sqrt(2) cells passes the cap of 8388608 cells; in Rust, max_cells); use a larger radius or a smaller size"
            }
            Error::MaxCells(_) => "max_cells must be an integer from 1 to 4294967294",
            Error::Wrap => {
                "wrap needs width and height of at least 4 x radius (with radii, 4 x the largest radius)"
            }
            Error::WrapNotBuilt => {
                "wrap is not in this build (Cargo feature `wrap`); poisson-tree/slim leaves it out: import \"poisson-tree\" for it"
            }
            Error::RadiusRange(_) => {
                "maxRadius must be a finite number from radius (the smallest radius) to 1e100"
            }
            Error::Raster => {
                "the radius raster must hold cols x rows finite numbers > 0 (cols, rows >= 1)"
            }
            Error::VariableUnsupported => {
                "a variable radius works without nonCrossing, for now (either scheme)"
            }
            Error::VariableNotBuilt => {
                "radii is not in this build (Cargo feature `variable`): import \"poisson-tree/variable\" for it"
            }
            Error::Maximal => {
                "maximal is not in this build (Cargo feature `maximal`): import \"poisson-tree/variable\" for it"
            }
            Error::MaximalField => {
                "maximal with a variable radius takes a raster (Options::raster): a closure's radius is known only where it is asked, so no pass can show every gap closed"
            }
            Error::Count(_) => {
                "count must be a whole number from 1 to what fits: with a radius, what a dense, maximal fill at it holds (lower count or radius); without one, what the grid's cap of cells holds at the spacing the count needs"
            }
            Error::DenseEpsilon(_) => "dense_epsilon must be a number > 0 and at most 1e-5",
            Error::PolygonVertex(..) => {
                "polygon: every vertex must be a finite [x, y] inside [0, width] x [0, height]; move the shape into the domain (subtract its bounding box's corner)"
            }
            Error::PolygonRing(_) => {
                "polygon: every ring needs at least 3 distinct vertices [[x, y], ...] (rings as GeoJSON writes them: the outer ring, then its holes)"
            }
            Error::PolygonArea(_) => {
                "polygon: a ring encloses no area (its vertices are collinear)"
            }
            Error::PolygonHole(_) => {
                "polygon: a hole (a ring after the first) must lie inside its polygon's outer ring (the first); for another polygon, give a list of polygons"
            }
            Error::Mask(_) => "mask: data must hold cols x rows values (cols, rows >= 1)",
            Error::MaskEmpty => {
                "mask: no value reaches the threshold, so there is nothing to fill; lower threshold or check the data"
            }
            Error::ShapeUnsupported => {
                "a shape (polygon or mask) does not combine with wrap: a torus has no outline, so leave one of them out (in Rust, maximal takes a polygon or a mask, not a closure's shape, and shapes need the `shape` feature)"
            }
            Error::Extent(..) => "every side of the box must be a finite number > 0",
            Error::PlaneOnly => {
                "nonCrossing, maximal and shapes are the plane's: in 3 or more dimensions leave them out (radius, tries, scheme, seed and wrap work in any)"
            }
            Error::OutOfMemory(_) => {
                "out of memory: the sampler could not allocate what it needs; free samplers you no longer use, or use a larger radius"
            }
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::Width(v)
            | Error::Height(v)
            | Error::Radius(v)
            | Error::TooManyCells(v)
            | Error::RadiusRange(v)
            | Error::DenseEpsilon(v) => {
                write!(f, "{} (got {})", self.message(), Short(*v))
            }
            Error::Tries(v) | Error::Count(v) | Error::Mask(v) => {
                write!(f, "{} (got {v})", self.message())
            }
            Error::PolygonVertex(ring, v) => {
                write!(f, "{} (ring {ring}, vertex {v})", self.message())
            }
            Error::PolygonRing(ring) | Error::PolygonArea(ring) | Error::PolygonHole(ring) => {
                write!(f, "{} (ring {ring})", self.message())
            }
            Error::MaxCells(v) => write!(f, "{} (got {v})", self.message()),
            Error::Wrap
            | Error::WrapNotBuilt
            | Error::Raster
            | Error::VariableUnsupported
            | Error::VariableNotBuilt
            | Error::Maximal
            | Error::MaximalField
            | Error::MaskEmpty
            | Error::ShapeUnsupported => f.write_str(self.message()),
            Error::OutOfMemory(bytes) => write!(f, "{} ({bytes} bytes asked for)", self.message()),
            Error::Extent(axis, v) => {
                write!(f, "{} (side {axis} is {})", self.message(), Short(*v))
            }
            Error::PlaneOnly => f.write_str(self.message()),
        }
    }
}

impl core::error::Error for Error {}

/// A number as JavaScript prints it: in full from 1e-6 up to 1e21, with an exponent outside
/// (`{}` alone wrote 1e300 as 301 digits).
struct Short(f64);

impl fmt::Display for Short {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let a = self.0.abs();
        if a != 0.0 && a.is_finite() && !(1e-6..1e21).contains(&a) {
            write!(f, "{:e}", self.0)
        } else {
            write!(f, "{}", self.0)
        }
    }
}

/// Why [`Sampler::add_seed`](crate::Sampler::add_seed) did not place a seed. Nothing changes
/// when a seed is refused.
///
/// ```
/// use poisson_tree::{Options, SeedError};
/// let mut s = Options::new(10.0, 10.0, 1.0).seed(1).build().unwrap();
/// assert_eq!(s.add_seed(5.0, 5.0, 0), Ok(0));
/// assert_eq!(s.add_seed(5.5, 5.0, 0), Err(SeedError::TooClose(0)));
/// assert_eq!(s.add_seed(-1.0, 5.0, 0), Err(SeedError::OutOfBounds));
/// assert_eq!(s.add_seed(f64::NAN, 5.0, 0), Err(SeedError::OutOfBounds));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum SeedError {
    /// Outside `[0, width) × [0, height)`, or not a number.
    OutOfBounds,
    /// Closer than `radius` to the point with this index.
    TooClose(u32),
    /// In the domain, but outside its shape ([`Options::build_within`](crate::Options::build_within)).
    OutsideShape,
    /// The parent given to [`Sampler::add_point`](crate::Sampler::add_point) is not an earlier
    /// point.
    NoSuchParent,
}

impl fmt::Display for SeedError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SeedError::OutOfBounds => f.write_str("seed is outside [0, width) x [0, height)"),
            SeedError::TooClose(j) => write!(f, "seed is closer than radius to point {j}"),
            SeedError::OutsideShape => f.write_str("seed is outside the shape"),
            SeedError::NoSuchParent => f.write_str("the parent is not an earlier point"),
        }
    }
}

impl core::error::Error for SeedError {}
