//! The main job: the lecture's own shaders, checked, compiled and their uniform layout shown.

use std::path::Path;

use glint_core::{compile_program, Files, Input, MessageFormat, Options, Stage};

use crate::{failure_status, print_diagnostics, summary, Outcome, UsageError};

/// The lecture's per-vertex lighting program, exactly as the lecture writes it.
pub const PROGRAMS: &[(&str, &str, &str)] = &[(
    "lecture",
    include_str!("../shaders/glsl/lecture.vert"),
    include_str!("../shaders/glsl/lecture.frag"),
)];

pub fn run(out_dir: Option<&Path>) -> Result<Outcome, UsageError> {
    let mut status = 0;
    for (name, vert, frag) in PROGRAMS {
        let mut files = Files::new();
        let v = files.add(format!("shaders/glsl/{name}.vert"), *vert);
        let f = files.add(format!("shaders/glsl/{name}.frag"), *frag);
        let inputs = [
            Input {
                file: v,
                stage: Stage::Vertex,
            },
            Input {
                file: f,
                stage: Stage::Fragment,
            },
        ];
        let compiled = match compile_program(&files, &inputs, &Options::default()) {
            Ok(c) => c,
            Err(d) => {
                print_diagnostics(&files, &d, MessageFormat::Human);
                status = failure_status(&d);
                continue;
            }
        };
        print_diagnostics(&files, &compiled.warnings, MessageFormat::Human);
        println!("{}", summary(name, &files, &compiled));
        if let Some(block) = glint_core::reflect::default_block(&compiled) {
            println!(
                "  uniform block {} (set {}, binding {}), {} bytes (binding size {}):",
                block.name, block.set, block.binding, block.size, block.binding_size
            );
            println!("    {:>6}  {:>5}  {:<8} name", "offset", "size", "type");
            for m in &block.members {
                println!("    {:>6}  {:>5}  {:<8} {}", m.offset, m.size, m.ty, m.name);
            }
        }
        for i in &compiled.program.vertex_inputs {
            println!(
                "  vertex input  {} at location {} ({})",
                i.name, i.location, i.ty
            );
        }
        for i in &compiled.program.varyings {
            println!(
                "  varying       {} at location {} ({})",
                i.name, i.location, i.ty
            );
        }
        for i in &compiled.program.fragment_outputs {
            println!(
                "  output        {} at location {} ({})",
                i.name, i.location, i.ty
            );
        }
        for s in &compiled.stages {
            println!(
                "  {} stage: {} bytes of SPIR-V, {} lines of WGSL",
                s.stage(),
                s.spirv.len() * 4,
                s.wgsl.lines().count()
            );
            if let Some(dir) = out_dir {
                std::fs::create_dir_all(dir)
                    .map_err(|e| UsageError(format!("{}: {e}", dir.display())))?;
                let short = s.stage().short();
                for (ext, bytes) in [
                    ("spv", s.spirv_bytes()),
                    ("wgsl", s.wgsl.clone().into_bytes()),
                ] {
                    let path = dir.join(format!("{name}.{short}.{ext}"));
                    std::fs::write(&path, bytes)
                        .map_err(|e| UsageError(format!("{}: {e}", path.display())))?;
                }
            }
        }
    }
    Ok(Outcome { status })
}
