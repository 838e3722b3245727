//! Property tests: random widths, heights, radii, tries, seeds and schemes keep every invariant.
use crate::common;
use poisson_tree::{Options, Scheme};
use proptest::prelude::*;

proptest! {
    #![proptest_config(ProptestConfig { cases: common::cases("props::invariants_hold", 64), failure_persistence: None, ..ProptestConfig::default() })]
    #[test]
    fn invariants_hold(
        w in 1.0f64..300.0,
        h in 1.0f64..300.0,
        r in 0.8f64..40.0,
        k in 1u32..60,
        seed in any::<u64>(),
        dense in any::<bool>(),
        nc in any::<bool>(),
        seeds in proptest::collection::vec((0.0f64..1.0, 0.0f64..1.0, 0u32..4), 0..6),
    ) {
        let scheme = if dense { Scheme::Dense } else { Scheme::Classic };
        let mut s = Options::new(w, h, r).tries(k).seed(seed).scheme(scheme).non_crossing(nc).build().unwrap();
        for (x, y, g) in seeds {
            let _ = s.add_seed(x * w, y * h, g);
        }
        s.fill();
        common::validate(&s);
        prop_assert!(s.is_done());
    }
}
