//! Real programs nobody here wrote: `tests/in/real/*/` (each directory's `SOURCE.md` says
//! where they come from and under what license, `MANIFEST.tsv` maps each file to its source).
//! Every one must compile; its SPIR-V must pass spirv-val and its WGSL naga and tint; glslang
//! must accept it too (so a refusal would be glint's alone) and lay out its loose uniforms as
//! glint does. The counts are written in `docs/compatibility.md`, which this test checks.

mod common;

use std::collections::HashMap;
use std::path::PathBuf;
use std::process::Command;

use common::{compile, glslang_block_layout, root, run, tool};
use glint_core::{reflect, render, MessageFormat};

fn programs() -> Vec<(String, String, PathBuf, PathBuf)> {
    common::real_world_programs()
}

/// Every file in a collection's directory is in its manifest.
fn every_file_has_its_provenance() {
    let dir = root().join("tests/in/real");
    let listed: Vec<PathBuf> = programs()
        .into_iter()
        .flat_map(|(_, _, v, f)| [v, f])
        .collect();
    for c in std::fs::read_dir(&dir).expect("dir").filter_map(Result::ok) {
        for f in std::fs::read_dir(c.path())
            .expect("dir")
            .filter_map(Result::ok)
        {
            let p = f.path();
            let shader = p.extension().is_some_and(|e| e == "vert" || e == "frag");
            assert!(
                !shader || listed.contains(&p),
                "{}: not in MANIFEST.tsv",
                p.display()
            );
        }
    }
    assert!(listed.len() >= 2 * 260, "only {} files", listed.len());
}

/// The line of `docs/compatibility.md` that states the counts of `collection`.
fn documented(collection: &str) -> Option<String> {
    let doc = std::fs::read_to_string(root().join("docs/compatibility.md")).ok()?;
    doc.lines()
        .find(|l| l.starts_with(&format!("| {collection} |")))
        .map(str::to_string)
}

fn every_real_program_compiles() {
    let mut failures = Vec::new();
    let mut counts: HashMap<String, (usize, usize)> = HashMap::new();
    for (collection, name, vert, frag) in programs() {
        let (files, r) = compile(&[&vert, &frag]);
        let entry = counts.entry(collection.clone()).or_default();
        entry.0 += 1;
        match r {
            Ok(_) => entry.1 += 1,
            Err(d) => failures.push(format!(
                "{collection}/{name}:\n{}",
                render(&files, &d, MessageFormat::Human, false)
            )),
        }
    }
    for (collection, (all, ok)) in &counts {
        let line = format!("| {collection} | {all} | {ok} | {} |", all - ok);
        assert_eq!(
            documented(collection).as_deref(),
            Some(line.as_str()),
            "docs/compatibility.md must state the measured counts"
        );
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// The real programs as (collection/name, vertex file, fragment file).
fn labelled() -> Vec<(String, PathBuf, PathBuf)> {
    programs()
        .into_iter()
        .map(|(c, n, v, f)| (format!("{c}/{n}"), v, f))
        .collect()
}

fn real_spirv_passes_spirv_val() {
    let v = tool("spirv-val");
    common::validate_outputs("spirv-val", "spv", &labelled(), 260, |f| {
        let mut c = Command::new(&v);
        c.args(["--target-env", "vulkan1.0"]).arg(f);
        c
    });
}

fn real_wgsl_passes_the_naga_cli() {
    let n = tool("naga");
    common::validate_outputs("naga", "wgsl", &labelled(), 260, |f| {
        let mut c = Command::new(&n);
        c.arg(f);
        c
    });
}

fn real_wgsl_passes_tint() {
    let t = tool("tint");
    common::validate_outputs("tint", "wgsl", &labelled(), 260, |f| {
        let mut c = Command::new(&t);
        c.args(["--format", "wgsl", "-o", "/dev/null"]).arg(f);
        c
    });
}

/// glslang takes every program (linked, GL rules), and where it writes SPIR-V its offsets of
/// the loose uniforms are glint's (for a struct holding samplers, glslang's offsets of the
/// struct without them: glint takes them out of the block).
fn glslang_takes_them_and_agrees_on_the_layout() {
    let glslang = tool("glslangValidator");
    let dis = tool("spirv-dis");
    let scratch = std::env::temp_dir().join(format!("glint-real-glslang-{}", std::process::id()));
    let mut failures = Vec::new();
    let mut compared = 0;
    let mut compared_struct_samplers = 0;
    for (collection, name, vert, frag) in programs() {
        let (ok, out) = run(Command::new(&glslang).arg("-l").arg(&vert).arg(&frag));
        if !ok {
            failures.push(format!("{collection}/{name}: glslang refuses it: {out}"));
            continue;
        }
        let (_, r) = compile(&[&vert, &frag]);
        let Ok(c) = r else { continue };
        let Some(block) = reflect::reflect(&c).default_block().map(|b| b.flattened()) else {
            continue;
        };
        let out_dir = scratch.join(format!("{collection}-{name}"));
        std::fs::create_dir_all(&out_dir).expect("scratch");
        // A struct holding samplers: glint's offsets are glslang's for the struct without
        // them (see common::glslang_layout_without_struct_samplers).
        let stripped =
            [&vert, &frag].map(|p| common::glslang_layout_without_struct_samplers(p, &out_dir));
        let struct_samplers = stripped.iter().any(Option::is_some);
        let [v, f] = [(&vert, &stripped[0]), (&frag, &stripped[1])]
            .map(|(p, s)| s.clone().unwrap_or_else(|| p.clone()));
        let (ok, _) = run(Command::new(&glslang)
            .args(["-V", "-R", "--aml", "--amb", "-l"])
            .arg(&v)
            .arg(&f)
            .current_dir(&out_dir));
        if !ok {
            continue; // below GLSL 140 glslang writes no SPIR-V
        }
        let mut theirs = HashMap::new();
        for stage in ["vert", "frag"] {
            let (ok, text) = run(Command::new(&dis)
                .arg("--raw-id")
                .arg(out_dir.join(format!("{stage}.spv"))));
            assert!(ok, "spirv-dis: {text}");
            glslang_block_layout(&text, "gl_DefaultUniformBlock", &mut theirs);
        }
        for m in &block {
            if let Some(o) = theirs.get(&m.name) {
                if *o != m.offset {
                    failures.push(format!(
                        "{collection}/{name}: '{}' at {}, glslang says {o}",
                        m.name, m.offset
                    ));
                }
            }
        }
        for n in theirs.keys() {
            if !block.iter().any(|m| m.name == *n) {
                failures.push(format!("{collection}/{name}: glint has no '{n}'"));
            }
        }
        compared += 1;
        compared_struct_samplers += usize::from(struct_samplers);
    }
    assert!(compared >= 150, "only {compared} layouts compared");
    assert!(
        compared_struct_samplers >= 10,
        "only {compared_struct_samplers} layouts of structs holding samplers compared"
    );
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

glint_testkit::harness! {
    every_file_has_its_provenance,
    every_real_program_compiles,
    #[needs(glint_testkit::tool("spirv-val"))] real_spirv_passes_spirv_val,
    #[needs(glint_testkit::tool("naga"))] real_wgsl_passes_the_naga_cli,
    #[needs(glint_testkit::tool("tint"))] real_wgsl_passes_tint,
    #[needs(glint_testkit::tool("glslangValidator"), glint_testkit::tool("spirv-dis"))] glslang_takes_them_and_agrees_on_the_layout,
}
