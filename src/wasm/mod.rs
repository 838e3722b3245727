//! The JavaScript binding: the only module that knows about JavaScript.
//!
//! Plain `extern "C"` exports, `pt_<method>(sampler, ...)`, over a `JsSampler` that JS holds by
//! its address: numbers in, numbers out, and pointers into wasm memory instead of typed arrays,
//! so the `.wasm` imports nothing and carries no conversion machinery, and `js/wasm.js`, its
//! glue, is a few lines. (It was a wasm-bindgen class; its runtime, an externref table, `Rc`
//! boxes and borrow flags that one trap left set for good, cost bytes of `.wasm` and glue
//! (docs/performance.md, Size) while every call crossed as plain numbers anyway.) `js/sampler.js` is the
//! public face: its `Sampler` checks every argument (a string, `BigInt`, `null` or object where
//! a number belongs throws an `Error` naming it) before anything reaches this module, and only
//! ever passes the address `pt_create` returned, until `pt_free`.
//!
//! What only the core can judge (sizes, radius, tries, the cell cap) it answers through
//! `check`, as a code; the wrapper throws the core's fixed message for it (a test keeps the
//! two texts identical).
//!
//! Nothing that passed the checks can trap. A sampler takes the room for every point it can hold
//! when it is created (Oler's bound, `Sampler::new`), so no step, seed or fill allocates; what
//! does allocate is fallible: `create` (null), `setTracing` (`false`), `nearestTile` (0). Then
//! `pt_last_asked()` says how many bytes were wanted and the wrapper throws an `Error` saying
//! memory ran out; the call changed nothing, and the sampler and the module stay usable.

/// The `small-alloc` feature (on in `make pkg`): the crate's own free list (`src/heap.rs`),
/// which keeps small blocks low and large ones high so that samplers coming and going do not
/// fragment memory; smaller than dlmalloc (docs/performance.md, Fragmentation and the allocator).
#[cfg(feature = "small-alloc")]
#[global_allocator]
static ALLOCATOR: crate::heap::FreeList<crate::heap::Wasm> =
    crate::heap::FreeList::new(crate::heap::Wasm);

pub mod state;

use crate::{Error, NO_PARENT, Options, Outcome, Scheme, SeedError, Step, Trace, Tracer};
use state::{State, TILE, at, flag};

/// The core sampler behind a `JsSampler`: one radius, or a radius raster (`radii` in JS), in
/// the plane; or one radius in a 3-D box (`depth` in JS).
enum Inner {
    Fixed(crate::Sampler),
    #[cfg(feature = "variable")]
    Variable(crate::VariableSampler<crate::Raster>),
    #[cfg(feature = "dims")]
    Cube(crate::Sampler<crate::Dims<3>>),
}

/// `$e` with `$s` bound to whichever sampler `$inner` holds: every sampler has the method.
macro_rules! each {
    ($inner:expr, $s:ident => $e:expr) => {
        match $inner {
            Inner::Fixed($s) => $e,
            #[cfg(feature = "variable")]
            Inner::Variable($s) => $e,
            #[cfg(feature = "dims")]
            Inner::Cube($s) => $e,
        }
    };
}

/// `$e` with `$s` bound to a sampler of the plane (the method is the plane's: a position as
/// `(x, y)`, the trace, the nearest point), `$other` for one in 3-D (JS refuses the call first).
macro_rules! plane {
    ($inner:expr, $s:ident => $e:expr, $other:expr) => {
        match $inner {
            Inner::Fixed($s) => $e,
            #[cfg(feature = "variable")]
            Inner::Variable($s) => $e,
            #[cfg(feature = "dims")]
            Inner::Cube(_) => $other,
        }
    };
}

/// What `step` reports for a step: its kind's code and the point it is about.
fn outcome<P>(step: Step<P>, index: fn(&P) -> u32) -> (u32, i32) {
    match step {
        Step::Accepted(p) => (1, index(&p) as i32),
        Step::Retired(i) => (2, i as i32),
        Step::Done => (0, -1),
        Step::Swept => (3, -1),
    }
}

/// The sampler as the JS wrapper drives it. Counts arrive as `u32` (the wrapper maps
/// `Infinity` to `u32::MAX`, "no limit"). `repr(C)`, the sampler first: at offset 0 of its
/// address, each of the sampler's fields is reached with the shortest offset in the code (a
/// smaller `.wasm`: docs/performance.md, Size).
#[repr(C)]
pub struct JsSampler {
    inner: Inner,
    last: i32,
    trace: Option<Trace>,
    /// The last trace as `[x, y, outcome, other]` per candidate, for `traceCandidates`.
    trace_flat: Vec<f64>,
    /// One tile of `nearestMap` (at most [`TILE`] pixels), which the wrapper copies out tile by
    /// tile: so the buffer stays at 256 KB whatever the raster, and is freed after the map.
    row: Vec<u32>,
    /// What `state()` fills (src/wasm/state.rs).
    state: State,
}

