//! The invariants every test checks, written independently of the crate so they can catch its
//! bugs: the closeness check uses its own cell-`r` hash grid (or brute force), and the crossing
//! check its own exact orientation predicate, not the crate's `segments_cross`.
#![allow(dead_code)]

use poisson_tree::{
    BoxRadius, DENSE_EPSILON, Dims, Field, NO_PARENT, Options, RadiusField, Sampler, Scheme,
    VariableSampler,
};
use std::collections::HashMap;

/// `n` cases, times `POISSON_TREE_SOAK` (1 unless set; `make test-slow` sets 10), said on stderr
/// so that a soak reports how many it ran (`--nocapture`).
pub fn cases(what: &str, n: u32) -> u32 {
    let times: u32 = std::env::var("POISSON_TREE_SOAK")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(1);
    eprintln!("{what}: {} cases ({n} × {times})", n * times);
    n * times
}

/// The determinism fixture: both the native test and the wasm test (in node) must produce
/// `GOLDEN_HASH` from it. Change the algorithm on purpose, and this value changes with it.
pub const GOLDEN: (f64, f64, f64, u64) = (300.0, 200.0, 7.0, 20261213);
pub const GOLDEN_HASH: u64 = 0x3a5e_8e83_9015_a569;

/// The non-crossing path (classic with `non_crossing(true)`), three seeds in three groups, filled.
pub const GOLDEN_NON_CROSSING: (f64, f64, f64, u64) = (240.0, 160.0, 4.0, 20261216);
pub const GOLDEN_NON_CROSSING_SEEDS: [(f64, f64, u32); 3] =
    [(60.0, 50.0, 1), (180.0, 40.0, 2), (120.0, 120.0, 3)];
pub const GOLDEN_NON_CROSSING_HASH: u64 = 0xe453_2290_cfec_3e53;

/// A banded grid (2 M cells, past 2¹⁹: src/grid.rs `BAND`), run for its first `.4` points: the
/// layout the small fixture does not take. (Until the grid was banded, this path looked ahead,
/// which drew one more number a step: 0xb71c_5e1b_b447_fd61.)
pub const GOLDEN_LARGE: (f64, f64, f64, u64, u32) = (2000.0, 2000.0, 2.0, 7, 20_000);
pub const GOLDEN_LARGE_HASH: u64 = 0xf903_ad1c_a3b6_76d7;

/// Dense at k = 5, so that every step tests its candidates one by one in the grid's window,
/// after the parent test (src/scheme/dense.rs, `Behind`): the path the k = 30 fixture takes only
/// for a point's last 16 tries.
pub const GOLDEN_FEW_TRIES: (f64, f64, f64, u64, u32) = (300.0, 200.0, 3.0, 20261222, 5);
pub const GOLDEN_FEW_TRIES_HASH: u64 = 0x3c2f_3d27_05e7_9906;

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

/// A box in 3-D, both schemes: the native test and the wasm test (in node) must produce
/// `GOLDEN_3D_HASH` from it (classic's hash xor dense's turned left by one).
pub const GOLDEN_3D: ([f64; 3], f64, u64) = ([60.0, 40.0, 30.0], 2.5, 20261224);
pub const GOLDEN_3D_HASH: u64 = 0x2083_dab3_4078_9bee;
/// The same box with a radius field from 2.5 to 5 along x (no transcendental function, so the
/// field is the same in wasm): the hash of classic's fill xor dense's turned left by one.
pub const GOLDEN_3D_FIELD_HASH: u64 = 0x6f09_a6d7_c67d_a76a;
pub fn golden_3d_field(p: [f64; 3]) -> f64 {
    2.5 + 2.5 * p[0] / 60.0
}
/// [`GOLDEN_3D_FIELD_HASH`] as computed by this build.
pub fn golden_3d_field_digest() -> u64 {
    let (e, r, seed) = GOLDEN_3D;
    let digest = |scheme| {
        let o = poisson_tree::DimsOptions::new(e, r)
            .seed(seed)
            .scheme(scheme);
        let mut s = o.variable(2.0 * r, golden_3d_field).build().unwrap();
        s.fill();
        hash(s.positions(), s.parents(), s.groups()) ^ hash(s.radii(), &[], &[])
    };
    digest(Scheme::Classic) ^ digest(Scheme::Dense).rotate_left(1)
}

/// Every invariant of a sampler's state in `D` dimensions, written for any `D`: every point in
/// the box, each parent earlier, its child in `[r, 2r)` of it (the shortest way round on a
/// torus; the dense scheme's at `r(1 + ε)`), groups inherited, the active list, and no two points
/// closer than `r` (by a hash grid of cell `r`, across the seams on a torus).
pub fn validate_dims<const D: usize>(s: &Sampler<Dims<D>>) {
    validate_box(s, None);
}

