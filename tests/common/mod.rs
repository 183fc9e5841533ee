//! Helpers shared by glint's end-to-end tests: the external oracles, snapshots, the corpus.

#![allow(dead_code, clippy::print_stderr)]

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::process::Command;

use std::sync::LazyLock;

use glint_core::{compile_program, Compiled, Diagnostic, Files, Input, Options, Stage};
use regex::Regex;

pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The path of `tool` on PATH. The harness (glint-testkit) runs a test that needs a tool only
/// where it is (elsewhere the test shows as ignored; with `CI=true` it fails).
pub fn tool(name: &str) -> PathBuf {
    glint_testkit::tool_path(name)
        .unwrap_or_else(|| panic!("{name} is not on PATH (the test should declare it needs it)"))
}

/// A program of the corpus: `tests/in/programs/NAME.vert` and `NAME.frag`.
pub struct CorpusProgram {
    pub name: String,
    pub vert: PathBuf,
    pub frag: PathBuf,
}

pub fn corpus() -> Vec<CorpusProgram> {
    let dir = root().join("tests/in/programs");
    let mut names: Vec<String> = std::fs::read_dir(&dir)
        .expect("corpus directory")
        .filter_map(|e| e.ok())
        .filter_map(|e| {
            let p = e.path();
            if p.extension()? != "vert" {
                return None;
            }
            Some(p.file_stem()?.to_string_lossy().into_owned())
        })
        .collect();
    names.sort();
    names
        .into_iter()
        .map(|name| CorpusProgram {
            vert: dir.join(format!("{name}.vert")),
            frag: dir.join(format!("{name}.frag")),
            name,
        })
        .collect()
}

/// Loads files under their path relative to the repository root, so that rendered
/// diagnostics are the same on every machine.
pub fn load(paths: &[&Path]) -> (Files, Vec<Input>) {
    let mut files = Files::new();
    let mut inputs = Vec::new();
    for p in paths {
        let text = std::fs::read_to_string(p).expect("readable test input");
        let rel = p.strip_prefix(root()).unwrap_or(p).display().to_string();
        let stage = Stage::from_path(&p.to_string_lossy()).expect("stage from extension");
        inputs.push(files.add_stage(rel, text, stage));
    }
    (files, inputs)
}

pub fn compile(paths: &[&Path]) -> (Files, Result<Compiled, Vec<Diagnostic>>) {
    let (files, inputs) = load(paths);
    let r = compile_program(&files, &inputs, &Options::default());
    (files, r)
}

/// Compares `actual` with the committed snapshot at `tests/out/REL`; with `GLINT_BLESS=1`
/// writes it instead. A missing snapshot is a failure.
pub fn snapshot(rel: &str, actual: &str, failures: &mut Vec<String>) {
    let path = root().join("tests/out").join(rel);
    if std::env::var("GLINT_BLESS").is_ok_and(|v| v == "1") {
        std::fs::create_dir_all(path.parent().expect("has a parent")).expect("mkdir");
        std::fs::write(&path, actual).expect("write snapshot");
        return;
    }
    match std::fs::read_to_string(&path) {
        Ok(expected) if expected == actual => {}
        Ok(_) => failures.push(format!(
            "{rel}: differs from the snapshot (rerun with GLINT_BLESS=1 and review git diff)"
        )),
        Err(_) => failures.push(format!(
            "{rel}: no snapshot (run with GLINT_BLESS=1 to create it, then review it)"
        )),
    }
}

/// Runs a program, returning (exit success, stdout + stderr).
pub fn run(cmd: &mut Command) -> (bool, String) {
    let out = cmd.output().expect("the tool runs");
    let mut s = String::from_utf8_lossy(&out.stdout).into_owned();
    s.push_str(&String::from_utf8_lossy(&out.stderr));
    (out.status.success(), s)
}

/// glslangValidator takes no `#version` to mean GLSL ES 100; the GLSL spec (and glint) say
/// 110. Hand glslang a copy that says so.
pub fn glslang_input(p: &Path, scratch: &Path) -> PathBuf {
    let text = std::fs::read_to_string(p).expect("readable");
    if text.trim_start().starts_with("#version") {
        return p.to_path_buf();
    }
    std::fs::create_dir_all(scratch).expect("scratch dir");
    let copy = scratch.join(p.file_name().expect("a file"));
    std::fs::write(&copy, format!("#version 110\n#line 0\n{text}")).expect("write copy");
    copy
}

