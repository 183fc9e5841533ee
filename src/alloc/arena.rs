//! The allocator a small command starts on: blocks of a few size classes cut from one region
//! of the binary's zeroed data, each class with a free list.
//!
//! A compile of the lecture's program allocates about 1 900 blocks, 300 KB in all, at most
//! 75 KB at once. glibc's allocator spent 370 000 instructions on them (14 % of the process;
//! about 200 a block, most in its bins and consolidation), talc's 110 a block and mimalloc
//! needs an arena set up first (src/alloc.rs). Here a block costs about 15: its size class
//! is two shifts, its block comes off the class's free list or the end of what was ever used,
//! and going back pushes it on that list. Nothing is ever returned to the system, and
//! nothing needs setting up: the region is `.bss`, pages the kernel maps zeroed on first
//! touch, so the process touches about as many pages as its peak in live blocks.
//!
//! What the arena does not take, its caller gets elsewhere (the system allocator or
//! mimalloc): alignments over 16, blocks over 1 MiB, anything once the region is used up,
//! and an allocation made while another thread holds the arena's lock (it is never waited
//! for; a free or a reallocation of an arena block waits, for a few instructions).

use std::cell::UnsafeCell;
use std::sync::atomic::{AtomicBool, Ordering};

/// The region's size. Large enough for any command that stays on the arena (sources under
/// `MIMALLOC_FROM_BYTES`); it costs address space only, and pages only as far as used.
pub(super) const BYTES: usize = 16 << 20;

/// Every block's alignment, and the step between the smallest classes.
pub(super) const ALIGN: usize = 16;

/// The largest block the arena gives out.
pub(super) const LARGEST: usize = 1 << 20;

/// Classes of 16 to 1 024 bytes in steps of 16, then four to each doubling up to [`LARGEST`].
const CLASSES: usize = 64 + 4 * (LARGEST.trailing_zeros() as usize - 10);

/// The region, aligned for the largest class's step.
#[repr(C, align(4096))]
struct Region(UnsafeCell<[u8; BYTES]>);

// SAFETY: every access to the region goes through the lock in `STATE`.
#[allow(unsafe_code)]
unsafe impl Sync for Region {}

static REGION: Region = Region(UnsafeCell::new([0; BYTES]));

/// The bump offset and the free lists, behind a spin lock.
struct State {
    locked: AtomicBool,
    inner: UnsafeCell<Inner>,
}

struct Inner {
    /// Offset of the end of the blocks handed out from the region's start (free or not).
    used: usize,
    /// Offset from which the region was never handed out, so still reads as zero.
    clean: usize,
    /// Per class, the first free block (null: none); each free block holds the next.
    free: [*mut u8; CLASSES],
}

// SAFETY: `inner` is only touched while `locked` is held (see `Guard`).
#[allow(unsafe_code)]
unsafe impl Sync for State {}

static STATE: State = State {
    locked: AtomicBool::new(false),
    inner: UnsafeCell::new(Inner {
        used: 0,
        clean: 0,
        free: [std::ptr::null_mut(); CLASSES],
    }),
};

/// The held lock; releases it when dropped.
struct Guard;

impl Guard {
    /// Takes the lock if it is free.
    fn try_take() -> Option<Self> {
        STATE
            .locked
            .compare_exchange(false, true, Ordering::Acquire, Ordering::Relaxed)
            .is_ok()
            .then_some(Guard)
    }

    /// Takes the lock, spinning until it is free.
    fn take() -> Self {
        loop {
            if let Some(guard) = Self::try_take() {
                return guard;
            }
            std::hint::spin_loop();
        }
    }

    #[allow(unsafe_code, clippy::mut_from_ref)]
    fn inner(&mut self) -> &mut Inner {
        // SAFETY: this guard holds the lock, and borrows of it end before it is dropped.
        unsafe { &mut *STATE.inner.get() }
    }
}

impl Drop for Guard {
    fn drop(&mut self) {
        STATE.locked.store(false, Ordering::Release);
    }
}

/// The first byte of the region.
fn base() -> *mut u8 {
    REGION.0.get().cast::<u8>()
}

/// Whether `ptr` lies in the region (and so is the arena's to free).
pub(super) fn holds(ptr: *mut u8) -> bool {
    (ptr as usize).wrapping_sub(base() as usize) < BYTES
}

