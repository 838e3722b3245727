//! Domains of any shape (src/shape.rs), checked against a point-in-polygon test written here
//! independently (winding numbers, not the sampler's crossing rule).
use crate::common;
use common::validate;
use poisson_tree::{Error, Options, Scheme, SeedError, Shape, Step};

type Ring = Vec<[f64; 2]>;

use common::c_shape;

/// The winding number of `p` round `ring` (Sunday's algorithm): nonzero inside.
fn winding(ring: &[[f64; 2]], [x, y]: [f64; 2]) -> i32 {
    let n = ring.len();
    let mut w = 0;
    for i in 0..n {
        let ([ax, ay], [bx, by]) = (ring[i], ring[(i + 1) % n]);
        let side = (bx - ax) * (y - ay) - (by - ay) * (x - ax);
        if ay <= y && by > y && side > 0.0 {
            w += 1;
        } else if ay > y && by <= y && side < 0.0 {
            w -= 1;
        }
    }
    w
}

/// Inside a polygon of rings with simple, nested-once rings: in the outer, in no hole.
fn inside(rings: &[Ring], p: [f64; 2]) -> bool {
    winding(&rings[0], p) != 0 && rings[1..].iter().all(|h| winding(h, p) == 0)
}

/// The distance from `p` to the rings' outline.
fn to_outline(rings: &[Ring], [x, y]: [f64; 2]) -> f64 {
    let mut best = f64::INFINITY;
    for ring in rings {
        for i in 0..ring.len() {
            let ([ax, ay], [bx, by]) = (ring[i], ring[(i + 1) % ring.len()]);
            let (dx, dy) = (bx - ax, by - ay);
            let t = (((x - ax) * dx + (y - ay) * dy) / (dx * dx + dy * dy)).clamp(0.0, 1.0);
            best = best.min((x - ax - t * dx).hypot(y - ay - t * dy));
        }
    }
    best
}

#[test]
fn every_point_of_a_concave_polygon_with_holes_is_inside_it() {
    let rings = c_shape();
    let shape = Shape::polygon(rings.clone());
    for scheme in [Scheme::Classic, Scheme::Dense] {
        for seed in 0..4 {
            let mut s = Options::new(300.0, 200.0, 4.0)
                .seed(seed)
                .scheme(scheme)
                .build_within(&shape)
                .unwrap();
            s.fill();
            validate(&s);
            for &p in s.positions_xy() {
                // Within rounding of the outline the two rules may differ on an edge point.
                assert!(
                    inside(&rings, p) || to_outline(&rings, p) < 1e-9,
                    "{scheme:?} seed {seed}: {p:?} is outside the shape"
                );
            }
            // Filled: as many points a unit of area as a rectangle gets (≥ 0.55/r² classic).
            let area = 260.0 * 160.0 - 170.0 * 60.0 - 2.0 * 1200.0;
            let density = s.len() as f64 * 16.0 / area;
            assert!(
                density > 0.55,
                "{scheme:?} seed {seed}: {density} points per r²"
            );
        }
    }
}

#[test]
fn every_piece_of_a_shape_in_many_pieces_gets_points_without_a_seed_of_the_callers() {
    // Twelve islands 30 apart, each far more than 2r from the others: Bridson cannot jump.
    let islands: Vec<Vec<Ring>> = (0..12)
        .map(|k| {
            let (x, y) = (10.0 + 50.0 * (k % 6) as f64, 10.0 + 60.0 * (k / 6) as f64);
            vec![vec![
                [x, y],
                [x + 20.0, y],
                [x + 20.0, y + 25.0],
                [x, y + 25.0],
            ]]
        })
        .collect();
    let shape = Shape::polygons(islands.clone());
    let mut s = Options::new(300.0, 130.0, 2.5)
        .seed(9)
        .build_within(&shape)
        .unwrap();
    s.fill();
    validate(&s);
    for (k, rings) in islands.iter().enumerate() {
        let n = s
            .positions_xy()
            .iter()
            .filter(|&&p| inside(rings, p))
            .count();
        assert!(n >= 30, "island {k} has {n} points");
    }
}

