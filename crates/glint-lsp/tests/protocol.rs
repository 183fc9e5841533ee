//! The server through the protocol (an in-memory connection, the messages an editor sends):
//! diagnostics on open and change, in every file of the program and in included files; hover,
//! definition, references, symbols, semantic tokens and code actions on the lecture's
//! shaders; requests it cannot answer; and, without the protocol, every fix of the corpus
//! applied and a half-typed line at positions of every corpus file.

#![allow(clippy::print_stdout)] // the sweep's count is printed for the record

use std::path::{Path, PathBuf};
use std::time::Duration;

use glint_lsp::analysis::{Analysis, Workspace};
use glint_lsp::{convert, fixes};
use lsp_server::{Connection, Message, Notification, Request, RequestId};
use lsp_types as lsp;
use serde_json::{json, Value};

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// A scratch folder holding copies of `files` (repository paths) under their file names.
fn scratch(name: &str, files: &[&str]) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("glint-lsp-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("scratch dir");
    for f in files {
        let p = repo().join(f);
        std::fs::copy(&p, dir.join(p.file_name().expect("a name"))).expect("copy");
    }
    dir.canonicalize().expect("canonical")
}

struct Client {
    conn: Connection,
    next: i32,
    notifications: Vec<Notification>,
    thread: Option<std::thread::JoinHandle<Result<(), String>>>,
}

impl Client {
    fn start(root: &Path) -> Client {
        let (server, conn) = Connection::memory();
        let thread = std::thread::spawn(move || glint_lsp::serve(server));
        let mut c = Client {
            conn,
            next: 1,
            notifications: Vec::new(),
            thread: Some(thread),
        };
        let root = convert::uri(root).expect("a uri");
        let caps = c.request(
            "initialize",
            json!({ "processId": null, "rootUri": root, "capabilities": {} }),
        );
        assert!(
            caps["capabilities"]["hoverProvider"]
                .as_bool()
                .unwrap_or(false),
            "{caps}"
        );
        c.notify("initialized", json!({}));
        c
    }

    fn notify(&self, method: &str, params: Value) {
        self.conn
            .sender
            .send(Message::Notification(Notification::new(
                method.into(),
                params,
            )))
            .expect("send");
    }

    /// Sends a request and waits for its response: the result, or the error as
    /// `{"error": ...}`.
    fn request(&mut self, method: &str, params: Value) -> Value {
        let id = RequestId::from(self.next);
        self.next += 1;
        self.conn
            .sender
            .send(Message::Request(Request::new(
                id.clone(),
                method.into(),
                params,
            )))
            .expect("send");
        loop {
            match self
                .conn
                .receiver
                .recv_timeout(Duration::from_secs(60))
                .expect("an answer within a minute")
            {
                Message::Response(r) if r.id == id => {
                    return match r.response_result {
                        Err(e) => json!({ "error": e.message }),
                        Ok(v) => v,
                    };
                }
                Message::Notification(n) => self.notifications.push(n),
                _ => {}
            }
        }
    }

    /// The next diagnostics published for `path`.
    fn diagnostics(&mut self, path: &Path) -> Vec<lsp::Diagnostic> {
        let uri = convert::uri(path).expect("a uri");
        loop {
            if let Some(i) = self.notifications.iter().position(|n| {
                n.method == "textDocument/publishDiagnostics" && n.params["uri"] == json!(uri)
            }) {
                let n = self.notifications.remove(i);
                let p: lsp::PublishDiagnosticsParams =
                    serde_json::from_value(n.params).expect("diagnostics");
                return p.diagnostics;
            }
            let m = self
                .conn
                .receiver
                .recv_timeout(Duration::from_secs(60))
                .unwrap_or_else(|_| {
                    let got: Vec<String> = self
                        .notifications
                        .iter()
                        .map(|n| n.params["uri"].to_string())
                        .collect();
                    panic!("no diagnostics for {} (published: {got:?})", path.display())
                });
            if let Message::Notification(n) = m {
                self.notifications.push(n);
            }
        }
    }

