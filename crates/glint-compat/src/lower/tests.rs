use super::*;
use crate::legacy::LEGACY_NAMES;

fn lower(vert: &str, frag: &str) -> Result<Program, Vec<Diagnostic>> {
    let mut files = Files::new();
    let mut inputs = Vec::new();
    if !vert.is_empty() {
        inputs.push(files.add_stage("t.vert", vert, Stage::Vertex));
    }
    if !frag.is_empty() {
        inputs.push(files.add_stage("t.frag", frag, Stage::Fragment));
    }
    lower_program(&files, &inputs, &Options::default()).map(|(p, _)| p)
}

fn messages(r: Result<Program, Vec<Diagnostic>>) -> Vec<String> {
    match r {
        Ok(_) => Vec::new(),
        Err(d) => d
            .into_iter()
            .filter(|d| d.is_error())
            .map(|d| d.message)
            .collect(),
    }
}

#[test]
fn loose_uniforms_become_one_block_vertex_first() {
    let p = lower(
        "#version 150\nuniform vec4 a, b;\nuniform float s;\nvoid main() { gl_Position = a * s; }",
        "#version 150\nuniform float s;\nuniform vec3 c;\nvoid main() { gl_FragColor = vec4(c, s); }",
    )
    .expect("lowers");
    let names: Vec<_> = p.uniforms.iter().map(|u| u.name.as_str()).collect();
    assert_eq!(names, ["a", "b", "s", "c"]);
    assert_eq!(p.uniforms[2].stages, [Stage::Vertex, Stage::Fragment]);
    for s in &p.stages {
        assert!(
            s.source
                .contains("    vec4 a;\n    vec4 b;\n    float s;\n    vec3 c;\n"),
            "{}",
            s.source
        );
    }
}

#[test]
fn varyings_match_by_name() {
    let p = lower(
        "#version 120\nattribute vec4 p;\nattribute mat4 m;\nattribute vec2 uv;\nvarying vec2 a;\nvarying vec4 b;\nvoid main() { a = uv; b = p; gl_Position = m * p; }",
        "#version 120\nvarying vec4 b;\nvarying vec2 a;\nvoid main() { gl_FragColor = b + a.xyxy; }",
    )
    .expect("lowers");
    let inputs: Vec<_> = p
        .vertex_inputs
        .iter()
        .map(|i| (i.name.as_str(), i.location))
        .collect();
    assert_eq!(inputs, [("p", 0), ("m", 1), ("uv", 5)]);
    assert!(
        p.stages[1]
            .source
            .contains("layout(location = 1) in vec4 b;"),
        "{}",
        p.stages[1].source
    );
    assert!(p.stages[1]
        .source
        .contains("layout(location = 0) in vec2 a;"));
}

#[test]
fn lowered_types_convert_at_every_use() {
    let p = lower(
        "",
        "#version 150\nuniform float w[3];\nuniform bool on;\nuniform mat2 m;\nout vec4 o;\nvoid main() { float x = w[1] + w[int(gl_FragCoord.x)]; if (on) x += m[0].x; o = vec4(x); }",
    )
    .expect("lowers");
    let src = &p.stages[0].source;
    assert!(src.contains("vec4 w[3];"), "{src}");
    assert!(src.contains("uint on;"));
    assert!(src.contains("vec4 m[2];"));
    assert!(src.contains("glint_at_w(int(1))"), "{src}");
    assert!(src.contains("((on != 0u))"), "{src}");
    assert!(src.contains("(mat2(m[0].xy, m[1].xy))[0].x"), "{src}");
}

#[test]
fn samplers_split_and_follow_into_functions() {
    let p = lower(
        "",
        "#version 120\nuniform sampler2D tex;\nvec4 f(sampler2D s, vec2 uv) { return texture2D(s, uv); }\nvoid main() { gl_FragColor = f(tex, vec2(0.5)) + texture2D(tex, vec2(0.0)); }",
    )
    .expect("lowers");
    let src = &p.stages[0].source;
    assert!(src.contains("uniform texture2D tex;"), "{src}");
    assert!(src.contains("uniform sampler tex_sampler;"));
    assert!(
        src.contains("vec4 f(texture2D s, sampler s_sampler, vec2 uv)"),
        "{src}"
    );
    assert!(
        src.contains("texture(sampler2D(s, s_sampler), uv)"),
        "{src}"
    );
    assert!(src.contains("f(tex, tex_sampler, vec2(0.5))"), "{src}");
    assert_eq!(p.samplers[0].texture_binding, 0);
    assert_eq!(p.samplers[0].sampler_binding, 1);
}

