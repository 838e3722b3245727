//! The crate's optional parts: a generator of the caller's (`Options::build_from_rng`) and the
//! `serde` feature. (`no_std` is a build, not a test: `make test-crate` compiles the crate for
//! a target with no std at all, `tools/no-std.sh`.)
use crate::common;

use common::validate;
use poisson_tree::rand::rngs::Xoshiro128PlusPlus;
use poisson_tree::rand::{SeedableRng, TryRng};
use poisson_tree::{Options, Scheme};
use std::cell::Cell;
use std::convert::Infallible;
use std::rc::Rc;

/// Counts its draws (clones share the count), so a test can tell the sampler used it.
#[derive(Clone)]
struct Counting {
    inner: Xoshiro128PlusPlus,
    draws: Rc<Cell<u64>>,
}

impl Counting {
    fn new(seed: u64) -> Counting {
        Counting {
            inner: Xoshiro128PlusPlus::seed_from_u64(seed),
            draws: Rc::default(),
        }
    }
}

impl TryRng for Counting {
    type Error = Infallible;
    fn try_next_u32(&mut self) -> Result<u32, Infallible> {
        self.draws.set(self.draws.get() + 1);
        self.inner.try_next_u32()
    }
    fn try_next_u64(&mut self) -> Result<u64, Infallible> {
        self.draws.set(self.draws.get() + 1);
        self.inner.try_next_u64()
    }
    fn try_fill_bytes(&mut self, dst: &mut [u8]) -> Result<(), Infallible> {
        self.draws.set(self.draws.get() + 1);
        self.inner.try_fill_bytes(dst)
    }
}

#[test]
fn a_callers_generator_seeds_the_sampler_and_the_same_state_gives_the_same_set() {
    for (scheme, non_crossing) in [
        (Scheme::Classic, true),
        (Scheme::Classic, false),
        (Scheme::Dense, false),
    ] {
        let o = Options::new(200.0, 150.0, 3.0)
            .scheme(scheme)
            .non_crossing(non_crossing);
        let mut mine = Counting::new(5);
        let mut s = o.build_from_rng(&mut mine).unwrap();
        assert!(
            mine.draws.get() > 0,
            "the caller's generator was not drawn from"
        );
        let n = s.fill();
        validate(&s);
        // The same state of the caller's generator, the same set; its next state, another.
        let mut t = o.build_from_rng(&mut Counting::new(5)).unwrap();
        t.fill();
        assert_eq!(s.positions(), t.positions());
        assert_eq!(s.parents(), t.parents());
        let mut u = o.build_from_rng(&mut mine).unwrap();
        u.fill();
        assert_ne!(s.positions(), u.positions());
        // A different source of seeds changes nothing about the sampler's quality.
        let mut v = o.seed(5).build().unwrap();
        v.fill();
        let (a, b) = (n as f64, v.len() as f64);
        assert!((a / b - 1.0).abs() < 0.03, "{n} points against {}", v.len());
    }
}

#[cfg(feature = "serde")]
#[test]
fn options_and_points_round_trip_through_serde() {
    let o = Options::new(640.0, 360.0, 8.0)
        .seed(42)
        .tries(12)
        .scheme(Scheme::Dense);
    let json = serde_json::to_string(&o).unwrap();
    let back: Options = serde_json::from_str(&json).unwrap();
    assert_eq!(back, o);
    assert_eq!(back.points().unwrap(), o.points().unwrap());
    // A deserialized Options is checked when built, like any other.
    let bad: Options = serde_json::from_str(&json.replace("640.0", "-1.0")).unwrap();
    assert!(matches!(bad.build(), Err(poisson_tree::Error::Width(_))));

    let mut s = o.build().unwrap();
    s.add_seed(10.0, 10.0, 3).unwrap();
    let p = s.next().unwrap();
    let back: poisson_tree::Point =
        serde_json::from_str(&serde_json::to_string(&p).unwrap()).unwrap();
    assert_eq!(back, p);
}
