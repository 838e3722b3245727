//! Variable radius: the pair rule (every two points ≥ max(r(p), r(q)) apart) over random
//! fields, rasters, seeds and groups; each point's radius is the field's there; the density
//! follows the field; the step API and errors; on a torus, the 3×3 tiling across the seams.
//! Both schemes throughout: classic (candidates uniform by area in `[r(p), 2r(p))`) and dense
//! (candidates at `r(p)(1 + ε)`, round the point).
use crate::common;
use common::{Radius, Set, validate_set, validate_variable};
use poisson_tree::{Error, NO_PARENT, Options, Outcome, Raster, Scheme, SeedError, Step, Trace};
use proptest::prelude::*;

fn scheme(dense: bool) -> Scheme {
    if dense {
        Scheme::Dense
    } else {
        Scheme::Classic
    }
}

/// A smooth field between lo and hi: a few waves, so that it varies in both directions.
fn wave(w: f64, h: f64, lo: f64, hi: f64, phase: f64) -> impl Fn(f64, f64) -> f64 {
    move |x, y| {
        let t = 0.5 + 0.25 * (x / w * 6.0 + phase).sin() + 0.25 * (y / h * 4.0 - phase).cos();
        lo + (hi - lo) * t
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: common::cases("variable::the_pair_rule_holds_for_closures, _for_rasters (each)", 48), failure_persistence: None, ..ProptestConfig::default() })]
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
        dense in any::<bool>(),
    ) {
        let r_max = r_min * ratio;
        let field = wave(w, h, r_min, r_max, phase);
        let mut s = Options::new(w, h, r_min).tries(k).seed(seed).scheme(scheme(dense)).variable(r_max, &field).build().unwrap();
        prop_assert_eq!(s.scheme(), scheme(dense));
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
        dense in any::<bool>(),
    ) {
        let data = values[..cols * rows].to_vec();
        let raster = Raster::new(w, h, cols, rows, data.clone()).unwrap();
        let mut s = Options::new(w, h, raster.min()).seed(seed).scheme(scheme(dense)).raster(raster).build().unwrap();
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
    for dense in [false, true] {
        traced_steps(scheme(dense));
    }
}

