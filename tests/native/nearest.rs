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

/// The map, pixel by pixel, is the one query at each pixel centre: a dense set and a sparse
/// one, a cluster in a corner (the map's far parts see near ties), an empty sampler, on the
/// plane and the torus, for both radii, rasters finer and coarser than the spacing and across
/// the 256-pixel tiles. (The map cuts tiles by which point can be nearest; the query searches
/// rings of cells: two methods, one answer.)
#[test]
fn the_nearest_map_is_the_nearest_point_at_every_pixel_centre() {
    fn check<N: Plane>(s: &Sampler<N>, what: &str) {
        for (cols, rows) in [(1, 1), (7, 5), (60, 40), (131, 257), (300, 3), (270, 9)] {
            let map = s.nearest_map(cols, rows).unwrap();
            assert_eq!(map.len(), (cols * rows) as usize);
            let (sx, sy) = (s.width() / f64::from(cols), s.height() / f64::from(rows));
            for j in 0..rows {
                for i in 0..cols {
                    let (x, y) = ((f64::from(i) + 0.5) * sx, (f64::from(j) + 0.5) * sy);
                    let got = map[(j * cols + i) as usize];
                    let want = s.nearest(x, y).unwrap_or(poisson_tree::NO_PARENT);
                    assert_eq!(
                        got, want,
                        "{what}, {cols} x {rows}: pixel ({i}, {j}) is {got}, the nearest is {want}"
                    );
                }
            }
        }
    }
    let field = |x: f64, _: f64| 2.0 + x / 60.0;
    for wrap in [false, true] {
        let o = Options::new(120.0, 80.0, 2.0).seed(5).wrap(wrap);
        let mut sparse = o.build().unwrap();
        check(&sparse, "empty");
        for k in 0..9 {
            sparse
                .add_seed(7.0 + 13.0 * k as f64, 3.0 + 9.0 * k as f64, 0)
                .unwrap();
        }
        check(&sparse, &format!("nine seeds, wrap {wrap}"));
        let mut cluster = o.build().unwrap();
        cluster.add_seed(2.0, 2.0, 0).unwrap();
        cluster.step_points(60);
        check(&cluster, &format!("a cluster, wrap {wrap}"));
        let mut full = o.build().unwrap();
        full.fill();
        check(&full, &format!("full, wrap {wrap}"));
        let mut variable = o.variable(4.0, field).build().unwrap();
        variable.fill();
        check(&variable, &format!("variable, wrap {wrap}"));
    }
    // A tie: two points 20 from the centre of a 1 × 1 map go to the lower index.
    let mut tie = Options::new(100.0, 100.0, 2.0).seed(1).build().unwrap();
    tie.add_seed(50.0, 70.0, 0).unwrap();
    tie.add_seed(50.0, 30.0, 0).unwrap();
    assert_eq!(tie.nearest_map(1, 1).unwrap(), [0]);
    assert!(tie.nearest_map(0, 4).unwrap().is_empty());
}

/// Points on both sides of a torus's seam, as many ties across it as pixels near it: the map
/// gives each pixel what `nearest` gives. (It measured a tie to a shifted image, `y - h`, where
/// `nearest` measures `min(d, h - d)`: 100 of a million pixels went to the other point.)
#[test]
fn a_tie_across_the_torus_seam_falls_as_nearest_has_it() {
    let mut s = Options::new(100.0, 100.0, 0.5)
        .seed(3)
        .wrap(true)
        .build()
        .unwrap();
    for k in 0..30 {
        s.add_seed(f64::from(k) * 3.0 + 0.25, 0.25, 0).unwrap();
    }
    for k in 0..30 {
        s.add_seed(f64::from(k) * 3.0 + 1.75, 99.75, 0).unwrap();
    }
    let (cols, rows) = (1000, 1000);
    let map = s.nearest_map(cols, rows).unwrap();
    let mut differ = 0;
    // The rows by the seam, where the ties are (the map is checked everywhere above).
    for j in (0..8).chain(rows - 8..rows) {
        for i in 0..cols {
            let (x, y) = ((f64::from(i) + 0.5) * 0.1, (f64::from(j) + 0.5) * 0.1);
            differ += usize::from(Some(map[(j * cols + i) as usize]) != s.nearest(x, y));
        }
    }
    assert_eq!(differ, 0, "pixels whose point is not nearest's");
}