/// The bytes the last failed allocation asked for (one thread: a plain cell would do, but a
/// `static` must be `Sync`).
static LAST_ASKED: core::sync::atomic::AtomicUsize = core::sync::atomic::AtomicUsize::new(0);

/// Where a shape's error is (ring and vertex), for its message.
static LAST_DETAIL: [core::sync::atomic::AtomicU32; 2] = [
    core::sync::atomic::AtomicU32::new(0),
    core::sync::atomic::AtomicU32::new(0),
];

fn asked(e: Error) {
    let detail = |i: usize, v: u32| LAST_DETAIL[i].store(v, core::sync::atomic::Ordering::Relaxed);
    match e {
        Error::OutOfMemory(bytes) => LAST_ASKED.store(bytes, core::sync::atomic::Ordering::Relaxed),
        Error::PolygonVertex(ring, v) => {
            detail(0, ring);
            detail(1, v);
        }
        Error::PolygonRing(ring)
        | Error::PolygonArea(ring)
        | Error::PolygonHole(ring)
        | Error::Mask(ring) => detail(0, ring),
        _ => {}
    }
}

/// The bytes the last allocation that failed asked for (0: none has).
pub fn last_asked() -> f64 {
    LAST_ASKED.load(core::sync::atomic::Ordering::Relaxed) as f64
}

impl JsSampler {
    /// What the core says about these options: 0 fine, else the code of the [`Error`] (1
    /// width, 2 height, 3 radius, 4 tries, 5 too many cells, 6 wrap on too small a domain, 7
    /// wrap in a build without it, 8 out of memory, 9 a bad radius raster, 10 a raster in a
    /// build without `variable`, 11 a raster with nonCrossing, 12 r_max < r_min, 13
    /// maximal with wrap or in a build without it),
    /// whose message the wrapper throws. Numbers only: nothing crosses as a `JsValue`, so the
    /// `.wasm` and the glue carry no externref or string machinery.
    #[cfg_attr(pt_size, optimize(size))]
    pub fn check(
        width: f64,
        height: f64,
        radius: f64,
        tries: u32,
        wrap: bool,
        maximal: bool,
    ) -> u32 {
        match Options::new(width, height, radius)
            .tries(tries)
            .wrap(wrap)
            .maximal(maximal)
            .check()
        {
            Ok(()) => 0,
            Err(e) => code(e),
        }
    }

    /// [`check`](JsSampler::check) for a radius raster of `cols × rows` at `data` (`n` floats):
    /// the same codes, with `radius` the raster's smallest value, and `wrap` measured against
    /// its largest (a torus's sides are at least `4 × r_max`).
    #[cfg(feature = "variable")]
    pub fn check_raster(
        width: f64,
        height: f64,
        tries: u32,
        cols: u32,
        rows: u32,
        data: &[f32],
        wrap: bool,
    ) -> u32 {
        match crate::Raster::check(cols as usize, rows as usize, data) {
            Ok((min, max)) => match Self::check(width, height, min, tries, wrap, false) {
                0 => Self::check(width, height, max, tries, wrap, false),
                code => code,
            },
            Err(e) => code(e),
        }
    }

    /// One iteration: 0 done, 1 accepted, 2 retired, 3 swept (a variable radius's gap sweep
    /// found no gap yet); `lastIndex` says which point. Never
    /// allocates (the arrays were sized for every possible point by `create`).
    pub fn step(&mut self) -> u32 {
        // (In 3-D: the step, its index the same way; never traced.)
        #[cfg(feature = "dims")]
        if let Inner::Cube(s) = &mut self.inner {
            let (kind, last) = outcome(s.step(), |p| p.index);
            self.last = last;
            return kind;
        }
        let step = match self.trace.as_mut() {
            Some(t) => plane!(&mut self.inner, s => s.step_traced(t), unreachable!()),
            None => plane!(&mut self.inner, s => s.step(), unreachable!()),
        };
        if let Some(t) = &self.trace {
            flatten(t, &mut self.trace_flat);
        }
        let (kind, last) = outcome(step, |p| p.index);
        self.last = last;
        kind
    }

    /// Step until `n` more points were accepted (or done); returns how many were.
    pub fn step_points(&mut self, n: u32) -> u32 {
        each!(&mut self.inner, s => s.step_points(n))
    }

    /// Run up to `n` iterations (or until done); returns how many points were accepted.
    pub fn step_iterations(&mut self, n: u32) -> u32 {
        each!(&mut self.inner, s => s.step_iterations(n))
    }

