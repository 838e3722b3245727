//! Positions in any dimension: what the one driver (src/driver.rs) does with a position, written
//! once for the plane's `(f64, f64)` (the fixed and variable radius, src/neighbourhood/) and for
//! `[f64; D]` (a box in `D` dimensions, src/neighbourhood/dims.rs). The point store keeps `D`
//! coordinates a point, flat; the classic candidates are uniform by volume in the shell
//! `[r, 2r)` in every dimension; the dense scheme's are on the sphere of radius `r(1 + ε)`.
//!
//! ```text
//!   classic, D dimensions:  d = r · (1 + (2^D − 1)·u)^(1/D), u uniform in [0, 1):
//!                           d^D uniform in [r^D, (2r)^D), i.e. uniform by volume in the shell
//!   direction, 3-D:         z uniform in [−1, 1), the angle round z uniform (Archimedes: the
//!                           sphere's area is uniform in z), so no rejection and no libm
//!   direction, D ≥ 4:       a point uniform in the ball of radius 2r by rejection from its
//!                           cube, kept when it lies in the shell (16 % to 46 % are)
//! ```

use alloc::vec::Vec;
use core::fmt::Debug;
use rand::Rng;

use crate::candidates::{Compass, Gen, unit};
use crate::math;
use crate::step::Point;

mod sealed {
    pub trait Sealed {}
}

/// A point placed by a sampler in `D` dimensions ([`Options::depth`](crate::Options::depth),
/// [`DimsOptions`](crate::DimsOptions)): [`Point`] with `D` coordinates.
///
/// ```
/// let mut s = poisson_tree::Options::new(10.0, 10.0, 1.0).seed(1).depth(10.0).build()?;
/// let p = s.next().unwrap();
/// assert!(p.is_seed() && p.at.iter().all(|&c| (0.0..10.0).contains(&c)));
/// # Ok::<(), poisson_tree::Error>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointD<const D: usize> {
    /// Its index: its coordinates are `positions()[D·index .. D·index + D]`.
    pub index: u32,
    /// Position.
    pub at: [f64; D],
    /// The active point it grew from; [`NO_PARENT`](crate::NO_PARENT) for a seed.
    pub parent: u32,
    /// Inherited from the parent; a seed's group is the one it was added with.
    pub group: u32,
}

impl<const D: usize> PointD<D> {
    /// Whether it is a seed: placed with no parent.
    #[must_use]
    pub fn is_seed(&self) -> bool {
        self.parent == crate::NO_PARENT
    }
}

/// A position (and an offset) in the driver: `(f64, f64)` in the plane, `[f64; D]` in a box of
/// `D` dimensions. Sealed: the driver's own vocabulary.
#[doc(hidden)]
pub trait Coords: sealed::Sealed + Copy + PartialEq + Debug {
    /// The dimension.
    const D: usize;
    /// What a step reports: [`Point`] in the plane, [`PointD`] otherwise.
    type Point: Copy + PartialEq + Debug;
    /// `self + o`.
    fn add(self, o: Self) -> Self;
    /// Point `i` of a flat array of `D` coordinates a point.
    fn read(flat: &[f64], i: usize) -> Self;
    /// Append to a flat array.
    fn write(self, flat: &mut Vec<f64>);
    /// The point reported for position `self`.
    fn point(self, index: u32, parent: u32, group: u32) -> Self::Point;
    /// A classic candidate's offset: uniform by volume in the shell `[r, 2r)`.
    fn shell(compass: &Compass, rng: &mut Gen, r: f64) -> Self;
    /// An offset from the plane's walk (the dense scheme's stateful heading, a plane's): a
    /// plane's own, the first two coordinates of a box's.
    fn from_plane(o: (f64, f64)) -> Self;
    /// The first two coordinates: what a shape (a plane's) tests.
    fn plane(self) -> (f64, f64);
    /// One step's dense candidates on the sphere ([`Sphere`]), for a neighbourhood that keeps no
    /// heading (`Neighbourhood::WALKS`).
    type Sphere;
    /// Where such a step's candidates begin, `d` out.
    fn sphere(compass: &Compass, rng: &mut Gen, tries: u32, d: f64) -> Self::Sphere;
    /// The next of them.
    fn on_sphere(s: &mut Self::Sphere, compass: &Compass, rng: &mut Gen) -> Option<Self>;
}

impl sealed::Sealed for (f64, f64) {}

impl Coords for (f64, f64) {
    const D: usize = 2;
    type Point = Point;

    #[inline(always)]
    fn add(self, o: Self) -> Self {
        (self.0 + o.0, self.1 + o.1)
    }

    #[inline(always)]
    fn read(flat: &[f64], i: usize) -> Self {
        (flat[2 * i], flat[2 * i + 1])
    }

