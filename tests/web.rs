//! wasm-bindgen tests, run in node: the raw binding (`src/wasm.rs`) that the JS `Sampler`
//! (`js/sampler.js`) drives, and the determinism hashes against the native build.
//! What the JS module adds (argument checks, views, messages) is tested from JS in
//! `tests/node/`.
#![cfg(target_arch = "wasm32")]
mod common;

use poisson_tree::wasm::JsSampler as Raw;
use poisson_tree::wasm::state::State;
use wasm_bindgen_test::wasm_bindgen_test;

const CLASSIC: u32 = 0;
const DENSE: u32 = 1;

fn raw(w: f64, h: f64, r: f64, seed: u64, scheme: u32) -> Box<Raw> {
    made(w, h, r, seed, scheme, 0)
}

/// What `pt_create` made, owned here (dropped as `pt_free` would).
fn made(w: f64, h: f64, r: f64, seed: u64, scheme: u32, non_crossing: u32) -> Box<Raw> {
    made_with(w, h, r, 30, seed, scheme, non_crossing)
}

fn made_with(
    w: f64,
    h: f64,
    r: f64,
    tries: u32,
    seed: u64,
    scheme: u32,
    non_crossing: u32,
) -> Box<Raw> {
    assert_eq!(Raw::check(w, h, r, tries, false, false), 0);
    let s = poisson_tree::wasm::pt_create(w, h, tries, seed, scheme, non_crossing, 0, 0, r, 0.0);
    assert!(!s.is_null(), "a small sampler fits");
    // SAFETY: a live sampler from pt_create, owned by nobody else.
    unsafe { Box::from_raw(s) }
}

/// The state block, copied (`state()` returns its address in this same memory).
fn state(s: &mut Raw) -> State {
    let at = s.state();
    // SAFETY: `state()` returns the address of the live `State` inside `s`.
    unsafe { core::ptr::read(at as *const State) }
}

/// A copy of `n` values of `T` at `at` in wasm memory.
fn read<T: Copy>(at: f64, n: f64) -> Vec<T> {
    // SAFETY: the addresses and lengths come from the state block of a live sampler.
    unsafe { core::slice::from_raw_parts(at as usize as *const T, n as usize) }.to_vec()
}

fn snapshot(s: &mut Raw) -> (Vec<f64>, Vec<u32>, Vec<u32>) {
    let st = state(s);
    (
        read(st.positions_at, 2.0 * st.length),
        read(st.parents_at, st.length),
        read(st.groups_at, st.length),
    )
}

#[wasm_bindgen_test]
fn constructs_steps_and_fills() {
    let mut s = raw(200.0, 150.0, 5.0, 1, CLASSIC);
    let st = state(&mut s);
    assert_eq!(
        (st.width, st.height, st.radius, st.tries),
        (200.0, 150.0, 5.0, 30.0)
    );
    assert_eq!(s.step(), 1);
    assert_eq!(
        [state(&mut s).length, state(&mut s).last_index],
        [1.0, 0.0],
        "one point, the last index 0"
    );
    let n = s.fill();
    let st = state(&mut s);
    assert_eq!(st.length, f64::from(n + 1));
    assert_eq!(st.is_done, 1.0, "done");
    assert_eq!(s.step(), 0);
    assert_eq!(state(&mut s).last_index, -1.0);
    assert_eq!(
        st.iterations,
        2.0 * st.length,
        "2N iterations with the automatic seed"
    );
}

#[wasm_bindgen_test]
fn arrays_hold_a_valid_forest() {
    let mut s = raw(200.0, 150.0, 5.0, 2, DENSE);
    s.fill();
    let (pos, par, _) = snapshot(&mut s);
    assert_eq!(par[0], u32::MAX);
    for i in 1..par.len() {
        let p = par[i] as usize;
        assert!(p < i);
        let d = (pos[2 * i] - pos[2 * p]).hypot(pos[2 * i + 1] - pos[2 * p + 1]);
        assert!((5.0..10.0).contains(&d));
    }
    assert_eq!(state(&mut s).active_length, 0.0, "nothing active");
}

#[wasm_bindgen_test]
fn seeds_and_groups() {
    let mut s = raw(200.0, 150.0, 5.0, 1, CLASSIC);
    assert_eq!(s.add_seed(50.0, 50.0, 0.0, 3, poisson_tree::NO_PARENT), 0.0);
    assert_eq!(
        s.add_seed(51.0, 50.0, 0.0, 3, poisson_tree::NO_PARENT),
        -2.0,
        "too close to point 0"
    );
    assert_eq!(
        s.add_seed(f64::NAN, 5.0, 0.0, 0, poisson_tree::NO_PARENT),
        -1.0,
        "out of bounds"
    );
    assert_eq!(
        s.add_seed(150.0, 100.0, 0.0, 7, poisson_tree::NO_PARENT),
        1.0
    );
    s.fill();
    let (_, _, groups) = snapshot(&mut s);
    assert!(groups.iter().all(|&g| g == 3 || g == 7));
    assert!(groups.iter().filter(|&&g| g == 7).count() > 50);
}

