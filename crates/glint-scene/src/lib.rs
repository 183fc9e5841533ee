//! The lecture's scene renderer, on glint-runtime: a scene file (`scenes/*.toml`: meshes,
//! materials, point lights and spotlights, a camera) drawn with glint's scene shaders (the
//! shader crate's 24 variants: per vertex or per fragment, Phong or Blinn-Phong, spotlights,
//! light arrays, maps), and the f64 reference of the same lighting model that measures a
//! frame's error (`reference`). Applications drive their own programs with glint-runtime
//! alone; this crate is the lecture's, what `glint render`, `glint report` and the main job
//! use.

pub mod reference;
pub mod scene;