/// [`validate_dims`] for a radius field, with the pair rule: every two points at least
/// `max(r(p), r(q))` apart, each child in `[r(parent), 2r(parent))` of its parent, and each
/// point's radius in `[r_min, r_max]`.
pub fn validate_dims_variable<const D: usize, F: Fn([f64; D]) -> f64>(
    s: &Sampler<Dims<D, Field<F>>>,
) {
    radii_in_range(s.radii(), s.radius_range(), s.len());
    validate_box(s, Some(s.radii()));
}

/// The invariants of a box's set; `radii`: each point's, for a field (else the one radius).
fn validate_box<const D: usize, R: BoxRadius<D>>(s: &Sampler<Dims<D, R>>, radii: Option<&[f64]>) {
    let (e, wrap) = (s.extent(), s.wrap());
    let (r_min, r_max) = s.radius_range();
    let r_of = |i: usize| radii.map_or(r_min, |r| r[i]);
    let pos = s.positions_d();
    let (parents, groups) = (s.parents(), s.groups());
    let n = parents.len();
    assert_eq!(pos.len(), n, "positions length");
    assert_eq!(groups.len(), n, "groups length");
    let delta = |a: &[f64; D], b: &[f64; D]| -> f64 {
        (0..D)
            .map(|k| {
                let d = (a[k] - b[k]).abs();
                let d = if wrap { d.min(e[k] - d) } else { d };
                d * d
            })
            .sum::<f64>()
            .sqrt()
    };
    for (i, p) in pos.iter().enumerate() {
        assert!(
            (0..D).all(|k| p[k] >= 0.0 && p[k] < e[k]),
            "point {i} {p:?} outside the box {e:?}"
        );
        let q = parents[i];
        if q != NO_PARENT {
            let q = q as usize;
            assert!(q < i, "point {i} has parent {q}, not an earlier point");
            let d = delta(p, &pos[q]);
            let r = r_of(q);
            // The dense scheme's directions are of length 1 to about 1e-12 (a rotation of a
            // lattice on the sphere: src/coords.rs).
            let far = if s.scheme() == Scheme::Dense {
                r * (1.0 + DENSE_EPSILON) * (1.0 + 1e-9)
            } else {
                2.0 * r
            };
            assert!(
                d >= r && d < far,
                "point {i} is {d} from its parent (r = {r})"
            );
            assert_eq!(groups[i], groups[q], "point {i} did not inherit its group");
        }
    }
    let mut seen = vec![false; n];
    for &a in s.active() {
        let a = a as usize;
        assert!(
            a < n && !seen[a],
            "active entry {a} is not a point, or twice"
        );
        seen[a] = true;
    }
    // Cells of side r_max: a pair closer than r_max is in one cell or adjacent ones (modulo
    // the periods on a torus).
    let r = r_max;
    let cells: [i64; D] = std::array::from_fn(|k| (e[k] / r).floor().max(1.0) as i64);
    let cell = |p: &[f64; D]| -> [i64; D] {
        std::array::from_fn(|k| ((p[k] / r) as i64).min(cells[k] - 1))
    };
    let mut grid: HashMap<[i64; D], Vec<usize>> = HashMap::new();
    for (i, p) in pos.iter().enumerate() {
        grid.entry(cell(p)).or_default().push(i);
    }
    for (i, p) in pos.iter().enumerate() {
        let c = cell(p);
        for m in 0..3usize.pow(D as u32) {
            let mut rest = m;
            let q: [i64; D] = std::array::from_fn(|k| {
                let d = (rest % 3) as i64 - 1;
                rest /= 3;
                let v = c[k] + d;
                if wrap { v.rem_euclid(cells[k]) } else { v }
            });
            for &j in grid.get(&q).into_iter().flatten() {
                if j > i {
                    let d = delta(p, &pos[j]);
                    let least = r_of(i).max(r_of(j));
                    assert!(
                        d >= least,
                        "points {i} and {j} are {d} apart, less than {least}"
                    );
                }
            }
        }
    }
}

/// Every invariant of a sampler's state. Panics with the first that fails.
pub fn validate(s: &Sampler) {
    validate_set(&Set {
        w: s.width(),
        h: s.height(),
        positions: s.positions(),
        parents: s.parents(),
        groups: s.groups(),
        active: s.active(),
        radius: Radius::Fixed(s.radius()),
        wrap: s.wrap(),
        planar: (s.non_crossing() || s.scheme() == Scheme::Dense) && !s.wrap(),
    });
}

