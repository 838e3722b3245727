//! Every point the *step* places lies in `[0, w) × [0, h)`: many small domains (from a few `r`
//! across) at small `r`, in both schemes, with and without the crossing rule, so that most
//! steps start near an edge and both the bounds-tested and the interior path (active point
//! 2.5r inside every edge, no per-candidate test) run at every distance from the edges.
use crate::common;
use common::validate;
use poisson_tree::Scheme;

#[test]
fn points_placed_by_stepping_stay_inside_small_domains() {
    let mut placed = 0;
    for scheme in [Scheme::Classic, Scheme::Dense] {
        for nc in [false, true] {
            for r in [0.01, 0.37, 1e-3] {
                for (fw, fh) in [
                    (2.0, 2.0),
                    (3.0, 9.5),
                    (4.9, 5.1),
                    (5.0, 5.0),
                    (6.2, 3.3),
                    (7.5, 11.0),
                    (12.25, 4.0),
                    (40.0, 6.5),
                ] {
                    for seed in 0..12 {
                        let (w, h) = (fw * r, fh * r);
                        let mut s = common::sampler(w, h, r, seed, scheme, nc);
                        // A seed in a corner, so steps begin right at two edges.
                        s.add_seed(w * 0.999, h * 0.999, 1).unwrap();
                        s.fill();
                        assert!(s.len() > 1);
                        placed += s.len() - 1;
                        for p in s.positions().chunks(2) {
                            assert!(
                                p[0] >= 0.0 && p[0] < w && p[1] >= 0.0 && p[1] < h,
                                "{scheme:?} r = {r} on {w}x{h}: ({}, {}) escaped",
                                p[0],
                                p[1]
                            );
                        }
                        validate(&s);
                    }
                }
            }
        }
    }
    assert!(placed > 20_000, "{placed}");
}
