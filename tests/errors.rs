//! Negative cases: every one is an error in glint, at the line glslangValidator reports
//! (where glslang rejects it and names a line), and its rendered diagnostic matches the
//! committed snapshot, so a test shows what a user sees.

#![allow(clippy::print_stderr)] // tests say why they skip

mod common;

use std::path::PathBuf;
use std::process::Command;

use common::{compile, glslang_input, root, run, snapshot, tool};
use glint_core::{render, MessageFormat};

/// Each case: one file, or `NAME.vert` + `NAME.frag` for a link error.
fn cases() -> Vec<(String, Vec<PathBuf>)> {
    let dir = root().join("tests/in/errors");
    let mut names: Vec<String> = std::fs::read_dir(&dir)
        .expect("errors directory")
        .filter_map(|e| e.ok().map(|e| e.file_name().to_string_lossy().into_owned()))
        .collect();
    names.sort();
    let mut out: Vec<(String, Vec<PathBuf>)> = Vec::new();
    for n in names {
        let (stem, _) = n.rsplit_once('.').expect("an extension");
        match out.iter_mut().find(|c| c.0 == stem) {
            Some(c) => c.1.push(dir.join(&n)),
            None => out.push((stem.to_string(), vec![dir.join(&n)])),
        }
    }
    for c in &mut out {
        // Vertex stage first, as glslang and glint link them.
        c.1.sort_by_key(|p| p.extension().is_some_and(|e| e == "frag"));
    }
    out
}

/// Cases glint refuses although glslangValidator accepts them, each for a reason: what glint
/// cannot write as valid SPIR-V and WGSL, or what only glint checks.
const STRICTER_THAN_GLSLANG: &[&str] = &[
    // WebGPU's vertex shaders may only read storage buffers and images (and a buffer the
    // fragment shader writes is one bind group entry with the vertex shader's).
    "vertex_reads_what_fragment_writes",
    "vertex_stage_writes_a_buffer",
    // WGSL's immediate data holds no arrays, a struct's members' neither (tint refuses them).
    "push_constant_array",
    "push_constant_struct_array",
    // GL lets two samplers share a texture unit; a bind group holds one resource a binding.
    "two_samplers_at_one_binding",
    // A barrier after a return some invocations take: undefined in GLSL, refused by WGSL.
    "barrier_after_divergent_return",
    // What WebGPU lacks: atomics on images, 16-bit types, printing, multiview, ray tracing.
    "image_atomic_has_no_wgsl_form",
    "sixteen_bit_types",
    "debug_printf_has_no_webgpu_form",
    "view_index_has_no_wgsl_form",
    "ovr_multiview_has_no_wgsl_form",
    // WGSL samples float textures only: an integer texture is read with texelFetch.
    "integer_texture_sampled",
    "ray_query_type",
    // WGSL's and naga's matrices are column-major: a row_major block has no form there.
    "row_major_block",
    // WebGPU gives a vertex shader no draw parameters (gl_BaseInstance, gl_DrawID).
    "draw_parameter_has_no_wgsl_form",
    // WGSL's storage textures have no 1D arrays.
    "storage_image_1d_array",
    // WGSL has no f64: double precision, in every shape, is E0305.
    "double_matrix_uniform",
    // A std140 buffer's array of scalars: WGSL's storage layout has no 16-byte stride for it.
    "std140_buffer_scalar_array",
    // A fragment input no vertex output feeds: the GL specification makes it a link error,
    // which glslang's -l does not check, and WebGPU refuses such a pipeline.
    "link_missing_varying",
    // A constant expression that divides by zero: glslang folds it to a value without a word
    // and accepts the program; glint's constant evaluator refuses it at the operator.
    "const_eval_division_by_zero",
    // 4294967295 locations for one output: glslang does not count them; glint range-checks
    // every location (at most 1023) before any arithmetic on them.
    "location_count_overflow",
    // A user name with two underscores that glint generates for an interface block member
    // (GLSL reserves such names; glslang warns and goes on): the two would be one variable.
    "user_name_is_a_generated_block_member",
    // A struct compared whole: WGSL and SPIR-V compare no struct, and glint does not yet
    // expand the comparison member by member (the error says to).
    "struct_equality",
    // WGSL's clip distances are vertex outputs: a fragment shader cannot read them.
    "clip_distance_in_fragment_shader",
    // WebGPU gives a fragment its sample's index, never its position.
    "sample_position_has_no_wgsl_form",
    // A switch case that falls through into the next with statements of its own: WGSL has
    // no fall-through (the SPIR-V could keep it; one compile writes both).
    "switch_fall_through",
];

