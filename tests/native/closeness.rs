//! Every pair at least r apart, every point in bounds, every edge in [r, 2r): the shared
//! invariants, on small sets (brute force) and large ones (hash grid), in both schemes.
use crate::common;
use common::validate;
use poisson_tree::{Options, Scheme};

#[test]
fn small_sets_pass_brute_force_checks() {
    for seed in 0..20 {
        for scheme in [Scheme::Classic, Scheme::Dense] {
            let mut s = Options::new(60.0, 40.0, 2.5)
                .seed(seed)
                .scheme(scheme)
                .build()
                .unwrap();
            s.fill();
            assert!(s.len() > 50 && s.len() <= 2000, "brute-force path expected");
            validate(&s);
        }
    }
}

#[test]
fn large_sets_pass_grid_checks() {
    for scheme in [Scheme::Classic, Scheme::Dense] {
        let mut s = Options::new(1200.0, 900.0, 3.0)
            .seed(11)
            .scheme(scheme)
            .build()
            .unwrap();
        s.fill();
        assert!(s.len() > 50_000);
        validate(&s);
    }
}

/// Domains whose sides are exact multiples of the cell size, and tiny or huge radii: where a
/// rounding slip in the cell index would put two points in one cell.
#[test]
fn cell_boundaries_and_extreme_scales() {
    let c = 4.0 / 2f64.sqrt();
    for &(w, h, r) in &[
        (c * 50.0, c * 30.0, 4.0),
        (1.0, 1.0, 0.01),
        (1e-6, 2e-6, 1e-8),
        (3e9, 1e9, 1e6),
        (5.0, 5.0, 100.0),
    ] {
        let mut s = Options::new(w, h, r).seed(3).build().unwrap();
        s.fill();
        validate(&s);
        assert!(!s.is_empty());
    }
}

#[test]
fn classic_density_is_about_0_73_and_dense_about_0_87() {
    let rho = |scheme| {
        let mut s = Options::new(600.0, 600.0, 3.0)
            .seed(5)
            .scheme(scheme)
            .build()
            .unwrap();
        s.fill();
        common::rho(s.len(), 600.0, 600.0, 3.0)
    };
    let (c, d) = (rho(Scheme::Classic), rho(Scheme::Dense));
    assert!((0.70..0.76).contains(&c), "classic rho {c}");
    assert!((0.85..0.90).contains(&d), "dense rho {d}");
}

/// A saturated Bridson set has no gap of radius 2r: any point of the domain is within 2r of a
/// point (a retired point tried its whole annulus). Checked on a grid of probes.
#[test]
fn saturated_set_leaves_no_large_holes() {
    let mut s = Options::new(300.0, 200.0, 4.0).seed(9).build().unwrap();
    s.fill();
    let mut worst: f64 = 0.0;
    for i in 0..150 {
        for j in 0..100 {
            let (x, y) = (i as f64 * 2.0 + 1.0, j as f64 * 2.0 + 1.0);
            let k = s.nearest(x, y).unwrap() as usize;
            let p = s.positions();
            worst = worst.max(((p[2 * k] - x).powi(2) + (p[2 * k + 1] - y).powi(2)).sqrt());
        }
    }
    assert!(worst < 2.0 * 4.0 * 1.2, "a hole of radius {worst}");
}

/// `nearest` walks rings of cells outward; compared with a scan of every point, for queries
/// inside, on the edge of and far outside the domain (a ring-walk rewrite once skipped cells,
/// which `seeds.rs` caught indirectly).
#[test]
fn nearest_matches_brute_force_inside_and_outside_the_domain() {
    for scheme in [Scheme::Classic, Scheme::Dense] {
        let mut s = Options::new(120.0, 80.0, 3.0)
            .seed(12)
            .scheme(scheme)
            .build()
            .unwrap();
        s.step_points(400);
        let p = s.positions().to_vec();
        let mut q = 0x2545_f491_u64;
        for k in 0..2000 {
            q = q
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            let u = |shift: u32| ((q >> shift) & 0xffff) as f64 / 65536.0;
            let (x, y) = match k % 4 {
                0 | 1 => (u(16) * 120.0, u(40) * 80.0),
                2 => (u(16) * 400.0 - 140.0, u(40) * 300.0 - 110.0),
                _ => (if k % 8 == 3 { 0.0 } else { 120.0 }, u(40) * 80.0),
            };
            let d2 = |i: usize| (p[2 * i] - x).powi(2) + (p[2 * i + 1] - y).powi(2);
            let best = (0..s.len())
                .min_by(|&a, &b| d2(a).total_cmp(&d2(b)))
                .unwrap();
            let got = s.nearest(x, y).unwrap() as usize;
            assert_eq!(d2(got), d2(best), "{scheme:?} query ({x}, {y})");
        }
    }
}

