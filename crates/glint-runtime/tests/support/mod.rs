#![allow(dead_code)] // each test crate that includes this uses part of it

pub mod lecture_frames;

use glint_runtime::Gpu;

/// An adapter, Vulkan first, then GL: the harness (glint-testkit) runs the GPU tests only
/// where one exists; without one they show as ignored, and with `CI=true` they fail.
pub fn gpu() -> Gpu {
    Gpu::new(wgpu::Backends::VULKAN | wgpu::Backends::GL).expect("the harness found an adapter")
}

/// The floating-point format the comparisons read back: `Rgba32Float`, or `Rgba16Float` where
/// the adapter cannot render that (wgpu's GL backend on Mesa), whose rounding
/// `glint_scene::reference::compare` allows for.
pub fn float_format(gpu: &Gpu) -> wgpu::TextureFormat {
    gpu.float_format()
        .expect("the adapter renders Rgba32Float or Rgba16Float")
}

/// The corners of a quad over the whole frame, counter-clockwise: (x, y) in clip space and
/// (u, v) with v down, as [`QUAD_INDICES`] draws them.
pub const QUAD_CORNERS: [[f32; 4]; 4] = [
    [-1.0, 1.0, 0.0, 0.0],
    [-1.0, -1.0, 0.0, 1.0],
    [1.0, -1.0, 1.0, 1.0],
    [1.0, 1.0, 1.0, 0.0],
];

/// The quad's two triangles.
pub const QUAD_INDICES: [u32; 6] = [0, 1, 2, 0, 2, 3];

/// The format of the frames [`pixels`] draws: the pipelines it draws with are made for it.
pub const PIXELS_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;

/// Draws `mesh` with `pipeline` (made for [`PIXELS_FORMAT`]) and `binding` into a `width` x
/// `height` frame cleared to transparent black: its pixels as bytes, row by row.
pub fn pixels(
    gpu: &Gpu,
    (pipeline, mesh, binding): (
        &glint_runtime::Pipeline,
        &glint_runtime::Mesh,
        &glint_runtime::Binding,
    ),
    width: u32,
    height: u32,
) -> Vec<[u8; 4]> {
    let frame = glint_runtime::render(
        gpu,
        &[glint_runtime::Draw {
            pipeline,
            mesh,
            binding,
        }],
        PIXELS_FORMAT,
        width,
        height,
        [0.0; 4],
    )
    .expect("a frame");
    frame
        .pixels
        .iter()
        .map(|p| p.map(|c| (c * 255.0).round() as u8))
        .collect()
}