    /// Step until done; returns how many points were accepted.
    pub fn fill(&mut self) -> u32 {
        each!(&mut self.inner, s => s.fill())
    }

    /// The new point's index; -1 out of bounds (NaN included) or no such parent (the wrapper
    /// checks that first); `-2 - j` too close to point `j`. `parent`: `NO_PARENT` for a seed.
    /// `z`: the third coordinate in 3-D, unread in the plane.
    pub fn add_seed(&mut self, x: f64, y: f64, z: f64, group: u32, parent: u32) -> f64 {
        let _ = z;
        let placed = match &mut self.inner {
            #[cfg(feature = "dims")]
            Inner::Cube(s) => s.add_point([x, y, z], group, parent),
            s => plane!(s, s => s.add_point(x, y, group, parent), unreachable!()),
        };
        match placed {
            Ok(i) => f64::from(i),
            Err(SeedError::TooClose(j)) => -2.0 - f64::from(j),
            Err(_) => -1.0,
        }
    }

    /// Forget every point; same options, the generator continues.
    pub fn reset(&mut self) {
        each!(&mut self.inner, s => s.reset());
        self.last = -1;
        self.trace_flat.clear();
        if let Some(t) = self.trace.as_mut() {
            t.begin(None);
        }
    }

    /// Index of the point nearest to `(x, y)` (in 3-D `(x, y, z)`; `z` unread in the plane),
    /// or -1 when there are none.
    pub fn nearest(&self, x: f64, y: f64, z: f64) -> i32 {
        let _ = z;
        let near = match &self.inner {
            #[cfg(feature = "dims")]
            Inner::Cube(s) => s.nearest([x, y, z]),
            s => plane!(s, s => s.nearest(x, y), unreachable!()),
        };
        near.map_or(-1, |i| i as i32)
    }

    /// The `w × h` pixels from `(i0, j0)` of a `cols × rows` nearest-point raster (pixel
    /// centres), row by row (`w · h` at most [`TILE`]; src/nearest/map.rs); returns the address
    /// of the indices (`0xFFFFFFFF`: no points), valid until the next call, or 0 when memory
    /// ran out. A tile of no pixels frees the buffer (the wrapper asks for one after a map). A box has no raster: the wrapper refuses `nearestMap` in 3-D, and here one
    /// would read as no points, not a trap.
    pub fn nearest_tile(
        &mut self,
        i0: u32,
        j0: u32,
        w: u32,
        h: u32,
        cols: u32,
        rows: u32,
    ) -> usize {
        // Within the raster and the buffer, whatever is asked.
        let w = w.min(cols.saturating_sub(i0)).min(TILE);
        let h = h.min(rows.saturating_sub(j0)).min(TILE / w.max(1));
        let n = (w * h) as usize;
        self.row.clear();
        if self.row.try_reserve_exact(n).is_err() {
            asked(Error::OutOfMemory(4 * n));
            return 0;
        }
        if n == 0 {
            // The wrapper's last call of a map: the buffer goes.
            self.row = Vec::new();
            return self.row.as_ptr() as usize;
        }
        self.row.resize(n, NO_PARENT);
        let tile = crate::nearest::Tile {
            cols,
            rows,
            i0,
            j0,
            w,
            h,
        };
        let done =
            plane!(&self.inner, s => s.nearest_tile(tile, &mut self.row, w as usize), Ok(()));
        match done {
            Ok(()) => self.row.as_ptr() as usize,
            Err(e) => {
                asked(e);
                0
            }
        }
    }

