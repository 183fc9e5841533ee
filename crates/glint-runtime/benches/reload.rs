//! Edit-to-new-frame latency of `Pipeline::reload` for the lecture's program: the fragment
//! shader rewritten on disk, compiled again by glint, the pipeline rebuilt, and a 256x256
//! frame rendered and read back. `cargo bench -p glint-runtime --bench reload` (numbers in
//! BENCHMARKS.md).

#![allow(clippy::print_stdout)]

#[path = "../tests/support/mod.rs"]
mod support;

use std::time::Instant;

use glint_runtime::{render, Draw};

fn main() {
    let gpu = support::gpu();
    let dir = std::env::temp_dir().join(format!("glint-reload-bench-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("scratch");
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../shaders/glsl");
    let (vert, frag) = (dir.join("lecture.vert"), dir.join("lecture.frag"));
    std::fs::copy(root.join("lecture.vert"), &vert).expect("copy");
    let text = std::fs::read_to_string(root.join("lecture.frag")).expect("read");
    let format = wgpu::TextureFormat::Rgba8Unorm;
    let (mut pipeline, mesh, binding) =
        support::lecture_frames::setup(&gpu, false, 64, format, 256, 256);
    let mut times = Vec::new();
    for i in 0..60 {
        let green = f64::from(i % 10) / 10.0;
        let edited = text.replace(
            "gl_FragColor = color;",
            &format!("gl_FragColor = color * vec4(1.0, {green:.1}, 1.0, 1.0);"),
        );
        let start = Instant::now();
        std::fs::write(&frag, edited).expect("write");
        pipeline
            .reload(
                &gpu,
                &[vert.as_path(), frag.as_path()],
                shaders::lecture::Uniforms::LAYOUT,
            )
            .expect("reload");
        let draw = Draw {
            pipeline: &pipeline,
            mesh: &mesh,
            binding: &binding,
        };
        let _ = render(&gpu, &[draw], format, 256, 256, [0.0; 4]).expect("a frame");
        times.push(start.elapsed().as_secs_f64() * 1e3);
    }
    times.sort_by(f64::total_cmp);
    println!(
        "reload + frame ({}): median {:.2} ms, p90 {:.2} ms, of {} edits",
        gpu.describe(),
        times[times.len() / 2],
        times[times.len() * 9 / 10],
        times.len()
    );
    let _ = std::fs::remove_dir_all(&dir);
}
