//! The trace gives the true reason for every rejected candidate: each traced step is re-checked
//! by an independent model of the state *before* the step (its own cell-`r` grid, the exact
//! crossing oracle), over millions of candidates, in every scheme and mode.
//!
//! The reason is the first that applies, in the order the step tests them: out of bounds; too
//! close (to the lowest-index point closer than `r`); crossing (an edge it properly crosses;
//! the step names the first it finds, the model checks that one crosses); otherwise accepted.
use crate::common;
use common::{cross_exact, validate};
use poisson_tree::{NO_PARENT, Outcome, Scheme, Step, Trace};

/// The points so far, in cells of side `r` (independent of the crate's `r/√2` grid).
struct Model {
    r: f64,
    w: f64,
    h: f64,
    cols: usize,
    cells: Vec<Vec<u32>>,
    xy: Vec<(f64, f64)>,
    parent: Vec<u32>,
}

impl Model {
    fn new(w: f64, h: f64, r: f64) -> Model {
        let (cols, rows) = ((w / r).ceil() as usize, (h / r).ceil() as usize);
        Model {
            r,
            w,
            h,
            cols,
            cells: vec![Vec::new(); cols * rows],
            xy: Vec::new(),
            parent: Vec::new(),
        }
    }

    fn add(&mut self, x: f64, y: f64, parent: u32) {
        let c = self.cell(x, y);
        self.cells[c.1 * self.cols + c.0].push(self.xy.len() as u32);
        self.xy.push((x, y));
        self.parent.push(parent);
    }

    fn cell(&self, x: f64, y: f64) -> (usize, usize) {
        let rows = self.cells.len() / self.cols;
        let c = |v: f64, n: usize| ((v / self.r).max(0.0) as usize).min(n - 1);
        (c(x, self.cols), c(y, rows))
    }

    /// Every point within `reach` cells of `(x, y)`'s cell.
    fn near(&self, x: f64, y: f64, reach: usize) -> impl Iterator<Item = u32> + '_ {
        let rows = self.cells.len() / self.cols;
        let (i, j) = self.cell(x, y);
        let (i0, i1) = (i.saturating_sub(reach), (i + reach).min(self.cols - 1));
        let (j0, j1) = (j.saturating_sub(reach), (j + reach).min(rows - 1));
        (j0..=j1).flat_map(move |b| {
            (i0..=i1).flat_map(move |a| self.cells[b * self.cols + a].iter().copied())
        })
    }

    /// What the step should report for candidate `c` around `p`: `Crosses` carries no index
    /// here (any real crossing will do; see `matches`).
    fn reason(&self, p: (f64, f64), c: (f64, f64), non_crossing: bool) -> Outcome {
        if !(c.0 >= 0.0 && c.0 < self.w && c.1 >= 0.0 && c.1 < self.h) {
            return Outcome::OutOfBounds;
        }
        let close = self
            .near(c.0, c.1, 1)
            .filter(|&j| {
                let q = self.xy[j as usize];
                (q.0 - c.0).powi(2) + (q.1 - c.1).powi(2) < self.r * self.r
            })
            .min();
        if let Some(j) = close {
            return Outcome::TooClose(j);
        }
        // A crossed edge's child lies within 3r of the candidate edge's midpoint.
        let m = ((p.0 + c.0) / 2.0, (p.1 + c.1) / 2.0);
        if non_crossing && self.near(m.0, m.1, 3).any(|b| self.crosses(p, c, b)) {
            return Outcome::Crosses(NO_PARENT);
        }
        Outcome::Accepted
    }

    fn crosses(&self, p: (f64, f64), c: (f64, f64), b: u32) -> bool {
        let a = self.parent[b as usize];
        a != NO_PARENT && cross_exact(p, c, self.xy[a as usize], self.xy[b as usize])
    }
}

/// Runs one sampler to the end, re-checking every traced candidate; returns how many.
fn recheck(scheme: Scheme, nc: bool, seed: u64) -> usize {
    let (w, h, r) = (700.0, 500.0, 2.0);
    let mut s = common::sampler(w, h, r, seed, scheme, nc);
    let mut model = Model::new(w, h, r);
    let mut t = Trace::default();
    let mut counts = [0usize; 4];
    loop {
        let step = s.step_traced(&mut t);
        if step == Step::Done {
            break;
        }
        if let Some(a) = t.active {
            let p = model.xy[a as usize];
            for c in &t.tried {
                let want = model.reason(p, (c.x, c.y), nc);
                let ok = match (c.outcome, want) {
                    (Outcome::Crosses(b), Outcome::Crosses(_)) => model.crosses(p, (c.x, c.y), b),
                    (got, want) => got == want,
                };
                assert!(
                    ok,
                    "{scheme:?} nc={nc} seed {seed}, step {}: candidate ({}, {}) from {a} reported {:?}, the state before the step says {want:?}",
                    s.iterations(),
                    c.x,
                    c.y,
                    c.outcome
                );
                counts[match want {
                    Outcome::Accepted => 0,
                    Outcome::OutOfBounds => 1,
                    Outcome::TooClose(_) => 2,
                    Outcome::Crosses(_) => 3,
                    other => unreachable!("a new outcome: {other:?}"),
                }] += 1;
            }
        }
        if let Step::Accepted(p) = step {
            model.add(p.x, p.y, p.parent);
        }
    }
    validate(&s);
    assert!(counts[1] > 0 && counts[2] > 100_000, "{counts:?}");
    assert_eq!(nc, counts[3] > 0, "{counts:?}");
    counts.iter().sum::<usize>()
}

/// Classic with the crossing rule: a candidate within `r` of the point its own step accepts
/// later was reported `TooClose(that point)` (3 in 2.0 M candidates), while the step had
/// rejected it for a crossing.
#[test]
fn the_trace_reports_a_crossing_not_the_point_accepted_later_in_the_step() {
    let n = recheck(Scheme::Classic, true, 1) + recheck(Scheme::Classic, true, 2);
    assert!(n > 2_000_000, "{n} candidates");
}

#[test]
fn the_trace_reports_the_true_reason_classic() {
    assert!(recheck(Scheme::Classic, false, 3) > 1_000_000);
}

#[test]
fn the_trace_reports_the_true_reason_dense() {
    assert!(recheck(Scheme::Dense, false, 4) > 500_000);
}
