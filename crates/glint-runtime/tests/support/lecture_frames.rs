//! The lecture's scene drawn by the GLSL program glint compiled and by the same lighting
//! written by hand in WGSL (`lecture_handwritten.wgsl`): shared by the test that proves the two
//! draw the same picture and the frame-time benchmark.

use glint_lighting::camera::{look_at, perspective};
use glint_lighting::linalg::{v3, v4};
use glint_lighting::{Light, Material, Products};
use glint_runtime::mesh::uv_sphere;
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
/// (the lecture's light and material, camera at (0, 0.4, 3)) for a `width x height` target.
pub fn setup(
    gpu: &Gpu,
    handwritten: bool,
    n_lat: u32,
    format: wgpu::TextureFormat,
    width: u32,
    height: u32,
) -> (Pipeline, Mesh, Binding) {
    let light = Light {
        ambient: v4(0.2, 0.2, 0.2, 1.0),
        diffuse: v4(1.0, 1.0, 1.0, 1.0),
        specular: v4(1.0, 1.0, 1.0, 1.0),
        position: v4(1.0, 2.0, 3.0, 1.0),
        spot: None,
        attenuation: None,
    };
    let shininess = 100.0;
    let material = Material::new(
        v4(1.0, 0.0, 1.0, 1.0),
        v4(1.0, 0.8, 0.0, 1.0),
        v4(1.0, 1.0, 1.0, 1.0),
        shininess,
    )
    .expect("a valid material");
    let p = Products::of(&light, &material);
    let mv = look_at(v3(0.0, 0.4, 3.0), v3(0.0, 0.0, 0.0), v3(0.0, 1.0, 0.0));
    let proj = perspective(45.0, f64::from(width) / f64::from(height), 0.5, 10.0);
    let vec = |v| glam::DVec4::from(v).as_vec4();
    let uniforms = prog::Uniforms::new(
        vec(p.ambient),
        vec(p.diffuse),
        vec(p.specular),
        glam::DMat4::from(mv).as_mat4(),
        glam::DMat4::from(proj).as_mat4(),
        vec(light.position),
        shininess as f32,
    );
    let sphere = uv_sphere(n_lat, 2 * n_lat);
    let vertices: Vec<prog::Vertex> = sphere
        .positions
        .iter()
        .zip(&sphere.normals)
        .map(|(p, n)| prog::Vertex {
            v_position: *p,
            v_normal: *n,
        })
        .collect();
    let pipeline = Pipeline::new(gpu, &desc(handwritten), format).expect("a pipeline");
    let binding = pipeline.bind(gpu, &uniforms);
    let mesh = Mesh::new(gpu, &vertices, &sphere.indices);
    (pipeline, mesh, binding)
}
