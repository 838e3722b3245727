//! Maximal sets with a variable radius (a raster): no spot of the domain where a point could be
//! added under the pair rule, proved by an independent probe (tests/common `pair_rule_gaps`),
//! the pair rule kept (`validate_variable`), in both schemes, on a torus, and against the sweep
//! alone, which leaves such spots (so the probe can fail).
use crate::common;
use common::{pair_rule_gaps, validate_variable};
use poisson_tree::{Error, Options, Raster, Scheme, Step};

/// A raster with hard edges: radius 2 beside 9, where growth cannot cross (the sweep's case).
fn raster(w: f64, h: f64) -> Raster {
    let (cols, rows) = (9, 6);
    let data = (0..cols * rows)
        .map(|k| {
            if (k / cols + k % cols) % 3 == 0 {
                9.0
            } else {
                2.0 + (k % 5) as f32 * 0.7
            }
        })
        .collect();
    Raster::new(w, h, cols, rows, data).unwrap()
}

/// The probe's gaps of a filled sampler, and the sampler's own check.
fn gaps(maximal: bool, scheme: Scheme, wrap: bool, seed: u64) -> (usize, Vec<(f64, f64)>) {
    let (w, h) = (240.0, 160.0);
    let field = raster(w, h);
    let probe = field.clone();
    let mut s = Options::new(w, h, 2.0)
        .seed(seed)
        .scheme(scheme)
        .wrap(wrap)
        .maximal(maximal)
        .raster(field)
        .build()
        .unwrap();
    s.fill();
    assert!(s.is_done());
    validate_variable(&s);
    assert_eq!(s.maximal(), maximal);
    let r = |x: f64, y: f64| poisson_tree::RadiusField::radius(&probe, x, y);
    let g = pair_rule_gaps(s.positions(), s.radii(), r, (w, h, 9.0), wrap, 0.25, seed);
    (s.len(), g)
}

#[test]
fn a_maximal_raster_set_leaves_no_spot_a_point_could_take() {
    for scheme in [Scheme::Classic, Scheme::Dense] {
        for wrap in [false, true] {
            for seed in 1..=3 {
                let (n, g) = gaps(true, scheme, wrap, seed);
                assert!(
                    g.is_empty(),
                    "{scheme:?}, wrap {wrap}, seed {seed}: {n} points, {} spots free, e.g. {:?}",
                    g.len(),
                    &g[..g.len().min(4)]
                );
            }
        }
    }
}

#[test]
fn the_sweep_alone_leaves_spots_the_maximal_pass_fills() {
    // Without the pass the probe finds spots (so it can fail); with it, more points and none.
    let (plain, g) = gaps(false, Scheme::Classic, false, 1);
    assert!(
        !g.is_empty(),
        "the sweep alone left no spot: the probe proves nothing here"
    );
    let (full, none) = gaps(true, Scheme::Classic, false, 1);
    assert!(none.is_empty());
    assert!(full > plain, "{full} points with the pass against {plain}");
}

#[test]
fn the_pass_steps_in_bounded_work_and_ends_done() {
    let (w, h) = (240.0, 160.0);
    let mut s = Options::new(w, h, 2.0)
        .seed(5)
        .maximal(true)
        .raster(raster(w, h))
        .build()
        .unwrap();
    let (mut swept, mut steps) = (0, 0);
    loop {
        steps += 1;
        match s.step() {
            Step::Done => break,
            Step::Swept => swept += 1,
            _ => {}
        }
        assert!(steps < 1_000_000);
    }
    assert!(swept > 0, "the sweep and the pass report their steps");
    assert!(s.is_done());
    // Once done, a step adds nothing.
    let n = s.len();
    assert!(matches!(s.step(), Step::Done));
    assert_eq!(s.len(), n);
}

#[test]
fn maximal_with_a_closure_field_is_refused_naming_the_raster() {
    let e = Options::new(100.0, 100.0, 2.0)
        .maximal(true)
        .variable(6.0, |x: f64, _y: f64| 2.0 + x / 25.0)
        .build()
        .unwrap_err();
    assert_eq!(e, Error::MaximalField);
    assert!(e.to_string().contains("takes a raster"), "{e}");
}