#[wasm_bindgen_test]
fn trace_reports_candidates() {
    let mut s = raw(200.0, 150.0, 5.0, 1, CLASSIC);
    s.add_seed(100.0, 75.0, 0.0, 0, poisson_tree::NO_PARENT);
    s.set_tracing(true);
    assert_eq!(s.step(), 1);
    let st = state(&mut s);
    assert_eq!(
        (st.trace_active, st.tracing),
        (0.0, 1.0),
        "active point 0, tracing on"
    );
    let t: Vec<f64> = read(st.trace_at, st.trace_length);
    assert_eq!(t.len() % 4, 0);
    assert_eq!(t[t.len() - 2], 0.0, "last candidate accepted");
    let (pos, _, _) = snapshot(&mut s);
    assert_eq!((t[t.len() - 4], t[t.len() - 3]), (pos[2], pos[3]));
}

#[wasm_bindgen_test]
fn check_gives_each_error_its_code() {
    assert_eq!(Raw::check(f64::NAN, 1.0, 1.0, 30, false, false), 1);
    assert_eq!(Raw::check(1.0, 0.0, 1.0, 30, false, false), 2);
    assert_eq!(Raw::check(1.0, 1.0, 1e300, 30, false, false), 3);
    assert_eq!(Raw::check(1.0, 1.0, 1.0, 0, false, false), 4);
    assert_eq!(Raw::check(7680.0, 4320.0, 2.0, 30, false, false), 5);
    assert_eq!(Raw::check(10.0, 40.0, 3.0, 30, true, false), 6);
    assert_eq!(Raw::check(10.0, 40.0, 3.0, 30, false, false), 0);
    assert_eq!(Raw::check(3840.0, 2160.0, 2.0, 30, false, false), 0);
    // maximal: fine on a box and on a torus (was 13 there); 13 is for a build without it, which
    // this one is not (the node tests meet it in poisson-tree, built without).
    assert_eq!(Raw::check(100.0, 100.0, 2.0, 30, false, true), 0);
    assert_eq!(Raw::check(100.0, 100.0, 2.0, 30, true, true), 0);
}

/// A maximal set in wasm (`pt_create`'s `maximal`, the pass in the step) is the native one.
#[wasm_bindgen_test]
fn a_maximal_set_in_wasm_equals_the_native_one() {
    let (w, h, r, seed) = common::GOLDEN_MAXIMAL;
    for (scheme, want) in [
        (CLASSIC, common::GOLDEN_MAXIMAL_HASH[0]),
        (DENSE, common::GOLDEN_MAXIMAL_HASH[1]),
    ] {
        let s = poisson_tree::wasm::pt_create(w, h, 30, seed, scheme, 0, 0, 1, r, 0.0);
        assert!(!s.is_null());
        // SAFETY: a live sampler from pt_create, owned by nobody else.
        let mut s = unsafe { Box::from_raw(s) };
        s.fill();
        let st = state(&mut s);
        assert_eq!(st.maximal, 1.0);
        let (p, q, g) = snapshot(&mut s);
        assert_eq!(common::hash(&p, &q, &g), want);
    }
}

#[wasm_bindgen_test]
fn nearest_tiles_form_the_voronoi_map() {
    let mut s = raw(90.0, 60.0, 10.0, 3, CLASSIC);
    s.fill();
    let (pos, _, _) = snapshot(&mut s);
    // The 9 x 6 map in four tiles: 4 and 5 pixels wide, 2 and 4 rows.
    let mut map = [u32::MAX; 54];
    for (i0, w) in [(0, 4), (4, 5)] {
        for (j0, h) in [(0, 2), (2, 4)] {
            let tile: Vec<u32> = read(s.nearest_tile(i0, j0, w, h, 9, 6) as f64, f64::from(w * h));
            for (k, &q) in tile.iter().enumerate() {
                let (i, j) = (i0 + k as u32 % w, j0 + k as u32 / w);
                map[(9 * j + i) as usize] = q;
            }
        }
    }
    for (k, &q) in map.iter().enumerate() {
        let (x, y) = ((k % 9) as f64 * 10.0 + 5.0, (k / 9) as f64 * 10.0 + 5.0);
        let d2 = |p: usize| (pos[2 * p] - x).powi(2) + (pos[2 * p + 1] - y).powi(2);
        let best = (0..pos.len() / 2).map(d2).fold(f64::INFINITY, f64::min);
        assert_eq!(d2(q as usize), best, "pixel {k}");
    }
    // A tile never computes more than TILE pixels, or past the raster, whatever it is asked.
    let tile = poisson_tree::wasm::state::TILE;
    let _ = s.nearest_tile(0, 0, tile + 100, 3, tile + 100, 3);
    assert!(s.row_capacity() <= tile as usize);
    let _ = s.nearest_tile(5, 5, 10, 10, 6, 6);
    assert!(s.row_capacity() <= tile as usize);
    // A tile of no pixels, the wrapper's last call of a map, frees the buffer.
    assert_ne!(s.nearest_tile(0, 0, 0, 0, 9, 6), 0);
    assert_eq!(s.row_capacity(), 0);
}

