//! The JavaScript binding: the only module that knows about wasm-bindgen.
//!
//! Arguments arrive as `JsValue` and are checked here, so a string, `BigInt`, `null` or object
//! where a number belongs throws an `Error` naming the argument instead of being coerced (or
//! trapping). The messages are fixed strings: no float formatting is linked into the `.wasm`.
//!
//! Typed-array getters (`positions`, `parents`, `groups`, `active`, `traceCandidates`) return a
//! fresh view over wasm memory on every read. A view is valid until the next call that may
//! allocate (any step, `addSeed`, `fill`): memory growth detaches it. Read the getter again
//! after each call instead of keeping the view.

use js_sys::{Float64Array, Int32Array, Object, Reflect, Uint32Array};
use wasm_bindgen::JsCast;
use wasm_bindgen::prelude::*;

use crate::{
    Error, MAX_TRIES, NO_PARENT, Options, Outcome, Scheme, SeedError, Step, Trace, Tracer,
};

/// What `step()` did: `0` done, `1` a point accepted, `2` an active point retired.
#[wasm_bindgen]
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum StepKind {
    /// Nothing is active: saturated until a seed is added.
    Done = 0,
    /// A point was accepted; its index is `lastIndex`.
    Accepted = 1,
    /// An active point retired; its index is `lastIndex`.
    Retired = 2,
}

/// The sampler, as JavaScript sees it.
#[wasm_bindgen(js_name = Sampler)]
pub struct JsSampler {
    inner: crate::Sampler,
    last: i32,
    trace: Option<Trace>,
    /// The last trace as `[x, y, outcome, other]` per candidate, for `traceCandidates`.
    trace_flat: Vec<f64>,
}

fn err(name: &str, rule: &str) -> JsError {
    let mut m = String::with_capacity(name.len() + rule.len() + 1);
    m.push_str(name);
    m.push(' ');
    m.push_str(rule);
    JsError::new(&m)
}

fn number(v: &JsValue, name: &str) -> Result<f64, JsError> {
    v.as_f64().ok_or_else(|| err(name, "must be a number"))
}

/// A count: a whole number ≥ 0; `Infinity` and anything past 2³²−1 mean "no limit" (2³²−1).
fn count(v: &JsValue, name: &str) -> Result<u32, JsError> {
    let n = v.as_f64().ok_or_else(|| err(name, "must be a number"))?;
    if n.is_nan() || n < 0.0 || (n.is_finite() && n.fract() != 0.0) {
        return Err(err(name, "must be a whole number >= 0 (or Infinity)"));
    }
    Ok(if n >= f64::from(u32::MAX) {
        u32::MAX
    } else {
        n as u32
    })
}

fn group(v: &JsValue) -> Result<u32, JsError> {
    if v.is_undefined() {
        return Ok(0);
    }
    match v.as_f64() {
        Some(g) if g >= 0.0 && g <= f64::from(u32::MAX) && g.fract() == 0.0 => Ok(g as u32),
        _ => Err(err("group", "must be a whole number from 0 to 4294967295")),
    }
}

fn field(options: &JsValue, name: &str) -> Result<JsValue, JsError> {
    Reflect::get(options, &JsValue::from_str(name)).map_err(|_| err("options", "unreadable"))
}

fn seed(v: &JsValue) -> Result<Option<u64>, JsError> {
    const RULE: &str = "must be a whole number from 0 to 2^53, or a BigInt from 0 to 2^64-1";
    if v.is_undefined() || v.is_null() {
        return Ok(None);
    }
    if v.is_bigint() {
        return u64::try_from(v.clone())
            .map(Some)
            .map_err(|_| err("seed", RULE));
    }
    match v.as_f64() {
        Some(s) if (0.0..=9_007_199_254_740_992.0).contains(&s) && s.fract() == 0.0 => {
            Ok(Some(s as u64))
        }
        _ => Err(err("seed", RULE)),
    }
}

fn construction(e: Error) -> JsError {
    JsError::new(e.message())
}

fn set(obj: &Object, key: &str, value: JsValue) {
    // Setting a data property on a fresh plain object cannot fail.
    let _ = Reflect::set(obj, &JsValue::from_str(key), &value);
}

