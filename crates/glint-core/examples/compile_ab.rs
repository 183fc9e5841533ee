//! glint's pipeline on the lecture's program (lowering, naga's front end, validation, SPIR-V
//! and WGSL writers) against naga alone on a hand-written GLSL 450 port of it, timed in
//! interleaved rounds so that drift in the machine's speed falls on both alike: each round
//! times a batch of one, then a batch of the other (the order alternating from round to round)
//! and keeps the ratio of the two batches' medians. Prints the median ratio with a
//! distribution-free 95 % interval, and the same for lowering alone against naga alone.
//!
//! In a loop each side runs with the processor's caches and branch predictors trained on its
//! own code alone, which no real compile has. So it also times the first compile in a fresh
//! process (the way `glint compile` runs): it starts itself with `--once glint` or
//! `--once naga`, alternating, and compares the medians.
//!
//! `cargo run --release -p glint-core --example compile_ab [-- ROUNDS]`

#![allow(clippy::print_stdout, clippy::print_stderr)]

use std::hint::black_box;
use std::time::Instant;

use glint_core::{compile_program, Options};

#[path = "../benches/support/mod.rs"]
mod support;

#[path = "support/interleave.rs"]
mod interleave;

use interleave::interleave;

/// The median of `batch` timed calls of `f`, in microseconds.
fn batch_median(batch: usize, f: &mut dyn FnMut()) -> f64 {
    let mut t: Vec<f64> = (0..batch)
        .map(|_| {
            let start = Instant::now();
            f();
            start.elapsed().as_secs_f64() * 1e6
        })
        .collect();
    t.sort_by(f64::total_cmp);
    t[batch / 2]
}

/// Interleaved batches of `a` against `b`, after a warm-up.
fn ab(rounds: usize, batch: usize, a: &mut dyn FnMut(), b: &mut dyn FnMut()) -> [f64; 5] {
    for _ in 0..batch {
        a();
        b();
    }
    let result: Result<_, std::convert::Infallible> =
        interleave(rounds, &mut || Ok(batch_median(batch, a)), &mut || {
            Ok(batch_median(batch, b))
        });
    match result {
        Ok(r) => r,
    }
}

/// Times one call of glint's pipeline or of naga alone, the first in this process.
fn once(what: &str) {
    let (files, inputs) = support::lecture();
    let options = Options {
        verify_wgsl: false,
        lints: false,
        ..Options::default()
    };
    let start = Instant::now();
    if what == "glint" {
        black_box(compile_program(&files, &inputs, &options).expect("compiles"));
    } else {
        black_box(support::naga_port());
    }
    println!("{}", start.elapsed().as_secs_f64() * 1e6);
}

/// The first call in `n` fresh processes of each side, alternating.
fn cold(n: usize) -> Result<[f64; 5], String> {
    let exe = std::env::current_exe().map_err(|e| format!("the example's path: {e}"))?;
    let run = |what: &str| -> Result<f64, String> {
        let out = std::process::Command::new(&exe)
            .args(["--once", what])
            .output()
            .map_err(|e| format!("{}: {e}", exe.display()))?;
        let text = String::from_utf8_lossy(&out.stdout);
        text.trim()
            .parse()
            .map_err(|e| format!("--once {what} printed {text:?}: {e}"))
    };
    interleave(n, &mut || run("glint"), &mut || run("naga"))
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    if args.len() > 2 && args[1] == "--once" {
        once(&args[2]);
        return;
    }
    let rounds: usize = args.get(1).and_then(|a| a.parse().ok()).unwrap_or(200);
    let batch = 50;
    let (files, inputs) = support::lecture();
    let options = Options {
        verify_wgsl: false,
        lints: false,
        ..Options::default()
    };
    let lower = glint_compat::Options::default();
    println!("{rounds} interleaved rounds of {batch} calls each; times are medians in us");
    println!("| what | time | naga alone on the port | ratio | 95 % interval |");
    println!("|---|---:|---:|---:|---|");
    let rows: [(&str, &mut dyn FnMut()); 2] = [
        ("glint: lower, naga, validate, spv, wgsl", &mut || {
            black_box(compile_program(&files, &inputs, &options).expect("compiles"));
        }),
        ("glint's lowering alone", &mut || {
            black_box(glint_compat::lower_program(&files, &inputs, &lower).expect("lowers"));
        }),
    ];
    for (name, f) in rows {
        let [a, b, m, lo, hi] = ab(rounds, batch, f, &mut || {
            black_box(support::naga_port());
        });
        println!("| {name} | {a:.1} | {b:.1} | {m:.3} | [{lo:.3}, {hi:.3}] |");
    }
    match cold(rounds / 2) {
        Ok([a, b, m, lo, hi]) => println!(
            "| glint, first compile in a fresh process ({} processes a side) | {a:.1} | {b:.1} | {m:.3} | [{lo:.3}, {hi:.3}] |",
            rounds / 2
        ),
        Err(e) => {
            eprintln!("compile_ab: {e}");
            std::process::exit(1);
        }
    }
}
