//! Maximal sets, proved another way than the pass that makes them: the largest empty circle
//! centred in the domain has its centre at a Voronoi vertex inside it (a Delaunay triangle's
//! circumcentre) or on the domain's border. So a set is maximal (every point of the domain within
//! r of a sample) when every Delaunay triangle whose circumcentre lies in the domain has a
//! circumradius of at most r, and every point of the border is within r of a sample (an exact
//! union of intervals on each side). Triangulation by the `delaunator` crate.
use crate::common;
use common::validate;
use poisson_tree::{Options, Scheme, Step};
use proptest::prelude::*;

/// A side of the domain: for a point, its position along the side and its distance from it.
type Along = Box<dyn Fn(&[f64]) -> (f64, f64)>;

/// Why `pos` is not maximal in `[0, w) × [0, h)` for `r`, if it is not.
fn not_maximal(pos: &[f64], w: f64, h: f64, r: f64) -> Option<String> {
    let pts: Vec<delaunator::Point> = pos
        .chunks_exact(2)
        .map(|p| delaunator::Point { x: p[0], y: p[1] })
        .collect();
    let slack = r * 1e-9;
    if pts.is_empty() {
        return Some("no points".into());
    }
    // Under 3 points (or all on a line) there is no Voronoi vertex: the farthest spot from the
    // samples is on the border, which the chords below cover exactly (was: "1 points" failed a
    // 10 × 10 domain at r = 19, which one point covers).
    if pts.len() >= 3 {
        let inside = |ox: f64, oy: f64| (0.0..=w).contains(&ox) && (0.0..=h).contains(&oy);
        if let Some(why) = empty_circle(&pts, r, r + slack, inside) {
            return Some(why);
        }
    }
    // The border: each side covered by the chords of the discs that reach it.
    let sides: [(f64, Along); 4] = [
        (w, Box::new(|p: &[f64]| (p[0], p[1]))), // y = 0: along x, distance y
        (w, Box::new(move |p: &[f64]| (p[0], h - p[1]))), // y = h
        (h, Box::new(|p: &[f64]| (p[1], p[0]))), // x = 0
        (h, Box::new(move |p: &[f64]| (p[1], w - p[0]))), // x = w
    ];
    for (k, (len, along)) in sides.iter().enumerate() {
        let mut chords: Vec<(f64, f64)> = pos
            .chunks_exact(2)
            .filter_map(|p| {
                let (t, d) = along(p);
                (d <= r).then(|| {
                    let half = (r * r - d * d).max(0.0).sqrt();
                    (t - half, t + half)
                })
            })
            .collect();
        chords.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut reach = 0.0f64;
        for (lo, hi) in chords {
            if lo > reach + slack {
                return Some(format!(
                    "side {k}: ({reach}, {lo}) is farther than r from every point"
                ));
            }
            reach = reach.max(hi);
        }
        if reach + slack < *len {
            return Some(format!(
                "side {k}: ({reach}, {len}) is farther than r from every point"
            ));
        }
    }
    None
}

proptest! {
    #![proptest_config(ProptestConfig { cases: common::cases("maximal::a_maximal_set_leaves_no_gap", 40), failure_persistence: None, ..ProptestConfig::default() })]
    #[test]
    fn a_maximal_set_leaves_no_gap(
        w in 10.0f64..300.0,
        h in 10.0f64..300.0,
        r in 1.0f64..20.0,
        k in 1u32..40,
        seed in any::<u64>(),
        dense in any::<bool>(),
        nc in any::<bool>(),
    ) {
        let scheme = if dense { Scheme::Dense } else { Scheme::Classic };
        let mut s = Options::new(w, h, r).tries(k).seed(seed).scheme(scheme).non_crossing(nc).maximal(true).build().unwrap();
        s.fill();
        prop_assert!(s.is_done());
        validate(&s);
        if let Some(why) = not_maximal(s.positions(), w, h, r) {
            prop_assert!(false, "{}", why);
        }
    }
}

