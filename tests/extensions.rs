//! The extension macros glint predefines (`glint_compat::EXTENSIONS`): each is one glslang
//! predefines too for that profile, and a shader that takes the `#ifdef` path and uses what
//! the extension adds compiles to SPIR-V that spirv-val accepts and WGSL that naga and tint
//! accept.

mod common;

use std::process::Command;

use common::{run, tool};
use glint_compat::EXTENSIONS;
use glint_core::{Files, Options, Stage};

/// Per extension and profile (true: GLSL ES): the `#version`, the declarations and the body
/// of a fragment shader that uses what the extension adds.
fn uses(name: &str, es: bool) -> Option<(&'static str, &'static str, &'static str)> {
    const ES_DECLS: &str = "precision mediump float;\nvarying vec2 v;\n";
    const ES3_DECLS: &str = "precision mediump float;\nin vec2 v;\nout vec4 c;\n";
    const DECLS: &str = "in vec2 v;\nout vec4 c;\n";
    Some(match (name, es) {
        ("GL_OES_standard_derivatives", true) => (
            "100",
            ES_DECLS,
            "gl_FragColor = vec4(dFdx(v.x), dFdy(v.y), fwidth(v.x), 1.0);",
        ),
        ("GL_EXT_shader_texture_lod", true) => (
            "100",
            "precision mediump float;\nvarying vec2 v;\nuniform sampler2D t;\n",
            "gl_FragColor = texture2DLodEXT(t, v, 1.0) + texture2DGradEXT(t, v, v, v);",
        ),
        ("GL_EXT_frag_depth", true) => (
            "100",
            ES_DECLS,
            "gl_FragColor = vec4(v, 0.0, 1.0);\n    gl_FragDepthEXT = v.x;",
        ),
        ("GL_OES_texture_3D", true) => (
            "100",
            "precision mediump float;\nvarying vec2 v;\nuniform mediump sampler3D t;\n",
            "gl_FragColor = texture3D(t, vec3(v, 0.5));",
        ),
        ("GL_EXT_shadow_samplers", true) => (
            "100",
            "precision mediump float;\nvarying vec2 v;\nuniform mediump sampler2DShadow t;\n",
            "gl_FragColor = vec4(shadow2DEXT(t, vec3(v, 0.5)) * shadow2DProjEXT(t, vec4(v, 0.5, 1.0)));",
        ),
        ("GL_OES_sample_variables", true) => (
            "300 es",
            ES3_DECLS,
            "c = vec4(float(gl_SampleID));",
        ),
        ("GL_EXT_shader_integer_mix", true) => (
            "300 es",
            ES3_DECLS,
            "c = vec4(float(mix(1, 2, v.x > 0.5)));",
        ),
        ("GL_EXT_shader_integer_mix", false) => {
            ("330", DECLS, "c = vec4(float(mix(1, 2, v.x > 0.5)));")
        }
        ("GL_ARB_explicit_attrib_location", false) => (
            "140",
            "in vec2 v;\nlayout(location = 0) out vec4 c;\n",
            "c = vec4(v, 0.0, 1.0);",
        ),
        ("GL_ARB_separate_shader_objects", false) => (
            "150",
            "layout(location = 2) in vec2 v;\nout vec4 c;\n",
            "c = vec4(v, 0.0, 1.0);",
        ),
        ("GL_ARB_shading_language_420pack", false) => (
            "330",
            "layout(binding = 3) uniform sampler2D t;\nin vec2 v;\nout vec4 c;\n",
            "c = texture(t, v);",
        ),
        ("GL_ARB_explicit_uniform_location", false) => (
            "330",
            "layout(location = 4) uniform float k;\nout vec4 c;\n",
            "c = vec4(k);",
        ),
        ("GL_ARB_derivative_control", false) => (
            "330",
            DECLS,
            "c = vec4(dFdxFine(v.x), dFdyCoarse(v.y), fwidthFine(v.x), 1.0);",
        ),
        ("GL_ARB_shader_bit_encoding", false) => (
            "150",
            DECLS,
            "c = vec4(intBitsToFloat(floatBitsToInt(v.x)), uintBitsToFloat(floatBitsToUint(v.y)), 0.0, 1.0);",
        ),
        ("GL_ARB_shading_language_packing", false) => (
            "330",
            DECLS,
            "c = vec4(unpackUnorm2x16(packUnorm2x16(v)), unpackHalf2x16(packHalf2x16(v)));",
        ),
        ("GL_ARB_shader_texture_lod", false) => (
            "120",
            "uniform sampler2D t;\nvarying vec2 v;\n",
            "gl_FragColor = texture2DLod(t, v, 1.0) + texture2DGradARB(t, v, v, v);",
        ),
        ("GL_ARB_texture_multisample", false) => (
            "330",
            "uniform sampler2DMS t;\nin vec2 v;\nout vec4 c;\n",
            "c = texelFetch(t, ivec2(v), 0);",
        ),
        ("GL_ARB_texture_cube_map_array", false) => (
            "330",
            "uniform samplerCubeArray t;\nin vec2 v;\nout vec4 c;\n",
            "c = texture(t, vec4(v, 1.0, 0.0));",
        ),
        ("GL_ARB_fragment_coord_conventions", false) => (
            "150",
            "layout(origin_upper_left) in vec4 gl_FragCoord;\nout vec4 c;\n",
            "c = gl_FragCoord;",
        ),
        ("GL_ARB_sample_shading", false) => (
            "330",
            "out vec4 c;\n",
            "c = vec4(float(gl_SampleID));",
        ),
        ("GL_ARB_uniform_buffer_object", false) => (
            "130",
            "uniform Tint { vec4 k; };\n",
            "gl_FragColor = k;",
        ),
        ("GL_ARB_texture_rectangle", false) => (
            "120",
            "uniform sampler2DRect t;\nvarying vec2 v;\n",
            "gl_FragColor = texture2DRect(t, v * 64.0);",
        ),
        ("GL_GOOGLE_include_directive", false) => ("330", "out vec4 c;\n", "c = vec4(1.0);"),
        _ => return None,
    })
}

