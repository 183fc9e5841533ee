//! glint's pipeline on the lecture's program (lowering, naga parse, validation, SPIR-V and WGSL
//! writers), next to naga alone on a hand-written GLSL 450 port of the same program.
//!
//! `cargo bench -p glint-core --bench compile`

use criterion::{criterion_group, criterion_main, Criterion};
use glint_core::{compile_program, Options};

#[path = "support/mod.rs"]
mod support;

use support::{lecture, naga_alone, naga_port};

fn bench(c: &mut Criterion) {
    let (files, inputs) = lecture();
    let mut group = c.benchmark_group("lecture");
    group.bench_function("glint (lower, naga, validate, spv, wgsl)", |b| {
        let options = Options {
            verify_wgsl: false,
            lints: false,
            ..Options::default()
        };
        b.iter(|| compile_program(&files, &inputs, &options).expect("compiles"))
    });
    group.bench_function("glint + lints", |b| {
        let options = Options {
            verify_wgsl: false,
            ..Options::default()
        };
        b.iter(|| compile_program(&files, &inputs, &options).expect("compiles"))
    });
    group.bench_function("glint + lints + WGSL re-validation", |b| {
        b.iter(|| compile_program(&files, &inputs, &Options::default()).expect("compiles"))
    });
    group.bench_function("glint lowering only", |b| {
        b.iter(|| {
            glint_compat::lower_program(&files, &inputs, &glint_compat::Options::default())
                .expect("lowers")
        })
    });
    let lowered = glint_compat::lower_program(&files, &inputs, &glint_compat::Options::default())
        .expect("lowers")
        .0;
    group.bench_function("lowering then naga alone", |b| {
        b.iter(|| {
            let p = glint_compat::lower_program(&files, &inputs, &glint_compat::Options::default())
                .expect("lowers")
                .0;
            (
                naga_alone(&p.stages[0].source, naga::ShaderStage::Vertex),
                naga_alone(&p.stages[1].source, naga::ShaderStage::Fragment),
            )
        })
    });
    group.bench_function("naga alone on glint's lowered source", |b| {
        b.iter(|| {
            (
                naga_alone(&lowered.stages[0].source, naga::ShaderStage::Vertex),
                naga_alone(&lowered.stages[1].source, naga::ShaderStage::Fragment),
            )
        })
    });
    group.bench_function("naga alone on the GLSL 450 port", |b| b.iter(naga_port));
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
