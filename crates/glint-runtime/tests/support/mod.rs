#![allow(dead_code)] // each test crate that includes this uses part of it

pub mod lecture_frames;

use glint_runtime::Gpu;

/// With `CI=true` (or `GLINT_REQUIRE_GPU=1`) a missing adapter fails the test.
pub fn required() -> bool {
    std::env::var("CI").is_ok_and(|v| v == "true" || v == "1")
        || std::env::var("GLINT_REQUIRE_GPU").is_ok_and(|v| v == "1")
}

/// A Vulkan adapter (Rgba32Float comparisons need one), or `None` after saying why, off CI.
#[allow(clippy::print_stderr)]
pub fn vulkan() -> Option<Gpu> {
    match Gpu::new(wgpu::Backends::VULKAN) {
        Ok(g) => Some(g),
        Err(e) => {
            assert!(!required(), "{e}");
            eprintln!("skipping: {e}");
            None
        }
    }
}
