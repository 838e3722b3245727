//! White-box tests of the variable sampler's private machinery: the look-ahead's early pick
//! (the frontier's, which only this sampler's large classic grids take).

use super::*;
use crate::Trace;

/// The early pick survives a retirement: when step `t` retires a point, the point its early
/// pick named is the one step `t + 1` picks, including when `swap_remove` moved that point into
/// the retired slot. Unless the early pick named the retired point itself or the child that was
/// never made, which are discarded.
///
/// The test re-derives each step's two draws from the generator state before it (the slot,
/// unless an early pick is pending, then the next early pick, both with `below`), so it knows
/// which point the early pick named before the list changed.
#[test]
fn after_a_retirement_the_early_pick_is_the_point_used_next() {
    // A radius from 2 to 2.5: 1.1 M cells of r_min/√2, past the look-ahead's 2²⁰.
    let mut s = Options::new(1500.0, 1500.0, 2.0)
        .seed(6)
        .variable(2.5, |x: f64, y: f64| 2.0 + 0.5 * ((x * y) / 2.25e6))
        .build()
        .unwrap();
    assert!(s.frontier.looks_ahead());
    let mut t = Trace::default();
    let (mut kept, mut moved, mut steps) = (0, 0, 0);
    let mut expect: Option<u32> = None;
    while steps < 60_000 {
        // Not a clone of the sampler: that would copy its grid every step.
        let (rng0, ahead0, active0) = (
            s.rng.clone(),
            s.frontier.pending(),
            s.frontier.active().to_vec(),
        );
        let n = active0.len() as u32;
        let step = s.step_traced(&mut t);
        if step == Step::Done {
            break;
        }
        if let (Some(want), Some(got)) = (expect.take(), t.active) {
            assert_eq!(got, want, "step {steps}: the early pick was not used");
        }
        steps += 1;
        if active0.is_empty() {
            continue;
        }
        let mut rng = rng0;
        let slot = if ahead0 < n {
            ahead0
        } else {
            candidates::below(&mut rng, n)
        };
        let ahead = candidates::below(&mut rng, n + 1);
        assert_eq!(
            t.active,
            Some(active0[slot as usize]),
            "the re-derived slot"
        );
        if matches!(step, Step::Retired(_)) && ahead < n && ahead != slot {
            expect = Some(active0[ahead as usize]);
            kept += 1;
            moved += usize::from(ahead == n - 1);
        }
    }
    assert!(
        kept > 10_000 && moved > 20,
        "{kept} kept, {moved} of them moved"
    );
}