#[wasm_bindgen(js_class = Sampler)]
impl JsSampler {
    /// `new Sampler({ width, height, radius, tries = 30, seed, scheme = "classic", nonCrossing = false })`.
    #[wasm_bindgen(constructor)]
    pub fn new(options: JsValue) -> Result<JsSampler, JsError> {
        if !options.is_object() {
            return Err(err(
                "options",
                "must be an object like { width, height, radius }",
            ));
        }
        let width = number(&field(&options, "width")?, "width")?;
        let height = number(&field(&options, "height")?, "height")?;
        let radius = number(&field(&options, "radius")?, "radius")?;
        let mut opts = Options::new(width, height, radius);
        let tries = field(&options, "tries")?;
        if !tries.is_undefined() {
            match tries.as_f64() {
                Some(t) if t >= 1.0 && t <= f64::from(MAX_TRIES) && t.fract() == 0.0 => {
                    opts = opts.tries(t as u32)
                }
                _ => return Err(construction(Error::Tries(0))),
            }
        }
        if let Some(s) = seed(&field(&options, "seed")?)? {
            opts = opts.seed(s);
        }
        let scheme = field(&options, "scheme")?;
        if !scheme.is_undefined() {
            opts = opts.scheme(match scheme.as_string().as_deref() {
                Some("classic") => Scheme::Classic,
                Some("dense") => Scheme::Dense,
                _ => return Err(err("scheme", "must be \"classic\" or \"dense\"")),
            });
        }
        let non_crossing = field(&options, "nonCrossing")?;
        if !non_crossing.is_undefined() {
            let on = non_crossing
                .as_bool()
                .ok_or_else(|| err("nonCrossing", "must be true or false"))?;
            opts = opts.non_crossing(on);
        }
        let inner = opts.build().map_err(construction)?;
        Ok(JsSampler {
            inner,
            last: -1,
            trace: None,
            trace_flat: Vec::new(),
        })
    }

    /// One iteration; see `lastIndex` for the point it accepted or retired.
    pub fn step(&mut self) -> StepKind {
        let step = match self.trace.as_mut() {
            Some(t) => self.inner.step_traced(t),
            None => self.inner.step(),
        };
        if let Some(t) = &self.trace {
            flatten(t, &mut self.trace_flat);
        }
        let (kind, last) = match step {
            Step::Accepted(p) => (StepKind::Accepted, p.index as i32),
            Step::Retired(i) => (StepKind::Retired, i as i32),
            Step::Done => (StepKind::Done, -1),
        };
        self.last = last;
        kind
    }

    /// The point the last `step()` accepted or retired; -1 after `Done` or before any step.
    #[wasm_bindgen(getter, js_name = lastIndex)]
    pub fn last_index(&self) -> i32 {
        self.last
    }

    /// Step until `n` more points were accepted (or done); returns how many were.
    #[wasm_bindgen(js_name = stepPoints)]
    pub fn step_points(&mut self, n: JsValue) -> Result<u32, JsError> {
        Ok(self.inner.step_points(count(&n, "n")?))
    }

    /// Run up to `n` iterations (or until done); returns how many points were accepted.
    #[wasm_bindgen(js_name = stepIterations)]
    pub fn step_iterations(&mut self, n: JsValue) -> Result<u32, JsError> {
        Ok(self.inner.step_iterations(count(&n, "n")?))
    }

    /// Reserve room for `n` more points (capped at the grid's cell count), so stepping does not
    /// reallocate: one allocation instead of repeated doubling in long-running pages.
    pub fn reserve(&mut self, n: JsValue) -> Result<(), JsError> {
        self.inner.reserve(count(&n, "n")? as usize);
        Ok(())
    }

    /// Step until done; returns how many points were accepted.
    pub fn fill(&mut self) -> u32 {
        self.inner.fill()
    }

