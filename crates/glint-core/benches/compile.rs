//! glint's pipeline on the lecture's program (lowering, naga parse, validation, SPIR-V and WGSL
//! writers), next to naga alone on a hand-written GLSL 450 port of the same program.
//!
//! `cargo bench -p glint-core --bench compile`

use criterion::{criterion_group, criterion_main, Criterion};
use glint_core::{compile_program, Files, Input, Options, Stage};
use naga::valid::{Capabilities, ValidationFlags, Validator};

const VERT: &str = include_str!("../../../shaders/glsl/lecture.vert");
const FRAG: &str = include_str!("../../../shaders/glsl/lecture.frag");
const VERT450: &str = include_str!("lecture450/lecture.vert");
const FRAG450: &str = include_str!("lecture450/lecture.frag");

fn naga_alone(src: &str, stage: naga::ShaderStage) -> (Vec<u32>, String) {
    let module = naga::front::glsl::Frontend::default()
        .parse(&naga::front::glsl::Options::from(stage), src)
        .expect("the port parses");
    let info = Validator::new(ValidationFlags::all(), Capabilities::default())
        .validate(&module)
        .expect("the port validates");
    let options = naga::back::spv::Options {
        flags: naga::back::spv::WriterFlags::LABEL_VARYINGS,
        fake_missing_bindings: true,
        ..naga::back::spv::Options::default()
    };
    let pipeline = naga::back::spv::PipelineOptions {
        shader_stage: stage,
        entry_point: "main".into(),
    };
    let spv = naga::back::spv::write_vec(&module, &info, &options, Some(&pipeline)).expect("spv");
    let wgsl =
        naga::back::wgsl::write_string(&module, &info, naga::back::wgsl::WriterFlags::empty())
            .expect("wgsl");
    (spv, wgsl)
}

fn bench(c: &mut Criterion) {
    let mut files = Files::new();
    let v = files.add("lecture.vert", VERT);
    let f = files.add("lecture.frag", FRAG);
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
    group.bench_function("naga alone on the GLSL 450 port", |b| {
        b.iter(|| {
            (
                naga_alone(VERT450, naga::ShaderStage::Vertex),
                naga_alone(FRAG450, naga::ShaderStage::Fragment),
            )
        })
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
