//! Compiles the app's GLSL with glint: the module `lit` in `$OUT_DIR/glint_shaders.rs`.

fn main() -> Result<(), glint_build::Error> {
    glint_build::Builder::new()
        // `vertex_module(device)` and `fragment_module(device)`: wgpu's `wgsl` feature is on.
        .shader_modules()
        .program("lit", ["glsl/lit.vert", "glsl/lit.frag"])
        .compile()?;
    Ok(())
}
