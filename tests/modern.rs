//! Vulkan-style GLSL that glslangValidator `-V` takes (`tests/in/modern/`, one stage a file):
//! separate textures and samplers, storage images and buffers, push constants,
//! specialization constants, compute shaders with shared memory and barriers. Every file
//! compiles; its SPIR-V passes spirv-val and its WGSL naga and tint; its WGSL matches the
//! committed snapshot (`tests/out/modern/`).

mod common;

use std::path::PathBuf;
use std::process::Command;

use common::{compile, root, run, snapshot, tool};
use glint_core::{render, MessageFormat};

fn files() -> Vec<PathBuf> {
    let mut out: Vec<PathBuf> = std::fs::read_dir(root().join("tests/in/modern"))
        .expect("tests/in/modern")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .collect();
    out.sort();
    assert!(out.len() >= 3, "only {} files", out.len());
    out
}

fn name(p: &std::path::Path) -> String {
    p.file_name()
        .expect("a file")
        .to_string_lossy()
        .into_owned()
}

/// Every file compiles; its WGSL, reflection (JSON and text) and warnings match their
/// snapshots.
fn every_modern_file_compiles() {
    let mut failures = Vec::new();
    for f in files() {
        let (files, r) = compile(&[&f]);
        match r {
            Err(d) => failures.push(format!(
                "{}:\n{}",
                name(&f),
                render(&files, &d, MessageFormat::Human, false)
            )),
            Ok(c) => {
                let s = &c.stages[0];
                let wgsl = s.wgsl.as_deref().expect("the default targets hold WGSL");
                snapshot(&format!("modern/{}.wgsl", name(&f)), wgsl, &mut failures);
                let reflection = glint_core::reflect::reflect(&c);
                let json = serde_json::to_string_pretty(&reflection).expect("serializes");
                snapshot(
                    &format!("modern/{}.reflect.json", name(&f)),
                    &(json + "\n"),
                    &mut failures,
                );
                snapshot(
                    &format!("modern/{}.reflect.txt", name(&f)),
                    &reflection.to_text(),
                    &mut failures,
                );
                let warnings = render(&files, &c.warnings, MessageFormat::Human, false);
                snapshot(
                    &format!("modern/{}.warnings.txt", name(&f)),
                    &warnings,
                    &mut failures,
                );
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// glslangValidator -V takes every file: a refusal would be glint's alone.
fn glslang_takes_every_modern_file() {
    let glslang = tool("glslangValidator");
    for f in files() {
        let (ok, out) = run(Command::new(&glslang)
            .args(["-V", "--target-env", "vulkan1.1", "-o", "/dev/null"])
            .arg(&f));
        assert!(ok, "glslangValidator -V refuses {}: {out}", name(&f));
    }
}

/// The offsets of the buffer blocks' and the push-constant block's members and the runtime
/// arrays' strides glint reflects are glslang's (its SPIR-V's Offset and ArrayStride
/// decorations).
fn buffer_layouts_equal_glslangs() {
    let glslang = tool("glslangValidator");
    let dis = tool("spirv-dis");
    let dir = std::env::temp_dir().join(format!("glint-modern-layout-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let mut compared = 0;
    for f in files() {
        let (_, r) = compile(&[&f]);
        let c = r.unwrap_or_else(|_| panic!("{} compiles", name(&f)));
        let reflection = glint_core::reflect::reflect(&c);
        if reflection.storage_buffers.is_empty() && reflection.push_constants.is_none() {
            continue;
        }
        let spv = dir.join(format!("{}.spv", name(&f)));
        let (ok, out) = run(Command::new(&glslang)
            .args(["-V", "--target-env", "vulkan1.1", "-o"])
            .arg(&spv)
            .arg(&f));
        assert!(ok, "{out}");
        let (ok, asm) = run(Command::new(&dis).arg("--raw-id").arg(&spv));
        assert!(ok, "{asm}");
        for b in &reflection.storage_buffers {
            let mut theirs = std::collections::HashMap::new();
            common::glslang_block_layout(&asm, &b.name, &mut theirs);
            for m in &b.members {
                assert_eq!(
                    theirs.get(&m.name),
                    Some(&m.offset),
                    "{} {}.{}: {theirs:?}",
                    name(&f),
                    b.name,
                    m.name
                );
                compared += 1;
            }
            if let Some(rt) = &b.runtime_array {
                assert_eq!(
                    theirs.get(&rt.name),
                    Some(&rt.offset),
                    "{} {}",
                    name(&f),
                    rt.name
                );
                // The runtime array's stride: `OpDecorate %A ArrayStride N` where
                // `%A = OpTypeRuntimeArray ...`.
                let runtime_ids: Vec<&str> = asm
                    .lines()
                    .filter(|l| l.contains("= OpTypeRuntimeArray"))
                    .filter_map(|l| l.split_whitespace().next())
                    .collect();
                let stride = asm.lines().any(|l| {
                    let w: Vec<&str> = l.split_whitespace().collect();
                    matches!(w.as_slice(), ["OpDecorate", id, "ArrayStride", n]
                        if runtime_ids.contains(id) && *n == rt.element_stride.to_string())
                });
                assert!(
                    stride,
                    "{} {}: no ArrayStride {}",
                    name(&f),
                    rt.name,
                    rt.element_stride
                );
                compared += 1;
            }
        }
        if let Some(p) = &reflection.push_constants {
            let mut theirs = std::collections::HashMap::new();
            common::glslang_block_layout(&asm, &p.name, &mut theirs);
            for m in &p.members {
                assert_eq!(
                    theirs.get(&m.name),
                    Some(&m.offset),
                    "{} {}",
                    name(&f),
                    m.name
                );
                compared += 1;
            }
        }
    }
    assert!(compared >= 8, "only {compared} members compared");
}

/// Each output through an independent validator.
fn validate(ext: &str, mut command: impl FnMut(&std::path::Path) -> Command) {
    let dir = std::env::temp_dir().join(format!("glint-modern-{ext}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    for f in files() {
        let (_, r) = compile(&[&f]);
        let c = r.unwrap_or_else(|_| panic!("{} compiles", name(&f)));
        let s = &c.stages[0];
        let out = dir.join(format!("{}.{ext}", name(&f)));
        let bytes = if ext == "spv" {
            s.spirv_bytes()
        } else {
            s.wgsl.clone().expect("WGSL").into_bytes()
        };
        std::fs::write(&out, bytes).expect("write");
        let (ok, text) = run(&mut command(&out));
        assert!(ok, "{} rejects {}: {text}", ext, name(&f));
    }
}

fn spirv_passes_spirv_val() {
    let v = tool("spirv-val");
    validate("spv", |f| {
        let mut c = Command::new(&v);
        c.args(["--target-env", "vulkan1.1"]).arg(f);
        c
    });
}

fn wgsl_passes_naga_and_tint() {
    let naga = tool("naga");
    let tint = tool("tint");
    validate("wgsl", |f| {
        let mut c = Command::new(&naga);
        c.arg(f);
        c
    });
    validate("wgsl", |f| {
        let mut c = Command::new(&tint);
        c.args(["--format", "wgsl", "-o", "/dev/null"]).arg(f);
        c
    });
}

/// Files of naga's tests that naga takes and glint refuses, each for its reason.
const NAGA_TAKES_GLINT_REFUSES: &[(&str, &str)] = &[(
    "naga__tests__in__glsl__declarations.frag",
    "a fragment output block, which GLSL forbids (glslangValidator: \"'output block' : not supported in this stage: fragment\")",
)];

/// glint takes every GLSL file of naga's own front-end tests that naga takes
/// (`tests/in/unseen/naga-glsl/`: naga's `tests/in/glsl/` at the commit its `SOURCE.md`
/// names), judged by the naga glint compiles with: its GLSL front end and its validator with
/// naga's default capabilities take the file, and naga reads back the WGSL it writes (a
/// file that makes WGSL with no WGSL form, such as a 1D array storage texture, is glint's
/// located error, not a file naga takes). The exceptions, with their reasons, are
/// `NAGA_TAKES_GLINT_REFUSES`.
fn glint_takes_what_naga_takes() {
    let dir = root().join("tests/in/unseen/naga-glsl");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .expect("tests/in/unseen/naga-glsl")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| {
            p.extension()
                .is_some_and(|e| e == "vert" || e == "frag" || e == "comp")
        })
        .collect();
    files.sort();
    let mut naga_takes = 0;
    let mut failures = Vec::new();
    for f in &files {
        let stage = match f.extension().and_then(|e| e.to_str()) {
            Some("vert") => naga::ShaderStage::Vertex,
            Some("frag") => naga::ShaderStage::Fragment,
            _ => naga::ShaderStage::Compute,
        };
        let src = std::fs::read_to_string(f).expect("read");
        let takes = naga::front::glsl::Frontend::default()
            .parse(&naga::front::glsl::Options::from(stage), &src)
            .ok()
            .is_some_and(|m| {
                naga::valid::Validator::new(
                    naga::valid::ValidationFlags::all(),
                    naga::valid::Capabilities::default(),
                )
                .validate(&m)
                .ok()
                .and_then(|info| {
                    naga::back::wgsl::write_string(
                        &m,
                        &info,
                        naga::back::wgsl::WriterFlags::empty(),
                    )
                    .ok()
                })
                .is_some_and(|wgsl| naga::front::wgsl::parse_str(&wgsl).is_ok())
            });
        if !takes || NAGA_TAKES_GLINT_REFUSES.iter().any(|(n, _)| *n == name(f)) {
            continue;
        }
        naga_takes += 1;
        let (files, r) = compile(&[f]);
        if let Err(d) = r {
            failures.push(format!(
                "{}:\n{}",
                name(f),
                render(&files, &d, MessageFormat::Human, false)
            ));
        }
    }
    assert!(
        naga_takes >= 30,
        "naga takes only {naga_takes} of {}",
        files.len()
    );
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// Every modern file writes MSL and HLSL (the targets with a binding map), each resource of
/// every descriptor set, the runtime-sized arrays' sizes buffer and the push-constant block
/// at a slot of its own: no two declarations share a `[[buffer(N)]]` (or texture, sampler)
/// or a `register(xN, spaceS)`.
fn msl_and_hlsl_give_every_resource_a_slot_of_its_own() {
    let mut failures = Vec::new();
    for f in files() {
        let (files, inputs) = common::load(&[&f]);
        let options = glint_core::Options {
            targets: vec![glint_core::Target::Msl, glint_core::Target::Hlsl],
            ..glint_core::Options::default()
        };
        let c = match glint_core::compile_program(&files, &inputs, &options) {
            Ok(c) => c,
            Err(d) => {
                failures.push(format!(
                    "{}:\n{}",
                    name(&f),
                    render(&files, &d, MessageFormat::Human, false)
                ));
                continue;
            }
        };
        for o in &c.stages[0].outputs {
            let text = &o.source;
            let (open, close) = match o.target {
                glint_core::Target::Msl => ("[[", "]]"),
                _ => ("register(", ")"),
            };
            let mut seen = std::collections::BTreeSet::new();
            let mut rest = text.as_str();
            while let Some(at) = rest.find(open) {
                rest = &rest[at + open.len()..];
                let Some(end) = rest.find(close) else { break };
                let slot = &rest[..end];
                let bound = slot.starts_with("buffer(")
                    || slot.starts_with("texture(")
                    || slot.starts_with("sampler(")
                    || (o.target == glint_core::Target::Hlsl
                        && slot.starts_with(['b', 't', 's', 'u']));
                if bound && !seen.insert(slot.to_string()) {
                    failures.push(format!("{} {:?}: {slot} twice", name(&f), o.target));
                }
            }
            for r in &o.resources {
                if !text.contains(&r.slot) {
                    failures.push(format!(
                        "{} {:?}: {} at {} is not in the text",
                        name(&f),
                        o.target,
                        r.name,
                        r.slot
                    ));
                }
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

glint_testkit::harness! {
    glint_takes_what_naga_takes,
    msl_and_hlsl_give_every_resource_a_slot_of_its_own,
    every_modern_file_compiles,
    #[needs(glint_testkit::tool("glslangValidator"))] glslang_takes_every_modern_file,
    #[needs(glint_testkit::tool("spirv-val"))] spirv_passes_spirv_val,
    #[needs(glint_testkit::tool("glslangValidator"), glint_testkit::tool("spirv-dis"))] buffer_layouts_equal_glslangs,
    #[needs(glint_testkit::tool("naga"), glint_testkit::tool("tint"))] wgsl_passes_naga_and_tint,
}
