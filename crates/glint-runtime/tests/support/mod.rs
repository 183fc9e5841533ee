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
/// `glint_runtime::reference::compare` allows for.
pub fn float_format(gpu: &Gpu) -> wgpu::TextureFormat {
    [
        wgpu::TextureFormat::Rgba32Float,
        wgpu::TextureFormat::Rgba16Float,
    ]
    .into_iter()
    .find(|f| gpu.can_render_to(*f))
    .expect("the adapter renders Rgba32Float or Rgba16Float")
}