#[test]
fn the_same_seed_gives_the_same_set_in_a_shape() {
    let shape = Shape::polygon(c_shape());
    let run = || {
        let mut s = Options::new(300.0, 200.0, 3.0)
            .seed(77)
            .build_within(&shape)
            .unwrap();
        s.fill();
        s.positions().to_vec()
    };
    assert_eq!(run(), run());
}

#[test]
fn a_mask_rasterised_from_the_shape_gives_no_point_on_an_empty_pixel() {
    let rings = c_shape();
    let (cols, rows) = (150, 100); // 2 × 2 units a pixel
    let data: Vec<u8> = (0..cols * rows)
        .map(|k| {
            let (i, j) = (k % cols, k / cols);
            if inside(&rings, [2.0 * i as f64 + 1.0, 2.0 * j as f64 + 1.0]) {
                255
            } else {
                0
            }
        })
        .collect();
    let shape = Shape::mask(cols, rows, data.clone(), 128);
    for scheme in [Scheme::Classic, Scheme::Dense] {
        let mut s = Options::new(300.0, 200.0, 3.0)
            .seed(3)
            .scheme(scheme)
            .build_within(&shape)
            .unwrap();
        s.fill();
        validate(&s);
        assert!(s.len() > 1000);
        for &[x, y] in s.positions_xy() {
            let (i, j) = ((x / 2.0) as usize, (y / 2.0) as usize);
            assert_eq!(data[j * cols + i], 255, "({x}, {y}) is on an empty pixel");
        }
    }
}

#[test]
fn the_outline_is_half_open_like_the_domain() {
    // The square [10, 20)²: a point on its left or bottom edge is inside, on its right or top
    // edge outside (module docs of src/shape.rs).
    let square = Shape::polygon(vec![vec![
        [10.0, 10.0],
        [20.0, 10.0],
        [20.0, 20.0],
        [10.0, 20.0],
    ]]);
    let mut s = Options::new(30.0, 30.0, 0.5)
        .seed(1)
        .build_within(&square)
        .unwrap();
    assert!(s.add_seed(10.0, 15.0, 0).is_ok(), "left edge");
    assert!(s.add_seed(15.0, 10.0, 0).is_ok(), "bottom edge");
    assert_eq!(
        s.add_seed(20.0, 15.0, 0),
        Err(SeedError::OutsideShape),
        "right edge"
    );
    assert_eq!(
        s.add_seed(15.0, 20.0, 0),
        Err(SeedError::OutsideShape),
        "top edge"
    );
    assert_eq!(s.add_seed(25.0, 25.0, 0), Err(SeedError::OutsideShape));
    assert_eq!(s.add_seed(35.0, 25.0, 0), Err(SeedError::OutOfBounds));
    assert!(s.add_seed(15.0, 15.0, 0).is_ok());
}

#[test]
fn a_closure_is_a_shape() {
    let disc = Shape::from_fn(|x, y| (x - 50.0).hypot(y - 50.0) < 40.0);
    let mut s = Options::new(100.0, 100.0, 2.0)
        .seed(2)
        .build_within(&disc)
        .unwrap();
    s.fill();
    validate(&s);
    assert!(s.len() > 500);
    assert!(
        s.positions_xy()
            .iter()
            .all(|p| (p[0] - 50.0).hypot(p[1] - 50.0) < 40.0)
    );
}

#[test]
fn a_variable_radius_fills_a_mask() {
    // Stipples inside a logo: a radius raster and a mask together.
    let (cols, rows) = (60, 40);
    let data: Vec<u8> = (0..cols * rows)
        .map(|k| u8::from((k % cols) < 40) * 255)
        .collect();
    let radii: Vec<f32> = (0..12).map(|k| 1.5 + k as f32 * 0.2).collect();
    let mut s = Options::new(120.0, 80.0, 1.5)
        .seed(4)
        .raster(poisson_tree::Raster::new(120.0, 80.0, 4, 3, radii).unwrap())
        .build_within(&Shape::mask(cols, rows, data, 1))
        .unwrap();
    s.fill();
    common::validate_variable(&s);
    assert!(s.len() > 200);
    assert!(s.positions_xy().iter().all(|p| p[0] < 80.0));
}

