//! Links the `glint` binary as a position-dependent executable. A position-independent one
//! (Rust's default) carries some 20 000 relative relocations that the dynamic loader applies
//! at every start, each touching a page of the binary: about 0.4 ms of every `glint` process
//! on the development machine, a seventh of a small compile (BENCHMARKS.md). glint is a
//! command-line tool, started often and briefly; it gives up address-space randomisation of
//! its own code for that. Libraries, tests and benchmarks are linked as Cargo decides; other
//! systems keep their default.

fn main() {
    // Without this Cargo runs the script again, and links the binary again, after any change
    // in the package.
    println!("cargo:rerun-if-changed=build.rs");
    // The flag is the Linux C compiler driver's (gcc, clang) that rustc links with there.
    if std::env::var("CARGO_CFG_TARGET_OS").as_deref() == Ok("linux") {
        println!("cargo:rustc-link-arg-bins=-no-pie");
    }
}
