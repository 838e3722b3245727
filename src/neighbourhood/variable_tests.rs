//! White-box tests of the variable sampler's private machinery: what the grid's cells say
//! after a fill (points, hints, covered cells, reach bytes), and the look-ahead's early pick
//! (the frontier's, which only this sampler's large classic grids take).

use super::*;
use crate::candidates;
use crate::{Step, Trace};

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
    assert!(s.run.frontier.looks_ahead());
    let mut t = Trace::default();
    let (mut kept, mut moved, mut steps) = (0, 0, 0);
    let mut expect: Option<u32> = None;
    while steps < 60_000 {
        // Not a clone of the sampler: that would copy its grid every step.
        let (rng0, ahead0, active0) = (
            s.run.rng.clone(),
            s.run.frontier.pending(),
            s.run.frontier.active().to_vec(),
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

/// After a fill, in both schemes and on a torus too, each cell says what the module docs say:
/// a point index names a point that lies in the cell (and every point is in its cell); a hint
/// names a point that exists; a covered cell lies wholly inside some point's disc (its four
/// corners do, and the disc is convex), so no spot that could take a point is turned away at a
/// glance; and every cell that a disc reaches into keeps a reach of at least that disc's
/// radius, so no search stops short of a point that could block. Only the first is seen by the
/// pair rule: a cell marked covered by mistake thins the set without breaking it.
#[test]
fn every_cells_mark_holds_after_a_fill() {
    let field = |x: f64, y: f64| 4.5 + 2.5 * (x / 17.0).sin() * (y / 23.0).cos();
    for (scheme, wrap) in [
        (Scheme::Classic, false),
        (Scheme::Dense, false),
        (Scheme::Classic, true),
    ] {
        let mut s = Options::new(150.0, 110.0, 2.0)
            .seed(9)
            .scheme(scheme)
            .wrap(wrap)
            .variable(7.0, field)
            .build()
            .unwrap();
        s.fill();
        let (n, cell, cols) = (s.len(), s.run.nb.cell, s.run.nb.cols);
        let p = |i: usize| (s.positions()[2 * i], s.positions()[2 * i + 1], s.radii()[i]);
        for i in 0..n {
            let (x, y, _) = p(i);
            let (cx, cy) = s.run.nb.cell_of(x, y);
            assert_eq!(
                s.run.nb.cells[cy * cols + cx],
                i as u32,
                "point {i} is not in its cell"
            );
        }
        let (mut covered, mut hints, mut reached) = (0, 0, 0);
        for (k, &c) in s.run.nb.cells.iter().enumerate() {
            let (i, j) = ((k % cols) as f64, (k / cols) as f64);
            if c < HINT {
                let (x, y, _) = p(c as usize);
                assert!(
                    (c as usize) < n && s.run.nb.cell_of(x, y) == (k % cols, k / cols),
                    "cell {k} names point {c}, which is elsewhere"
                );
            } else if c == COVERED {
                covered += 1;
                let corners = [(i, j), (i + 1.0, j), (i, j + 1.0), (i + 1.0, j + 1.0)];
                assert!(
                    (0..n).any(|q| {
                        let (x, y, r) = p(q);
                        corners
                            .iter()
                            .all(|&(a, b)| (a * cell - x).hypot(b * cell - y) < r)
                    }),
                    "cell {k} is marked covered, but no disc holds it"
                );
            } else if c != EMPTY {
                hints += 1;
                assert!(
                    ((c & !HINT) as usize) < n,
                    "cell {k} hints at point {}",
                    c & !HINT
                );
            }
        }
        for q in 0..n {
            let (x, y, r) = p(q);
            for (k, &reach) in s.run.nb.reach.iter().enumerate() {
                let (i, j) = ((k % cols) as f64 * cell, (k / cols) as f64 * cell);
                // The cell's spot nearest the point.
                let (nx, ny) = (x.clamp(i, i + cell), y.clamp(j, j + cell));
                if (nx - x).hypot(ny - y) < r {
                    reached += 1;
                    assert!(
                        s.run.nb.reach_of[usize::from(reach)] >= r,
                        "cell {k} keeps a reach of {} under point {q}'s radius {r}",
                        s.run.nb.reach_of[usize::from(reach)]
                    );
                }
            }
        }
        assert!(
            n > 300 && covered > 1000 && hints > 100 && reached > 10 * n,
            "{scheme:?}, wrap {wrap}: {n} points, {covered} covered, {hints} hints, {reached} reached"
        );
    }
}

/// A large radius ratio costs no more work an iteration than ratio 1 (issue 34, F1): cells the
/// search reads, per iteration of a whole fill, at ratios 1 to 10⁶ (a raster with one corner at
/// `r_max`). On the linear reach scale, without the sweep's last blocker, ratio 100 read 29 times
/// ratio 1's cells, and more with the ratio: every small disc
/// reached thousands of its radii; and the gap sweep searched thousands of empty cells for each
/// spot where the radius is large.
#[test]
fn the_work_an_iteration_does_not_grow_with_the_radius_ratio() {
    let work = |ratio: f32| {
        let raster = Raster::new(300.0, 300.0, 2, 2, vec![1.0, ratio, 1.0, 1.0]).unwrap();
        let mut s = Options::new(300.0, 300.0, 1.0)
            .seed(4)
            .raster(raster)
            .build()
            .unwrap();
        s.fill();
        s.run.nb.visited.get() as f64 / s.iterations() as f64
    };
    let base = work(1.0);
    for ratio in [10.0, 100.0, 1e3, 1e4, 1e6] {
        let w = work(ratio);
        eprintln!("ratio {ratio}: {w:.1} cells an iteration (ratio 1: {base:.1})");
        assert!(
            w <= 3.0 * base,
            "ratio {ratio}: {w:.1} cells an iteration against {base:.1}"
        );
    }
}

/// No one call does much more work than at ratio 1 (issue 34, F1): the most cells one
/// `step_iterations(2000)` reads over a whole fill, at ratios 200 to 10⁶, against ratio 1. Where
/// the radius is large and the points far apart, the gap sweep's spots searched hundreds of
/// thousands of empty cells each before the search went block by block (`WIDE`), so one call
/// ran for seconds (docs/performance.md, Radius ratio).
#[test]
fn no_call_reads_many_more_cells_than_at_ratio_1() {
    let most = |ratio: f32| {
        let raster = Raster::new(800.0, 800.0, 2, 2, vec![1.0, ratio, 1.0, 1.0]).unwrap();
        let mut s = Options::new(800.0, 800.0, 1.0)
            .seed(4)
            .raster(raster)
            .build()
            .unwrap();
        let mut most = 0;
        while !s.is_done() {
            let before = s.run.nb.visited.get();
            s.step_iterations(2000);
            most = most.max(s.run.nb.visited.get() - before);
        }
        most
    };
    let base = most(1.0);
    for ratio in [200.0, 400.0, 1e3, 1e6] {
        let m = most(ratio);
        eprintln!("ratio {ratio}: at most {m} cells a call (ratio 1: {base})");
        // Without the block search this fails at 400 (the ratios are printed above).
        assert!(
            m <= 6 * base,
            "ratio {ratio}: {m} cells in one call against {base}"
        );
    }
}
