//! Compiles the lecture's shaders with glint's own build helper.

const SCENE: [&str; 2] = ["glsl/scene.vert", "glsl/scene.frag"];

/// The most lights a scene variant's arrays hold (glint-runtime's `scene::MAX_LIGHTS`, which
/// the generated arrays' length checks at compile time).
const MAX_LIGHTS: &str = "8";

/// What a scene variant may have: its name's suffix and its define, in the order both are
/// written (a variant's name is `scene_vertex` or `scene_fragment`, `_blinn` or `_phong`,
/// then the suffixes of what it has).
const FEATURES: [(&str, &str, &str); 5] = [
    ("", "PER_FRAGMENT", "1"),
    ("", "PHONG", "1"),
    ("_spot", "SPOT", "1"),
    ("_lights", "LIGHTS", MAX_LIGHTS),
    ("_textured", "TEXTURED", "1"),
];

/// Every scene variant: its name and its defines. Bit `4 - k` of the counter is whether the
/// variant has `FEATURES[k]`, so the first feature varies slowest; a textured variant lights
/// per fragment.
fn scene_variants() -> Vec<(String, Vec<(&'static str, &'static str)>)> {
    let mut out = Vec::new();
    for bits in 0..1u32 << FEATURES.len() {
        let has = |k: usize| bits >> (FEATURES.len() - 1 - k) & 1 == 1;
        if has(4) && !has(0) {
            continue;
        }
        let mut name = format!(
            "scene_{}_{}",
            if has(0) { "fragment" } else { "vertex" },
            if has(1) { "phong" } else { "blinn" }
        );
        let mut defines = Vec::new();
        for (k, (suffix, define, value)) in FEATURES.iter().enumerate() {
            if has(k) {
                name += suffix;
                defines.push((*define, *value));
            }
        }
        out.push((name, defines));
    }
    out
}

fn main() -> Result<(), glint_build::Error> {
    let mut builder = glint_build::Builder::new()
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
        .program("blocks", ["glsl/blocks.vert", "glsl/blocks.frag"])
        .program(
            "texture_forms",
            ["glsl/texture_forms.vert", "glsl/texture_forms.frag"],
        )
        .program(
            "lecture_io_block",
            ["glsl/lecture_io_block.vert", "glsl/lecture_io_block.frag"],
        );
    // The scene variants: per vertex or per fragment, Phong or Blinn-Phong, with or without
    // spotlights, one light or an array of them, textured or not (per fragment only); each
    // uniform struct holds only what its variant uses. glint-runtime's `scene::Variant::name`
    // names them the same way.
    for (name, defines) in scene_variants() {
        builder = builder.variant(&name, SCENE, &defines);
    }
    builder.compile()?;
    Ok(())
}