fn traced_steps(scheme: Scheme) {
    let field = wave(200.0, 200.0, 2.0, 7.0, 1.0);
    let mut s = Options::new(200.0, 200.0, 2.0)
        .seed(5)
        .scheme(scheme)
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
            // Dense: at r(p)(1 + ε), hugging the point's disc.
            assert!(
                scheme == Scheme::Classic || (d / ra - 1.0).abs() < 1e-4,
                "dense candidate {d} from a point of radius {ra}"
            );
            // A candidate reported too close to a point is, by the pair rule (the parent is
            // tested first, without a search: those uphill of it).
            if let Outcome::TooClose(j) = c.outcome {
                let (jx, jy, rj) = (
                    s.positions()[2 * j as usize],
                    s.positions()[2 * j as usize + 1],
                    s.radii()[j as usize],
                );
                let rc = field(c.x, c.y).clamp(2.0, 7.0);
                let d2 = (c.x - jx).powi(2) + (c.y - jy).powi(2);
                assert!(
                    d2 < (rc * rc).max(rj * rj) * (1.0 + 1e-9),
                    "candidate reported too close to point {j}, {} away (radii {rc}, {rj})",
                    d2.sqrt()
                );
            }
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
    // A torus's sides are at least 4 r_max (4 r_min passes the fixed-radius check).
    assert_eq!(
        Options::new(10.0, 10.0, 2.0)
            .wrap(true)
            .variable(3.0, f)
            .build()
            .unwrap_err(),
        Error::Wrap
    );
    assert!(
        Options::new(12.0, 12.0, 2.0)
            .wrap(true)
            .variable(3.0, f)
            .build()
            .is_ok()
    );
    // maximal takes a raster (tests/native/maximal_variable.rs), not a closure.
    assert_eq!(
        Options::new(10.0, 10.0, 2.0)
            .maximal(true)
            .variable(3.0, f)
            .build()
            .unwrap_err(),
        Error::MaximalField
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
    // 5 bytes a cell (an index, a reach), 36 a point for Oler's bound at r_min = 2, and the
    // search's list: the cells n = r_max / cell + 2 = 7 each way whose gap from the centre cell,
    // a² + b² in cells, is under (n - 1)² + 1, an offset (8 bytes natively) each, and its table
    // (4 + 1 bytes for each key up to that bound and one more); and the candidates' direction
    // table, 256 directions of 16 bytes; and the reach codes' scale, 256 radii of 8 bytes.
    let oler = 2.0 / 3f64.sqrt() * (300.0 / 2.0) * (200.0 / 2.0) + (150.0 + 100.0) + 1.0;
    let n = (8.0 / s.cell_size()) as isize + 2;
    let gap = |d: isize| (d.abs() - 1).max(0).pow(2);
    let top = gap(n) + 1;
    let listed = (-n..=n)
        .flat_map(|dy| (-n..=n).map(move |dx| gap(dx) + gap(dy)))
        .filter(|&key| key < top)
        .count();
    let list = 8 * listed + 5 * (top as usize + 1);
    // The raster's two values count too (4 bytes each).
    // And a count of points a block of 16 × 16 cells, 4 bytes each.
    let blocks = 4 * cols.div_ceil(16) * rows.div_ceil(16);
    let want = 5 * cols * rows
        + 36 * (oler as usize + 1).min(cols * rows)
        + list
        + 4096
        + 2048
        + blocks
        + 8;
    assert!(built.abs_diff(want) <= 36, "{built} vs {want}");
    s.fill();
    assert_eq!(s.memory_bytes(), built, "no allocation while filling");
    // Dense: the same, and a heading (a direction and a count, 24 bytes) per possible point.
    let raster = Raster::new(300.0, 200.0, 2, 1, vec![2.0, 8.0]).unwrap();
    let mut d = Options::new(300.0, 200.0, 2.0)
        .seed(2)
        .scheme(Scheme::Dense)
        .raster(raster)
        .build()
        .unwrap();
    let dense = d.memory_bytes();
    assert_eq!(dense, built + 24 * (oler as usize + 1).min(cols * rows));
    d.fill();
    assert_eq!(
        d.memory_bytes(),
        dense,
        "no allocation while filling (dense)"
    );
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
            // Probes over the domain and a little outside it: the plain distance from the probe
            // where it is, as for every sampler (src/nearest.rs).
            let (x, y) = (-10.0 + i as f64 * 4.4, -10.0 + j as f64 * 4.5);
            let got = s.nearest(x, y).unwrap() as usize;
            let (d, _) = brute(x, y);
            let dg = (p[2 * got] - x).hypot(p[2 * got + 1] - y);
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

/// A field with period `w × h` (so a tile's density is seamless too).
fn periodic(w: f64, h: f64, lo: f64, hi: f64, phase: f64) -> impl Fn(f64, f64) -> f64 {
    use std::f64::consts::TAU;
    move |x, y| {
        let t = 0.5 + 0.25 * (x / w * TAU * 2.0 + phase).sin() + 0.25 * (y / h * TAU - phase).cos();
        lo + (hi - lo) * t
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: common::cases("variable::a_3x3_tiling_keeps_the_pair_rule_across_the_seams", 40), failure_persistence: None, ..ProptestConfig::default() })]
    /// `validate_variable` checks the set tiled 3×3 under wrap: every pair across a seam keeps
    /// the pair rule, and edges are in the parent's annulus the short way round. Sizes no
    /// multiple of the cell; fields periodic or not (the rule holds either way); seeds, groups.
    #[test]
    fn a_3x3_tiling_keeps_the_pair_rule_across_the_seams(
        r_min in 0.8f64..6.0,
        ratio in 1.0f64..5.0,
        wx in 4.0f64..20.0,
        hx in 4.0f64..20.0,
        k in 1u32..40,
        seed in any::<u64>(),
        phase in 0.0f64..6.0,
        smooth in any::<bool>(),
        seeds in proptest::collection::vec((0.0f64..1.0, 0.0f64..1.0, 0u32..4), 0..6),
        dense in any::<bool>(),
    ) {
        let r_max = r_min * ratio;
        let (w, h) = (wx * r_max, hx * r_max);
        let f = periodic(w, h, r_min, r_max, phase);
        let g = wave(w, h, r_min, r_max, phase);
        let field = move |x: f64, y: f64| if smooth { f(x, y) } else { g(x, y) };
        let mut s = Options::new(w, h, r_min).tries(k).seed(seed).scheme(scheme(dense)).wrap(true).variable(r_max, field).build().unwrap();
        for (x, y, g) in seeds {
            let _ = s.add_seed(x * w, y * h, g);
        }
        s.fill();
        prop_assert!(s.wrap() && s.is_done());
        validate_variable(&s);
    }

    #[test]
    fn a_tiled_raster_keeps_the_pair_rule_across_the_seams(
        cols in 1usize..10,
        rows in 1usize..10,
        values in proptest::collection::vec(1.0f32..8.0, 100),
        wx in 4.0f64..12.0,
        hx in 4.0f64..12.0,
        seed in any::<u64>(),
        dense in any::<bool>(),
    ) {
        let data = values[..cols * rows].to_vec();
        let r_max = f64::from(data.iter().copied().fold(0.0f32, f32::max));
        let (w, h) = (wx * r_max, hx * r_max);
        let raster = Raster::new(w, h, cols, rows, data).unwrap();
        let mut s = Options::new(w, h, raster.min()).seed(seed).scheme(scheme(dense)).wrap(true).raster(raster).build().unwrap();
        s.fill();
        validate_variable(&s);
    }
}