#[wasm_bindgen_test]
fn determinism_hash_of_dense_with_few_tries_equals_the_native_one() {
    let (w, h, r, seed, k) = common::GOLDEN_FEW_TRIES;
    let mut s = made_with(w, h, r, k, seed, DENSE, 0);
    s.fill();
    let (p, q, g) = snapshot(&mut s);
    assert_eq!(common::hash(&p, &q, &g), common::GOLDEN_FEW_TRIES_HASH);
}

#[wasm_bindgen_test]
fn determinism_hash_equals_the_native_one() {
    let (w, h, r, seed) = common::GOLDEN;
    let mut s = raw(w, h, r, seed, CLASSIC);
    assert!(s.add_seed(w / 2.0, h / 2.0, 0.0, 4, poisson_tree::NO_PARENT) >= 0.0);
    s.fill();
    let mut d = raw(w, h, r, seed, DENSE);
    d.fill();
    let digest = |s: &mut Raw| {
        let (p, q, g) = snapshot(s);
        common::hash(&p, &q, &g)
    };
    assert_eq!(
        digest(&mut s) ^ digest(&mut d).rotate_left(1),
        common::GOLDEN_HASH
    );
}

#[wasm_bindgen_test]
fn determinism_hash_of_a_large_grid_equals_the_native_one() {
    let (w, h, r, seed, n) = common::GOLDEN_LARGE;
    let mut s = raw(w, h, r, seed, CLASSIC);
    assert_eq!(s.step_points(n), n);
    let (p, q, g) = snapshot(&mut s);
    assert_eq!(common::hash(&p, &q, &g), common::GOLDEN_LARGE_HASH);
}

#[wasm_bindgen_test]
fn determinism_hash_of_the_non_crossing_path_equals_the_native_one() {
    let (w, h, r, seed) = common::GOLDEN_NON_CROSSING;
    assert_eq!(Raw::check(w, h, r, 30, false, false), 0);
    let mut s = made(w, h, r, seed, CLASSIC, 1);
    for (x, y, g) in common::GOLDEN_NON_CROSSING_SEEDS {
        assert!(s.add_seed(x, y, 0.0, g, poisson_tree::NO_PARENT) >= 0.0);
    }
    s.fill();
    let (p, q, g) = snapshot(&mut s);
    assert_eq!(common::hash(&p, &q, &g), common::GOLDEN_NON_CROSSING_HASH);
}

/// A torus in wasm is the same torus as natively: the same points for the same seed.
#[wasm_bindgen_test]
fn a_wrapped_set_in_wasm_equals_the_native_one_and_tiles() {
    assert_eq!(Raw::check(123.4, 77.7, 2.9, 30, true, false), 0);
    let s = poisson_tree::wasm::pt_create(123.4, 77.7, 30, 11, DENSE, 0, 1, 0, 2.9, 0.0);
    assert!(!s.is_null());
    // SAFETY: a live sampler from pt_create, owned by nobody else.
    let mut s = unsafe { Box::from_raw(s) };
    s.fill();
    let (pos, parents, groups) = snapshot(&mut s);
    let mut native = poisson_tree::Options::new(123.4, 77.7, 2.9)
        .seed(11)
        .scheme(poisson_tree::Scheme::Dense)
        .wrap(true)
        .build()
        .unwrap();
    native.fill();
    common::validate(&native);
    assert_eq!(
        common::hash(&pos, &parents, &groups),
        common::hash(native.positions(), native.parents(), native.groups())
    );
}

