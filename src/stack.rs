//! The stack the CLI's compiles run on: [`glint_core::COMPILE_STACK`] bytes, mapped here.
//!
//! naga's parsers recurse once per level of an expression, so glint-core compiles on a deep
//! stack. Left to itself on a process's main thread it maps one with `stacker`, which first
//! asks glibc where the main thread's stack ends, and glibc answers by reading and parsing
//! `/proc/self/maps`: 0.3 ms of the lecture's 4.2 ms compile as a process on the development
//! machine (BENCHMARKS.md, "Whole processes"). A thread with a deep stack costs more still. So
//! `check`, `compile` and `reflect` run on a stack mapped here, which needs no question, and
//! tell glint-core to compile on it ([`glint_core::Options::on_caller_stack`]).
//!
//! The mapping has a guard page at each end (an overflow faults instead of running into other
//! memory) and is mapped without reserving memory: only the pages the compile touches become
//! memory. Where no stack can be mapped (or psm cannot switch stacks on the target) the
//! closure runs on the caller's stack and is told so, and glint-core maps its own.

use std::panic::{catch_unwind, resume_unwind, AssertUnwindSafe};

/// Runs `f` on a stack of [`glint_core::COMPILE_STACK`] bytes; `f` gets whether it runs on
/// one. A panic in `f` is resumed here, on the caller's stack.
pub(crate) fn on_compile_stack<R>(f: impl FnOnce(bool) -> R) -> R {
    match Mapping::new(glint_core::COMPILE_STACK) {
        Some(stack) => match stack.run(move || catch_unwind(AssertUnwindSafe(|| f(true)))) {
            Ok(r) => r,
            Err(panic) => resume_unwind(panic),
        },
        None => f(false),
    }
}

psm::psm_stack_manipulation! {
    yes {
        /// Whether psm can move the stack pointer on this target.
        const CAN_SWITCH: bool = true;
    }
    no {
        /// Whether psm can move the stack pointer on this target.
        const CAN_SWITCH: bool = false;
    }
}

/// A stack's memory between two guard pages, unmapped on drop.
struct Mapping {
    /// The start of the mapping (the lower guard page).
    start: *mut libc::c_void,
    /// The whole mapping's length, guard pages included.
    len: usize,
    page: usize,
}

impl Mapping {
    /// Maps `size` bytes of stack (rounded up to pages) between two guard pages; `None`
    /// where that fails, or where psm could not run anything on it.
    #[cfg(unix)]
    #[allow(unsafe_code)]
    fn new(size: usize) -> Option<Mapping> {
        if !CAN_SWITCH {
            return None;
        }
        // SAFETY: sysconf reads a constant of the system.
        let page = usize::try_from(unsafe { libc::sysconf(libc::_SC_PAGESIZE) })
            .ok()
            .filter(|p| p.is_power_of_two())?;
        let len = size.div_ceil(page).checked_add(2)?.checked_mul(page)?;
        // SAFETY: a new private anonymous mapping, inaccessible at first: it touches no memory
        // of the process's.
        let start = unsafe {
            libc::mmap(
                std::ptr::null_mut(),
                len,
                libc::PROT_NONE,
                libc::MAP_PRIVATE | libc::MAP_ANON | libc::MAP_NORESERVE,
                -1,
                0,
            )
        };
        if start == libc::MAP_FAILED {
            return None;
        }
        let mapping = Mapping { start, len, page };
        // SAFETY: the pages between the two guard pages lie inside the mapping just made.
        let usable = unsafe {
            libc::mprotect(
                start.cast::<u8>().add(page).cast(),
                len - 2 * page,
                libc::PROT_READ | libc::PROT_WRITE,
            )
        };
        (usable == 0).then_some(mapping)
    }

    #[cfg(not(unix))]
    fn new(_size: usize) -> Option<Mapping> {
        None
    }

    psm::psm_stack_manipulation! {
        yes {
            /// Runs `f` with the stack pointer at the top of this mapping.
            #[allow(unsafe_code)]
            fn run<R>(&self, f: impl FnOnce() -> R) -> R {
                // SAFETY: the region between the guard pages is mapped readable and writable,
                // page aligned (more than any target's stack alignment) and a whole number of
                // pages long, and stays mapped until `self` drops, after `f` returns. `f` does
                // not unwind: `on_compile_stack` hands it a closure that catches panics.
                unsafe {
                    psm::on_stack(
                        self.start.cast::<u8>().add(self.page),
                        self.len - 2 * self.page,
                        f,
                    )
                }
            }
        }
        no {
            /// Never called: without [`CAN_SWITCH`] no mapping is made.
            fn run<R>(&self, f: impl FnOnce() -> R) -> R {
                f()
            }
        }
    }
}

impl Drop for Mapping {
    #[allow(unsafe_code)]
    fn drop(&mut self) {
        #[cfg(unix)]
        // SAFETY: the mapping is this value's, and nothing runs on it any more.
        unsafe {
            libc::munmap(self.start, self.len);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Recurses `depth` times with a 4 KB frame; returns a value that depends on every frame.
    fn recurse(depth: usize) -> u64 {
        let frame = std::hint::black_box([depth as u8; 4096]);
        if depth == 0 {
            u64::from(frame[0])
        } else {
            recurse(depth - 1) + u64::from(frame[4095]) + 1
        }
    }

    #[test]
    fn a_compile_stack_holds_more_than_a_thread_stack() {
        // 16 384 frames of 4 KB: 64 MB, far past a test thread's 2 MB and the main thread's
        // 8 MB, within the 256 MB mapped.
        let (deep, sum) = on_compile_stack(|deep| (deep, recurse(16_384)));
        assert!(deep, "the stack is mapped on this target");
        assert_eq!(sum, 16_384 + (1..=16_384u64).map(|d| d % 256).sum::<u64>());
    }

    #[test]
    fn a_panic_on_the_compile_stack_reaches_the_caller() {
        let caught = catch_unwind(|| on_compile_stack(|_| -> u8 { panic!("on the stack") }));
        let payload = caught.expect_err("the panic comes back");
        assert_eq!(payload.downcast_ref::<&str>(), Some(&"on the stack"));
    }
}
