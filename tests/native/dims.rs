//! Sampling in `D` dimensions (src/neighbourhood/dims.rs): the invariants in 1 to 5 dimensions,
//! both schemes, on the torus too; the density against fast_poisson's; seeds; the errors; the
//! golden hash the wasm build must reproduce (tests/web.rs).
use crate::common::{self, GOLDEN_3D, GOLDEN_3D_HASH, hash, validate_dims};
use poisson_tree::{
    Dims, DimsOptions, Error, NO_PARENT, Options, Sampler, Scheme, SeedError, Step,
};
use proptest::prelude::*;

fn filled<const D: usize>(o: DimsOptions<D>) -> Sampler<Dims<D>> {
    let mut s = o.build().unwrap();
    s.fill();
    assert!(s.is_done());
    validate_dims(&s);
    s
}

#[test]
fn every_dimension_keeps_every_invariant_in_both_schemes_and_on_the_torus() {
    for scheme in [Scheme::Classic, Scheme::Dense] {
        for wrap in [false, true] {
            let s1 = filled(
                DimsOptions::new([300.0], 1.5)
                    .seed(1)
                    .scheme(scheme)
                    .wrap(wrap),
            );
            let s2 = filled(
                DimsOptions::new([60.0, 40.0], 2.0)
                    .seed(2)
                    .scheme(scheme)
                    .wrap(wrap),
            );
            let s3 = filled(
                DimsOptions::new([30.0, 25.0, 20.0], 2.0)
                    .seed(3)
                    .scheme(scheme)
                    .wrap(wrap),
            );
            let s4 = filled(
                DimsOptions::new([12.0, 10.0, 9.0, 8.0], 2.0)
                    .seed(4)
                    .scheme(scheme)
                    .wrap(wrap),
            );
            let s5 = filled(
                DimsOptions::new([8.0; 5], 2.0)
                    .seed(5)
                    .scheme(scheme)
                    .wrap(wrap),
            );
            for (d, n) in [
                (1, s1.len()),
                (2, s2.len()),
                (3, s3.len()),
                (4, s4.len()),
                (5, s5.len()),
            ] {
                assert!(n > 30, "{d}-D, {scheme:?}, wrap {wrap}: only {n} points");
            }
        }
    }
}

/// About as many points as fast_poisson's `Poisson3D` gives in the same box (both classic
/// Bridson, k = 30, uniform by volume in the shell), and no region left empty: a probe anywhere
/// is within 2r of a point (each point retired after 30 misses round it).
#[test]
fn a_3d_fill_is_as_dense_as_the_peers_and_leaves_no_hole() {
    let (e, r) = ([40.0, 40.0, 40.0], 2.0);
    let ours: Vec<usize> = (0..3)
        .map(|seed| filled(DimsOptions::new(e, r).seed(seed)).len())
        .collect();
    let peer: Vec<usize> = (0..3)
        .map(|seed| {
            fast_poisson::Poisson3D::new()
                .with_dimensions(e, r)
                .with_seed(seed)
                .iter()
                .count()
        })
        .collect();
    let (a, b) = (
        ours.iter().sum::<usize>() as f64,
        peer.iter().sum::<usize>() as f64,
    );
    assert!(
        (a / b - 1.0).abs() < 0.05,
        "ours {ours:?}, fast_poisson {peer:?}"
    );
    let s = filled(DimsOptions::new(e, r).seed(9));
    let mut rng = common::TestRng(5);
    for _ in 0..2000 {
        let q = [rng.unit() * e[0], rng.unit() * e[1], rng.unit() * e[2]];
        let near = s
            .positions_d()
            .iter()
            .any(|p| (0..3).map(|k| (p[k] - q[k]).powi(2)).sum::<f64>() < 4.0 * r * r);
        assert!(near, "{q:?} is 2r from every point");
    }
}

/// The dense scheme packs denser than classic in 3-D too (its candidates hug the sphere).
#[test]
fn the_dense_scheme_packs_denser_in_3d() {
    let o = DimsOptions::new([40.0, 40.0, 40.0], 2.0).seed(6);
    let classic = filled(o).len();
    let dense = filled(o.scheme(Scheme::Dense)).len();
    assert!(
        dense as f64 > 1.15 * classic as f64,
        "dense {dense}, classic {classic}"
    );
}

