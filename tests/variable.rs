//! Variable radius: the pair rule (every two points ≥ max(r(p), r(q)) apart) over random
//! fields, rasters, seeds and groups; each point's radius is the field's there; the density
//! follows the field; the step API and errors.
mod common;
use common::{Radius, Set, validate_set, validate_variable};
use poisson_tree::{Error, NO_PARENT, Options, Outcome, Raster, SeedError, Step, Trace};
use proptest::prelude::*;

/// A smooth field between lo and hi: a few waves, so that it varies in both directions.
fn wave(w: f64, h: f64, lo: f64, hi: f64, phase: f64) -> impl Fn(f64, f64) -> f64 {
    move |x, y| {
        let t = 0.5 + 0.25 * (x / w * 6.0 + phase).sin() + 0.25 * (y / h * 4.0 - phase).cos();
        lo + (hi - lo) * t
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, failure_persistence: None, ..ProptestConfig::default() })]
    #[test]
    fn the_pair_rule_holds_for_closures(
        w in 5.0f64..300.0,
        h in 5.0f64..300.0,
        r_min in 0.8f64..10.0,
        ratio in 1.0f64..6.0,
        k in 1u32..40,
        seed in any::<u64>(),
        phase in 0.0f64..6.0,
        seeds in proptest::collection::vec((0.0f64..1.0, 0.0f64..1.0, 0u32..4), 0..6),
    ) {
        let r_max = r_min * ratio;
        let field = wave(w, h, r_min, r_max, phase);
        let mut s = Options::new(w, h, r_min).tries(k).seed(seed).variable(r_max, &field).build().unwrap();
        for (x, y, g) in seeds {
            let _ = s.add_seed(x * w, y * h, g);
        }
        s.fill();
        validate_variable(&s);
        prop_assert!(s.is_done());
        // Each point's radius is the field's at that point (clamped to the range).
        for i in 0..s.len() {
            let (x, y) = (s.positions()[2 * i], s.positions()[2 * i + 1]);
            prop_assert_eq!(s.radii()[i], field(x, y).clamp(r_min, r_max));
        }
    }

    #[test]
    fn the_pair_rule_holds_for_rasters(
        cols in 1usize..12,
        rows in 1usize..12,
        w in 20.0f64..300.0,
        h in 20.0f64..300.0,
        values in proptest::collection::vec(1.0f32..12.0, 144),
        seed in any::<u64>(),
    ) {
        let data = values[..cols * rows].to_vec();
        let raster = Raster::new(w, h, cols, rows, data.clone()).unwrap();
        let mut s = Options::new(w, h, raster.min()).seed(seed).raster(raster).build().unwrap();
        s.fill();
        validate_variable(&s);
        for i in 0..s.len() {
            let (x, y) = (s.positions()[2 * i], s.positions()[2 * i + 1]);
            let (c, r) = (((x / w * cols as f64) as usize).min(cols - 1), ((y / h * rows as f64) as usize).min(rows - 1));
            prop_assert_eq!(s.radii()[i], f64::from(data[r * cols + c]));
        }
    }
}

#[test]
fn density_follows_the_radius() {
    // Left half r = 2, right half r = 4: a saturated set has about (4/2)² = 4× the points on
    // the left (Poisson-disc density ∝ 1/r²).
    let raster = Raster::new(400.0, 200.0, 2, 1, vec![2.0, 4.0]).unwrap();
    let mut s = Options::new(400.0, 200.0, 2.0)
        .seed(9)
        .raster(raster)
        .build()
        .unwrap();
    s.fill();
    validate_variable(&s);
    let left = s
        .positions()
        .chunks_exact(2)
        .filter(|p| p[0] < 200.0)
        .count() as f64;
    let right = s.len() as f64 - left;
    let ratio = left / right;
    assert!((3.3..4.7).contains(&ratio), "left/right = {ratio}");
    // Near-saturated: the left half holds about as many as a fixed r = 2 set of that size.
    let mut fixed = Options::new(200.0, 200.0, 2.0).seed(9).build().unwrap();
    fixed.fill();
    let share = left / fixed.len() as f64;
    assert!(
        (0.9..1.1).contains(&share),
        "left half {left} vs fixed {}",
        fixed.len()
    );
}

#[test]
fn a_hard_edge_where_the_radius_quadruples_fills_both_sides() {
    // Candidates lie under 2r(p): from the r = 2 side nothing can reach the r = 8 side, which
    // stayed empty until the gap sweep; and from the r = 8 side, growth into r = 2 is fine.
    for (seed, data) in [
        (1, vec![2.0f32, 8.0]),
        (2, vec![8.0, 2.0]),
        (3, vec![2.0, 8.0]),
    ] {
        let raster = Raster::new(400.0, 200.0, 2, 1, data.clone()).unwrap();
        let mut s = Options::new(400.0, 200.0, 2.0)
            .seed(seed)
            .raster(raster)
            .build()
            .unwrap();
        s.add_seed(if data[0] == 2.0 { 10.0 } else { 390.0 }, 100.0, 1)
            .unwrap(); // on the small side
        s.fill();
        assert!(s.is_done());
        validate_variable(&s);
        let big = s
            .positions()
            .chunks_exact(2)
            .filter(|p| (p[0] >= 200.0) == (data[1] == 8.0))
            .count() as f64;
        // A saturated r = 8 half holds about 0.62 × 200² / 8² ≈ 390 points (less near the edge).
        assert!(big > 300.0, "the r = 8 side has {big} points");
    }
}