    /// Place a seed: `{ placed: true, index }`, or `{ placed: false, reason: "outOfBounds" }`,
    /// or `{ placed: false, reason: "tooClose", conflict }`. `NaN` counts as out of bounds.
    #[wasm_bindgen(js_name = addSeed)]
    pub fn add_seed(&mut self, x: JsValue, y: JsValue, group: JsValue) -> Result<Object, JsError> {
        let (x, y) = (number(&x, "x")?, number(&y, "y")?);
        let g = self::group(&group)?;
        let out = Object::new();
        match self.inner.add_seed(x, y, g) {
            Ok(i) => {
                set(&out, "placed", JsValue::TRUE);
                set(&out, "index", JsValue::from(i));
            }
            Err(e) => {
                set(&out, "placed", JsValue::FALSE);
                let (reason, conflict) = match e {
                    SeedError::OutOfBounds => ("outOfBounds", None),
                    SeedError::TooClose(j) => ("tooClose", Some(j)),
                };
                set(&out, "reason", JsValue::from_str(reason));
                if let Some(j) = conflict {
                    set(&out, "conflict", JsValue::from(j));
                }
            }
        }
        Ok(out)
    }

    /// Forget every point; same options, the generator continues.
    pub fn reset(&mut self) {
        self.inner.reset();
        self.last = -1;
        self.trace_flat.clear();
        if let Some(t) = self.trace.as_mut() {
            t.begin(None);
        }
    }

    /// Index of the point nearest to `(x, y)`, or -1 when there are none.
    pub fn nearest(&self, x: JsValue, y: JsValue) -> Result<i32, JsError> {
        let (x, y) = (number(&x, "x")?, number(&y, "y")?);
        Ok(self.inner.nearest(x, y).map_or(-1, |i| i as i32))
    }

    /// For each pixel of a `cols × rows` raster over the domain (pixel centres), the index of
    /// the nearest point, row by row: a Voronoi map. Fills and returns `out` (a `Uint32Array`
    /// of `cols * rows`); `0xFFFFFFFF` where there are no points.
    #[wasm_bindgen(js_name = nearestMap)]
    pub fn nearest_map(&self, cols: JsValue, rows: JsValue, out: JsValue) -> Result<(), JsError> {
        let (c, r) = (count(&cols, "cols")?, count(&rows, "rows")?);
        // Checked here: wasm-bindgen does not check the JS type of a typed-array argument.
        let out: Uint32Array = out
            .dyn_into()
            .map_err(|_| err("out", "must be a Uint32Array of cols * rows"))?;
        if c == 0 || r == 0 || u64::from(c) * u64::from(r) != u64::from(out.length()) {
            return Err(err(
                "out",
                "must be a Uint32Array of cols * rows (both >= 1)",
            ));
        }
        let (sx, sy) = (
            self.inner.width() / f64::from(c),
            self.inner.height() / f64::from(r),
        );
        let mut row = vec![0u32; c as usize];
        for j in 0..r {
            let y = (f64::from(j) + 0.5) * sy;
            for (i, slot) in row.iter_mut().enumerate() {
                let x = (i as f64 + 0.5) * sx;
                *slot = self.inner.nearest(x, y).unwrap_or(NO_PARENT);
            }
            out.subarray(j * c, (j + 1) * c).copy_from(&row);
        }
        Ok(())
    }

    /// Positions `[x0, y0, x1, y1, …]`: a fresh view, valid until the next call that may allocate.
    #[wasm_bindgen(getter)]
    pub fn positions(&self) -> Float64Array {
        // SAFETY: the view is handed straight to JS; the docs state it dies with the next allocation.
        unsafe { Float64Array::view(self.inner.positions()) }
    }

    /// Parent of each point, -1 for seeds: a fresh view.
    #[wasm_bindgen(getter)]
    pub fn parents(&self) -> Int32Array {
        let p = self.inner.parents();
        // SAFETY: u32 and i32 share size and alignment; NO_PARENT (u32::MAX) reads as -1.
        unsafe { Int32Array::view(core::slice::from_raw_parts(p.as_ptr().cast(), p.len())) }
    }

    /// Group of each point: a fresh view.
    #[wasm_bindgen(getter)]
    pub fn groups(&self) -> Uint32Array {
        // SAFETY: as for `positions`.
        unsafe { Uint32Array::view(self.inner.groups()) }
    }

    /// The active list (point indices): a fresh view.
    #[wasm_bindgen(getter)]
    pub fn active(&self) -> Uint32Array {
        // SAFETY: as for `positions`.
        unsafe { Uint32Array::view(self.inner.active()) }
    }

    /// Number of points.
    #[wasm_bindgen(getter)]
    pub fn length(&self) -> u32 {
        self.inner.len() as u32
    }

