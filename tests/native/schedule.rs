//! What the trace says about the step's schedule: the active point is picked uniformly from the
//! active list (on small grids, on large banded ones, and on the variable sampler's look-ahead
//! path), and every point retires only after exactly its quota of candidates, in both schemes.
//!
//! The statistics use fixed seeds, so each test is deterministic; the thresholds are set so that
//! a correct sampler would fail them with probability under about 1e-6 per statistic (chi-square
//! with 19 degrees of freedom above 60; normal z-scores beyond ±5).
use crate::common;
use common::{TestRng, validate, validate_variable};
use poisson_tree::{Options, Outcome, Sampler, Scheme, Step, Trace};
use poisson_tree::{RadiusField, VariableSampler};

/// The two samplers, as `picks` steps them.
trait Traced {
    fn active(&self) -> &[u32];
    fn step_traced(&mut self, t: &mut Trace) -> Step;
    fn validate(&self);
}

impl Traced for Sampler {
    fn active(&self) -> &[u32] {
        Sampler::active(self)
    }
    fn step_traced(&mut self, t: &mut Trace) -> Step {
        Sampler::step_traced(self, t)
    }
    fn validate(&self) {
        validate(self);
    }
}

impl<F: RadiusField> Traced for VariableSampler<F> {
    fn active(&self) -> &[u32] {
        VariableSampler::active(self)
    }
    fn step_traced(&mut self, t: &mut Trace) -> Step {
        VariableSampler::step_traced(self, t)
    }
    fn validate(&self) {
        validate_variable(self);
    }
}

/// One traced step's pick: the slot of the active list it used, and the list's length then.
struct Pick {
    slot: usize,
    n: usize,
    /// The slot that the previous step's retirement filled with the list's last entry
    /// (`swap_remove`), if it did.
    refilled: Option<usize>,
}

fn picks(mut s: impl Traced, steps: usize) -> Vec<Pick> {
    let mut t = Trace::default();
    let mut out = Vec::new();
    let mut refilled = None;
    while out.len() < steps {
        let before: Vec<u32> = s.active().to_vec();
        let step = s.step_traced(&mut t);
        if step == Step::Done {
            break;
        }
        let Some(a) = t.active else { continue };
        let slot = before
            .iter()
            .position(|&x| x == a)
            .expect("the pick is active");
        out.push(Pick {
            slot,
            n: before.len(),
            refilled,
        });
        refilled = match step {
            Step::Retired(_) if slot + 1 < before.len() => Some(slot),
            _ => None,
        };
    }
    s.validate();
    out
}

/// Normal score of a count against the sum of independent Bernoulli probabilities.
fn z(observed: usize, probabilities: impl Iterator<Item = f64>) -> f64 {
    let (mut mean, mut var) = (0.0, 0.0);
    for p in probabilities {
        mean += p;
        var += p * (1.0 - p);
    }
    (observed as f64 - mean) / var.sqrt()
}

fn assert_uniform(picks: &[Pick], what: &str) {
    assert!(picks.len() > 50_000, "{what}: only {} picks", picks.len());
    // Randomised probability-integral transform: (slot + u)/n is uniform on [0, 1) exactly when
    // the slot is uniform on 0..n, whatever n is at each step.
    let mut rng = TestRng(99);
    let mut bins = [0usize; 20];
    for p in picks {
        let v = (p.slot as f64 + rng.unit()) / p.n as f64;
        bins[((v * 20.0) as usize).min(19)] += 1;
    }
    let e = picks.len() as f64 / 20.0;
    let chi2: f64 = bins.iter().map(|&o| (o as f64 - e).powi(2) / e).sum();
    assert!(
        chi2 < 60.0,
        "{what}: chi-square {chi2:.1} over 20 bins {bins:?}"
    );
    // The ends of the list, where an off-by-one would show first.
    let last = picks.iter().filter(|p| p.slot + 1 == p.n).count();
    let zl = z(last, picks.iter().map(|p| 1.0 / p.n as f64));
    let first = picks.iter().filter(|p| p.slot == 0).count();
    let zf = z(first, picks.iter().map(|p| 1.0 / p.n as f64));
    assert!(
        zl.abs() < 5.0,
        "{what}: the last slot was picked {last} times (z = {zl:.1})"
    );
    assert!(
        zf.abs() < 5.0,
        "{what}: the first slot was picked {first} times (z = {zf:.1})"
    );
    // Right after a retirement, the entry moved into the retired slot gets its share.
    let after: Vec<&Pick> = picks.iter().filter(|p| p.refilled.is_some()).collect();
    let moved = after.iter().filter(|p| p.refilled == Some(p.slot)).count();
    let zm = z(moved, after.iter().map(|p| 1.0 / p.n as f64));
    assert!(
        after.len() > 10_000 && zm.abs() < 5.0,
        "{what}: after {} retirements, the moved entry was picked {moved} times (z = {zm:.1})",
        after.len()
    );
}