#[test]
fn seeds_and_groups_keep_the_pair_rule() {
    let field = |x: f64, _y: f64| if x < 66.0 { 2.0 } else { 8.0 };
    let mut s = Options::new(100.0, 100.0, 2.0)
        .seed(4)
        .variable(8.0, field)
        .build()
        .unwrap();
    assert_eq!(s.add_seed(70.0, 50.0, 3), Ok(0)); // radius 8 there
    // 5 away, where the radius is 2: farther than its own 2, closer than the other's 8.
    assert_eq!(
        s.add_seed(65.0, 50.0, 4),
        Err(SeedError::TooClose(0)),
        "the rule takes the larger radius"
    );
    assert_eq!(s.add_seed(70.0, 57.0, 4), Err(SeedError::TooClose(0)));
    assert_eq!(s.add_seed(61.9, 50.0, 6), Ok(1));
    assert_eq!(s.add_seed(-1.0, 50.0, 6), Err(SeedError::OutOfBounds));
    assert_eq!(s.radii(), &[8.0, 2.0]);
    s.fill();
    validate_variable(&s);
    // Gap seeds (the sweep's) are in group 0 with no parent, as the automatic first seed is.
    // (validate checks that every other point inherits its parent's group).
    for i in 2..s.len() {
        if s.parents()[i] == NO_PARENT {
            assert_eq!(s.groups()[i], 0, "gap seed {i}");
        }
    }
    assert!(s.groups()[..2] == [3, 6]);
    assert!(
        s.groups().iter().filter(|&&g| g == 3).count() > 100
            && s.groups().iter().filter(|&&g| g == 6).count() > 100
    );
}

#[test]
fn a_traced_step_reports_candidates_in_the_parents_annulus() {
    let field = wave(200.0, 200.0, 2.0, 7.0, 1.0);
    let mut s = Options::new(200.0, 200.0, 2.0)
        .seed(5)
        .variable(7.0, &field)
        .build()
        .unwrap();
    let mut twin = s.clone();
    for _ in 0..3000 {
        let mut t = Trace::default();
        let step = s.step_traced(&mut t);
        assert_eq!(step, twin.step(), "a traced step is the step");
        let Some(a) = t.active else { continue };
        let (ax, ay, ra) = (
            s.positions()[2 * a as usize],
            s.positions()[2 * a as usize + 1],
            s.radii()[a as usize],
        );
        for c in &t.tried {
            let d = (c.x - ax).hypot(c.y - ay);
            assert!(
                d >= ra * (1.0 - 1e-12) && d < 2.0 * ra,
                "candidate {d} from a point of radius {ra}"
            );
        }
        if let Step::Accepted(p) = step {
            let last = t.tried.last().unwrap();
            assert_eq!(
                (last.x, last.y, last.outcome),
                (p.x, p.y, Outcome::Accepted)
            );
        }
        if step == Step::Done {
            break;
        }
    }
    validate_variable(&s);
}

#[test]
fn bad_options_are_errors() {
    let f = |_: f64, _: f64| 3.0;
    assert_eq!(
        Options::new(10.0, 10.0, 2.0)
            .variable(1.0, f)
            .build()
            .unwrap_err(),
        Error::RadiusRange(1.0)
    );
    assert!(
        matches!(Options::new(10.0, 10.0, 2.0).variable(f64::NAN, f).build().unwrap_err(), Error::RadiusRange(v) if v.is_nan())
    );
    assert_eq!(
        Options::new(10.0, 10.0, -2.0)
            .variable(3.0, f)
            .build()
            .unwrap_err(),
        Error::Radius(-2.0)
    );
    assert_eq!(
        Options::new(10.0, 10.0, 2.0)
            .wrap(true)
            .variable(3.0, f)
            .build()
            .unwrap_err(),
        Error::VariableUnsupported
    );
    assert_eq!(
        Options::new(10.0, 10.0, 2.0)
            .non_crossing(true)
            .variable(3.0, f)
            .build()
            .unwrap_err(),
        Error::VariableUnsupported
    );
    assert_eq!(
        Raster::new(10.0, 10.0, 2, 2, vec![1.0; 3]).unwrap_err(),
        Error::Raster
    );
    assert_eq!(
        Raster::new(10.0, 10.0, 0, 0, vec![]).unwrap_err(),
        Error::Raster
    );
    assert_eq!(
        Raster::new(10.0, 10.0, 1, 2, vec![1.0, f32::NAN]).unwrap_err(),
        Error::Raster
    );
    assert_eq!(
        Raster::new(10.0, 10.0, 1, 2, vec![1.0, 0.0]).unwrap_err(),
        Error::Raster
    );
    assert_eq!(
        Raster::new(-1.0, 10.0, 1, 1, vec![1.0]).unwrap_err(),
        Error::Width(-1.0)
    );
    // Values out of the range are clamped into it; NaN counts as r_max.
    let mut s = Options::new(50.0, 50.0, 2.0)
        .seed(1)
        .variable(5.0, |x: f64, _: f64| if x < 25.0 { f64::NAN } else { 99.0 })
        .build()
        .unwrap();
    s.fill();
    assert!(s.radii().iter().all(|&r| r == 5.0));
}

