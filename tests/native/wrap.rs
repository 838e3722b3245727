//! Tileable sets (`Options::wrap`): the domain is a torus, so the set repeated every width and
//! height is itself a Poisson-disc set: `validate` checks a 3×3 tiling across the seams, in
//! both schemes, on sizes that are no multiple of the cell, with seeds, groups and tracing.
use crate::common;

use poisson_tree::{Error, Options, Scheme, SeedError, Step, Trace};

const SIZES: [(f64, f64, f64); 4] = [
    (60.0, 40.0, 3.0),
    (123.4, 77.7, 2.9),
    (25.0, 300.0, 6.0),
    (400.0, 400.0, 2.0),
];

#[test]
fn a_3x3_tiling_passes_validate_across_the_seams_in_both_schemes() {
    for scheme in [Scheme::Classic, Scheme::Dense] {
        for (k, &(w, h, r)) in SIZES.iter().enumerate() {
            for seed in 0..6 {
                let mut s = Options::new(w, h, r)
                    .seed(seed * 31 + k as u64)
                    .scheme(scheme)
                    .wrap(true)
                    .build()
                    .unwrap();
                s.fill();
                assert!(s.wrap() && s.is_done());
                common::validate(&s);
            }
        }
    }
}

/// What would break without the wrap: the same options on a plain box put points near opposite
/// edges closer than r through the seam (so the tiling check is a real one).
#[test]
fn without_wrap_the_tiling_check_fails() {
    let (w, h, r) = (123.4, 77.7, 2.9);
    let mut s = Options::new(w, h, r).seed(2).build().unwrap();
    s.fill();
    let p = s.positions();
    let seam_pairs = (0..s.len())
        .flat_map(|a| (0..a).map(move |b| (a, b)))
        .filter(|&(a, b)| {
            let dx = (p[2 * a] - p[2 * b]).abs();
            let dy = (p[2 * a + 1] - p[2 * b + 1]).abs();
            let (tx, ty) = (dx.min(w - dx), dy.min(h - dy));
            tx * tx + ty * ty < r * r
        })
        .count();
    assert!(
        seam_pairs > 10,
        "{seam_pairs} pairs closer than r through the seams"
    );
}

/// Seamless: the seams are as densely filled as the middle (a sampler that only avoided
/// conflicts across the seam, but never grew across it, would leave a sparse band).
#[test]
fn the_seams_are_as_dense_as_the_middle() {
    for scheme in [Scheme::Classic, Scheme::Dense] {
        let (w, h, r) = (400.0, 400.0, 2.0);
        let mut s = Options::new(w, h, r)
            .seed(9)
            .scheme(scheme)
            .wrap(true)
            .build()
            .unwrap();
        s.fill();
        let p = s.positions();
        // Points within 2r of a seam, against the middle band of the same area.
        let band = |lo: f64, hi: f64| {
            (0..s.len())
                .filter(|&i| (lo..hi).contains(&p[2 * i]))
                .count() as f64
        };
        let seam = band(0.0, 2.0 * r) + band(w - 2.0 * r, w);
        let middle = band(w / 2.0 - 2.0 * r, w / 2.0 + 2.0 * r);
        assert!(
            (seam / middle - 1.0).abs() < 0.1,
            "{scheme:?}: seam {seam}, middle {middle}"
        );
    }
}

#[test]
fn seeds_groups_and_the_trace_work_on_a_torus() {
    let (w, h, r) = (60.0, 40.0, 3.0);
    let mut s = Options::new(w, h, r).seed(5).wrap(true).build().unwrap();
    s.add_seed(1.0, 1.0, 1).unwrap();
    // Across the corner from (1, 1): (59, 39) is 2.8 away through the seam.
    assert_eq!(s.add_seed(59.0, 39.0, 2), Err(SeedError::TooClose(0)));
    s.add_seed(30.0, 20.0, 2).unwrap();
    let mut t = Trace::default();
    let mut wrapped_children = 0;
    loop {
        let step = s.step_traced(&mut t);
        if step == Step::Done {
            break;
        }
        for c in &t.tried {
            assert!(
                c.x >= 0.0 && c.x < w && c.y >= 0.0 && c.y < h,
                "a traced candidate outside: {c:?}"
            );
        }
        if let Step::Accepted(p) = step {
            let q = s.point(p.parent as usize).unwrap();
            wrapped_children +=
                usize::from((p.x - q.x).abs() > 2.0 * r || (p.y - q.y).abs() > 2.0 * r);
        }
    }
    assert!(wrapped_children > 0, "some child grew across a seam");
    common::validate(&s);
    assert!(s.groups().contains(&1) && s.groups().contains(&2));
}

#[test]
fn wrap_needs_room_and_drops_the_crossing_rule() {
    assert_eq!(
        Options::new(11.9, 40.0, 3.0).wrap(true).check(),
        Err(Error::Wrap)
    );
    assert_eq!(
        Options::new(40.0, 11.9, 3.0).wrap(true).check(),
        Err(Error::Wrap)
    );
    assert_eq!(Options::new(12.0, 12.0, 3.0).wrap(true).check(), Ok(()));
    assert!(
        !Options::new(40.0, 40.0, 3.0)
            .wrap(true)
            .non_crossing(true)
            .build()
            .unwrap()
            .non_crossing()
    );
    // Without wrap nothing changed: the golden sets are in tests/native/determinism.rs.
    assert!(!Options::new(40.0, 40.0, 3.0).build().unwrap().wrap());
}