#[test]
fn the_active_point_is_picked_uniformly() {
    for scheme in [Scheme::Classic, Scheme::Dense] {
        let s = Options::new(700.0, 700.0, 2.0)
            .seed(3)
            .scheme(scheme)
            .build()
            .unwrap();
        assert_uniform(&picks(s, 60_000), &format!("{scheme:?} on a small grid"));
    }
}

/// 1500² at r = 2 is 1.1 M cells: the fixed radius's grid is banded there (over 2¹⁹ cells), and
/// the variable sampler's classic step (past 2²⁰) draws the next pick one step early.
#[test]
fn the_pick_is_uniform_on_a_banded_grid_and_with_the_look_ahead() {
    let s = Options::new(1500.0, 1500.0, 2.0).seed(4).build().unwrap();
    let (cols, rows) = s.grid_size();
    assert!(cols * rows > 1 << 20);
    assert_uniform(&picks(s, 80_000), "classic on a banded grid");
    let v = Options::new(1500.0, 1500.0, 2.0)
        .seed(4)
        .variable(3.0, |x: f64, _| if x < 750.0 { 2.0 } else { 3.0 })
        .build()
        .unwrap();
    let (cols, rows) = v.grid_size();
    assert!(cols * rows > 1 << 20);
    assert_uniform(&picks(v, 80_000), "variable, classic, with look-ahead");
}

/// Replays the dense scheme's budget from the trace: each rejected candidate costs one try, each
/// acceptance `k/6 + 1`; no candidate is tried once `k` are spent, and a point retires only then.
/// Classic: a retiring step tries exactly `k`, every one rejected; an accepting step at most `k`,
/// the last one accepted. A `Retired` step whose trace shows a candidate that fits means the
/// step gave up early and the replay did not (or the other way round).
fn check_quota(mut s: Sampler) -> (usize, usize, usize) {
    let k = s.tries() as usize;
    let mut spent = Vec::<usize>::new();
    let mut t = Trace::default();
    let (mut retired, mut tried) = (0, 0);
    loop {
        let step = s.step_traced(&mut t);
        spent.resize(s.len(), 0);
        if step == Step::Done {
            break;
        }
        let Some(a) = t.active else { continue };
        let a = a as usize;
        let accepted = t
            .tried
            .iter()
            .filter(|c| c.outcome == Outcome::Accepted)
            .count();
        tried += t.tried.len();
        match (step, s.scheme()) {
            (Step::Retired(i), Scheme::Classic) => {
                assert_eq!(i as usize, a);
                assert_eq!((t.tried.len(), accepted), (k, 0), "point {a} retired");
                retired += 1;
            }
            (Step::Accepted(_), Scheme::Classic) => {
                assert!(t.tried.len() <= k && accepted == 1);
                assert_eq!(t.tried.last().unwrap().outcome, Outcome::Accepted);
            }
            (_, Scheme::Dense) => {
                for c in &t.tried {
                    assert!(
                        spent[a] < k,
                        "point {a} tried a candidate with {} of {k} spent",
                        spent[a]
                    );
                    spent[a] += if c.outcome == Outcome::Accepted {
                        k / 6 + 1
                    } else {
                        1
                    };
                }
                match step {
                    Step::Retired(_) => {
                        assert_eq!(accepted, 0, "point {a} retired with a candidate that fits");
                        assert!(
                            spent[a] >= k,
                            "point {a} retired with {} of {k} spent",
                            spent[a]
                        );
                        retired += 1;
                    }
                    _ => assert_eq!(accepted, 1),
                }
            }
            (other, _) => unreachable!("{other:?}"),
        }
    }
    validate(&s);
    (retired, tried, s.len())
}

#[test]
fn every_point_retires_after_exactly_its_quota() {
    for scheme in [Scheme::Classic, Scheme::Dense] {
        for (k, nc) in [(30, false), (7, false), (1, false), (30, true), (61, false)] {
            let mut s = Options::new(220.0, 160.0, 3.0)
                .seed(8 + u64::from(k))
                .tries(k)
                .scheme(scheme)
                .non_crossing(nc)
                .build()
                .unwrap();
            s.add_seed(40.0, 40.0, 1).unwrap();
            let (retired, tried, n) = check_quota(s);
            // Filled to the end, so every point retired, once.
            assert_eq!(retired, n, "{scheme:?} k = {k}");
            // Each point but the seed was some step's accepted candidate.
            assert!(
                n > 2 && tried >= n - 1,
                "{scheme:?} k = {k}: {tried} tries, {n} points"
            );
        }
    }
}
