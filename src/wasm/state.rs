//! The state block: what `pt_state` fills and JS reads, one `f64` a field, in this order.
//!
//! This struct is the one list of its fields. `make pkg` turns it into `pkg/state.js`
//! (tools/state-table.mjs: each `pub` field, snake_case to camelCase, its slot), which
//! js/sampler.js reads the block by: `s[S.width]`, never a bare index. `…_at` fields are
//! addresses in wasm memory; flags are 0 or 1. The constants JS must agree on are here too, and
//! go to `pkg/state.js` the same way.

/// The most pixels one `pt_nearest_tile` call computes (so its buffer stays at 256 KB whatever
/// the raster, and is freed after the map); js/sampler.js cuts a map into tiles of this many.
pub const TILE: u32 = 65536;

/// One `f64` a field, `#[repr(C)]`: field `i` is at byte `8 i` of the block. Each field is
/// the JS `Sampler` getter of its name in camelCase (docs/api.md), which is its documentation.
#[repr(C)]
#[derive(Default, Clone, Copy, Debug)]
#[allow(missing_docs)]
pub struct State {
    pub length: f64,
    pub last_index: f64,
    pub is_done: f64,
    pub iterations: f64,
    pub positions_at: f64,
    pub parents_at: f64,
    pub groups_at: f64,
    pub active_at: f64,
    pub active_length: f64,
    pub trace_at: f64,
    pub trace_length: f64,
    pub trace_active: f64,
    pub tracing: f64,
    pub memory_bytes: f64,
    pub width: f64,
    pub height: f64,
    pub radius: f64,
    pub tries: f64,
    pub dense: f64,
    pub non_crossing: f64,
    pub cell_size: f64,
    pub grid_cols: f64,
    pub grid_rows: f64,
    pub wrap: f64,
    /// 0 for one radius.
    pub radii_at: f64,
    pub max_radius: f64,
    pub maximal: f64,
    /// 0 in the plane.
    pub depth: f64,
}

/// `b` as a state flag.
#[inline]
pub(crate) fn flag(b: bool) -> f64 {
    f64::from(u8::from(b))
}

/// An address as a state field.
#[inline]
pub(crate) fn at<T>(p: *const T) -> f64 {
    p as usize as f64
}
