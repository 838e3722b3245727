//! The one point store: positions, parents and groups, flat, indexed by point.
//!
//! ```text
//!   point i:  x = positions[2i], y = positions[2i + 1], parent = parents[i] (NO_PARENT for a
//!             seed; always < i otherwise), group = groups[i]
//! ```
//!
//! Room for every point the domain can hold is taken when the sampler is built (Oler's bound,
//! `Domain::max_points`), so a push never reallocates.

use alloc::vec::Vec;

use crate::memory::Reserved;
use crate::step::Point;

#[derive(Debug, Clone)]
#[doc(hidden)]
pub struct Points {
    pub(crate) positions: Reserved<f64>,
    pub(crate) parents: Reserved<u32>,
    pub(crate) groups: Reserved<u32>,
}

impl Points {
    /// The bytes a store for `most` points takes, one entry an array (what `memory::reserve`
    /// sums).
    pub(crate) fn bytes_for(most: usize) -> [usize; 3] {
        let word = most.saturating_mul(size_of::<u32>());
        [most.saturating_mul(2 * size_of::<f64>()), word, word]
    }

    pub(crate) fn with_capacity(most: usize) -> Points {
        Points {
            positions: Reserved(Vec::with_capacity(2 * most)),
            parents: Reserved(Vec::with_capacity(most)),
            groups: Reserved(Vec::with_capacity(most)),
        }
    }

    /// Append a point; its index.
    #[inline]
    pub(crate) fn push(&mut self, x: f64, y: f64, parent: u32, group: u32) -> Point {
        let index = self.parents.len() as u32;
        self.positions.extend_from_slice(&[x, y]);
        self.parents.push(parent);
        self.groups.push(group);
        Point {
            index,
            x,
            y,
            parent,
            group,
        }
    }

    pub(crate) fn clear(&mut self) {
        self.positions.clear();
        self.parents.clear();
        self.groups.clear();
    }

    #[inline]
    pub(crate) fn len(&self) -> usize {
        self.parents.len()
    }

    #[inline]
    pub(crate) fn xy(&self, i: u32) -> (f64, f64) {
        (
            self.positions[2 * i as usize],
            self.positions[2 * i as usize + 1],
        )
    }

    /// Point `i`, or `None` past the end.
    pub(crate) fn get(&self, i: usize) -> Option<Point> {
        let parent = *self.parents.get(i)?;
        Some(Point {
            index: i as u32,
            x: self.positions[2 * i],
            y: self.positions[2 * i + 1],
            parent,
            group: self.groups[i],
        })
    }

    /// Bytes held (the arrays' capacity, which never changes after the build).
    pub(crate) fn bytes(&self) -> usize {
        self.positions.capacity() * size_of::<f64>()
            + (self.parents.capacity() + self.groups.capacity()) * size_of::<u32>()
    }
}