    #[inline(always)]
    fn write(self, flat: &mut Vec<f64>) {
        flat.extend_from_slice(&[self.0, self.1]);
    }

    #[inline(always)]
    fn point(self, index: u32, parent: u32, group: u32) -> Point {
        Point {
            index,
            x: self.0,
            y: self.1,
            parent,
            group,
        }
    }

    #[inline(always)]
    fn shell(compass: &Compass, rng: &mut Gen, r: f64) -> Self {
        compass.annulus(rng, r)
    }

    #[inline(always)]
    fn from_plane(o: (f64, f64)) -> Self {
        o
    }

    #[inline(always)]
    fn plane(self) -> (f64, f64) {
        self
    }

    // The plane's neighbourhoods walk (`WALKS`), so the driver never asks them for a sphere;
    // these are the 2-D box's, for the one driver's code to hold for every position type.
    type Sphere = Sphere<2>;

    fn sphere(compass: &Compass, rng: &mut Gen, tries: u32, d: f64) -> Sphere<2> {
        Sphere::start(compass, rng, tries, d)
    }

    fn on_sphere(s: &mut Sphere<2>, compass: &Compass, rng: &mut Gen) -> Option<Self> {
        s.next(compass, rng).map(|[x, y]| (x, y))
    }
}

impl<const D: usize> sealed::Sealed for [f64; D] {}

impl<const D: usize> Coords for [f64; D] {
    const D: usize = D;
    type Point = PointD<D>;

    #[inline(always)]
    fn add(self, o: Self) -> Self {
        core::array::from_fn(|k| self[k] + o[k])
    }

    #[inline(always)]
    fn read(flat: &[f64], i: usize) -> Self {
        core::array::from_fn(|k| flat[D * i + k])
    }

    #[inline(always)]
    fn write(self, flat: &mut Vec<f64>) {
        flat.extend_from_slice(&self);
    }

    #[inline(always)]
    fn point(self, index: u32, parent: u32, group: u32) -> PointD<D> {
        PointD {
            index,
            at: self,
            parent,
            group,
        }
    }

    #[inline]
    fn shell(compass: &Compass, rng: &mut Gen, r: f64) -> Self {
        match D {
            1 => {
                let bits = rng.next_u64();
                let d = r * (1.0 + f64::from(bits as u32) * (1.0 / 4_294_967_296.0));
                core::array::from_fn(|_| if bits >> 63 == 0 { d } else { -d })
            }
            2 => {
                let (x, y) = compass.annulus(rng, r);
                core::array::from_fn(|k| if k == 0 { x } else { y })
            }
            3 => {
                let u = direction3(compass, rng);
                let d = r * cbrt_1_8(1.0 + 7.0 * unit(rng));
                core::array::from_fn(|k| u[k] * d)
            }
            _ => in_shell(rng, r),
        }
    }

    #[inline(always)]
    fn from_plane((x, y): (f64, f64)) -> Self {
        core::array::from_fn(|k| match k {
            0 => x,
            1 => y,
            _ => 0.0,
        })
    }

    #[inline(always)]
    fn plane(self) -> (f64, f64) {
        (self[0], if D > 1 { self[1] } else { 0.0 })
    }

    type Sphere = Sphere<D>;

    #[inline(always)]
    fn sphere(compass: &Compass, rng: &mut Gen, tries: u32, d: f64) -> Sphere<D> {
        Sphere::start(compass, rng, tries, d)
    }

    #[inline(always)]
    fn on_sphere(s: &mut Sphere<D>, compass: &Compass, rng: &mut Gen) -> Option<Self> {
        s.next(compass, rng)
    }
}

/// The cube root of `x` in `[1, 8)`, in `[1, 2)`: a cubic's start (Chebyshev-interpolated, within
/// 1.4 %) and two Halley steps (cubic convergence: to the last place). Plain arithmetic, so the
/// same natively and in wasm, and none of libm's `cbrt` (which brings a software `fma` into the
/// `.wasm`: docs/performance.md, Size).
#[inline]
fn cbrt_1_8(x: f64) -> f64 {
    let mut y = 0.716_734_641_860_441
        + x * (0.328_836_454_463_148_4
            + x * (-0.034_026_053_652_905_08 + x * 0.001_627_495_338_033_107));
    for _ in 0..2 {
        let y3 = y * y * y;
        y *= (y3 + 2.0 * x) / (2.0 * y3 + x);
    }
    y.clamp(1.0, f64::from_bits(2f64.to_bits() - 1))
}

/// A uniform direction in 3-D: `z` uniform in `[−1, 1)` and the angle round it (one draw).
#[inline]
fn direction3(compass: &Compass, rng: &mut Gen) -> [f64; 3] {
    let bits = rng.next_u64();
    let (c, s) = compass.unit_vector((bits >> 32) as u32);
    let z = 2.0 * (f64::from(bits as u32) * (1.0 / 4_294_967_296.0)) - 1.0;
    let rho = math::sqrt((1.0 - z * z).max(0.0));
    [rho * c, rho * s, z]
}