/// A variable radius in wasm (a raster written into `pt_buffer`, taken by `pt_create_raster`)
/// gives the native set, radii included, on the box and on the torus, in both schemes, and
/// made maximal.
#[wasm_bindgen_test]
fn a_variable_radius_set_in_wasm_equals_the_native_one() {
    use poisson_tree::wasm::{pt_buffer, pt_check_raster, pt_create_raster};
    let (w, h, seed) = common::GOLDEN_VARIABLE;
    let (cols, rows, data) = common::golden_raster();
    let n = data.len() as u32;
    let m = common::GOLDEN_VARIABLE_MAXIMAL_HASH;
    for (scheme, wrap, maximal, want) in [
        (0, 0, 0, common::GOLDEN_VARIABLE_HASH),
        (0, 1, 0, common::GOLDEN_VARIABLE_WRAP_HASH),
        (1, 0, 0, common::GOLDEN_VARIABLE_DENSE_HASH[0]),
        (1, 1, 0, common::GOLDEN_VARIABLE_DENSE_HASH[1]),
        (0, 0, 1, m[0]),
        (0, 1, 1, m[1]),
        (1, 0, 1, m[2]),
        (1, 1, 1, m[3]),
    ] {
        let buf = pt_buffer(n);
        assert!(!buf.is_null());
        // SAFETY: `buf` holds n floats from pt_buffer.
        unsafe { core::slice::from_raw_parts_mut(buf, n as usize) }.copy_from_slice(&data);
        // SAFETY: as above, not yet given away.
        assert_eq!(
            unsafe { pt_check_raster(w, h, 30, cols as u32, rows as u32, buf, n, wrap) },
            0
        );
        // SAFETY: pt_create_raster takes the buffer.
        let s = unsafe {
            pt_create_raster(
                w,
                h,
                30,
                seed,
                scheme,
                0,
                wrap,
                maximal,
                cols as u32,
                rows as u32,
                buf,
                n,
            )
        };
        assert!(!s.is_null());
        // SAFETY: a live sampler, owned by nobody else.
        let mut s = unsafe { Box::from_raw(s) };
        s.fill();
        let (p, q, g) = snapshot(&mut s);
        let st = state(&mut s);
        let radii: Vec<f64> = read(st.radii_at, st.length);
        assert_eq!(st.wrap, f64::from(wrap));
        assert_eq!(st.dense, f64::from(scheme));
        assert_eq!(st.maximal, f64::from(maximal));
        assert_eq!(
            common::hash(&p, &q, &g) ^ common::hash(&radii, &[], &[]).rotate_left(7),
            want
        );
    }
    // A torus narrower than 4 r_max is code 6, though 4 r_min fits.
    let small = pt_buffer(2);
    // SAFETY: as above.
    unsafe { core::slice::from_raw_parts_mut(small, 2) }.copy_from_slice(&[2.0, 4.0]);
    // SAFETY: as above; then freed below.
    assert_eq!(
        unsafe { pt_check_raster(12.0, 12.0, 30, 2, 1, small, 2, 1) },
        6
    );
    assert_eq!(
        unsafe { pt_check_raster(16.0, 16.0, 30, 2, 1, small, 2, 1) },
        0
    );
    unsafe { poisson_tree::wasm::pt_buffer_free(small, 2) };
    // A bad raster is code 9, and the buffer goes back.
    let bad = pt_buffer(2);
    // SAFETY: as above.
    unsafe { core::slice::from_raw_parts_mut(bad, 2) }.copy_from_slice(&[1.0, f32::NAN]);
    // SAFETY: as above; then freed, not given to pt_create_raster.
    assert_eq!(unsafe { pt_check_raster(w, h, 30, 2, 1, bad, 2, 0) }, 9);
    unsafe { poisson_tree::wasm::pt_buffer_free(bad, 2) };
}

/// A box in 3-D, through the crate's Rust API compiled to wasm32: the same points as natively.
#[wasm_bindgen_test]
fn a_3d_set_in_wasm_equals_the_native_one() {
    use poisson_tree::{DimsOptions, Scheme};
    let (e, r, seed) = common::GOLDEN_3D;
    let digest = |scheme| {
        let mut s = DimsOptions::new(e, r)
            .seed(seed)
            .scheme(scheme)
            .build()
            .unwrap();
        s.fill();
        common::hash(s.positions(), s.parents(), s.groups())
    };
    assert_eq!(
        digest(Scheme::Classic) ^ digest(Scheme::Dense).rotate_left(1),
        common::GOLDEN_3D_HASH
    );
}

#[wasm_bindgen_test]
fn a_3d_field_in_wasm_equals_the_native_one() {
    assert_eq!(
        common::golden_3d_field_digest(),
        common::GOLDEN_3D_FIELD_HASH
    );
}
