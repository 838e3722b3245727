//! Options into a sampler: checked, its memory reserved at once (src/memory.rs), then its
//! neighbourhood and its driver made.

use alloc::vec::Vec;
use rand::{Rng, SeedableRng};

use crate::candidates::{Gen, Scheme};
use crate::driver::Driver;
use crate::error::Error;
use crate::memory::{self, Plan};
use crate::neighbourhood::{
    Dims, DimsOptions, DimsVariableOptions, Field, Fixed, Neighbourhood, RadiusField, Variable,
    VariableOptions,
};
use crate::options::{FIXED_SEED, Options};
use crate::sampler::Sampler;
use crate::shape::Shape;

/// A built sampler, its domain given the shape.
fn within<N: Neighbourhood>(
    shape: &Shape,
    build: impl FnOnce() -> Result<Sampler<N>, Error>,
) -> Result<Sampler<N>, Error> {
    let mut s = build()?;
    s.run.shape(shape)?;
    Ok(s)
}

/// Reserve what `plan` and the driver will take (`Error::OutOfMemory`, nothing allocated, if it
/// does not fit), then make the neighbourhood (`make`, given the most points) and the driver.
#[cfg_attr(pt_size, optimize(size))]
pub(crate) fn assemble<N: Neighbourhood>(
    o: &Options,
    plan: Plan,
    make: impl FnOnce(usize) -> Result<N, Error>,
    rng: Gen,
) -> Result<Sampler<N>, Error> {
    let shared = Driver::<N>::bytes_for(plan.most, o.scheme == Scheme::Dense);
    memory::reserve(plan.bytes.iter().chain(&shared))?;
    let nb = make(plan.most)?;
    Ok(Sampler {
        run: Driver::new(o, plan.most, plan.look_ahead, rng, nb),
    })
}

/// 64 bits of entropy for a sampler built without a seed. Should the platform have none (or
/// the crate be built without the `getrandom` feature), a fixed seed rather than a failure:
/// the points are still valid, only repeatable.
pub(crate) fn entropy() -> u64 {
    #[cfg(feature = "getrandom")]
    return getrandom::u64().unwrap_or(FIXED_SEED);
    #[cfg(not(feature = "getrandom"))]
    FIXED_SEED
}

impl Options {
    /// The whole set in one call: build, fill, and return the points as `[x, y]` pairs in a
    /// `Vec` the caller owns. The first point is placed at random (group 0); for seeds, groups
    /// or the tree, use [`build`](Options::build) and the [`Sampler`].
    ///
    /// ```
    /// let points = poisson_tree::Options::new(100.0, 100.0, 5.0).seed(1).points()?;
    /// assert!(points.len() > 200);
    /// assert!(points.iter().all(|&[x, y]| (0.0..100.0).contains(&x) && (0.0..100.0).contains(&y)));
    /// # Ok::<(), poisson_tree::Error>(())
    /// ```
    pub fn points(self) -> Result<Vec<[f64; 2]>, Error> {
        let mut s = self.build()?;
        s.fill();
        Ok(s.positions()
            .chunks_exact(2)
            .map(|p| [p[0], p[1]])
            .collect())
    }

    /// Check the options (once: the step never validates again) and allocate the grid.
    ///
    /// ```
    /// use poisson_tree::{Error, Options};
    /// assert!(matches!(Options::new(f64::NAN, 1.0, 1.0).build(), Err(Error::Width(w)) if w.is_nan()));
    /// assert!(matches!(Options::new(1e6, 1e6, 0.01).build(), Err(Error::TooManyCells(_))));
    /// assert!(matches!(Options::new(10.0, 10.0, 1.0).tries(0).build(), Err(Error::Tries(0))));
    /// ```
    pub fn build(self) -> Result<Sampler, Error> {
        self.build_seeded(self.seed.unwrap_or_else(entropy))
    }

