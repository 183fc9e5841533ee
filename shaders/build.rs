//! Compiles the lecture's shaders with glint's own build helper.

fn main() -> Result<(), glint_build::Error> {
    glint_build::Builder::new()
        .program("lecture", ["glsl/lecture.vert", "glsl/lecture.frag"])
        .program(
            "phong_vertex",
            ["glsl/phong_vertex.vert", "glsl/lecture.frag"],
        )
        .program(
            "blinn_fragment",
            ["glsl/fragment_lighting.vert", "glsl/blinn_fragment.frag"],
        )
        .program(
            "phong_fragment",
            ["glsl/fragment_lighting.vert", "glsl/phong_fragment.frag"],
        )
        .program("spotlight", ["glsl/spotlight.vert", "glsl/lecture.frag"])
        .program("robust", ["glsl/robust.vert", "glsl/lecture.frag"])
        .program("layout", ["glsl/layout.vert", "glsl/layout.frag"])
        .program("defaults", ["glsl/defaults.vert", "glsl/layout.frag"])
        .compile()?;
    Ok(())
}
