//! The process's start on glibc Linux: glint's own C `main` in place of Rust's runtime start
//! (the crate is `#![no_main]` there), and what of that start glint needs.

use std::io::Write;

/// The process's entry on glibc Linux, in place of Rust's runtime start (`#![no_main]`).
///
/// That start asks glibc where the main thread's stack ends, which reads and parses
/// `/proc/self/maps`: with stacker's same question (src/stack.rs), an eighth of the
/// lecture's compile as a process (BENCHMARKS.md, "Whole processes"). It wants the answer
/// only to print "has overflowed its stack" for the threads Rust makes; without that handler
/// such an overflow is a plain SIGSEGV. What else it does that glint needs is done here:
/// SIGPIPE ignored (a write to a closed pipe is an error glint handles, EPIPE), `/dev/null`
/// opened on a closed standard stream, and the exit through [`std::process::exit`], which
/// flushes stdout. The arguments need nothing: glibc hands them to Rust's `std::env::args`
/// before `main` runs.
#[allow(unsafe_code)]
#[unsafe(no_mangle)]
extern "C" fn main(
    _argc: std::ffi::c_int,
    _argv: *const *const std::ffi::c_char,
) -> std::ffi::c_int {
    // SAFETY: sets a signal's disposition, before any thread starts, as Rust's start does.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_IGN);
    }
    open_standard_streams();
    // A panic cannot unwind out of this function: one that escapes glint_main's own catching
    // is an internal error here.
    let code = std::panic::catch_unwind(crate::glint_main).unwrap_or_else(|_| {
        let _ = writeln!(
            std::io::stderr(),
            "glint: internal error: a panic outside any command"
        );
        3
    });
    std::process::exit(i32::from(code))
}

/// Opens `/dev/null` on each of stdin, stdout and stderr that the parent left closed, so that
/// no file glint opens gets their number (and a message meant for stderr lands in an output).
fn open_standard_streams() {
    use std::os::fd::{AsRawFd, IntoRawFd};
    // open() takes the lowest free number: one above 2 means all three are open.
    while let Ok(null) = std::fs::OpenOptions::new()
        .read(true)
        .write(true)
        .open("/dev/null")
    {
        if null.as_raw_fd() > 2 {
            break;
        }
        // It now stands in for the closed stream, for the process's life.
        let _ = null.into_raw_fd();
    }
}
