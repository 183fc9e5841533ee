//! The CLI's allocator: a small arena of its own (src/alloc/arena.rs) until a command has
//! work enough for mimalloc, then mimalloc's for everything allocated after.
//!
//! mimalloc makes a large compile fast: the front end and naga allocate many small objects,
//! and glibc's allocator spent about a third of an 8 000-function compile (BENCHMARKS.md).
//! But its first allocation reserves an arena and faults in the first 2 MB of it, a
//! transparent huge page the kernel zeroes: with the rest of its start, about 0.25 ms of
//! every process, a tenth of a small compile, the most common kind (one student's shader,
//! one file in a build script). The arena needs no start at all, and costs a tenth of
//! glibc's allocator a block; what it does not take (large or over-aligned blocks, more than
//! its region holds) goes to the C library's allocator.
//!
//! So a process starts on the arena and changes over, once, when the command says it will
//! allocate a lot: a compile whose sources add up to [`MIMALLOC_FROM_BYTES`], or a command
//! that runs long or draws (the language server, renders, the lecture's run, the report).
//! Blocks allocated before the change go back to the allocator that gave them out: each
//! free asks the arena whether the block lies in its region, then mimalloc whether it is
//! its own.
//!
//! `GLINT_ALLOCATOR=mimalloc` or `=system` fixes the choice for a whole process (for
//! measuring one against the other; BENCHMARKS.md): `system` is the C library's allocator
//! alone, no arena.

use std::alloc::{GlobalAlloc, Layout, System};
use std::ffi::c_void;
use std::sync::atomic::{AtomicBool, Ordering};

use mimalloc::MiMalloc;

mod arena;

/// Source bytes from which a compile changes over to mimalloc. Measured on generated
/// programs of many small functions (BENCHMARKS.md, "Whole processes"), each allocator for
/// a whole process: at 6 KB the arena's process is 0.9 ms faster, at 12 KB mimalloc's
/// 0.9 ms (the arena's free lists, one per size class, touch ever more pages).
pub(crate) const MIMALLOC_FROM_BYTES: usize = 8 << 10;

/// Whether allocations go to mimalloc. Set once, never cleared.
static MIMALLOC: AtomicBool = AtomicBool::new(false);

/// Whether small blocks come from the arena (before any change-over to mimalloc). Cleared
/// only by `GLINT_ALLOCATOR=system`.
static ARENA: AtomicBool = AtomicBool::new(true);

/// Whether `GLINT_ALLOCATOR` fixed the choice, so [`use_mimalloc`] does nothing.
static FIXED: AtomicBool = AtomicBool::new(false);

/// The allocator of every `glint` process (see the module's documentation).
#[derive(Debug)]
pub(crate) struct Allocator;

/// mimalloc's `purge_delay` option: `mi_option_purge_delay`, which follows
/// `mi_option_eager_commit_delay` in its C header's enum (the Rust bindings name no constant
/// for it; 15 in the mimalloc 2 that Cargo.lock holds).
const MI_OPTION_PURGE_DELAY: libmimalloc_sys::mi_option_t =
    libmimalloc_sys::mi_option_eager_commit_delay + 1;

#[allow(unsafe_code)]
unsafe extern "C" {
    /// mimalloc's start: reads its options, sets up its main heap and the OS layer. Its
    /// constructor would run it in every process; glint builds mimalloc without that
    /// constructor (`MI_PRIM_HAS_PROCESS_ATTACH`, .cargo/config.toml) and runs it at the
    /// change-over instead, where it is needed: 70 000 instructions, four system calls and
    /// three fresh pages that a small command no longer pays. Run twice (a build without
    /// the flag) it does nothing the second time.
    fn _mi_auto_process_init();
    /// mimalloc's end (its statistics with `MIMALLOC_SHOW_STATS`), which its destructor would
    /// run; registered with `atexit` when mimalloc starts.
    fn _mi_auto_process_done();
}

/// Runs mimalloc's end at the process's exit.
extern "C" fn end_mimalloc() {
    // SAFETY: mimalloc's end, run once, at exit, after its start.
    #[allow(unsafe_code)]
    unsafe {
        _mi_auto_process_done();
    }
}

/// Starts mimalloc, once, before its first allocation, and has its end run at exit.
fn start_mimalloc() {
    static STARTED: std::sync::Once = std::sync::Once::new();
    // SAFETY: mimalloc's start, run once (`Once`), before anything is allocated from it;
    // atexit takes a function that lives as long as the process.
    #[allow(unsafe_code)]
    STARTED.call_once(|| unsafe {
        _mi_auto_process_init();
        libc::atexit(end_mimalloc);
    });
}

/// Reads `GLINT_ALLOCATOR` and sets mimalloc's options; call first in `main`.
pub(crate) fn init() {
    // A compile frees and reallocates its memory phase after phase. mimalloc hands freed
    // pages back to the kernel 10 ms after they fall free, and the next phase faults them in
    // again, zeroed: on a large program that cost a sixth of the time (BENCHMARKS.md).
    // A glint process lives for one command (a watch renders one scene, the language server
    // holds one workspace), so it keeps what it freed (-1: never purge). A user's
    // MIMALLOC_PURGE_DELAY still wins.
    if std::env::var_os("MIMALLOC_PURGE_DELAY").is_none() {
        // SAFETY: sets one of mimalloc's options, which it reads atomically.
        #[allow(unsafe_code)]
        unsafe {
            libmimalloc_sys::mi_option_set(MI_OPTION_PURGE_DELAY, -1);
        }
    }
    match std::env::var_os("GLINT_ALLOCATOR").as_deref() {
        Some(v) if v == "mimalloc" => {
            start_mimalloc();
            MIMALLOC.store(true, Ordering::Relaxed);
            FIXED.store(true, Ordering::Relaxed);
        }
        Some(v) if v == "system" => {
            ARENA.store(false, Ordering::Relaxed);
            FIXED.store(true, Ordering::Relaxed);
        }
        _ => {}
    }
}

