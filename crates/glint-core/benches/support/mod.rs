//! Shared by the compile benchmark and the interleaved `compile_ab` example: the lecture's
//! program, its hand-written GLSL 450 port, and naga alone on a source.

#![allow(dead_code)] // each user takes part of it

use glint_core::{Files, Input, Stage};
use naga::valid::{Capabilities, ValidationFlags, Validator};

/// The lecture's sources, as their owner (the shader crate) holds them.
pub const VERT: &str = shaders::LECTURE_VERT_SOURCE;
pub const FRAG: &str = shaders::LECTURE_FRAG_SOURCE;
pub const VERT450: &str = include_str!("../lecture450/lecture.vert");
pub const FRAG450: &str = include_str!("../lecture450/lecture.frag");

/// naga's GLSL front end, the validator (all checks), the SPIR-V and the WGSL writer.
pub fn naga_alone(src: &str, stage: naga::ShaderStage) -> (Vec<u32>, String) {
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

/// naga alone on both stages of the port.
pub fn naga_port() -> [(Vec<u32>, String); 2] {
    [
        naga_alone(VERT450, naga::ShaderStage::Vertex),
        naga_alone(FRAG450, naga::ShaderStage::Fragment),
    ]
}

/// The lecture's two files and the inputs that name them.
pub fn lecture() -> (Files, [Input; 2]) {
    let mut files = Files::new();
    let inputs = [
        files.add_stage("lecture.vert", VERT, Stage::Vertex),
        files.add_stage("lecture.frag", FRAG, Stage::Fragment),
    ];
    (files, inputs)
}