#[test]
fn local_shadowing_a_uniform_is_left_alone() {
    let p = lower("", "#version 150\nuniform bool on;\nout vec4 o;\nvoid main() { bool on = false; o = vec4(float(on)); }")
        .expect("lowers");
    assert!(
        p.stages[0].source.contains("vec4(float(on))"),
        "{}",
        p.stages[0].source
    );
}

#[test]
fn gl_depth_remap_wraps_main() {
    let p = lower(
        "#version 150\nin vec4 p;\nvoid main() { gl_Position = p; }",
        "",
    )
    .expect("lowers");
    let src = &p.stages[0].source;
    assert!(src.contains("void main() { gl_Position = p;\n    // GL clip-space depth [-w, w] to [0, w]\n    gl_Position.z = (gl_Position.z + gl_Position.w) * 0.5;\n}"), "{src}");
    let p = lower("#version 150\nin vec4 p;\nvoid main() { gl_Position = p; if (p.x > 0.0) return; gl_Position.x = 1.0; }", "").expect("lowers");
    assert!(
        p.stages[0].source.contains(
            "if (p.x > 0.0) { gl_Position.z = (gl_Position.z + gl_Position.w) * 0.5; return; }"
        ),
        "{}",
        p.stages[0].source
    );
    let p = lower(
        "#version 450\nlayout(location = 0) in vec4 p;\nvoid main() { gl_Position = p; }",
        "",
    )
    .expect("lowers");
    assert!(!p.clip_remap);
}

#[test]
fn version_rules() {
    assert_eq!(
        messages(lower(
            "#version 120\nin vec4 p;\nvoid main() { gl_Position = p; }",
            ""
        )),
        ["'in' at global scope is not available in GLSL 120"]
    );
    assert_eq!(
        messages(lower(
            "",
            "#version 300 es\nprecision mediump float;\nvoid main() { gl_FragColor = vec4(1.0); }"
        )),
        ["'gl_FragColor' is not available in GLSL ES 300 es"]
    );
    assert_eq!(
        messages(lower("", "#version 100\nvarying vec4 c;\nvoid main() { gl_FragColor = c; }")),
        ["'vec4' has no precision: a GLSL ES fragment shader needs a default precision for float"]
    );
}

#[test]
fn link_errors_name_both_sides() {
    let r = lower(
        "#version 150\nout vec3 c;\nuniform float s;\nvoid main() { c = vec3(s); gl_Position = vec4(0.0); }",
        "#version 150\nin vec4 c;\nin vec2 d;\nuniform int s;\nvoid main() { gl_FragColor = c + d.x; }",
    );
    assert_eq!(
        messages(r),
        [
            "uniform 's' is declared float in one stage and int in another",
            "fragment input 'c' is vec4 but the vertex output is vec3",
            "fragment input 'd' has no matching vertex output",
        ]
    );
}

#[test]
fn uniform_in_disabled_ifdef_does_not_exist() {
    let p = lower("#version 150\n#ifdef SPOT\nuniform float cutoff;\n#endif\nuniform vec4 pos;\nvoid main() { gl_Position = pos; }", "").expect("lowers");
    assert_eq!(p.uniforms.len(), 1);
}

#[test]
fn legacy_names_are_sorted_for_binary_search() {
    assert!(LEGACY_NAMES.windows(2).all(|w| w[0] < w[1]));
    assert!(TEXTURE_FUNCTIONS.windows(2).all(|w| w[0].0 < w[1].0));
}

const MAT2_STRUCT: &str = "#version 150\nstruct F { mat2 m; vec2 xy; };\nuniform F u;\n";

