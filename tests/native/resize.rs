//! A set carried to another sampler with `add_point`: how a canvas keeps its tree on resize
//! (js/core/resize.js does the same from JS).
use crate::common;

use common::{sampler, validate};
use poisson_tree::{NO_PARENT, Options, Sampler, Scheme, SeedError};

/// The points of `s` inside `w × h`, in order, each with its parent's new index (or none, if the
/// parent is outside): what the hero does on resize.
fn carried(s: &Sampler, w: f64, h: f64) -> (Sampler, Vec<usize>) {
    let mut t = Options::new(w, h, s.radius())
        .scheme(s.scheme())
        .non_crossing(s.non_crossing())
        .seed(77)
        .build()
        .unwrap();
    let (p, parents, groups) = (s.positions(), s.parents(), s.groups());
    let mut moved = vec![NO_PARENT; s.len()];
    let mut kept = Vec::new();
    for i in 0..s.len() {
        let (x, y) = (p[2 * i], p[2 * i + 1]);
        if x < w && y < h {
            let parent = if parents[i] == NO_PARENT {
                NO_PARENT
            } else {
                moved[parents[i] as usize]
            };
            moved[i] = t
                .add_point(x, y, groups[i], parent)
                .expect("a point of a valid set fits");
            kept.push(i);
        }
    }
    (t, kept)
}

#[test]
fn a_set_carried_to_a_new_domain_keeps_its_points_and_edges_and_grows_on() {
    for (scheme, non_crossing) in [
        (Scheme::Classic, true),
        (Scheme::Classic, false),
        (Scheme::Dense, false),
    ] {
        let mut s = sampler(300.0, 200.0, 4.0, 9, scheme, non_crossing);
        s.add_seed(250.0, 150.0, 3).unwrap();
        s.fill();
        for (w, h) in [(180.0, 260.0), (420.0, 120.0), (500.0, 400.0), (60.0, 50.0)] {
            let (mut t, kept) = carried(&s, w, h);
            assert_eq!(t.len(), kept.len());
            assert_eq!(t.active().len(), t.len(), "every carried point active");
            for (j, &i) in kept.iter().enumerate() {
                let old = s.parents()[i];
                match kept.iter().position(|&k| k as u32 == old) {
                    Some(at) => assert_eq!(t.parents()[j], at as u32, "the edge, renumbered"),
                    None => assert_eq!(t.parents()[j], NO_PARENT, "a parent outside: a root"),
                }
            }
            validate(&t);
            t.fill();
            // validate() checks edges never cross (classic with the rule): the new ones against
            // the carried ones too.
            validate(&t);
            if w * h > 300.0 * 200.0 {
                assert!(
                    t.len() > kept.len() + 100,
                    "the new area grows: {} from {}",
                    t.len(),
                    kept.len()
                );
            }
        }
    }
}

#[test]
fn add_point_refuses_a_parent_that_is_not_an_earlier_point_and_changes_nothing() {
    let mut s = sampler(100.0, 100.0, 4.0, 1, Scheme::Classic, true);
    let a = s.add_point(50.0, 50.0, 1, NO_PARENT).unwrap();
    assert_eq!(
        s.add_point(60.0, 50.0, 1, a + 1),
        Err(SeedError::NoSuchParent)
    );
    assert_eq!(
        s.add_point(60.0, 50.0, 1, u32::MAX - 1),
        Err(SeedError::NoSuchParent)
    );
    assert_eq!(s.len(), 1);
    assert_eq!(s.add_point(51.0, 50.0, 1, a), Err(SeedError::TooClose(a)));
    assert_eq!(s.add_point(56.0, 50.0, 1, a), Ok(1));
    validate(&s);
}
