//! wasm-bindgen tests, run in node: the exported `Sampler` exactly as JavaScript sees it.
#![cfg(target_arch = "wasm32")]
mod common;

use js_sys::{Array, BigInt, Error, Object, Reflect};
use poisson_tree::wasm::{JsSampler as Sampler, StepKind};
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::wasm_bindgen_test;

fn opts(pairs: &[(&str, JsValue)]) -> JsValue {
    let o = Object::new();
    for (k, v) in pairs {
        Reflect::set(&o, &JsValue::from_str(k), v).unwrap();
    }
    o.into()
}

fn base(extra: &[(&str, JsValue)]) -> JsValue {
    let mut all = vec![
        ("width", 200.0.into()),
        ("height", 150.0.into()),
        ("radius", 5.0.into()),
        ("seed", 1.0.into()),
    ];
    all.extend(extra.iter().cloned());
    opts(&all)
}

/// The thrown value: a real `Error` whose message names `needle`.
fn throws<T>(r: Result<T, wasm_bindgen::JsError>, needle: &str) {
    let e: JsValue = match r {
        Ok(_) => panic!("expected an Error naming {needle}"),
        Err(e) => e.into(),
    };
    assert!(e.is_instance_of::<Error>(), "not an Error");
    let msg: String = e.unchecked_into::<Error>().message().into();
    assert!(
        msg.contains(needle),
        "message {msg:?} does not name {needle}"
    );
}

fn get(v: &JsValue, k: &str) -> JsValue {
    Reflect::get(v, &JsValue::from_str(k)).unwrap()
}

#[wasm_bindgen_test]
fn constructs_steps_and_fills() {
    let mut s = Sampler::new(base(&[])).unwrap();
    assert_eq!(
        (s.width(), s.height(), s.radius(), s.tries()),
        (200.0, 150.0, 5.0, 30)
    );
    assert_eq!(s.step(), StepKind::Accepted);
    assert_eq!(s.last_index(), 0);
    assert_eq!(s.length(), 1);
    let n = s.fill();
    assert_eq!(s.length(), n + 1);
    assert!(s.is_done());
    assert_eq!(s.step(), StepKind::Done);
    assert_eq!(s.last_index(), -1);
    assert_eq!(s.iterations() as u32, 2 * s.length());
}

#[wasm_bindgen_test]
fn views_match_the_state_and_are_rebuilt_after_growth() {
    let mut s = Sampler::new(base(&[])).unwrap();
    s.step_points(JsValue::from(10)).unwrap();
    let early = s.positions();
    assert_eq!(early.length(), 20);
    s.fill();
    let (pos, par, grp) = (s.positions(), s.parents(), s.groups());
    let n = s.length();
    assert_eq!((pos.length(), par.length(), grp.length()), (2 * n, n, n));
    assert_eq!(par.get_index(0), -1);
    for i in 1..n {
        let p = par.get_index(i);
        assert!(p >= 0 && (p as u32) < i);
        let (dx, dy) = (
            pos.get_index(2 * i) - pos.get_index(2 * p as u32),
            pos.get_index(2 * i + 1) - pos.get_index(2 * p as u32 + 1),
        );
        let d = dx.hypot(dy);
        assert!((5.0..10.0).contains(&d));
    }
    assert_eq!(s.active().length(), 0);
    // A fresh read sees every point, whatever happened to the memory since the first view.
    assert_eq!(s.positions().length(), 2 * n);
}

#[wasm_bindgen_test]
fn seeds_and_groups() {
    let mut s = Sampler::new(base(&[])).unwrap();
    let placed = s.add_seed(50.0.into(), 50.0.into(), 3.into()).unwrap();
    assert_eq!(get(&placed, "placed"), JsValue::TRUE);
    assert_eq!(get(&placed, "index"), JsValue::from(0));
    let close = s.add_seed(51.0.into(), 50.0.into(), 3.into()).unwrap();
    assert_eq!(get(&close, "reason"), JsValue::from_str("tooClose"));
    assert_eq!(get(&close, "conflict"), JsValue::from(0));
    let out = s
        .add_seed(f64::NAN.into(), 5.0.into(), JsValue::UNDEFINED)
        .unwrap();
    assert_eq!(get(&out, "reason"), JsValue::from_str("outOfBounds"));
    s.add_seed(150.0.into(), 100.0.into(), 7.into()).unwrap();
    s.fill();
    let groups = s.groups().to_vec();
    assert!(groups.iter().all(|&g| g == 3 || g == 7));
    assert!(groups.iter().filter(|&&g| g == 7).count() > 50);
}

#[wasm_bindgen_test]
fn trace_reports_candidates() {
    let mut s = Sampler::new(base(&[])).unwrap();
    s.add_seed(100.0.into(), 75.0.into(), JsValue::UNDEFINED)
        .unwrap();
    s.set_tracing(JsValue::TRUE).unwrap();
    assert_eq!(s.step(), StepKind::Accepted);
    assert_eq!(s.trace_active(), 0);
    let t = s.trace_candidates().to_vec();
    assert_eq!(t.len() % 4, 0);
    assert_eq!(t[t.len() - 2], 0.0, "last candidate accepted");
    let (x, y) = (t[t.len() - 4], t[t.len() - 3]);
    let p = s.positions();
    assert_eq!((x, y), (p.get_index(2), p.get_index(3)));
}