/// For the layout oracle: glint lays out a struct that holds samplers as glslang lays out the
/// struct without them (the samplers become uniforms of their own). Where `p` has such a
/// struct, this hands glslang a copy that declares the same uniforms with the sampler members
/// taken out of every struct and no function bodies (nothing then uses the members that
/// went; glslang's SPIR-V keeps every declared uniform in its default block). `None` where
/// `p` has no such struct.
pub fn glslang_layout_without_struct_samplers(p: &Path, scratch: &Path) -> Option<PathBuf> {
    let text = std::fs::read_to_string(p).expect("readable");
    let code = strip_comments(&text);
    let mut out = String::new();
    let mut changed = false;
    // Top level: copy declarations, drop function definitions; inside a struct's braces,
    // drop the members whose type is opaque.
    let b = code.as_bytes();
    let mut i = 0;
    let mut stmt_start = 0;
    while i < b.len() {
        match b[i] {
            b'#' if code[..i].trim_end_matches([' ', '\t']).ends_with('\n') || i == 0 => {
                let end = code[i..].find('\n').map_or(b.len(), |e| i + e);
                out.push_str(&code[stmt_start..=end.min(b.len() - 1)]);
                i = end + 1;
                stmt_start = i;
            }
            b';' => {
                out.push_str(&code[stmt_start..=i]);
                i += 1;
                stmt_start = i;
            }
            b'{' => {
                let close = matching_brace(b, i);
                let head = code[stmt_start..i].trim_end();
                if head.ends_with(')') {
                    // A function definition: it goes.
                    changed = true;
                    i = close + 1;
                    stmt_start = i;
                    continue;
                }
                let body = &code[i + 1..close];
                let is_struct = head.split_whitespace().any(|w| w == "struct");
                out.push_str(&code[stmt_start..=i]);
                for member in body.split_inclusive(';') {
                    let ty = member
                        .split_whitespace()
                        .find(|w| !matches!(*w, "lowp" | "mediump" | "highp"));
                    let opaque = ty.is_some_and(|t| {
                        let t = t.trim_start_matches(['i', 'u']);
                        t.starts_with("sampler") || t.starts_with("image")
                    });
                    if is_struct && opaque {
                        changed = true;
                    } else {
                        out.push_str(member);
                    }
                }
                out.push('}');
                i = close + 1;
                stmt_start = i;
            }
            _ => i += 1,
        }
    }
    out.push_str(&code[stmt_start..]);
    if !changed || !text.contains("struct") {
        return None;
    }
    // Only worth it where a struct lost a sampler.
    let before = code.matches("sampler").count();
    let kept = out.matches("sampler").count();
    let stage_has_struct_sampler = before > kept
        && code.split("struct").skip(1).any(|s| {
            s.split('}')
                .next()
                .is_some_and(|body| body.contains("sampler"))
        });
    if !stage_has_struct_sampler {
        return None;
    }
    out.push_str("\nvoid main() {}\n");
    let dir = scratch.join("without-struct-samplers");
    std::fs::create_dir_all(&dir).expect("scratch dir");
    let copy = dir.join(p.file_name().expect("a file"));
    std::fs::write(&copy, out).expect("write copy");
    Some(copy)
}

fn matching_brace(b: &[u8], open: usize) -> usize {
    let mut depth = 0usize;
    for (k, &c) in b.iter().enumerate().skip(open) {
        match c {
            b'{' => depth += 1,
            b'}' => {
                depth -= 1;
                if depth == 0 {
                    return k;
                }
            }
            _ => {}
        }
    }
    b.len() - 1
}

/// `text` with its comments blanked out (newlines kept, so lines keep their numbers).
fn strip_comments(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while !rest.is_empty() {
        if let Some(r) = rest.strip_prefix("//") {
            let end = r.find('\n').unwrap_or(r.len());
            rest = &r[end..];
        } else if let Some(r) = rest.strip_prefix("/*") {
            let end = r.find("*/").map_or(r.len(), |e| e + 2);
            out.extend(r[..end].chars().filter(|&c| c == '\n'));
            rest = &r[end..];
        } else {
            let c = rest.chars().next().expect("not empty");
            out.push(c);
            rest = &rest[c.len_utf8()..];
        }
    }
    out
}

/// The shader crate's programs, as `shaders/build.rs` lists them
/// (`.program("name", ["glsl/a.vert", "glsl/b.frag"])`).
pub fn shader_crate_programs() -> Vec<CorpusProgram> {
    let build = std::fs::read_to_string(root().join("shaders/build.rs")).expect("shaders/build.rs");
    let mut out = Vec::new();
    // Each `.program(` is followed by three string literals: the name and the two files.
    for call in build.split(".program(").skip(1) {
        let strings: Vec<&str> = call.split('"').skip(1).step_by(2).take(3).collect();
        if let [name, vert, frag] = strings.as_slice() {
            out.push(CorpusProgram {
                name: format!("shaders-{name}"),
                vert: root().join("shaders").join(vert),
                frag: root().join("shaders").join(frag),
            });
        }
    }
    out
}