    /// [`build`](Options::build) a sampler that fills only the inside of `shape` (src/shape.rs:
    /// polygons with holes, a mask, a closure), each of its pieces seeded when the sampler
    /// starts empty. Not with `wrap` ([`Error::ShapeUnsupported`]); with `maximal`, no point of
    /// the inside stays farther than `radius` from a sample (polygons and masks).
    ///
    /// ```
    /// use poisson_tree::{Options, Shape};
    /// // Two islands far apart: each gets points without a seed of the caller's.
    /// let island = |x: f64| vec![[x, 10.0], [x + 20.0, 10.0], [x + 20.0, 30.0], [x, 30.0]];
    /// let shape = Shape::polygons(vec![vec![island(5.0)], vec![island(70.0)]]);
    /// let mut s = Options::new(100.0, 40.0, 2.0).seed(5).build_within(&shape)?;
    /// s.fill();
    /// let left = s.positions_xy().iter().filter(|p| p[0] < 50.0).count();
    /// assert!(left > 20 && s.len() - left > 20);
    /// # Ok::<(), poisson_tree::Error>(())
    /// ```
    pub fn build_within(self, shape: &Shape) -> Result<Sampler, Error> {
        within(shape, || self.build())
    }

    /// [`build`](Options::build) seeded from a generator of your own: any [`rand::Rng`] (rand
    /// 0.10's name for what was `RngCore`; [`poisson_tree::rand`](crate::rand) is the version
    /// this crate uses). The sampler's own generator, xoshiro256++ ([`DefaultRng`](crate::DefaultRng)),
    /// takes its 256-bit state from `rng`, so the same state of your generator gives the same
    /// points, and one generator can drive many samplers; the `seed` option is not used. The hot
    /// loop keeps one concrete generator: a `Sampler` generic over its generator made a larger
    /// `.wasm` (docs/history.md), which the size budget does not have.
    ///
    /// ```
    /// use poisson_tree::{Options, rand::{SeedableRng, rngs::Xoshiro128PlusPlus}};
    /// let o = Options::new(100.0, 100.0, 5.0);
    /// let mut mine = Xoshiro128PlusPlus::seed_from_u64(9);
    /// let (mut a, mut b) = (o.build_from_rng(&mut mine)?, o.build_from_rng(&mut mine)?);
    /// assert!(a.fill() > 100 && b.fill() > 100);
    /// assert_ne!(a.positions(), b.positions()); // mine moved on between the two
    /// let mut c = o.build_from_rng(&mut Xoshiro128PlusPlus::seed_from_u64(9))?;
    /// c.fill();
    /// assert_eq!(a.positions(), c.positions()); // the same state, the same points
    /// # Ok::<(), poisson_tree::Error>(())
    /// ```
    pub fn build_from_rng<R: Rng + ?Sized>(self, rng: &mut R) -> Result<Sampler, Error> {
        self.check()?;
        self.assemble(crate::DefaultRng::from_rng(rng))
    }

    /// [`build`](Options::build) with the generator's seed given (the wasm binding draws it in
    /// JS, so the `.wasm` links no entropy source).
    #[cfg_attr(pt_size, optimize(size))]
    pub(crate) fn build_seeded(self, seed: u64) -> Result<Sampler, Error> {
        self.check()?;
        self.assemble(Gen::seed_from_u64(seed))
    }

    /// The fixed-radius sampler for these checked options.
    #[cfg_attr(pt_size, optimize(size))]
    fn assemble(self, rng: Gen) -> Result<Sampler, Error> {
        assemble(&self, Fixed::plan(&self)?, |_| Fixed::new(&self), rng)
    }
}

impl<F: RadiusField> VariableOptions<F> {
    /// Check the options ([`Options::check`] with `radius = r_min`, then [`Error::RadiusRange`]
    /// unless `r_min ≤ r_max ≤ MAX_RADIUS`, [`Error::Wrap`] with `wrap` on a side under
    /// `4 × r_max`, [`Error::VariableUnsupported`] with `non_crossing`,
    /// [`Error::Maximal`] with `maximal`) and build, seeded as [`Options::build`] is.
    pub fn build(self) -> Result<Sampler<Variable<F>>, Error> {
        let seed = self.options.seed.unwrap_or_else(entropy);
        self.build_seeded(seed)
    }

