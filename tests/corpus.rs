//! The legacy corpus: every program compiles, its outputs match the committed snapshots, pass
//! the external validators, and its uniform layout equals glslang's.

#![allow(clippy::print_stderr)] // tests say why they skip

mod common;

use std::collections::HashMap;
use std::process::Command;

use common::{
    compile, corpus, glslang_block_layout, glslang_block_size, glslang_input, run, snapshot, tool,
};
use glint_core::{reflect, render, MessageFormat};

fn reflection_text(c: &glint_core::Compiled) -> String {
    let mut s = String::new();
    if let Some(b) = reflect::reflect(c).default_block() {
        s.push_str(&format!(
            "uniform block {} set {} binding {} size {} binding_size {}\n",
            b.name,
            b.set,
            b.binding,
            b.end(),
            b.size
        ));
        for m in &b.flattened() {
            s.push_str(&format!(
                "  {:>5} {:>5} {} {}\n",
                m.offset, m.size, m.ty, m.name
            ));
        }
    }
    for b in &c.program.blocks {
        s.push_str(&format!("block {} binding {}\n", b.name, b.binding));
    }
    for smp in &c.program.samplers {
        s.push_str(&format!(
            "sampler {} {} texture {} binding {} sampler {} binding {}\n",
            smp.name,
            smp.ty,
            smp.texture_name,
            smp.texture_binding,
            smp.sampler_name,
            smp.sampler_binding
        ));
    }
    for (what, list) in [
        ("vertex input", &c.program.vertex_inputs),
        ("varying", &c.program.varyings),
        ("fragment output", &c.program.fragment_outputs),
    ] {
        for i in list {
            s.push_str(&format!(
                "{what} {} {} location {}\n",
                i.ty, i.name, i.location
            ));
        }
    }
    s
}

fn corpus_has_the_programs_the_front_end_promises() {
    assert!(corpus().len() >= 30, "at least 30 legacy programs");
}