    /// Refresh and return the address of the state block ([`State`]). One export instead of
    /// two dozen getters keeps the `.wasm` and the glue small; the wrapper's getters read it.
    #[cfg_attr(pt_size, optimize(size))]
    pub fn state(&mut self) -> usize {
        let t = self.trace.as_ref();
        let (radii_at, max_radius) = match &self.inner {
            Inner::Fixed(s) => (0.0, s.radius()),
            #[cfg(feature = "variable")]
            Inner::Variable(s) => (at(s.radii().as_ptr()), s.radius_range().1),
            #[cfg(feature = "dims")]
            Inner::Cube(s) => (0.0, s.radius()),
        };
        // The sides and the grid: the plane's, or the box's (and its depth).
        let (sides, grid) = match &self.inner {
            #[cfg(feature = "dims")]
            Inner::Cube(s) => (s.extent(), (s.grid_size()[0], s.grid_size()[1])),
            s => plane!(s, s => ([s.width(), s.height(), 0.0], s.grid_size()), unreachable!()),
        };
        let last = f64::from(self.last);
        let (trace_at, trace_length) = (at(self.trace_flat.as_ptr()), self.trace_flat.len() as f64);
        let trace_active = t.and_then(|t| t.active).map_or(-1.0, f64::from);
        let tracing = flag(t.is_some());
        self.state = each!(&self.inner, s => {
            let (cols, rows) = grid;
            State {
                length: s.len() as f64,
                last_index: last,
                is_done: flag(s.is_done()),
                iterations: s.iterations() as f64,
                positions_at: at(s.positions().as_ptr()),
                parents_at: at(s.parents().as_ptr()),
                groups_at: at(s.groups().as_ptr()),
                active_at: at(s.active().as_ptr()),
                active_length: s.active().len() as f64,
                trace_at,
                trace_length,
                trace_active,
                tracing,
                memory_bytes: s.memory_bytes() as f64,
                width: sides[0],
                height: sides[1],
                depth: sides[2],
                radius: s.radius(),
                tries: f64::from(s.tries()),
                dense: flag(s.scheme() == Scheme::Dense),
                non_crossing: flag(s.non_crossing()),
                cell_size: s.cell_size(),
                grid_cols: cols as f64,
                grid_rows: rows as f64,
                wrap: flag(s.wrap()),
                radii_at,
                max_radius,
                maximal: flag(s.maximal()),
            }
        });
        core::ptr::from_ref(&self.state) as usize
    }

    /// Lay a shape over the (new, empty) sampler's domain: `kind` 0 polygons from the `n`
    /// numbers at `buf` (`[polygons, then each polygon's rings, then each ring's vertex count
    /// and its x, y pairs]`), 1 a `cols × rows` mask of the `n` bytes at `buf` with `threshold`.
    /// 0 done, else the error's `pt_check` code (`pt_last_detail` says where).
    #[cfg(feature = "shape")]
    #[cfg_attr(pt_size, optimize(size))]
    pub fn shape(
        &mut self,
        kind: u32,
        buf: &[f64],
        n: u32,
        cols: u32,
        rows: u32,
        threshold: u32,
    ) -> u32 {
        let laid = if kind == 0 {
            match polygons(buf) {
                Some(p) => {
                    plane!(&mut self.inner, s => s.run.shape(&crate::Shape::polygons(p)), Err(Error::PlaneOnly))
                }
                None => return code(Error::PolygonRing(0)),
            }
        } else {
            // SAFETY: the n bytes JS wrote into the buffer of at least n / 8 words.
            let bytes =
                unsafe { core::slice::from_raw_parts(buf.as_ptr().cast::<u8>(), n as usize) };
            // Laid out where they are (`Driver::mask`), not copied into a `Shape::mask`.
            let dims = (cols as usize, rows as usize);
            plane!(&mut self.inner, s => s.run.mask(dims, bytes, threshold.min(255) as u8), Err(Error::PlaneOnly))
        };
        match laid {
            Ok(()) => 0,
            Err(e) => {
                asked(e);
                code(e)
            }
        }
    }

    /// Make this (new, one-radius) sampler one of exactly `n` points (`Options::build_exactly`,
    /// in its shape if it has one; `spaced`: at its radius, `build_exactly_spaced`), seeded by
    /// `seed`: 0 done, else the error's code (the sampler is as it was).
    #[cfg(all(feature = "shape", feature = "maximal"))]
    #[cfg_attr(pt_size, optimize(size))]
    pub fn exactly(&mut self, n: u32, seed: u64, spaced: bool) -> u32 {
        #[allow(
            irrefutable_let_patterns,
            reason = "Inner has one variant without `variable`"
        )]
        let Inner::Fixed(s) = &self.inner else {
            return code(Error::VariableUnsupported);
        };
        let o = Options::new(s.width(), s.height(), s.radius())
            .tries(s.tries())
            .wrap(s.wrap());
        let region = s.run.domain.shape().cloned();
        match o.exactly(n, seed, region.as_ref(), spaced) {
            Ok(new) => {
                self.inner = Inner::Fixed(new);
                0
            }
            Err(e) => {
                asked(e);
                code(e)
            }
        }
    }

    /// Turn the trace of `step()` on or off; `false`: out of memory (tracing stays off). Room
    /// for a step's candidates (at most `tries`) is taken now, so a traced step never allocates.
    #[cfg_attr(pt_size, optimize(size))]
    pub fn set_tracing(&mut self, on: bool) -> bool {
        self.trace = None;
        self.trace_flat.clear();
        // (In 3-D JS refuses tracing first: the trace is the plane's.)
        if !on || plane!(&self.inner, _s => false, true) {
            return true;
        }
        let k = each!(&self.inner, s => s.tries()) as usize + 1;
        let mut t = Trace::default();
        if t.tried.try_reserve_exact(k).is_err()
            || self.trace_flat.try_reserve_exact(4 * k).is_err()
        {
            asked(Error::OutOfMemory(k * (size_of::<crate::Tried>() + 32)));
            return false;
        }
        self.trace = Some(t);
        true
    }
}

