//! An exact count (`Options::build_exactly`): exactly `n` points, every pair at least the
//! sampler's radius apart, spread as evenly as a Poisson-disc set of that density (ρ ≥ 0.75),
//! the same points for the same seed, and one fill's work on ordinary domains.
use crate::common;
use common::{rho, validate};
use poisson_tree::{Error, Options};

/// A spread of counts and shapes: small, thin, square, wide, on a torus.
#[test]
fn exactly_n_points_spaced_and_spread() {
    for (w, h, n, wrap) in [
        (300.0, 200.0, 1, false),
        (300.0, 200.0, 7, false),
        (300.0, 200.0, 500, false),
        (1000.0, 1000.0, 20_000, false),
        (1000.0, 40.0, 2_000, false),
        (400.0, 400.0, 3_000, true),
        // Thinner than the spacing (a dense tree there is one chain, which stopped short; and
        // taking out leaves only ate it from its ends: minutes of work, the points in a run).
        (10_000.0, 0.01, 1_000, false),
        (20_000.0, 0.01, 200, false),
    ] {
        let s = Options::new(w, h, 1.0)
            .seed(3)
            .wrap(wrap)
            .build_exactly(n)
            .unwrap();
        assert_eq!(s.len(), n as usize, "{w} x {h}, n = {n}");
        validate(&s);
        let q = rho(s.len(), w, h, s.radius());
        // Spread along the length: points in every tenth of it.
        let long = w.max(h);
        let mut tenths = [false; 10];
        for p in s.positions_xy() {
            tenths[((p[0].max(p[1]) / long * 10.0) as usize).min(9)] = true;
        }
        if n >= 100 {
            assert!(
                tenths.iter().all(|&t| t),
                "{w} x {h}, n = {n}: a tenth empty"
            );
        }
        // A few points cannot be dense in the measure's sense; from a few hundred on they are.
        if n >= 500 {
            assert!(q >= 0.75, "{w} x {h}, n = {n}: rho {q}");
        }
        eprintln!("{w} x {h}, n = {n}: r = {:.3}, rho = {q:.3}", s.radius());
    }
}

/// Spread, not grown from one corner: the four quadrants hold a quarter each, within 10 %.
#[test]
fn the_last_pass_spreads_over_the_domain() {
    let (w, h, n) = (800.0, 800.0, 10_000u32);
    let s = Options::new(w, h, 1.0).seed(5).build_exactly(n).unwrap();
    let mut quarters = [0usize; 4];
    for p in s.positions_xy() {
        quarters[usize::from(p[0] >= w / 2.0) + 2 * usize::from(p[1] >= h / 2.0)] += 1;
    }
    for q in quarters {
        assert!(
            (q as f64 - n as f64 / 4.0).abs() < 0.1 * n as f64 / 4.0,
            "{quarters:?}"
        );
    }
}

#[test]
fn the_same_seed_gives_the_same_points() {
    let a = Options::new(500.0, 300.0, 1.0)
        .seed(9)
        .points_exactly(1234)
        .unwrap();
    let b = Options::new(500.0, 300.0, 1.0)
        .seed(9)
        .points_exactly(1234)
        .unwrap();
    let c = Options::new(500.0, 300.0, 1.0)
        .seed(10)
        .points_exactly(1234)
        .unwrap();
    assert_eq!(a, b);
    assert_ne!(a, c);
}

/// The work, in fills: one dense fill at `r² = 0.75 A / n` holds enough on these domains, so
/// the radius is that one (a fill that held too few would shrink it by 5 % and fill again).
#[test]
fn one_fill_suffices_on_ordinary_domains() {
    for (w, h, n) in [
        (1000.0, 1000.0, 30_000u32),
        (640.0, 360.0, 2_000),
        (300.0, 200.0, 500),
    ] {
        let s = Options::new(w, h, 1.0).seed(2).build_exactly(n).unwrap();
        let first = (0.75 * w * h / f64::from(n)).sqrt();
        assert_eq!(s.radius(), first, "{w} x {h}, n = {n}: more than one fill");
    }
}

/// `tries(1)`: a dense point retires after its one child, so a fill is one chain of a few
/// points; the maximal pass fills the rest (it was `Error::Count` for any `n`).
#[test]
fn one_try_still_gives_the_count() {
    for n in [10, 1_000] {
        let s = Options::new(500.0, 500.0, 1.0)
            .seed(3)
            .tries(1)
            .build_exactly(n)
            .unwrap();
        assert_eq!(s.len(), n as usize);
        validate(&s);
    }
}

#[test]
fn a_count_of_zero_or_past_the_grid_is_an_error() {
    assert_eq!(
        Options::new(100.0, 100.0, 1.0)
            .build_exactly(0)
            .unwrap_err(),
        Error::Count(0)
    );
    let e = Options::new(100.0, 100.0, 1.0)
        .build_exactly(u32::MAX)
        .unwrap_err();
    assert_eq!(e, Error::Count(u32::MAX));
    assert!(e.to_string().contains("count") && e.to_string().contains("4294967295"));
    // Bad options are the options' errors.
    assert!(matches!(
        Options::new(f64::NAN, 100.0, 1.0).build_exactly(10),
        Err(Error::Width(_))
    ));
}

/// The C of tests/native/shape.rs: a concave polygon with two holes, of area 29,000 in 300 × 200.
fn c_shape() -> poisson_tree::Shape {
    poisson_tree::Shape::polygon(common::c_shape())
}

