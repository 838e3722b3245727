//! The wasm build's allocator (feature `small-alloc`): one address-ordered free list that keeps
//! small blocks at the bottom of memory and large ones at the top.
//!
//! Why not lol_alloc's free list, which this replaced: it carved every request from the top
//! free block that fitted. A page that makes large samplers one after another, with small ones
//! made in between and kept, then had each small sampler land above the large one alive at the
//! time; freeing the large one left a hole under it, which the next, larger, sampler did not
//! fit, so memory grew by a whole sampler each time: 359 MiB of wasm memory for a peak live set
//! of 69 MiB (`tools/fragmentation.mjs`). Here small requests take the lowest block that fits,
//! from its start, and large ones the highest, from its end, so the large come and go at the
//! top, next to where memory grows, and a larger one grows memory only by what it lacks:
//!
//! ```text
//!   0 ──────────────────────────────────────────────────────────────────────── memory end
//!   | small | small | small | ...free...    |  the large sampler of the moment  |
//!   bottom-first, from a block's start  →    ←  top-first, from a block's end; grows here
//! ```
//!
//! One exception: a reservation. A sampler asks for all its bytes as one block, gives it back,
//! then makes its arrays (src/sampler.rs); a large block given back before anything else was
//! asked for is taken for such a reservation, and the next requests, small ones too, are carved
//! from the end of the hole it left until its bytes are spent. So a sampler lies in one piece,
//! and freed, leaves a hole its twin fits, wherever it sat, even when memory cannot grow.
//!
//! Blocks are multiples of the node size (8 bytes in wasm32) and freed blocks merge with their
//! neighbours. Every operation walks the free list, which stays short: a sampler is a handful of
//! allocations, all made when it is built.

// One thread is assumed throughout (the `Sync` below): a threaded wasm build must not get this
// allocator. As talc's documented wasm setup does, but as an error rather than a silent skip.
#[cfg(all(target_family = "wasm", target_feature = "atomics"))]
compile_error!(
    "src/heap.rs (feature `small-alloc`) is single-threaded: build without `small-alloc` for a wasm target with atomics"
);

use core::alloc::{GlobalAlloc, Layout};
use core::cell::UnsafeCell;
use core::ptr::null_mut;

/// A wasm page.
pub(crate) const PAGE: usize = 65536;

/// Requests at least this large are placed at the top of memory, smaller ones at the bottom.
pub(crate) const LARGE: usize = 1 << 20;

/// Where memory comes from: the wasm instruction, or (in the tests) an arena.
pub(crate) trait Grow {
    /// Address one past the last byte of memory.
    fn end(&self) -> usize;
    /// Add `pages` pages at the end; false if memory cannot grow.
    fn grow(&self, pages: usize) -> bool;
}

/// A free block, stored in the block itself.
#[repr(C)]
struct Free {
    next: *mut Free,
    size: usize,
}

const NODE: usize = size_of::<Free>();

/// The allocator: free blocks in ascending address order.
pub(crate) struct FreeList<G> {
    head: UnsafeCell<*mut Free>,
    grower: G,
    /// The address of the last block handed out (0: none), to recognise a reservation: a large
    /// block given back before anything else was asked for (see [`Reserved`]).
    last: UnsafeCell<usize>,
    /// The hole a reservation left, while its bytes are being asked for again.
    reserved: UnsafeCell<Reserved>,
}

/// A reservation's hole: the free block starting at `start`, from whose end the next `budget`
/// bytes are carved, small requests too, so that what was reserved as one block is laid out as
/// one block again (src/sampler.rs asks for a sampler's every byte at once, gives it back, then
/// makes its arrays). Without this the sampler's small arrays went to the bottom of memory and
/// left their bytes free at the foot of its hole, where other samplers' small arrays landed;
/// freed, the sampler then left two holes, neither of which fitted its twin (issue 34).
#[derive(Clone, Copy)]
struct Reserved {
    start: usize,
    budget: usize,
}

impl<G> FreeList<G> {
    pub(crate) const fn new(grower: G) -> Self {
        FreeList {
            head: UnsafeCell::new(null_mut()),
            grower,
            last: UnsafeCell::new(0),
            reserved: UnsafeCell::new(Reserved {
                start: 0,
                budget: 0,
            }),
        }
    }
}

