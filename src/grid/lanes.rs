//! The grid's two hot loops in four-lane SIMD: a row of [`Grid::gather7`](super::Grid::gather7)'s
//! window (eight cells' offsets from the gathering point, and a bit mask of those within reach),
//! and four gathered points against a candidate ([`Near::blocked`](super::Near::blocked)).
//!
//! SSE2 on x86-64 (every x86-64 has it), SIMD128 on wasm (this crate's wasm builds turn it on,
//! .cargo/config.toml), plain code elsewhere. All three do the same `f32` operations in the same
//! order (an add, then `x·x + y·y` with no fused multiply-add), each correctly rounded, so they
//! give the same bits: the golden hashes are equal native and wasm, and a test below checks the
//! plain code against this machine's.
//!
//! Why by hand: written as arrays, LLVM vectorised the distances but spent more on turning eight
//! comparisons into `bool`s and appending them than on the arithmetic, and the dense scheme at
//! low k spent much of its time there (callgrind: docs/history.md, session 10). The candidate
//! test was a scalar loop with an exit in it.

/// The offsets of a row's eight cells, `lx + cols` and `ly + dy`, in `x` and `y`; returns bit
/// `k` set where `x[k]² + y[k]² < max`.
#[inline(always)]
pub(super) fn row(
    (lx, ly): (&[f32; 8], &[f32; 8]),
    cols: &[f32; 8],
    dy: f32,
    max: f32,
    (x, y): (&mut [f32; 8], &mut [f32; 8]),
) -> u32 {
    #[cfg(target_arch = "x86_64")]
    // SAFETY: SSE2 is part of x86-64; every load and store is of 4 f32 inside an [f32; 8].
    unsafe {
        use core::arch::x86_64::*;
        let (d, m) = (_mm_set1_ps(dy), _mm_set1_ps(max));
        let half = |h: usize, x: &mut [f32; 8], y: &mut [f32; 8]| {
            let ox = _mm_add_ps(
                _mm_loadu_ps(lx.as_ptr().add(h)),
                _mm_loadu_ps(cols.as_ptr().add(h)),
            );
            let oy = _mm_add_ps(_mm_loadu_ps(ly.as_ptr().add(h)), d);
            _mm_storeu_ps(x.as_mut_ptr().add(h), ox);
            _mm_storeu_ps(y.as_mut_ptr().add(h), oy);
            let d2 = _mm_add_ps(_mm_mul_ps(ox, ox), _mm_mul_ps(oy, oy));
            _mm_movemask_ps(_mm_cmplt_ps(d2, m)) as u32
        };
        half(0, x, y) | half(4, x, y) << 4
    }
    #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
    // SAFETY: every load and store is of 4 f32 inside an [f32; 8] (wasm allows them unaligned).
    unsafe {
        use core::arch::wasm32::*;
        let (d, m) = (f32x4_splat(dy), f32x4_splat(max));
        let half = |h: usize, x: &mut [f32; 8], y: &mut [f32; 8]| {
            let at = |a: &[f32; 8]| v128_load(a.as_ptr().add(h).cast());
            let ox = f32x4_add(at(lx), at(cols));
            let oy = f32x4_add(at(ly), d);
            v128_store(x.as_mut_ptr().add(h).cast(), ox);
            v128_store(y.as_mut_ptr().add(h).cast(), oy);
            let d2 = f32x4_add(f32x4_mul(ox, ox), f32x4_mul(oy, oy));
            u32::from(i32x4_bitmask(f32x4_lt(d2, m)))
        };
        half(0, x, y) | half(4, x, y) << 4
    }
    #[cfg(not(any(
        target_arch = "x86_64",
        all(target_arch = "wasm32", target_feature = "simd128")
    )))]
    plain::row((lx, ly), cols, dy, max, (x, y))
}

/// Bits `k` where `(xs[k] - x)² + (ys[k] - y)² < lo`, and where it is `< hi`.
#[inline(always)]
pub(super) fn four(
    xs: &[f32; 4],
    ys: &[f32; 4],
    (x, y): (f32, f32),
    lo: f32,
    hi: f32,
) -> (u32, u32) {
    #[cfg(target_arch = "x86_64")]
    // SAFETY: SSE2 is part of x86-64; the loads are of the two [f32; 4].
    unsafe {
        use core::arch::x86_64::*;
        let dx = _mm_sub_ps(_mm_loadu_ps(xs.as_ptr()), _mm_set1_ps(x));
        let dy = _mm_sub_ps(_mm_loadu_ps(ys.as_ptr()), _mm_set1_ps(y));
        let d2 = _mm_add_ps(_mm_mul_ps(dx, dx), _mm_mul_ps(dy, dy));
        (
            _mm_movemask_ps(_mm_cmplt_ps(d2, _mm_set1_ps(lo))) as u32,
            _mm_movemask_ps(_mm_cmplt_ps(d2, _mm_set1_ps(hi))) as u32,
        )
    }
    #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
    // SAFETY: the loads are of the two [f32; 4] (wasm allows them unaligned).
    unsafe {
        use core::arch::wasm32::*;
        let dx = f32x4_sub(v128_load(xs.as_ptr().cast()), f32x4_splat(x));
        let dy = f32x4_sub(v128_load(ys.as_ptr().cast()), f32x4_splat(y));
        let d2 = f32x4_add(f32x4_mul(dx, dx), f32x4_mul(dy, dy));
        (
            u32::from(i32x4_bitmask(f32x4_lt(d2, f32x4_splat(lo)))),
            u32::from(i32x4_bitmask(f32x4_lt(d2, f32x4_splat(hi)))),
        )
    }
    #[cfg(not(any(
        target_arch = "x86_64",
        all(target_arch = "wasm32", target_feature = "simd128")
    )))]
    plain::four(xs, ys, (x, y), lo, hi)
}

