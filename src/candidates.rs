//! Where the candidates around an active point come from, and the random numbers behind them.
//!
//! Classic Bridson draws each candidate uniformly by *area* in the annulus `r ≤ d < 2r`. One
//! 64-bit draw gives both coordinates, with no rejection loop (whose misses, about 4 in 10,
//! were branch mispredictions) and no libm (`sin`/`cos` may differ by an ulp between native and wasm):
//!
//! ```text
//!          .-~~~~~~~-.
//!       .'   .-~~~-.   '.      inner circle r, outer 2r
//!      /   .'       '.   \
//!     |   |     p-----|--* |   * = p + d·(cos a, sin a), d = r·sqrt(1 + 3u), u in [0, 1):
//!      \   '.       .'   /     d² is uniform in [r², 4r²), i.e. uniform by area (mean 14r/9)
//!       '.   '-~~~-'   .'      a: the top 8 bits pick one of 256 table directions, the
//!          '-~~~~~~~-'         low 24 bits turn it by θ < 2π/256 (a short series)
//! ```
//!
//! The dense scheme (Martin Roberts, 2019) puts candidates at distance `r(1 + ε)`, stepping round
//! at `2π/k`, with fast-2d-poisson-disk-sampling's stateful angle: each active point keeps its
//! heading and tries spent across picks (see [`Scheme::Dense`]). They hug the disc of the active
//! point, so sets pack denser (ρ ≈ 0.87 against 0.73 classic) and, since every edge is shorter
//! than `√2·r`, no two parent→child edges can cross.

use crate::math;
use alloc::boxed::Box;
use rand::Rng;
use rand::rngs::Xoshiro256PlusPlus;

/// The generator: named and portable (`SmallRng` may change between platforms and versions),
/// and 64 bits per call of plain 64-bit arithmetic, which wasm has natively.
pub type DefaultRng = Xoshiro256PlusPlus;
pub(crate) type Gen = DefaultRng;

/// How candidates around an active point are drawn.
///
/// ```
/// use poisson_tree::{Options, Scheme};
/// let s = Options::new(50.0, 50.0, 2.0).scheme(Scheme::Dense).seed(3).build().unwrap();
/// assert_eq!(s.scheme(), Scheme::Dense);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[non_exhaustive]
pub enum Scheme {
    /// Bridson 2007: `k` candidates uniform by area in `[r, 2r)`. The default.
    #[default]
    Classic,
    /// Roberts 2019: candidates at distance `r(1 + ε)`, `2π/k` apart, with the stateful angle
    /// of fast-2d-poisson-disk-sampling. An active point's first pick starts within ±120° of
    /// the direction it grew in (random for a seed); each success moves its heading on by 60°
    /// plus up to one step and costs `k/6 + 1` tries (the child blocks that arc); it retires
    /// once `k` tries are spent, over all its picks. About 25 candidates per point, against 40
    /// with a fresh random start and `k` tries at every pick, at the same density.
    Dense,
}

/// The ε of the dense scheme: candidates sit at `r·(1 + DENSE_EPSILON)`. Their distance to
/// their own parent, squared, is then `r²(1 + 2ε)`, past the `f32` test's margin (`1e-5` of
/// `r²`), so the grid's fast test settles the parent; at the former 1e-7 it sent every
/// candidate it tested on to the exact `f64` test. The sets changed with it, their density did
/// not (docs/performance.md).
/// ```
/// use poisson_tree::{DENSE_EPSILON, Options, Scheme};
/// let mut s = Options::new(50.0, 50.0, 2.0).scheme(Scheme::Dense).seed(4).build().unwrap();
/// let (a, b) = (s.next().unwrap(), s.next().unwrap());
/// assert!(((b.x - a.x).hypot(b.y - a.y) - 2.0 * (1.0 + DENSE_EPSILON)).abs() < 1e-9);
/// ```
pub const DENSE_EPSILON: f64 = 1e-5;

/// A uniform float in `[0, 1)` from 32 random bits (the resolution is `1/2³²` of the range,
/// far below a pixel). For the random first seed.
#[inline]
pub(crate) fn unit(rng: &mut Gen) -> f64 {
    f64::from(rng.next_u32()) * (1.0 / 4_294_967_296.0)
}

/// A uniform integer in `0..n` (`n > 0`), exactly uniform: Lemire's multiply-shift with
/// rejection of the short tail.
#[inline]
pub(crate) fn below(rng: &mut Gen, n: u32) -> u32 {
    let mut m = u64::from(rng.next_u32()) * u64::from(n);
    if (m as u32) < n {
        let floor = n.wrapping_neg() % n;
        while (m as u32) < floor {
            m = u64::from(rng.next_u32()) * u64::from(n);
        }
    }
    (m >> 32) as u32
}

/// Directions for candidates: the unit vectors at `i·2π/256`, and a short series for the rest
/// of a 32-bit angle. No rejection loop, so no unpredictable branch per candidate.
#[derive(Clone)]
#[doc(hidden)]
pub struct Compass {
    /// `(cos, sin)` of `i·2π/256`.
    table: Box<[[f64; 2]; 256]>,
}

