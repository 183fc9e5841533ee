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

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// Ranks (0-based) of the order statistics around the median that hold it with at least 95 %
/// confidence, by the normal approximation to the binomial.
fn median_interval(n: usize) -> (usize, usize) {
    let half = 1.96 * (n as f64).sqrt() / 2.0;
    let lo = ((n as f64) / 2.0 - half).floor().max(0.0) as usize;
    let hi = (((n as f64) / 2.0 + half).ceil() as usize).min(n - 1);
    (lo, hi)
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
        let (mut ratios, mut ta, mut tb) = (Vec::new(), Vec::new(), Vec::new());
        let mut clock = glint_runtime::Clock::Wall;
        for r in 0..rounds {
            let order: [&[Draw<'_>]; 2] = if r % 2 == 0 { [&a, &b] } else { [&b, &a] };
            let mut medians = [0.0; 2];
            for (k, d) in order.iter().enumerate() {
                match run(d) {
                    Ok((mut times, c)) => {
                        clock = c;
                        medians[k] = median(&mut times);
                    }
                    Err(e) => {
                        eprintln!("frame_ab: {e}");
                        return ExitCode::from(1);
                    }
                }
            }
            let (ma, mb) = if r % 2 == 0 {
                (medians[0], medians[1])
            } else {
                (medians[1], medians[0])
            };
            ta.push(ma);
            tb.push(mb);
            ratios.push(ma / mb);
        }
        let (lo, hi) = median_interval(rounds);
        let m = median(&mut ratios);
        println!(
            "| N_lat {n_lat} | {batch} | {:.3} | {:.3} | {m:.3} | [{:.3}, {:.3}] | {clock} |",
            median(&mut ta),
            median(&mut tb),
            ratios[lo],
            ratios[hi],
        );
        let verdict = if ratios[hi] <= 1.05 && ratios[lo] >= 0.95 {
            "within 5 %"
        } else if ratios[lo] > 1.05 {
            "slower by more than 5 %"
        } else if ratios[hi] <= 1.05 {
            "not slower by more than 5 %"
        } else {
            "undecided"
        };
        eprintln!("N_lat {n_lat}: {verdict}");
    }
    ExitCode::SUCCESS
}
