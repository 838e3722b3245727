//! Where the candidates around an active point come from, and the random numbers behind them.
//!
//! Classic Bridson draws each candidate uniformly by *area* in the annulus `r ≤ d < 2r`.
//! Instead of `sqrt`, `sin` and `cos` we draw from the bounding square and keep what falls in
//! the ring (it keeps 3π/16 ≈ 59 % of the draws):
//!
//! ```text
//!   +-----------------+   (dx, dy) uniform in [-2r, 2r)²
//!   |    .-------.    |   keep if r² ≤ dx² + dy² < 4r²
//!   |  /  .-----.  \  |   mean kept distance: 14r/9
//!   | |  |   p   |  | |   rejected draws are not "tries":
//!   |  \  '-----'  /  |   a try is one candidate in the ring
//!   |    '-------'    |
//!   +-----------------+
//! ```
//!
//! The dense scheme (Martin Roberts, 2019) puts the `k` candidates at evenly spaced angles from a
//! random start, all at distance `r(1 + ε)`: they hug the disc of the active point, so sets pack
//! denser (ρ ≈ 0.87 against 0.73 classic) and, since every edge is shorter than `√2·r`, no two
//! parent→child edges can cross.

use rand::Rng;
use rand::rngs::Xoshiro128PlusPlus;

/// How candidates around an active point are drawn.
///
/// ```
/// use poisson_tree::{Options, Scheme};
/// let s = Options::new(50.0, 50.0, 2.0).scheme(Scheme::Dense).seed(3).build().unwrap();
/// assert_eq!(s.scheme(), Scheme::Dense);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Scheme {
    /// Bridson 2007: `k` candidates uniform by area in `[r, 2r)`. The default.
    #[default]
    Classic,
    /// Roberts 2019: `k` candidates at evenly spaced angles at distance `r(1 + ε)`.
    Dense,
}

/// The ε of the dense scheme: candidates sit at `r·(1 + DENSE_EPSILON)`.
///
/// ```
/// use poisson_tree::{DENSE_EPSILON, Options, Scheme};
/// let mut s = Options::new(50.0, 50.0, 2.0).scheme(Scheme::Dense).seed(4).build().unwrap();
/// let (a, b) = (s.next().unwrap(), s.next().unwrap());
/// assert!(((b.x - a.x).hypot(b.y - a.y) - 2.0 * (1.0 + DENSE_EPSILON)).abs() < 1e-9);
/// ```
pub const DENSE_EPSILON: f64 = 1e-7;

/// A uniform float in `[0, 1)` from 32 random bits (the resolution is `1/2³²` of the range,
/// far below a pixel; one `u32` keeps the wasm build free of 64-bit generator work).
#[inline]
pub(crate) fn unit(rng: &mut Xoshiro128PlusPlus) -> f64 {
    f64::from(rng.next_u32()) * (1.0 / 4_294_967_296.0)
}

/// A uniform integer in `0..n` (`n > 0`), exactly uniform: Lemire's multiply-shift with
/// rejection of the short tail.
#[inline]
pub(crate) fn below(rng: &mut Xoshiro128PlusPlus, n: u32) -> u32 {
    let mut m = u64::from(rng.next_u32()) * u64::from(n);
    if (m as u32) < n {
        let floor = n.wrapping_neg() % n;
        while (m as u32) < floor {
            m = u64::from(rng.next_u32()) * u64::from(n);
        }
    }
    (m >> 32) as u32
}

/// An offset uniform by area in the annulus `r ≤ d < 2r`, with `r2 = r²`.
#[inline]
pub(crate) fn annulus(rng: &mut Xoshiro128PlusPlus, r: f64, r2: f64) -> (f64, f64) {
    loop {
        let dx = r * (4.0 * unit(rng) - 2.0);
        let dy = r * (4.0 * unit(rng) - 2.0);
        let d2 = dx * dx + dy * dy;
        if d2 >= r2 && d2 < 4.0 * r2 {
            return (dx, dy);
        }
    }
}

/// A uniformly random direction, as a unit vector (rejection from the unit disc, then scaled).
#[inline]
pub(crate) fn direction(rng: &mut Xoshiro128PlusPlus) -> (f64, f64) {
    loop {
        let x = 2.0 * unit(rng) - 1.0;
        let y = 2.0 * unit(rng) - 1.0;
        let d2 = x * x + y * y;
        if d2 > 1e-6 && d2 <= 1.0 {
            let inv = 1.0 / d2.sqrt();
            return (x * inv, y * inv);
        }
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
    /// wasm (breaking seed-for-seed determinism) and links 7 KB into the `.wasm`. Instead, a
    /// Taylor series for `θ/256` (error below 1e-19) and 8 angle doublings (error ~1e-14).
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
