//! glint's CPU reference of the lecture's lighting model (WPI CS 4731, lecture 17): the ground
//! truth every comparison glint makes is measured against. Generic over `f32` and `f64` (one
//! implementation, [`Real`]); depends on glam only, never on wgpu.
//!
//! - [`lecture`]: the lecture's shaders operation for operation (`LightPosition.xyz - pos`,
//!   `normalize(ModelView * vec4(n, 0))`, `if (dot(L, N) < 0.0) specular = ...`, alpha 1).
//! - [`robust`]: defined for every finite input; its documentation lists each choice.
//! - [`newell`]: polygon normals by Newell's method, and area-weighted vertex normals.
//! - [`batch`]: a fast f32 evaluator for many vertices.
//!
//! ```
//! use glint_lighting::{camera, linalg::{v3, v4}, robust, Light, Material, Reflection};
//!
//! let light: Light<f64> = Light {
//!     ambient: v4(0.2, 0.2, 0.2, 1.0),
//!     diffuse: v4(1.0, 1.0, 1.0, 1.0),
//!     specular: v4(1.0, 1.0, 1.0, 1.0),
//!     position: v4(0.0, 0.0, 10.0, 1.0), // eye space, a point light
//!     spot: None,
//!     attenuation: None,
//! };
//! let material = Material::new(v4(1.0, 0.0, 1.0, 1.0), v4(1.0, 0.8, 0.0, 1.0), v4(1.0, 1.0, 1.0, 1.0), 100.0).unwrap();
//! let view = camera::look_at(v3(0.0, 0.0, 5.0), v3(0.0, 0.0, 0.0), v3(0.0, 1.0, 0.0));
//! let u = robust::VertexUniforms::new(light, &material, view);
//! // The front of a unit sphere, facing the camera and the light.
//! let c = robust::vertex(Reflection::BlinnPhong, &u, v4(0.0, 0.0, 1.0, 1.0), v3(0.0, 0.0, 1.0));
//! assert!((c.x - (0.2 + 1.0 + 1.0)).abs() < 1e-9); // ambient + diffuse + specular
//! ```

// `!(x > 0.0)` is deliberate throughout: it is true for NaN, which `x <= 0.0` is not.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod batch;
pub mod camera;
pub mod linalg;
pub mod model;
pub mod newell;
pub mod real;
pub mod scene;

pub use linalg::{M3, M4, V3, V4};
pub use model::{
    gpu_pow, lecture, robust, saturate, srgb_encode, Light, Material, MaterialError, Products,
    Reflection, Spot, Uniforms,
};
pub use newell::{newell_naive, newell_normal, vertex_normals};
pub use real::Real;
