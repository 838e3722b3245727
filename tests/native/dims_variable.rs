//! A radius field in `D` dimensions (src/neighbourhood/dims/field.rs): the pair rule and every
//! invariant in 1 to 5 dimensions, both schemes, on the torus too; the field followed; the gap
//! sweep behind a hard edge; seeds under the pair rule; memory; the errors.
use crate::common::{self, validate_dims_variable};
use poisson_tree::{Dims, DimsOptions, Error, Field, Sampler, Scheme, SeedError};
use proptest::prelude::*;

fn filled<const D: usize, F: Fn([f64; D]) -> f64>(
    o: poisson_tree::DimsVariableOptions<D, F>,
) -> Sampler<Dims<D, Field<F>>> {
    let mut s = o.build().unwrap();
    s.fill();
    assert!(s.is_done());
    validate_dims_variable(&s);
    s
}

#[test]
fn every_dimension_keeps_the_pair_rule_in_both_schemes_and_on_the_torus() {
    for scheme in [Scheme::Classic, Scheme::Dense] {
        for wrap in [false, true] {
            let o = |r| {
                DimsOptions::new([60.0], r)
                    .seed(3)
                    .scheme(scheme)
                    .wrap(wrap)
            };
            let s = filled(o(1.0).variable(3.0, |p: [f64; 1]| 1.0 + p[0] / 30.0));
            assert!(s.len() > 20, "1-D: {}", s.len());
            let o = DimsOptions::new([40.0, 30.0], 1.0)
                .seed(4)
                .scheme(scheme)
                .wrap(wrap);
            let s = filled(o.variable(3.0, |p: [f64; 2]| 1.0 + p[0] / 20.0));
            assert!(s.len() > 150, "2-D: {}", s.len());
            let o = DimsOptions::new([20.0, 16.0, 12.0], 1.0)
                .seed(5)
                .scheme(scheme)
                .wrap(wrap);
            let s = filled(o.variable(2.5, |p: [f64; 3]| 1.0 + p[2] / 8.0));
            assert!(s.len() > 300, "3-D: {}", s.len());
            let o = DimsOptions::new([8.0, 8.0, 8.0, 8.0], 1.0)
                .seed(6)
                .scheme(scheme)
                .wrap(wrap);
            let s = filled(o.variable(2.0, |p: [f64; 4]| 1.0 + p[3] / 8.0));
            assert!(s.len() > 60, "4-D: {}", s.len());
            if !wrap {
                // Sides of 5 are under 4 r_max: no torus.
                let o = DimsOptions::new([5.0; 5], 1.0).seed(7).scheme(scheme);
                let s = filled(o.variable(1.5, |p: [f64; 5]| 1.0 + p[0] / 12.0));
                assert!(s.len() > 500, "5-D: {}", s.len());
            }
        }
    }
}

/// Each point keeps the field's value where it lies, clamped to `[r_min, r_max]` (NaN as
/// `r_max`), and the density follows it: a radius twice as large holds about an eighth of the
/// points in 3-D.
#[test]
fn each_point_keeps_the_clamped_field_and_the_density_follows_it() {
    let field = |p: [f64; 3]| {
        if p[1] > 38.0 {
            f64::NAN
        } else if p[0] < 20.0 {
            0.5
        } else {
            2.0
        }
    };
    let o = DimsOptions::new([40.0, 40.0, 20.0], 1.0).seed(11);
    let s = filled(o.variable(4.0, field));
    for (p, &r) in s.positions_d().iter().zip(s.radii()) {
        let want = field(*p);
        let want = if want.is_nan() {
            4.0
        } else {
            want.clamp(1.0, 4.0)
        };
        assert_eq!(r, want, "the radius at {p:?}");
    }
    let (left, right) = s.positions_d().iter().fold((0, 0), |(l, r), p| {
        if p[1] > 38.0 {
            (l, r)
        } else if p[0] < 20.0 {
            (l + 1, r)
        } else {
            (l, r + 1)
        }
    });
    let ratio = left as f64 / right as f64;
    assert!(
        (5.0..11.0).contains(&ratio),
        "{left} points at r = 1, {right} at r = 2: {ratio}"
    );
}

