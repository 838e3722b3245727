//! The crate's crossing predicate against the independent exact oracle in `tests/common`, on
//! hand-placed edge pairs and on every pair of segments over a small integer lattice (where f64
//! arithmetic is exact, so the two must agree to the letter); and every `Crosses` report of a
//! traced non-crossing run confirmed by the oracle.
use crate::common;
use common::{cross_exact, orient_exact, validate};
use poisson_tree::{Options, Outcome, Step, Trace, segments_cross};

type P = (f64, f64);

/// Both predicates, in all eight orders of the two segments and their ends.
fn agree(p: P, q: P, a: P, b: P, want: bool, what: &str) {
    for (s, t) in [((p, q), (a, b)), ((a, b), (p, q))] {
        for (s0, s1) in [(s.0, s.1), (s.1, s.0)] {
            for (t0, t1) in [(t.0, t.1), (t.1, t.0)] {
                assert_eq!(cross_exact(s0, s1, t0, t1), want, "oracle: {what}");
                assert_eq!(
                    segments_cross(s0, s1, t0, t1),
                    want,
                    "segments_cross: {what} ({s0:?}-{s1:?} vs {t0:?}-{t1:?})"
                );
            }
        }
    }
}

#[test]
fn hand_placed_edge_pairs() {
    let o = (0.0, 0.0);
    agree(o, (2.0, 2.0), (0.0, 2.0), (2.0, 0.0), true, "an X");
    agree(
        o,
        (2.0, 0.0),
        (1.0, 0.0),
        (1.0, 1.0),
        false,
        "touching: a T",
    );
    agree(
        o,
        (2.0, 0.0),
        (1.0, -1.0),
        (1.0, 1e-300),
        true,
        "a T pushed just through",
    );
    agree(
        o,
        (2.0, 0.0),
        (2.0, 0.0),
        (3.0, 1.0),
        false,
        "a shared endpoint",
    );
    agree(
        o,
        (1.0, 1.0),
        (1.0, 1.0),
        (2.0, 0.0),
        false,
        "parent and child edges",
    );
    agree(
        o,
        (3.0, 0.0),
        (1.0, 0.0),
        (2.0, 0.0),
        false,
        "collinear, overlapping",
    );
    agree(
        o,
        (1.0, 0.0),
        (2.0, 0.0),
        (3.0, 0.0),
        false,
        "collinear, apart",
    );
    agree(o, (1.0, 0.0), (0.0, 1.0), (1.0, 1.0), false, "parallel");
    agree(
        o,
        (2.0, 2.0),
        (3.0, 0.0),
        (2.0, 1.0),
        false,
        "the lines cross, the segments do not",
    );
    // Edges a→b and b→c share b; p→q crosses a→b right beside b: a crossing, and not of b→c.
    let (a, b, c) = ((0.0, 0.0), (4.0, 0.0), (6.0, 3.0));
    let (p, q) = ((3.9, -1.0), (3.9, 1.0));
    agree(p, q, a, b, true, "crossing next to a shared endpoint");
    agree(p, q, b, c, false, "the neighbour of that endpoint");
    // One ulp either side of touching, at a large coordinate.
    let big = 1e15f64;
    let up = f64::from_bits(big.to_bits() + 1);
    agree(
        (big, 0.0),
        (big, 2.0),
        (big - 1.0, 1.0),
        (up, 1.0),
        true,
        "an ulp past the line",
    );
    agree(
        (big, 0.0),
        (big, 2.0),
        (big - 1.0, 1.0),
        (big, 1.0),
        false,
        "ending on the line",
    );
}