#[test]
fn bad_shapes_are_errors_that_name_what_was_wrong() {
    let o = Options::new(100.0, 100.0, 2.0).seed(1);
    let sq = |x: f64| vec![[x, x], [x + 10.0, x], [x + 10.0, x + 10.0], [x, x + 10.0]];
    let err = |rings: Vec<Ring>| o.build_within(&Shape::polygon(rings)).unwrap_err();
    assert_eq!(
        err(vec![vec![[1.0, 1.0], [5.0, 5.0], [1.0, 1.0]]]),
        Error::PolygonRing(0)
    );
    assert_eq!(
        err(vec![vec![[1.0, 1.0], [5.0, 5.0], [5.0, 5.0], [1.0, 1.0]]]),
        Error::PolygonRing(0)
    );
    assert_eq!(err(vec![]), Error::PolygonRing(0));
    assert_eq!(
        err(vec![
            sq(10.0),
            vec![[11.0, 11.0], [f64::NAN, 12.0], [12.0, 14.0]]
        ]),
        Error::PolygonVertex(1, 1)
    );
    assert_eq!(
        err(vec![vec![[1.0, 1.0], [f64::INFINITY, 1.0], [2.0, 3.0]]]),
        Error::PolygonVertex(0, 1)
    );
    assert_eq!(
        err(vec![vec![[1.0, 1.0], [2.0, 2.0], [3.0, 3.0]]]),
        Error::PolygonArea(0)
    );
    assert_eq!(err(vec![sq(10.0), sq(50.0)]), Error::PolygonHole(1));
    assert_eq!(
        err(vec![vec![[-1.0, 1.0], [5.0, 1.0], [5.0, 5.0]]]),
        Error::PolygonVertex(0, 0)
    );
    assert_eq!(
        err(vec![vec![[1.0, 1.0], [101.0, 1.0], [5.0, 5.0]]]),
        Error::PolygonVertex(0, 1)
    );
    // A vertex on the domain's far edge is fine (the edge itself is outside, half-open).
    assert!(
        o.build_within(&Shape::polygon(vec![vec![
            [0.0, 0.0],
            [100.0, 0.0],
            [100.0, 100.0]
        ]]))
        .is_ok()
    );
    assert_eq!(
        o.build_within(&Shape::mask(3, 3, vec![1; 8], 1))
            .unwrap_err(),
        Error::Mask(8)
    );
    assert_eq!(
        o.build_within(&Shape::mask(0, 3, vec![], 1)).unwrap_err(),
        Error::Mask(0)
    );
    assert_eq!(
        o.build_within(&Shape::mask(2, 2, vec![0, 10, 20, 30], 31))
            .unwrap_err(),
        Error::MaskEmpty
    );
    assert_eq!(
        o.wrap(true)
            .build_within(&Shape::polygon(vec![sq(10.0)]))
            .unwrap_err(),
        Error::ShapeUnsupported
    );
    assert_eq!(
        o.maximal(true)
            .build_within(&Shape::from_fn(|_, _| true))
            .unwrap_err(),
        Error::ShapeUnsupported
    );
    // Each says what was wrong, with where.
    let text = Error::PolygonVertex(1, 1).to_string();
    assert!(
        text.contains("polygon") && text.contains("ring 1, vertex 1"),
        "{text}"
    );
    // A self-crossing ring is not refused: the even-odd rule says what it holds.
    let bowtie = vec![vec![[10.0, 10.0], [50.0, 50.0], [50.0, 10.0], [10.0, 50.0]]];
    let mut s = o.build_within(&Shape::polygon(bowtie)).unwrap();
    s.fill();
    assert!(s.len() > 50);
}

