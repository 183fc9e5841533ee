//! Each lint fires where it should and nowhere else: a positive and a negative case per lint,
//! the lecture's shaders (which carry every hazard) and glint's robust shader (which carries
//! none).

mod common;

use common::{compile, root};
use glint_core::{Files, Options, Stage};

/// (code, line) of every warning compiling `vert` (and `frag`) gives.
fn lints(vert: &str, frag: &str) -> Vec<(&'static str, usize)> {
    let mut files = Files::new();
    let mut inputs = Vec::new();
    if !vert.is_empty() {
        inputs.push(files.add_stage("t.vert", vert, Stage::Vertex));
    }
    if !frag.is_empty() {
        inputs.push(files.add_stage("t.frag", frag, Stage::Fragment));
    }
    let c = glint_core::compile_program(&files, &inputs, &Options::default()).unwrap_or_else(|d| {
        panic!(
            "{}",
            glint_core::render(&files, &d, glint_core::MessageFormat::Human, false)
        )
    });
    let mut out: Vec<(&'static str, usize)> = c
        .warnings
        .iter()
        .filter(|d| d.code.starts_with("W1"))
        .map(|d| {
            (
                d.code,
                glint_core::render::location(&files, d).map_or(0, |l| l.line),
            )
        })
        .collect();
    out.sort();
    out
}

const FRAG: &str = "#version 150\nin vec4 c;\nout vec4 o;\nvoid main() { o = c; }\n";

fn vert(body: &str, decls: &str) -> String {
    format!("#version 150\nin vec4 p;\nin vec3 n;\nout vec4 c;\n{decls}\nvoid main() {{\n{body}\n    gl_Position = p;\n}}\n")
}

#[test]
fn w1001_normalize_of_a_sum() {
    let bad = vert(
        "    vec3 h = normalize(n + p.xyz);\n    c = vec4(h, 1.0);",
        "",
    );
    assert_eq!(lints(&bad, FRAG), [("W1001", 7)]);
    let good = vert("    vec3 h = n + p.xyz;\n    if (dot(h, h) > 1e-12) h = h * inversesqrt(dot(h, h));\n    c = vec4(normalize(n), 1.0) + vec4(h, 0.0);", "");
    assert_eq!(lints(&good, FRAG), []);
}

#[test]
fn w1002_pow_of_an_unclamped_or_zero_base() {
    let neg = vert("    c = vec4(pow(dot(n, p.xyz) - 0.5, 8.0));", "");
    assert_eq!(lints(&neg, FRAG), [("W1002", 7)]);
    let zero = vert("    c = vec4(pow(max(n.x, 0.0), s));", "uniform float s;");
    assert_eq!(lints(&zero, FRAG), [("W1002", 7)]);
    let good = vert(
        "    c = vec4(pow(max(n.x, 0.0), 8.0) + pow(max(n.y, 0.001), s));",
        "uniform float s;",
    );
    assert_eq!(lints(&good, FRAG), []);
}

#[test]
fn w1003_normal_by_a_matrix_that_is_not_a_normal_matrix() {
    let bad = vert("    c = M * vec4(n, 0.0);", "uniform mat4 M;");
    assert_eq!(lints(&bad, FRAG), [("W1003", 7)]);
    let good = vert(
        "    c = vec4(NormalMatrix * n, 0.0) + M * p;",
        "uniform mat4 M;\nuniform mat3 NormalMatrix;",
    );
    assert_eq!(lints(&good, FRAG), []);
}

#[test]
fn w1004_homogeneous_light_without_w() {
    let bad = vert(
        "    c = vec4(LightPosition.xyz - p.xyz + n, 1.0);",
        "uniform vec4 LightPosition;",
    );
    assert_eq!(lints(&bad, FRAG), [("W1004", 7)]);
    let good = vert(
        "    c = vec4(LightPosition.xyz - LightPosition.w * p.xyz + n, 1.0);",
        "uniform vec4 LightPosition;",
    );
    assert_eq!(lints(&good, FRAG), []);
}

#[test]
fn w1005_product_of_uniform_matrices_per_vertex() {
    let bad = "#version 150\nin vec4 p;\nuniform mat4 P;\nuniform mat4 MV;\nvoid main() {\n    gl_Position = P * MV * p;\n}\n";
    assert_eq!(lints(bad, ""), [("W1005", 6)]);
    let good = "#version 150\nin vec4 p;\nuniform mat4 MVP;\nvoid main() {\n    gl_Position = MVP * p;\n}\n";
    assert_eq!(lints(good, ""), []);
}

#[test]
fn w1006_deprecated_constructs_with_their_modern_form() {
    let v = "#version 150\nattribute vec4 p;\nvarying vec2 uv;\nvoid main() { uv = p.xy; gl_Position = p; }\n";
    let f = "#version 150\nvarying vec2 uv;\nuniform sampler2D t;\nvoid main() { gl_FragColor = texture2D(t, uv); }\n";
    assert_eq!(
        lints(v, f),
        [
            ("W1006", 2),
            ("W1006", 2),
            ("W1006", 3),
            ("W1006", 4),
            ("W1006", 4)
        ]
    );
    // GLSL 120 has no modern form: nothing is deprecated there.
    let v = v.replace("#version 150", "#version 120");
    let f = f.replace("#version 150", "#version 120");
    assert_eq!(lints(&v, &f), []);
}

#[test]
fn w1007_declared_and_never_read() {
    let v = "#version 150\nin vec4 p;\nin vec3 unused;\nuniform vec4 used;\nuniform float never;\nvoid main() { gl_Position = p + used; }\n";
    assert_eq!(lints(v, ""), [("W1007", 3), ("W1007", 5)]);
    // Varyings: a vertex output never written, a fragment input never read.
    let v = "#version 150\nin vec4 p;\nout vec4 a;\nout vec4 b;\nvoid set(out vec4 x) { x = p; }\nvoid main() { set(a); gl_Position = p; }\n";
    let f = "#version 150\nin vec4 a;\nin vec4 b;\nout vec4 o;\nvoid main() { o = a; }\n";
    assert_eq!(lints(v, f), [("W1007", 3), ("W1007", 4)]);
}

#[test]
fn w1007_many_unread_uniforms_are_one_warning_past_the_first() {
    // 40 unread uniforms (lines 3 to 42): 16 warnings of their own, then one for the other 24.
    let decls: String = (0..40).map(|i| format!("uniform float u{i};\n")).collect();
    let v = format!(
        "#version 150\nin vec4 p;\n{decls}uniform float read;\nvoid main() {{ gl_Position = p * read; }}\n"
    );
    let shown = glint_core::lint::UNREAD_UNIFORMS_SHOWN;
    let expected: Vec<(&str, usize)> = (0..=shown).map(|k| ("W1007", 3 + k)).collect();
    assert_eq!(lints(&v, ""), expected);
    let mut files = Files::new();
    let input = files.add_stage("t.vert", &v, Stage::Vertex);
    let c = glint_core::compile_program(&files, &[input], &Options::default()).expect("compiles");
    let last = c
        .warnings
        .iter()
        .rfind(|d| d.code == "W1007")
        .expect("W1007");
    assert_eq!(
        last.message,
        format!(
            "{} more uniforms are declared and never read: u16, u17, u18, u19, u20, u21, u22, u23, ...",
            40 - shown
        )
    );
}

#[test]
fn the_lecture_carries_every_hazard_and_the_robust_shader_none() {
    let (_, r) = compile(&[
        &root().join("shaders/glsl/lecture.vert"),
        &root().join("shaders/glsl/lecture.frag"),
    ]);
    let c = r.expect("compiles");
    let mut got: Vec<(&str, String, usize)> = c
        .warnings
        .iter()
        .map(|d| {
            let files_line = d.primary_span().map(|s| s.file.0).unwrap_or(9);
            (
                d.code,
                if files_line == 0 {
                    "vert".to_string()
                } else {
                    "frag".to_string()
                },
                d.labels[0].span.start as usize,
            )
        })
        .collect();
    got.sort();
    let codes: Vec<&str> = got.iter().map(|g| g.0).collect();
    // normalize(LightPosition.xyz - pos) and normalize(L + E); pow(max(dot(N, H), 0.0),
    // Shininess); ModelView * vec4(vNormal, 0.0); LightPosition.xyz - pos; Projection *
    // ModelView; gl_FragColor.
    assert_eq!(
        codes,
        ["W1001", "W1001", "W1002", "W1003", "W1004", "W1005", "W1006"]
    );
    let (_, r) = compile(&[
        &root().join("shaders/glsl/robust.vert"),
        &root().join("shaders/glsl/lecture.frag"),
    ]);
    let c = r.expect("compiles");
    // It keeps the lecture's `Projection * ModelView * vPosition` (W1005, a cost, not a
    // hazard) and its gl_FragColor (W1006).
    let hazards: Vec<&str> = c
        .warnings
        .iter()
        .map(|d| d.code)
        .filter(|c| !matches!(*c, "W1005" | "W1006"))
        .collect();
    assert_eq!(hazards, Vec::<&str>::new());
}

#[test]
fn an_interface_block_member_is_named_as_the_user_writes_it() {
    let vert = "#version 330\nin vec4 p;\nout V { vec3 n; vec2 t; } vo;\nvoid main() {\n    vo.n = p.xyz;\n    gl_Position = p;\n}\n";
    let frag = "#version 330\nin V { vec3 n; vec2 t; } fi;\nout vec4 o;\nvoid main() { o = vec4(fi.n, 1.0); }\n";
    let mut files = Files::new();
    let inputs = [
        files.add_stage("t.vert", vert, Stage::Vertex),
        files.add_stage("t.frag", frag, Stage::Fragment),
    ];
    let c = glint_core::compile_program(&files, &inputs, &Options::default()).expect("compiles");
    let messages: Vec<&str> = c
        .warnings
        .iter()
        .filter(|d| d.code == "W1007")
        .map(|d| d.message.as_str())
        .collect();
    assert_eq!(
        messages,
        [
            "output 'V.t' is declared and never written",
            "input 'V.t' is declared and never read"
        ]
    );
}

#[test]
fn w1008_webgpu_default_limits() {
    // A 160 KB uniform block: over maxUniformBufferBindingSize (64 KiB), named at the member
    // that passes it.
    let big = vert(
        "    c = big[0] + big[9999] + small + vec4(n, 0.0);",
        "uniform vec4 small;\nuniform vec4 big[10000];",
    );
    assert_eq!(lints(&big, FRAG), [("W1008", 6)]);
    // 17 locations between the stages: over maxInterStageShaderVariables (16).
    let decls: String = (0..16).map(|i| format!("out float v{i};\n")).collect();
    let writes: String = (0..16).map(|i| format!("    v{i} = 1.0;\n")).collect();
    let many = vert(&format!("{writes}    c = p + vec4(n, 0.0);"), &decls);
    assert_eq!(lints(&many, FRAG), [("W1008", 20)]);
    // Within every default: nothing.
    assert_eq!(lints(&vert("    c = p + vec4(n, 0.0);", ""), FRAG), []);
}

/// More inputs than a WGSL entry point can take is an error at the input past the limit.
#[test]
fn e1201_more_inputs_than_wgsl_parameters() {
    let decls: String = (0..300).map(|i| format!("in float v{i};\n")).collect();
    let sum: Vec<String> = (0..300).map(|i| format!("v{i}")).collect();
    let frag = format!(
        "#version 150\n{decls}out vec4 o;\nvoid main() {{ o = vec4({}); }}\n",
        sum.join(" + ")
    );
    let outs: String = (0..300).map(|i| format!("out float v{i};\n")).collect();
    let writes: String = (0..300).map(|i| format!(" v{i} = p.x;")).collect();
    let vert =
        format!("#version 150\nin vec4 p;\n{outs}void main() {{ gl_Position = p;{writes} }}\n");
    let mut files = Files::new();
    let inputs = [
        files.add_stage("t.vert", vert, Stage::Vertex),
        files.add_stage("t.frag", frag, Stage::Fragment),
    ];
    let Err(d) = glint_core::compile_program(&files, &inputs, &Options::default()) else {
        panic!("accepted");
    };
    let e = d.iter().find(|d| d.is_error()).expect("an error");
    assert_eq!(e.code, "E1201", "{}", e.message);
    assert_eq!(
        glint_core::render::location(&files, e).map(|l| l.line),
        Some(258)
    );
}