fn corpus_compiles_and_matches_snapshots() {
    let mut failures = Vec::new();
    for p in corpus() {
        let (files, r) = compile(&[&p.vert, &p.frag]);
        let c = match r {
            Ok(c) => c,
            Err(d) => {
                failures.push(format!(
                    "{}: {}",
                    p.name,
                    render(&files, &d, MessageFormat::Human, false)
                ));
                continue;
            }
        };
        let warnings = render(&files, &c.warnings, MessageFormat::Human, false);
        snapshot(
            &format!("programs/{}.warnings.txt", p.name),
            &warnings,
            &mut failures,
        );
        snapshot(
            &format!("programs/{}.reflect.txt", p.name),
            &reflection_text(&c),
            &mut failures,
        );
        let json = serde_json::to_string_pretty(&reflect::reflect(&c)).expect("serializes");
        snapshot(
            &format!("programs/{}.reflect.json", p.name),
            &(json + "\n"),
            &mut failures,
        );
        for s in &c.stages {
            let stage = s.stage().short();
            snapshot(
                &format!("programs/{}.{stage}.450.glsl", p.name),
                &s.lowered.source,
                &mut failures,
            );
            snapshot(
                &format!("programs/{}.{stage}.wgsl", p.name),
                s.wgsl.as_deref().expect("the default targets hold WGSL"),
                &mut failures,
            );
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// The SPIR-V disassembly of every stage, against its snapshot (needs spirv-dis).
fn corpus_spirv_matches_its_disassembly_snapshots() {
    let dis = tool("spirv-dis");
    let dir = std::env::temp_dir().join(format!("glint-dis-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let mut failures = Vec::new();
    let checked = common::for_each_stage(&common::corpus_programs(), |name, s| {
        let stage = s.stage().short();
        let spv = dir.join(format!("{name}.{stage}.spv"));
        std::fs::write(&spv, s.spirv_bytes()).expect("write");
        let (ok, text) = run(Command::new(&dis).arg("--raw-id").arg(&spv));
        assert!(ok, "spirv-dis failed on {name}: {text}");
        snapshot(
            &format!("programs/{name}.{stage}.spvasm"),
            &text,
            &mut failures,
        );
    });
    assert!(checked >= 60);
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

fn corpus_spirv_passes_spirv_val() {
    let spirv_val = tool("spirv-val");
    common::validate_outputs("spirv-val", "spv", &common::corpus_programs(), 60, |f| {
        let mut c = Command::new(&spirv_val);
        c.args(["--target-env", "vulkan1.0"]).arg(f);
        c
    });
}

fn corpus_wgsl_passes_the_naga_cli() {
    let naga_cli = tool("naga");
    common::validate_outputs("naga", "wgsl", &common::corpus_programs(), 60, |f| {
        let mut c = Command::new(&naga_cli);
        c.arg(f);
        c
    });
}

/// tint is what Chrome's WebGPU runs: it checks what naga does not (WGSL's uniformity rules,
/// the 255-parameter limit).
fn corpus_wgsl_passes_tint() {
    let tint = tool("tint");
    common::validate_outputs("tint", "wgsl", &common::corpus_programs(), 60, |f| {
        let mut c = Command::new(&tint);
        c.args(["--format", "wgsl", "-o", "/dev/null"]).arg(f);
        c
    });
}

fn uniform_offsets_equal_glslangs() {
    let glslang = tool("glslangValidator");
    let dis = tool("spirv-dis");
    let scratch = std::env::temp_dir().join(format!("glint-glslang-{}", std::process::id()));
    std::fs::create_dir_all(&scratch).expect("scratch");
    let mut failures = Vec::new();
    let mut compared = 0;
    let mut compared_blocks = 0;
    let mut compared_struct_samplers = 0;
    let programs = corpus().into_iter().chain(common::shader_crate_programs());
    for p in programs {
        let (_, r) = compile(&[&p.vert, &p.frag]);
        let c = r.unwrap_or_else(|_| panic!("{} compiles", p.name));
        let out_dir = scratch.join(&p.name);
        std::fs::create_dir_all(&out_dir).expect("scratch");
        // A struct holding samplers: glslang lays out the struct without them (see
        // glslang_layout_without_struct_samplers), and the size its reflection gives counts
        // only what the bodies use, which that copy has none of.
        let stripped =
            [&p.vert, &p.frag].map(|f| common::glslang_layout_without_struct_samplers(f, &out_dir));
        let struct_samplers = stripped.iter().any(Option::is_some);
        let [vert, frag] = [(&p.vert, &stripped[0]), (&p.frag, &stripped[1])]
            .map(|(f, s)| s.clone().unwrap_or_else(|| glslang_input(f, &scratch)));
        let (ok, out) = run(Command::new(&glslang)
            .args(["-V", "-R", "--aml", "--amb", "-l", "-q"])
            .arg(vert)
            .arg(frag)
            .current_dir(&out_dir));
        if !ok {
            // glslang cannot make SPIR-V of some inputs glint takes (GLSL below 140, ES 100,
            // texture2D, gl_FragData).
            let first = out.lines().find(|l| l.starts_with("ERROR")).unwrap_or("");
            eprintln!("glslang does not take {}: {first}", p.name);
            continue;
        }
        let mut theirs = HashMap::new();
        let mut disassembly = Vec::new();
        for stage in ["vert", "frag"] {
            let (ok, text) = run(Command::new(&dis)
                .arg("--raw-id")
                .arg(out_dir.join(format!("{stage}.spv"))));
            assert!(
                ok,
                "spirv-dis of glslang's {stage}.spv for {}: {text}",
                p.name
            );
            glslang_block_layout(&text, "gl_DefaultUniformBlock", &mut theirs);
            disassembly.push(text);
        }
        let reflection = reflect::reflect(&c);
        for b in reflection.uniform_blocks.iter().filter(|b| !b.default) {
            let mut their_block = HashMap::new();
            for text in &disassembly {
                glslang_block_layout(text, &b.name, &mut their_block);
            }
            assert!(
                !their_block.is_empty(),
                "{}: glslang has no block {}",
                p.name,
                b.name
            );
            for m in &b.flattened() {
                match their_block.get(&m.name) {
                    Some(o) if *o == m.offset => {}
                    other => failures.push(format!(
                        "{}: block {} member '{}' at {}, glslang says {other:?}",
                        p.name, b.name, m.name, m.offset
                    )),
                }
            }
            compared_blocks += 1;
        }
        let Some(block) = reflection.default_block() else {
            assert!(
                theirs.is_empty(),
                "{}: glslang has a default block, glint has none",
                p.name
            );
            continue;
        };
        compared += 1;
        compared_struct_samplers += usize::from(struct_samplers);
        if !struct_samplers && glslang_block_size(&out) != Some(block.end()) {
            failures.push(format!(
                "{}: block size {} but glslang says {:?}",
                p.name,
                block.end(),
                glslang_block_size(&out)
            ));
        }
        let ours: HashMap<String, u32> = block
            .flattened()
            .iter()
            .map(|m| (m.name.clone(), m.offset))
            .collect();
        for (name, offset) in &theirs {
            match ours.get(name) {
                Some(o) if o == offset => {}
                Some(o) => failures.push(format!(
                    "{}: '{name}' at {o}, glslang says {offset}",
                    p.name
                )),
                None => failures.push(format!(
                    "{}: glint has no '{name}' (glslang: offset {offset})",
                    p.name
                )),
            }
        }
        for u in &c.program.uniforms {
            if !theirs.contains_key(&u.name) {
                failures.push(format!("{}: glslang has no '{}'", p.name, u.name));
            }
        }
    }
    assert!(
        compared >= 20,
        "only {compared} programs compared with glslang"
    );
    assert!(
        compared_struct_samplers >= 2,
        "only {compared_struct_samplers} programs with samplers in structs compared"
    );
    assert!(
        compared_blocks >= 3,
        "only {compared_blocks} user blocks compared with glslang"
    );
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

fn reflection_json_has_the_documented_keys() {
    let (_, r) = compile(&[
        &common::root().join("tests/in/programs/v150_structs.vert"),
        &common::root().join("tests/in/programs/v150_structs.frag"),
    ]);
    let v = serde_json::to_value(reflect::reflect(&r.expect("compiles"))).expect("serializes");
    for key in [
        "uniform_blocks",
        "textures",
        "samplers",
        "vertex_inputs",
        "varyings",
        "fragment_outputs",
    ] {
        assert!(v.get(key).is_some_and(|x| x.is_array()), "{key}");
    }
    let block = &v["uniform_blocks"][0];
    for key in ["name", "set", "binding", "size", "members"] {
        assert!(block.get(key).is_some(), "uniform_blocks[].{key}");
    }
    let lights = block["members"]
        .as_array()
        .expect("members")
        .iter()
        .find(|m| m["name"] == "lights")
        .expect("lights");
    for key in [
        "name",
        "type",
        "offset",
        "size",
        "array_stride",
        "matrix_stride",
    ] {
        assert!(lights.get(key).is_some(), "members[].{key}");
    }
    assert_eq!(lights["type"], "Light[2]");
    assert_eq!(
        (lights["offset"].as_u64(), lights["array_stride"].as_u64()),
        (Some(64), Some(64))
    );
    // Nested members: relative to the struct (element 0), falloff is float[2] with stride 16.
    let falloff = lights["members"]
        .as_array()
        .expect("nested")
        .iter()
        .find(|m| m["name"] == "falloff")
        .expect("falloff");
    assert_eq!(
        (falloff["offset"].as_u64(), falloff["array_stride"].as_u64()),
        (Some(32), Some(16))
    );
    assert_eq!(falloff["type"], "float[2]");
}

fn shader_crate_programs_are_found() {
    let names: Vec<String> = common::shader_crate_programs()
        .into_iter()
        .map(|p| p.name)
        .collect();
    assert!(names.len() >= 7, "{names:?}");
    assert!(names.contains(&"shaders-layout".to_string()));
}

glint_testkit::harness! {
    corpus_has_the_programs_the_front_end_promises,
    corpus_compiles_and_matches_snapshots,
    #[needs(glint_testkit::tool("spirv-dis"))] corpus_spirv_matches_its_disassembly_snapshots,
    #[needs(glint_testkit::tool("spirv-val"))] corpus_spirv_passes_spirv_val,
    #[needs(glint_testkit::tool("naga"))] corpus_wgsl_passes_the_naga_cli,
    #[needs(glint_testkit::tool("tint"))] corpus_wgsl_passes_tint,
    #[needs(glint_testkit::tool("glslangValidator"), glint_testkit::tool("spirv-dis"))] uniform_offsets_equal_glslangs,
    reflection_json_has_the_documented_keys,
    shader_crate_programs_are_found,
}