#[test]
fn seeds_parents_and_groups_in_3d() {
    let mut s = Options::new(30.0, 30.0, 2.0)
        .seed(1)
        .depth(30.0)
        .build()
        .unwrap();
    assert_eq!(s.extent(), [30.0, 30.0, 30.0]);
    assert_eq!(s.add_seed([15.0, 15.0, 15.0], 7), Ok(0));
    assert_eq!(
        s.add_seed([15.0, 15.0, 16.0], 7),
        Err(SeedError::TooClose(0))
    );
    assert_eq!(
        s.add_seed([15.0, 30.0, 1.0], 7),
        Err(SeedError::OutOfBounds)
    );
    assert_eq!(
        s.add_seed([f64::NAN, 1.0, 1.0], 7),
        Err(SeedError::OutOfBounds)
    );
    assert_eq!(
        s.add_point([2.0, 2.0, 2.0], 3, 5),
        Err(SeedError::NoSuchParent)
    );
    assert_eq!(s.add_point([2.0, 2.0, 2.0], 3, NO_PARENT), Ok(1));
    s.fill();
    validate_dims(&s);
    let groups = s.groups();
    assert!(groups.iter().filter(|&&g| g == 7).count() > 10);
    assert!(groups.iter().filter(|&&g| g == 3).count() > 10);
    assert!(groups.iter().all(|&g| g == 7 || g == 3));
    // Saturated: no seed fits anywhere a point is within r.
    assert!(matches!(
        s.add_seed(s.positions_d()[5], 1),
        Err(SeedError::TooClose(5))
    ));
    s.reset();
    assert!(s.is_empty() && s.iterations() == 0);
    assert!(matches!(s.step(), Step::Accepted(p) if p.is_seed() && p.index == 0));
}

/// A seed near a face of the torus is tested across it, the shortest way round.
#[test]
fn seeds_on_the_torus_see_across_the_faces() {
    let mut s = DimsOptions::new([20.0, 20.0, 20.0], 2.0)
        .wrap(true)
        .build()
        .unwrap();
    assert_eq!(s.add_seed([0.5, 10.0, 19.8], 0), Ok(0));
    assert_eq!(
        s.add_seed([19.5, 10.0, 0.2], 0),
        Err(SeedError::TooClose(0))
    );
    assert_eq!(s.add_seed([17.0, 10.0, 19.8], 0), Ok(1));
}

#[test]
fn same_seed_same_points_and_stepping_equals_filling() {
    for scheme in [Scheme::Classic, Scheme::Dense] {
        let o = DimsOptions::new([30.0, 20.0, 10.0], 1.5)
            .seed(11)
            .scheme(scheme);
        let (a, b) = (filled(o), filled(o));
        assert_eq!(a.positions(), b.positions());
        assert_ne!(a.positions(), filled(o.seed(12)).positions());
        let mut c = o.build().unwrap();
        while c.step_points(17) > 0 {}
        assert_eq!(a.positions(), c.positions());
        let points: Vec<_> = o.build().unwrap().collect();
        assert_eq!(points.len(), a.len());
        assert!(
            points
                .iter()
                .enumerate()
                .all(|(i, p)| Some(*p) == a.point(i))
        );
        // The first seed, then each point accepted once and retired once.
        assert_eq!(a.iterations(), 2 * a.len() as u64);
    }
}

/// The memory a sampler takes is taken at the build and never changes, and is what
/// docs/performance.md (Memory) says: 16 bytes and a bit a padded cell in 3-D, 36 a point, for
/// no more points than balls of radius r/2 fill the box grown by r/2 (was: the grid's `f32`
/// offsets counted as `f64`, 8 bytes a cell more than it took).
#[test]
fn memory_is_taken_once_and_is_what_the_docs_say() {
    let (e, r) = ([50.0, 40.0, 30.0], 2.0);
    let mut s = DimsOptions::new(e, r).seed(1).build().unwrap();
    let built = s.memory_bytes();
    s.fill();
    assert_eq!(s.memory_bytes(), built);
    let padded: usize = s.grid_size().iter().map(|n| n + 4).product();
    let packing = e.iter().map(|s| s + r).product::<f64>() / (4.0 / 3.0 * std::f64::consts::PI);
    let grid = padded * 16 + padded / 8;
    let most = 36 * (packing as usize + 1);
    assert!(built >= grid + 36 * s.len(), "{built} bytes");
    assert!(
        built <= grid + most + 4096 + 65_536,
        "{built} bytes for {padded} cells and {packing} points"
    );
}

