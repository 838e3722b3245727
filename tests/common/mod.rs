//! The invariants every test checks, written independently of the crate's grid so they can
//! catch its bugs (the closeness check uses its own cell-`r` hash grid, or brute force).
#![allow(dead_code)]

use poisson_tree::{NO_PARENT, Sampler, Scheme, segments_cross};
use std::collections::HashMap;

/// The determinism fixture: both the native test and the wasm test (in node) must produce
/// `GOLDEN_HASH` from it. Change the algorithm on purpose, and this value changes with it.
pub const GOLDEN: (f64, f64, f64, u64) = (300.0, 200.0, 7.0, 20261213);
pub const GOLDEN_HASH: u64 = 0x8803_6d1f_be1d_5105;

/// A grid past the look-ahead threshold (2 M cells), run for its first `.4` points: the
/// classic scheme's early-pick path, which the small fixture does not take.
pub const GOLDEN_LARGE: (f64, f64, f64, u64, u32) = (2000.0, 2000.0, 2.0, 7, 20_000);
pub const GOLDEN_LARGE_HASH: u64 = 0xb71c_5e1b_b447_fd61;

/// FNV-1a over the positions' bits, the parents and the groups.
pub fn hash(positions: &[f64], parents: &[u32], groups: &[u32]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    let mut eat = |v: u64| {
        for b in v.to_le_bytes() {
            h ^= u64::from(b);
            h = h.wrapping_mul(0x100_0000_01b3);
        }
    };
    positions.iter().for_each(|p| eat(p.to_bits()));
    parents.iter().for_each(|&p| eat(u64::from(p)));
    groups.iter().for_each(|&g| eat(u64::from(g)));
    h
}

/// Every invariant of a sampler's state. Panics with the first that fails.
pub fn validate(s: &Sampler) {
    let (w, h, r) = (s.width(), s.height(), s.radius());
    let (pos, parents, groups, active) = (s.positions(), s.parents(), s.groups(), s.active());
    let n = s.len();
    assert_eq!(pos.len(), 2 * n, "positions length");
    assert_eq!(parents.len(), n, "parents length");
    assert_eq!(groups.len(), n, "groups length");
    let xy = |i: usize| (pos[2 * i], pos[2 * i + 1]);

    for i in 0..n {
        let (x, y) = xy(i);
        assert!(
            x >= 0.0 && x < w && y >= 0.0 && y < h,
            "point {i} ({x}, {y}) outside [0,{w})x[0,{h})"
        );
        let p = parents[i];
        if p != NO_PARENT {
            let p = p as usize;
            assert!(p < i, "point {i} has parent {p}, not an earlier point");
            let (px, py) = xy(p);
            let d = ((x - px).powi(2) + (y - py).powi(2)).sqrt();
            assert!(
                d >= r * (1.0 - 1e-12) && d < 2.0 * r,
                "point {i} is {d} from its parent (r = {r})"
            );
            assert_eq!(
                groups[i], groups[p],
                "point {i} did not inherit its parent's group"
            );
        }
    }

    let mut seen = vec![false; n];
    for &a in active {
        let a = a as usize;
        assert!(a < n, "active entry {a} is not a point");
        assert!(!seen[a], "point {a} is active twice");
        seen[a] = true;
    }

    for (i, j) in close_pairs(pos, r) {
        let (a, b) = (xy(i), xy(j));
        let d2 = (a.0 - b.0).powi(2) + (a.1 - b.1).powi(2);
        assert!(
            d2 >= r * r,
            "points {i} and {j} are {} apart, less than r = {r}",
            d2.sqrt()
        );
    }

    if s.non_crossing() || s.scheme() == Scheme::Dense {
        if let Some((e, f)) = crossing_edges(pos, parents, 2.0 * r) {
            panic!("edges ending at {e} and {f} cross");
        }
    }
}

/// Every pair of points closer than `reach` (candidates for a check), by brute force on small
/// sets and by a hash grid of cell `reach` on large ones.
pub fn close_pairs(pos: &[f64], reach: f64) -> Vec<(usize, usize)> {
    let n = pos.len() / 2;
    let xy = |i: usize| (pos[2 * i], pos[2 * i + 1]);
    let near = |i: usize, j: usize| {
        let (a, b) = (xy(i), xy(j));
        (a.0 - b.0).powi(2) + (a.1 - b.1).powi(2) < reach * reach
    };
    let mut out = Vec::new();
    if n <= 2000 {
        for i in 0..n {
            for j in i + 1..n {
                if near(i, j) {
                    out.push((i, j));
                }
            }
        }
        return out;
    }
    let key = |i: usize| {
        let (x, y) = xy(i);
        ((x / reach).floor() as i64, (y / reach).floor() as i64)
    };
    let mut cells: HashMap<(i64, i64), Vec<usize>> = HashMap::new();
    for i in 0..n {
        cells.entry(key(i)).or_default().push(i);
    }
    for i in 0..n {
        let (cx, cy) = key(i);
        for dx in -1..=1 {
            for dy in -1..=1 {
                for &j in cells.get(&(cx + dx, cy + dy)).into_iter().flatten() {
                    if j > i && near(i, j) {
                        out.push((i, j));
                    }
                }
            }
        }
    }
    out
}

/// Two parent→child edges (named by their child) that cross properly, if any. Edges are shorter
/// than `max_edge`, so crossing edges have children within `2·max_edge` of each other.
pub fn crossing_edges(pos: &[f64], parents: &[u32], max_edge: f64) -> Option<(usize, usize)> {
    let xy = |i: usize| (pos[2 * i], pos[2 * i + 1]);
    for (i, j) in close_pairs(pos, 2.0 * max_edge) {
        let (pi, pj) = (parents[i], parents[j]);
        if pi == NO_PARENT || pj == NO_PARENT {
            continue;
        }
        if segments_cross(xy(pi as usize), xy(i), xy(pj as usize), xy(j)) {
            return Some((i, j));
        }
    }
    None
}

/// ρ = sqrt(N·r²·√3 / (2·W·H)): 1 is the hexagonal packing.
pub fn rho(n: usize, w: f64, h: f64, r: f64) -> f64 {
    (n as f64 * r * r * 3f64.sqrt() / (2.0 * w * h)).sqrt()
}
