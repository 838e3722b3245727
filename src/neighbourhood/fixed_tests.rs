//! White-box tests of the step's private machinery: the reach of the edge-crossing search.
//! (The look-ahead's early pick, which only the variable sampler takes: src/variable/tests.rs.)

use super::*;
use crate::candidates::unit;
use crate::geometry::segments_cross;
use rand::SeedableRng;

/// Every crossing the spacing rules allow is found: random edges `a → b` and candidate edges
/// `p → c` (lengths in `[r, 2r)`, the four points pairwise at least `r` apart) built to cross
/// at a random point, placed at a random spot of the grid. The search must name `b` every time.
/// The construction favours the far cases (crossing near `p` or `c` and near `a`), where `b` is
/// farthest from the candidate edge's midpoint, which the search starts from.
///
/// How far that is: with X the crossing point and `t = |Xp| ≤ |Xc|`, `|aX| ≥ r − t` (a and p
/// are `r` apart), so `|bX| < 2r − (r − t)` and `|mb| ≤ |bX| + |Xm| < (r + t) + (|pc|/2 − t)
/// < 2r`: under 2.83 cells, so `b`'s cell is at most 3 from the midpoint's (docs/mutants.md),
/// and the cases at 3 do occur (this test requires them: a reach of 2 misses crossings). The
/// search reaches 5, from the looser bound `|mb| < 3r` that needs no spacing argument.
#[test]
fn the_crossing_search_reaches_every_edge_the_spacing_rules_allow() {
    let r = 1.0;
    let mut s = Options::new(16.0, 16.0, r)
        .seed(1)
        .non_crossing(true)
        .build()
        .unwrap();
    let mut rng = Gen::seed_from_u64(5);
    let cell = s.cell_size();
    let (mut found, mut farthest) = (0, 0usize);
    let dir = |rng: &mut Gen| {
        let a = unit(rng) * core::f64::consts::TAU;
        (a.cos(), a.sin())
    };
    let d = |a: (f64, f64), b: (f64, f64)| (a.0 - b.0).hypot(a.1 - b.1);
    while found < 20_000 {
        let x = (5.0 + 6.0 * unit(&mut rng), 5.0 + 6.0 * unit(&mut rng));
        // Fractions along each edge, skewed towards the ends.
        let skew = |u: f64| {
            if u < 0.5 {
                2.0 * u * u
            } else {
                1.0 - 2.0 * (1.0 - u) * (1.0 - u)
            }
        };
        let (u1, u2) = (dir(&mut rng), dir(&mut rng));
        let (l1, l2) = (r * (1.0 + unit(&mut rng)), r * (1.0 + unit(&mut rng)));
        let (t1, t2) = (skew(unit(&mut rng)), skew(unit(&mut rng)));
        let p = (x.0 - t1 * l1 * u1.0, x.1 - t1 * l1 * u1.1);
        let c = (p.0 + l1 * u1.0, p.1 + l1 * u1.1);
        let a = (x.0 - t2 * l2 * u2.0, x.1 - t2 * l2 * u2.1);
        let b = (a.0 + l2 * u2.0, a.1 + l2 * u2.1);
        let spaced = [(p, a), (p, b), (c, a), (c, b)]
            .iter()
            .all(|&(u, v)| d(u, v) >= r)
            && d(p, c) < 2.0 * r
            && d(a, b) < 2.0 * r;
        if !spaced || !segments_cross(p, c, a, b) {
            continue;
        }
        s.reset();
        for (at, parent) in [(a, NO_PARENT), (b, 0), (p, NO_PARENT)] {
            s.run.push((at, r), parent, 0, (0.0, 0.0));
        }
        assert_eq!(
            s.run.nb.crossing(&s.run.points, p, c),
            Some(1),
            "p {p:?} c {c:?} does not find a {a:?} b {b:?}"
        );
        // How far, in cells, b's cell is from the midpoint's: what the reach must cover.
        let m = ((p.0 + c.0) / 2.0, (p.1 + c.1) / 2.0);
        let cells = |v: f64| (v / cell) as isize;
        let off = (cells(m.0) - cells(b.0))
            .unsigned_abs()
            .max((cells(m.1) - cells(b.1)).unsigned_abs());
        farthest = farthest.max(off);
        found += 1;
    }
    assert!(
        farthest >= 3,
        "the probes never reached 3 cells ({farthest})"
    );
}