#[test]
fn matcx2_struct_members_are_declared_matcx3_and_converted_at_each_use() {
    let p = lower(
        &format!("{MAT2_STRUCT}in vec4 v;\nvoid main() {{\n    F f = u;\n    f.m = f.m * mat2(2.0);\n    f.m[1] = f.xy;\n    f.m[0].y = 1.0;\n    vec2 c = f.m[1];\n    F g = F(f.m, f.m[0]);\n    gl_Position = vec4(g.m * v.xy + c, f.xy.x, 1.0);\n}}\n"),
        "",
    )
    .expect("lowers");
    let src = &p.stages[0].source;
    for want in [
        "struct F { mat2x3 m; vec2 xy; };",
        "f.m =mat2x3(mat2( f.m) * mat2(2.0));",
        "f.m[1] =vec3(vec2( f.xy), 0.0);",
        "f.m[0][1] = 1.0;",
        "vec2 c = f.m[1].xy;",
        "F g = F(mat2x3(mat2(f.m)), f.m[0].xy);",
        "mat2(g.m) * v.xy",
        // A swizzle of a vec2 member is left alone.
        "f.xy.x",
    ] {
        assert!(src.contains(want), "no {want:?} in\n{src}");
    }
}

#[test]
fn matcx2_struct_members_that_cannot_be_converted_are_errors() {
    for (body, want) in [
        ("F f = u; f.m *= mat2(2.0);", "a compound assignment"),
        (
            "F f = u; f.m[0].xy = vec2(1.0);",
            "assigning through a swizzle",
        ),
    ] {
        let m = messages(lower(
            &format!("{MAT2_STRUCT}void main() {{ {body} gl_Position = vec4(0.0); }}\n"),
            "",
        ));
        assert!(m.iter().any(|m| m.contains(want)), "{body}: {m:?}");
    }
    let m = messages(lower(
        "#version 150\nstruct A { mat2 m[2]; };\nuniform A a;\nvoid main() { A b = a; A c = A(b.m); gl_Position = vec4(0.0); }\n",
        "",
    ));
    assert!(
        m.iter().any(|m| m.contains("whole array")) && m.iter().any(|m| m.contains("constructing")),
        "{m:?}"
    );
}

#[test]
fn io_block_members_become_variables_matched_by_block_and_member_name() {
    // The fragment stage's instance name differs, and it declares its own `n` locally.
    let p = lower(
        "#version 330\nin vec4 p;\nout V { vec3 n; flat int k; } vo;\nout W { float w; };\n\
         void main() { vo.n = p.xyz; vo.k = 1; w = p.w; gl_Position = p; }",
        "#version 330\nin W { float w; };\nin V { vec3 n; flat int k; } fi;\nout vec4 c;\n\
         void main() { vec3 n = fi.n; { float w = 2.0; c = vec4(n, w); } c.w += w + float(fi.k); }",
    )
    .expect("lowers");
    let varyings: Vec<_> = p
        .varyings
        .iter()
        .map(|v| (v.name.as_str(), v.location, v.interpolation.as_deref()))
        .collect();
    assert_eq!(
        varyings,
        [
            ("V__n", 0, None),
            ("V__k", 1, Some("flat")),
            ("W__w", 2, None)
        ]
    );
    let (vert, frag) = (&p.stages[0].source, &p.stages[1].source);
    assert!(
        vert.contains("layout(location = 1) flat out int V__k;"),
        "{vert}"
    );
    assert!(
        vert.contains("V__n = p.xyz; V__k = 1; W__w = p.w;"),
        "{vert}"
    );
    // Declared in the fragment stage's own order, at the vertex stage's locations.
    assert!(
        frag.contains("layout(location = 2) in float W__w;\nlayout(location = 0) in vec3 V__n;"),
        "{frag}"
    );
    assert!(
        frag.contains(
            "vec3 n = V__n; { float w = 2.0; c = vec4(n, w); } c.w += W__w + float(V__k);"
        ),
        "{frag}"
    );
    assert!(!p.blocks.iter().any(|b| b.name == "V" || b.name == "W"));
}