/// What the tiling check would catch: the same field on a plain box leaves pairs closer than
/// the pair rule allows through the seams (so the 3×3 check above is a real one).
#[test]
fn without_wrap_a_variable_set_breaks_the_rule_across_the_seams() {
    let (w, h) = (157.3, 101.9);
    let field = periodic(w, h, 2.0, 6.0, 1.0);
    let mut s = Options::new(w, h, 2.0)
        .seed(4)
        .variable(6.0, &field)
        .build()
        .unwrap();
    s.fill();
    let (p, r) = (s.positions(), s.radii());
    let broken = (0..s.len())
        .flat_map(|a| (0..a).map(move |b| (a, b)))
        .filter(|&(a, b)| {
            let dx = (p[2 * a] - p[2 * b]).abs();
            let dy = (p[2 * a + 1] - p[2 * b + 1]).abs();
            let (tx, ty) = (dx.min(w - dx), dy.min(h - dy));
            tx.hypot(ty) < r[a].max(r[b])
        })
        .count();
    assert!(
        broken > 10,
        "{broken} pairs break the rule through the seams"
    );
}

/// Seamless under a variable radius: growth crosses the seams, so the bands along them hold
/// as many points as a band of the same area in the middle (a uniform field, so the counts
/// compare), and some edges go across.
#[test]
fn a_variable_torus_grows_across_its_seams() {
    let (w, h) = (400.0, 300.0);
    let field = |_: f64, _: f64| 2.0;
    let mut s = Options::new(w, h, 2.0)
        .seed(12)
        .wrap(true)
        .variable(3.0, field)
        .build()
        .unwrap();
    s.fill();
    validate_variable(&s);
    let p = s.positions();
    let band = |lo: f64, hi: f64| {
        (0..s.len())
            .filter(|&i| (lo..hi).contains(&p[2 * i]))
            .count() as f64
    };
    let seam = band(0.0, 6.0) + band(w - 6.0, w);
    let middle = band(w / 2.0 - 6.0, w / 2.0 + 6.0);
    assert!(
        (seam / middle - 1.0).abs() < 0.12,
        "seam {seam}, middle {middle}"
    );
    let across = (0..s.len())
        .filter(|&i| s.parents()[i] != NO_PARENT)
        .filter(|&i| (p[2 * i] - p[2 * s.parents()[i] as usize]).abs() > w / 2.0)
        .count();
    assert!(across > 20, "{across} edges across the x seam");
}