#[test]
fn validate_checks_the_larger_radius_not_the_smaller() {
    // Two points 3 apart, radii 2 and 4: fine by the smaller, wrong by the pair rule.
    let (pos, parents, groups, active, radii) = (
        [10.0, 10.0, 13.0, 10.0],
        [NO_PARENT, NO_PARENT],
        [0, 0],
        [],
        [2.0, 4.0],
    );
    let set = Set {
        w: 50.0,
        h: 50.0,
        positions: &pos,
        parents: &parents,
        groups: &groups,
        active: &active,
        radius: Radius::Each(&radii, 4.0),
        wrap: false,
        planar: false,
    };
    let caught = std::panic::catch_unwind(|| validate_set(&set));
    assert!(caught.is_err(), "validate must apply max(r(p), r(q))");
    let ok = [10.0, 10.0, 14.5, 10.0];
    validate_set(&Set {
        positions: &ok,
        ..set
    });
}

#[test]
fn memory_is_taken_at_build_and_counted() {
    let raster = Raster::new(300.0, 200.0, 2, 1, vec![2.0, 8.0]).unwrap();
    let mut s = Options::new(300.0, 200.0, 2.0)
        .seed(2)
        .raster(raster)
        .build()
        .unwrap();
    let built = s.memory_bytes();
    let (cols, rows) = s.grid_size();
    // 4 bytes a cell, 8 a block of 8 × 8, 36 a point for Oler's bound at r_min = 2.
    let oler = 2.0 / 3f64.sqrt() * (300.0 / 2.0) * (200.0 / 2.0) + (150.0 + 100.0) + 1.0;
    let blocks = cols.div_ceil(8) * rows.div_ceil(8);
    let want = 4 * cols * rows + 8 * blocks + 36 * (oler as usize + 1).min(cols * rows);
    assert!(built.abs_diff(want) <= 36, "{built} vs {want}");
    s.fill();
    assert_eq!(s.memory_bytes(), built, "no allocation while filling");
}

#[test]
fn nearest_agrees_with_brute_force_and_add_point_keeps_its_parent() {
    let field = wave(240.0, 160.0, 1.5, 9.0, 2.0);
    let mut s = Options::new(240.0, 160.0, 1.5)
        .seed(6)
        .variable(9.0, &field)
        .build()
        .unwrap();
    assert_eq!(s.nearest(10.0, 10.0), None);
    s.fill();
    let p = s.positions();
    let brute = |x: f64, y: f64| {
        (0..s.len())
            .map(|i| ((p[2 * i] - x).hypot(p[2 * i + 1] - y), i))
            .min_by(|a, b| a.0.total_cmp(&b.0))
            .unwrap()
    };
    let mut k = 0u64;
    for j in 0..40 {
        for i in 0..60 {
            // Probes over the domain and a little outside it (clamped, as the fixed sampler's).
            let (x, y) = (-10.0 + i as f64 * 4.4, -10.0 + j as f64 * 4.5);
            let got = s.nearest(x, y).unwrap() as usize;
            let (d, _) = brute(x.clamp(0.0, 240.0), y.clamp(0.0, 160.0));
            let dg = (p[2 * got] - x.clamp(0.0, 240.0)).hypot(p[2 * got + 1] - y.clamp(0.0, 160.0));
            assert!(
                (dg - d).abs() < 1e-9,
                "({x}, {y}): {got} at {dg}, nearest at {d}"
            );
            k += 1;
        }
    }
    assert_eq!(k, 2400);
    // add_point: a child of an earlier point, under the pair rule; no such parent is refused.
    let mut t = Options::new(100.0, 100.0, 2.0)
        .seed(1)
        .variable(4.0, |_: f64, _: f64| 2.0)
        .build()
        .unwrap();
    let a = t.add_point(50.0, 50.0, 3, NO_PARENT).unwrap();
    let b = t.add_point(53.0, 50.0, 3, a).unwrap();
    assert_eq!(t.parents(), &[NO_PARENT, a]);
    assert_eq!(
        t.add_point(70.0, 50.0, 3, b + 1),
        Err(SeedError::NoSuchParent)
    );
    assert_eq!(t.add_point(54.0, 50.0, 3, b), Err(SeedError::TooClose(b)));
}
