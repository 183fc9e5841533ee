//! The collections of `tests/in/unseen/*/`: real GLSL from public repositories, each file
//! unchanged, with its source, commit and licence (`SOURCE.md`, `MANIFEST.tsv`; the vertex and
//! fragment pairs as each repository pairs them in `PROGRAMS.tsv`). Unlike `tests/in/real/`,
//! not every item compiles: many use what WebGPU lacks. This test measures them all against
//! glslangValidator and checks what it measured against the table in
//! `docs/compatibility.md` (`GLINT_BLESS=1` writes the table instead):
//!
//! - items: each stage file alone (files only `#include`d are not items) and each program of
//!   `PROGRAMS.tsv` (vertex + fragment, linked);
//! - glslang: `glslangValidator -V --target-env vulkan1.1` for a Vulkan-style item (a file at
//!   `#version` 440 or later that is not `compatibility`, or one that uses descriptor sets,
//!   push constants, specialization constants, Vulkan's built-ins, subpass inputs or separate
//!   textures and samplers), `-l` (GL rules, linked) for the others;
//! - glint: the item compiled in-process as `glint check` compiles it (the collection's folder
//!   on the include path); a geometry, tessellation, mesh or task stage is refused (E0119).
//!
//! It fails where glint ends in an internal error, where a validator (spirv-val, the naga CLI,
//! tint) refuses an output glint wrote, where glint's offset of a block member differs from
//! glslang's SPIR-V, or where the counts differ from the table. Run with `--nocapture` (the
//! harness prints anyway) to see the commonest refusals. A collection holding a `HELD_OUT` file
//! is counted in the table but left out of the refusals printed: it measures whether a rule
//! fixed from the others is general. `GLINT_UNSEEN_SHOW=E0314` also prints each item (not held
//! out) whose refusal starts with that text.

#![allow(clippy::print_stdout)] // the commonest refusals and the table: the measurement's report

mod common;

use std::collections::{BTreeMap, HashMap};
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{LazyLock, Mutex};

use common::{glslang_block_layout, root, run, tool, vulkan_style};
use glint_core::reflect::{reflect, BufferMember, Reflection};
use glint_core::{compile_with_includes, is_internal, Files, Options, Stage};
use regex::Regex;

/// One item: a stage file alone, or a program (vertex + fragment).
struct Item {
    collection: String,
    /// The collection holds a `HELD_OUT` file: its refusals are counted, never printed, so
    /// that nobody chooses rules from them.
    held_out: bool,
    name: String,
    files: Vec<PathBuf>,
    vulkan: bool,
}

/// What was measured of one item.
#[derive(Default)]
struct Measured {
    glslang: bool,
    compiled: bool,
    internal: bool,
    /// The first error's code and message, with names and numbers as `X`.
    refusal: Option<String>,
    /// Outputs a validator refused, and layout disagreements with glslang.
    failures: Vec<String>,
    /// Block members whose offsets were compared with glslang's.
    compared: usize,
}

/// A TSV file's rows as maps from its header's column names.
fn rows(path: &Path) -> Vec<HashMap<String, String>> {
    let Ok(text) = std::fs::read_to_string(path) else {
        return Vec::new();
    };
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap_or_default().split('\t').collect();
    lines
        .filter(|l| !l.is_empty())
        .map(|l| {
            header
                .iter()
                .zip(l.split('\t'))
                .map(|(h, v)| (h.to_string(), v.to_string()))
                .collect()
        })
        .collect()
}

const STAGES: [&str; 8] = [
    "vert", "frag", "comp", "geom", "tesc", "tese", "mesh", "task",
];

/// The collections whose files are here (a collection whose licence forbids copying lists
/// its files in `MANIFEST.tsv` only), and their items.
fn items() -> Vec<Item> {
    let dir = root().join("tests/in/unseen");
    let mut collections: Vec<PathBuf> = std::fs::read_dir(&dir)
        .expect("tests/in/unseen")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.join("MANIFEST.tsv").is_file())
        .collect();
    collections.sort();
    let mut out = Vec::new();
    for c in collections {
        let collection = c
            .file_name()
            .expect("a name")
            .to_string_lossy()
            .into_owned();
        let held_out = c.join("HELD_OUT").is_file();
        let mut add = |name: String, files: Vec<PathBuf>| {
            if files.iter().all(|f| f.is_file()) {
                let vulkan = files.iter().any(|f| vulkan_style(f));
                out.push(Item {
                    collection: collection.clone(),
                    held_out,
                    name,
                    files,
                    vulkan,
                });
            }
        };
        for row in rows(&c.join("MANIFEST.tsv")) {
            if STAGES.contains(&row["stage"].as_str()) {
                add(row["name"].clone(), vec![c.join(&row["name"])]);
            }
        }
        for row in rows(&c.join("PROGRAMS.tsv")) {
            add(
                format!("program:{}", row["program"]),
                vec![c.join(&row["vertex"]), c.join(&row["fragment"])],
            );
        }
    }
    out
}