#[cfg(feature = "shape")]
/// Polygons from `[count, then each polygon's ring count, then each ring's vertex count and its
/// x, y pairs]`; `None` if the numbers do not add up.
#[cfg_attr(pt_size, optimize(size))]
fn polygons(buf: &[f64]) -> Option<Vec<Vec<Vec<[f64; 2]>>>> {
    let mut at = 0;
    let mut take = || {
        let v = *buf.get(at)?;
        at += 1;
        Some(v)
    };
    let whole = |v: f64| {
        (v >= 0.0 && v <= f64::from(u32::MAX) && v == (v as u32) as f64).then_some(v as usize)
    };
    let mut out = Vec::new();
    for _ in 0..whole(take()?)? {
        let mut rings = Vec::new();
        for _ in 0..whole(take()?)? {
            let n = whole(take()?)?;
            let mut ring = Vec::new();
            ring.try_reserve_exact(n).ok()?;
            for _ in 0..n {
                ring.push([take()?, take()?]);
            }
            rings.push(ring);
        }
        out.push(rings);
    }
    Some(out)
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

/// The codes whose texts JS leaves out of its table (tools/messages-table.mjs): out of memory
/// (`check` allocates nothing; JS words the real failure where it happens), `maxRadius` out
/// of range (JS takes it from the raster), the dense ε out of range (poisson-tree/f2d's own
/// ε is always in it), and a box's extent out of range (`pt_check3`'s: js/dims.js words it,
/// naming `depth`), and `maximal` with a closure field (JS's radii are a raster).
#[allow(dead_code, reason = "read by tools/messages-table.mjs, not by Rust")]
const NOT_FROM_CHECK: [u32; 5] = [8, 12, 22, 23, 25];

/// The codes only `poisson-tree/variable` gives: a radius raster's (js/radii.js: a bad raster,
/// `radii` not built, with `nonCrossing`, `maximal` not built), a shape's or a count's
/// (js/shape.js; a shape with wrap, and a shape on a box in 3-D, among them). Their texts go to
/// a table of their own (tools/messages-table.mjs), not into every entry.
#[allow(dead_code, reason = "read by tools/messages-table.mjs, not by Rust")]
const VARIABLE_ONLY: [u32; 13] = [9, 10, 11, 13, 14, 15, 16, 17, 18, 19, 20, 21, 24];

/// The `pt_check` code of an error (see [`JsSampler::check`]); `make pkg` turns these and
/// `Error::message()` into JS's table of texts by code (tools/messages-table.mjs).
fn code(e: Error) -> u32 {
    match e {
        Error::Width(_) => 1,
        Error::Height(_) => 2,
        Error::Radius(_) => 3,
        Error::Tries(_) => 4,
        // MaxCells cannot come from JS (it has no max_cells option).
        Error::TooManyCells(_) | Error::MaxCells(_) => 5,
        Error::Wrap => 6,
        Error::WrapNotBuilt => 7,
        // `check` allocates nothing, so this cannot come from it.
        Error::OutOfMemory(_) => 8,
        Error::Raster => 9,
        Error::VariableNotBuilt => 10,
        // JS refuses nonCrossing with a raster itself, with this code's text.
        Error::VariableUnsupported => 11,
        // JS takes r_max from the raster: this cannot come.
        Error::RadiusRange(_) => 12,
        // maximal in a build without the feature (all but poisson-tree/variable).
        Error::Maximal => 13,
        // JS's radii are a raster: this cannot come.
        Error::MaximalField => 25,
        // The exact count's (`pt_exactly`).
        Error::Count(_) => 14,
        // `pt_create`'s ε (poisson-tree/f2d's, always in range): not `pt_check`'s.
        Error::DenseEpsilon(_) => 22,
        // A shape's (`pt_shape`), not `pt_check`'s; a build without shapes has none to code.
        #[cfg(feature = "shape")]
        Error::PolygonVertex(..) => 15,
        #[cfg(feature = "shape")]
        Error::PolygonRing(_) => 16,
        #[cfg(feature = "shape")]
        Error::PolygonArea(_) => 17,
        #[cfg(feature = "shape")]
        Error::PolygonHole(_) => 18,
        #[cfg(feature = "shape")]
        Error::Mask(_) => 19,
        #[cfg(feature = "shape")]
        Error::MaskEmpty => 20,
        Error::ShapeUnsupported => 21,
        // A box in 3-D's (`pt_check3`: its depth; the plane's options JS refuses itself).
        Error::Extent(..) => 23,
        Error::PlaneOnly => 24,
        #[cfg(not(feature = "shape"))]
        _ => 21,
    }
}

/// Not exported: for the wasm tests.
impl JsSampler {
    /// Capacity of the `nearestTile` buffer, in pixels.
    pub fn row_capacity(&self) -> usize {
        self.row.capacity()
    }
}

/// The exports, one per method: `pt_<method>(sampler, ...)` calls `JsSampler::<method>` on the
/// sampler at that address.
macro_rules! exports {
    ($($name:ident => $method:ident($($arg:ident: $t:ty),*) $(-> $ret:ty)?;)*) => {$(
        /// # Safety
        /// `s` is an address `pt_create` returned and `pt_free` has not taken back:
        /// js/sampler.js passes no other.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(s: *mut JsSampler, $($arg: $t),*) $(-> $ret)? {
            // SAFETY: the caller's contract: a live, unaliased JsSampler.
            unsafe { (*s).$method($($arg),*) }
        }
    )*};
}