#[test]
fn a_shape_with_ten_thousand_vertices_costs_about_what_a_square_does() {
    // A 10,000-gon (a wavy circle) against its bounding square: iterations per point, a measure
    // of work that timing on a shared machine is not.
    let n = 10_000;
    let ring: Ring = (0..n)
        .map(|k| {
            let a = k as f64 / n as f64 * std::f64::consts::TAU;
            let rr = 90.0 + 5.0 * (40.0 * a).sin();
            [100.0 + rr * a.cos(), 100.0 + rr * a.sin()]
        })
        .collect();
    let mut s = Options::new(200.0, 200.0, 2.0)
        .seed(8)
        .build_within(&Shape::polygon(vec![ring]))
        .unwrap();
    s.fill();
    validate(&s);
    let shaped = s.iterations() as f64 / s.len() as f64;
    let mut b = Options::new(200.0, 200.0, 2.0).seed(8).build().unwrap();
    b.fill();
    let square = b.iterations() as f64 / b.len() as f64;
    assert!(
        shaped < 1.2 * square,
        "{shaped} iterations a point in the shape, {square} in the square"
    );
    assert!(
        s.memory_bytes() < 3 * b.memory_bytes(),
        "{} bytes, square {}",
        s.memory_bytes(),
        b.memory_bytes()
    );
}

/// Every probe of a fine grid inside the shape (by this file's test) within `r` of a sample.
fn assert_maximal_inside(
    pos: &[[f64; 2]],
    r: f64,
    w: f64,
    h: f64,
    inside: impl Fn([f64; 2]) -> bool,
    what: &str,
) {
    let step = r / 7.0;
    let (cols, rows) = ((w / step) as usize, (h / step) as usize);
    let mut grid: std::collections::HashMap<(i64, i64), Vec<[f64; 2]>> = Default::default();
    for &p in pos {
        grid.entry(((p[0] / r) as i64, (p[1] / r) as i64))
            .or_default()
            .push(p);
    }
    for j in 0..rows {
        for i in 0..cols {
            let q = [(i as f64 + 0.5) * step, (j as f64 + 0.5) * step];
            if !inside(q) {
                continue;
            }
            let (ci, cj) = ((q[0] / r) as i64, (q[1] / r) as i64);
            let near = (-1..=1)
                .flat_map(|a| (-1..=1).map(move |b| (ci + a, cj + b)))
                .any(|c| {
                    grid.get(&c).is_some_and(|v| {
                        v.iter()
                            .any(|p| (p[0] - q[0]).hypot(p[1] - q[1]) <= r * (1.0 + 1e-9))
                    })
                });
            assert!(
                near,
                "{what}: the probe {q:?} is inside and farther than r from every sample"
            );
        }
    }
}

#[test]
fn maximal_in_a_shape_leaves_no_probe_inside_farther_than_r() {
    let rings = c_shape();
    let shape = Shape::polygon(rings.clone());
    for scheme in [Scheme::Classic, Scheme::Dense] {
        for (seed, tries) in [(1, 30), (2, 3)] {
            let mut s = Options::new(300.0, 200.0, 4.0)
                .seed(seed)
                .tries(tries)
                .scheme(scheme)
                .maximal(true)
                .build_within(&shape)
                .unwrap();
            s.fill();
            validate(&s);
            assert!(s.is_done());
            let what = format!("{scheme:?}, k = {tries}");
            assert_maximal_inside(
                s.positions_xy(),
                4.0,
                300.0,
                200.0,
                |p| inside(&rings, p) && to_outline(&rings, p) > 1e-6,
                &what,
            );
        }
    }
    // A mask, with thin necks: two blobs joined by a corridor one pixel (1.5 r) wide.
    let (cols, rows) = (100, 60);
    let on = |i: usize, j: usize| (!(35..65).contains(&i) || j == 29) && (5..55).contains(&j);
    let data: Vec<u8> = (0..cols * rows)
        .map(|k| u8::from(on(k % cols, k / cols)))
        .collect();
    let mut s = Options::new(300.0, 180.0, 2.0)
        .seed(6)
        .tries(5)
        .maximal(true)
        .build_within(&Shape::mask(cols, rows, data, 1))
        .unwrap();
    s.fill();
    validate(&s);
    assert_maximal_inside(
        s.positions_xy(),
        2.0,
        300.0,
        180.0,
        |[x, y]| on((x / 3.0) as usize, (y / 3.0) as usize),
        "mask",
    );
}

