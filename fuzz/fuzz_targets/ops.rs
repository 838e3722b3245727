//! Arbitrary sequences of operations on the core: construct (raw floats, or values mapped into
//! sane ranges so most runs get past validation), add seeds anywhere (NaN and infinities too),
//! step by arbitrary counts, fill, reset. After every operation the shared `validate()` holds;
//! construction either succeeds or returns an error. A crash becomes a named regression test in
//! tests/regressions.rs.
#![no_main]

use arbitrary::Arbitrary;
use libfuzzer_sys::fuzz_target;
use poisson_tree::{Options, Scheme};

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
    ops: Vec<Op>,
}

fuzz_target!(|input: Input| {
    let (w, h, r, tries) = match input.dims {
        Dims::Raw { w, h, r, tries } => (w, h, r, tries),
        Dims::Sane { w, h, r, tries } => (
            1.0 + f64::from(w % 400),
            1.0 + f64::from(h % 400),
            0.5 + f64::from(r) / 8.0,
            1 + u32::from(tries % 60),
        ),
    };
    let scheme = if input.dense { Scheme::Dense } else { Scheme::Classic };
    let built = Options::new(w, h, r)
        .tries(tries)
        .seed(input.seed)
        .scheme(scheme)
        .non_crossing(input.non_crossing)
        .build();
    let Ok(mut s) = built else { return };
    // Keep each run short: fill only small grids (a saturated large grid is not a bug, just slow).
    let (cols, rows) = s.grid_size();
    let small = cols * rows <= 40_000;
    for op in input.ops.into_iter().take(64) {
        match op {
            Op::Seed { x, y, group } => {
                let before = s.len();
                match s.add_seed(x, y, group) {
                    Ok(i) => assert_eq!(i as usize, before),
                    Err(_) => assert_eq!(s.len(), before, "a refused seed changed the set"),
                }
            }
            Op::SeedInside { fx, fy, group } => {
                let (x, y) = (f64::from(fx) / 65536.0 * w, f64::from(fy) / 65536.0 * h);
                let _ = s.add_seed(x, y, u32::from(group));
            }
            Op::Step(n) => {
                for _ in 0..n {
                    s.step();
                }
            }
            Op::StepPoints(n) => {
                s.step_points(u32::from(n));
            }
            Op::StepIterations(n) => {
                s.step_iterations(u32::from(n));
            }
            Op::Fill if small => {
                s.fill();
                assert!(s.is_done());
            }
            Op::Fill => {
                s.step_points(2000);
            }
            Op::Reset => {
                s.reset();
                assert!(s.is_empty());
            }
        }
        common::validate(&s);
    }
});