exports! {
    pt_step => step() -> u32;
    pt_step_points => step_points(n: u32) -> u32;
    pt_step_iterations => step_iterations(n: u32) -> u32;
    pt_fill => fill() -> u32;
    pt_add_seed => add_seed(x: f64, y: f64, z: f64, group: u32, parent: u32) -> f64;
    pt_reset => reset();
    pt_nearest => nearest(x: f64, y: f64, z: f64) -> i32;
    pt_nearest_tile => nearest_tile(i0: u32, j0: u32, w: u32, h: u32, cols: u32, rows: u32) -> usize;
    pt_state => state() -> usize;
}

/// `pt_check` for a 3-D box `width × height × depth` (the code of `DimsOptions::check`).
#[cfg(feature = "dims")]
#[unsafe(no_mangle)]
#[cfg_attr(pt_size, optimize(size))]
pub extern "C" fn pt_check3(
    width: f64,
    height: f64,
    depth: f64,
    radius: f64,
    tries: u32,
    wrap: u32,
) -> u32 {
    match crate::DimsOptions::new([width, height, depth], radius)
        .tries(tries)
        .wrap(wrap != 0)
        .check()
    {
        Ok(()) => 0,
        Err(e) => code(e),
    }
}

/// `pt_create` for a 3-D box that passed `pt_check3`: the same order, `depth` after `height`.
#[allow(clippy::too_many_arguments)]
#[cfg(feature = "dims")]
#[unsafe(no_mangle)]
#[cfg_attr(pt_size, optimize(size))]
pub extern "C" fn pt_create3(
    width: f64,
    height: f64,
    depth: f64,
    tries: u32,
    seed: u64,
    scheme_code: u32,
    wrap: u32,
    radius: f64,
) -> *mut JsSampler {
    let o = crate::DimsOptions::new([width, height, depth], radius)
        .tries(tries)
        .scheme(scheme(scheme_code))
        .wrap(wrap != 0);
    boxed(|| o.build_seeded(seed).map(Inner::Cube))
}

/// `JsSampler::check`.
#[unsafe(no_mangle)]
pub extern "C" fn pt_check(
    width: f64,
    height: f64,
    radius: f64,
    tries: u32,
    wrap: u32,
    maximal: u32,
) -> u32 {
    JsSampler::check(width, height, radius, tries, wrap != 0, maximal != 0)
}

/// A sampler for options that passed `pt_check`: its address, or null when it does not fit in
/// memory (`pt_last_asked` says how much it asked for). The options in the create calls' one
/// order (`options`), then the radius. `scheme`: 0 classic, 1 dense; `non_crossing`, `wrap` and
/// `maximal`: 0 or 1. `seed`: the wrapper draws one from `crypto.getRandomValues` when none is
/// given, so the `.wasm` needs no entropy import. `epsilon`: the dense scheme's ε
/// (`Options::dense_epsilon`), 0 for the default; only poisson-tree/f2d sets it.
#[allow(clippy::too_many_arguments)]
#[unsafe(no_mangle)]
#[cfg_attr(pt_size, optimize(size))]
pub extern "C" fn pt_create(
    width: f64,
    height: f64,
    tries: u32,
    seed: u64,
    scheme: u32,
    non_crossing: u32,
    wrap: u32,
    maximal: u32,
    radius: f64,
    epsilon: f64,
) -> *mut JsSampler {
    let o = options(
        width,
        height,
        radius,
        tries,
        scheme,
        non_crossing,
        wrap,
        maximal,
    );
    let o = if epsilon == 0.0 {
        o
    } else {
        o.dense_epsilon(epsilon)
    };
    boxed(|| o.build_seeded(seed).map(Inner::Fixed))
}