#[test]
fn the_shape_test_agrees_with_an_independent_even_odd_rule() {
    // A self-crossing random 60-gon and a hole: 20,000 random spots, each the sampler's
    // inside-or-not (a seed's test, at a small radius, too close counting as inside as it is only tested inside) against
    // the parity of the winding numbers, which is the even-odd rule.
    let mut rng = common::TestRng(5);
    let star: Ring = (0..60)
        .map(|_| [10.0 + 180.0 * rng.unit(), 10.0 + 180.0 * rng.unit()])
        .collect();
    let hole: Ring = vec![[90.0, 90.0], [110.0, 90.0], [110.0, 110.0], [90.0, 110.0]];
    let rings = vec![star, hole];
    let shape = Shape::polygons(vec![vec![rings[0].clone()], vec![rings[1].clone()]]);
    let mut s = Options::new(200.0, 200.0, 0.2)
        .max_cells(1 << 22)
        .seed(1)
        .build_within(&shape)
        .unwrap();
    let mut checked = 0;
    for _ in 0..20_000 {
        let p = [200.0 * rng.unit(), 200.0 * rng.unit()];
        if to_outline(&rings, p) < 1e-9 {
            continue;
        }
        let odd = rings.iter().map(|r| winding(r, p)).sum::<i32>() % 2 != 0;
        // Too close to an earlier spot is inside too (the shape is tested first).
        let got = s.add_seed(p[0], p[1], 0);
        assert_eq!(got != Err(SeedError::OutsideShape), odd, "{p:?}: {got:?}");
        checked += 1;
    }
    assert!(checked > 19_000);
}

/// Regressions from a red-team pass (session 21).
#[test]
fn a_strip_thinner_than_a_cell_gets_points_even_when_the_first_seeds_miss() {
    // Was: the 32 first tries all missed a 0.1-high strip, the sampler stayed empty, and even
    // maximal, whose pass would have found it, never ran.
    let strip = Shape::polygon(vec![vec![
        [0.0, 500.0],
        [1000.0, 500.0],
        [1000.0, 500.1],
        [0.0, 500.1],
    ]]);
    for maximal in [false, true] {
        for seed in 0..6 {
            let mut s = Options::new(1000.0, 1000.0, 5.0)
                .seed(seed)
                .maximal(maximal)
                .build_within(&strip)
                .unwrap();
            s.fill();
            validate(&s);
            // Bridson alone rarely grows along a strip 0.1 high (few candidates land in it);
            // the pass fills it.
            let least = if maximal { 90 } else { 1 };
            assert!(
                s.len() >= least,
                "maximal {maximal}, seed {seed}: {} points along a 1000-long strip at r = 5",
                s.len()
            );
        }
    }
}

#[test]
fn slivers_and_specks_far_thinner_than_a_cell_are_each_seeded() {
    // Was: a seed's spot was tried uniformly over its piece's cells, which a sliver of 0.02
    // fills a fiftieth of: 26 to 37 of 40 stayed empty.
    let slivers: Vec<Vec<Ring>> = (0..40)
        .map(|k| {
            let (x, y) = (5.0 + 24.0 * (k % 8) as f64, 5.0 + 9.0 * (k / 8) as f64);
            vec![vec![
                [x, y],
                [x + 20.0, y],
                [x + 20.0, y + 0.02],
                [x, y + 0.02],
            ]]
        })
        .collect();
    let mut s = Options::new(200.0, 50.0, 1.0)
        .seed(3)
        .build_within(&Shape::polygons(slivers.clone()))
        .unwrap();
    s.fill();
    validate(&s);
    for (k, rings) in slivers.iter().enumerate() {
        assert!(
            s.positions_xy().iter().any(|&p| inside(rings, p)),
            "sliver {k} has no point"
        );
    }
}

#[test]
fn a_count_in_a_thin_ring_costs_about_one_fill() {
    // Was: the area a count's radius comes from counted each outline cell as half inside, many
    // times a thin shape's area; the fills shrank 5 % at a time from far too large a radius.
    let n = 64;
    let ring = |r: f64| -> Ring {
        (0..n)
            .map(|k| {
                let a = k as f64 / n as f64 * std::f64::consts::TAU;
                [100.0 + r * a.cos(), 100.0 + r * a.sin()]
            })
            .collect()
    };
    let shape = Shape::polygon(vec![ring(80.0), ring(78.0)]);
    for count in [100, 2000] {
        let s = Options::new(200.0, 200.0, 1.0)
            .seed(1)
            .build_exactly_within(count, &shape)
            .unwrap();
        assert_eq!(s.len(), count as usize);
        validate(&s);
        let mut one = Options::new(200.0, 200.0, s.radius())
            .seed(1)
            .scheme(Scheme::Dense)
            .maximal(true)
            .build_within(&shape)
            .unwrap();
        one.fill();
        assert!(
            s.iterations() <= 3 * one.iterations() + 64,
            "count {count}: {} iterations, one fill {}",
            s.iterations(),
            one.iterations()
        );
    }
}

