//! Compiles the app's GLSL with glint: the modules `particles`, `histogram`, `gradient`,
//! `show`, `scale` and `normals` in `$OUT_DIR/glint_shaders.rs`.

fn main() -> Result<(), glint_build::Error> {
    glint_build::Builder::new()
        // `compute_module(device)` and friends: wgpu's `wgsl` feature is on.
        .shader_modules()
        .program("particles", ["glsl/particles.comp"])
        .program("histogram", ["glsl/histogram.comp"])
        .program("gradient", ["glsl/gradient.comp"])
        .program("show", ["glsl/show.vert", "glsl/show.frag"])
        .program("scale", ["glsl/scale.comp"])
        .program("normals", ["glsl/normals.comp"])
        // The app asks for immediates (push constants) where the adapter has them.
        .allow_in("scale", "W1008")
        .compile()?;
    Ok(())
}