/// A request's size as a block: at least a node, a multiple of a node.
fn block(layout: Layout) -> usize {
    layout.size().max(NODE).next_multiple_of(NODE)
}

impl<G: Grow> FreeList<G> {
    /// Carve `size` bytes aligned to `align` out of a free block: the lowest that fits, from its
    /// start, or (`large`) the highest that fits, from its end. Null if none fits.
    ///
    /// # Safety
    /// The free list must be well formed (only this type touches it).
    #[inline(never)]
    unsafe fn take(&self, size: usize, align: usize, large: bool) -> *mut u8 {
        // SAFETY (whole body): every pointer walked is a free block this list owns.
        unsafe {
            let mut link: *mut *mut Free = self.head.get();
            let (mut chosen, mut at) = (null_mut::<*mut Free>(), 0);
            while !(*link).is_null() {
                let (start, end) = (*link as usize, *link as usize + (**link).size);
                if large {
                    if end - start >= size {
                        let p = (end - size) & !(align - 1);
                        if p >= start {
                            (chosen, at) = (link, p);
                        }
                    }
                } else {
                    let p = start.next_multiple_of(align);
                    if p + size <= end {
                        (chosen, at) = (link, p);
                        break;
                    }
                }
                link = &raw mut (**link).next;
            }
            if chosen.is_null() {
                return null_mut();
            }
            self.carve(chosen, at, size)
        }
    }

    /// Hand out `[at, at + size)` of the free block `*link`, which holds it.
    ///
    /// # Safety
    /// `link` points at a link of the well-formed free list; the range lies in its block.
    unsafe fn carve(&self, chosen: *mut *mut Free, at: usize, size: usize) -> *mut u8 {
        // SAFETY (whole body): `chosen` links a free block this list owns, holding the range.
        unsafe {
            // [start, at) stays free, [at, at + size) is the caller's, [at + size, end) is free.
            let b = *chosen;
            let (start, end, next) = (b as usize, b as usize + (*b).size, (*b).next);
            let mut after = next;
            if at + size < end {
                let t = (at + size) as *mut Free;
                (*t).next = next;
                (*t).size = end - at - size;
                after = t;
            }
            if at > start {
                (*b).size = at - start;
                (*b).next = after;
            } else {
                *chosen = after;
            }
            at as *mut u8
        }
    }

    /// `size` bytes from the end of a reservation's hole while its budget lasts; null (and the
    /// reservation over) otherwise.
    ///
    /// # Safety
    /// As [`take`](FreeList::take).
    unsafe fn take_reserved(&self, size: usize, align: usize) -> *mut u8 {
        // SAFETY (whole body): one thread; every pointer walked is a free block this list owns.
        unsafe {
            let r = &mut *self.reserved.get();
            if r.budget < size {
                r.budget = 0;
                return null_mut();
            }
            let mut link: *mut *mut Free = self.head.get();
            while !(*link).is_null() && (*link as usize) < r.start {
                link = &raw mut (**link).next;
            }
            let b = *link;
            if !b.is_null() && b as usize == r.start {
                let at = (b as usize + (*b).size).wrapping_sub(size) & !(align - 1);
                if (*b).size >= size && at >= r.start {
                    r.budget -= size;
                    return self.carve(link, at, size);
                }
            }
            r.budget = 0;
            null_mut()
        }
    }

    /// Return `[ptr, ptr + size)` to the list, merged with the free blocks it touches; the
    /// start of the free block that now holds it.
    ///
    /// # Safety
    /// The range must be unused memory of `size` bytes (a multiple of a node), aligned to a node.
    #[inline(never)]
    unsafe fn give(&self, ptr: *mut u8, size: usize) -> usize {
        // SAFETY (whole body): `ptr` is ours to write a node into; the list is well formed.
        unsafe {
            let p = ptr as usize;
            let (mut prev, mut cur) = (null_mut::<Free>(), *self.head.get());
            while !cur.is_null() && (cur as usize) < p {
                (prev, cur) = (cur, (*cur).next);
            }
            let node = ptr as *mut Free;
            (*node).size = size;
            (*node).next = cur;
            if !cur.is_null() && p + size == cur as usize {
                (*node).size += (*cur).size;
                (*node).next = (*cur).next;
            }
            if prev.is_null() {
                *self.head.get() = node;
            } else if prev as usize + (*prev).size == p {
                (*prev).size += (*node).size;
                (*prev).next = (*node).next;
                return prev as usize;
            } else {
                (*prev).next = node;
            }
            p
        }
    }