    /// The last diagnostics published for `path` once the server has been quiet for half a
    /// second.
    fn settled(&mut self, path: &Path) -> Vec<lsp::Diagnostic> {
        while let Ok(m) = self.conn.receiver.recv_timeout(Duration::from_millis(500)) {
            if let Message::Notification(n) = m {
                self.notifications.push(n);
            }
        }
        let uri = json!(convert::uri(path).expect("a uri"));
        let mut last = None;
        self.notifications.retain(|n| {
            let this = n.method == "textDocument/publishDiagnostics" && n.params["uri"] == uri;
            if this {
                last = Some(n.params.clone());
            }
            !this
        });
        let p: lsp::PublishDiagnosticsParams = serde_json::from_value(
            last.unwrap_or_else(|| panic!("nothing for {}", path.display())),
        )
        .expect("diagnostics");
        p.diagnostics
    }

    fn open(&self, path: &Path) {
        let text = std::fs::read_to_string(path).expect("readable");
        self.notify(
            "textDocument/didOpen",
            json!({ "textDocument": { "uri": convert::uri(path), "languageId": "glsl", "version": 1, "text": text } }),
        );
    }

    fn change(&self, path: &Path, version: i32, text: &str) {
        self.notify(
            "textDocument/didChange",
            json!({ "textDocument": { "uri": convert::uri(path), "version": version }, "contentChanges": [{ "text": text }] }),
        );
    }

    fn at(&mut self, method: &str, path: &Path, line: u32, character: u32) -> Value {
        self.request(
            method,
            json!({ "textDocument": { "uri": convert::uri(path) }, "position": { "line": line, "character": character }, "context": { "includeDeclaration": true } }),
        )
    }

    fn stop(mut self) {
        let r = self.request("shutdown", Value::Null);
        assert_eq!(r, Value::Null);
        self.notify("exit", Value::Null);
        let t = self.thread.take().expect("the server thread");
        t.join()
            .expect("the server thread ends")
            .expect("the server ends cleanly");
    }
}

/// The (line, character) of the first `needle` in `path`, plus `offset` characters.
fn find(path: &Path, needle: &str, offset: u32) -> (u32, u32) {
    let text = std::fs::read_to_string(path).expect("readable");
    let i = text.find(needle).unwrap_or_else(|| panic!("no '{needle}'"));
    let p = convert::position(&text, i);
    (p.line, p.character + offset)
}

fn codes(ds: &[lsp::Diagnostic]) -> Vec<String> {
    ds.iter()
        .map(|d| match &d.code {
            Some(lsp::NumberOrString::String(s)) => s.clone(),
            _ => String::new(),
        })
        .collect()
}

