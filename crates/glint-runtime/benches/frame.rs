//! Frame time of the lecture's program as glint compiled it from GLSL against the same lighting
//! written by hand in WGSL, on the same adapter in the same run: one render pass into reused
//! targets, no read back, timed by GPU timestamps where the adapter has them.
//! `cargo bench -p glint-runtime --bench frame`.

#![allow(clippy::print_stderr)]

use std::time::Duration;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use glint_runtime::{time_frames, Draw, Gpu};

#[path = "../tests/support/lecture_frames.rs"]
mod lecture_frames;

fn frames(c: &mut Criterion) {
    let gpu = match Gpu::new(wgpu::Backends::VULKAN | wgpu::Backends::GL) {
        Ok(g) => g,
        Err(e) => {
            eprintln!("frame benchmark skipped: {e}");
            return;
        }
    };
    eprintln!(
        "adapter: {}; frame time by {}",
        gpu.describe(),
        if gpu
            .device
            .features()
            .contains(wgpu::Features::TIMESTAMP_QUERY)
        {
            glint_runtime::Clock::Timestamps
        } else {
            glint_runtime::Clock::Wall
        }
    );
    let format = wgpu::TextureFormat::Rgba8Unorm;
    let (w, h) = (512, 512);
    let mut group = c.benchmark_group("lecture frame 512x512");
    for n_lat in [32u32, 256] {
        for (name, handwritten) in [("glsl via glint", false), ("hand-written wgsl", true)] {
            let (pipeline, mesh, binding) =
                lecture_frames::setup(&gpu, handwritten, n_lat, format, w, h);
            let draw = Draw {
                pipeline: &pipeline,
                mesh: &mesh,
                binding: &binding,
            };
            group.bench_with_input(BenchmarkId::new(name, n_lat), &n_lat, |b, _| {
                b.iter_custom(|iters| {
                    let (times, _) =
                        time_frames(&gpu, &[draw], format, w, h, iters as usize).expect("frames");
                    Duration::from_secs_f64(times.iter().sum::<f64>() / 1e3)
                });
            });
        }
    }
    group.finish();
}

criterion_group!(benches, frames);
criterion_main!(benches);