#[test]
fn exactly_n_points_inside_a_polygon_and_a_mask_spread_as_a_poisson_disc_set() {
    let area = 260.0 * 160.0 - 170.0 * 60.0 - 2.0 * 1200.0;
    let c = c_shape();
    let inside_c = |[x, y]: [f64; 2]| {
        (20.0..280.0).contains(&x)
            && (20.0..180.0).contains(&y)
            && !((110.0..280.0).contains(&x) && (70.0..130.0).contains(&y))
            && !((40.0..80.0).contains(&x)
                && ((40.0..70.0).contains(&y) || (120.0..150.0).contains(&y)))
    };
    // A mask of the same C: 2 × 2 units a pixel.
    let (cols, rows) = (150, 100);
    let data: Vec<u8> = (0..cols * rows)
        .map(|k| {
            u8::from(inside_c([
                2.0 * (k % cols) as f64 + 1.0,
                2.0 * (k / cols) as f64 + 1.0,
            ]))
        })
        .collect();
    let mask = poisson_tree::Shape::mask(cols, rows, data, 1);
    for (shape, what) in [(&c, "polygon"), (&mask, "mask")] {
        for n in [1, 50, 800, 3000] {
            let s = Options::new(300.0, 200.0, 1.0)
                .seed(11)
                .build_exactly_within(n, shape)
                .unwrap();
            assert_eq!(s.len(), n as usize, "{what}, n = {n}");
            validate(&s);
            assert!(
                s.positions_xy().iter().all(|&p| inside_c(p)),
                "{what}, n = {n}: a point outside"
            );
            // ρ over the shape's area (rho() takes a w × h domain).
            let q = rho(s.len(), area, 1.0, s.radius());
            if n >= 800 {
                assert!(q >= 0.75, "{what}, n = {n}: rho {q}");
            }
            // One fill's work, about: the count's iterations against a plain fill at its radius.
            let mut one = Options::new(300.0, 200.0, s.radius())
                .seed(11)
                .build_within(shape)
                .unwrap();
            one.fill();
            assert!(
                s.iterations() <= 3 * one.iterations().max(1) + 64,
                "{what}, n = {n}: {} iterations, a fill {}",
                s.iterations(),
                one.iterations()
            );
        }
    }
}

#[test]
fn a_count_at_a_given_radius_is_exact_or_an_error_that_it_does_not_fit() {
    let s = Options::new(200.0, 100.0, 4.0)
        .seed(2)
        .build_exactly_spaced(300)
        .unwrap();
    assert_eq!((s.len(), s.radius()), (300, 4.0));
    validate(&s);
    // About 1.15 / r² hold at most (Oler): 1.15 · 20,000 / 16 = 1,437; 2,000 cannot fit.
    assert_eq!(
        Options::new(200.0, 100.0, 4.0)
            .seed(2)
            .build_exactly_spaced(2000)
            .unwrap_err(),
        Error::Count(2000)
    );
}

/// A count is what the caller asked for: the sampler is done, and stepping or `fill()` adds no
/// point past it, in a rectangle, a polygon and at a given radius (was: every point active, so
/// a `fill()` after `count: 50` added 13, and after `radius: 5, count: 50` added 5,261).
#[test]
fn a_count_sampler_is_done_and_a_fill_adds_nothing() {
    let o = || Options::new(500.0, 300.0, 1.0).seed(1);
    let samplers = [
        o().build_exactly(50).unwrap(),
        o().build_exactly_within(80, &c_shape()).unwrap(),
        Options::new(500.0, 300.0, 5.0)
            .seed(1)
            .build_exactly_spaced(50)
            .unwrap(),
    ];
    for mut s in samplers {
        let n = s.len();
        assert!(s.is_done(), "{n} points, not done");
        assert_eq!(s.fill(), 0);
        assert_eq!(s.len(), n);
        // reset() starts an ordinary fill at the count's radius.
        s.reset();
        assert!(s.fill() > 0);
    }
}

/// A shape far smaller than its domain: its own area's spacing needs more cells than the cap,
/// so the count is spaced at the finest the grid allows (was: `count: 1` in a triangle of side
/// 1 or 1e-3 refused as not fitting), exact and inside; a count past what fits there is still
/// an error.
#[test]
fn a_count_in_a_tiny_shape_is_exact_or_an_error_that_it_does_not_fit() {
    for (side, n) in [(1.0, 1), (3.0, 5), (1e-3, 1), (1e-6, 1)] {
        let ring = vec![[10.0, 10.0], [10.0 + side, 10.0], [10.0, 10.0 + side]];
        let shape = poisson_tree::Shape::polygon(vec![ring]);
        let s = Options::new(200.0, 200.0, 1.0)
            .seed(2)
            .build_exactly_within(n, &shape)
            .unwrap_or_else(|e| panic!("side {side}, count {n}: {e}"));
        assert_eq!(s.len(), n as usize);
        validate(&s);
        for p in s.positions_xy() {
            let (x, y) = (p[0] - 10.0, p[1] - 10.0);
            assert!(
                x >= 0.0 && y >= 0.0 && x + y <= side * (1.0 + 1e-9),
                "side {side}: {p:?} outside"
            );
        }
    }
    let ring = vec![[10.0, 10.0], [10.001, 10.0], [10.0, 10.001]];
    let e = Options::new(200.0, 200.0, 1.0)
        .build_exactly_within(50, &poisson_tree::Shape::polygon(vec![ring]))
        .unwrap_err();
    assert_eq!(e, Error::Count(50));
}