/// A message with its quoted names and its numbers as `X`, so that refusals of one kind
/// count together.
fn message_class(code: &str, message: &str) -> String {
    static QUOTED: LazyLock<Regex> =
        LazyLock::new(|| Regex::new(r#"'[^']*'|"[^"]*"|`[^`]*`"#).expect("regex"));
    static NUMBER: LazyLock<Regex> =
        LazyLock::new(|| Regex::new(r"\b\d+(\.\d+)?\b").expect("regex"));
    let m = QUOTED.replace_all(message, "X");
    format!("{code} {}", NUMBER.replace_all(&m, "X"))
}

/// The tools this test runs.
struct Tools {
    glslang: PathBuf,
    spirv_val: PathBuf,
    spirv_dis: PathBuf,
    naga: PathBuf,
    tint: PathBuf,
}

/// Measures one item in `scratch` (its own empty folder).
fn measure(item: &Item, tools: &Tools, scratch: &Path) -> Measured {
    let folder = item.files[0].parent().expect("a folder");
    let include = format!("-I{}", folder.display());
    let mut m = Measured::default();
    let spv_dir = scratch.join("glslang");
    std::fs::create_dir_all(&spv_dir).expect("scratch");
    let mut glslang = Command::new(&tools.glslang);
    if item.vulkan {
        glslang.args(["-V", "--target-env", "vulkan1.1"]);
    } else {
        glslang.arg("-l");
    }
    let (ok, _) = run(glslang
        .arg(&include)
        .args(&item.files)
        .current_dir(&spv_dir));
    m.glslang = ok;

    let stages: Vec<Option<Stage>> = item
        .files
        .iter()
        .map(|f| Stage::from_path(&f.to_string_lossy()))
        .collect();
    if stages.iter().any(Option::is_none) {
        m.refusal = Some("E0119 the stage has no WebGPU form".to_string());
        return m;
    }
    let mut files = Files::new();
    let inputs: Vec<_> = item
        .files
        .iter()
        .zip(&stages)
        .map(|(f, s)| {
            let text = String::from_utf8_lossy(&std::fs::read(f).expect("readable")).into_owned();
            let rel = f.strip_prefix(root()).unwrap_or(f).display().to_string();
            files.add_stage(rel, text, s.expect("a stage"))
        })
        .collect();
    let mut options = Options::default();
    options.lower.include_dirs = vec![folder.to_path_buf()];
    let compiled = match compile_with_includes(&mut files, &inputs, &options) {
        Ok(c) => c,
        Err(diags) => {
            m.internal = diags.iter().any(is_internal);
            let first = diags.iter().find(|d| d.is_error()).or(diags.first());
            m.refusal = first.map(|d| message_class(d.code, &d.message));
            return m;
        }
    };
    m.compiled = true;

    // Every output passes the validators.
    for s in &compiled.stages {
        let stem = scratch.join(s.stage().short());
        let spv = stem.with_extension("spv");
        std::fs::write(&spv, s.spirv_bytes()).expect("write");
        let wgsl = stem.with_extension("wgsl");
        std::fs::write(&wgsl, s.wgsl.as_deref().unwrap_or_default()).expect("write");
        let checks = [
            (
                "spirv-val",
                Command::new(&tools.spirv_val)
                    .args(["--target-env", "vulkan1.1"])
                    .arg(&spv)
                    .output(),
            ),
            ("naga", Command::new(&tools.naga).arg(&wgsl).output()),
            (
                "tint",
                Command::new(&tools.tint)
                    .args(["--format", "wgsl", "-o", "/dev/null"])
                    .arg(&wgsl)
                    .output(),
            ),
        ];
        for (what, out) in checks {
            let out = out.expect("a validator runs");
            if !out.status.success() {
                let text =
                    String::from_utf8_lossy(&out.stderr) + String::from_utf8_lossy(&out.stdout);
                let first = text
                    .lines()
                    .find(|l| !l.trim().is_empty())
                    .unwrap_or_default();
                m.failures.push(format!(
                    "{what} refuses glint's {}: {first}",
                    s.stage().short()
                ));
            }
        }
    }

    // glint's offsets are glslang's, for every block glslang's SPIR-V has. GL items are
    // compiled again for SPIR-V (`-V -R`, bindings mapped); below GLSL 140 glslang writes none.
    if !item.vulkan {
        let (ok, _) = run(Command::new(&tools.glslang)
            .args(["-V", "-R", "--aml", "--amb", "-l"])
            .arg(&include)
            .args(&item.files)
            .current_dir(&spv_dir));
        if !ok {
            return m;
        }
    }
    let r = reflect(&compiled);
    for s in &compiled.stages {
        let spv = spv_dir.join(format!("{}.spv", s.stage().short()));
        if !spv.is_file() {
            continue;
        }
        let (ok, text) = run(Command::new(&tools.spirv_dis).arg("--raw-id").arg(&spv));
        assert!(ok, "spirv-dis: {text}");
        compare_layouts(&text, &r, &mut m);
    }
    m
}

/// The names of the blocks (uniform, buffer, push constant) in a SPIR-V disassembly.
fn spirv_blocks(text: &str) -> Vec<String> {
    let mut names = HashMap::new();
    let mut blocks = Vec::new();
    for line in text.lines() {
        let words: Vec<&str> = line.split_whitespace().collect();
        match words.as_slice() {
            ["OpName", id, name] => {
                names.insert(id.to_string(), name.trim_matches('"').to_string());
            }
            ["OpDecorate", id, "Block" | "BufferBlock"] => blocks.push(id.to_string()),
            _ => {}
        }
    }
    blocks
        .iter()
        .filter_map(|b| names.get(b).cloned())
        .collect()
}

/// `members` flattened as glslang's names go (`s.m`; an array of structs' members are
/// element 0's, `a.m`), offsets from `base`.
fn flatten_buffer(members: &[BufferMember], base: u32, prefix: &str, out: &mut Vec<(String, u32)>) {
    for b in members {
        let name = format!("{prefix}{}", b.name);
        out.push((name.clone(), base + b.offset));
        flatten_buffer(&b.members, base + b.offset, &format!("{name}."), out);
    }
}

/// Compares glslang's offsets in one stage's SPIR-V (`text`) with glint's reflection.
fn compare_layouts(text: &str, r: &Reflection, m: &mut Measured) {
    let mut glint: HashMap<String, Vec<(String, u32)>> = HashMap::new();
    for b in &r.uniform_blocks {
        let name = if b.default {
            "gl_DefaultUniformBlock".to_string()
        } else {
            b.name.clone()
        };
        let members = b
            .flattened()
            .into_iter()
            .map(|l| (l.name, l.offset))
            .collect();
        glint.insert(name, members);
    }
    for b in &r.storage_buffers {
        let mut members = Vec::new();
        flatten_buffer(&b.members, 0, "", &mut members);
        if let Some(a) = &b.runtime_array {
            members.push((a.name.clone(), a.offset));
        }
        glint.insert(b.name.clone(), members);
    }
    if let Some(p) = &r.push_constants {
        let mut members = Vec::new();
        flatten_buffer(&p.members, 0, "", &mut members);
        glint.insert(p.name.clone(), members);
    }
    for block in spirv_blocks(text) {
        let Some(ours) = glint.get(&block) else {
            continue; // a block glint's program does not use
        };
        let mut theirs = HashMap::new();
        glslang_block_layout(text, &block, &mut theirs);
        for (name, offset) in ours {
            if let Some(o) = theirs.get(name) {
                m.compared += 1;
                if o != offset {
                    m.failures
                        .push(format!("{block}.{name} at {offset}, glslang says {o}"));
                }
            }
        }
    }
}

/// The counts of one collection, as the table in `docs/compatibility.md` states them.
#[derive(Default, Clone, Copy)]
struct Counts {
    items: usize,
    glslang: usize,
    compiled: usize,
    internal: usize,
    only_glint: usize,
}

impl Counts {
    fn add(&mut self, m: &Measured) {
        self.items += 1;
        self.glslang += usize::from(m.glslang);
        self.compiled += usize::from(m.glslang && m.compiled);
        self.internal += usize::from(m.internal);
        self.only_glint += usize::from(!m.glslang && m.compiled);
    }

    fn row(&self, name: &str) -> String {
        let percent = (self.compiled * 100).checked_div(self.glslang).unwrap_or(0);
        format!(
            "| {name} | {} | {} | {} ({percent} %) | {} | {} |",
            self.items, self.glslang, self.compiled, self.internal, self.only_glint
        )
    }
}

const BEGIN: &str = "<!-- unseen table: written by tests/unseen.rs with GLINT_BLESS=1 -->";
const END: &str = "<!-- end of the unseen table -->";

/// The table of `counts` as `docs/compatibility.md` holds it.
fn table(counts: &BTreeMap<String, Counts>) -> String {
    let mut t = String::from(
        "| collection | items | glslang accepts | glint compiles of those | internal errors | glint compiles, glslang refuses |\n|---|---:|---:|---:|---:|---:|\n",
    );
    let mut all = Counts::default();
    for (name, c) in counts {
        t += &c.row(name);
        t.push('\n');
        all.items += c.items;
        all.glslang += c.glslang;
        all.compiled += c.compiled;
        all.internal += c.internal;
        all.only_glint += c.only_glint;
    }
    t += &all.row("all");
    t.push('\n');
    t
}

fn unseen_collections_measure_as_documented() {
    let tools = Tools {
        glslang: tool("glslangValidator"),
        spirv_val: tool("spirv-val"),
        spirv_dis: tool("spirv-dis"),
        naga: tool("naga"),
        tint: tool("tint"),
    };
    let items = items();
    assert!(items.len() >= 1000, "only {} items", items.len());
    let scratch = std::env::temp_dir().join(format!("glint-unseen-{}", std::process::id()));
    let next = AtomicUsize::new(0);
    let results: Mutex<Vec<Option<Measured>>> =
        Mutex::new((0..items.len()).map(|_| None).collect());
    let threads = std::thread::available_parallelism().map_or(2, |n| n.get());
    std::thread::scope(|s| {
        for _ in 0..threads {
            s.spawn(|| loop {
                let i = next.fetch_add(1, Ordering::Relaxed);
                let Some(item) = items.get(i) else { break };
                let dir = scratch.join(i.to_string());
                std::fs::create_dir_all(&dir).expect("scratch");
                let m = measure(item, &tools, &dir);
                let _ = std::fs::remove_dir_all(&dir);
                results.lock().expect("results")[i] = Some(m);
            });
        }
    });
    let _ = std::fs::remove_dir_all(&scratch);
    let results: Vec<Measured> = results
        .into_inner()
        .expect("results")
        .into_iter()
        .map(|m| m.expect("measured"))
        .collect();

    let mut counts: BTreeMap<String, Counts> = BTreeMap::new();
    let mut classes: BTreeMap<String, usize> = BTreeMap::new();
    let mut failures = Vec::new();
    let mut compared = 0;
    let show = std::env::var("GLINT_UNSEEN_SHOW").ok();
    for (item, m) in items.iter().zip(&results) {
        counts.entry(item.collection.clone()).or_default().add(m);
        if m.glslang && !m.compiled && !item.held_out {
            let refusal = m.refusal.as_deref().unwrap_or_default();
            if show
                .as_deref()
                .is_some_and(|code| refusal.starts_with(code))
            {
                println!("{}/{}: {refusal}", item.collection, item.name);
            }
            *classes
                .entry(m.refusal.clone().unwrap_or_default())
                .or_default() += 1;
        }
        if m.internal {
            failures.push(format!(
                "{}/{}: internal error: {}",
                item.collection,
                item.name,
                m.refusal.as_deref().unwrap_or_default()
            ));
        }
        for f in &m.failures {
            failures.push(format!("{}/{}: {f}", item.collection, item.name));
        }
        compared += m.compared;
    }
    let mut commonest: Vec<(usize, String)> = classes.into_iter().map(|(c, n)| (n, c)).collect();
    commonest.sort_by(|a, b| b.0.cmp(&a.0).then_with(|| a.1.cmp(&b.1)));
    println!("The commonest refusals of items glslang accepts (held-out collections left out):");
    for (n, class) in commonest.iter().take(30) {
        println!("{n:6}  {}", class.chars().take(150).collect::<String>());
    }
    println!("{compared} block members' offsets compared with glslang's");

    let table = table(&counts);
    print!("{table}");
    let doc_path = root().join("docs/compatibility.md");
    let doc = std::fs::read_to_string(&doc_path).expect("docs/compatibility.md");
    let (Some(start), Some(end)) = (doc.find(BEGIN), doc.find(END)) else {
        panic!("docs/compatibility.md has no unseen table ({BEGIN} ... {END})");
    };
    let documented = &doc[start + BEGIN.len()..end];
    if std::env::var("GLINT_BLESS").is_ok_and(|v| v == "1") {
        let new = format!("{}{BEGIN}\n{table}{}", &doc[..start], &doc[end..]);
        std::fs::write(&doc_path, new).expect("write docs/compatibility.md");
    } else {
        assert_eq!(
            documented.trim(),
            table.trim(),
            "docs/compatibility.md must state the measured counts (GLINT_BLESS=1 writes them)"
        );
    }
    assert!(compared >= 1000, "only {compared} offsets compared");
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

glint_testkit::harness! {
    #[needs(
        glint_testkit::tool("glslangValidator"),
        glint_testkit::tool("spirv-val"),
        glint_testkit::tool("spirv-dis"),
        glint_testkit::tool("naga"),
        glint_testkit::tool("tint")
    )]
    unseen_collections_measure_as_documented,
}
