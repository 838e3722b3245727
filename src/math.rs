//! The float functions the sampler needs that `core` lacks: std's where there is std, libm's
//! without it. All are exact (sqrt is correctly rounded by IEEE 754, ceil and floor have one answer), so a
//! seed gives the same points with and without std; wasm32's std uses the same libm code.

#[cfg(feature = "std")]
#[inline(always)]
pub(crate) fn sqrt(x: f64) -> f64 {
    x.sqrt()
}

#[cfg(feature = "std")]
#[inline(always)]
pub(crate) fn sqrtf(x: f32) -> f32 {
    x.sqrt()
}

#[cfg(feature = "std")]
#[inline(always)]
pub(crate) fn ceil(x: f64) -> f64 {
    x.ceil()
}

#[cfg(feature = "std")]
#[inline(always)]
pub(crate) fn floor(x: f64) -> f64 {
    x.floor()
}

#[cfg(not(feature = "std"))]
pub(crate) use libm::{ceil, floor, sqrt, sqrtf};

/// `v` if it is below `edge` (> 0), else the float just below `edge`. `u · edge` with `u < 1`
/// rounds below `edge` for every normal `edge` (`u ≤ 1 − 2⁻³²`, far more than an ulp), but for a
/// subnormal one it can round up to `edge` itself, outside `[0, edge)`.
#[inline]
pub(crate) fn below(v: f64, edge: f64) -> f64 {
    if v < edge {
        v
    } else {
        f64::from_bits(edge.to_bits() - 1)
    }
}
