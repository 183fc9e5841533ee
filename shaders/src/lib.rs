//! The lecture's shaders (WPI CS 4731, lecture 17), as glint compiled them: one module per
//! program, each with its std140 uniform struct, vertex layout, bindings and shader bytes.
//!
//! ```
//! use shaders::lecture;
//!
//! let u = lecture::Uniforms::new(
//!     glam::Vec4::splat(0.2),
//!     glam::Vec4::new(1.0, 0.8, 0.0, 1.0),
//!     glam::Vec4::ONE,
//!     glam::Mat4::IDENTITY,
//!     glam::Mat4::IDENTITY,
//!     glam::Vec4::new(1.0, 2.0, 3.0, 1.0),
//!     100.0,
//! );
//! assert_eq!(bytemuck::bytes_of(&u).len(), 208);
//! assert_eq!(lecture::Uniforms::BINDING, 0);
//! assert_eq!(lecture::VERTEX_BUFFER_LAYOUT.attributes.len(), 2);
//! ```

// The generated items are documented and pass pedantic clippy: this crate holds them to it.
#![deny(missing_docs)]
#![warn(clippy::pedantic)]

include!(concat!(env!("OUT_DIR"), "/glint_shaders.rs"));

/// The lecture's per-vertex lighting program's vertex shader, exactly as the lecture writes it
/// (`glsl/lecture.vert`): the one copy glint's main job and tools read.
pub const LECTURE_VERT_SOURCE: &str = include_str!("../glsl/lecture.vert");
/// Its fragment shader (`glsl/lecture.frag`).
pub const LECTURE_FRAG_SOURCE: &str = include_str!("../glsl/lecture.frag");

/// `docs/codegen.md`'s example app, compiled as a doc test so that it cannot go stale.
#[cfg(doctest)]
#[doc = include_str!("../../docs/codegen.md")]
pub struct CodegenDocExamples;