/// The hole check tested each vertex of a hole against every edge of its outer ring: two rings
/// of 100,000 vertices were 10¹⁰ tests, minutes. Now each vertex meets the edges of its row.
/// The same answers: a hole inside, one touching its ring from inside, one vertex out, and a
/// second polygon's hole (its ring number counts every ring before it).
#[test]
fn a_hole_is_checked_against_the_edges_of_its_row_not_the_whole_ring() {
    let ring = |n: usize, r: f64, cx: f64| -> Ring {
        (0..n)
            .map(|k| {
                let a = k as f64 / n as f64 * std::f64::consts::TAU;
                [cx + r * a.cos(), 100.0 + r * a.sin()]
            })
            .collect()
    };
    let o = Options::new(400.0, 200.0, 2.0).seed(1);
    let build = |polygons: Vec<Vec<Ring>>| o.build_within(&Shape::polygons(polygons)).map(|_| ());
    let n = 100_000;
    assert_eq!(
        build(vec![vec![ring(n, 90.0, 100.0), ring(n, 60.0, 100.0)]]),
        Ok(())
    );
    // Touching: the hole's leftmost vertex on the outer square's left edge.
    let square: Ring = vec![[10.0, 10.0], [190.0, 10.0], [190.0, 190.0], [10.0, 190.0]];
    let touching: Ring = vec![[10.0, 100.0], [50.0, 80.0], [50.0, 120.0]];
    assert_eq!(build(vec![vec![square.clone(), touching]]), Ok(()));
    let mut poking = ring(n, 60.0, 100.0);
    poking[n / 4][1] = 195.0;
    assert_eq!(
        build(vec![vec![ring(n, 90.0, 100.0), poking.clone()]]),
        Err(Error::PolygonHole(1))
    );
    assert_eq!(
        build(vec![
            vec![square],
            vec![ring(n, 90.0, 300.0), ring(n, 60.0, 300.0), {
                let mut p = ring(1000, 60.0, 300.0);
                p[500][0] = 395.0;
                p
            }]
        ]),
        Err(Error::PolygonHole(3))
    );
}

#[test]
fn a_polygon_closer_than_a_cell_to_another_gets_points_when_it_has_room() {
    // Was: pieces are cells, so a speck a fraction of r beside a square shared the square's
    // piece and its seed; the square's growth jumped the gap only by chance (19 of 960 specks
    // stayed empty with room for a point). Now each polygon gets a second chance.
    let r = 2.0;
    let square =
        |x: f64, y: f64, a: f64| vec![vec![[x, y], [x + a, y], [x + a, y + a], [x, y + a]]];
    let a = 0.9 * r;
    for seed in 0..40 {
        for gap in [0.2, 0.5, 0.9] {
            let mut polygons = vec![square(5.0, 5.0, 40.0)];
            for k in 0..8 {
                polygons.push(square(45.0 + gap * r, 6.0 + 4.8 * k as f64, a));
            }
            let mut s = Options::new(60.0, 50.0, r)
                .seed(seed)
                .build_within(&Shape::polygons(polygons.clone()))
                .unwrap();
            s.fill();
            validate(&s);
            let p = s.positions_xy();
            for (k, speck) in polygons[1..].iter().enumerate() {
                if p.iter().any(|&q| inside(speck, q)) {
                    continue;
                }
                let [x0, y0] = speck[0][0];
                let room = (0..400).any(|n| {
                    let (x, y) = (
                        x0 + a * ((n % 20) as f64 + 0.5) / 20.0,
                        y0 + a * ((n / 20) as f64 + 0.5) / 20.0,
                    );
                    p.iter().all(|&[px, py]| (px - x).hypot(py - y) >= r)
                });
                assert!(
                    !room,
                    "seed {seed}, gap {gap}r: speck {k} is empty with room for a point"
                );
            }
        }
    }
}