#[wasm_bindgen_test]
fn bad_options_throw_errors_naming_them() {
    throws(Sampler::new(JsValue::UNDEFINED), "options");
    throws(Sampler::new(JsValue::from(5)), "options");
    for (k, v) in [
        ("width", JsValue::from(f64::NAN)),
        ("width", JsValue::from(0)),
        ("width", JsValue::from(-1)),
        ("width", JsValue::from_str("100")),
        ("width", JsValue::NULL),
        ("height", JsValue::from(f64::INFINITY)),
        ("height", BigInt::from(5).into()),
        ("radius", JsValue::from(-0.0)),
        ("radius", JsValue::UNDEFINED),
        ("radius", Object::new().into()),
        ("tries", JsValue::from(0)),
        ("tries", JsValue::from(2.5)),
        ("tries", JsValue::from(1e300)),
        ("tries", JsValue::from_str("30")),
        ("seed", JsValue::from(-1)),
        ("seed", JsValue::from(1.5)),
        ("seed", JsValue::from_str("1")),
        ("seed", BigInt::from(-1).into()),
        ("scheme", JsValue::from_str("fast")),
        ("nonCrossing", JsValue::from(1)),
    ] {
        throws(Sampler::new(base(&[(k, v)])), k);
    }
    throws(
        Sampler::new(opts(&[
            ("width", 1e6.into()),
            ("height", 1e6.into()),
            ("radius", 0.01.into()),
        ])),
        "radius too small",
    );
    assert!(Sampler::new(base(&[("seed", BigInt::from(u64::MAX).into())])).is_ok());
}

#[wasm_bindgen_test]
fn bad_arguments_throw_and_leave_the_sampler_usable() {
    let mut s = Sampler::new(base(&[])).unwrap();
    for v in [
        JsValue::from(f64::NAN),
        JsValue::from(-1),
        JsValue::from(1.5),
        JsValue::from_str("3"),
        JsValue::NULL,
        BigInt::from(3).into(),
    ] {
        throws(s.step_points(v.clone()), "n");
        throws(s.step_iterations(v.clone()), "n");
    }
    throws(
        s.add_seed(JsValue::from_str("1"), 1.0.into(), JsValue::UNDEFINED),
        "x",
    );
    throws(
        s.add_seed(1.0.into(), JsValue::NULL, JsValue::UNDEFINED),
        "y",
    );
    throws(s.add_seed(1.0.into(), 1.0.into(), (-1).into()), "group");
    throws(s.set_tracing(JsValue::from(1)), "on");
    throws(s.nearest(Array::new().into(), 1.0.into()), "x");
    assert_eq!(s.length(), 0, "rejected calls changed nothing");
    assert_eq!(
        s.step_points(JsValue::from(f64::INFINITY)).unwrap() + 1,
        s.length() + 1
    );
    assert!(s.is_done());
}

#[wasm_bindgen_test]
fn determinism_hash_equals_the_native_one() {
    let (w, h, r, seed) = common::GOLDEN;
    let make = |scheme: &str| {
        Sampler::new(opts(&[
            ("width", w.into()),
            ("height", h.into()),
            ("radius", r.into()),
            ("seed", BigInt::from(seed).into()),
            ("scheme", scheme.into()),
        ]))
        .unwrap()
    };
    let digest = |s: &Sampler| snapshot_hash(s);
    let mut s = make("classic");
    s.add_seed((w / 2.0).into(), (h / 2.0).into(), 4.into())
        .unwrap();
    s.fill();
    let mut d = make("dense");
    d.fill();
    assert_eq!(digest(&s) ^ digest(&d).rotate_left(1), common::GOLDEN_HASH);
}

#[wasm_bindgen_test]
fn determinism_hash_of_a_large_grid_equals_the_native_one() {
    let (w, h, r, seed, n) = common::GOLDEN_LARGE;
    let mut s = Sampler::new(opts(&[
        ("width", w.into()),
        ("height", h.into()),
        ("radius", r.into()),
        ("seed", BigInt::from(seed).into()),
    ]))
    .unwrap();
    assert_eq!(s.step_points(n.into()).unwrap(), n);
    assert_eq!(snapshot_hash(&s), common::GOLDEN_LARGE_HASH);
}

/// The state's hash. The Rust buffers are allocated before each view is made: `to_vec()` on a
/// view allocates after it, and when that grows wasm memory the view is detached (the rule
/// the typed-array getters document; this test first tripped on it with 20,000 points).
fn snapshot_hash(s: &Sampler) -> u64 {
    let n = s.length() as usize;
    let (mut pos, mut par, mut grp) = (vec![0.0; 2 * n], vec![0i32; n], vec![0u32; n]);
    s.positions().copy_to(&mut pos);
    s.parents().copy_to(&mut par);
    s.groups().copy_to(&mut grp);
    let par: Vec<u32> = par.into_iter().map(|p| p as u32).collect();
    common::hash(&pos, &par, &grp)
}
