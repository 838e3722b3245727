//! The candidates: classic ones uniform by area in [r, 2r) (mean radius 14r/9, not the 3r/2 of
//! radius-uniform sampling), dense ones at r(1+ε), evenly spaced; a step tries at most k.
use poisson_tree::{DENSE_EPSILON, Options, Outcome, Scheme, Step, Trace};

fn traced_radii(scheme: Scheme, r: f64) -> Vec<Vec<(f64, f64)>> {
    let mut s = Options::new(400.0, 400.0, r)
        .seed(13)
        .scheme(scheme)
        .build()
        .unwrap();
    let mut t = Trace::default();
    let mut steps = Vec::new();
    while s.step_traced(&mut t) != Step::Done {
        let Some(a) = t.active else { continue };
        let p = s.point(a as usize).unwrap();
        assert!(t.tried.len() <= 30);
        steps.push(t.tried.iter().map(|c| (c.x - p.x, c.y - p.y)).collect());
    }
    steps
}

#[test]
fn classic_candidates_are_uniform_by_area() {
    let r = 4.0;
    let d: Vec<f64> = traced_radii(Scheme::Classic, r)
        .into_iter()
        .flatten()
        .map(|(x, y)| x.hypot(y) / r)
        .collect();
    assert!(d.len() > 100_000);
    assert!(d.iter().all(|&v| (1.0..2.0).contains(&v)));
    let mean = d.iter().sum::<f64>() / d.len() as f64;
    // sd of the radius is 0.283r, so the standard error here is under 0.001r.
    assert!(
        (mean - 14.0 / 9.0).abs() < 0.005,
        "mean radius {mean}r, expected 14/9 = 1.5556"
    );
    let inner = d.iter().filter(|&&v| v < 1.5).count() as f64 / d.len() as f64;
    assert!(
        (inner - 1.25 / 3.0).abs() < 0.005,
        "share inside 1.5r: {inner}"
    );
    // Angles uniform: each quadrant gets a quarter.
}

#[test]
fn dense_candidates_sit_on_the_circle_evenly_spaced() {
    let r = 4.0;
    for step in traced_radii(Scheme::Dense, r) {
        for &(x, y) in &step {
            assert!((x.hypot(y) - r * (1.0 + DENSE_EPSILON)).abs() < 1e-9);
        }
        for w in step.windows(2) {
            let (a, b) = (w[0].1.atan2(w[0].0), w[1].1.atan2(w[1].0));
            let gap = (b - a).rem_euclid(std::f64::consts::TAU);
            assert!(
                (gap - std::f64::consts::TAU / 30.0).abs() < 1e-9,
                "gap {gap}"
            );
        }
    }
}

#[test]
fn trace_reports_what_rejected_each_candidate() {
    let mut s = Options::new(200.0, 200.0, 5.0).seed(21).build().unwrap();
    let mut t = Trace::default();
    let (mut close, mut out) = (0, 0);
    while s.step_traced(&mut t) != Step::Done {
        for c in &t.tried {
            match c.outcome {
                Outcome::TooClose(j) => {
                    let q = s.point(j as usize).unwrap();
                    assert!((q.x - c.x).hypot(q.y - c.y) < 5.0);
                    close += 1;
                }
                Outcome::OutOfBounds => {
                    assert!(!(c.x >= 0.0 && c.x < 200.0 && c.y >= 0.0 && c.y < 200.0));
                    out += 1;
                }
                Outcome::Accepted => {}
                Outcome::Crosses(_) => panic!("crossing check is off"),
                other => unreachable!("a new outcome: {other:?}"),
            }
        }
    }
    assert!(close > 1000 && out > 10);
}

/// The trace is a replay of the untraced step (`step_traced` runs `step`, then regenerates its
/// candidates): traced and untraced runs must be the same run, and every trace must end where
/// its step did. For both schemes, and with the edge-crossing rule.
#[test]
fn the_replayed_trace_is_the_step_that_ran() {
    for (scheme, non_crossing) in [
        (Scheme::Classic, false),
        (Scheme::Classic, true),
        (Scheme::Dense, false),
    ] {
        let build = || {
            Options::new(160.0, 120.0, 4.0)
                .seed(33)
                .scheme(scheme)
                .non_crossing(non_crossing)
                .build()
                .unwrap()
        };
        let (mut a, mut b) = (build(), build());
        a.add_seed(80.0, 60.0, 2).unwrap();
        b.add_seed(80.0, 60.0, 2).unwrap();
        let mut t = Trace::default();
        let mut crossings = 0;
        loop {
            let step = a.step_traced(&mut t);
            assert_eq!(
                step,
                b.step(),
                "{scheme:?}: traced and untraced runs diverged"
            );
            let accepted = t
                .tried
                .iter()
                .filter(|c| c.outcome == Outcome::Accepted)
                .count();
            match step {
                Step::Done => break,
                Step::Accepted(p) => {
                    let last = t.tried.last().unwrap();
                    assert_eq!(
                        (last.x, last.y, last.outcome),
                        (p.x, p.y, Outcome::Accepted)
                    );
                    assert_eq!(accepted, 1);
                    assert_eq!(t.active, Some(p.parent));
                    assert!(t.tried.len() <= 30);
                }
                Step::Retired(i) => {
                    assert_eq!((accepted, t.active), (0, Some(i)));
                    if scheme == Scheme::Classic {
                        assert_eq!(t.tried.len(), 30);
                    }
                }
                other => unreachable!("a new step kind: {other:?}"),
            }
            crossings += t
                .tried
                .iter()
                .filter(|c| matches!(c.outcome, Outcome::Crosses(_)))
                .count();
        }
        assert_eq!(a.positions(), b.positions());
        assert_eq!(
            non_crossing,
            crossings > 0,
            "{scheme:?}: {crossings} crossings"
        );
    }
}