/// glslang's layout of `gl_DefaultUniformBlock`, read from the SPIR-V it writes (its `-q`
/// reflection misreports strides of scalar arrays inside structs): member path -> offset, named
/// as glint's reflection names them (`s.m`, `a[1].m`, and `a.m` for element 0).
pub fn glslang_block_layout(spvasm: &str, block_name: &str, out: &mut HashMap<String, u32>) {
    let mut names: HashMap<(String, u32), String> = HashMap::new();
    let mut offsets: HashMap<(String, u32), u32> = HashMap::new();
    let mut strides: HashMap<String, u32> = HashMap::new();
    let mut structs: HashMap<String, Vec<String>> = HashMap::new();
    let mut arrays: HashMap<String, (String, String)> = HashMap::new();
    let mut constants: HashMap<String, u32> = HashMap::new();
    let mut block = None;
    for line in spvasm.lines() {
        let words: Vec<&str> = line.split_whitespace().collect();
        match words.as_slice() {
            ["OpName", id, name] if name.trim_matches('"') == block_name => {
                block = Some(id.to_string())
            }
            ["OpMemberName", id, idx, name] => {
                names.insert(
                    (id.to_string(), idx.parse().unwrap_or(0)),
                    name.trim_matches('"').to_string(),
                );
            }
            ["OpMemberDecorate", id, idx, "Offset", off] => {
                offsets.insert(
                    (id.to_string(), idx.parse().unwrap_or(0)),
                    off.parse().unwrap_or(0),
                );
            }
            ["OpDecorate", id, "ArrayStride", st] => {
                strides.insert(id.to_string(), st.parse().unwrap_or(0));
            }
            [id, "=", "OpTypeStruct", members @ ..] => {
                structs.insert(
                    id.to_string(),
                    members.iter().map(|m| m.to_string()).collect(),
                );
            }
            [id, "=", "OpTypeArray", elem, len] => {
                arrays.insert(id.to_string(), (elem.to_string(), len.to_string()));
            }
            [id, "=", "OpConstant", _, value] => {
                constants.insert(id.to_string(), value.parse().unwrap_or(0));
            }
            _ => {}
        }
    }
    struct Cx<'a> {
        names: &'a HashMap<(String, u32), String>,
        offsets: &'a HashMap<(String, u32), u32>,
        strides: &'a HashMap<String, u32>,
        structs: &'a HashMap<String, Vec<String>>,
        arrays: &'a HashMap<String, (String, String)>,
        constants: &'a HashMap<String, u32>,
    }
    fn walk(cx: &Cx, sid: &str, base: u32, prefix: &str, out: &mut HashMap<String, u32>) {
        for (k, ty) in cx.structs[sid].iter().enumerate() {
            let key = (sid.to_string(), k as u32);
            let name = format!(
                "{prefix}{}",
                cx.names.get(&key).cloned().unwrap_or_default()
            );
            let off = base + cx.offsets.get(&key).copied().unwrap_or(0);
            out.insert(name.clone(), off);
            if cx.structs.contains_key(ty) {
                walk(cx, ty, off, &format!("{name}."), out);
            } else if let Some((elem, len)) = cx.arrays.get(ty) {
                if cx.structs.contains_key(elem) {
                    let stride = cx.strides.get(ty).copied().unwrap_or(0);
                    for i in 0..cx.constants.get(len).copied().unwrap_or(0) {
                        out.insert(format!("{name}[{i}]"), off + i * stride);
                        walk(cx, elem, off + i * stride, &format!("{name}[{i}]."), out);
                    }
                    walk(cx, elem, off, &format!("{name}."), out);
                }
            }
        }
    }
    let Some(block) = block else { return };
    let cx = Cx {
        names: &names,
        offsets: &offsets,
        strides: &strides,
        structs: &structs,
        arrays: &arrays,
        constants: &constants,
    };
    walk(&cx, &block, 0, "", out);
}

/// The default block's size from `glslangValidator -q` reflection.
pub fn glslang_block_size(text: &str) -> Option<u32> {
    text.lines()
        .find(|l| l.starts_with("gl_DefaultUniformBlock:"))
        .and_then(|l| l.split(", ").find_map(|f| f.strip_prefix("size ")))
        .and_then(|v| v.parse().ok())
}

/// Compiles each program (label, vertex file, fragment file) and calls `f` with its label and
/// each compiled stage; returns how many stages it saw. A program that does not compile is a
/// panic: the compile tests say why.
pub fn for_each_stage(
    programs: &[(String, PathBuf, PathBuf)],
    mut f: impl FnMut(&str, &glint_core::CompiledStage),
) -> usize {
    let mut n = 0;
    for (label, vert, frag) in programs {
        let (_, r) = compile(&[vert, frag]);
        let c = r.unwrap_or_else(|_| panic!("{label} compiles (see the compile tests)"));
        for s in &c.stages {
            f(label, s);
            n += 1;
        }
    }
    n
}