fn lecture_diagnostics_hover_and_navigation() {
    let dir = scratch(
        "lecture",
        &["shaders/glsl/lecture.vert", "shaders/glsl/lecture.frag"],
    );
    let (vert, frag) = (dir.join("lecture.vert"), dir.join("lecture.frag"));
    let mut c = Client::start(&dir);
    c.open(&vert);
    // Opening one stage checks the whole program: both files get their diagnostics.
    let v = c.diagnostics(&vert);
    let f = c.diagnostics(&frag);
    let mut vc = codes(&v);
    vc.sort();
    assert_eq!(
        vc,
        ["W1001", "W1001", "W1002", "W1003", "W1004", "W1005"],
        "{v:?}"
    );
    assert_eq!(codes(&f), ["W1006"], "{f:?}");
    // glint check says lecture.vert:19:38 for W1004 (one-based).
    let w1004 = v
        .iter()
        .find(|d| codes(std::slice::from_ref(d)) == ["W1004"])
        .expect("W1004");
    assert_eq!(
        (w1004.range.start.line, w1004.range.start.character),
        (18, 37)
    );
    assert!(
        w1004
            .message
            .contains("\nnote: use LightPosition.xyz - LightPosition.w * pos"),
        "{}",
        w1004.message
    );

    // Hover over a uniform: its std140 layout, block and generated Rust field.
    let (l, ch) = find(&vert, "ModelView*vec4", 2);
    let h = c.at("textDocument/hover", &vert, l, ch);
    let text = h["contents"]["value"]
        .as_str()
        .unwrap_or_default()
        .to_string();
    for want in [
        "`mat4 ModelView`",
        "offset 48, size 64, alignment 16, matrix stride 16",
        "binding 0",
        "lecture::Uniforms::model_view: glam::Mat4",
    ] {
        assert!(text.contains(want), "hover lacks '{want}':\n{text}");
    }
    let (l, ch) = find(&vert, "Shininess )", 0);
    let text = c.at("textDocument/hover", &vert, l, ch)["contents"]["value"].to_string();
    assert!(text.contains("offset 192, size 4, alignment 4"), "{text}");
    // A varying: both stages' declarations and the location.
    let (l, ch) = find(&frag, "color", 0);
    let text = c.at("textDocument/hover", &frag, l, ch)["contents"]["value"]
        .as_str()
        .unwrap_or_default()
        .to_string();
    assert!(text.contains("at location 0"), "{text}");
    assert!(
        text.contains("vertex: `out vec4 color; //vertex shade` (lecture.vert:5)"),
        "{text}"
    );
    assert!(
        text.contains("fragment: `in vec4 color;` (lecture.frag:4)"),
        "{text}"
    );
    // A legacy built-in.
    let (l, ch) = find(&frag, "gl_FragColor", 3);
    let text = c.at("textDocument/hover", &frag, l, ch)["contents"]["value"].to_string();
    assert!(text.contains("output at location 0"), "{text}");

    // Definition of a varying: both stages; of a local: its declaration.
    let (l, ch) = find(&frag, "color;\n", 0);
    let d = c.at("textDocument/definition", &frag, l, ch);
    let uris: Vec<&str> = d
        .as_array()
        .expect("locations")
        .iter()
        .filter_map(|x| x["uri"].as_str())
        .collect();
    assert_eq!(uris.len(), 2, "{d}");
    assert!(
        uris.iter().any(|u| u.ends_with("lecture.vert"))
            && uris.iter().any(|u| u.ends_with("lecture.frag")),
        "{d}"
    );
    let (l, ch) = find(&vert, "normalize( L + E )", 11);
    let d = c.at("textDocument/definition", &vert, l, ch);
    let (dl, _) = find(&vert, "vec3 L =", 5);
    assert_eq!(d[0]["range"]["start"]["line"], json!(dl), "{d}");
    // References of a uniform: every use in the program.
    let (l, ch) = find(&vert, "uniform float Shininess", 14);
    let r = c.at("textDocument/references", &vert, l, ch);
    assert_eq!(r.as_array().map(Vec::len), Some(2), "{r}");

    // Symbols and semantic tokens.
    let s = c.request(
        "textDocument/documentSymbol",
        json!({ "textDocument": { "uri": convert::uri(&vert) } }),
    );
    let names: Vec<&str> = s
        .as_array()
        .expect("symbols")
        .iter()
        .filter_map(|x| x["name"].as_str())
        .collect();
    for want in [
        "vPosition",
        "vNormal",
        "color",
        "ModelView",
        "Shininess",
        "main",
    ] {
        assert!(names.contains(&want), "{names:?}");
    }
    let t = c.request(
        "textDocument/semanticTokens/full",
        json!({ "textDocument": { "uri": convert::uri(&frag) } }),
    );
    // gl_FragColor: one deprecated variable (type 2, modifier bit 0).
    let data = t["data"].as_array().expect("data");
    assert_eq!(data.len(), 5, "{t}");
    assert_eq!(
        (data[2].as_u64(), data[3].as_u64(), data[4].as_u64()),
        (Some(12), Some(2), Some(1)),
        "{t}"
    );

    // The W1006 fix, applied through the protocol's edit, compiles without it.
    let (l, ch) = find(&frag, "gl_FragColor", 0);
    let actions = c.request(
        "textDocument/codeAction",
        json!({ "textDocument": { "uri": convert::uri(&frag) }, "range": { "start": { "line": l, "character": ch }, "end": { "line": l, "character": ch } }, "context": { "diagnostics": [] } }),
    );
    let action = &actions[0];
    assert!(
        action["title"]
            .as_str()
            .is_some_and(|t| t.contains("out vec4 fragColor")),
        "{actions}"
    );
    let edits: Vec<lsp::TextEdit> = serde_json::from_value(
        action["edit"]["changes"][convert::uri(&frag).expect("uri").as_str()].clone(),
    )
    .expect("edits");
    let text = std::fs::read_to_string(&frag).expect("text");
    let fixed = apply_lsp_edits(&text, &edits);
    c.change(&frag, 2, &fixed);
    let f = c.diagnostics(&frag);
    assert!(codes(&f).is_empty(), "{f:?}\n{fixed}");
    c.stop();
}

