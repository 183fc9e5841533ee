//! glint compiled to WebAssembly: the playground page's compiler. Its central function,
//! [`compile_tabs`], takes a program's files by name (the page's tabs) and the names of its
//! vertex and fragment shaders, and returns one JSON value: the diagnostics (as
//! `glint --message-format json` writes them), the uniform layout, the reflection (as
//! `glint reflect` writes it), each target's text and, when asked, the Rust glint-build would
//! generate. [`compile`] and [`rust`] are the same for JavaScript (wasm-bindgen): the page
//! compiles on every edit and asks for the Rust, which costs more than the compile, only
//! while its panel is open.
//!
//! It reads no files: `#include "name"` names another of the given files
//! ([`glint_core::MemoryLoader`]).
//!
//! ```
//! let files = serde_json::json!({
//!     "a.vert": "#version 150\nin vec4 p;\nuniform mat4 M;\nvoid main() { gl_Position = M * p; }\n",
//!     "a.frag": "#version 150\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n",
//! });
//! let out = glint_wasm::compile_program_json(&files.to_string(), "a.vert", "a.frag", true);
//! let out: serde_json::Value = serde_json::from_str(&out).unwrap();
//! assert_eq!(out["ok"], true);
//! assert_eq!(out["layout"][0]["name"], "M");
//! assert!(out["targets"]["glsl-es300"]["vertex"].as_str().unwrap().contains("#version 300 es"));
//! assert!(out["rust"].as_str().unwrap().contains("pub mod a"));
//! ```

use std::collections::BTreeMap;

use glint_build::codegen;
use glint_core::{
    compile_with_loader, render, Compiled, Diagnostic, Files, Input, MemoryLoader, MessageFormat,
    Options, Stage, Target,
};
use serde_json::{json, Value};
use wasm_bindgen::prelude::wasm_bindgen;

/// The targets the page shows besides WGSL (which every compile writes).
const TARGETS: [Target; 4] = [
    Target::GlslEs300,
    Target::Glsl330,
    Target::Msl,
    Target::Hlsl,
];

thread_local! {
    /// The last program [`compile`] compiled, for [`rust`].
    static LAST: std::cell::RefCell<Option<(Compiled, String, String)>> =
        const { std::cell::RefCell::new(None) };
}

/// For JavaScript: `files` a JSON object `{name: text}`, `vertex` and `fragment` two of its
/// names; returns [`compile_program_json`]'s JSON text without the Rust (`rust` is `null`)
/// and keeps the compiled program for [`rust`].
#[wasm_bindgen]
pub fn compile(files: &str, vertex: &str, fragment: &str) -> String {
    let (value, compiled) = match serde_json::from_str::<BTreeMap<String, String>>(files) {
        Ok(files) => compile_tabs_keeping(&files, vertex, fragment, false),
        Err(e) => (
            usage(&format!("the files are not a JSON object of texts: {e}")),
            None,
        ),
    };
    LAST.with(|last| {
        *last.borrow_mut() = compiled.map(|c| (c, vertex.to_string(), fragment.to_string()))
    });
    value.to_string()
}

/// For JavaScript: the Rust module of the program [`compile`] compiled last, as JSON
/// `{rust, rust_error}` (`rust` a string or `null`, `rust_error` why not or `null`).
#[wasm_bindgen]
pub fn rust() -> String {
    LAST.with(|last| match &*last.borrow() {
        Some((c, vertex, fragment)) => rust_json(c, vertex, fragment),
        None => json!({"rust": null, "rust_error": "the program did not compile"}),
    })
    .to_string()
}

/// glint's version, for the page's footer.
#[wasm_bindgen]
pub fn version() -> String {
    env!("CARGO_PKG_VERSION").to_string()
}