/// Writes every stage's output of `programs` (SPIR-V for `ext` "spv", else WGSL) to a file and
/// runs `check` on it (`what` names the validator); fails listing each output it refused.
pub fn validate_outputs(
    what: &str,
    ext: &str,
    programs: &[(String, PathBuf, PathBuf)],
    min_stages: usize,
    check: impl Fn(&Path) -> Command,
) {
    let dir = std::env::temp_dir().join(format!("glint-val-{what}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let mut failures = Vec::new();
    let checked = for_each_stage(programs, |label, s| {
        let file = dir.join(format!(
            "{}.{}.{ext}",
            label.replace('/', "-"),
            s.stage().short()
        ));
        let bytes = if ext == "spv" {
            s.spirv_bytes()
        } else {
            s.wgsl
                .clone()
                .expect("the default targets hold WGSL")
                .into_bytes()
        };
        std::fs::write(&file, bytes).expect("write");
        let (ok, out) = run(&mut check(&file));
        if !ok {
            failures.push(format!("{what} {label}.{}: {out}", s.stage().short()));
        }
    });
    assert!(checked >= min_stages, "only {checked} stages checked");
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// The corpus as (name, vertex file, fragment file).
pub fn corpus_programs() -> Vec<(String, PathBuf, PathBuf)> {
    corpus()
        .into_iter()
        .map(|p| (p.name, p.vert, p.frag))
        .collect()
}

/// The real-world collections `tests/in/real/*/` (each with its `SOURCE.md` and
/// `MANIFEST.tsv`): (collection, program name, vertex file, fragment file).
pub fn real_world_programs() -> Vec<(String, String, PathBuf, PathBuf)> {
    let dir = root().join("tests/in/real");
    let mut out = Vec::new();
    let mut collections: Vec<PathBuf> = std::fs::read_dir(&dir)
        .expect("tests/in/real")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.is_dir())
        .collect();
    collections.sort();
    for c in collections {
        let name = c
            .file_name()
            .expect("a name")
            .to_string_lossy()
            .into_owned();
        let manifest = std::fs::read_to_string(c.join("MANIFEST.tsv")).expect("MANIFEST.tsv");
        assert!(c.join("SOURCE.md").is_file(), "{name}: no SOURCE.md");
        for line in manifest.lines().skip(1) {
            let program = line.split('\t').next().expect("a name");
            let vert = c.join(format!("{program}.vert"));
            let frag = c.join(format!("{program}.frag"));
            assert!(
                vert.is_file() && frag.is_file(),
                "{name}/{program}: files missing"
            );
            out.push((name.clone(), program.to_string(), vert, frag));
        }
    }
    out
}

static VERSION: LazyLock<Regex> = LazyLock::new(|| {
    Regex::new(r"(?m)^[ \t]*#[ \t]*version[ \t]+(\d+)[ \t]*(\w+)?").expect("regex")
});
static COMMENT: LazyLock<Regex> =
    LazyLock::new(|| Regex::new(r"(?s)/\*.*?\*/|//[^\n]*").expect("regex"));
static VULKAN: LazyLock<Vec<Regex>> = LazyLock::new(|| {
    [
        r"\blayout\s*\([^)]*\bset\s*=",
        r"\bpush_constant\b",
        r"\bconstant_id\b",
        r"\bGL_KHR_vulkan_glsl\b",
        r"\bgl_VertexIndex\b",
        r"\bgl_InstanceIndex\b",
        r"\b[iu]?subpassInput(MS)?\b",
        // A separate texture type as a declaration's type (`texture2D tex;`), not the legacy
        // `texture2D(...)` call.
        r"\b[iu]?texture(1D|2D|3D|Cube|2DRect|Buffer)(Array)?(MS)?(Array)?\s+[A-Za-z_]\w*\s*[;\[,]",
        r"\bsampler(Shadow)?\s+[A-Za-z_]\w*\s*[;\[,]",
    ]
    .iter()
    .map(|r| Regex::new(r).expect("regex"))
    .collect()
});

/// Whether a file is written for Vulkan, so that glslangValidator judges it with `-V`: a
/// `#version` of 440 or later that is not `compatibility`, or descriptor sets, push constants,
/// specialization constants, Vulkan's built-ins, subpass inputs or separate textures and
/// samplers.
pub fn vulkan_style(path: &Path) -> bool {
    let bytes = std::fs::read(path).unwrap_or_default();
    let text = COMMENT
        .replace_all(&String::from_utf8_lossy(&bytes), " ")
        .into_owned();
    if let Some(c) = VERSION.captures(&text) {
        let version: u32 = c[1].parse().unwrap_or(0);
        if version >= 440 && c.get(2).map_or("", |m| m.as_str()) != "compatibility" {
            return true;
        }
    }
    VULKAN.iter().any(|r| r.is_match(&text))
}
