//! Compiles the lecture's shaders with glint's own build helper.

const SCENE: [&str; 2] = ["glsl/scene.vert", "glsl/scene.frag"];

fn main() -> Result<(), glint_build::Error> {
    glint_build::Builder::new()
        // The lecture's programs are the lecture's text verbatim, and the others are written in
        // its style on purpose: their numerical hazards (W1001-W1005) and legacy constructs
        // (W1006) are what glint's lints report and the report measures, and tests/lints.rs
        // checks each of those warnings on these files. Here they would only repeat on every
        // build of the workspace, so this crate's build allows exactly these codes.
        .allow("W1001")
        .allow("W1002")
        .allow("W1003")
        .allow("W1004")
        .allow("W1005")
        .allow("W1006")
        // Every target, so that the other languages' outputs of these programs are in the
        // crate (the WebGL2 test draws the lecture's GLSL ES 300) and in its snapshot.
        // `vertex_module(device)` and friends (this crate's wgpu has the `wgsl` feature).
        .shader_modules()
        .targets(&[
            glint_build::Target::GlslEs300,
            glint_build::Target::Glsl330,
            glint_build::Target::Msl,
            glint_build::Target::Hlsl,
        ])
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
        .program(
            "mat2_structs",
            ["glsl/mat2_structs.vert", "glsl/layout.frag"],
        )
        .program("textured", ["glsl/textured.vert", "glsl/textured.frag"])
        .program(
            "texture_forms",
            ["glsl/texture_forms.vert", "glsl/texture_forms.frag"],
        )
        .program(
            "lecture_io_block",
            ["glsl/lecture_io_block.vert", "glsl/lecture_io_block.frag"],
        )
        // The scene variants: per vertex or per fragment, Phong or Blinn-Phong, with or
        // without a spotlight; each uniform struct holds only what its variant uses.
        .variant("scene_vertex_blinn", SCENE, &[])
        .variant("scene_vertex_phong", SCENE, &[("PHONG", "1")])
        .variant("scene_vertex_blinn_spot", SCENE, &[("SPOT", "1")])
        .variant(
            "scene_vertex_phong_spot",
            SCENE,
            &[("PHONG", "1"), ("SPOT", "1")],
        )
        .variant("scene_fragment_blinn", SCENE, &[("PER_FRAGMENT", "1")])
        .variant(
            "scene_fragment_phong",
            SCENE,
            &[("PER_FRAGMENT", "1"), ("PHONG", "1")],
        )
        .variant(
            "scene_fragment_blinn_spot",
            SCENE,
            &[("PER_FRAGMENT", "1"), ("SPOT", "1")],
        )
        .variant(
            "scene_fragment_phong_spot",
            SCENE,
            &[("PER_FRAGMENT", "1"), ("PHONG", "1"), ("SPOT", "1")],
        )
        .compile()?;
    Ok(())
}