/// Where the radius jumps to more than twice its value, no candidate can cross (each lies under
/// `2r` from its parent): the sweep seeds the far side, which is filled as densely as a fill
/// begun there (was: the far side empty).
#[test]
fn the_sweep_fills_the_far_side_of_a_hard_edge() {
    let field = |p: [f64; 3]| if p[0] < 15.0 { 1.0 } else { 3.0 };
    for scheme in [Scheme::Classic, Scheme::Dense] {
        let o = DimsOptions::new([30.0, 24.0, 24.0], 1.0)
            .seed(2)
            .scheme(scheme);
        let mut s = o.variable(3.0, field).build().unwrap();
        s.add_seed([2.0, 12.0, 12.0], 0).unwrap();
        s.fill();
        validate_dims_variable(&s);
        let far = s.positions_d().iter().filter(|p| p[0] >= 15.0).count();
        let alone = DimsOptions::new([15.0, 24.0, 24.0], 3.0)
            .seed(2)
            .scheme(scheme);
        let alone = alone.points().unwrap().len();
        assert!(
            far as f64 > 0.8 * alone as f64,
            "{scheme:?}: {far} points past the edge, against {alone} in a fill of that side"
        );
        // No hole: every probe is within 2 r_max of a point.
        let mut rng = common::TestRng(9);
        for _ in 0..2000 {
            let q = [30.0 * rng.unit(), 24.0 * rng.unit(), 24.0 * rng.unit()];
            let near = s
                .positions_d()
                .iter()
                .any(|p| (0..3).map(|k| (p[k] - q[k]).powi(2)).sum::<f64>() < 36.0);
            assert!(near, "{scheme:?}: a hole at {q:?}");
        }
    }
}

/// A seed is refused by the pair rule: farther than its own radius from a point, yet inside
/// that point's larger ball.
#[test]
fn seeds_keep_the_pair_rule() {
    let field = |p: [f64; 3]| if p[0] < 10.0 { 1.0 } else { 4.0 };
    let o = DimsOptions::new([20.0, 20.0, 20.0], 1.0).seed(1);
    let mut s = o.variable(4.0, field).build().unwrap();
    assert_eq!(s.add_seed([12.0, 10.0, 10.0], 2), Ok(0));
    assert_eq!(s.radii(), &[4.0]);
    // 2.5 away: over its own radius (1), under the first point's (4).
    assert_eq!(
        s.add_seed([9.5, 10.0, 10.0], 2),
        Err(SeedError::TooClose(0))
    );
    assert_eq!(s.add_seed([7.5, 10.0, 10.0], 3), Ok(1));
    assert_eq!(s.add_seed([20.0, 1.0, 1.0], 3), Err(SeedError::OutOfBounds));
    s.fill();
    validate_dims_variable(&s);
    assert_eq!(s.groups()[..2], [2, 3]);
    assert_eq!(s.nearest([11.0, 10.0, 10.0]), Some(0));
}

/// On a torus the rule holds the shortest way round: a seed near one face, inside the ball of
/// a large point near the opposite face, is refused.
#[test]
fn on_the_torus_a_large_ball_reaches_across_the_faces() {
    let field = |p: [f64; 3]| if p[0] > 15.0 { 4.0 } else { 1.0 };
    let o = DimsOptions::new([20.0, 20.0, 20.0], 1.0).seed(1).wrap(true);
    let mut s = o.variable(4.0, field).build().unwrap();
    assert_eq!(s.add_seed([18.0, 10.0, 10.0], 0), Ok(0));
    // 3 the short way round (across x = 0), 17 the long way.
    assert_eq!(
        s.add_seed([1.0, 10.0, 10.0], 0),
        Err(SeedError::TooClose(0))
    );
    assert_eq!(s.add_seed([2.5, 10.0, 10.0], 0), Ok(1));
    s.fill();
    validate_dims_variable(&s);
}

