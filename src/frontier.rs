//! The frontier: the active list (the points that may still grow), the dense scheme's heading
//! for each of its entries, and the classic look-ahead pick (the variable sampler's). A sampler
//! asks it which point a step grows and tells it what the step did; it holds indices only,
//! never positions.

use alloc::vec::Vec;

use crate::candidates;
use crate::memory::Reserved;

/// The dense scheme's per-active-point state.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Heading {
    /// Unit direction of the next candidate; `(0, 0)` for a seed not yet picked.
    pub(crate) u: (f64, f64),
    /// Tries used so far, out of `k`.
    pub(crate) spent: u32,
    /// The direction the point grew in from its parent, in 1/32767ths (`[0, 0]` for a seed
    /// or a point added with [`Sampler::add_point`](crate::Sampler::add_point)): what the
    /// fixed-radius dense step tests candidates against before the grid ([`Behind`] in
    /// src/scheme/dense.rs). Four bytes that were padding.
    ///
    /// [`Behind`]: crate::scheme::dense::Behind
    pub(crate) back: [i16; 2],
}

// `back` took what was padding: a dense point's memory is as docs/performance.md (Memory) says.
const _: () = assert!(size_of::<Heading>() == 24);

impl Heading {
    /// A point's state before its first pick: it grew in direction `u` (a unit vector, or
    /// `(0, 0)` for a seed).
    pub(crate) fn new(u: (f64, f64)) -> Heading {
        // Truncated: off by under 1/32767 a component, which `BEHIND`'s margin covers.
        Heading {
            u,
            spent: 0,
            back: [(u.0 * 32767.0) as i32 as i16, (u.1 * 32767.0) as i32 as i16],
        }
    }
}

/// No early pick: the next step draws its active point itself.
const NO_AHEAD: u32 = u32::MAX;

/// A step's pick: the slot of the active list it grows, and the next step's early pick
/// (`NO_AHEAD` when there is none; the list's length stands for the child this step may add).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Pick {
    pub(crate) slot: usize,
    ahead: u32,
}

#[derive(Debug, Clone)]
pub(crate) struct Frontier {
    active: Reserved<u32>,
    /// Dense only: one per entry of `active`, in the same order.
    headings: Reserved<Heading>,
    dense: bool,
    /// Whether steps draw the next step's pick early (the variable sampler's large classic grids:
    /// `LOOK_AHEAD_CELLS` in src/variable.rs; the fixed radius's banded grid goes without).
    look_ahead: bool,
    /// The slot the next step picks, drawn one step early.
    ahead: u32,
}

impl Frontier {
    /// Room for `most` entries, never reallocated.
    pub(crate) fn with_capacity(most: usize, dense: bool, look_ahead: bool) -> Frontier {
        Frontier {
            active: Reserved(Vec::with_capacity(most)),
            headings: Reserved(Vec::with_capacity(if dense { most } else { 0 })),
            dense,
            look_ahead,
            ahead: NO_AHEAD,
        }
    }

    /// The bytes a frontier for `most` entries takes.
    pub(crate) fn bytes_for(most: usize, dense: bool) -> [usize; 2] {
        [
            most.saturating_mul(size_of::<u32>()),
            if dense {
                most.saturating_mul(size_of::<Heading>())
            } else {
                0
            },
        ]
    }

    /// For the white-box tests: whether it looks ahead, and the early pick pending.
    #[cfg(test)]
    pub(crate) fn looks_ahead(&self) -> bool {
        self.look_ahead
    }

    #[cfg(test)]
    pub(crate) fn pending(&self) -> u32 {
        self.ahead
    }

    pub(crate) fn active(&self) -> &[u32] {
        &self.active
    }

    /// This step's slot, uniform over the list (or the early pick drawn for it), and, on large
    /// classic grids, the next step's early pick, drawn now so that its neighbourhood can be
    /// fetched from memory while this step runs: uniform over this list plus slot `n`, the child
    /// this step may add. [`retire`](Frontier::retire) keeps every pick exactly uniform over the
    /// active list of its own step.
    #[inline(always)]
    pub(crate) fn pick(&mut self, rng: &mut candidates::Gen) -> Pick {
        let n = self.active.len() as u32;
        let slot = if self.ahead < n {
            self.ahead
        } else {
            candidates::below(rng, n)
        } as usize;
        let ahead = if self.look_ahead {
            candidates::below(rng, n + 1)
        } else {
            NO_AHEAD
        };
        Pick { slot, ahead }
    }

    /// The point in a slot.
    #[inline(always)]
    pub(crate) fn point(&self, slot: usize) -> u32 {
        self.active[slot]
    }

    /// The point the next step will grow, when the early pick is one already in the list.
    #[inline(always)]
    pub(crate) fn early(&self, pick: Pick) -> Option<u32> {
        self.active.get(pick.ahead as usize).copied()
    }

    #[inline(always)]
    pub(crate) fn heading(&self, slot: usize) -> Heading {
        self.headings[slot]
    }

    #[inline(always)]
    pub(crate) fn set_heading(&mut self, slot: usize, h: Heading) {
        self.headings[slot] = h;
    }

    /// The step grew its point: the early pick stands.
    #[inline(always)]
    pub(crate) fn grew(&mut self, pick: Pick) {
        self.ahead = pick.ahead;
    }

    /// The step retired its point. An early pick of the child that never came, or of the point
    /// retired, is dropped (the next step draws afresh); one of the last entry follows it into
    /// the retired one's slot (`swap_remove`); the others stay uniform over what remains.
    #[inline(always)]
    pub(crate) fn retire(&mut self, pick: Pick) {
        let n = self.active.len() as u32;
        self.active.swap_remove(pick.slot);
        if self.dense {
            self.headings.swap_remove(pick.slot);
        }
        self.ahead = if pick.ahead == n || pick.ahead as usize == pick.slot {
            NO_AHEAD
        } else if pick.ahead == n - 1 {
            pick.slot as u32
        } else {
            pick.ahead
        };
    }

    /// A new point, active; `heading` is the dense scheme's start direction.
    #[inline(always)]
    pub(crate) fn add(&mut self, index: u32, heading: (f64, f64)) {
        if self.dense {
            self.headings.push(Heading::new(heading));
        }
        self.active.push(index);
    }

    /// A point came from outside a step (a seed): the early pick was uniform over the list
    /// without it, so it is dropped.
    pub(crate) fn forget_pick(&mut self) {
        self.ahead = NO_AHEAD;
    }

    pub(crate) fn clear(&mut self) {
        self.active.clear();
        self.headings.clear();
        self.ahead = NO_AHEAD;
    }

    /// The bytes held (capacity, which never changes).
    pub(crate) fn bytes(&self) -> usize {
        self.active.capacity() * size_of::<u32>() + self.headings.capacity() * size_of::<Heading>()
    }
}