/// `Options::dense_epsilon`: with fast-2d-poisson-disk-sampling's tiny ε (a few units in the
/// last place, as `poisson-tree/f2d` sets it), every pair is still at least r apart (brute
/// force), every nearest neighbour is at r within 5e-14, the density is the default ε's, a
/// traced run is the same set (its replay agrees with the step), a torus keeps its seams, and
/// an ε outside (0, 1e-5] is refused.
#[test]
fn a_tiny_dense_epsilon_puts_every_nearest_neighbour_at_r() {
    use poisson_tree::{DENSE_EPSILON, Error, Outcome, Step, Trace};
    let (w, h, r) = (60.0, 40.0, 2.0);
    let eps = (60.0 + r) * 2f64.powi(-51) / r;
    let tiny = |seed| {
        Options::new(w, h, r)
            .scheme(Scheme::Dense)
            .dense_epsilon(eps)
            .seed(seed)
    };
    let (mut ours, mut default) = (0, 0);
    for seed in 0..12 {
        let mut s = tiny(seed).build().unwrap();
        s.fill();
        validate(&s);
        let p = s.positions();
        for i in 0..s.len() {
            let near = (0..s.len())
                .filter(|&j| j != i)
                .map(|j| (p[2 * i] - p[2 * j]).hypot(p[2 * i + 1] - p[2 * j + 1]))
                .fold(f64::MAX, f64::min);
            assert!(
                (near - r).abs() < 5e-14,
                "seed {seed}: point {i}'s nearest {near} away"
            );
        }
        ours += s.len();
        let mut d = Options::new(w, h, r)
            .scheme(Scheme::Dense)
            .seed(seed)
            .build()
            .unwrap();
        default += d.fill() as usize;
        // Traced, the same points; no accepted candidate is one the exact test refuses.
        let mut t = tiny(seed).build().unwrap();
        let mut trace = Trace::default();
        loop {
            let step = t.step_traced(&mut trace);
            let accepted = trace
                .tried
                .iter()
                .filter(|c| c.outcome == Outcome::Accepted);
            match step {
                Step::Done => break,
                // The exact test accepts the one the step did, the last candidate, and no other.
                Step::Accepted(q) => {
                    let last = trace.tried.last().unwrap();
                    assert_eq!((last.x, last.y, accepted.count()), (q.x, q.y, 1));
                }
                _ => assert_eq!(accepted.count(), 0),
            }
        }
        assert_eq!(t.positions(), s.positions(), "seed {seed}: traced");
    }
    let ratio = ours as f64 / default as f64;
    assert!(
        (0.99..1.01).contains(&ratio),
        "{ours} points against {default} at the default ε"
    );
    let mut torus = Options::new(80.0, 60.0, 2.0)
        .scheme(Scheme::Dense)
        .dense_epsilon((80.0 + 2.0) * 2f64.powi(-51) / 2.0)
        .wrap(true)
        .seed(3)
        .build()
        .unwrap();
    torus.fill();
    validate(&torus);
    for bad in [0.0, -1e-9, 2.0 * DENSE_EPSILON, f64::NAN] {
        let got = Options::new(9.0, 9.0, 1.0).dense_epsilon(bad).build().err();
        assert!(
            matches!(got, Some(Error::DenseEpsilon(_))),
            "{bad}: {got:?}"
        );
    }
}

/// A red-team find: on a torus with an ε under a unit in the last place, a candidate passed the
/// exact test against its own point before it was folded, and folding rounded it to within r of
/// that point across the seam (6 pairs in 3,619 at ε = 1e-15; r − 1.2e-17 the closest). Every
/// pair is checked the shortest way round, as the torus measures it.
#[test]
fn a_tiny_dense_epsilon_on_a_torus_keeps_every_pair_apart_across_the_seams() {
    let round = |d: f64, side: f64| {
        if d > side / 2.0 {
            d - side
        } else if d < -side / 2.0 {
            d + side
        } else {
            d
        }
    };
    for (side, r, eps) in [(1.0, 0.01, 1e-15), (1.0, 0.01, 5e-324), (0.03, 1e-3, 1e-16)] {
        for seed in 0..2 {
            let mut s = Options::new(side, side, r)
                .scheme(Scheme::Dense)
                .dense_epsilon(eps)
                .tries(3)
                .wrap(true)
                .seed(seed)
                .build()
                .unwrap();
            s.fill();
            let p = s.positions_xy();
            for i in 0..p.len() {
                for j in i + 1..p.len() {
                    let (dx, dy) = (
                        round(p[i][0] - p[j][0], side),
                        round(p[i][1] - p[j][1], side),
                    );
                    assert!(
                        dx * dx + dy * dy >= r * r,
                        "side {side}, r {r}, ε {eps}, seed {seed}: points {i} and {j} at {}",
                        (dx * dx + dy * dy).sqrt()
                    );
                }
            }
        }
    }
}