#[test]
fn io_blocks_that_differ_between_the_stages_do_not_link() {
    let vert = "#version 330\nout V { vec3 n; vec2 t; } vo;\nvoid main() { vo.n = vec3(0.0); vo.t = vec2(0.0); gl_Position = vec4(0.0); }";
    let swapped = "#version 330\nin V { vec2 t; vec3 n; } fi;\nout vec4 c;\nvoid main() { c = vec4(fi.n, fi.t.x); }";
    assert_eq!(
        messages(lower(vert, swapped)),
        ["interface block 'V' has different members in the two stages"]
    );
    let arrayed =
        "#version 330\nout V { vec3 n; } vo[2];\nvoid main() { gl_Position = vec4(0.0); }";
    assert_eq!(
        messages(lower(arrayed, "")),
        ["arrays of interface block 'V' are not supported"]
    );
}

#[test]
fn scalar_structs_are_padded_to_std140() {
    let p = lower(
        "#version 150\nstruct S { float a; };\nuniform vec3 v;\nuniform S s;\nuniform float x;\nin vec4 p;\nvoid main() { gl_Position = p * (v.x + s.a + x); }",
        "",
    )
    .expect("lowers");
    let src = &p.stages[0].source;
    assert!(src.contains("struct glint_std140_S {\n    float a;\n    float glint_pad0; float glint_pad1; float glint_pad2; \n};"), "{src}");
    assert!(
        src.contains("    vec3 v;\n    float glint_pad0; glint_std140_S s;\n    float x;\n"),
        "{src}"
    );
}

/// Includes from memory: a tab including a tab including a tab, and a name no tab has.
#[test]
fn includes_come_through_the_callers_loader() {
    let loader: MemoryLoader = [
        (
            "light.glsl",
            "#include \"consts.glsl\"\nuniform vec4 Light;\n",
        ),
        ("consts.glsl", "const float K = 2.0;\n"),
    ]
    .into_iter()
    .collect();
    let mut files = Files::new();
    let vert = "#version 150\n#include \"light.glsl\"\nin vec4 p;\nvoid main() { gl_Position = p * Light * K; }\n";
    let inputs = [files.add_stage("a.vert", vert, Stage::Vertex)];
    let errors = load_includes_with(&mut files, &inputs, &Options::default(), &loader);
    assert!(errors.is_empty(), "{errors:?}");
    assert_eq!(files.len(), 3, "both included files read once");
    let (p, _) = lower_program(&files, &inputs, &Options::default()).expect("lowers");
    assert!(p.uniforms.iter().any(|u| u.name == "Light"));

    let mut files = Files::new();
    let inputs = [files.add_stage(
        "b.vert",
        "#version 150\n#include \"none.glsl\"\nvoid main() {}\n",
        Stage::Vertex,
    )];
    let errors = load_includes_with(&mut files, &inputs, &Options::default(), &loader);
    assert_eq!(errors.len(), 1);
    assert_eq!(errors[0].code, "E0122");
    assert_eq!(
        errors[0].message,
        "cannot include \"none.glsl\": no file of that name"
    );
}

/// The warnings' codes lowering `frag` alone gives.
fn warning_codes(frag: &str) -> Vec<&'static str> {
    let mut files = Files::new();
    let inputs = vec![files.add_stage("t.frag", frag, Stage::Fragment)];
    match lower_program(&files, &inputs, &Options::default()) {
        Ok((_, w)) => w.iter().map(|d| d.code).collect(),
        Err(d) => d.iter().map(|d| d.code).collect(),
    }
}

#[test]
fn a_file_without_version_is_read_as_110_and_says_so() {
    let body = "void main() { gl_FragColor = vec4(1.0); }";
    assert!(warning_codes(body).contains(&"W0102"));
    assert!(!warning_codes(&format!("#version 110\n{body}")).contains(&"W0102"));
}

#[test]
fn es_300_version_must_be_the_first_line() {
    let body =
        "#version 300 es\nprecision mediump float;\nout vec4 c;\nvoid main() { c = vec4(1.0); }";
    assert!(!warning_codes(body).contains(&"W0104"));
    assert!(warning_codes(&format!("// a comment\n{body}")).contains(&"W0104"));
    assert!(warning_codes(&format!("\n{body}")).contains(&"W0104"));
    // GLSL ES 1.00 and desktop GLSL take comments before it.
    let es100 = "// c\n#version 100\nvoid main() { gl_FragColor = vec4(1.0); }";
    assert!(!warning_codes(es100).contains(&"W0104"));
}