    /// Grow memory by enough pages for `size` bytes aligned to `align`, counting a free block
    /// that already reaches the end of memory (the new pages merge with it).
    ///
    /// # Safety
    /// As [`take`](FreeList::take).
    unsafe fn more(&self, size: usize, align: usize) -> bool {
        let end = self.grower.end();
        // SAFETY: walking our own list.
        let tail = unsafe {
            let mut b = *self.head.get();
            while !b.is_null() && !(*b).next.is_null() {
                b = (*b).next;
            }
            if !b.is_null() && b as usize + (*b).size == end {
                (*b).size
            } else {
                0
            }
        };
        let pages = (size + align).saturating_sub(tail).div_ceil(PAGE).max(1);
        if !self.grower.grow(pages) {
            return false;
        }
        // SAFETY: the new pages are unused, page-aligned, a multiple of a node.
        unsafe { self.give(end as *mut u8, pages * PAGE) };
        true
    }
}

// SAFETY: blocks handed out are disjoint, at least `layout.size()` long and aligned to
// `layout.align()` (a node at least); one thread (wasm32 without atomics), so no races.
unsafe impl<G: Grow> GlobalAlloc for FreeList<G> {
    // Out of line: inlined, the free-list walk was copied into every `Drop`.
    #[inline(never)]
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let (size, align) = (block(layout), layout.align().max(NODE));
        let large = size >= LARGE;
        // SAFETY: the list is only touched here and in `dealloc`.
        unsafe {
            let mut p = self.take_reserved(size, align);
            if p.is_null() {
                p = self.take(size, align, large);
            }
            if p.is_null() && self.more(size, align) {
                p = self.take(size, align, large);
            }
            *self.last.get() = p as usize;
            p
        }
    }

    #[inline(never)]
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        let size = block(layout);
        // SAFETY: `ptr` came from `alloc` with this layout, so it spans `block(layout)` bytes;
        // one thread, so the cells are ours.
        unsafe {
            let start = self.give(ptr, size);
            // A large block given back before anything else was asked for: a reservation.
            if size >= LARGE && *self.last.get() == ptr as usize {
                *self.reserved.get() = Reserved {
                    start,
                    budget: size,
                };
            }
            *self.last.get() = 0;
        }
    }
}

// SAFETY: wasm32 without atomics runs one thread; the tests use one allocator per thread.
unsafe impl<G> Sync for FreeList<G> {}

/// The wasm memory itself.
#[cfg(target_arch = "wasm32")]
pub(crate) struct Wasm;