#[test]
fn plain_bridson_leaves_gaps_that_the_proof_finds() {
    // The proof is not vacuous: at k = 1 Bridson alone leaves holes, and it says where.
    let mut s = Options::new(300.0, 300.0, 4.0)
        .tries(1)
        .seed(5)
        .build()
        .unwrap();
    s.fill();
    assert!(not_maximal(s.positions(), 300.0, 300.0, 4.0).is_some());
    let mut m = Options::new(300.0, 300.0, 4.0)
        .tries(1)
        .seed(5)
        .maximal(true)
        .build()
        .unwrap();
    m.fill();
    assert_eq!(not_maximal(m.positions(), 300.0, 300.0, 4.0), None);
    assert!(m.len() > s.len());
}

#[test]
fn the_pass_is_part_of_the_step_and_seeds_in_group_zero() {
    // 600² at r = 3: about 28 k points, so the pass takes many steps (1024 points a step).
    let mut s = Options::new(600.0, 600.0, 3.0)
        .seed(8)
        .maximal(true)
        .build()
        .unwrap();
    s.add_seed(300.0, 300.0, 5).unwrap();
    let mut swept = 0;
    let mut roots = 0;
    loop {
        match s.step() {
            Step::Done => break,
            Step::Swept => swept += 1,
            Step::Accepted(p) if p.is_seed() => {
                roots += 1;
                assert_eq!(p.group, 0, "a gap seed is in group 0");
            }
            _ => {}
        }
    }
    // (At k = 30 a gap turns up every few dozen points, so a step of the pass seldom comes back
    // empty-handed: `Swept` is for steps that do.)
    assert!(s.is_done() && roots > 100, "roots {roots}, swept {swept}");
    validate(&s);
    assert_eq!(not_maximal(s.positions(), 600.0, 600.0, 3.0), None);
    // After a reset the pass starts over.
    s.reset();
    s.fill();
    assert_eq!(not_maximal(s.positions(), 600.0, 600.0, 3.0), None);
}

/// Why `pos` is not maximal on the torus `w × h` for `r`, if it is not: the set tiled 3 × 3 has
/// no Delaunay triangle with its circumcentre in the middle tile and a circumradius over `r`
/// (a torus has no border; every empty circle of radius ≤ w/4, h/4 lies within the tiling).
fn not_maximal_on_a_torus(pos: &[f64], w: f64, h: f64, r: f64) -> Option<String> {
    let mut tiled = Vec::with_capacity(9 * pos.len());
    for (dx, dy) in (-1..=1).flat_map(|i| (-1..=1).map(move |j| (i as f64 * w, j as f64 * h))) {
        tiled.extend(pos.chunks_exact(2).flat_map(|p| [p[0] + dx, p[1] + dy]));
    }
    let pts: Vec<delaunator::Point> = tiled
        .chunks_exact(2)
        .map(|p| delaunator::Point { x: p[0], y: p[1] })
        .collect();
    let middle = |ox: f64, oy: f64| (0.0..w).contains(&ox) && (0.0..h).contains(&oy);
    empty_circle(&pts, r, r * (1.0 + 1e-9), middle)
}

/// A Delaunay triangle of `pts` whose circumcentre satisfies `centre_in` and whose
/// circumradius is over `most` (r and its slack): the empty circle it bounds, said.
fn empty_circle(
    pts: &[delaunator::Point],
    r: f64,
    most: f64,
    centre_in: impl Fn(f64, f64) -> bool,
) -> Option<String> {
    let t = delaunator::triangulate(pts);
    for tri in t.triangles.chunks_exact(3) {
        let (a, b, c) = (&pts[tri[0]], &pts[tri[1]], &pts[tri[2]]);
        let (bx, by, cx, cy) = (b.x - a.x, b.y - a.y, c.x - a.x, c.y - a.y);
        let d = 2.0 * (bx * cy - by * cx);
        if d.abs() < 1e-300 {
            continue; // collinear: no circle
        }
        let (b2, c2) = (bx * bx + by * by, cx * cx + cy * cy);
        let (ux, uy) = ((cy * b2 - by * c2) / d, (bx * c2 - cx * b2) / d);
        let (ox, oy) = (a.x + ux, a.y + uy);
        let radius = ux.hypot(uy);
        if centre_in(ox, oy) && radius > most {
            return Some(format!(
                "an empty circle of radius {radius} (> r = {r}) centred at ({ox}, {oy})"
            ));
        }
    }
    None
}