#[test]
fn is_done_means_a_step_would_do_nothing_more_in_a_shape_even_one_with_no_room() {
    // Was: is_done() said true while a polygon's second chance was still to come (the next step
    // placed a point), and never said true for a shape with no room (an empty set).
    let square =
        |x: f64, y: f64, a: f64| vec![vec![[x, y], [x + a, y], [x + a, y + a], [x, y + a]]];
    for seed in 0..20 {
        let shape = Shape::polygons(vec![square(5.0, 5.0, 10.0), square(15.3, 8.0, 0.5)]);
        let mut stepped = Options::new(50.0, 50.0, 1.0)
            .seed(seed)
            .build_within(&shape)
            .unwrap();
        let mut steps = 0;
        while !stepped.is_done() {
            stepped.step();
            steps += 1;
            assert!(steps < 100_000, "seed {seed}: never done");
        }
        assert_eq!(
            stepped.step(),
            Step::Done,
            "seed {seed}: done, yet a step did more"
        );
        let mut filled = Options::new(50.0, 50.0, 1.0)
            .seed(seed)
            .build_within(&shape)
            .unwrap();
        filled.fill();
        assert_eq!(stepped.len(), filled.len(), "seed {seed}");
    }
    // Two copies of one square cancel under the even-odd rule: nothing inside.
    let none = Shape::polygons(vec![square(5.0, 5.0, 10.0), square(5.0, 5.0, 10.0)]);
    let mut s = Options::new(50.0, 50.0, 1.0)
        .seed(1)
        .build_within(&none)
        .unwrap();
    assert_eq!(s.step(), Step::Done);
    assert!(s.is_done() && s.is_empty());
}

#[test]
fn a_shape_of_many_pieces_seeds_them_a_bounded_number_a_step() {
    // Was: the step after the growth tried 32 spots in every one of 10,000 polygons at once.
    let islands: Vec<Vec<Ring>> = (0..10_000)
        .map(|k| {
            let (x, y) = (1.0 + 3.0 * (k % 100) as f64, 1.0 + 3.0 * (k / 100) as f64);
            vec![vec![[x, y], [x + 0.5, y], [x + 0.5, y + 0.5], [x, y + 0.5]]]
        })
        .collect();
    let mut s = Options::new(301.0, 301.0, 1.0)
        .seed(2)
        .build_within(&Shape::polygons(islands.clone()))
        .unwrap();
    let mut swept = 0;
    loop {
        match s.step() {
            Step::Done => break,
            Step::Swept => swept += 1,
            _ => {}
        }
    }
    validate(&s);
    let filled = islands
        .iter()
        .filter(|rings| s.positions_xy().iter().any(|&p| inside(rings, p)))
        .count();
    assert_eq!(filled, islands.len(), "every island has its point");
    // Each island's second chance misses (it has its point): 10,000 polygons, at most 64 a step.
    assert!(swept >= 10_000 / 64, "{swept} steps swept");
}

/// No spot inside (by `inside`) of a filled, maximal sampler with `raster`'s radii where a point
/// could still be added under the pair rule (tests/common `pair_rule_gaps`, a lattice of `step`).
fn assert_no_pair_gap_inside(
    s: &poisson_tree::VariableSampler<poisson_tree::Raster>,
    raster: &poisson_tree::Raster,
    step: f64,
    inside: impl Fn(f64, f64) -> bool,
    what: &str,
) {
    use poisson_tree::RadiusField;
    assert!(s.is_done());
    common::validate_variable(s);
    let r = |x: f64, y: f64| raster.radius(x, y);
    let (w, h, r_max) = (s.width(), s.height(), s.radius_range().1);
    let gaps = common::pair_rule_gaps(s.positions(), s.radii(), r, (w, h, r_max), false, step, 9);
    let free: Vec<_> = gaps.into_iter().filter(|&(x, y)| inside(x, y)).collect();
    assert!(
        free.is_empty(),
        "{what}: {} spots free inside, e.g. {:?}",
        free.len(),
        &free[..free.len().min(4)]
    );
}

