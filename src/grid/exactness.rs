//! White-box: the `f32` fast paths give exactly the all-`f64` answer. Each probe places a few
//! points at `r(1 + δ)` from a candidate (|δ| log-uniform from 1e-12 to 1e-4, either sign, so
//! every case of the "unsure" band is hit), at cell edges, corners and half-cell lines, on small
//! and on huge coordinates, and requires `Grid::blocked` (classic) and `Near::blocked` (dense)
//! (and `Grid::blocked` on dense candidates, which steps with few tries left test in the grid)
//! to say "blocked" exactly when some point is closer than `r` by the f64 test
//! `dx² + dy² < r²` on the stored positions.

use super::*;
use crate::candidates::{DENSE_EPSILON, Gen, unit};
use rand::{Rng, SeedableRng};

const DOMAINS: [(f64, f64, f64); 4] = [
    (200.0, 150.0, 3.0),
    (50.0, 50.0, 0.07),
    // Coordinates near 1e12, and a strip 850 k cells long (x / cell ~ 1e6).
    (1e12, 5e11, 1e9),
    (6e5, 4.0, 1.0),
];

/// `±10^e`, `e` uniform in [-12, -4].
fn delta(rng: &mut Gen) -> f64 {
    let e = -12.0 + 8.0 * unit(rng);
    let d = 10f64.powf(e);
    if rng.next_u32() & 1 == 0 { d } else { -d }
}

/// A coordinate in cell `i`: on its edge, a hair inside either edge, on or beside the half-cell
/// line that picks the 4×4 window, or anywhere.
fn at_cell(rng: &mut Gen, i: usize, cell: f64) -> f64 {
    const F: [f64; 8] = [
        0.0,
        1e-13,
        0.5 - 1e-9,
        0.5,
        0.5 + 1e-9,
        1.0 - 1e-13,
        1.0 - 1e-7,
        -1.0,
    ];
    let f = F[(rng.next_u32() % 8) as usize];
    let f = if f < 0.0 { unit(rng) } else { f };
    (i as f64 + f) * cell
}

/// A column of the grid in `lo..cols - hi`: half the time within 3 of a band's edge (where a
/// window reads a neighbour band's copies, src/grid.rs `BAND`), else anywhere.
pub(super) fn column(rng: &mut Gen, grid: &Grid, lo: usize, hi: usize) -> usize {
    let span = grid.cols.saturating_sub(lo + hi).max(1) as u64;
    let any = lo + (rng.next_u64() % span) as usize;
    if grid.shift == 0 || rng.next_u32() & 1 == 0 {
        return any;
    }
    let edge = any / BAND * BAND + (rng.next_u64() % 7) as usize;
    edge.saturating_sub(3).clamp(lo, lo + span as usize - 1)
}

fn angle(rng: &mut Gen) -> (f64, f64) {
    let a = unit(rng) * core::f64::consts::TAU;
    (a.cos(), a.sin())
}

struct Bench {
    grid: Grid,
    positions: Vec<f64>,
    w: f64,
    h: f64,
    /// Points placed near a candidate, and candidates the exact test calls blocked.
    pairs: usize,
    blocked: usize,
}

impl Bench {
    fn new((w, h, r): (f64, f64, f64)) -> Bench {
        Bench {
            grid: Grid::new(w, h, r, crate::MAX_CELLS).unwrap(),
            positions: Vec::new(),
            w,
            h,
            pairs: 0,
            blocked: 0,
        }
    }

    fn inside(&self, x: f64, y: f64) -> bool {
        x >= 0.0 && x < self.w && y >= 0.0 && y < self.h
    }

    /// Place `(x, y)` unless it is out of bounds or closer than `r` to a placed point (a state
    /// the sampler never makes: one point per cell relies on it).
    fn place(&mut self, x: f64, y: f64) -> bool {
        if !self.inside(x, y) || self.closest2(x, y) < self.grid.r2 {
            return false;
        }
        let i = (self.positions.len() / 2) as u32;
        self.grid.insert(x, y, i);
        self.positions.extend_from_slice(&[x, y]);
        true
    }

    /// [`place`](Bench::place) a point near the candidate: one pair of the probe.
    fn place_near(&mut self, x: f64, y: f64) {
        self.pairs += usize::from(self.place(x, y));
    }

    /// The fast path's answer `got` for a candidate at `(x, y)` must be the exact one; then the
    /// probe's points are removed.
    fn verdict(&mut self, (x, y): (f64, f64), got: bool, probe: impl FnOnce() -> String) {
        let want = self.closest2(x, y) < self.grid.r2;
        assert_eq!(
            got,
            want,
            "{}, r = {}, points {:?}",
            probe(),
            self.grid.r2.sqrt(),
            self.positions
        );
        self.blocked += usize::from(want);
        self.clear();
    }

