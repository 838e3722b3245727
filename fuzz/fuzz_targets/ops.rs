//! Arbitrary sequences of operations on the core: construct (raw floats, or values mapped into
//! sane ranges so most runs get past validation), add seeds anywhere (NaN and infinities too),
//! step by arbitrary counts, fill, reset. After every operation the shared `validate()` holds;
//! construction either succeeds or returns an error. With `radii`, the same on a variable-radius
//! sampler (a 3 × 2 raster of radii from r to 4r; `validate_variable`, the pair rule). With
//! `depth`, the same in a 3-D box (`validate_dims`: the same invariants in any dimension), and with
//! both, a radius field in the box (`validate_dims_variable`). A crash
//! becomes a named regression test in tests/native/regressions.rs.
#![no_main]

use arbitrary::Arbitrary;
use libfuzzer_sys::fuzz_target;
use poisson_tree::{DimsOptions, Options, Raster, Scheme};

#[path = "../../tests/common/mod.rs"]
mod common;

#[derive(Arbitrary, Debug)]
enum Dims {
    /// Any floats at all: validation must sort them out.
    Raw { w: f64, h: f64, r: f64, tries: u32 },
    /// Mapped into ranges that build, so the step itself gets exercised.
    Sane { w: u16, h: u16, r: u8, tries: u8 },
}

#[derive(Arbitrary, Debug)]
enum Op {
    Seed { x: f64, y: f64, group: u32 },
    SeedInside { fx: u16, fy: u16, group: u8 },
    Step(u8),
    StepPoints(u16),
    StepIterations(u16),
    Fill,
    Reset,
}

#[derive(Arbitrary, Debug)]
struct Input {
    dims: Dims,
    seed: u64,
    dense: bool,
    non_crossing: bool,
    wrap: bool,
    /// The gap-filling pass (not with wrap: that is an error, which the build also exercises).
    maximal: bool,
    /// A variable radius: six radii from r to 4r (of the other settings, `wrap` and `dense`
    /// apply).
    radii: Option<[u8; 6]>,
    /// A box in 3-D of this depth (of the other settings, `wrap` and `dense` apply): raw
    /// floats, or `1 + depth % 60` with the sane sizes.
    depth: Option<f64>,
    ops: Vec<Op>,
}

/// The operations on a built sampler `$s` in a 3-D box `$w × $h × $d` (one radius or a field:
/// the same methods), with `$validate` after each.
macro_rules! run_box {
    ($s:ident, $ops:expr, $w:expr, $h:expr, $d:expr, $validate:path) => {{
        let (w, h, d) = ($w, $h, $d);
        for op in $ops.into_iter().take(64) {
            match op {
                Op::Seed { x, y, group } => {
                    let before = $s.len();
                    if $s.add_seed([x, y, x - y], group).is_err() {
                        assert_eq!($s.len(), before, "a refused seed changed the set");
                    }
                }
                Op::SeedInside { fx, fy, group } => {
                    let f = |v: u16, side: f64| f64::from(v) / 65536.0 * side;
                    let _ = $s.add_seed([f(fx, w), f(fy, h), f(fx ^ fy, d)], u32::from(group));
                }
                Op::Step(n) => {
                    for _ in 0..n {
                        $s.step();
                    }
                }
                Op::StepPoints(n) | Op::StepIterations(n) => {
                    $s.step_points(u32::from(n));
                }
                Op::Fill => {
                    $s.fill();
                    assert!($s.is_done());
                }
                Op::Reset => {
                    $s.reset();
                    assert!($s.is_empty());
                }
            }
            $validate(&$s);
        }
    }};
}