#[test]
fn same_seed_same_points_and_stepping_equals_filling() {
    let field = |p: [f64; 3]| 1.0 + (p[0] * 0.3).sin().abs();
    let o = || {
        DimsOptions::new([20.0, 15.0, 10.0], 1.0)
            .seed(8)
            .variable(2.0, field)
    };
    let a = filled(o());
    let b = filled(o());
    assert_eq!(a.positions(), b.positions());
    assert_eq!(a.parents(), b.parents());
    let mut c = o().build().unwrap();
    while !c.is_done() {
        c.step_points(7);
    }
    assert_eq!(c.positions(), a.positions());
    assert_eq!(c.radii(), a.radii());
    c.reset();
    c.fill();
    validate_dims_variable(&c);
    let d = o().build().unwrap();
    assert_eq!(d.len(), 0);
}

/// The memory is taken at the build and never changes: the one radius's grid padded as far as
/// `r_max` reaches, a 4-byte reach a padded cell, and 8 bytes a point for its radius.
#[test]
fn memory_is_taken_once_with_the_reach_and_the_radii() {
    let (e, r) = ([30.0, 20.0, 10.0], 1.0);
    let one = DimsOptions::new(e, r)
        .seed(1)
        .build()
        .unwrap()
        .memory_bytes();
    let mut s = DimsOptions::new(e, r)
        .seed(1)
        .variable(3.0, |_: [f64; 3]| 2.0)
        .build()
        .unwrap();
    let built = s.memory_bytes();
    s.fill();
    assert_eq!(s.memory_bytes(), built);
    let n = s.grid_size();
    let pad = (3.0 * 3f64.sqrt() / r).ceil() as usize + 1;
    let padded: usize = n.iter().map(|c| c + 2 * pad).product();
    let fixed_padded: usize = n.iter().map(|c| c + 4).product();
    // The padded grid's 16 bytes and a bit a cell, the reach's 4, and the radii.
    let grid = |p: usize| p * 16 + p / 8;
    assert!(
        built >= one - grid(fixed_padded) + grid(padded) + 4 * padded,
        "{built}"
    );
    assert!(built <= one - grid(fixed_padded) + grid(padded) + 4 * padded + 8 * 40_000 + 65_536);
}

#[test]
fn bad_fields_are_errors_that_name_them() {
    let o = DimsOptions::new([10.0, 10.0, 10.0], 2.0);
    let f = |_: [f64; 3]| 2.0;
    assert_eq!(
        o.variable(1.0, f).build().err(),
        Some(Error::RadiusRange(1.0))
    );
    assert!(
        matches!(o.variable(f64::NAN, f).build().err(), Some(Error::RadiusRange(v)) if v.is_nan())
    );
    assert_eq!(o.variable(1e101, f).check(), Err(Error::RadiusRange(1e101)));
    // The box's own errors first.
    let bad = DimsOptions::new([10.0, 10.0, -1.0], 2.0);
    assert_eq!(bad.variable(1.0, f).check(), Err(Error::Extent(2, -1.0)));
    // A torus needs every side at least 4 r_max.
    assert_eq!(o.wrap(true).variable(2.0, f).check(), Ok(()));
    assert_eq!(o.wrap(true).variable(3.0, f).check(), Err(Error::Wrap));
    // The padding grows with r_max, and the cap counts it.
    let wide = DimsOptions::new([10.0, 10.0, 10.0], 0.01).variable(100.0, f);
    assert!(matches!(wide.check(), Err(Error::TooManyCells(c)) if c > 1e9));
}

proptest! {
    #![proptest_config(ProptestConfig { cases: common::cases("dims_variable::invariants_hold", 24), failure_persistence: None, ..ProptestConfig::default() })]
    #[test]
    fn invariants_hold_in_3d_with_a_field(
        e in proptest::array::uniform3(4.0f64..24.0),
        r in 1.0f64..3.0,
        ratio in 1.0f64..4.0,
        slope in proptest::array::uniform3(-1.0f64..1.0),
        k in 1u32..40,
        seed in any::<u64>(),
        dense in any::<bool>(),
        wrap in any::<bool>(),
        seeds in proptest::collection::vec((0.0f64..1.0, 0.0f64..1.0, 0.0f64..1.0, 0u32..4), 0..5),
    ) {
        let r_max = r * ratio;
        let wrap = wrap && e.iter().all(|&s| s >= 4.0 * r_max);
        let scheme = if dense { Scheme::Dense } else { Scheme::Classic };
        // A plane tilted across the box, clamped below r and above r_max by the sampler.
        let field = move |p: [f64; 3]| r * (1.0 + (0..3).map(|k| slope[k] * p[k] / e[k] * 2.0 * ratio).sum::<f64>());
        let o = DimsOptions::new(e, r).tries(k).seed(seed).scheme(scheme).wrap(wrap);
        let mut s = o.variable(r_max, field).build().unwrap();
        for (x, y, z, g) in seeds {
            let _ = s.add_seed([x * e[0], y * e[1], z * e[2]], g);
        }
        s.fill();
        validate_dims_variable(&s);
        prop_assert!(s.is_done());
    }
}