/// The class of a block of `size` bytes and its block size; `None` over [`LARGEST`].
pub(super) fn class_of(size: usize) -> Option<(usize, usize)> {
    if size <= 1024 {
        let steps = size.max(1).div_ceil(ALIGN);
        return Some((steps - 1, steps * ALIGN));
    }
    if size > LARGEST {
        return None;
    }
    // 2^e < size <= 2^(e+1), e >= 10: four classes of 2^(e-2) steps.
    let e = (usize::BITS - 1 - (size - 1).leading_zeros()) as usize;
    let step = 1 << (e - 2);
    let quarters = size.div_ceil(step);
    Some((64 + 4 * (e - 10) + quarters - 5, quarters * step))
}

impl Inner {
    /// A block of class `class` (`block` bytes), and whether it is fresh (still zero).
    fn take(&mut self, class: usize, block: usize) -> Option<(*mut u8, bool)> {
        let head = self.free[class];
        if !head.is_null() {
            // SAFETY: a free block of this class holds the next one's address at its start.
            #[allow(unsafe_code)]
            let next = unsafe { head.cast::<*mut u8>().read() };
            self.free[class] = next;
            return Some((head, false));
        }
        if block > BYTES - self.used {
            return None;
        }
        // SAFETY: `used + block` is within the region.
        #[allow(unsafe_code)]
        let ptr = unsafe { base().add(self.used) };
        let fresh = self.used >= self.clean;
        self.used += block;
        self.clean = self.clean.max(self.used);
        Some((ptr, fresh))
    }

    /// Takes back the block `ptr` of class `class` (`block` bytes).
    fn give(&mut self, ptr: *mut u8, class: usize, block: usize) {
        let offset = ptr as usize - base() as usize;
        if offset + block == self.used {
            // The last block handed out: the region's unused end grows back over it.
            self.used = offset;
            return;
        }
        // SAFETY: the block is at least 16 bytes, 16-aligned, and no longer in use.
        #[allow(unsafe_code)]
        unsafe {
            ptr.cast::<*mut u8>().write(self.free[class]);
        }
        self.free[class] = ptr;
    }
}

/// A block of `size` bytes, aligned to `align`, zeroed if `zeroed`; null where the arena does
/// not take the request (see the module's documentation).
pub(super) fn alloc(size: usize, align: usize, zeroed: bool) -> *mut u8 {
    let Some((class, block)) = class_of(size).filter(|_| align <= ALIGN) else {
        return std::ptr::null_mut();
    };
    let Some(mut guard) = Guard::try_take() else {
        return std::ptr::null_mut();
    };
    let Some((ptr, fresh)) = guard.inner().take(class, block) else {
        return std::ptr::null_mut();
    };
    drop(guard);
    if zeroed && !fresh {
        // SAFETY: the block is `block >= size` bytes and now the caller's.
        #[allow(unsafe_code)]
        unsafe {
            ptr.write_bytes(0, size);
        }
    }
    ptr
}

/// Frees the arena's block `ptr`, allocated (or last reallocated) with `size` bytes.
pub(super) fn dealloc(ptr: *mut u8, size: usize) {
    let (class, block) = class_of(size).expect("an arena block is within its classes");
    Guard::take().inner().give(ptr, class, block);
}