/// An offset uniform by volume in the shell `[r, 2r)` in `D ≥ 4` dimensions: uniform in the
/// cube `[−2r, 2r)^D` until it lies in the shell.
#[inline(never)]
fn in_shell<const D: usize>(rng: &mut Gen, r: f64) -> [f64; D] {
    loop {
        let v: [f64; D] = core::array::from_fn(|_| 2.0 * unit(rng) - 1.0);
        let s: f64 = v.iter().map(|c| c * c).sum();
        if (0.25..1.0).contains(&s) {
            return core::array::from_fn(|k| v[k] * 2.0 * r);
        }
    }
}

/// A uniform direction in `D ≥ 4` dimensions: uniform in the unit ball (by rejection from its
/// cube, away from the centre), scaled to length 1.
#[inline(never)]
fn direction<const D: usize>(rng: &mut Gen) -> [f64; D] {
    loop {
        let v: [f64; D] = core::array::from_fn(|_| 2.0 * unit(rng) - 1.0);
        let s: f64 = v.iter().map(|c| c * c).sum();
        if (1e-6..1.0).contains(&s) {
            let n = math::sqrt(s);
            return core::array::from_fn(|k| v[k] / n);
        }
    }
}

/// The golden angle as a fraction of a turn, in 2⁻³²: `(2 − φ) · 2³²`.
const GOLDEN: u32 = 1_640_531_527;

/// The dense scheme's candidates in a box of `D` dimensions, one step's: `k` directions that
/// cover the sphere, turned at random, each `r(1 + ε)` out. 3-D: the spherical Fibonacci
/// lattice of `k` points (`z` evenly spaced, the angle round it by the golden angle) under a
/// random rotation; 2-D: `k` directions `2π/k` apart from a random one; 1-D: the two
/// directions; `D ≥ 4`: `k` random directions. Stateless from pick to pick (the plane's
/// stateful heading is the plane's: src/scheme/dense.rs).
#[doc(hidden)]
pub struct Sphere<const D: usize> {
    j: u32,
    tries: u32,
    d: f64,
    /// 3-D: the rotation's rows; 2-D: the start angle in its first entry's bits.
    turn: [[f64; 3]; 3],
    start: u32,
}

impl<const D: usize> Sphere<D> {
    /// One step's candidates at distance `d`.
    #[inline]
    pub(crate) fn start(compass: &Compass, rng: &mut Gen, tries: u32, d: f64) -> Sphere<D> {
        let mut turn = [[0.0; 3]; 3];
        let mut start = 0;
        if D == 3 {
            // A uniform rotation: a uniform unit quaternion (Shoemake 1992), as a matrix.
            let u1 = unit(rng);
            let (a, b) = (math::sqrt(1.0 - u1), math::sqrt(u1));
            let (c2, s2) = compass.unit_vector(rng.next_u32());
            let (c3, s3) = compass.unit_vector(rng.next_u32());
            let (x, y, z, w) = (a * s2, a * c2, b * s3, b * c3);
            turn = [
                [
                    1.0 - 2.0 * (y * y + z * z),
                    2.0 * (x * y - z * w),
                    2.0 * (x * z + y * w),
                ],
                [
                    2.0 * (x * y + z * w),
                    1.0 - 2.0 * (x * x + z * z),
                    2.0 * (y * z - x * w),
                ],
                [
                    2.0 * (x * z - y * w),
                    2.0 * (y * z + x * w),
                    1.0 - 2.0 * (x * x + y * y),
                ],
            ];
        } else if D <= 2 {
            start = rng.next_u32();
        }
        Sphere {
            j: 0,
            tries: if D == 1 { tries.min(2) } else { tries },
            d,
            turn,
            start,
        }
    }