    /// True when nothing is active and there are points.
    #[wasm_bindgen(getter, js_name = isDone)]
    pub fn is_done(&self) -> bool {
        self.inner.is_done()
    }

    /// Iterations (accepting or retiring steps) since construction or `reset()`.
    #[wasm_bindgen(getter)]
    pub fn iterations(&self) -> f64 {
        self.inner.iterations() as f64
    }

    /// Domain width.
    #[wasm_bindgen(getter)]
    pub fn width(&self) -> f64 {
        self.inner.width()
    }

    /// Domain height.
    #[wasm_bindgen(getter)]
    pub fn height(&self) -> f64 {
        self.inner.height()
    }

    /// Minimum distance.
    #[wasm_bindgen(getter)]
    pub fn radius(&self) -> f64 {
        self.inner.radius()
    }

    /// Candidates per active point.
    #[wasm_bindgen(getter)]
    pub fn tries(&self) -> u32 {
        self.inner.tries()
    }

    /// `"classic"` or `"dense"`.
    #[wasm_bindgen(getter)]
    pub fn scheme(&self) -> String {
        match self.inner.scheme() {
            Scheme::Classic => "classic".into(),
            Scheme::Dense => "dense".into(),
        }
    }

    /// Whether crossing edges are rejected.
    #[wasm_bindgen(getter, js_name = nonCrossing)]
    pub fn non_crossing(&self) -> bool {
        self.inner.non_crossing()
    }

    /// Grid cell side, `radius / √2`.
    #[wasm_bindgen(getter, js_name = cellSize)]
    pub fn cell_size(&self) -> f64 {
        self.inner.cell_size()
    }

    /// Grid columns.
    #[wasm_bindgen(getter, js_name = gridCols)]
    pub fn grid_cols(&self) -> u32 {
        self.inner.grid_size().0 as u32
    }

    /// Grid rows.
    #[wasm_bindgen(getter, js_name = gridRows)]
    pub fn grid_rows(&self) -> u32 {
        self.inner.grid_size().1 as u32
    }

    /// Bytes held by the grid and point arrays.
    #[wasm_bindgen(getter, js_name = memoryBytes)]
    pub fn memory_bytes(&self) -> f64 {
        self.inner.memory_bytes() as f64
    }

    /// Whether `step()` records a trace (off by default; costs nothing when off).
    #[wasm_bindgen(getter)]
    pub fn tracing(&self) -> bool {
        self.trace.is_some()
    }

    /// Turn the trace of `step()` on or off.
    #[wasm_bindgen(js_name = setTracing)]
    pub fn set_tracing(&mut self, on: JsValue) -> Result<(), JsError> {
        let on = on
            .as_bool()
            .ok_or_else(|| err("on", "must be true or false"))?;
        self.trace = on.then(Trace::default);
        self.trace_flat.clear();
        Ok(())
    }

    /// The active point the last traced `step()` picked; -1 for none (or the automatic seed).
    #[wasm_bindgen(getter, js_name = traceActive)]
    pub fn trace_active(&self) -> i32 {
        self.trace
            .as_ref()
            .and_then(|t| t.active)
            .map_or(-1, |i| i as i32)
    }

    /// The candidates of the last traced `step()`, 4 numbers each: `x, y, outcome, other`, with
    /// outcome 0 accepted, 1 out of bounds, 2 too close (other = that point), 3 crosses (other =
    /// the child end of the crossed edge); other is -1 when unused. A fresh view.
    #[wasm_bindgen(getter, js_name = traceCandidates)]
    pub fn trace_candidates(&self) -> Float64Array {
        // SAFETY: as for `positions`.
        unsafe { Float64Array::view(&self.trace_flat) }
    }
}

fn flatten(t: &Trace, out: &mut Vec<f64>) {
    out.clear();
    for c in &t.tried {
        let (code, other) = match c.outcome {
            Outcome::Accepted => (0.0, -1.0),
            Outcome::OutOfBounds => (1.0, -1.0),
            Outcome::TooClose(j) => (2.0, f64::from(j)),
            Outcome::Crosses(j) => (3.0, f64::from(j)),
        };
        out.extend_from_slice(&[c.x, c.y, code, other]);
    }
}
