#![allow(clippy::print_stdout)]
use std::time::Instant;
fn main() {
    let v = include_str!("../../../shaders/glsl/lecture.vert");
    let f = include_str!("../../../shaders/glsl/lecture.frag");
    let files: std::collections::BTreeMap<String, String> = [
        ("lecture.vert".to_string(), v.to_string()),
        ("lecture.frag".to_string(), f.to_string()),
    ]
    .into_iter()
    .collect();
    for _ in 0..20 {
        glint_wasm::compile_tabs(&files, "lecture.vert", "lecture.frag", false);
    }
    let t = Instant::now();
    for _ in 0..200 {
        glint_wasm::compile_tabs(&files, "lecture.vert", "lecture.frag", false);
    }
    println!("whole: {:?}", t.elapsed() / 200);
    for targets in [
        vec![],
        vec![glint_core::Target::GlslEs300],
        glint_core::Target::ALL[2..].to_vec(),
    ] {
        let mut all = glint_core::Files::new();
        let inputs = [
            all.add_stage("lecture.vert", v, glint_core::Stage::Vertex),
            all.add_stage("lecture.frag", f, glint_core::Stage::Fragment),
        ];
        let o = glint_core::Options {
            targets: targets.clone(),
            ..Default::default()
        };
        let t = Instant::now();
        for _ in 0..200 {
            glint_core::compile_program(&all, &inputs, &o).unwrap();
        }
        println!("compile {:?}: {:?}", targets, t.elapsed() / 200);
        let o = glint_core::Options {
            targets: targets.clone(),
            verify_wgsl: false,
            lints: false,
            ..Default::default()
        };
        let t = Instant::now();
        for _ in 0..200 {
            glint_core::compile_program(&all, &inputs, &o).unwrap();
        }
        println!("  no verify no lints: {:?}", t.elapsed() / 200);
    }
}