    /// The next candidate's offset, or `None` once the tries are spent.
    #[inline]
    pub(crate) fn next(&mut self, compass: &Compass, rng: &mut Gen) -> Option<[f64; D]> {
        if self.j == self.tries {
            return None;
        }
        let j = self.j;
        self.j += 1;
        let d = self.d;
        Some(match D {
            1 => core::array::from_fn(|_| if (self.start >> 31) ^ j == 0 { d } else { -d }),
            2 => {
                let step = (u64::from(j) << 32) / u64::from(self.tries);
                let (c, s) = compass.unit_vector(self.start.wrapping_add(step as u32));
                core::array::from_fn(|k| if k == 0 { c * d } else { s * d })
            }
            3 => {
                let z = 1.0 - (2.0 * f64::from(j) + 1.0) / f64::from(self.tries);
                let rho = math::sqrt((1.0 - z * z).max(0.0));
                let (c, s) = compass.unit_vector(j.wrapping_mul(GOLDEN));
                let v = [rho * c, rho * s, z];
                let t = &self.turn;
                core::array::from_fn(|k| (t[k][0] * v[0] + t[k][1] * v[1] + t[k][2] * v[2]) * d)
            }
            _ => {
                let u: [f64; D] = direction(rng);
                core::array::from_fn(|k| u[k] * d)
            }
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    /// Classic candidates in 3-D and 4-D: every one in `[r, 2r)`, `d^D` uniform in
    /// `[r^D, (2r)^D)` (by volume: its quartiles), directions without a bias (each axis's mean
    /// near 0, its mean square near 1/D).
    #[test]
    fn the_shell_is_uniform_by_volume_in_every_direction() {
        fn check<const D: usize>() {
            let (compass, mut rng, r) = (Compass::new(), Gen::seed_from_u64(3), 1.5);
            let n = 200_000;
            let mut vol = Vec::with_capacity(n);
            let (mut mean, mut square) = ([0.0; D], [0.0; D]);
            for _ in 0..n {
                let o = <[f64; D]>::shell(&compass, &mut rng, r);
                let d = o.iter().map(|c| c * c).sum::<f64>().sqrt();
                assert!(d >= r && d < 2.0 * r, "{D}-D: {d}");
                vol.push(((d / r).powi(D as i32) - 1.0) / (2f64.powi(D as i32) - 1.0));
                for k in 0..D {
                    mean[k] += o[k] / d / n as f64;
                    square[k] += (o[k] / d).powi(2) / n as f64;
                }
            }
            vol.sort_by(f64::total_cmp);
            for q in [0.25, 0.5, 0.75] {
                let at = vol[(q * n as f64) as usize];
                assert!((at - q).abs() < 0.01, "{D}-D: quantile {q} at {at}");
            }
            for k in 0..D {
                assert!(mean[k].abs() < 0.01, "{D}-D: axis {k} mean {}", mean[k]);
                let want = 1.0 / D as f64;
                assert!(
                    (square[k] - want).abs() < 0.01,
                    "{D}-D: axis {k}: {}",
                    square[k]
                );
            }
        }
        check::<3>();
        check::<4>();
    }

    #[test]
    fn the_cube_root_is_exact_to_the_last_places_over_its_range() {
        let mut worst: f64 = 0.0;
        for i in 0..=70_000 {
            let x = 1.0 + 7.0 * f64::from(i) / 70_001.0;
            let y = cbrt_1_8(x);
            assert!((1.0..2.0).contains(&y), "{x}: {y}");
            worst = worst.max((y - x.cbrt()).abs() / x.cbrt());
        }
        assert!(worst < 1e-15, "worst relative error {worst}");
    }

    /// The dense scheme's 3-D directions: `k` of them, each at `r(1 + ε)`, spread over the
    /// sphere (no two within half the spacing `√(4π/k)`, and every direction within that
    /// spacing of one of them), turned afresh at each step.
    #[test]
    fn the_sphere_lattice_covers_the_sphere() {
        let (compass, mut rng) = (Compass::new(), Gen::seed_from_u64(4));
        let k = 30;
        let spacing = (4.0 * core::f64::consts::PI / f64::from(k)).sqrt();
        let mut first = None;
        for step in 0..20 {
            let mut s = <[f64; 3]>::sphere(&compass, &mut rng, k, 2.0);
            let mut dirs = Vec::new();
            while let Some(o) = <[f64; 3]>::on_sphere(&mut s, &compass, &mut rng) {
                let d = o.iter().map(|c| c * c).sum::<f64>().sqrt();
                assert!((d - 2.0).abs() < 2e-10, "{d}");
                dirs.push(o.map(|c| c / d));
            }
            assert_eq!(dirs.len(), k as usize);
            let angle = |a: &[f64; 3], b: &[f64; 3]| {
                (a[0] * b[0] + a[1] * b[1] + a[2] * b[2])
                    .clamp(-1.0, 1.0)
                    .acos()
            };
            for (i, a) in dirs.iter().enumerate() {
                for b in &dirs[..i] {
                    assert!(angle(a, b) > 0.5 * spacing, "step {step}: two too close");
                }
            }
            for _ in 0..500 {
                let v = <[f64; 3]>::shell(&compass, &mut rng, 1.0);
                let n = v.iter().map(|c| c * c).sum::<f64>().sqrt();
                let v = v.map(|c| c / n);
                let nearest = dirs.iter().map(|a| angle(a, &v)).fold(f64::MAX, f64::min);
                assert!(
                    nearest < spacing,
                    "step {step}: a direction {nearest} rad from all"
                );
            }
            if step == 0 {
                first = Some(dirs[0]);
            } else {
                assert_ne!(first, Some(dirs[0]), "the lattice is turned afresh");
            }
        }
    }
}