impl core::fmt::Debug for Compass {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str("Compass")
    }
}

impl Compass {
    /// The bytes of its table (one allocation).
    pub(crate) const BYTES: usize = 256 * size_of::<[f64; 2]>();

    /// The first quadrant by repeated rotation (error ~64 ulp), the others by exact symmetry.
    pub(crate) fn new() -> Compass {
        let mut table = Box::new([[0.0; 2]; 256]);
        let step = Rotation::new(256);
        let mut v = (1.0, 0.0);
        for i in 0..64 {
            let (c, s) = v;
            table[i] = [c, s];
            table[i + 64] = [-s, c];
            table[i + 128] = [-c, -s];
            table[i + 192] = [s, -c];
            v = step.apply(v);
        }
        Compass { table }
    }

    /// The unit vector at angle `a · 2π/2³²`: a table entry for the top 8 bits, rotated by the
    /// low 24 bits' angle θ < 2π/256, with the series to θ⁴ and θ⁵ (error below 3e-13: far
    /// under the 2⁻³² resolution of the radius draw).
    #[inline]
    pub(crate) fn unit_vector(&self, a: u32) -> (f64, f64) {
        let [c0, s0] = self.table[(a >> 24) as usize];
        let t = f64::from(a & 0x00ff_ffff) * (core::f64::consts::TAU / 4_294_967_296.0);
        let t2 = t * t;
        // Horner with reciprocal constants: a division costs several products.
        let c1 = 1.0 + t2 * (-1.0 / 2.0 + t2 * (1.0 / 24.0));
        let s1 = t * (1.0 + t2 * (-1.0 / 6.0 + t2 * (1.0 / 120.0)));
        (c0 * c1 - s0 * s1, s0 * c1 + c0 * s1)
    }

    /// An offset uniform by area in the annulus `r ≤ d < 2r`: a uniform angle, and the radius
    /// `r·sqrt(1 + 3u)` that makes `d²` uniform in `[r², 4r²)`. One `u64` per candidate.
    #[inline]
    pub(crate) fn annulus(&self, rng: &mut Gen, r: f64) -> (f64, f64) {
        // One draw: the high half is the angle, the low half the radius.
        let bits = rng.next_u64();
        let (ux, uy) = self.unit_vector((bits >> 32) as u32);
        let u = f64::from(bits as u32) * (1.0 / 4_294_967_296.0);
        let d = r * math::sqrt(1.0 + 3.0 * u);
        (ux * d, uy * d)
    }

    /// A uniformly random direction, as a unit vector.
    #[inline]
    pub(crate) fn direction(&self, rng: &mut Gen) -> (f64, f64) {
        self.unit_vector(rng.next_u32())
    }
}

/// The rotation by `2π/k` that steps the dense scheme from one candidate to the next.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Rotation {
    pub(crate) cos: f64,
    pub(crate) sin: f64,
}

impl Rotation {
    /// Without `f64::sin_cos`: the platform's libm may differ by an ulp between native and
    /// wasm (breaking seed-for-seed determinism) and links kilobytes into the `.wasm`. Instead, a
    /// Taylor series for `θ/256` (error below 1e-19) and 8 angle doublings (error ~1e-14).
    /// Out of line where two samplers use it (the `variable` build): one copy in the `.wasm`.
    #[cfg_attr(feature = "variable", inline(never))]
    pub(crate) fn new(tries: u32) -> Rotation {
        let a = core::f64::consts::TAU / f64::from(tries) / 256.0;
        let a2 = a * a;
        let mut cos = 1.0 - a2 / 2.0 * (1.0 - a2 / 12.0 * (1.0 - a2 / 30.0 * (1.0 - a2 / 56.0)));
        let mut sin = a * (1.0 - a2 / 6.0 * (1.0 - a2 / 20.0 * (1.0 - a2 / 42.0)));
        for _ in 0..8 {
            (cos, sin) = (cos * cos - sin * sin, 2.0 * sin * cos);
        }
        Rotation { cos, sin }
    }

    /// Rotate `(x, y)` by the step angle.
    #[inline]
    pub(crate) fn apply(self, (x, y): (f64, f64)) -> (f64, f64) {
        (x * self.cos - y * self.sin, x * self.sin + y * self.cos)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rotation_matches_libm_and_stays_unit() {
        for k in [1, 2, 3, 7, 30, 100, 10_000] {
            let r = Rotation::new(k);
            let (s, c) = (core::f64::consts::TAU / f64::from(k)).sin_cos();
            assert!(
                (r.cos - c).abs() < 1e-12 && (r.sin - s).abs() < 1e-12,
                "k = {k}"
            );
            let mut v = (1.0, 0.0);
            for _ in 0..k {
                v = r.apply(v);
            }
            assert!(
                (v.0 - 1.0).abs() < 1e-9 && v.1.abs() < 1e-9,
                "k = {k}: {v:?} after a full turn"
            );
        }
    }
}