#[cfg(feature = "variable")]
/// `JsSampler::check_raster` for the `n` floats at `data`.
///
/// # Safety
/// `data` is `pt_buffer(n)`'s address, not yet given to `pt_create_raster`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn pt_check_raster(
    width: f64,
    height: f64,
    tries: u32,
    cols: u32,
    rows: u32,
    data: *const f32,
    n: u32,
    wrap: u32,
) -> u32 {
    // SAFETY: the caller's contract: n floats from `pt_buffer`, written by JS.
    let data = unsafe { core::slice::from_raw_parts(data, n as usize) };
    JsSampler::check_raster(width, height, tries, cols, rows, data, wrap != 0)
}

#[cfg(feature = "variable")]
/// Room for `n` floats in wasm memory, for JS to write a radius raster into: its address, or 0
/// when it does not fit (`pt_last_asked`). Give it to `pt_create_raster` (which takes it) or
/// `pt_buffer_free`.
#[unsafe(no_mangle)]
pub extern "C" fn pt_buffer(n: u32) -> *mut f32 {
    buffer(n)
}

#[cfg(feature = "variable")]
/// Give back a `pt_buffer(n)` that no sampler took.
///
/// # Safety
/// `data` is `pt_buffer(n)`'s address, not given to `pt_create_raster`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn pt_buffer_free(data: *mut f32, n: u32) {
    // SAFETY: the caller's contract: `buffer(n)`'s.
    unsafe { buffer_free(data, n) }
}

#[cfg(feature = "variable")]
/// A sampler whose radius is the `cols × rows` raster at `data` (`pt_buffer(n)`, checked by
/// `pt_check_raster`), stretched over the domain; it takes the buffer, whatever the outcome.
/// The options in `pt_create`'s order, then the raster. Its address, or null when it does not
/// fit in memory.
///
/// # Safety
/// As `pt_buffer_free`.
#[allow(clippy::too_many_arguments)]
#[unsafe(no_mangle)]
#[cfg_attr(pt_size, optimize(size))]
pub unsafe extern "C" fn pt_create_raster(
    width: f64,
    height: f64,
    tries: u32,
    seed: u64,
    scheme: u32,
    non_crossing: u32,
    wrap: u32,
    maximal: u32,
    cols: u32,
    rows: u32,
    data: *mut f32,
    n: u32,
) -> *mut JsSampler {
    // SAFETY: the caller's contract: that Vec's parts, now ours.
    let data = unsafe { Vec::from_raw_parts(data, n as usize, n as usize) };
    boxed(|| {
        let raster = crate::Raster::new(width, height, cols as usize, rows as usize, data)?;
        let o = options(
            width,
            height,
            raster.min(),
            tries,
            scheme,
            non_crossing,
            wrap,
            maximal,
        );
        Ok(Inner::Variable(o.raster(raster).build_seeded(seed)?))
    })
}

/// The `scheme` argument of the create calls: 1 dense, else classic.
fn scheme(code: u32) -> Scheme {
    if code == 1 {
        Scheme::Dense
    } else {
        Scheme::Classic
    }
}

/// The options every create call takes first, in one order (`width, height, tries, seed,
/// scheme, non_crossing, wrap, maximal`), the radius or the raster after them; the seed is
/// given to `build_seeded`.
#[allow(clippy::too_many_arguments)]
fn options(
    width: f64,
    height: f64,
    radius: f64,
    tries: u32,
    scheme_code: u32,
    non_crossing: u32,
    wrap: u32,
    maximal: u32,
) -> Options {
    Options::new(width, height, radius)
        .tries(tries)
        .scheme(scheme(scheme_code))
        .non_crossing(non_crossing != 0)
        .wrap(wrap != 0)
        .maximal(maximal != 0)
}

/// A new `JsSampler` around what `make` builds, boxed: its address, or null when that fails
/// (`pt_last_asked` says how much memory it asked for). The box is asked for first, fallibly,
/// and the sampler's own allocation is checked where it is made: nothing here can trap.
#[cfg_attr(pt_size, optimize(size))]
fn boxed(make: impl FnOnce() -> Result<Inner, Error>) -> *mut JsSampler {
    let mut slot: Vec<JsSampler> = Vec::new();
    if slot.try_reserve_exact(1).is_err() {
        asked(Error::OutOfMemory(size_of::<JsSampler>()));
        return core::ptr::null_mut();
    }
    let Ok(inner) = make().map_err(asked) else {
        return core::ptr::null_mut();
    };
    slot.push(JsSampler {
        inner,
        last: -1,
        trace: None,
        trace_flat: Vec::new(),
        row: Vec::new(),
        state: State::default(),
    });
    Box::into_raw(slot.into_boxed_slice()).cast()
}