/// Allocates from mimalloc from now on (unless `GLINT_ALLOCATOR` said otherwise).
pub(crate) fn use_mimalloc() {
    if !FIXED.load(Ordering::Relaxed) {
        start_mimalloc();
        MIMALLOC.store(true, Ordering::Relaxed);
    }
}

/// Whether mimalloc allocated `ptr`. Before the change-over nothing is mimalloc's. A block
/// that mimalloc gave out on another thread reached this one through some synchronisation,
/// which makes the change-over made before it visible here too: a flag still false means
/// the block is the system allocator's.
#[allow(unsafe_code)]
fn is_mimallocs(ptr: *mut u8) -> bool {
    if !MIMALLOC.load(Ordering::Relaxed) {
        return false;
    }
    // SAFETY: mimalloc only compares the address with its arenas and its segment map.
    unsafe { libmimalloc_sys::mi_is_in_heap_region(ptr.cast::<c_void>().cast_const()) }
}

/// A block from the arena where it takes the request, else null.
fn from_arena(layout: Layout, zeroed: bool) -> *mut u8 {
    if ARENA.load(Ordering::Relaxed) {
        arena::alloc(layout.size(), layout.align(), zeroed)
    } else {
        std::ptr::null_mut()
    }
}

// SAFETY: every block goes back to the allocator that gave it out: `alloc` picks one, and
// `dealloc` and `realloc` ask which one holds the block; all three honour the layout (the
// arena takes no alignment over 16, and sizes a block by its layout's size, which Rust
// passes back unchanged).
#[allow(unsafe_code)]
unsafe impl GlobalAlloc for Allocator {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if MIMALLOC.load(Ordering::Relaxed) {
            // SAFETY: the caller's contract, passed on.
            unsafe { MiMalloc.alloc(layout) }
        } else {
            let ptr = from_arena(layout, false);
            if !ptr.is_null() {
                return ptr;
            }
            // SAFETY: the caller's contract, passed on.
            unsafe { System.alloc(layout) }
        }
    }

    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        if MIMALLOC.load(Ordering::Relaxed) {
            // SAFETY: the caller's contract, passed on.
            unsafe { MiMalloc.alloc_zeroed(layout) }
        } else {
            let ptr = from_arena(layout, true);
            if !ptr.is_null() {
                return ptr;
            }
            // SAFETY: the caller's contract, passed on.
            unsafe { System.alloc_zeroed(layout) }
        }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        if arena::holds(ptr) {
            arena::dealloc(ptr, layout.size());
        } else if is_mimallocs(ptr) {
            // SAFETY: mimalloc allocated `ptr` with this layout.
            unsafe { MiMalloc.dealloc(ptr, layout) }
        } else {
            // SAFETY: the system allocator allocated `ptr` with this layout.
            unsafe { System.dealloc(ptr, layout) }
        }
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        // A block stays with the allocator that holds it, but one the arena cannot hold any
        // more moves out of it.
        if arena::holds(ptr) {
            let moved = arena::realloc(ptr, layout.size(), new_size);
            if !moved.is_null() {
                return moved;
            }
            // SAFETY: `new_size` rounded up to the alignment does not overflow (the caller's
            // contract).
            let new_layout = unsafe { Layout::from_size_align_unchecked(new_size, layout.align()) };
            // SAFETY: the caller's contract: `new_size` is not zero.
            let new = unsafe { self.alloc(new_layout) };
            if !new.is_null() {
                // SAFETY: two distinct blocks, each at least as long as the bytes copied.
                unsafe { std::ptr::copy_nonoverlapping(ptr, new, layout.size().min(new_size)) };
                arena::dealloc(ptr, layout.size());
            }
            return new;
        }
        if is_mimallocs(ptr) {
            // SAFETY: mimalloc allocated `ptr` with this layout.
            unsafe { MiMalloc.realloc(ptr, layout, new_size) }
        } else {
            // SAFETY: the system allocator allocated `ptr` with this layout.
            unsafe { System.realloc(ptr, layout, new_size) }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Blocks from before and after the change-over go back to their own allocators, as
    /// frees and as reallocations (a wrong owner would abort the test process).
    #[test]
    fn blocks_from_both_allocators_are_freed_and_grown_by_their_own() {
        let before: Vec<Vec<u64>> = (0..64u64).map(|i| vec![i; 100]).collect();
        let mut grown = vec![1u8; 10];
        start_mimalloc();
        MIMALLOC.store(true, Ordering::Relaxed);
        let after: Vec<Vec<u64>> = (0..64u64).map(|i| vec![i; 100]).collect();
        let ptr = after[0].as_ptr().cast_mut().cast::<u8>();
        assert!(
            is_mimallocs(ptr),
            "a block allocated after the change is mimalloc's"
        );
        let old = before[0].as_ptr().cast_mut().cast::<u8>();
        assert!(
            !is_mimallocs(old),
            "a block from before is the system allocator's"
        );
        grown.resize(1 << 20, 2);
        assert_eq!(grown[5], 1);
        assert_eq!(grown[1 << 19], 2);
        drop(before);
        drop(after);
    }
}