fn apply_lsp_edits(text: &str, edits: &[lsp::TextEdit]) -> String {
    let mut edits: Vec<fixes::Edit> = edits
        .iter()
        .map(|e| fixes::Edit {
            start: convert::offset(text, e.range.start),
            end: convert::offset(text, e.range.end),
            text: e.new_text.clone(),
        })
        .collect();
    edits.sort_by_key(|e| e.start);
    fixes::apply(text, &edits)
}

/// A link error is shown in both stages; an error in an included file in that file; a
/// half-typed edit gets diagnostics; requests the server cannot answer get an answer.
fn links_includes_and_bad_requests() {
    let dir = scratch("link", &[]);
    let vert = dir.join("p.vert");
    let frag = dir.join("p.frag");
    std::fs::write(&vert, "#version 150\nin vec4 pos;\nout vec3 tint;\n#include \"common.glsl\"\nvoid main() { tint = vec3(1.0); gl_Position = pos; }\n").expect("write");
    std::fs::write(
        &frag,
        "#version 150\nin vec3 tint;\nout vec4 c;\nvoid main() { c = vec4(tint, 1.0); }\n",
    )
    .expect("write");
    std::fs::write(
        dir.join("common.glsl"),
        "float helper(float x) { return x * ; }\n",
    )
    .expect("write");
    let mut c = Client::start(&dir);
    c.open(&vert);
    let common = c.diagnostics(&dir.join("common.glsl"));
    assert!(
        !common.is_empty() && common[0].severity == Some(lsp::DiagnosticSeverity::ERROR),
        "{common:?}"
    );
    assert_eq!(common[0].range.start.line, 0, "{common:?}");
    // Fixed and saved: the included file's diagnostics are cleared.
    std::fs::write(
        dir.join("common.glsl"),
        "float helper(float x) { return x * 2.0; }\n",
    )
    .expect("write");
    c.notify(
        "textDocument/didSave",
        json!({ "textDocument": { "uri": convert::uri(&dir.join("common.glsl")) } }),
    );
    let common = c.diagnostics(&dir.join("common.glsl"));
    assert!(common.is_empty(), "{common:?}");
    // The fragment stage edited so that the varying's types disagree: an error in both
    // stages, each pointing at the other.
    c.open(&frag);
    c.change(
        &frag,
        2,
        "#version 150\nin vec4 tint;\nout vec4 c;\nvoid main() { c = tint; }\n",
    );
    let (v, f) = (c.settled(&vert), c.settled(&frag));
    assert!(
        v.iter()
            .any(|d| d.severity == Some(lsp::DiagnosticSeverity::ERROR)),
        "{v:?}"
    );
    assert!(
        f.iter()
            .any(|d| d.severity == Some(lsp::DiagnosticSeverity::ERROR)),
        "{f:?}"
    );
    let link = f
        .iter()
        .find(|d| d.related_information.is_some())
        .expect("related information");
    let related = &link.related_information.as_ref().expect("related")[0];
    assert!(
        related.location.uri.as_str().ends_with("p.vert"),
        "{related:?}"
    );
    assert_eq!(related.location.range.start.line, 2, "{related:?}");

    // A half-typed line.
    c.change(
        &vert,
        2,
        "#version 150\nin vec4 pos;\nout vec4 tint;\nvoid main() { tint = pos; gl_Position = po",
    );
    let v = c.diagnostics(&vert);
    assert!(
        v.iter()
            .any(|d| d.severity == Some(lsp::DiagnosticSeverity::ERROR)),
        "{v:?}"
    );
    // Requests it cannot answer: a file outside, bad parameters, an unknown method.
    let r = c.at("textDocument/hover", Path::new("/nonexistent/x.frag"), 0, 0);
    assert_eq!(r, Value::Null);
    let r = c.request("textDocument/hover", json!({ "nonsense": true }));
    assert!(r["error"].is_string(), "{r}");
    let r = c.request("workspace/unknownThing", json!({}));
    assert!(r["error"].is_string(), "{r}");
    // Still serving.
    let r = c.at("textDocument/hover", &vert, 1, 9);
    assert!(
        r["contents"]["value"]
            .as_str()
            .is_some_and(|t| t.contains("vertex input")),
        "{r}"
    );
    c.stop();
}