/// `maximal` with `wrap` (was refused as `Error::Maximal`): maximal on the torus, the seams
/// included, and still a valid tileable set, in both schemes, on sides that are and are not
/// whole numbers of cells.
#[test]
fn maximal_on_a_torus_leaves_no_gap_across_the_seams() {
    let mut added = 0;
    for (w, h, r) in [(100.0, 100.0, 2.0), (123.4, 77.7, 2.9), (40.0, 30.0, 3.5)] {
        for scheme in [Scheme::Classic, Scheme::Dense] {
            for seed in 0..3 {
                let o = Options::new(w, h, r).seed(seed).scheme(scheme).wrap(true);
                let mut plain = o.build().unwrap();
                plain.fill();
                let mut s = o.maximal(true).build().unwrap();
                s.fill();
                assert!(s.is_done() && s.maximal() && s.wrap());
                validate(&s);
                assert_eq!(
                    not_maximal_on_a_torus(s.positions(), w, h, r),
                    None,
                    "{w} x {h}, r {r}, {scheme:?}, seed {seed}"
                );
                // Bridson's set, then the pass's seeds after it.
                assert_eq!(&s.positions()[..plain.positions().len()], plain.positions());
                added += s.len() - plain.len();
            }
        }
    }
    assert!(added > 100, "the pass added {added} points in all");
    // The check can fail: plain Bridson on a torus leaves gaps it finds.
    let mut plain = Options::new(100.0, 100.0, 2.0)
        .seed(1)
        .wrap(true)
        .build()
        .unwrap();
    plain.fill();
    assert!(not_maximal_on_a_torus(plain.positions(), 100.0, 100.0, 2.0).is_some());
}

/// Regression (found by the proptest above): a dense set on 156.8 × 179.8 at r = 2.27 left a
/// sliver 1e-5 wide at the right border, finer than the quadtree's smallest square (2⁻¹⁶ of a
/// cell then; the pass had a quadtree until session 9). The vertex pass finds it at the
/// crossing of a circle with that border.
#[test]
fn a_border_sliver_thinner_than_the_quadtree_is_filled() {
    let (w, h, r) = (156.78568493886286, 179.83323329058646, 2.267649070547553);
    let mut s = Options::new(w, h, r)
        .tries(26)
        .seed(10735786328120080138)
        .scheme(Scheme::Dense)
        .maximal(true)
        .build()
        .unwrap();
    s.fill();
    validate(&s);
    assert_eq!(not_maximal(s.positions(), w, h, r), None);
}

/// Regression (the proof's, not the pass's): one point that covers a small domain is a maximal
/// set, which the proof once refused for having under 3 points.
#[test]
fn one_point_that_covers_the_domain_is_maximal() {
    let mut s = Options::new(10.0, 10.0, 19.4)
        .tries(1)
        .seed(0)
        .maximal(true)
        .build()
        .unwrap();
    s.fill();
    assert_eq!(s.len(), 1);
    assert_eq!(not_maximal(s.positions(), 10.0, 10.0, 19.4), None);
    // And one that does not cover it is caught on the border.
    assert!(not_maximal(&[1.0, 1.0], 10.0, 10.0, 5.0).is_some());
}

/// Holes that only one kind of vertex shows (src/maximal.rs): in a strip 2 high, discs that cross
/// both edges but not each other leave holes whose every vertex is a circle meeting an edge;
/// around a lone disc in the middle of a square, the uncovered part's only vertices are the
/// corners. (Planted bugs that skip either kind pass the random configurations above.)
#[test]
fn holes_bounded_by_edges_alone_and_by_corners_alone_are_filled() {
    for seed in 0..20 {
        let mut s = Options::new(200.0, 2.0, 5.0)
            .tries(1)
            .seed(seed)
            .maximal(true)
            .build()
            .unwrap();
        for x in [10.0, 40.0, 70.0, 130.0] {
            s.add_seed(x, 1.0, 0).unwrap();
        }
        s.fill();
        validate(&s);
        assert_eq!(
            not_maximal(s.positions(), 200.0, 2.0, 5.0),
            None,
            "strip, seed {seed}"
        );
        let mut c = Options::new(100.0, 100.0, 45.0)
            .tries(1)
            .seed(seed)
            .maximal(true)
            .build()
            .unwrap();
        c.add_seed(50.0, 50.0, 0).unwrap();
        c.fill();
        validate(&c);
        assert_eq!(
            not_maximal(c.positions(), 100.0, 100.0, 45.0),
            None,
            "lone disc, seed {seed}"
        );
    }
}
