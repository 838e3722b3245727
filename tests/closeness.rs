//! Every pair at least r apart, every point in bounds, every edge in [r, 2r): the shared
//! invariants, on small sets (brute force) and large ones (hash grid), in both schemes.
mod common;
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