/// A `glint.toml` program (files with other names, a define, an include folder); definition
/// of an `#include` and of a macro.
fn glint_toml_programs_includes_and_macros() {
    let dir = scratch("toml", &[]);
    std::fs::create_dir_all(dir.join("inc")).expect("mkdir");
    std::fs::write(
        dir.join("glint.toml"),
        "[[program]]\nname = \"lit\"\nfiles = [\"lit.vert\", \"shade.frag\"]\ndefines = { SCALE = \"2.0\" }\ninclude = [\"inc\"]\n",
    )
    .expect("write");
    std::fs::write(dir.join("lit.vert"), "#version 150\nin vec4 pos;\nout vec4 tint;\nvoid main() { tint = pos * SCALE; gl_Position = pos; }\n").expect("write");
    let frag = dir.join("shade.frag");
    std::fs::write(&frag, "#version 150\n#include \"common.glsl\"\n#define GAIN 3.0\nin vec4 tint;\nout vec4 c;\nvoid main() { c = tint * GAIN * helper(1.0); }\n").expect("write");
    std::fs::write(
        dir.join("inc/common.glsl"),
        "float helper(float x) { return x; }\n",
    )
    .expect("write");
    let mut c = Client::start(&dir);
    c.open(&frag);
    // The define makes the vertex stage compile; the fragment stage reads the include.
    assert!(c.settled(&frag).is_empty());
    // The program is the one glint.toml names: hover knows the varying in both files.
    let (l, ch) = find(&frag, "tint;", 0);
    let text = c.at("textDocument/hover", &frag, l, ch)["contents"]["value"].to_string();
    assert!(
        text.contains("lit.vert") && text.contains("shade.frag"),
        "{text}"
    );
    let d = c.at("textDocument/definition", &frag, 1, 12);
    assert!(
        d[0]["uri"]
            .as_str()
            .is_some_and(|u| u.ends_with("inc/common.glsl")),
        "{d}"
    );
    let (l, ch) = find(&frag, "GAIN * helper", 1);
    let d = c.at("textDocument/definition", &frag, l, ch);
    assert_eq!(d[0]["range"]["start"]["line"], json!(2), "{d}");
    let (l, ch) = find(&frag, "helper(1.0)", 1);
    let d = c.at("textDocument/definition", &frag, l, ch);
    assert!(
        d[0]["uri"]
            .as_str()
            .is_some_and(|u| u.ends_with("inc/common.glsl")),
        "{d}"
    );
    c.stop();
}