/// One radius a point, each in `[lo, hi]`.
fn radii_in_range(radii: &[f64], (lo, hi): (f64, f64), n: usize) {
    assert_eq!(radii.len(), n, "radii length");
    for (i, &r) in radii.iter().enumerate() {
        assert!(
            r >= lo && r <= hi,
            "point {i} has radius {r}, outside [{lo}, {hi}]"
        );
    }
}

/// Every invariant of a variable-radius sampler's state, with the pair rule: every two points
/// at least `max(r(p), r(q))` apart, each child in `[r(parent), 2r(parent))` of its parent, and
/// each point's radius in `[r_min, r_max]`.
pub fn validate_variable<F: RadiusField>(s: &VariableSampler<F>) {
    let (w, h) = (s.width(), s.height());
    radii_in_range(s.radii(), s.radius_range(), s.len());
    validate_set(&Set {
        w,
        h,
        positions: s.positions(),
        parents: s.parents(),
        groups: s.groups(),
        active: s.active(),
        radius: Radius::Each(s.radii(), s.radius_range().1),
        wrap: s.wrap(),
        planar: false,
    });
}

/// The radius a set keeps: one for all, or one a point (with their largest).
pub enum Radius<'a> {
    Fixed(f64),
    Each(&'a [f64], f64),
}

/// A sampler's state, whichever kind made it.
pub struct Set<'a> {
    pub w: f64,
    pub h: f64,
    pub positions: &'a [f64],
    pub parents: &'a [u32],
    pub groups: &'a [u32],
    pub active: &'a [u32],
    pub radius: Radius<'a>,
    pub wrap: bool,
    /// Whether no two edges may cross.
    pub planar: bool,
}

/// The invariants of any set: bounds, parents earlier and in the annulus of their radius,
/// groups inherited, the active list, the distance rule (across the seams on a torus), and no
/// crossing edges where promised.
pub fn validate_set(s: &Set) {
    let (w, h) = (s.w, s.h);
    let (pos, parents, groups, active) = (s.positions, s.parents, s.groups, s.active);
    let n = parents.len();
    assert_eq!(pos.len(), 2 * n, "positions length");
    assert_eq!(groups.len(), n, "groups length");
    let xy = |i: usize| (pos[2 * i], pos[2 * i + 1]);
    let r_of = |i: usize| match s.radius {
        Radius::Fixed(r) => r,
        Radius::Each(radii, _) => radii[i],
    };
    let reach = match s.radius {
        Radius::Fixed(r) => r,
        Radius::Each(_, hi) => hi,
    };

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
            // On a torus the edge goes the shortest way round.
            let (mut dx, mut dy) = ((x - px).abs(), (y - py).abs());
            if s.wrap {
                (dx, dy) = (dx.min(w - dx), dy.min(h - dy));
            }
            let d = (dx * dx + dy * dy).sqrt();
            let r = r_of(p);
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

    // On a torus, the set tiled 3×3: every pair across a seam is a pair in the tiling.
    let tiled: Vec<f64> = if s.wrap {
        (0..9)
            .flat_map(|t| {
                let (ox, oy) = ((t % 3) as f64 * w, (t / 3) as f64 * h);
                pos.chunks_exact(2)
                    .flat_map(move |p| [p[0] + ox, p[1] + oy])
            })
            .collect()
    } else {
        pos.to_vec()
    };
    let at = |i: usize| (tiled[2 * i], tiled[2 * i + 1]);
    for (i, j) in close_pairs(&tiled, reach) {
        let (a, b) = (at(i), at(j));
        let d2 = (a.0 - b.0).powi(2) + (a.1 - b.1).powi(2);
        let r = r_of(i % n).max(r_of(j % n));
        assert!(
            d2 >= r * r,
            "points {i} and {j} are {} apart, less than {r} (the larger of their radii)",
            d2.sqrt()
        );
    }

    // Under wrap nothing promises planarity in the plane (edges cross the seams).
    if s.planar {
        if let Some((e, f)) = crossing_edges(pos, parents, 2.0 * reach) {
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
        if cross_exact(xy(pi as usize), xy(i), xy(pj as usize), xy(j)) {
            return Some((i, j));
        }
    }
    None
}

/// The sign of the orientation determinant `(b − a) × (c − a)`: 1 when `c` is left of `a → b`,
/// −1 right of it, 0 on the line. Exact: a float filter (Shewchuk's bound) settles most calls;
/// the rest sum the six exact products `x·y` (each a two-term expansion via `mul_add`) with
/// Shewchuk's grow-expansion, whose largest component carries the sign. Exact as long as no
/// product under- or overflows (coordinates between about 1e-140 and 1e140 in magnitude, or 0).
pub fn orient_exact(a: (f64, f64), b: (f64, f64), c: (f64, f64)) -> i8 {
    let left = (b.0 - a.0) * (c.1 - a.1);
    let right = (b.1 - a.1) * (c.0 - a.0);
    let det = left - right;
    let bound = 3.330_669_073_875_471_6e-16 * (left.abs() + right.abs());
    if det > bound {
        return 1;
    }
    if -det > bound {
        return -1;
    }
    // (bx−ax)(cy−ay) − (by−ay)(cx−ax), expanded; the ax·ay terms cancel.
    let terms = [
        (b.0, c.1),
        (-b.0, a.1),
        (-a.0, c.1),
        (-b.1, c.0),
        (b.1, a.0),
        (a.1, c.0),
    ];
    let mut e: Vec<f64> = Vec::with_capacity(16);
    for (x, y) in terms {
        let p = x * y;
        grow(&mut e, x.mul_add(y, -p));
        grow(&mut e, p);
    }
    match e.last() {
        Some(&v) if v > 0.0 => 1,
        Some(&v) if v < 0.0 => -1,
        _ => 0,
    }
}

/// Knuth's two-sum: `a + b = s + err` exactly.
fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bv = s - a;
    (s, (a - (s - bv)) + (b - bv))
}