    /// [`build`](VariableOptions::build) inside `shape`, as [`Options::build_within`].
    pub fn build_within(self, shape: &Shape) -> Result<Sampler<Variable<F>>, Error> {
        within(shape, || self.build())
    }

    /// [`build`](VariableOptions::build) with the generator's seed given.
    #[cfg_attr(pt_size, optimize(size))]
    pub fn build_seeded(self, seed: u64) -> Result<Sampler<Variable<F>>, Error> {
        let o = self.options;
        o.check()?;
        if !(self.r_max >= o.radius && self.r_max <= crate::options::MAX_RADIUS) {
            return Err(Error::RadiusRange(self.r_max));
        }
        if o.wrap && (o.width < 4.0 * self.r_max || o.height < 4.0 * self.r_max) {
            return Err(Error::Wrap);
        }
        if o.non_crossing {
            return Err(Error::VariableUnsupported);
        }
        if o.maximal && self.field.raster().is_none() {
            return Err(Error::MaximalField);
        }
        let plan = Variable::<F>::plan(&o)?;
        let (r_max, field) = (self.r_max, self.field);
        assemble(
            &o,
            plan,
            |most| Variable::new(&o, r_max, field, most),
            Gen::seed_from_u64(seed),
        )
    }
}

impl<const D: usize> DimsOptions<D> {
    /// The whole set in one call, as `[f64; D]` arrays.
    ///
    /// ```
    /// let points = poisson_tree::DimsOptions::new([10.0], 1.0).seed(3).points()?;
    /// assert!(points.len() >= 5 && points.windows(2).all(|w| (w[0][0] - w[1][0]).abs() >= 1.0));
    /// # Ok::<(), poisson_tree::Error>(())
    /// ```
    pub fn points(self) -> Result<Vec<[f64; D]>, Error> {
        let mut s = self.build()?;
        s.fill();
        Ok(s.positions_d().to_vec())
    }

    /// Check the settings and build: each side finite and `> 0` ([`Error::Width`],
    /// [`Error::Height`], then [`Error::Extent`]), the radius, tries, cap and ε as
    /// [`Options::check`] has them, `wrap` with every side at least `4 × radius`, and neither
    /// `non_crossing` nor `maximal` ([`Error::PlaneOnly`]).
    ///
    /// ```
    /// use poisson_tree::{DimsOptions, Error};
    /// assert!(matches!(DimsOptions::new([1.0, 1.0, -2.0], 0.1).build(), Err(Error::Extent(2, v)) if v == -2.0));
    /// assert_eq!(poisson_tree::Options::new(9.0, 9.0, 1.0).maximal(true).depth(9.0).build().err(), Some(Error::PlaneOnly));
    /// ```
    pub fn build(self) -> Result<Sampler<Dims<D>>, Error> {
        let seed = self.options.seed.unwrap_or_else(entropy);
        self.build_seeded(seed)
    }

    /// The checks of [`build`](DimsOptions::build), without building.
    ///
    /// ```
    /// use poisson_tree::{DimsOptions, Error};
    /// assert_eq!(DimsOptions::new([4.0, 4.0, 4.0], 2.0).wrap(true).check(), Err(Error::Wrap));
    /// ```
    pub fn check(&self) -> Result<(), Error> {
        self.check_box(self.options.radius)?;
        Dims::<D>::sides(self).map(|_| ())
    }

