//! Regression tests, each named after what broke.
mod common;
use poisson_tree::{NO_PARENT, Options, Outcome, Step, Tracer};

/// A tracer with `DETAIL = false` used to receive no call at all for rejected candidates (the
/// `tried` call sat inside the `if T::DETAIL` branch); found by the `Tracer` doc-test.
#[test]
fn tracer_without_detail_still_sees_rejected_candidates() {
    #[derive(Default)]
    struct Counts {
        tried: usize,
        too_close: usize,
    }
    impl Tracer for Counts {
        const DETAIL: bool = false;
        fn begin(&mut self, _: Option<u32>) {}
        fn tried(&mut self, _: f64, _: f64, outcome: Outcome) {
            self.tried += 1;
            if outcome == Outcome::TooClose(NO_PARENT) {
                self.too_close += 1;
            }
        }
    }
    let mut s = Options::new(80.0, 80.0, 5.0).seed(1).build().unwrap();
    let mut c = Counts::default();
    let mut retired = 0;
    loop {
        match s.step_traced(&mut c) {
            Step::Retired(_) => retired += 1,
            Step::Accepted(_) => {}
            Step::Done => break,
        }
    }
    assert!(
        c.tried >= retired * 30,
        "{} tries for {retired} retirements",
        c.tried
    );
    assert!(c.too_close > 0);
    common::validate(&s);
}
