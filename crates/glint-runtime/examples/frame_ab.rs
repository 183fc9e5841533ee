//! The lecture's program as glint compiled it from GLSL against the same lighting written by
//! hand in WGSL, timed in interleaved rounds so that drift in the machine's speed (a software
//! rasterizer sharing two cores) falls on both alike: each round times a batch of frames of
//! one program and then of the other, the order alternating from round to round, and keeps the
//! ratio of the two batches' medians. Prints the median ratio with a distribution-free 95 %
//! interval (order statistics of the rounds' ratios) and says whether the interval lies
//! within 5 %.
//!
//! `cargo run --release -p glint-runtime --example frame_ab [-- ROUNDS]`

#![allow(clippy::print_stdout, clippy::print_stderr)]

use std::process::ExitCode;

use glint_runtime::{time_frames, Draw, Gpu};

#[path = "../tests/support/lecture_frames.rs"]
mod lecture_frames;

#[path = "../../glint-core/examples/support/interleave.rs"]
mod interleave;

/// The median of one batch's frame times.
fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

type Setup = (
    glint_runtime::Pipeline,
    glint_runtime::Mesh,
    glint_runtime::Binding,
);

fn draw(s: &Setup) -> [Draw<'_>; 1] {
    [Draw {
        pipeline: &s.0,
        mesh: &s.1,
        binding: &s.2,
    }]
}

fn main() -> ExitCode {
    let rounds: usize = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(40);
    let gpu = match Gpu::new(wgpu::Backends::VULKAN | wgpu::Backends::GL) {
        Ok(g) => g,
        Err(e) => {
            eprintln!("frame_ab: {e}");
            return ExitCode::from(2);
        }
    };
    let format = wgpu::TextureFormat::Rgba8Unorm;
    let (w, h) = (512, 512);
    println!("adapter: {}", gpu.describe());
    println!("{w}x{h} {format:?}, {rounds} interleaved rounds");
    println!(
        "| sphere | frames a batch | GLSL via glint (ms) | hand-written WGSL (ms) | ratio (median) | 95 % interval | clock |"
    );
    println!("|---|---:|---:|---:|---:|---|---|");
    for (n_lat, batch) in [(32u32, 30usize), (256, 6)] {
        let glsl = lecture_frames::setup(&gpu, false, n_lat, format, w, h);
        let hand = lecture_frames::setup(&gpu, true, n_lat, format, w, h);
        let (a, b) = (draw(&glsl), draw(&hand));
        let run = |d: &[Draw<'_>]| time_frames(&gpu, d, format, w, h, batch);
        // Warm-up: pipelines compiled, caches filled.
        for _ in 0..2 {
            if let Err(e) = run(&a).and_then(|_| run(&b)) {
                eprintln!("frame_ab: {e}");
                return ExitCode::from(1);
            }
        }
        // Which clock timed the frames (the same for every batch).
        let clock = std::cell::Cell::new(glint_runtime::Clock::Wall);
        let batch_of = |d: &[Draw<'_>]| {
            run(d).map(|(times, c)| {
                clock.set(c);
                median(times)
            })
        };
        let timed = interleave::interleave(rounds, &mut || batch_of(&a), &mut || batch_of(&b));
        let [ta, tb, m, lo, hi] = match timed {
            Ok(t) => t,
            Err(e) => {
                eprintln!("frame_ab: {e}");
                return ExitCode::from(1);
            }
        };
        println!(
            "| N_lat {n_lat} | {batch} | {ta:.3} | {tb:.3} | {m:.3} | [{lo:.3}, {hi:.3}] | {} |",
            clock.get()
        );
        let verdict = if hi <= 1.05 && lo >= 0.95 {
            "within 5 %"
        } else if lo > 1.05 {
            "slower by more than 5 %"
        } else if hi <= 1.05 {
            "not slower by more than 5 %"
        } else {
            "undecided"
        };
        eprintln!("N_lat {n_lat}: {verdict}");
    }
    ExitCode::SUCCESS
}
