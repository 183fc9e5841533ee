//! The GLSL program glint compiled and the same lighting written by hand in WGSL draw the same
//! frame (the baseline of the frame-time benchmark is a fair one). With `CI=true` a missing
//! adapter fails the test.

#![allow(clippy::print_stderr)]

mod support;

use glint_runtime::{program, render, time_frames, Draw};
use support::lecture_frames::{setup, setup_program};

fn glsl_compiled_and_handwritten_wgsl_draw_the_same_frame() {
    let gpu = support::gpu();
    let format = support::float_format(&gpu);
    let (w, h) = (96, 96);
    let mut frames = Vec::new();
    for handwritten in [false, true] {
        let (pipeline, mesh, binding) = setup(&gpu, handwritten, 24, format, w, h);
        let draw = Draw {
            pipeline: &pipeline,
            mesh: &mesh,
            binding: &binding,
        };
        let (times, clock) = time_frames(&gpu, &[draw], format, w, h, 3).expect("frames");
        assert_eq!(times.len(), 3);
        assert!(
            times.iter().all(|t| t.is_finite() && *t > 0.0),
            "{times:?} by {clock}"
        );
        frames.push(render(&gpu, &[draw], format, w, h, [0.0; 4]).expect("a frame"));
    }
    let covered = frames[0].pixels.iter().filter(|p| p[3] > 0.5).count();
    assert!(covered > 2_000, "{covered} pixels covered");
    let mut worst = 0.0f32;
    for (a, b) in frames[0].pixels.iter().zip(&frames[1].pixels) {
        for c in 0..4 {
            worst = worst.max((a[c] - b[c]).abs());
        }
    }
    // The same operations in the same order: equal up to the last bits of f32 rounding.
    assert!(worst < 1e-5, "frames differ by up to {worst}");
}

fn an_interface_block_carries_the_colour_as_the_plain_varying_does() {
    // shaders/glsl/lecture_io_block.*: the lecture's program with its colour in an
    // `out Shading { vec4 color; } vs_out;` block.
    let gpu = support::gpu();
    let format = support::float_format(&gpu);
    let (w, h) = (96, 96);
    let descs = [
        program!(shaders::lecture, Uniforms),
        program!(shaders::lecture_io_block, Uniforms),
    ];
    let frames: Vec<_> = descs
        .iter()
        .map(|desc| {
            let (pipeline, mesh, binding) = setup_program(&gpu, desc, 24, format, w, h);
            let draw = Draw {
                pipeline: &pipeline,
                mesh: &mesh,
                binding: &binding,
            };
            render(&gpu, &[draw], format, w, h, [0.0; 4]).expect("a frame")
        })
        .collect();
    let covered = frames[0].pixels.iter().filter(|p| p[3] > 0.5).count();
    assert!(covered > 2_000, "{covered} pixels covered");
    // The same shader code apart from the variable's name: the same bits.
    assert!(frames[0].pixels == frames[1].pixels, "the frames differ");
}

glint_testkit::harness! {
    #[needs(glint_testkit::GPU)] glsl_compiled_and_handwritten_wgsl_draw_the_same_frame,
    #[needs(glint_testkit::GPU)] an_interface_block_carries_the_colour_as_the_plain_varying_does,
}