/// [`compile_tabs`] on `files`, a JSON object `{name: text}`, as JSON text. A `files` that
/// is not such an object gives `ok: false` and one diagnostic without a file.
pub fn compile_program_json(files: &str, vertex: &str, fragment: &str, with_rust: bool) -> String {
    let value = match serde_json::from_str::<BTreeMap<String, String>>(files) {
        Ok(files) => compile_tabs(&files, vertex, fragment, with_rust),
        Err(e) => usage(&format!("the files are not a JSON object of texts: {e}")),
    };
    value.to_string()
}

/// Compiles the program `vertex` + `fragment` of `files` and returns a JSON object with these
/// keys (`docs/reflection.md` describes `reflection`):
/// - `ok`: whether it compiled (warnings allowed);
/// - `diagnostics`: every error and warning, each `{file, line, column, end_line,
///   end_column, severity, code, message, notes}` as `glint --message-format json` writes it;
/// - `layout`: the uniform blocks' members as glslang lists them, `{block, binding, name,
///   type, offset, size}`;
/// - `reflection`: the reflection, or `null`;
/// - `targets`: `{"wgsl" | "glsl-es300" | "glsl330" | "msl" | "hlsl": {vertex, fragment}}`;
/// - `rust`: with `with_rust`, the module glint-build generates for the program (`null` with
///   `rust_error` saying why when it cannot); else `null`.
pub fn compile_tabs(
    files: &BTreeMap<String, String>,
    vertex: &str,
    fragment: &str,
    with_rust: bool,
) -> Value {
    compile_tabs_keeping(files, vertex, fragment, with_rust).0
}

/// [`compile_tabs`], and the compiled program.
fn compile_tabs_keeping(
    files: &BTreeMap<String, String>,
    vertex: &str,
    fragment: &str,
    with_rust: bool,
) -> (Value, Option<Compiled>) {
    let (Some(vs), Some(fs)) = (files.get(vertex), files.get(fragment)) else {
        let missing = if files.contains_key(vertex) {
            fragment
        } else {
            vertex
        };
        return (usage(&format!("no file named '{missing}'")), None);
    };
    let mut all = Files::new();
    let inputs = [
        all.add_stage(vertex, vs.as_str(), Stage::Vertex),
        all.add_stage(fragment, fs.as_str(), Stage::Fragment),
    ];
    let loader: MemoryLoader = files
        .iter()
        .map(|(n, t)| (n.as_str(), t.as_str()))
        .collect();
    let options = Options {
        targets: TARGETS.to_vec(),
        ..Options::default()
    };
    match compile_with_loader(&mut all, &inputs, &options, &loader) {
        Err(diags) => (
            json!({
                "ok": false,
                "diagnostics": diagnostics(&all, &inputs, &diags),
                "layout": [],
                "reflection": null,
                "targets": {},
                "rust": null,
                "rust_error": "the program did not compile",
            }),
            None,
        ),
        Ok(c) => {
            let mut value = compiled(&all, &inputs, &c);
            if with_rust {
                if let (Value::Object(v), Value::Object(r)) =
                    (&mut value, rust_json(&c, vertex, fragment))
                {
                    v.extend(r);
                }
            }
            (value, Some(c))
        }
    }
}

fn compiled(files: &Files, inputs: &[Input], c: &Compiled) -> Value {
    let reflection = glint_core::reflect::reflect(c);
    let layout: Vec<Value> = reflection
        .uniform_blocks
        .iter()
        .flat_map(|b| {
            b.flattened().into_iter().map(move |m| {
                json!({
                    "block": b.name,
                    "binding": b.binding,
                    "name": m.name,
                    "type": m.ty,
                    "offset": m.offset,
                    "size": m.size,
                })
            })
        })
        .collect();
    let mut targets = serde_json::Map::new();
    for t in std::iter::once(Target::Wgsl).chain(TARGETS) {
        let mut stages = serde_json::Map::new();
        for s in &c.stages {
            let key = match s.stage() {
                Stage::Vertex => "vertex",
                Stage::Fragment => "fragment",
                _ => "compute",
            };
            stages.insert(key.into(), s.output(t).map_or(Value::Null, Value::from));
        }
        targets.insert(t.name().into(), Value::Object(stages));
    }
    let errors = c.warnings.iter().any(Diagnostic::is_error);
    json!({
        "ok": !errors,
        "diagnostics": diagnostics(files, inputs, &c.warnings),
        "layout": layout,
        "reflection": serde_json::to_value(&reflection).unwrap_or(Value::Null),
        "targets": targets,
        "rust": null,
        "rust_error": null,
    })
}