/// Add `b` to the non-overlapping expansion `e` (increasing magnitude, zeros dropped).
fn grow(e: &mut Vec<f64>, b: f64) {
    let mut q = b;
    let mut out = Vec::with_capacity(e.len() + 1);
    for &h in e.iter() {
        let (s, err) = two_sum(q, h);
        if err != 0.0 {
            out.push(err);
        }
        q = s;
    }
    if q != 0.0 {
        out.push(q);
    }
    *e = out;
}

/// Whether segments `p–q` and `a–b` cross properly (at one point interior to both), exactly:
/// each segment's endpoints lie strictly on opposite sides of the other's line. Touching,
/// collinear overlap and shared endpoints are not crossings.
pub fn cross_exact(p: (f64, f64), q: (f64, f64), a: (f64, f64), b: (f64, f64)) -> bool {
    orient_exact(p, q, a) * orient_exact(p, q, b) < 0
        && orient_exact(a, b, p) * orient_exact(a, b, q) < 0
}

/// A small deterministic generator (splitmix64) for tests, independent of the crate's.
pub struct TestRng(pub u64);

impl TestRng {
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// Uniform in `[0, 1)`.
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / 9_007_199_254_740_992.0)
    }
}

/// A seeded sampler over `w × h` at `r` in `scheme`, with or without the crossing rule.
pub fn sampler(w: f64, h: f64, r: f64, seed: u64, scheme: Scheme, non_crossing: bool) -> Sampler {
    Options::new(w, h, r)
        .seed(seed)
        .scheme(scheme)
        .non_crossing(non_crossing)
        .build()
        .unwrap()
}

/// ρ = sqrt(N·r²·√3 / (2·W·H)): 1 is the hexagonal packing.
pub fn rho(n: usize, w: f64, h: f64, r: f64) -> f64 {
    (n as f64 * r * r * 3f64.sqrt() / (2.0 * w * h)).sqrt()
}

/// The variable-radius fixture: a 7 × 5 raster of radii from 2 to 7.6 over 260 × 180, seed,
/// filled (gap sweep included). Native and wasm must both give `GOLDEN_VARIABLE_HASH`
/// (`GOLDEN_VARIABLE_WRAP_HASH` with `wrap`).
pub const GOLDEN_VARIABLE: (f64, f64, u64) = (260.0, 180.0, 20261217);
pub const GOLDEN_VARIABLE_HASH: u64 = 0x3f9e_de75_d2d6_b0d3;
/// The same fixture on a torus (`wrap`).
pub const GOLDEN_VARIABLE_WRAP_HASH: u64 = 0x1c5c_af57_b4ec_a006;
/// The same fixture with the dense scheme, on the box and on the torus.
pub const GOLDEN_VARIABLE_DENSE_HASH: [u64; 2] = [0x4a83_ba1e_faca_4428, 0x7700_f1b3_29de_89d0];
/// The same fixture with `maximal` (the pair rule's pass after the sweep): classic on the box
/// and on the torus, then dense on each.
pub const GOLDEN_VARIABLE_MAXIMAL_HASH: [u64; 4] = [
    0xd6d8_0dec_8e90_4a75,
    0x13e3_0758_8b69_253c,
    0xee7e_ef9b_b1f0_b459,
    0xecbc_965d_22cd_fb35,
];

