//! The cells a blocker search reads, as one flat list of offsets ordered by how near a cell can
//! be to a point in the centre cell. A search reads a prefix of it, one loop with one exit:
//! nearer cells first (where the rejecting point nearly always is), and no cell farther than
//! the reach (the corners a square of rings would read). Away from the grid's edges only.
//!
//! ```text
//!   key = a² + b², a = max(|dx| - 1, 0), b = max(|dy| - 1, 0): no point of cell (dx, dy) is
//!   nearer than key^½ cells to any point of the centre cell c:
//!     5 2 1 2 5
//!     2 0 0 0 2     a search out to `reach` reads the cells with key < (reach / cell)²
//!     1 0 c 0 1
//!     2 0 0 0 2
//!     5 2 1 2 5
//! ```

use alloc::vec::Vec;

/// The list spans `dx, dy` in `-MOST..=MOST`. A search past it (a radius range past about
/// 11 : 1) takes the blocker's ring loop.
const MOST: usize = 16;

#[derive(Clone)]
pub(super) struct Rings {
    /// Flat cell offsets (`dy · cols + dx`), by key.
    offsets: Vec<isize>,
    /// `ends[v]`: how many offsets have a key below `v`.
    ends: Vec<u32>,
    /// `extent[v]`: the largest `max(|dx|, |dy|)` among them.
    extent: Vec<u8>,
}

impl Rings {
    /// The most bytes a list holds (at `MOST`): what a sampler reserves for it at `build`.
    pub(super) const MOST_BYTES: usize = (2 * MOST + 1) * (2 * MOST + 1) * size_of::<isize>()
        + ((MOST - 1) * (MOST - 1) + 2) * (4 + 1);

    /// The list for offsets up to `most.min(MOST)` cells each way on a grid `cols` wide.
    pub(super) fn new(cols: usize, most: usize) -> Rings {
        let n = most.min(MOST) as isize;
        let key = |d: isize| (d.abs() - 1).max(0).pow(2) as usize;
        // Keys past the ring n - 1 are not all in the list: cut there.
        let top = key(n) + 1;
        // A counting sort by key (a comparison sort links kilobytes into the `.wasm`), in the
        // order the cells come: row by row, left to right, within a key.
        let mut ends = alloc::vec![0u32; top + 1];
        let cells = || (-n..=n).flat_map(|dy| (-n..=n).map(move |dx| (dx, dy)));
        for (dx, dy) in cells() {
            if let Some(end) = ends.get_mut(key(dx) + key(dy) + 1) {
                *end += 1;
            }
        }
        for v in 1..=top {
            ends[v] += ends[v - 1];
        }
        let (mut offsets, mut extent) = (
            alloc::vec![0; ends[top] as usize],
            alloc::vec![0u8; top + 1],
        );
        let mut next = ends.clone();
        for (dx, dy) in cells() {
            let k = key(dx) + key(dy);
            if k < top {
                offsets[next[k] as usize] = dy * cols as isize + dx;
                next[k] += 1;
                extent[k + 1] = extent[k + 1].max(dx.abs().max(dy.abs()) as u8);
            }
        }
        for v in 1..=top {
            extent[v] = extent[v].max(extent[v - 1]);
        }
        Rings {
            offsets,
            ends,
            extent,
        }
    }

    /// The offsets of every cell with key below `t` (or a few more), `(reach / cell)²`, and
    /// the farthest of them in cells; `None` when the list does not reach that far.
    #[inline]
    pub(super) fn within(&self, t: f64) -> Option<(&[isize], usize)> {
        // One more than the ceiling, against rounding in t: reading more cells is safe.
        let v = t as usize + 2;
        let n = *self.ends.get(v)? as usize;
        Some((&self.offsets[..n], usize::from(self.extent[v])))
    }

    /// Bytes held.
    pub(super) fn bytes(&self) -> usize {
        self.offsets.capacity() * size_of::<isize>()
            + self.ends.capacity() * 4
            + self.extent.capacity()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every cell that has a spot within `reach` of a spot in the centre cell is in the prefix
    /// (checked against the cells' own geometry), each once, nearest keys first.
    #[test]
    fn the_prefix_holds_every_cell_within_reach() {
        let cols = 100;
        let rings = Rings::new(cols, 8);
        for reach in [0.5, 1.0, 1.5, 2.0, 2.9, 3.0, 4.24, 5.5, 6.9] {
            let (prefix, far) = rings.within(reach * reach).unwrap();
            let mut seen = std::collections::HashSet::new();
            for &o in prefix {
                let (dx, dy) = ((o + 50).rem_euclid(100) - 50, (o + 50).div_euclid(100));
                assert!(dx.abs().max(dy.abs()) as usize <= far);
                assert!(seen.insert(o), "offset {o} twice");
            }
            for dy in -8isize..=8 {
                for dx in -8isize..=8 {
                    // The gap between the cells, in cells, on each axis.
                    let (gx, gy) = ((dx.abs() - 1).max(0) as f64, (dy.abs() - 1).max(0) as f64);
                    if gx.hypot(gy) < reach {
                        assert!(seen.contains(&(dy * 100 + dx)), "({dx}, {dy}) at {reach}");
                    }
                }
            }
        }
        let (all, _) = rings.within(0.0).unwrap();
        // Keys 0 (the 3 × 3 block) and 1 (the margin against rounding: the next 12 cells).
        assert_eq!(all.len(), 9 + 12);
        assert!(rings.within(1e6).is_none());
        assert!(Rings::new(cols, 99).bytes() <= Rings::MOST_BYTES);
    }
}
