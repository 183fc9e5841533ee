//! Speed against error of the batch evaluator: ns per vertex (median of 50 runs) and the
//! largest error against the f64 model, for BENCHMARKS.md.
//!
//! `cargo run --release -p glint-lighting --example batch_report`

#![allow(clippy::print_stdout)]

use std::time::Instant;

use glint_lighting::batch::{shade, shade_f64, shade_scalar_glam, Colors, FLOPS_PER_VERTEX};
use glint_lighting::scene::{lecture_scene, SphereSoa};

fn median_ns(runs: usize, per: usize, mut f: impl FnMut()) -> f64 {
    f();
    let mut t: Vec<f64> = (0..runs)
        .map(|_| {
            let s = Instant::now();
            f();
            s.elapsed().as_secs_f64() * 1e9 / per as f64
        })
        .collect();
    t.sort_by(f64::total_cmp);
    t[runs / 2]
}

fn main() {
    println!("FLOPS_PER_VERTEX = {FLOPS_PER_VERTEX}");
    println!("| shininess | vertices | variant | ns/vertex | max abs error vs f64 | max rel error (I > 0.05) |");
    println!("|---|---|---|---|---|---|");
    for shininess in [10.0, 100.0, 1000.0, 10000.0] {
        let (light, material, mv, u) = lecture_scene(shininess);
        for n in [16 << 10, 64 << 10, 1 << 20] {
            let s = SphereSoa::with_vertices(n);
            let reference = shade_f64(&light, &material, &mv, s.vertices());
            let (mut r, mut g, mut b) = (
                vec![0f32; s.len()],
                vec![0f32; s.len()],
                vec![0f32; s.len()],
            );
            let variants: [(&str, usize); 3] = [
                ("batch, 2 threads", 2),
                ("batch, 1 thread", 1),
                ("scalar glam", 0),
            ];
            for (name, threads) in variants {
                let runs = if n > 100_000 { 15 } else { 50 };
                let ns = median_ns(runs, s.len(), || {
                    let out = Colors {
                        r: &mut r,
                        g: &mut g,
                        b: &mut b,
                    };
                    if threads == 0 {
                        shade_scalar_glam(&u, s.vertices(), out);
                    } else {
                        shade(&u, s.vertices(), out, threads).expect("lengths");
                    }
                });
                let (mut abs, mut rel) = (0f64, 0f64);
                for (i, want) in reference.iter().enumerate() {
                    for (got, want) in [r[i], g[i], b[i]].iter().zip(want) {
                        let e = (*got as f64 - want).abs();
                        abs = abs.max(e);
                        if *want > 0.05 {
                            rel = rel.max(e / want);
                        }
                    }
                }
                println!(
                    "| {shininess} | {} | {name} | {ns:.2} | {abs:.2e} | {rel:.2e} |",
                    s.len()
                );
            }
        }
    }
}