/// Every (extension, profile) the table has, with its shader.
fn shaders() -> Vec<(String, String)> {
    let mut out = Vec::new();
    for e in EXTENSIONS {
        for es in [true, false]
            .into_iter()
            .filter(|&es| if es { e.es } else { e.desktop })
        {
            let (version, decls, body) = uses(e.name, es).unwrap_or_else(|| {
                panic!(
                    "{} ({}): no shader here uses what it adds",
                    e.name,
                    if es { "ES" } else { "desktop" }
                )
            });
            let label = format!("{}-{}", e.name, if es { "es" } else { "desktop" });
            let src = format!(
                "#version {version}\n#ifdef {n}\n#extension {n} : enable\n#else\n#error {n} is not defined\n#endif\n{decls}void main() {{\n    {body}\n}}\n",
                n = e.name
            );
            out.push((label, src));
        }
    }
    out
}

fn every_extension_compiles_and_validates() {
    let tools = [("spirv-val", "spv"), ("naga", "wgsl"), ("tint", "wgsl")];
    let dir = std::env::temp_dir().join(format!("glint-ext-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("scratch");
    let mut failures = Vec::new();
    for (label, src) in shaders() {
        let mut files = Files::new();
        let input = files.add_stage(format!("{label}.frag"), src, Stage::Fragment);
        let c = match glint_core::compile_program(&files, &[input], &Options::default()) {
            Ok(c) => c,
            Err(d) => {
                failures.push(format!(
                    "{label}:\n{}",
                    glint_core::render(&files, &d, glint_core::MessageFormat::Human, false)
                ));
                continue;
            }
        };
        let stage = &c.stages[0];
        for (name, ext) in tools {
            let file = dir.join(format!("{label}.frag.{ext}"));
            let bytes = if ext == "spv" {
                stage.spirv_bytes()
            } else {
                stage
                    .wgsl
                    .clone()
                    .expect("the default targets hold WGSL")
                    .into_bytes()
            };
            std::fs::write(&file, bytes).expect("write");
            let mut cmd = Command::new(tool(name));
            match name {
                "spirv-val" => cmd.args(["--target-env", "vulkan1.0"]),
                "tint" => cmd.args(["--format", "wgsl", "-o", "/dev/null"]),
                _ => &mut cmd,
            };
            let (ok, out) = run(cmd.arg(&file));
            if !ok {
                failures.push(format!("{label}: {name}: {out}"));
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// glslang predefines each macro glint does (for the profile), so a shader's `#ifdef` takes
/// the same path with both.
fn glslang_defines_each_macro_too() {
    let glslang = tool("glslangValidator");
    let dir = std::env::temp_dir().join(format!("glint-ext-glslang-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("scratch");
    let mut failures = Vec::new();
    let mut checked = 0;
    for (label, src) in shaders() {
        let file = dir.join(format!("{label}.frag"));
        std::fs::write(&file, &src).expect("write");
        let (ok, out) = run(Command::new(&glslang).arg(&file));
        if !ok && out.contains("is not defined") {
            failures.push(format!("{label}: glslang does not define it: {out}"));
        }
        checked += 1;
    }
    assert!(checked >= 20, "only {checked} checked");
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

glint_testkit::harness! {
    #[needs(glint_testkit::tool("spirv-val"), glint_testkit::tool("naga"), glint_testkit::tool("tint"))] every_extension_compiles_and_validates,
    #[needs(glint_testkit::tool("glslangValidator"))] glslang_defines_each_macro_too,
}