    /// The exact reference: the smallest `dx² + dy²` from `(x, y)` to a placed point, computed as
    /// the grid's own exact test computes it.
    fn closest2(&self, x: f64, y: f64) -> f64 {
        self.positions
            .chunks(2)
            .map(|q| {
                let (dx, dy) = (q[0] - x, q[1] - y);
                dx * dx + dy * dy
            })
            .fold(f64::INFINITY, f64::min)
    }

    fn clear(&mut self) {
        for q in self.positions.chunks(2) {
            let (i, j) = self.grid.cell_of(q[0], q[1]);
            self.grid.set(i, j, (EMPTY, FAR, FAR));
        }
        self.positions.clear();
    }
}

#[test]
fn the_classic_check_is_exact_near_r() {
    let mut rng = Gen::seed_from_u64(1);
    let (mut pairs, mut blocked) = (0, 0);
    for dom in DOMAINS {
        let mut b = Bench::new(dom);
        let (r, cell) = (dom.2, b.grid.cell);
        for _ in 0..100_000 {
            let i = column(&mut rng, &b.grid, 0, 0);
            let j = (rng.next_u64() % b.grid.rows as u64) as usize;
            let (x, y) = (at_cell(&mut rng, i, cell), at_cell(&mut rng, j, cell));
            if !b.inside(x, y) {
                continue;
            }
            // Up to four points around the candidate, each at r(1 + δ), about a quarter turn apart.
            let m = 1 + rng.next_u32() % 4;
            let (c0, s0) = angle(&mut rng);
            for k in 0..m {
                let t = f64::from(k) / f64::from(m) * core::f64::consts::TAU + 0.3 * unit(&mut rng);
                let (c, s) = (c0 * t.cos() - s0 * t.sin(), s0 * t.cos() + c0 * t.sin());
                let d = r * (1.0 + delta(&mut rng));
                b.place_near(x + d * c, y + d * s);
            }
            let got = b.grid.blocked(x, y, &b.positions);
            b.verdict((x, y), got, || format!("candidate ({x:e}, {y:e})"));
        }
        (pairs, blocked) = (pairs + b.pairs, blocked + b.blocked);
    }
    assert!(
        pairs > 400_000 && blocked > 100_000,
        "{pairs} pairs, {blocked} blocked"
    );
}

#[test]
fn the_dense_check_is_exact_near_r() {
    let mut rng = Gen::seed_from_u64(2);
    let mut near = Near::new();
    let (mut pairs, mut blocked) = (0, 0);
    for dom in DOMAINS {
        let mut b = Bench::new(dom);
        let (r, cell) = (dom.2, b.grid.cell);
        let reach = 2.0 + DENSE_EPSILON;
        let max_d2 = b.grid.r2 * reach * reach * (1.0 + 1e-9);
        for _ in 0..100_000 {
            // The active point, 3 cells inside every edge so its candidates are in bounds.
            let i = column(&mut rng, &b.grid, 3, 3);
            let j = 3 + (rng.next_u64() % (b.grid.rows as u64 - 6).max(1)) as usize;
            let (px, py) = (at_cell(&mut rng, i, cell), at_cell(&mut rng, j, cell));
            if !b.place(px, py) {
                continue;
            }
            // A dense candidate, r(1 + ε) from p, as the step computes it.
            let u = angle(&mut rng);
            let d = r * (1.0 + DENSE_EPSILON);
            let (ox, oy) = (u.0 * d, u.1 * d);
            let (x, y) = (px + ox, py + oy);
            // Up to three points at r(1 + δ) from the candidate, away from p's side.
            for _ in 0..1 + rng.next_u32() % 3 {
                // Turned 63° to 297° from the direction back to p, so that it stays r clear of p.
                let t = 1.1 + 4.08 * unit(&mut rng);
                let (c, s) = (
                    -u.0 * t.cos() + u.1 * t.sin(),
                    -u.1 * t.cos() - u.0 * t.sin(),
                );
                let e = r * (1.0 + delta(&mut rng));
                b.place_near(x + e * c, y + e * s);
            }
            b.grid.gather7(px, py, max_d2, &mut near);
            let got = near.blocked(&b.grid, (ox, oy), (x, y), &b.positions);
            // A step with few tries left tests its candidates in the grid (p in it) instead.
            let direct = b.grid.blocked(x, y, &b.positions);
            assert_eq!(
                direct, got,
                "grid and gathered list differ at ({x:e}, {y:e})"
            );
            b.verdict((x, y), got, || {
                format!("active ({px:e}, {py:e}), candidate ({x:e}, {y:e})")
            });
        }
        (pairs, blocked) = (pairs + b.pairs, blocked + b.blocked);
    }
    assert!(
        pairs > 400_000 && blocked > 100_000,
        "{pairs} pairs, {blocked} blocked"
    );
}
