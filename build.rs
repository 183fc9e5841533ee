//! Links the `glint` binary for a fast start on Linux, where a small compile is mostly the
//! start of a process (BENCHMARKS.md, "Whole processes"):
//!
//! - position-dependent: a position-independent executable (Rust's default) carries some
//!   20 000 relative relocations that the dynamic loader applies at every start, each
//!   touching a page of the binary, about 0.4 ms of every `glint` process on the development
//!   machine. glint is a command-line tool, started often and briefly; it gives up
//!   address-space randomisation of its own code for that;
//! - with the functions its short commands run side by side (`src/startup.order`, written by
//!   `scripts/startup-order.py`): the kernel maps code in 64 KB at a time on first touch, and
//!   the lecture's compile touched 72 such windows spread over 9 MB of code, 16 laid out
//!   together. Only where rustc links with lld (its default for x86-64 Linux since 1.90),
//!   which reads the list; a name the binary lacks is skipped;
//! - with the unwinder linked in (libgcc_eh, as `-static-libgcc` links it) instead of loaded
//!   from libgcc_s.so: one shared library fewer to find, map and relocate at every start,
//!   about 0.2 ms of the lecture's compile on the development machine. Rust's panics unwind
//!   through it as through the shared one; a library a render loads (Mesa's drivers) brings
//!   its own. Only where rustc links with lld through `cc` (as below) and the C compiler
//!   has the archive. Cargo applies it to the package's tests too.
//!
//! Libraries, tests and benchmarks are linked as Cargo decides (but for the unwinder);
//! other systems keep their default.

use std::process::Command;

fn main() {
    // Without this Cargo runs the script again, and links the binary again, after any change
    // in the package.
    println!("cargo:rerun-if-changed=build.rs");
    println!("cargo:rerun-if-changed=src/startup.order");
    let var = |name: &str| std::env::var(name).unwrap_or_default();
    if var("CARGO_CFG_TARGET_OS") != "linux" {
        return;
    }
    // A static executable is position-dependent or static-pie by rustc's own choice.
    let static_crt = var("CARGO_CFG_TARGET_FEATURE")
        .split(',')
        .any(|f| f == "crt-static");
    if !static_crt {
        // The flag is the Linux C compiler driver's (gcc, clang) that rustc links with there.
        println!("cargo:rustc-link-arg-bins=-no-pie");
    }
    if !links_with_lld(&var("TARGET"), &var("RUSTC")) {
        return;
    }
    let order = std::path::Path::new(&var("CARGO_MANIFEST_DIR")).join("src/startup.order");
    if order.is_file() {
        println!(
            "cargo:rustc-link-arg-bin=glint=-Wl,--symbol-ordering-file={}",
            order.display()
        );
        println!("cargo:rustc-link-arg-bin=glint=-Wl,--no-warn-symbol-ordering");
    }
    // A native library of the package comes before the standard library's -lgcc_s on the
    // link line, so the archive's definitions win and --as-needed drops libgcc_s.so (a
    // link argument would come after it, too late). A static C runtime links it already.
    if !static_crt && has_static_unwinder() {
        println!("cargo:rustc-link-lib=static=gcc_eh");
    }
}

/// Whether the C compiler driver rustc links with (`cc`) finds libgcc_eh.a: it prints the
/// archive's path, or only its name when it has none (clang without gcc's libraries).
fn has_static_unwinder() -> bool {
    Command::new("cc")
        .arg("-print-file-name=libgcc_eh.a")
        .output()
        .ok()
        .filter(|o| o.status.success())
        .map(|o| std::path::PathBuf::from(String::from_utf8_lossy(&o.stdout).trim()))
        .is_some_and(|p| p.is_absolute() && p.is_file())
}

/// Whether rustc links `target` with its own lld: x86-64 Linux with rustc 1.90 or later, and
/// no linker chosen in the flags or Cargo's configuration (GNU ld does not know
/// --symbol-ordering-file and would fail the link).
fn links_with_lld(target: &str, rustc: &str) -> bool {
    if target != "x86_64-unknown-linux-gnu" {
        return false;
    }
    let flags = std::env::var("CARGO_ENCODED_RUSTFLAGS").unwrap_or_default();
    let chosen = ["linker", "fuse-ld", "link-self-contained"]
        .iter()
        .any(|f| flags.contains(f));
    let configured = std::env::vars().any(|(k, _)| {
        k == "RUSTC_LINKER" || (k.starts_with("CARGO_TARGET_") && k.ends_with("_LINKER"))
    });
    if chosen || configured {
        return false;
    }
    let Ok(out) = Command::new(rustc).arg("--version").output() else {
        return false;
    };
    // "rustc 1.95.0 (59807616e 2026-04-14)"
    let version = String::from_utf8_lossy(&out.stdout);
    let mut numbers = version
        .split_whitespace()
        .nth(1)
        .unwrap_or_default()
        .split('.')
        .map(|n| n.parse::<u32>().unwrap_or(0));
    (numbers.next().unwrap_or(0), numbers.next().unwrap_or(0)) >= (1, 90)
}