/// The line of glslang's first `ERROR: file:LINE:` message, if it names one.
fn glslang_first_error_line(out: &str) -> Option<(String, usize)> {
    let line = out.lines().find(|l| l.starts_with("ERROR: "))?;
    let rest = line.strip_prefix("ERROR: ")?;
    let mut parts = rest.splitn(3, ':');
    let file = parts.next()?.to_string();
    let n = parts.next()?.trim().parse().ok()?;
    Some((file, n))
}

fn there_are_enough_negative_cases() {
    assert!(cases().len() >= 30);
}

fn every_case_is_an_error_with_a_snapshot() {
    let mut failures = Vec::new();
    for (name, paths) in cases() {
        let refs: Vec<&std::path::Path> = paths.iter().map(|p| p.as_path()).collect();
        let (files, r) = compile(&refs);
        match r {
            Ok(_) => failures.push(format!("{name}: glint accepted it")),
            Err(d) => {
                assert!(
                    d.iter().any(|d| d.is_error()),
                    "{name}: failed without an error"
                );
                // A bad input is the user's error, never glint's (exit status 3).
                assert!(
                    d.iter().all(|d| d.code != "E9000"),
                    "{name}: an internal error"
                );
                assert!(
                    d.iter().all(|d| d.primary_span().is_some()),
                    "{name}: a diagnostic without a location"
                );
                let text = render(&files, &d, MessageFormat::Human, false);
                snapshot(&format!("errors/{name}.txt"), &text, &mut failures);
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

fn glint_rejects_what_glslang_rejects_at_the_same_line() {
    let glslang = tool("glslangValidator");
    let scratch = std::env::temp_dir().join(format!("glint-neg-{}", std::process::id()));
    let mut failures = Vec::new();
    let mut stricter = Vec::new();
    let mut same_line = 0;
    for (name, paths) in cases() {
        let refs: Vec<&std::path::Path> = paths.iter().map(|p| p.as_path()).collect();
        // Linked, as a program is: a call of a function defined nowhere is a link error.
        // GL rules, or Vulkan's for a Vulkan-style file (whose SPIR-V goes to the scratch
        // folder).
        let mut cmd = Command::new(&glslang);
        if paths.iter().any(|p| common::vulkan_style(p)) {
            cmd.args(["-V", "--target-env", "vulkan1.1"]);
        }
        cmd.arg("-l");
        for p in &paths {
            cmd.arg(glslang_input(p, &scratch));
        }
        std::fs::create_dir_all(&scratch).expect("scratch");
        let (ok, out) = run(cmd.current_dir(&scratch));
        let (files, r) = compile(&refs);
        let ours = match r {
            Ok(_) if ok => continue,
            Ok(_) => {
                failures.push(format!(
                    "{name}: glslang rejects it, glint accepts it: {out}"
                ));
                continue;
            }
            Err(d) => d,
        };
        if ok {
            // glint refuses what glslang takes: only where the case is listed as such.
            if !STRICTER_THAN_GLSLANG.contains(&name.as_str()) {
                failures.push(format!(
                    "{name}: glslang accepts it; list it in STRICTER_THAN_GLSLANG with the reason, or fix glint"
                ));
            }
            stricter.push(name);
            continue;
        }
        let Some((gfile, gline)) = glslang_first_error_line(&out) else {
            continue; // glslang names no line (a link or version error)
        };
        let first = ours
            .iter()
            .find(|d| d.is_error())
            .and_then(|d| glint_core::render::location(&files, d));
        match first {
            // glslang names the file, or for a single file its string number 0.
            Some(l)
                if l.line == gline
                    && (gfile.chars().all(|c| c.is_ascii_digit())
                        || gfile.ends_with(l.file.rsplit('/').next().unwrap_or(""))) =>
            {
                same_line += 1
            }
            Some(l) => failures.push(format!(
                "{name}: glslang says {gfile}:{gline}, glint says {}:{}",
                l.file, l.line
            )),
            None => failures.push(format!("{name}: glint's error has no location")),
        }
    }
    assert!(same_line >= 25, "only {same_line} cases located by both");
    for listed in STRICTER_THAN_GLSLANG {
        if !stricter.iter().any(|n| n == listed) {
            failures.push(format!("{listed}: listed as stricter than glslang, but glslang rejects it too (or the case is gone)"));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

glint_testkit::harness! {
    there_are_enough_negative_cases,
    every_case_is_an_error_with_a_snapshot,
    #[needs(glint_testkit::tool("glslangValidator"))] glint_rejects_what_glslang_rejects_at_the_same_line,
}
