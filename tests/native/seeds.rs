//! Seeds and groups: placement, refusals, groups inherited, seeding at any time.
use crate::common;
use common::validate;
use poisson_tree::{NO_PARENT, Options, SeedError, Step};

#[test]
fn seeds_are_emitted_as_roots_with_their_group() {
    let mut s = Options::new(200.0, 200.0, 5.0).seed(1).build().unwrap();
    let a = s.add_seed(50.0, 50.0, 3).unwrap();
    let b = s.add_seed(150.0, 150.0, 8).unwrap();
    assert_eq!((a, b), (0, 1));
    for (i, (x, y, g)) in [(50.0, 50.0, 3), (150.0, 150.0, 8)].into_iter().enumerate() {
        let p = s.point(i).unwrap();
        assert_eq!((p.x, p.y, p.parent, p.group), (x, y, NO_PARENT, g));
    }
    s.fill();
    validate(&s);
    assert_eq!(s.parents().iter().filter(|&&p| p == NO_PARENT).count(), 2);
    let groups: std::collections::BTreeSet<u32> = s.groups().iter().copied().collect();
    assert_eq!(groups, [3, 8].into());
}

#[test]
fn refused_seeds_change_nothing() {
    let mut s = Options::new(100.0, 100.0, 5.0).seed(2).build().unwrap();
    s.add_seed(50.0, 50.0, 0).unwrap();
    let before = (s.len(), s.active().to_vec());
    for (x, y) in [(52.0, 50.0), (50.0, 54.9)] {
        assert_eq!(s.add_seed(x, y, 1), Err(SeedError::TooClose(0)));
    }
    for (x, y) in [
        (-0.1, 5.0),
        (100.0, 5.0),
        (5.0, 100.0),
        (f64::NAN, 1.0),
        (1.0, f64::INFINITY),
    ] {
        assert_eq!(s.add_seed(x, y, 1), Err(SeedError::OutOfBounds));
    }
    assert_eq!((s.len(), s.active().to_vec()), before);
    assert_eq!(
        s.add_seed(55.0, 50.0, 1),
        Ok(1),
        "exactly r away is allowed"
    );
}

#[test]
fn first_step_without_seeds_places_a_random_seed() {
    let mut s = Options::new(100.0, 100.0, 5.0).seed(3).build().unwrap();
    match s.step() {
        Step::Accepted(p) => assert_eq!((p.index, p.parent, p.group), (0, NO_PARENT, 0)),
        other => panic!("expected the automatic seed, got {other:?}"),
    }
}

#[test]
fn seeds_added_after_saturation_and_mid_run_resume_growth() {
    let mut s = Options::new(300.0, 300.0, 4.0).seed(4).build().unwrap();
    s.add_seed(10.0, 10.0, 1).unwrap();
    s.step_points(200);
    s.add_seed(250.0, 250.0, 2).unwrap(); // mid-run, far from the first tree
    s.fill();
    validate(&s);
    assert!(s.is_done());
    // Saturated: a new seed only fits if there is room; make room by starting a smaller set.
    let mut t = Options::new(300.0, 300.0, 4.0).seed(4).build().unwrap();
    t.add_seed(10.0, 10.0, 1).unwrap();
    t.fill();
    let n = t.len();
    assert_eq!(t.step(), Step::Done);
    // Find a spot at least r from everything (a saturated set may still have such gaps < 2r).
    let spot = (0..300 * 300)
        .map(|k| ((k % 300) as f64 + 0.5, (k / 300) as f64 + 0.5))
        .find(|&(x, y)| {
            let j = t.nearest(x, y).unwrap() as usize;
            let p = t.positions();
            (p[2 * j] - x).powi(2) + (p[2 * j + 1] - y).powi(2) >= 16.0
        });
    if let Some((x, y)) = spot {
        assert!(t.add_seed(x, y, 9).is_ok());
        assert!(!t.is_done());
        t.fill();
        assert!(t.len() > n);
        validate(&t);
    }
}

/// The hero's click: five seeds in a cross, one group each click; regions keep their group.
#[test]
fn five_seed_crosses_grow_separate_groups() {
    let mut s = Options::new(400.0, 300.0, 6.0)
        .seed(5)
        .non_crossing(true)
        .build()
        .unwrap();
    let mut placed = 0;
    for (g, (cx, cy)) in [(100.0, 150.0), (300.0, 150.0)].into_iter().enumerate() {
        for (dx, dy) in [(0.0, 0.0), (8.0, 0.0), (-8.0, 0.0), (0.0, 8.0), (0.0, -8.0)] {
            placed += usize::from(s.add_seed(cx + dx, cy + dy, g as u32 + 1).is_ok());
        }
    }
    assert_eq!(placed, 10);
    s.fill();
    validate(&s);
    let count = |g| s.groups().iter().filter(|&&x| x == g).count();
    assert!(
        count(1) > 300 && count(2) > 300,
        "{} {}",
        count(1),
        count(2)
    );
}