/// [`row`] and [`four`] in plain code: the fallback where this target has no SIMD, and the
/// reference the tests check the SIMD against.
#[cfg_attr(
    any(
        target_arch = "x86_64",
        all(target_arch = "wasm32", target_feature = "simd128")
    ),
    allow(dead_code)
)]
mod plain {
    #[inline(always)]
    pub(super) fn row(
        (lx, ly): (&[f32; 8], &[f32; 8]),
        cols: &[f32; 8],
        dy: f32,
        max: f32,
        (x, y): (&mut [f32; 8], &mut [f32; 8]),
    ) -> u32 {
        let mut keep = 0;
        for k in 0..8 {
            (x[k], y[k]) = (lx[k] + cols[k], ly[k] + dy);
            keep |= u32::from(x[k] * x[k] + y[k] * y[k] < max) << k;
        }
        keep
    }

    #[inline(always)]
    pub(super) fn four(
        xs: &[f32; 4],
        ys: &[f32; 4],
        (x, y): (f32, f32),
        lo: f32,
        hi: f32,
    ) -> (u32, u32) {
        let (mut sure, mut maybe) = (0, 0);
        for k in 0..4 {
            let (dx, dy) = (xs[k] - x, ys[k] - y);
            let d2 = dx * dx + dy * dy;
            sure |= u32::from(d2 < lo) << k;
            maybe |= u32::from(d2 < hi) << k;
        }
        (sure, maybe)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::candidates::{Gen, unit};
    use rand::SeedableRng;

    /// The SIMD row and the plain one agree bit for bit, on offsets in a cell and on empty
    /// cells' `FAR`, with distances drawn right at the reach so that rounding decides.
    #[test]
    fn simd_row_equals_plain_row() {
        let mut rng = Gen::seed_from_u64(3);
        let mut kept = 0;
        for _ in 0..100_000 {
            let mut draw = || unit(&mut rng) as f32;
            let lx: [f32; 8] = core::array::from_fn(|_| draw());
            let ly: [f32; 8] =
                core::array::from_fn(|k| if k == 5 { super::super::FAR } else { draw() });
            let px = draw();
            let cols: [f32; 8] = core::array::from_fn(|k| k as f32 - 3.0 - px);
            let dy = 3.0 * draw() - 3.0;
            // A reach equal to one lane's distance, nudged by an ulp either way or not at all.
            let d = (lx[2] + cols[2]).powi(2) + (ly[2] + dy).powi(2);
            let max = [
                d,
                f32::from_bits(d.to_bits() + 1),
                f32::from_bits(d.to_bits() - 1),
                8.0,
            ][(draw() * 4.0) as usize % 4];
            let (mut a, mut b) = (([0.0; 8], [0.0; 8]), ([0.0; 8], [0.0; 8]));
            let m = row((&lx, &ly), &cols, dy, max, (&mut a.0, &mut a.1));
            let n = plain::row((&lx, &ly), &cols, dy, max, (&mut b.0, &mut b.1));
            assert_eq!(
                (m, a),
                (n, b),
                "lx {lx:?} ly {ly:?} cols {cols:?} dy {dy} max {max}"
            );
            kept += m.count_ones();
        }
        // Both kinds of answer were asked.
        assert!(kept > 100_000 && kept < 700_000, "{kept}");
    }

    /// The same for four gathered points against a candidate, with bounds right at a lane's
    /// distance.
    #[test]
    fn simd_four_equals_plain_four() {
        let mut rng = Gen::seed_from_u64(4);
        let (mut sure, mut maybe) = (0, 0);
        for _ in 0..100_000 {
            let mut draw = || 6.0 * unit(&mut rng) as f32 - 3.0;
            let xs: [f32; 4] = core::array::from_fn(|_| draw());
            let ys: [f32; 4] =
                core::array::from_fn(|k| if k == 1 { super::super::FAR } else { draw() });
            let c = (draw() / 3.0, draw() / 3.0);
            let d = (xs[3] - c.0) * (xs[3] - c.0) + (ys[3] - c.1) * (ys[3] - c.1);
            let lo = [d, f32::from_bits(d.to_bits() + 1), 2.0][(draw() + 3.0) as usize % 3];
            let hi = f32::from_bits(lo.to_bits() + 1);
            let got = four(&xs, &ys, c, lo, hi);
            assert_eq!(
                got,
                plain::four(&xs, &ys, c, lo, hi),
                "{xs:?} {ys:?} {c:?} {lo} {hi}"
            );
            (sure, maybe) = (sure + got.0.count_ones(), maybe + got.1.count_ones());
        }
        assert!(sure > 50_000 && maybe > sure, "{sure} {maybe}");
    }
}
