//! Same seed, same points; step by step equals fill equals the iterator; the golden hash that
//! the wasm build must reproduce (tests/web.rs).
use crate::common;
use common::{
    GOLDEN, GOLDEN_HASH, GOLDEN_LARGE, GOLDEN_LARGE_HASH, GOLDEN_NON_CROSSING,
    GOLDEN_NON_CROSSING_HASH, GOLDEN_NON_CROSSING_SEEDS, hash, validate,
};
use poisson_tree::{Options, Sampler, Scheme, Step};

fn build(seed: u64, scheme: Scheme) -> Sampler {
    Options::new(250.0, 180.0, 4.0)
        .seed(seed)
        .scheme(scheme)
        .build()
        .unwrap()
}

fn digest(s: &Sampler) -> u64 {
    hash(s.positions(), s.parents(), s.groups())
}

#[test]
fn same_seed_same_points_different_seed_different_points() {
    for scheme in [Scheme::Classic, Scheme::Dense] {
        let (mut a, mut b, mut c) = (build(1, scheme), build(1, scheme), build(2, scheme));
        a.fill();
        b.fill();
        c.fill();
        assert_eq!(digest(&a), digest(&b));
        assert_ne!(digest(&a), digest(&c));
    }
}

#[test]
fn stepping_one_by_one_equals_fill_and_the_iterator() {
    for scheme in [Scheme::Classic, Scheme::Dense] {
        let mut a = build(7, scheme);
        let mut steps = 0;
        while a.step() != Step::Done {
            steps += 1;
        }
        let mut b = build(7, scheme);
        let n = b.fill();
        let c = build(7, scheme);
        let points: Vec<_> = c.collect();
        assert_eq!(digest(&a), digest(&b));
        assert_eq!(points.len(), n as usize);
        assert_eq!(a.iterations(), steps);
        for (i, p) in points.iter().enumerate() {
            assert_eq!(Some(*p), b.point(i));
        }
        let mut d = build(7, scheme);
        while d.step_iterations(37) > 0 || !d.is_done() {}
        assert_eq!(digest(&d), digest(&b));
        validate(&b);
    }
}

#[test]
fn golden_hash_matches_the_wasm_build() {
    let (w, h, r, seed) = GOLDEN;
    let mut s = Options::new(w, h, r).seed(seed).build().unwrap();
    s.add_seed(w / 2.0, h / 2.0, 4).unwrap();
    s.fill();
    let mut d = Options::new(w, h, r)
        .seed(seed)
        .scheme(Scheme::Dense)
        .build()
        .unwrap();
    d.fill();
    let got = digest(&s) ^ digest(&d).rotate_left(1);
    assert_eq!(got, GOLDEN_HASH, "got {got:#x}");
}

#[test]
fn golden_hash_of_a_large_grid_matches_the_wasm_build() {
    let (w, h, r, seed, n) = GOLDEN_LARGE;
    let mut s = Options::new(w, h, r).seed(seed).build().unwrap();
    assert_eq!(s.step_points(n), n);
    validate(&s);
    let got = digest(&s);
    assert_eq!(got, GOLDEN_LARGE_HASH, "got {got:#x}");
}

#[test]
fn golden_hash_of_dense_with_few_tries_matches_the_wasm_build() {
    let (w, h, r, seed, k) = common::GOLDEN_FEW_TRIES;
    let mut s = Options::new(w, h, r)
        .seed(seed)
        .tries(k)
        .scheme(Scheme::Dense)
        .build()
        .unwrap();
    s.fill();
    validate(&s);
    let got = digest(&s);
    assert_eq!(got, common::GOLDEN_FEW_TRIES_HASH, "got {got:#x}");
}

/// The non-crossing path (the element's default) pinned too: its output must not drift, and the
/// wasm build must reproduce it (`tests/web.rs`).
#[test]
fn golden_hash_of_the_non_crossing_path_matches_the_wasm_build() {
    let (w, h, r, seed) = GOLDEN_NON_CROSSING;
    let mut s = Options::new(w, h, r)
        .seed(seed)
        .non_crossing(true)
        .build()
        .unwrap();
    for (x, y, g) in GOLDEN_NON_CROSSING_SEEDS {
        s.add_seed(x, y, g).unwrap();
    }
    s.fill();
    validate(&s);
    let got = digest(&s);
    assert_eq!(got, GOLDEN_NON_CROSSING_HASH, "got {got:#x}");
}

#[test]
fn reset_starts_over_with_fresh_randomness_and_no_growth() {
    let mut s = build(3, Scheme::Classic);
    s.fill();
    let (first, mem) = (digest(&s), s.memory_bytes());
    s.reset();
    assert!(s.is_empty() && s.active().is_empty());
    s.fill();
    validate(&s);
    assert_ne!(digest(&s), first);
    assert!(
        s.memory_bytes() <= mem * 11 / 10,
        "memory grew across reset"
    );
}

/// On the box and on the torus (`wrap`), each with its own hash, which wasm must give too; and
/// made maximal under the pair rule.
#[test]
fn golden_hash_of_a_variable_radius_set() {
    let (w, h, seed) = common::GOLDEN_VARIABLE;
    let m = common::GOLDEN_VARIABLE_MAXIMAL_HASH;
    for (scheme, wrap, maximal, want) in [
        (Scheme::Classic, false, false, common::GOLDEN_VARIABLE_HASH),
        (
            Scheme::Classic,
            true,
            false,
            common::GOLDEN_VARIABLE_WRAP_HASH,
        ),
        (
            Scheme::Dense,
            false,
            false,
            common::GOLDEN_VARIABLE_DENSE_HASH[0],
        ),
        (
            Scheme::Dense,
            true,
            false,
            common::GOLDEN_VARIABLE_DENSE_HASH[1],
        ),
        (Scheme::Classic, false, true, m[0]),
        (Scheme::Classic, true, true, m[1]),
        (Scheme::Dense, false, true, m[2]),
        (Scheme::Dense, true, true, m[3]),
    ] {
        let (cols, rows, data) = common::golden_raster();
        let raster = poisson_tree::Raster::new(w, h, cols, rows, data).unwrap();
        let mut s = Options::new(w, h, raster.min())
            .seed(seed)
            .wrap(wrap)
            .scheme(scheme)
            .maximal(maximal)
            .raster(raster)
            .build()
            .unwrap();
        s.fill();
        common::validate_variable(&s);
        let got =
            hash(s.positions(), s.parents(), s.groups()) ^ hash(s.radii(), &[], &[]).rotate_left(7);
        assert_eq!(
            got, want,
            "{scheme:?}, wrap {wrap}, maximal {maximal}: got {got:#x}"
        );
    }
}

/// Maximal sets (the gap-filling pass in the step), both schemes; wasm must give them too.
#[test]
fn golden_hash_of_maximal_sets() {
    let (w, h, r, seed) = common::GOLDEN_MAXIMAL;
    for (scheme, want) in [
        (Scheme::Classic, common::GOLDEN_MAXIMAL_HASH[0]),
        (Scheme::Dense, common::GOLDEN_MAXIMAL_HASH[1]),
    ] {
        let mut s = Options::new(w, h, r)
            .seed(seed)
            .scheme(scheme)
            .maximal(true)
            .build()
            .unwrap();
        s.fill();
        common::validate(&s);
        let got = hash(s.positions(), s.parents(), s.groups());
        assert_eq!(got, want, "{scheme:?}: got {got:#x}");
    }
}
