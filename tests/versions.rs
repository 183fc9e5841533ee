//! The versions glint says a built-in function, type, operator or form first appears in
//! (`glint_compat::since_table`, warning W0103) are glslang's: for every entry, a fragment
//! shader using it at the version before is refused by `glslangValidator -l` and warned about
//! by glint, and at its own version glslang takes it and glint says nothing.

mod common;

use std::process::Command;

use common::{root, run, tool};
use glint_core::{compile_program, Files, Options, Stage};

/// A use of `name` as (statements, a float expression); `None` for an entry this test does
/// not know how to use (which fails the test: every entry is checked).
fn use_of(name: &str) -> Option<(&'static str, String)> {
    let call = |args: &str| Some(("", format!("float({name}({args}))")));
    match name {
        "%" | "&" | "|" | "^" | "<<" | ">>" => Some(("", format!("float(7 {name} 1)"))),
        "%=" | "&=" | "|=" | "^=" | "<<=" | ">>=" => {
            Some(("int q = 7;\n    q OP 1;", "float(q)".to_string()))
        }
        "~" => Some(("", "float(~1)".to_string())),
        "acosh" | "round" | "roundEven" | "trunc" | "cosh" | "sinh" => call("1.5"),
        "asinh" | "atanh" | "tanh" => call("0.5"),
        "isnan" | "isinf" => call("1.0"),
        "floatBitsToInt" | "floatBitsToUint" => call("1.0"),
        "intBitsToFloat" => call("1"),
        "uintBitsToFloat" => call("1u"),
        "unpackHalf2x16" => Some(("", format!("{name}(1u).x"))),
        "packHalf2x16" => call("vec2(1.0)"),
        "bitCount" | "bitfieldReverse" | "findLSB" | "findMSB" => call("1"),
        "bitfieldExtract" => call("1, 0, 1"),
        "bitfieldInsert" => call("1, 1, 0, 1"),
        "transpose" | "inverse" => Some(("", format!("{name}(mat2(1.0))[0][0]"))),
        "determinant" => call("mat2(1.0)"),
        "outerProduct" => Some(("", format!("{name}(vec2(1.0), vec2(1.0))[0][0]"))),
        m if m.starts_with("mat") => Some(("", format!("{m}(1.0)[0][0]"))),
        "uint" => Some(("", "float(uint(1))".to_string())),
        "uvec2" | "uvec3" | "uvec4" => Some(("", format!("float({name}(1).x)"))),
        "switch" => Some((
            "int s = 1;\n    switch (s) { case 1: s = 2; break; default: break; }",
            "float(s)".to_string(),
        )),
        _ => None,
    }
}

/// A fragment shader at `version` (`es`: GLSL ES) computing `expr` after `stmts`.
fn shader(version: u32, es: bool, name: &str, stmts: &str, expr: &str) -> String {
    let stmts = stmts.replace("OP", name);
    let header = match (es, version) {
        (true, 100) => "#version 100\nprecision mediump float;\n".to_string(),
        (true, v) => format!("#version {v} es\nprecision mediump float;\n"),
        (false, v) => format!("#version {v}\n"),
    };
    let modern = if es { version >= 300 } else { version >= 130 };
    let (decl, out) = if modern {
        ("out vec4 color;\n", "color")
    } else {
        ("", "gl_FragColor")
    };
    format!("{header}{decl}void main() {{\n    {stmts}\n    {out} = vec4({expr});\n}}\n")
}

/// Whether glint warns W0103 naming `name` on `text`.
fn w0103(text: &str, name: &str) -> bool {
    let mut files = Files::new();
    let input = files.add_stage("since.frag".to_string(), text.to_string(), Stage::Fragment);
    let named = |d: &glint_core::Diagnostic| {
        d.code == "W0103" && d.message.starts_with(&format!("'{name}' needs"))
    };
    match compile_program(&files, &[input], &Options::default()) {
        Ok(c) => c.warnings.iter().any(named),
        Err(d) => d.iter().any(named),
    }
}

/// Any W0103 on `text`.
fn any_w0103(text: &str) -> bool {
    let mut files = Files::new();
    let input = files.add_stage("since.frag".to_string(), text.to_string(), Stage::Fragment);
    match compile_program(&files, &[input], &Options::default()) {
        Ok(c) => c.warnings.iter().any(|d| d.code == "W0103"),
        Err(d) => d.iter().any(|d| d.code == "W0103"),
    }
}

/// Names of the table used as the user's own (a function, a member, a local) are not
/// built-ins: no W0103 for them.
fn users_names_are_not_built_ins() {
    for text in [
        "#version 110
float round(float x) { return x; }
void main() { gl_FragColor = vec4(round(1.5)); }
",
        "#version 110
struct S { float round; };
uniform S s;
void main() { gl_FragColor = vec4(s.round); }
",
        "#version 110
void main() { float transpose = 1.0; gl_FragColor = vec4(transpose); }
",
    ] {
        assert!(!any_w0103(text), "W0103 on:\n{text}");
    }
    // A matrix type declared, not constructed, is warned about too.
    assert!(w0103(
        "#version 110
uniform mat2x3 m;
void main() { gl_FragColor = vec4(m[0], 1.0); }
",
        "mat2x3"
    ));
}

fn since_table_is_glslangs() {
    let glslang = tool("glslangValidator");
    let scratch = std::env::temp_dir().join(format!("glint-since-{}", std::process::id()));
    std::fs::create_dir_all(&scratch).expect("scratch");
    let mut failures = Vec::new();
    let mut checked = 0;
    let glslang_takes = |text: &str| {
        let f = scratch.join("since.frag");
        std::fs::write(&f, text).expect("write");
        run(Command::new(&glslang).arg("-l").arg(&f).current_dir(root())).0
    };
    for &(name, desktop, es) in glint_compat::since_table() {
        let Some((stmts, expr)) = use_of(name) else {
            failures.push(format!("'{name}': the test has no use of it"));
            continue;
        };
        for (is_es, since, versions) in [
            (false, desktop, glint_compat::DESKTOP_VERSIONS),
            (true, es, glint_compat::ES_VERSIONS),
        ] {
            if since == glint_compat::NEVER {
                continue;
            }
            let at = versions
                .iter()
                .position(|&v| v == since)
                .expect("a version");
            let Some(before) = at.checked_sub(1).map(|k| versions[k]) else {
                continue;
            };
            let old = shader(before, is_es, name, stmts, &expr);
            let new = shader(since, is_es, name, stmts, &expr);
            let profile = if is_es { "ES " } else { "" };
            if glslang_takes(&old) {
                failures.push(format!(
                    "'{name}': glslang takes it at {profile}{before}:\n{old}"
                ));
            }
            if !glslang_takes(&new) {
                failures.push(format!(
                    "'{name}': glslang refuses it at {profile}{since}:\n{new}"
                ));
            }
            if !w0103(&old, name) {
                failures.push(format!("'{name}': no W0103 at {profile}{before}:\n{old}"));
            }
            if w0103(&new, name) {
                failures.push(format!("'{name}': W0103 at {profile}{since}:\n{new}"));
            }
            checked += 1;
        }
    }
    let _ = std::fs::remove_dir_all(&scratch);
    assert!(checked >= 80, "only {checked} cases checked");
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

glint_testkit::harness! {
    #[needs(glint_testkit::tool("glslangValidator"))] since_table_is_glslangs,
    users_names_are_not_built_ins,
}
