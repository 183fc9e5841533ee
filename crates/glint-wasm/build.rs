//! WebAssembly has one stack, sized when the module is linked (1 MB by default): naga's
//! parsers recurse once per level of nesting, so the module gets the 16 MB glint-core's
//! native compile would find on its thread.

fn main() {
    if std::env::var("CARGO_CFG_TARGET_FAMILY").as_deref() == Ok("wasm") {
        println!("cargo::rustc-link-arg-cdylib=-zstack-size=16777216");
    }
    println!("cargo::rerun-if-changed=build.rs");
}