/// Drop the sampler at `s`.
///
/// # Safety
/// As the other exports; `s` is not used again.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn pt_free(s: *mut JsSampler) {
    // SAFETY: `s` came from `pt_create`'s one-element boxed slice, the same layout as a Box.
    drop(unsafe { Box::from_raw(s) });
}

/// `JsSampler::set_tracing`: 1 done, 0 out of memory. `on`: 0 or 1.
///
/// # Safety
/// As the other exports.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn pt_set_tracing(s: *mut JsSampler, on: u32) -> u32 {
    // SAFETY: the caller's contract.
    u32::from(unsafe { (*s).set_tracing(on != 0) })
}

/// [`last_asked`].
#[unsafe(no_mangle)]
pub extern "C" fn pt_last_asked() -> f64 {
    last_asked()
}

#[cfg(feature = "shape")]
/// Where the last shape error was: `i` 0 its ring (or a mask's data length), 1 its vertex.
#[unsafe(no_mangle)]
pub extern "C" fn pt_last_detail(i: u32) -> u32 {
    LAST_DETAIL[(i & 1) as usize].load(core::sync::atomic::Ordering::Relaxed)
}

#[cfg(feature = "shape")]
/// Room for `n` numbers (or `8n` bytes) in wasm memory, for JS to write a shape into: its
/// address, or 0 when it does not fit (`pt_last_asked`). Give it back with `pt_words_free`.
#[unsafe(no_mangle)]
pub extern "C" fn pt_words(n: u32) -> *mut f64 {
    buffer(n)
}

#[cfg(feature = "shape")]
/// Give back a `pt_words(n)`.
///
/// # Safety
/// `data` is `pt_words(n)`'s address, not given back yet.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn pt_words_free(data: *mut f64, n: u32) {
    // SAFETY: the caller's contract: `buffer(n)`'s.
    unsafe { buffer_free(data, n) }
}

/// Room for `n` zeroed values in wasm memory, for JS to write into (a radius raster, a shape):
/// its address, or null when it does not fit (`pt_last_asked` says how much was asked for).
#[cfg(any(feature = "variable", feature = "shape"))]
fn buffer<T: Copy + Default>(n: u32) -> *mut T {
    let mut v: Vec<T> = Vec::new();
    if v.try_reserve_exact(n as usize).is_err() {
        // Saturating: past 4 GiB is past what wasm32 can address at all.
        asked(Error::OutOfMemory(
            (n as usize).saturating_mul(size_of::<T>()),
        ));
        return core::ptr::null_mut();
    }
    v.resize(n as usize, T::default());
    core::mem::ManuallyDrop::new(v).as_mut_ptr()
}

/// Give back a `buffer(n)`.
///
/// # Safety
/// `data` is `buffer::<T>(n)`'s address, not given back (or taken) yet.
#[cfg(any(feature = "variable", feature = "shape"))]
unsafe fn buffer_free<T>(data: *mut T, n: u32) {
    // SAFETY: the caller's contract: that Vec's parts.
    drop(unsafe { Vec::from_raw_parts(data, n as usize, n as usize) });
}

/// `JsSampler::exactly`. `spaced`: 0 or 1.
///
/// # Safety
/// As the other exports.
#[cfg(all(feature = "shape", feature = "maximal"))]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn pt_exactly(s: *mut JsSampler, n: u32, seed: u64, spaced: u32) -> u32 {
    // SAFETY: the caller's contract: a live, unaliased JsSampler.
    unsafe { (*s).exactly(n, seed, spaced != 0) }
}

/// `JsSampler::shape` for the buffer of `words` numbers at `buf` (`pt_words`, still the
/// caller's), `n` of them (or `n` bytes, for a mask) written.
///
/// # Safety
/// As the other exports; `buf` is a live `pt_words(words)`.
#[cfg(feature = "shape")]
#[allow(clippy::too_many_arguments)]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn pt_shape(
    s: *mut JsSampler,
    kind: u32,
    buf: *const f64,
    words: u32,
    n: u32,
    cols: u32,
    rows: u32,
    threshold: u32,
) -> u32 {
    // SAFETY: the caller's contract: `words` numbers from `pt_words`.
    let buf = unsafe { core::slice::from_raw_parts(buf, words as usize) };
    let n = if kind == 0 {
        n.min(words)
    } else {
        n.min(words.saturating_mul(8))
    };
    // SAFETY: the caller's contract: a live, unaliased JsSampler.
    unsafe {
        (*s).shape(
            kind,
            &buf[..if kind == 0 { n as usize } else { buf.len() }],
            n,
            cols,
            rows,
            threshold,
        )
    }
}