/// The maximal-set fixture: `(w, h, r, seed)`, filled with `maximal(true)`, k = 30; the hash of
/// the classic set, then the dense one. Native and wasm must both give them.
pub const GOLDEN_MAXIMAL: (f64, f64, f64, u64) = (310.0, 170.0, 3.3, 20261217);
pub const GOLDEN_MAXIMAL_HASH: [u64; 2] = [0x467a_e6f2_52b7_990d, 0x4b4c_13af_5d06_11d3];

/// The fixture's raster: `(cols, rows, radii)`.
pub fn golden_raster() -> (usize, usize, Vec<f32>) {
    let (cols, rows) = (7, 5);
    let data = (0..cols * rows)
        .map(|k| 2.0 + ((k * 37) % 15) as f32 * 0.4)
        .collect();
    (cols, rows, data)
}

/// A C open to the right with two square holes in its back, in 300 × 200: concave, three rings.
pub fn c_shape() -> Vec<Vec<[f64; 2]>> {
    let outer = vec![
        [20.0, 20.0],
        [280.0, 20.0],
        [280.0, 70.0],
        [110.0, 70.0],
        [110.0, 130.0],
        [280.0, 130.0],
        [280.0, 180.0],
        [20.0, 180.0],
        [20.0, 20.0], // closed, as GeoJSON writes it
    ];
    // The holes wound the other way round, as GeoJSON asks (either works).
    let hole = |x: f64, y: f64| vec![[x, y], [x, y + 30.0], [x + 40.0, y + 30.0], [x + 40.0, y]];
    vec![outer, hole(40.0, 40.0), hole(40.0, 120.0)]
}

/// Spots where a point could still be added under the pair rule, `|x − q| ≥ max(r(x), r(q))`
/// for every point `q` (the shortest way round on a torus), among a lattice of spacing
/// `step` (each spot jittered within its lattice cell) over `w × h`: the independent probe of a
/// variable-radius maximal set. Bucketed by `r_max`, so each spot reads its 3 × 3 buckets.
pub fn pair_rule_gaps(
    positions: &[f64],
    radii: &[f64],
    r: impl Fn(f64, f64) -> f64,
    (w, h, r_max): (f64, f64, f64),
    wrap: bool,
    step: f64,
    seed: u64,
) -> Vec<(f64, f64)> {
    let (bc, br) = (((w / r_max) as usize).max(1), ((h / r_max) as usize).max(1));
    let (bw, bh) = (w / bc as f64, h / br as f64);
    let mut buckets = vec![Vec::new(); bc * br];
    for (i, p) in positions.chunks_exact(2).enumerate() {
        let (a, b) = (
            ((p[0] / bw) as usize).min(bc - 1),
            ((p[1] / bh) as usize).min(br - 1),
        );
        buckets[b * bc + a].push(i);
    }
    let d = |a: f64, side: f64| {
        let a = a.abs();
        if wrap { a.min(side - a) } else { a }
    };
    let mut rng = TestRng(seed);
    let mut gaps = Vec::new();
    let (nx, ny) = ((w / step) as usize, (h / step) as usize);
    for j in 0..ny {
        for i in 0..nx {
            let (x, y) = (
                (i as f64 + rng.unit()) * step,
                (j as f64 + rng.unit()) * step,
            );
            let rx = r(x, y);
            let (a, b) = (
                ((x / bw) as usize).min(bc - 1),
                ((y / bh) as usize).min(br - 1),
            );
            let mut held = false;
            'look: for db in [-1i64, 0, 1] {
                for da in [-1i64, 0, 1] {
                    let (aa, bb) = (a as i64 + da, b as i64 + db);
                    let (aa, bb) = if wrap {
                        (aa.rem_euclid(bc as i64), bb.rem_euclid(br as i64))
                    } else if aa < 0 || bb < 0 || aa >= bc as i64 || bb >= br as i64 {
                        continue;
                    } else {
                        (aa, bb)
                    };
                    for &q in &buckets[bb as usize * bc + aa as usize] {
                        let (dx, dy) = (d(positions[2 * q] - x, w), d(positions[2 * q + 1] - y, h));
                        if dx * dx + dy * dy < rx.max(radii[q]).powi(2) {
                            held = true;
                            break 'look;
                        }
                    }
                }
            }
            if !held {
                gaps.push((x, y));
            }
        }
    }
    gaps
}