/// Every pair of segments with ends on a 4×4 lattice (65,536 ordered pairs of 256 segments):
/// all collinear, touching and shared-endpoint cases appear, and the crate's f64 predicate is
/// exact on small integers, so it must agree with the oracle everywhere.
#[test]
fn every_segment_pair_on_a_small_lattice() {
    let pts: Vec<P> = (0..16).map(|i| ((i % 4) as f64, (i / 4) as f64)).collect();
    let segs: Vec<(P, P)> = pts
        .iter()
        .flat_map(|&a| pts.iter().map(move |&b| (a, b)))
        .collect();
    let mut crossings = 0;
    for &(p, q) in &segs {
        for &(a, b) in &segs {
            let want = cross_exact(p, q, a, b);
            assert_eq!(
                segments_cross(p, q, a, b),
                want,
                "{p:?}-{q:?} vs {a:?}-{b:?}"
            );
            crossings += usize::from(want);
        }
    }
    // The lattice has both outcomes in quantity (a predicate stuck at one answer fails above).
    assert!(crossings > 1000, "{crossings}");
}

/// The oracle against integer arithmetic: coordinates are integers below 2⁵³ times 2⁻²⁰ (exact
/// in f64), nearly collinear by construction, so the naive determinant's products (up to 2⁷⁶)
/// round and its sign is often wrong, while i128 arithmetic on the integers is exact.
#[test]
fn the_oracle_orientation_is_exact_where_floats_are_not() {
    let mut rng = common::TestRng(17);
    let mut int = |n: u64| (rng.next_u64() % n) as i64;
    let scale = (-20f64).exp2();
    let (mut naive_wrong, mut zeros) = (0, 0);
    for _ in 0..200_000 {
        let (ax, ay) = (int(1 << 20), int(1 << 20));
        let (dx, dy) = (int(1 << 24) + 1, int(1 << 24) + 1);
        let m = int(1 << 28) + 1;
        // c on the line a + m·d, nudged by at most one unit; b = a + d.
        let (cx, cy) = (ax + m * dx + int(3) - 1, ay + m * dy + int(3) - 1);
        let (bx, by) = (ax + dx, ay + dy);
        let exact = (i128::from(bx - ax) * i128::from(cy - ay)
            - i128::from(by - ay) * i128::from(cx - ax))
        .signum() as i8;
        let f = |x: i64, y: i64| (x as f64 * scale, y as f64 * scale);
        let (a, b, c) = (f(ax, ay), f(bx, by), f(cx, cy));
        assert_eq!(orient_exact(a, b, c), exact, "{a:?} {b:?} {c:?}");
        assert_eq!(orient_exact(b, a, c), -exact);
        assert_eq!(orient_exact(b, c, a), exact, "cyclic order");
        let naive = (b.0 - a.0) * (c.1 - a.1) - (b.1 - a.1) * (c.0 - a.0);
        naive_wrong += usize::from((naive.partial_cmp(&0.0).unwrap() as i8) != exact);
        zeros += usize::from(exact == 0);
    }
    // The cases are hard ones: the naive sign is wrong in some, and a third are collinear.
    assert!(naive_wrong > 100 && zeros > 10_000, "{naive_wrong} {zeros}");
}

/// In a traced non-crossing run, every `Crosses(b)` names an edge ending at `b` that the
/// candidate's edge to its parent really crosses, by the oracle.
#[test]
fn every_reported_crossing_is_a_real_one() {
    let mut s = Options::new(260.0, 200.0, 4.0)
        .seed(5)
        .non_crossing(true)
        .build()
        .unwrap();
    let mut t = Trace::default();
    let mut checked = 0;
    while s.step_traced(&mut t) != Step::Done {
        let Some(a) = t.active else { continue };
        let p = s.point(a as usize).unwrap();
        for c in &t.tried {
            if let Outcome::Crosses(b) = c.outcome {
                let child = s.point(b as usize).unwrap();
                let parent = s.point(child.parent as usize);
                let parent = parent.unwrap();
                assert!(
                    cross_exact(
                        (p.x, p.y),
                        (c.x, c.y),
                        (parent.x, parent.y),
                        (child.x, child.y)
                    ),
                    "candidate ({}, {}) from {a} reported crossing the edge ending at {b}",
                    c.x,
                    c.y
                );
                checked += 1;
            }
        }
    }
    assert!(checked > 100, "{checked} crossings reported");
    validate(&s);
}