/// On a torus `nearest` goes the short way round: probes near an edge find points across it.
#[test]
fn nearest_on_a_torus_agrees_with_brute_force_round_the_seams() {
    let (w, h) = (120.0, 90.0);
    let field = periodic(w, h, 1.5, 6.0, 0.5);
    let mut s = Options::new(w, h, 1.5)
        .seed(3)
        .wrap(true)
        .variable(6.0, &field)
        .build()
        .unwrap();
    s.fill();
    let p = s.positions();
    let d = |i: usize, x: f64, y: f64| {
        let (dx, dy) = ((p[2 * i] - x).abs(), (p[2 * i + 1] - y).abs());
        dx.min(w - dx).hypot(dy.min(h - dy))
    };
    let mut across = 0;
    for j in 0..45 {
        for i in 0..60 {
            let (x, y) = (i as f64 * 2.0 + 0.3, j as f64 * 2.0 + 0.7);
            let best = (0..s.len())
                .map(|k| d(k, x, y))
                .fold(f64::INFINITY, f64::min);
            let got = s.nearest(x, y).unwrap() as usize;
            assert!((d(got, x, y) - best).abs() < 1e-9, "({x}, {y})");
            let direct = (p[2 * got] - x).hypot(p[2 * got + 1] - y);
            across += usize::from(direct > best + 1e-9);
        }
    }
    assert!(
        across > 10,
        "{across} probes whose nearest is across a seam"
    );
}

/// A grid past 2²⁰ cells, where each step draws the next step's point early and reads its
/// neighbourhood (the fixed radius's banded grid goes without): the set still keeps every invariant, and
/// a hard edge (the radius trebles) is filled on both sides by the gap sweep.
#[test]
fn a_large_grid_with_the_look_ahead_keeps_the_pair_rule() {
    let (w, h) = (1600.0, 900.0); // cells of 1/√2: 2.9 M
    let raster = Raster::new(w, h, 2, 1, vec![1.0, 3.0]).unwrap();
    let mut s = Options::new(w, h, 1.0)
        .seed(21)
        .raster(raster)
        .build()
        .unwrap();
    let (cols, rows) = s.grid_size();
    assert!(cols * rows > 1 << 20, "{cols} × {rows} cells");
    s.fill();
    assert!(s.is_done());
    validate_variable(&s);
    let p = s.positions();
    let right = (0..s.len()).filter(|&i| p[2 * i] >= w / 2.0).count() as f64;
    let left = s.len() as f64 - right;
    // Density goes as 1/r²: about 9× the points where the radius is a third.
    assert!(
        (7.0..11.0).contains(&(left / right)),
        "left {left}, right {right}"
    );
}

/// `memory_bytes` counts the radius raster the sampler holds (was: a 16384² raster held 1 GiB
/// and `memory_bytes` said 2.08 MB).
#[test]
fn memory_bytes_counts_the_radius_raster() {
    let (cols, rows) = (4096, 4096);
    let raster = Raster::new(100.0, 100.0, cols, rows, vec![2.0; cols * rows]).unwrap();
    let small = Raster::new(100.0, 100.0, 1, 1, vec![2.0]).unwrap();
    let o = Options::new(100.0, 100.0, 2.0).seed(1);
    let (big, one) = (
        o.raster(raster).build().unwrap(),
        o.raster(small).build().unwrap(),
    );
    assert_eq!(
        big.memory_bytes() - one.memory_bytes(),
        4 * (cols * rows - 1),
        "64 MiB of radii"
    );
}