#[test]
fn golden_hash_in_3d_matches_the_wasm_build() {
    let (e, r, seed) = GOLDEN_3D;
    let digest = |scheme| {
        let s = filled(DimsOptions::new(e, r).seed(seed).scheme(scheme));
        hash(s.positions(), s.parents(), s.groups())
    };
    assert_eq!(
        digest(Scheme::Classic) ^ digest(Scheme::Dense).rotate_left(1),
        GOLDEN_3D_HASH
    );
}

#[test]
fn bad_settings_in_d_dimensions_are_errors_that_name_them() {
    let e = |o: DimsOptions<3>| o.build().err().unwrap();
    assert_eq!(e(DimsOptions::new([0.0, 1.0, 1.0], 0.1)), Error::Width(0.0));
    assert!(
        matches!(e(DimsOptions::new([1.0, f64::NAN, 1.0], 0.1)), Error::Height(v) if v.is_nan())
    );
    assert_eq!(
        e(DimsOptions::new([1.0, 1.0, f64::INFINITY], 0.1)),
        Error::Extent(2, f64::INFINITY)
    );
    assert_eq!(e(DimsOptions::new([1.0; 3], -1.0)), Error::Radius(-1.0));
    assert_eq!(e(DimsOptions::new([1.0; 3], 0.1).tries(0)), Error::Tries(0));
    assert_eq!(
        e(DimsOptions::new([10.0, 10.0, 3.0], 1.0).wrap(true)),
        Error::Wrap
    );
    assert!(matches!(e(DimsOptions::new([1e4; 3], 1.0)), Error::TooManyCells(c) if c > 1e9));
    assert_eq!(
        e(Options::new(9.0, 9.0, 1.0).non_crossing(true).depth(9.0)),
        Error::PlaneOnly
    );
    let text = Error::Extent(2, -3.0).to_string();
    assert!(text.contains("side 2 is -3"), "{text}");
}

proptest! {
    #![proptest_config(ProptestConfig { cases: common::cases("dims::invariants_hold", 32), failure_persistence: None, ..ProptestConfig::default() })]
    #[test]
    fn invariants_hold_in_3d(
        e in proptest::array::uniform3(1.0f64..30.0),
        r in 1.2f64..12.0,
        k in 1u32..40,
        seed in any::<u64>(),
        dense in any::<bool>(),
        wrap in any::<bool>(),
        seeds in proptest::collection::vec((0.0f64..1.0, 0.0f64..1.0, 0.0f64..1.0, 0u32..4), 0..5),
    ) {
        let wrap = wrap && e.iter().all(|&s| s >= 4.0 * r);
        let scheme = if dense { Scheme::Dense } else { Scheme::Classic };
        let mut s = DimsOptions::new(e, r).tries(k).seed(seed).scheme(scheme).wrap(wrap).build().unwrap();
        for (x, y, z, g) in seeds {
            let _ = s.add_seed([x * e[0], y * e[1], z * e[2]], g);
        }
        s.fill();
        validate_dims(&s);
        prop_assert!(s.is_done());
    }

    #[test]
    fn invariants_hold_in_1_2_and_4_dimensions(
        r in 1.5f64..6.0,
        seed in any::<u64>(),
        dense in any::<bool>(),
        wrap in any::<bool>(),
    ) {
        let scheme = if dense { Scheme::Dense } else { Scheme::Classic };
        filled(DimsOptions::new([50.0], r).seed(seed).scheme(scheme).wrap(wrap));
        filled(DimsOptions::new([40.0, 30.0], r).seed(seed).scheme(scheme).wrap(wrap));
        filled(DimsOptions::new([8.0, 16.0, 6.0, 12.0], r).seed(seed).scheme(scheme).wrap(wrap && r <= 1.5));
    }
}

