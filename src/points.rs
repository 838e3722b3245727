//! The one point store: positions, parents and groups, flat, indexed by point.
//!
//! ```text
//!   point i:  x = positions[2i], y = positions[2i + 1], parent = parents[i] (NO_PARENT for a
//!             seed; always < i otherwise), group = groups[i]
//!   in D dimensions (src/coords.rs): coordinate k at positions[D·i + k]
//! ```
//!
//! Room for every point the domain can hold is taken when the sampler is built (Oler's bound,
//! `Domain::max_points`), so a push never reallocates.

use alloc::vec::Vec;

use crate::coords::Coords;
use crate::memory::Reserved;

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
    pub(crate) fn bytes_for(most: usize, dims: usize) -> [usize; 3] {
        let word = most.saturating_mul(size_of::<u32>());
        [most.saturating_mul(dims * size_of::<f64>()), word, word]
    }

    /// Room for `most` points of `dims` coordinates.
    pub(crate) fn with_capacity(most: usize, dims: usize) -> Points {
        Points {
            positions: Reserved(Vec::with_capacity(dims * most)),
            parents: Reserved(Vec::with_capacity(most)),
            groups: Reserved(Vec::with_capacity(most)),
        }
    }

    /// Append a point.
    #[inline]
    pub(crate) fn push<P: Coords>(&mut self, at: P, parent: u32, group: u32) {
        at.write(&mut self.positions);
        self.parents.push(parent);
        self.groups.push(group);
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

    /// The position of point `i`, of `P`'s dimension.
    #[inline(always)]
    pub(crate) fn at<P: Coords>(&self, i: u32) -> P {
        P::read(&self.positions, i as usize)
    }

    #[inline]
    pub(crate) fn xy(&self, i: u32) -> (f64, f64) {
        (
            self.positions[2 * i as usize],
            self.positions[2 * i as usize + 1],
        )
    }

    /// Point `i`, or `None` past the end.
    pub(crate) fn get<P: Coords>(&self, i: usize) -> Option<P::Point> {
        let parent = *self.parents.get(i)?;
        Some(P::read(&self.positions, i).point(i as u32, parent, self.groups[i]))
    }

    /// Bytes held (the arrays' capacity, which never changes after the build).
    pub(crate) fn bytes(&self) -> usize {
        self.positions.capacity() * size_of::<f64>()
            + (self.parents.capacity() + self.groups.capacity()) * size_of::<u32>()
    }
}