    /// The checks every box shares, `wrap` against the largest radius `r_max`: all of
    /// [`check`](DimsOptions::check) but the grid's size.
    fn check_box(&self, r_max: f64) -> Result<(), Error> {
        const { assert!(D >= 1 && D <= 5, "DimsOptions: D from 1 to 5") };
        let o = &self.options;
        for (k, &e) in self.extent.iter().enumerate() {
            if !(e.is_finite() && e > 0.0) {
                return Err(match k {
                    0 => Error::Width(e),
                    1 => Error::Height(e),
                    _ => Error::Extent(k as u32, e),
                });
            }
        }
        o.check_settings()?;
        if o.non_crossing || o.maximal {
            return Err(Error::PlaneOnly);
        }
        if o.wrap && self.extent.iter().any(|&e| e < 4.0 * r_max) {
            return Err(Error::Wrap);
        }
        Ok(())
    }

    /// [`build`](DimsOptions::build) with the generator's seed given.
    pub fn build_seeded(self, seed: u64) -> Result<Sampler<Dims<D>>, Error> {
        self.check()?;
        let o = self.options;
        let plan = Dims::<D>::plan(&self)?;
        assemble(
            &o,
            plan,
            |_| Ok(Dims::new(&self)),
            rand::SeedableRng::seed_from_u64(seed),
        )
    }
}

impl<const D: usize, F: Fn([f64; D]) -> f64> DimsVariableOptions<D, F> {
    /// The whole set in one call, as `[f64; D]` arrays.
    pub fn points(self) -> Result<Vec<[f64; D]>, Error> {
        let mut s = self.build()?;
        s.fill();
        Ok(s.positions_d().to_vec())
    }

    /// The checks of [`build`](DimsVariableOptions::build), without building: those of
    /// [`DimsOptions::check`] with `radius = r_min`, then [`Error::RadiusRange`] unless
    /// `r_min ≤ r_max ≤ MAX_RADIUS`, [`Error::Wrap`] with `wrap` on a side under `4 × r_max`,
    /// and [`Error::TooManyCells`] for the grid padded as far as `r_max` reaches.
    ///
    /// ```
    /// use poisson_tree::{DimsOptions, Error};
    /// let o = DimsOptions::new([10.0, 10.0, 10.0], 2.0);
    /// assert_eq!(o.variable(1.0, |_: [f64; 3]| 1.0).check(), Err(Error::RadiusRange(1.0)));
    /// assert_eq!(o.wrap(true).variable(3.0, |_: [f64; 3]| 3.0).check(), Err(Error::Wrap));
    /// ```
    pub fn check(&self) -> Result<(), Error> {
        self.pad().map(|_| ())
    }

    /// The padding of the checked options, and the padded grid's cells.
    fn pad(&self) -> Result<(usize, usize), Error> {
        let r_min = self.dims.options.radius;
        if !(self.r_max >= r_min && self.r_max <= crate::options::MAX_RADIUS) {
            self.dims.check_box(r_min)?;
            return Err(Error::RadiusRange(self.r_max));
        }
        self.dims.check_box(self.r_max)?;
        let pad = Field::<F>::pad(self.r_max, Dims::<D>::cell_for(r_min), Dims::<D>::PAD);
        Dims::<D>::padded(&self.dims, pad).map(|(_, padded)| (pad, padded))
    }

    /// Check and build, seeded as [`DimsOptions::build`] is.
    pub fn build(self) -> Result<Sampler<Dims<D, Field<F>>>, Error> {
        let seed = self.dims.options.seed.unwrap_or_else(entropy);
        self.build_seeded(seed)
    }

    /// [`build`](DimsVariableOptions::build) with the generator's seed given.
    #[cfg_attr(pt_size, optimize(size))]
    pub fn build_seeded(self, seed: u64) -> Result<Sampler<Dims<D, Field<F>>>, Error> {
        let (pad, padded) = self.pad()?;
        let mut plan = Dims::<D>::plan_padded(&self.dims, pad)?;
        [plan.bytes[4], plan.bytes[5]] = Field::<F>::bytes_for(padded, plan.most);
        let (dims, r_max, field) = (self.dims, self.r_max, self.field);
        assemble(
            &dims.options,
            plan,
            |most| {
                let var = Field::new(field, r_max, padded, most);
                Ok(Dims::with(&dims, pad, var))
            },
            rand::SeedableRng::seed_from_u64(seed),
        )
    }
}
