//! Edges never cross with the non-crossing option (classic) or the dense scheme; plain classic
//! edges do cross, which shows the check can fail.
use crate::common;
use common::{crossing_edges, validate};
use poisson_tree::{Options, Scheme};

#[test]
fn plain_classic_edges_cross() {
    let mut s = Options::new(300.0, 300.0, 3.0).seed(1).build().unwrap();
    s.fill();
    assert!(crossing_edges(s.positions(), s.parents(), 6.0).is_some());
}

#[test]
fn non_crossing_classic_and_dense_have_no_crossings_on_large_runs() {
    for (scheme, nc) in [(Scheme::Classic, true), (Scheme::Dense, false)] {
        let mut s = Options::new(1000.0, 700.0, 3.0)
            .seed(2)
            .scheme(scheme)
            .non_crossing(nc)
            .build()
            .unwrap();
        for (g, (x, y)) in [(200.0, 200.0), (800.0, 500.0), (500.0, 350.0)]
            .into_iter()
            .enumerate()
        {
            s.add_seed(x, y, g as u32).unwrap();
        }
        s.fill();
        assert!(s.len() > 30_000);
        assert_eq!(crossing_edges(s.positions(), s.parents(), 6.0), None);
        validate(&s);
    }
}

#[test]
fn non_crossing_costs_little_density() {
    let rho = |nc| {
        let mut s = Options::new(500.0, 500.0, 3.0)
            .seed(4)
            .non_crossing(nc)
            .build()
            .unwrap();
        s.fill();
        common::rho(s.len(), 500.0, 500.0, 3.0)
    };
    let (plain, planar) = (rho(false), rho(true));
    assert!(planar > plain - 0.02, "{plain} -> {planar}");
}