/// `{rust, rust_error}`: the Rust module of `c`, or why there is none.
fn rust_json(c: &Compiled, vertex: &str, fragment: &str) -> Value {
    match rust_module(c, vertex, fragment) {
        Ok(r) => json!({"rust": r, "rust_error": null}),
        Err(e) => json!({"rust": null, "rust_error": e}),
    }
}

/// The module glint-build writes for the program, named after the vertex shader's file.
fn rust_module(c: &Compiled, vertex: &str, fragment: &str) -> Result<String, String> {
    let stem = vertex
        .split(['.', '/'])
        .find(|s| !s.is_empty())
        .unwrap_or("program");
    let name = codegen::snake_case(stem);
    codegen::check_names(&name, c)?;
    let files = [vertex.to_string(), fragment.to_string()];
    let options = codegen::CodegenOptions {
        shader_modules: true,
        defines: Vec::new(),
    };
    let module = codegen::program_module_with(&name, &files, c, &options);
    let body = codegen::format(&(codegen::FEATURE_CHECKS.to_string() + &module))?;
    Ok(format!(
        "// Generated by glint-build from {vertex}, {fragment}. Do not edit.\n{body}"
    ))
}

/// The diagnostics as `--message-format json` writes them (one object a line), as an array;
/// a warning the language server can fix also gets `fix`: `{title, file, text}`, the whole
/// file's text with the fix applied.
fn diagnostics(files: &Files, inputs: &[Input], diags: &[Diagnostic]) -> Value {
    let text = render(files, diags, MessageFormat::Json, false);
    Value::Array(
        text.lines()
            .zip(diags)
            .filter_map(|(l, d)| {
                let mut v = serde_json::from_str::<Value>(l).ok()?;
                if let (Some(fix), Value::Object(o)) = (fix_of(files, inputs, d), &mut v) {
                    o.insert("fix".into(), fix);
                }
                Some(v)
            })
            .collect(),
    )
}

/// The language server's fix of warning `d` (`glint_lsp::fixes`), applied to its file.
fn fix_of(files: &Files, inputs: &[Input], d: &Diagnostic) -> Option<Value> {
    if d.is_error() {
        return None;
    }
    let span = d.primary_span()?;
    let f = files.get(span.file);
    // An included file has no stage of its own.
    let stage = inputs.iter().find(|i| i.file == span.file).map(|i| i.stage);
    let fix = glint_lsp::fixes::fix(d, &f.text, span.start as usize, span.end as usize, stage)?;
    Some(json!({
        "title": fix.title,
        "file": f.name,
        "text": glint_lsp::fixes::apply(&f.text, &fix.edits),
    }))
}