#[test]
fn golden_hash_of_a_3d_field_matches_the_wasm_build() {
    assert_eq!(
        common::golden_3d_field_digest(),
        common::GOLDEN_3D_FIELD_HASH,
        "{:#x}",
        common::golden_3d_field_digest()
    );
}

/// At every scale from `MIN_RADIUS` up, a field keeps the pair rule and a fill ends (was: the
/// reach kept in lengths as `f32`, so under about 1e-45 it was 0 and a seed or candidate inside
/// a larger ball was admitted, and over about 3e38 it was infinite and the search read past the
/// grid, a panic).
#[test]
fn a_field_keeps_the_pair_rule_at_every_scale_from_min_to_max_radius() {
    for sc in [1e-99, 1e-50, 1e-46, 1e-20, 1.0, 1e20, 3.5e38, 1e39, 1e90] {
        for wrap in [false, true] {
            // A checkerboard of sc and 4 sc over 40 x 40 sc.
            let field = move |p: [f64; 2]| {
                let (i, j) = ((p[0] / (5.0 * sc)) as i64, (p[1] / (5.0 * sc)) as i64);
                if (i + j) % 2 == 0 { 4.0 * sc } else { sc }
            };
            let o = DimsOptions::new([40.0 * sc, 40.0 * sc], sc)
                .seed(3)
                .wrap(wrap);
            let mut s = o.variable(4.0 * sc, field).build().unwrap();
            s.fill();
            validate_dims_variable(&s);
            assert!(s.len() > 40, "scale {sc}: {} points", s.len());
        }
        let o = DimsOptions::new([10.0 * sc, 10.0 * sc], sc);
        let half = move |p: [f64; 2]| if p[0] < 5.0 * sc { 4.0 * sc } else { sc };
        let mut s = o.variable(4.0 * sc, half).build().unwrap();
        s.add_seed([3.0 * sc, 5.0 * sc], 0).unwrap();
        assert_eq!(
            s.add_seed([6.0 * sc, 5.0 * sc], 0),
            Err(SeedError::TooClose(0)),
            "scale {sc}"
        );
    }
}

/// A box thinner than a cell is swept inside it: the gap sweep's spot lies in the box's part of
/// the cell (was: drawn over the whole cell and dropped outside, so behind a jump in the radius
/// 88 % of the box could still take a point).
#[test]
fn a_box_thinner_than_a_cell_is_swept_inside_it() {
    let field = |p: [f64; 3]| if p[2] < 30.0 { 1.0 } else { 3.0 };
    let o = DimsOptions::new([0.05, 0.05, 100.0], 1.0).seed(4);
    let mut s = o.variable(3.0, field).build().unwrap();
    s.add_seed([0.02, 0.02, 1.0], 0).unwrap();
    s.fill();
    validate_dims_variable(&s);
    let (p, r) = (s.positions_d(), s.radii());
    let mut rng = common::TestRng(5);
    let free = (0..2000)
        .filter(|_| {
            let q = [0.05 * rng.unit(), 0.05 * rng.unit(), 100.0 * rng.unit()];
            let rq = field(q);
            p.iter().zip(r).all(|(a, &ra)| {
                let d2: f64 = (0..3).map(|k| (a[k] - q[k]).powi(2)).sum();
                d2 >= rq.max(ra).powi(2)
            })
        })
        .count();
    assert!(free < 60, "{free} of 2000 probes could still take a point");
}