/// With `radii` too (a raster), maximal inside the shape under the pair rule: no probe inside
/// (by this file's test, off the outline) where a point could be added, for a polygon and for a
/// mask with a one-pixel neck, in both schemes.
#[test]
fn maximal_with_a_raster_in_a_shape_leaves_no_spot_inside_a_point_could_take() {
    use poisson_tree::Raster;
    let rings = c_shape();
    let (w, h) = (300.0, 200.0);
    let data: Vec<f32> = (0..6 * 4)
        .map(|k| {
            if k % 3 == 0 {
                7.0
            } else {
                2.5 + (k % 4) as f32
            }
        })
        .collect();
    let raster = Raster::new(w, h, 6, 4, data).unwrap();
    for scheme in [Scheme::Classic, Scheme::Dense] {
        let mut s = Options::new(w, h, 2.5)
            .seed(3)
            .scheme(scheme)
            .maximal(true)
            .raster(raster.clone())
            .build_within(&Shape::polygon(rings.clone()))
            .unwrap();
        s.fill();
        assert!(s.positions_xy().iter().all(|&p| inside(&rings, p)));
        let off_outline = |x, y| inside(&rings, [x, y]) && to_outline(&rings, [x, y]) > 1e-6;
        assert_no_pair_gap_inside(&s, &raster, 0.4, off_outline, &format!("{scheme:?}"));
    }
    // A mask: two blobs joined by a corridor one pixel (3 units) wide.
    let (cols, rows) = (100, 60);
    let on = |i: usize, j: usize| (!(35..65).contains(&i) || j == 29) && (5..55).contains(&j);
    let mask: Vec<u8> = (0..cols * rows)
        .map(|k| u8::from(on(k % cols, k / cols)))
        .collect();
    let (w, h) = (300.0, 180.0);
    let raster = Raster::new(w, h, 3, 1, vec![2.0, 2.6, 4.0]).unwrap();
    let mut s = Options::new(w, h, 2.0)
        .seed(6)
        .maximal(true)
        .raster(raster.clone())
        .build_within(&Shape::mask(cols, rows, mask, 1))
        .unwrap();
    s.fill();
    // Off the pixels' edges by a hair: the mask's outline is its pixels' sides.
    let on_pixel = |x: f64, y: f64| {
        let (fx, fy) = (x / 3.0, y / 3.0);
        on(fx as usize, fy as usize)
            && (fx - fx.round()).abs() > 1e-6
            && (fy - fy.round()).abs() > 1e-6
    };
    assert_no_pair_gap_inside(&s, &raster, 0.3, on_pixel, "mask");
}

/// The outline's own vertices and crossings (`variable/maximal.rs` `outline_gap`): a star of
/// thin spikes, whose tips are free slivers bounded by two edges and an arc, which no region
/// corner or circle crossing reaches. A fine probe near the tips finds none left.
#[test]
fn maximal_with_a_raster_reaches_into_the_tips_of_thin_spikes() {
    use poisson_tree::Raster;
    let (w, h) = (200.0, 200.0);
    let star: Ring = (0..24)
        .map(|k| {
            let a = k as f64 * std::f64::consts::PI / 12.0;
            let r = if k % 2 == 0 { 95.0 } else { 30.0 };
            [100.0 + r * a.cos(), 100.0 + r * a.sin()]
        })
        .collect();
    let rings = vec![star];
    let raster = Raster::new(w, h, 2, 2, vec![3.0, 5.0, 4.0, 3.5]).unwrap();
    for (scheme, seed) in [
        (Scheme::Classic, 1),
        (Scheme::Dense, 2),
        (Scheme::Classic, 3),
    ] {
        let mut s = Options::new(w, h, 3.0)
            .seed(seed)
            .scheme(scheme)
            .maximal(true)
            .raster(raster.clone())
            .build_within(&Shape::polygon(rings.clone()))
            .unwrap();
        s.fill();
        let off_outline = |x, y| inside(&rings, [x, y]) && to_outline(&rings, [x, y]) > 1e-6;
        assert_no_pair_gap_inside(
            &s,
            &raster,
            0.1,
            off_outline,
            &format!("{scheme:?}, seed {seed}"),
        );
    }
}