/// `nearest` in 3-D against brute force: queries in the box, off it, on the torus (modulo the
/// periods, the shortest way round), in a full set and a sparse one (where the shells find
/// nothing and every point is read), ties to the lower index.
#[test]
fn nearest_in_3d_agrees_with_brute_force() {
    let mut rng = common::TestRng(21);
    for (wrap, full) in [(false, true), (true, true), (false, false), (true, false)] {
        let mut s = DimsOptions::new([30.0, 20.0, 16.0], 2.0)
            .seed(3)
            .wrap(wrap)
            .build()
            .unwrap();
        if full {
            s.fill();
        } else {
            for _ in 0..5 {
                let _ = s.add_seed([rng.unit() * 30.0, rng.unit() * 20.0, rng.unit() * 16.0], 0);
            }
        }
        let e = s.extent();
        let pos = s.positions_d().to_vec();
        for _ in 0..400 {
            let q: [f64; 3] = std::array::from_fn(|k| (rng.unit() * 1.6 - 0.3) * e[k]);
            let d2 = |p: &[f64; 3]| -> f64 {
                (0..3)
                    .map(|k| {
                        let d = (p[k] - q[k]).abs();
                        let d = if wrap {
                            (d % e[k]).min(e[k] - d % e[k])
                        } else {
                            d
                        };
                        d * d
                    })
                    .sum()
            };
            let want =
                (0..pos.len()).min_by(|&a, &b| d2(&pos[a]).total_cmp(&d2(&pos[b])).then(a.cmp(&b)));
            let got = s.nearest(q).map(|i| i as usize);
            let (w, g) = (want.unwrap(), got.unwrap());
            assert!(
                g == w || (d2(&pos[g]) - d2(&pos[w])).abs() < 1e-9,
                "{q:?}: {got:?}, brute force {want:?} (wrap {wrap}, full {full})"
            );
        }
        assert_eq!(s.nearest([f64::INFINITY, 1.0, 1.0]), None);
    }
    let empty = DimsOptions::new([5.0; 3], 1.0).build().unwrap();
    assert_eq!(empty.nearest([1.0; 3]), None);
}

/// Every radius the checks accept, from `MIN_RADIUS` to `MAX_RADIUS`: no pair closer than `r`,
/// and the fill ends, within the memory taken at the build (was: the fast test in `f32`
/// lengths, whose `r²` left `f32`'s range under 1e-19 and past 1.8e19; a fill of 1e-30 never
/// ended, holding millions of points a box of 1,700 could hold, and 1e-22 left 230 pairs
/// closer than `r`). And a box past what a `usize` counts is a clean answer, not an overflow.
#[test]
fn every_radius_in_range_keeps_the_distance_and_ends_from_min_to_max_radius() {
    for r in [
        poisson_tree::MIN_RADIUS,
        1e-30,
        1e-22,
        1e-19,
        2e19,
        1e20,
        poisson_tree::MAX_RADIUS,
    ] {
        for d in [1usize, 3] {
            if d == 1 {
                let mut s = DimsOptions::new([10.0 * r], r).seed(1).build().unwrap();
                let built = s.memory_bytes();
                assert!(
                    s.step_points(1000) < 1000,
                    "1-D, r = {r}: not done after 1000 points"
                );
                assert!(s.is_done() && s.memory_bytes() == built, "1-D, r = {r}");
                validate_dims(&s);
            } else {
                let mut s = DimsOptions::new([10.0 * r; 3], r).seed(1).build().unwrap();
                let built = s.memory_bytes();
                assert!(
                    s.step_points(5000) < 5000,
                    "3-D, r = {r}: not done after 5000 points"
                );
                assert!(s.is_done() && s.memory_bytes() == built, "3-D, r = {r}");
                assert!(s.len() > 400, "3-D, r = {r}: {} points", s.len());
                validate_dims(&s);
            }
        }
    }
    // 1.8e9 cells of 29 bytes' worth: refused as out of memory, not an overflow (a debug
    // build, `make test-native`'s, panicked at the count of points).
    let huge = DimsOptions::new([7e102; 3], 1e100).max_cells(poisson_tree::CELL_LIMIT);
    assert!(matches!(huge.build(), Err(Error::OutOfMemory(_))));
}