/// The operations on a built sampler `$s` (fixed or variable radius: the same methods), with
/// `$validate` after each.
macro_rules! run {
    ($s:ident, $ops:expr, $w:expr, $h:expr, $validate:path) => {{
        let (w, h) = ($w, $h);
    // Keep each run short: fill only small grids (a saturated large grid is not a bug, just slow).
    let (cols, rows) = $s.grid_size();
    let small = cols * rows <= 40_000;
    for op in $ops.into_iter().take(64) {
        // Raw sizes can admit a million cells; past 10 k points only seeds and resets run, so
        // one input cannot spend seconds in validate().
        let big = $s.len() > 10_000;
        match op {
            Op::Seed { x, y, group } => {
                let before = $s.len();
                match $s.add_seed(x, y, group) {
                    Ok(i) => assert_eq!(i as usize, before),
                    Err(_) => assert_eq!($s.len(), before, "a refused seed changed the set"),
                }
            }
            Op::SeedInside { fx, fy, group } => {
                let (x, y) = (f64::from(fx) / 65536.0 * w, f64::from(fy) / 65536.0 * h);
                let _ = $s.add_seed(x, y, u32::from(group));
            }
            Op::Step(n) if !big => {
                for _ in 0..n {
                    $s.step();
                }
            }
            Op::StepPoints(n) if !big => {
                $s.step_points(u32::from(n));
            }
            Op::StepIterations(n) if !big => {
                $s.step_iterations(u32::from(n));
            }
            Op::Fill if small => {
                $s.fill();
                assert!($s.is_done());
            }
            Op::Fill if !big => {
                $s.step_points(2000);
            }
            Op::Step(_) | Op::StepPoints(_) | Op::StepIterations(_) | Op::Fill => {}
            Op::Reset => {
                $s.reset();
                assert!($s.is_empty());
            }
        }
        $validate(&$s);
    }
    }};
}

fuzz_target!(|input: Input| {
    let (w, h, r, tries) = match input.dims {
        Dims::Raw { w, h, r, tries } => (w, h, r, tries),
        Dims::Sane { w, h, r, tries } => (
            1.0 + f64::from(w % 120),
            1.0 + f64::from(h % 120),
            // Small grids (under 13 k cells) keep validate() after every op cheap: the first
            // 30-minute run (65,567 execs, 36/s) spent its time there, and its only findings
            // were two 19 s "slow units" that were validate() over 100 k points, not the
            // sampler (tests/native/regressions.rs).
            1.5 + f64::from(r) / 8.0,
            1 + u32::from(tries % 60),
        ),
    };
    // Valid grids of millions of cells cost an allocation of up to 160 MiB per input (slow under
    // ASan) and exercise no other code than small ones; the refusal past MAX_CELLS still runs.
    let cell = r / std::f64::consts::SQRT_2;
    let cells = (w / cell).ceil() * (h / cell).ceil();
    if cells > 1e6 && cells <= poisson_tree::MAX_CELLS as f64 {
        return;
    }
    let scheme = if input.dense { Scheme::Dense } else { Scheme::Classic };
    if let Some(d) = input.depth {
        let d = match input.dims {
            Dims::Raw { .. } => d,
            Dims::Sane { .. } => 1.0 + d.abs() % 60.0,
        };
        // As in the plane: no allocation of millions of cells for one input.
        let cell = r / 3f64.sqrt();
        if (w / cell).ceil() * (h / cell).ceil() * (d / cell).ceil() > 2e5 {
            return;
        }
        let o = DimsOptions::new([w, h, d], r).tries(tries).seed(input.seed).scheme(scheme).wrap(input.wrap);
        if let Some(radii) = input.radii {
            // A field of six radii from r to 4r, by the sixth of the box (x in thirds, z in halves).
            let radii = radii.map(|v| r * (1.0 + 3.0 * f64::from(v) / 255.0));
            let field = move |p: [f64; 3]| {
                let i = ((p[0] / w * 3.0) as usize).min(2) + 3 * ((p[2] / d * 2.0) as usize).min(1);
                radii[i]
            };
            let Ok(mut s) = o.variable(4.0 * r, field).build() else { return };
            run_box!(s, input.ops, w, h, d, common::validate_dims_variable);
        } else {
            let Ok(mut s) = o.build() else { return };
            run_box!(s, input.ops, w, h, d, common::validate_dims);
        }
        return;
    }
    if let Some(radii) = input.radii {
        let data = radii.iter().map(|&v| (r * (1.0 + 3.0 * f64::from(v) / 255.0)) as f32).collect();
        let Ok(raster) = Raster::new(w, h, 3, 2, data) else { return };
        let built = Options::new(w, h, raster.min()).tries(tries).seed(input.seed).wrap(input.wrap).scheme(scheme).raster(raster).build();
        let Ok(mut s) = built else { return };
        run!(s, input.ops, w, h, common::validate_variable);
        return;
    }
    let built = Options::new(w, h, r)
        .tries(tries)
        .seed(input.seed)
        .scheme(scheme)
        .non_crossing(input.non_crossing)
        .wrap(input.wrap)
        .maximal(input.maximal)
        .build();
    let Ok(mut s) = built else { return };
    run!(s, input.ops, w, h, common::validate);
});