/// Resizes the arena's block `ptr` of `size` bytes to `new_size` within the arena, moving it
/// if needed; null where the arena cannot (the block is then unchanged and still the arena's).
pub(super) fn realloc(ptr: *mut u8, size: usize, new_size: usize) -> *mut u8 {
    let (class, block) = class_of(size).expect("an arena block is within its classes");
    let Some((new_class, new_block)) = class_of(new_size) else {
        return std::ptr::null_mut();
    };
    if new_block == block {
        return ptr;
    }
    let mut guard = Guard::take();
    let inner = guard.inner();
    let offset = ptr as usize - base() as usize;
    if offset + block == inner.used && new_block <= BYTES - offset {
        // The last block handed out grows or shrinks in place.
        inner.used = offset + new_block;
        inner.clean = inner.clean.max(inner.used);
        return ptr;
    }
    let Some((new, _)) = inner.take(new_class, new_block) else {
        return std::ptr::null_mut();
    };
    // SAFETY: two distinct blocks of the arena, each at least as long as the bytes copied.
    #[allow(unsafe_code)]
    unsafe {
        std::ptr::copy_nonoverlapping(ptr, new, size.min(new_size));
    }
    inner.give(ptr, class, block);
    new
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn classes_cover_every_size_in_order_without_gaps() {
        let mut last = (0, 0);
        for size in 1..=LARGEST {
            let (class, block) = class_of(size).unwrap();
            assert!(
                block >= size && block.is_multiple_of(ALIGN),
                "{size} -> {block}"
            );
            assert!(class < CLASSES);
            let waste = block - size;
            assert!(
                waste < ALIGN || waste * 4 < size,
                "under 16 bytes or a quarter wasted at {size}"
            );
            if class != last.0 {
                assert_eq!(class, last.0 + 1, "classes are consecutive at {size}");
                assert_eq!(size, last.1 + 1, "a class starts where the last one ended");
            }
            last = (class, block);
        }
        assert_eq!(last, (CLASSES - 1, LARGEST));
        assert_eq!(class_of(LARGEST + 1), None);
    }

    /// Blocks of every class, allocated, grown, shrunk and freed in a random order, keep
    /// their bytes and never overlap; fresh zeroed blocks read as zero.
    #[test]
    fn blocks_keep_their_bytes_through_frees_and_reallocations() {
        let mut seed = 0x9e37_79b9_7f4a_7c15u64;
        let mut next = move |n: usize| {
            seed = seed.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1);
            usize::try_from(seed >> 33).unwrap() % n
        };
        // (block, size, fill byte)
        let mut live: Vec<(*mut u8, usize, u8)> = Vec::new();
        let check = |&(ptr, size, fill): &(*mut u8, usize, u8)| {
            // SAFETY: a live block of `size` bytes.
            #[allow(unsafe_code)]
            let bytes = unsafe { std::slice::from_raw_parts(ptr, size) };
            assert!(bytes.iter().all(|&b| b == fill), "a block kept its bytes");
        };
        for step in 0..20_000 {
            let size = match next(10) {
                0 => 1 + next(LARGEST),
                1..=3 => 1 + next(8192),
                _ => 1 + next(256),
            };
            match next(4) {
                0 | 1 if live.len() < 400 => {
                    let zeroed = next(2) == 0;
                    let ptr = alloc(size, 8, zeroed);
                    if ptr.is_null() {
                        continue;
                    }
                    assert!(holds(ptr) && (ptr as usize).is_multiple_of(ALIGN));
                    #[allow(unsafe_code)]
                    // SAFETY: a new block of `size` bytes.
                    unsafe {
                        if zeroed {
                            assert!(std::slice::from_raw_parts(ptr, size)
                                .iter()
                                .all(|&b| b == 0));
                        }
                        ptr.write_bytes(step as u8, size);
                    }
                    live.push((ptr, size, step as u8));
                }
                2 if !live.is_empty() => {
                    let k = next(live.len());
                    let (ptr, old, fill) = live[k];
                    check(&live[k]);
                    let new = realloc(ptr, old, size);
                    if new.is_null() {
                        continue;
                    }
                    let kept = old.min(size);
                    // SAFETY: the block now has `size` bytes, the first `kept` of them kept.
                    #[allow(unsafe_code)]
                    unsafe {
                        assert!(std::slice::from_raw_parts(new, kept)
                            .iter()
                            .all(|&b| b == fill));
                        new.write_bytes(fill, size);
                    }
                    live[k] = (new, size, fill);
                }
                _ if !live.is_empty() => {
                    let (ptr, size, fill) = live.swap_remove(next(live.len()));
                    check(&(ptr, size, fill));
                    dealloc(ptr, size);
                }
                _ => {}
            }
        }
        let mut spans: Vec<(usize, usize)> = live
            .iter()
            .map(|&(p, size, _)| (p as usize, p as usize + class_of(size).unwrap().1))
            .collect();
        spans.sort_unstable();
        assert!(
            spans.windows(2).all(|w| w[0].1 <= w[1].0),
            "no two blocks overlap"
        );
        live.iter().for_each(check);
        for (ptr, size, _) in live {
            dealloc(ptr, size);
        }
    }
}