#[cfg(target_arch = "wasm32")]
impl Grow for Wasm {
    fn end(&self) -> usize {
        core::arch::wasm32::memory_size(0) * PAGE
    }
    fn grow(&self, pages: usize) -> bool {
        core::arch::wasm32::memory_grow(0, pages) != usize::MAX
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use core::cell::Cell;
    use rand::{Rng, SeedableRng};
    use std::vec::Vec;

    /// Memory for the tests: a page-aligned arena of `cap` pages, of which `used` are "grown".
    struct Arena {
        base: usize,
        used: Cell<usize>,
        cap: usize,
        _keep: Vec<u8>,
    }

    impl Arena {
        fn new(cap: usize) -> Arena {
            let keep = vec![0u8; (cap + 1) * PAGE];
            let base = (keep.as_ptr() as usize).next_multiple_of(PAGE);
            Arena {
                base,
                used: Cell::new(0),
                cap,
                _keep: keep,
            }
        }
    }

    impl Grow for &Arena {
        fn end(&self) -> usize {
            self.base + self.used.get() * PAGE
        }
        fn grow(&self, pages: usize) -> bool {
            if self.used.get() + pages > self.cap {
                return false;
            }
            self.used.set(self.used.get() + pages);
            true
        }
    }

    /// Random allocations and frees, sizes from 1 byte to 3 MB and alignments up to 4 KB: every
    /// live block inside the arena, aligned, and disjoint from every other; their bytes intact.
    #[test]
    fn blocks_are_disjoint_aligned_and_intact() {
        let arena = Arena::new(512);
        let heap = FreeList::new(&arena);
        let mut rng = rand::rngs::Xoshiro256PlusPlus::seed_from_u64(1);
        let mut live: Vec<(*mut u8, Layout, u8)> = Vec::new();
        // `make test-slow` runs it at 10× (POISSON_TREE_SOAK=10).
        let times: u32 = std::env::var("POISSON_TREE_SOAK")
            .ok()
            .and_then(|v| v.parse().ok())
            .unwrap_or(1);
        std::eprintln!("heap churn: {} random operations", 20_000 * times);
        for step in 0..20_000 * times {
            if live.len() < 40 && (live.is_empty() || rng.next_u32() % 3 != 0) {
                let size = match rng.next_u32() % 4 {
                    0 => 1 + rng.next_u32() as usize % 64,
                    1 => 1 + rng.next_u32() as usize % 4096,
                    2 => 1 + rng.next_u32() as usize % 200_000,
                    _ => LARGE + rng.next_u32() as usize % (2 * LARGE),
                };
                let align = 1 << (rng.next_u32() % 13);
                let layout = Layout::from_size_align(size, align).unwrap();
                // SAFETY: a non-zero size.
                let p = unsafe { heap.alloc(layout) };
                if p.is_null() {
                    continue; // the arena is full: fine, as long as nothing is corrupted
                }
                assert_eq!(p as usize % align, 0, "alignment");
                assert!(
                    p as usize >= arena.base && p as usize + size <= Grow::end(&&arena),
                    "outside memory"
                );
                let tag = step as u8;
                // SAFETY: the block is ours, `size` bytes.
                unsafe { core::ptr::write_bytes(p, tag, size) };
                live.push((p, layout, tag));
            } else {
                let (p, layout, tag) = live.swap_remove(rng.next_u32() as usize % live.len());
                // SAFETY: ours, `layout.size()` bytes.
                let bytes = unsafe { core::slice::from_raw_parts(p, layout.size()) };
                assert!(bytes.iter().all(|&b| b == tag), "a block was overwritten");
                // SAFETY: allocated with this layout.
                unsafe { heap.dealloc(p, layout) };
            }
        }
    }

    /// Freeing everything merges the free list back into one block: nothing is lost.
    #[test]
    fn freeing_everything_leaves_one_block() {
        let arena = Arena::new(64);
        let heap = FreeList::new(&arena);
        let layouts: Vec<Layout> = (1..200)
            .map(|i| Layout::from_size_align(i * 97, 8).unwrap())
            .collect();
        // SAFETY: non-zero sizes; each freed once with its own layout.
        let ptrs: Vec<*mut u8> = layouts.iter().map(|&l| unsafe { heap.alloc(l) }).collect();
        // Every other block first, then the rest: each of the second half merges both ways.
        for start in [0, 1] {
            for (&p, &l) in ptrs.iter().zip(&layouts).skip(start).step_by(2) {
                // SAFETY: allocated with this layout, freed once.
                unsafe { heap.dealloc(p, l) };
            }
        }
        // SAFETY: reading our own list.
        let (first, size) = unsafe { (*heap.head.get(), (**heap.head.get()).size) };
        assert!(unsafe { (*first).next }.is_null(), "one free block");
        assert_eq!(size, arena.used.get() * PAGE);
    }

    /// The pattern that fragmented lol_alloc (the module docs): large blocks of varying size
    /// made and freed one after another, a small one made in between each time and kept. Memory
    /// must stay within 1.25× of the most that was live at once (lol_alloc's held several
    /// times that: docs/performance.md, Fragmentation and the allocator).
    #[test]
    fn large_blocks_coming_and_going_between_kept_small_ones_do_not_fragment() {
        let arena = Arena::new(8192);
        let heap = FreeList::new(&arena);
        let (mut kept, mut peak) = (0usize, 0usize);
        for i in 0..48usize {
            let big = Layout::from_size_align((14 + 7 * (i % 5) + 3 * (i % 3)) << 20, 8).unwrap();
            let small = Layout::from_size_align(300_000 + 1000 * i, 8).unwrap();
            // SAFETY: non-zero sizes; the large block freed once with its layout.
            let b = unsafe { heap.alloc(big) };
            let s = unsafe { heap.alloc(small) };
            assert!(!b.is_null() && !s.is_null());
            kept += small.size();
            peak = peak.max(kept + big.size());
            unsafe { heap.dealloc(b, big) };
        }
        let used = arena.used.get() * PAGE;
        assert!(
            used as f64 <= 1.25 * peak as f64,
            "{used} bytes of memory for a peak of {peak}"
        );
    }

    /// One sampler as src/wasm.rs and src/sampler.rs make it: the binding's box, then every
    /// byte reserved at once and given back, then the arrays, large and small, in the order
    /// they are made. Its blocks (the box first); empty if any request failed.
    fn sampler(heap: &FreeList<&Arena>, cells: usize) -> Vec<(*mut u8, Layout)> {
        let most = cells / 2 + 7;
        let l = |size: usize, align: usize| Layout::from_size_align(size, align).unwrap();
        let arrays = [
            l(4 * cells, 4), // the grid's cells
            l(4 * cells, 4), // their x
            l(4 * cells, 4), // their y
            l(4096, 8),      // the compass
            l(16 * most, 8), // positions
            l(4 * most, 4),  // parents
            l(4 * most, 4),  // groups
            l(4 * most, 4),  // the active list
            l(776, 8),       // the neighbour scratch
        ];
        let need: usize = arrays.iter().map(|&a| block(a)).sum();
        let mut got = Vec::new();
        // SAFETY: non-zero sizes; the reservation freed at once with its own layout.
        unsafe {
            let slot = l(264, 8);
            let p = heap.alloc(slot);
            if p.is_null() {
                return got;
            }
            got.push((p, slot));
            let probe = heap.alloc(l(need, 1));
            if probe.is_null() {
                drop_all(heap, &mut got);
                return got;
            }
            heap.dealloc(probe, l(need, 1));
            for a in arrays {
                let p = heap.alloc(a);
                assert!(!p.is_null(), "the reservation fitted, so its arrays must");
                got.push((p, a));
            }
        }
        got
    }

    fn drop_all(heap: &FreeList<&Arena>, blocks: &mut Vec<(*mut u8, Layout)>) {
        for (p, l) in blocks.drain(..) {
            // SAFETY: each allocated with this layout, freed once.
            unsafe { heap.dealloc(p, l) };
        }
    }

    /// Issue 34 (F2): samplers of one size made until memory is full, with a small block kept
    /// after each (a trace buffer, say); one of them freed, first, middle or last, and its twin
    /// made. Below the ceiling memory grows by less than 1 MiB for the twin; at the ceiling the
    /// twin fits. It failed for the first one: its small arrays left free bytes at the foot of
    /// its hole, the others' small blocks landed there, and the hole left was too small.
    #[test]
    fn a_freed_samplers_hole_fits_its_twin_first_middle_or_last_below_and_at_the_ceiling() {
        let cells = 700_001;
        // The ceiling: what nine samplers take, and half a sampler more.
        let roomy = Arena::new(4096);
        let probe = FreeList::new(&roomy);
        for _ in 0..9 {
            assert!(!sampler(&probe, cells).is_empty());
            // SAFETY: a non-zero size, kept.
            assert!(!unsafe { probe.alloc(Layout::from_size_align(16_384, 8).unwrap()) }.is_null());
        }
        let full = roomy.used.get() + roomy.used.get() / 18;
        for ceiling in [false, true] {
            for which in [0, 4, 8] {
                let arena = Arena::new(if ceiling { full } else { 4096 });
                let heap = FreeList::new(&arena);
                let mut made = Vec::new();
                loop {
                    let s = sampler(&heap, cells);
                    if s.is_empty() || (!ceiling && made.len() == 9) {
                        break;
                    }
                    made.push(s);
                    // SAFETY: a non-zero size, kept to the end.
                    assert!(
                        !unsafe { heap.alloc(Layout::from_size_align(16_384, 8).unwrap()) }
                            .is_null()
                    );
                }
                assert_eq!(
                    made.len(),
                    9,
                    "the arena holds nine samplers (ceiling: {ceiling})"
                );
                let before = arena.used.get() * PAGE;
                drop_all(&heap, &mut made[which]);
                let twin = sampler(&heap, cells);
                let grew = arena.used.get() * PAGE - before;
                assert!(
                    !twin.is_empty(),
                    "sampler {which} freed at the ceiling: its twin does not fit"
                );
                assert!(
                    grew < 1 << 20,
                    "sampler {which} freed: memory grew by {grew} bytes for its twin"
                );
            }
        }
    }
}
