//! Regression tests, each named after what broke.
use crate::common;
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
            other => unreachable!("a new step kind: {other:?}"),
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

/// The fuzzer's two "slow units" (19 s each under ASan): a 116 × 244 domain at r = 0.5 stepped
/// by 5 × 31097 points, dense. The time was the harness's validate() over ~100 k points after
/// every operation, not the sampler: this is the same input without the per-step validation,
/// and it must finish quickly (checked once at the end).
#[test]
fn fuzz_slow_unit_is_fast_without_per_op_validation() {
    let mut s = Options::new(116.0, 244.0, 0.5)
        .tries(48)
        .seed(11)
        .scheme(poisson_tree::Scheme::Dense)
        .non_crossing(true)
        .build()
        .unwrap();
    let t = std::time::Instant::now();
    for _ in 0..5 {
        s.step_points(31097);
    }
    s.step_points(2000);
    assert!(s.add_seed(3.24e178, 1.41e277, 2_038_004_089).is_err());
    let elapsed = t.elapsed();
    common::validate(&s);
    assert!(s.is_done() && s.len() > 90_000, "{} points", s.len());
    // Generous bound (a debug build on a loaded 2-core machine): seconds, not a hang.
    assert!(elapsed.as_secs() < 20, "sampling took {elapsed:?}");
    eprintln!("{} points in {elapsed:?}", s.len());
}

/// A subnormal width put the automatic first seed at `x == width` in 1068 of 2000 seeds:
/// `u · width` with `u < 1` rounds up to `width` when `width` has few significant bits.
#[test]
fn the_first_seed_is_inside_a_subnormal_domain() {
    let tiny = [
        5e-324,
        1e-323,
        2.5e-322,
        4.9e-310,
        f64::MIN_POSITIVE,
        1e-300,
    ];
    for (k, &w) in tiny.iter().enumerate() {
        let h = tiny[(k + 2) % tiny.len()];
        for seed in 0..2000 {
            let mut s = Options::new(w, h, 1.0).seed(seed).build().unwrap();
            let Step::Accepted(p) = s.step() else {
                panic!("no first seed")
            };
            assert!(
                p.x >= 0.0 && p.x < w && p.y >= 0.0 && p.y < h,
                "seed {seed}: ({:e}, {:e}) outside [0, {w:e}) x [0, {h:e})",
                p.x,
                p.y
            );
            common::validate(&s);
        }
    }
}

/// A cloned sampler had room only for the points it held (a derived `Vec` clone), so it
/// reallocated as it grew and `memory_bytes` changed under it (found by the review of the one
/// driver). Both radii, a clone made mid-fill.
#[test]
fn a_clone_keeps_the_room_taken_up_front() {
    let mut s = Options::new(200.0, 200.0, 2.0).seed(1).build().unwrap();
    s.step_points(500);
    let mut c = s.clone();
    assert_eq!(c.memory_bytes(), s.memory_bytes());
    c.fill();
    assert_eq!(c.memory_bytes(), s.memory_bytes());
    let mut v = Options::new(200.0, 200.0, 2.0)
        .seed(1)
        .variable(5.0, |x: f64, _: f64| 2.0 + x / 70.0)
        .build()
        .unwrap();
    v.step_points(300);
    let mut w = v.clone();
    let before = v.memory_bytes();
    assert_eq!(w.memory_bytes(), before);
    w.fill();
    assert_eq!(w.memory_bytes(), before);
}