/// A problem with the request itself, in the diagnostics' shape.
fn usage(message: &str) -> Value {
    let line = render::usage_error(MessageFormat::Json, None, message);
    json!({
        "ok": false,
        "diagnostics": serde_json::from_str::<Value>(line.trim()).map_or_else(|_| vec![], |v| vec![v]),
        "layout": [],
        "reflection": null,
        "targets": {},
        "rust": null,
        "rust_error": message,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    const LECTURE_VERT: &str = include_str!("../../../shaders/glsl/lecture.vert");
    const LECTURE_FRAG: &str = include_str!("../../../shaders/glsl/lecture.frag");

    fn check(files: &[(&str, &str)], vertex: &str, fragment: &str) -> Value {
        let files: BTreeMap<String, String> = files
            .iter()
            .map(|(n, t)| (n.to_string(), t.to_string()))
            .collect();
        compile_tabs(&files, vertex, fragment, true)
    }

    fn offset_of(out: &Value, name: &str) -> u64 {
        out["layout"]
            .as_array()
            .expect("a layout")
            .iter()
            .find(|m| m["name"] == name)
            .and_then(|m| m["offset"].as_u64())
            .unwrap_or_else(|| panic!("no member {name} in {}", out["layout"]))
    }

    #[test]
    fn the_lecture_compiles_with_its_layout_and_every_target() {
        let out = check(
            &[
                ("lecture.vert", LECTURE_VERT),
                ("lecture.frag", LECTURE_FRAG),
            ],
            "lecture.vert",
            "lecture.frag",
        );
        assert_eq!(out["ok"], true, "{}", out["diagnostics"]);
        assert_eq!(offset_of(&out, "ModelView"), 48);
        assert_eq!(offset_of(&out, "Shininess"), 192);
        for t in ["wgsl", "glsl-es300", "glsl330", "msl", "hlsl"] {
            assert!(
                out["targets"][t]["vertex"]
                    .as_str()
                    .is_some_and(|s| !s.is_empty()),
                "{t}"
            );
            assert!(out["targets"][t]["fragment"].is_string(), "{t}");
        }
        let rust = out["rust"].as_str().expect("the generated Rust");
        assert!(rust.starts_with("// Generated by glint-build from lecture.vert, lecture.frag."));
        assert!(rust.contains("pub mod lecture"), "{rust}");
        // The lecture's own hazards are warnings, located.
        let w1001 = out["diagnostics"]
            .as_array()
            .expect("diagnostics")
            .iter()
            .find(|d| d["code"] == "W1001")
            .expect("W1001");
        assert_eq!(w1001["file"], "lecture.vert");
        // The language server's fix, applied to the file.
        let fixed = w1001["fix"]["text"].as_str().expect("W1001's fix");
        assert!(fixed.contains("max(length("), "{fixed}");
        assert_eq!(w1001["fix"]["file"], "lecture.vert");
        assert_eq!(w1001["line"], 19); // normalize( LightPosition.xyz - pos )
    }

    #[test]
    fn a_typo_is_an_error_at_its_line() {
        let frag = LECTURE_FRAG.replace("gl_FragColor = color;", "gl_FragColor = colr;");
        let out = check(
            &[("lecture.vert", LECTURE_VERT), ("lecture.frag", &frag)],
            "lecture.vert",
            "lecture.frag",
        );
        assert_eq!(out["ok"], false);
        let error = out["diagnostics"]
            .as_array()
            .expect("diagnostics")
            .iter()
            .find(|d| d["severity"] == "error")
            .expect("an error");
        assert_eq!(error["file"], "lecture.frag");
        assert_eq!(error["line"], 8);
        assert!(error["message"]
            .as_str()
            .expect("a message")
            .contains("colr"));
    }

    #[test]
    fn an_include_names_another_tab() {
        let frag =
            "#version 150\n#include \"tint.glsl\"\nout vec4 c;\nvoid main() { c = tint(); }\n";
        let tint = "uniform vec4 Tint;\nvec4 tint() { return Tint; }\n";
        let vert = "#version 150\nin vec4 p;\nvoid main() { gl_Position = p; }\n";
        let out = check(
            &[("a.vert", vert), ("a.frag", frag), ("tint.glsl", tint)],
            "a.vert",
            "a.frag",
        );
        assert_eq!(out["ok"], true, "{}", out["diagnostics"]);
        assert_eq!(offset_of(&out, "Tint"), 0);
        let missing = check(&[("a.vert", vert), ("a.frag", frag)], "a.vert", "a.frag");
        assert_eq!(missing["diagnostics"][0]["code"], "E0122");
        assert_eq!(missing["diagnostics"][0]["line"], 2);
    }

    #[test]
    fn files_that_are_not_an_object_are_one_usage_diagnostic() {
        let out: Value =
            serde_json::from_str(&compile_program_json("[1]", "a.vert", "a.frag", true))
                .expect("JSON");
        assert_eq!(out["ok"], false);
        assert_eq!(out["diagnostics"][0]["code"], "usage");
    }
}
