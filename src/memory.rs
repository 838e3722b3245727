//! The one up-front reservation: every allocation a sampler will make, asked for at once.
//!
//! If the sum fits, it is freed and the sampler's arrays are carved from the block it leaves
//! (one thread, and a first-fit free list in wasm, src/heap.rs), so none of them can fail; if
//! not, [`Error::OutOfMemory`] with the sum, and nothing was allocated. One fallible call
//! instead of one per array kept the cleanup code of partial failures out of the `.wasm`. The
//! sum is exact, each allocation rounded to 8 bytes as src/heap.rs rounds it, so a freed
//! sampler's hole fits the next one of its size: an estimate with slack would not fit, and
//! memory would grow instead.

use alloc::vec::Vec;

use crate::Error;

/// `bytes` rounded up to the allocator's 8-byte unit (saturating).
#[inline]
fn r8(bytes: usize) -> usize {
    bytes.saturating_add(7) & !7
}

/// The sum of `parts` (each one allocation), each rounded to 8 bytes, saturating.
pub(crate) fn total<'a>(parts: impl IntoIterator<Item = &'a usize>) -> usize {
    parts
        .into_iter()
        .fold(0usize, |a, &b| a.saturating_add(r8(b)))
}

/// Reserve and release [`total`]`(parts)` bytes at once: `Ok` if they fit.
pub(crate) fn reserve<'a>(parts: impl IntoIterator<Item = &'a usize>) -> Result<(), Error> {
    let need = total(parts);
    Vec::<u8>::new()
        .try_reserve_exact(need)
        .map_err(|_| Error::OutOfMemory(need))
}

/// What a neighbourhood will allocate, worked out before anything is: the most points the
/// domain holds (the point store and the frontier take room for them), the bytes of each of its
/// own allocations, and whether its frontier picks a step early (frontier.rs).
pub(crate) struct Plan {
    pub(crate) most: usize,
    pub(crate) bytes: [usize; 6],
    pub(crate) look_ahead: bool,
}

/// A `Vec` whose room is taken up front (Oler's bound), and which keeps that room when it is
/// cloned: a derived clone has room only for what it holds, so a cloned sampler reallocated as
/// it grew and `memory_bytes` changed under it.
#[derive(Debug, Default)]
pub(crate) struct Reserved<T>(pub(crate) Vec<T>);

impl<T: Clone> Clone for Reserved<T> {
    fn clone(&self) -> Self {
        let mut v = Vec::with_capacity(self.0.capacity());
        v.extend_from_slice(&self.0);
        Reserved(v)
    }
}

impl<T> core::ops::Deref for Reserved<T> {
    type Target = Vec<T>;
    fn deref(&self) -> &Vec<T> {
        &self.0
    }
}

impl<T> core::ops::DerefMut for Reserved<T> {
    fn deref_mut(&mut self) -> &mut Vec<T> {
        &mut self.0
    }
}