/// Every program of the corpus, the shader crate and the real-world collections: (vertex,
/// fragment).
fn corpus() -> Vec<(PathBuf, PathBuf)> {
    let mut out = Vec::new();
    let dirs = [
        repo().join("tests/in/programs"),
        repo().join("shaders/glsl"),
    ];
    for d in &dirs {
        let mut names: Vec<PathBuf> = std::fs::read_dir(d)
            .expect("dir")
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.extension().is_some_and(|e| e == "vert"))
            .collect();
        names.sort();
        for v in names {
            let f = v.with_extension("frag");
            if f.is_file() {
                out.push((v, f));
            }
        }
    }
    let real = repo().join("tests/in/real/learnopengl");
    let manifest = std::fs::read_to_string(real.join("MANIFEST.tsv")).expect("manifest");
    for line in manifest.lines().skip(1) {
        let n = line.split('\t').next().expect("name");
        out.push((
            real.join(format!("{n}.vert")),
            real.join(format!("{n}.frag")),
        ));
    }
    out
}

/// Every fix glint offers in the corpus, applied alone: the program still compiles and the
/// file has one warning of that code fewer.
fn every_fix_compiles_and_silences_its_warning() {
    let mut applied = std::collections::BTreeMap::<&str, usize>::new();
    let mut failures = Vec::new();
    for (v, f) in corpus() {
        let ws = Workspace::new(None);
        let Some(key) = ws.program_of(&v) else {
            continue;
        };
        if !key.files.iter().any(|(p, _)| *p == f) {
            continue;
        }
        let a = Analysis::run(&ws, &key);
        if a.compiled.is_none() {
            continue;
        }
        for d in &a.diagnostics {
            let Some(span) = d.primary_span() else {
                continue;
            };
            let file = a.files.get(span.file);
            let Some(stage) = a.stage_of(span.file) else {
                continue;
            };
            let Some(fix) = fixes::fix(
                d,
                &file.text,
                span.start as usize,
                span.end as usize,
                Some(stage),
            ) else {
                continue;
            };
            let path = PathBuf::from(&file.name);
            let fixed = fixes::apply(&file.text, &fix.edits);
            let mut ws2 = Workspace::new(None);
            ws2.open(path.clone(), fixed.clone());
            let b = Analysis::run(&ws2, &key);
            let count = |x: &Analysis| {
                x.diagnostics
                    .iter()
                    .filter(|e| {
                        e.code == d.code
                            && e.primary_span()
                                .is_some_and(|s| x.files.get(s.file).name == file.name)
                    })
                    .count()
            };
            if b.compiled.is_none() {
                let errors: Vec<&String> = b
                    .diagnostics
                    .iter()
                    .filter(|e| e.is_error())
                    .map(|e| &e.message)
                    .collect();
                failures.push(format!(
                    "{}: '{}' breaks it: {errors:?}\n{fixed}",
                    file.name, fix.title
                ));
            } else if count(&b) >= count(&a) {
                failures.push(format!(
                    "{}: '{}' leaves the {} warning",
                    file.name, fix.title, d.code
                ));
            } else {
                *applied.entry(d.code).or_default() += 1;
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n\n"));
    for code in ["W1001", "W1002", "W1006", "W1007"] {
        assert!(
            applied.get(code).copied().unwrap_or(0) >= 3,
            "only {applied:?}"
        );
    }
}

/// A half-typed line at positions of every corpus file: the compile and every feature answer,
/// none panics (a panic inside the compile would be an E9000 diagnostic: none may appear).
fn half_typed_lines_never_break_the_server() {
    let mut checked = 0;
    for (v, f) in corpus() {
        for path in [&v, &f] {
            let text = std::fs::read_to_string(path).expect("readable");
            let lines: Vec<&str> = text.split_inclusive('\n').collect();
            let key = Workspace::new(None).program_of(path).expect("a program");
            // Every position of the lecture's files; elsewhere every seventh position of every
            // fifth line (the whole sweep, every position of every file, with
            // GLINT_FULL_SWEEP=1: minutes in a release build).
            let full = std::env::var("GLINT_FULL_SWEEP").is_ok_and(|v| v == "1")
                || path.to_string_lossy().contains("lecture");
            for (n, line) in lines.iter().enumerate() {
                if !full && n % 5 != 0 {
                    continue;
                }
                let step = if full { 1 } else { 7 };
                for cut in (0..line.len())
                    .step_by(step)
                    .filter(|c| line.is_char_boundary(*c))
                {
                    let start: usize = lines[..n].iter().map(|l| l.len()).sum();
                    let at = start + cut;
                    let half = format!("{}{}", &text[..at], &text[start + line.len()..]);
                    let mut ws = Workspace::new(None);
                    ws.open(path.clone(), half.clone());
                    let a = Analysis::run(&ws, &key);
                    assert!(
                        !a.diagnostics.iter().any(glint_core::is_internal),
                        "{} cut at line {} column {cut}: {:?}",
                        path.display(),
                        n + 1,
                        a.diagnostics.iter().find(|d| glint_core::is_internal(d))
                    );
                    let _ = glint_lsp::features::hover(&a, path, &half, at);
                    let _ = glint_lsp::features::definition(&a, path, &half, at);
                    let _ = glint_lsp::features::document_symbols(&half);
                    let _ = glint_lsp::features::semantic_tokens(&half);
                    checked += 1;
                }
            }
        }
    }
    assert!(checked > 5_000, "only {checked} positions");
    println!("half-typed lines: {checked} positions checked");
}

/// Hover over a compute program's buffer members: std430 offsets (a struct's members within
/// it), the runtime-sized array's stride, the push constants and separate resources.
fn buffer_members_hover_with_their_std430_layout() {
    let dir = scratch(
        "compute",
        &[
            "examples/compute-app/glsl/particles.comp",
            "examples/compute-app/glsl/histogram.comp",
            "examples/compute-app/glsl/scale.comp",
            "examples/compute-app/glsl/gradient.comp",
        ],
    );
    let mut c = Client::start(&dir);
    let hover = |c: &mut Client, file: &Path, needle: &str| -> String {
        c.open(file);
        let _ = c.diagnostics(file);
        let (l, ch) = find(file, needle, 1);
        c.at("textDocument/hover", file, l, ch)["contents"]["value"]
            .as_str()
            .unwrap_or_default()
            .to_string()
    };
    let particles = dir.join("particles.comp");
    for (needle, wants) in [
        (
            "mass;",
            &["`float mass`", "std430: offset 12 in its struct, size 4"][..],
        ),
        (
            "particles[];",
            &[
                "`Particle particles[]`",
                "element stride 32",
                "buffer block `Particles` (set 0, binding 0, read-write)",
            ][..],
        ),
    ] {
        let text = hover(&mut c, &particles, needle);
        for want in wants {
            assert!(
                text.contains(want),
                "hover of {needle} lacks '{want}':\n{text}"
            );
        }
    }
    let text = hover(&mut c, &dir.join("histogram.comp"), "bins[16]");
    assert!(
        text.contains("std430: offset 0, size 64, array stride 4"),
        "{text}"
    );
    let text = hover(&mut c, &dir.join("scale.comp"), "count;");
    assert!(text.contains("**push constant** `uint count`"), "{text}");
    // `layout(offset = 16)` places it.
    assert!(text.contains("std430: offset 16, size 4"), "{text}");
    let text = hover(&mut c, &dir.join("gradient.comp"), "ramp;");
    assert!(
        text.contains(
            "**storage texture** `image2D ramp`: set 0, binding 0, format rgba8unorm, access write"
        ),
        "{text}"
    );
    c.stop();
}

glint_testkit::harness! {
    lecture_diagnostics_hover_and_navigation,
    buffer_members_hover_with_their_std430_layout,
    links_includes_and_bad_requests,
    glint_toml_programs_includes_and_macros,
    every_fix_compiles_and_silences_its_warning,
    half_typed_lines_never_break_the_server,
}
