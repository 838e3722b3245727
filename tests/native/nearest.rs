//! `nearest` means one thing for every sampler (src/nearest.rs): the plain distance from any
//! finite position, the shortest way round on a torus, the lower index on a tie, and no answer
//! for a NaN or infinite coordinate. The fixed and the variable radius once disagreed on all
//! three (the variable one clamped the probe to the domain and kept the first point its rings
//! met; the fixed one ignored the torus, and sent NaN to cell 0).

use poisson_tree::{Options, Plane, Sampler, Scheme};

/// The distance from `(x, y)` to point `i` as `nearest` means it.
fn distance<N: Plane>(s: &Sampler<N>, i: usize, x: f64, y: f64) -> f64 {
    let p = s.positions();
    let (mut dx, mut dy) = ((p[2 * i] - x).abs(), (p[2 * i + 1] - y).abs());
    if s.wrap() {
        let (w, h) = (s.width(), s.height());
        (dx, dy) = (dx.rem_euclid(w), dy.rem_euclid(h));
        (dx, dy) = (dx.min(w - dx), dy.min(h - dy));
    }
    dx.hypot(dy)
}

/// Every probe of a lattice over the domain and around it agrees with a brute force, ties
/// included (the lowest index among the nearest).
fn agrees_with_brute_force<N: Plane>(mut s: Sampler<N>, what: &str) {
    assert_eq!(s.nearest(1.0, 1.0), None, "{what}: empty");
    s.fill();
    assert!(s.len() > 100, "{what}");
    let (w, h) = (s.width(), s.height());
    let mut probes = 0;
    for j in -6..=46 {
        for i in -6..=66 {
            let (x, y) = (i as f64 * w / 60.0, j as f64 * h / 40.0);
            let best = (0..s.len())
                .map(|k| (distance(&s, k, x, y), k))
                .min_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)))
                .unwrap();
            let got = s.nearest(x, y).unwrap() as usize;
            assert!(
                distance(&s, got, x, y) == best.0,
                "{what}: ({x}, {y}) gave {got} at {}, nearest is {} at {}",
                distance(&s, got, x, y),
                best.1,
                best.0
            );
            probes += 1;
        }
    }
    assert_eq!(probes, 53 * 73);
    for (x, y) in [
        (f64::NAN, 5.0),
        (5.0, f64::NAN),
        (f64::INFINITY, 5.0),
        (5.0, f64::NEG_INFINITY),
    ] {
        assert_eq!(s.nearest(x, y), None, "{what}: nearest({x}, {y})");
    }
}

#[test]
fn nearest_means_one_thing_for_every_sampler() {
    let field = |x: f64, y: f64| 2.0 + 2.0 * (x / 30.0).sin().abs() + y / 200.0;
    for wrap in [false, true] {
        for scheme in [Scheme::Classic, Scheme::Dense] {
            let o = Options::new(120.0, 80.0, 2.0)
                .seed(4)
                .scheme(scheme)
                .wrap(wrap);
            agrees_with_brute_force(
                o.build().unwrap(),
                &format!("fixed, {scheme:?}, wrap {wrap}"),
            );
            agrees_with_brute_force(
                o.variable(4.5, field).build().unwrap(),
                &format!("variable, {scheme:?}, wrap {wrap}"),
            );
        }
    }
}

#[test]
fn a_tie_goes_to_the_lower_index_in_every_sampler() {
    let o = Options::new(100.0, 100.0, 2.0).seed(1);
    let mut a = o.build().unwrap();
    let mut b = o.variable(3.0, |_: f64, _: f64| 2.5).build().unwrap();
    // Two points 20 from (50, 50), the later one above it: a search that keeps the first
    // point it meets, row by row from the top, names the later one.
    for (x, y) in [(50.0, 70.0), (50.0, 30.0)] {
        a.add_seed(x, y, 0).unwrap();
        b.add_seed(x, y, 0).unwrap();
    }
    assert_eq!(
        (a.nearest(50.0, 50.0), b.nearest(50.0, 50.0)),
        (Some(0), Some(0))
    );
    // On a torus the shortest way round: a point near x = 0 is nearest to a probe near x = w.
    let mut t = Options::new(100.0, 100.0, 2.0)
        .wrap(true)
        .seed(1)
        .build()
        .unwrap();
    t.add_seed(1.0, 50.0, 0).unwrap();
    t.add_seed(90.0, 50.0, 0).unwrap();
    assert_eq!(t.nearest(99.0, 50.0), Some(0));
    assert_eq!(
        t.nearest(199.0, 50.0),
        Some(0),
        "a probe a period away is the same probe"
    );
}
