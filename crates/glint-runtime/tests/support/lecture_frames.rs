//! The lecture's scene drawn by the GLSL program glint compiled and by the same lighting
//! written by hand in WGSL (`lecture_handwritten.wgsl`): shared by the test that proves the two
//! draw the same picture and the frame-time benchmark.

#![allow(dead_code)] // each test crate that includes this uses part of it

use glint_lighting::camera::perspective;
use glint_lighting::scene::lecture_scene;
use glint_lighting::Products;
use glint_runtime::mesh::{uv_sphere, MeshData};
use glint_runtime::{program, Binding, Gpu, Mesh, Pipeline, ProgramDesc};
use shaders::lecture as prog;

pub const HANDWRITTEN_WGSL: &str = include_str!("lecture_handwritten.wgsl");

/// The GLSL program as glint compiled it, or the hand-written WGSL with the same layouts.
pub fn desc(handwritten: bool) -> ProgramDesc<'static> {
    let glsl = program!(shaders::lecture, Uniforms);
    if handwritten {
        ProgramDesc {
            vertex_wgsl: HANDWRITTEN_WGSL,
            fragment_wgsl: HANDWRITTEN_WGSL,
            vertex_entry: "vs_main",
            fragment_entry: "fs_main",
            ..glsl
        }
    } else {
        glsl
    }
}

/// A pipeline, the lecture's sphere with `n_lat` rings and `2 n_lat` segments, and its uniforms
/// (`glint_lighting::scene::lecture_scene` at shininess 100) for a `width x height` target.
pub fn setup(
    gpu: &Gpu,
    handwritten: bool,
    n_lat: u32,
    format: wgpu::TextureFormat,
    width: u32,
    height: u32,
) -> (Pipeline, Mesh, Binding) {
    setup_program(gpu, &desc(handwritten), n_lat, format, width, height)
}

/// [`setup`] for another program with the lecture's vertex inputs and uniform layout.
pub fn setup_program(
    gpu: &Gpu,
    desc: &ProgramDesc<'_>,
    n_lat: u32,
    format: wgpu::TextureFormat,
    width: u32,
    height: u32,
) -> (Pipeline, Mesh, Binding) {
    let uniforms = uniforms(width, height);
    let sphere = uv_sphere(n_lat, 2 * n_lat);
    let vertices = vertices(&sphere);
    let pipeline = Pipeline::new(gpu, desc, format).expect("a pipeline");
    let binding = pipeline.bind(gpu, &uniforms);
    let mesh = Mesh::new(gpu, &vertices, &sphere.indices);
    (pipeline, mesh, binding)
}

/// The lecture's uniforms (`glint_lighting::scene::lecture_scene` at shininess 100) for a
/// `width x height` target.
pub fn uniforms(width: u32, height: u32) -> prog::Uniforms {
    let shininess = 100.0;
    let (light, material, mv, _) = lecture_scene(shininess);
    let p = Products::of(&light, &material);
    let proj = perspective(45.0, f64::from(width) / f64::from(height), 0.5, 10.0);
    let vec = |v| glam::DVec4::from(v).as_vec4();
    prog::Uniforms::new(
        vec(p.ambient),
        vec(p.diffuse),
        vec(p.specular),
        glam::DMat4::from(mv).as_mat4(),
        glam::DMat4::from(proj).as_mat4(),
        vec(light.position),
        shininess as f32,
    )
}

/// The lecture program's vertices for a mesh.
pub fn vertices(m: &MeshData) -> Vec<prog::Vertex> {
    m.positions
        .iter()
        .zip(&m.normals)
        .map(|(p, n)| prog::Vertex {
            v_position: *p,
            v_normal: *n,
        })
        .collect()
}
