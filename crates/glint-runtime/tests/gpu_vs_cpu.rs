//! The lecture's per-vertex program on the GPU against the f64 CPU reference: every covered
//! pixel of an Rgba32Float frame equals the lecture model's per-vertex colours, interpolated
//! perspective-correctly, within docs/numerics.md section 2's tolerance; ill-conditioned and
//! edge pixels are excluded and counted. With `CI=true` a missing adapter fails the test.

#![allow(clippy::print_stderr)]

use glint_lighting::camera::{look_at, perspective};
use glint_lighting::linalg::{v3, v4, M4, V4};
use glint_lighting::{lecture, Material, Products, Uniforms};
use glint_runtime::mesh::uv_sphere;
use glint_runtime::{program, render, Draw, Gpu, Mesh, Pipeline};
use shaders::lecture as prog;

mod support;

fn mat(m: &M4<f64>) -> glam::Mat4 {
    glam::DMat4::from(*m).as_mat4()
}

fn vec(v: V4<f64>) -> glam::Vec4 {
    glam::DVec4::from(v).as_vec4()
}

/// The nearest triangle at a pixel: depth, screen barycentrics, vertices, smallest barycentric.
type Hit = (f64, [f64; 3], [u32; 3], f64);

fn lecture_per_vertex_sphere_matches_the_f64_model() {
    let gpu = support::gpu();
    eprintln!("adapter: {}", gpu.describe());
    let (lecture, _) = lecture_against_models(&gpu, M4::rotation(v3(0.0, 1.0, 0.0), 0.3));
    assert!(lecture.is_empty(), "{}", lecture.join("\n"));
}

fn non_uniform_scale_breaks_the_lectures_normals_and_not_the_robust_model() {
    // The lecture's shader transforms normals by ModelView: under scale (1, 1, 0.3) the GPU
    // still computes the lecture's model exactly, but that model is not the robust (normal
    // matrix) one: most lit pixels differ by far more than the tolerance.
    let gpu = support::gpu();
    let model = M4::rotation(v3(0.0, 1.0, 0.0), 0.3) * M4::scale(v3(1.0, 1.0, 0.3));
    let (lecture, robust_failures) = lecture_against_models(&gpu, model);
    assert!(lecture.is_empty(), "{}", lecture.join("\n"));
    assert!(
        robust_failures.len() > 1000,
        "only {} pixels differ from the robust model",
        robust_failures.len()
    );
}

/// Renders the lecture's program on a sphere under `model` and compares every covered pixel
/// with the lecture model's and the robust model's per-vertex colours (interpolated); returns
/// the pixels beyond the tolerance for each.
fn lecture_against_models(gpu: &Gpu, model: M4<f64>) -> (Vec<String>, Vec<String>) {
    let (w, h) = (160u32, 160u32);
    let shininess = 20.0;
    // The lecture's light, a material of this test's own.
    let (light, ..) = glint_lighting::scene::lecture_scene(shininess);
    let material = Material::new(
        v4(1.0, 0.0, 1.0, 1.0),
        v4(1.0, 0.8, 0.0, 1.0),
        v4(1.0, 1.0, 1.0, 1.0),
        shininess,
    )
    .expect("valid");
    let products = Products::of(&light, &material);
    let view = look_at(v3(0.0, 0.4, 3.0), v3(0.0, 0.0, 0.0), v3(0.0, 1.0, 0.0));
    let mv = view * model;
    let proj = perspective(45.0, w as f64 / h as f64, 0.5, 10.0);
    let u64s = Uniforms {
        products,
        model_view: mv,
        projection: proj,
        light_position: light.position,
        shininess,
    };

    let sphere = uv_sphere(24, 32);
    let vertices = support::lecture_frames::vertices(&sphere);
    let pipeline = Pipeline::new(
        gpu,
        &program!(shaders::lecture, Uniforms),
        support::float_format(gpu),
    )
    .expect("renders");
    let binding = pipeline.bind(
        gpu,
        &prog::Uniforms::new(
            vec(products.ambient),
            vec(products.diffuse),
            vec(products.specular),
            mat(&mv),
            mat(&proj),
            vec(light.position),
            shininess as f32,
        ),
    );
    let mesh = Mesh::new(gpu, &vertices, &sphere.indices);
    let draw = Draw {
        pipeline: &pipeline,
        mesh: &mesh,
        binding: &binding,
    };
    let frame = render(
        gpu,
        &[draw],
        support::float_format(gpu),
        w,
        h,
        [0.0, 0.0, 0.0, 0.0],
    )
    .expect("renders");

    // The CPU reference: per-vertex colours of the lecture model in f64.
    let n = sphere.positions.len();
    let mut color = Vec::with_capacity(n);
    let mut robust_color = Vec::with_capacity(n);
    let rv = glint_lighting::robust::VertexUniforms::new(light, &material, mv);
    let mut screen = Vec::with_capacity(n);
    let mut spec = Vec::with_capacity(n);
    let mut bad = Vec::with_capacity(n);
    let mut grazing = Vec::with_capacity(n);
    for i in 0..n {
        let p = sphere.positions[i];
        let q = sphere.normals[i];
        let pos = v4(p[0] as f64, p[1] as f64, p[2] as f64, 1.0);
        let nor = v3(q[0] as f64, q[1] as f64, q[2] as f64);
        color.push(lecture::blinn_vertex(&u64s, pos, nor));
        robust_color.push(glint_lighting::robust::vertex(
            glint_lighting::Reflection::BlinnPhong,
            &rv,
            pos,
            nor,
        ));
        let vecs = lecture::vectors(&u64s, pos, nor);
        spec.push(vecs.n.dot(vecs.h).max(0.0).powf(shininess));
        // Where the lecture's model is ill-conditioned (docs/numerics.md section 2).
        bad.push(vecs.l.dot(vecs.n).abs() < 1e-4 || 1.0 + vecs.l.dot(vecs.e) < 1e-4);
        // The silhouette band: a surface seen edge-on, where coverage and interpolation are
        // geometry, not lighting (docs/numerics.md section 5's interior mask is n.v > 0.2).
        grazing.push(vecs.n.dot(vecs.e) < 0.1);
        let c = proj * (mv * pos);
        // Window coordinates (lavapipe interpolates from unsnapped positions; snapping them
        // to its 1/256-pixel coverage grid makes the comparison 60 times worse).
        let sx = (c.x / c.w + 1.0) * 0.5 * w as f64;
        let sy = (1.0 - c.y / c.w) * 0.5 * h as f64;
        screen.push((sx, sy, c.z / c.w, c.w));
    }
    // Rasterize: the nearest triangle at each pixel centre, perspective-correct weights.
    let mut best: Vec<Option<Hit>> = vec![None; (w * h) as usize];
    for t in sphere.indices.chunks_exact(3) {
        let [a, b, c] = [t[0], t[1], t[2]].map(|i| screen[i as usize]);
        let area = (b.0 - a.0) * (c.1 - a.1) - (b.1 - a.1) * (c.0 - a.0);
        if area.abs() < 1e-12 {
            continue;
        }
        let (x0, x1) = (
            a.0.min(b.0).min(c.0).floor().max(0.0) as u32,
            a.0.max(b.0).max(c.0).ceil().min(w as f64) as u32,
        );
        let (y0, y1) = (
            a.1.min(b.1).min(c.1).floor().max(0.0) as u32,
            a.1.max(b.1).max(c.1).ceil().min(h as f64) as u32,
        );
        for y in y0..y1 {
            for x in x0..x1 {
                let (px, py) = (x as f64 + 0.5, y as f64 + 0.5);
                let e = |p: (f64, f64, f64, f64), q: (f64, f64, f64, f64)| {
                    (q.0 - p.0) * (py - p.1) - (q.1 - p.1) * (px - p.0)
                };
                let l = [e(b, c) / area, e(c, a) / area, e(a, b) / area];
                if l.iter().any(|&v| v < 0.0) {
                    continue;
                }
                let z = l[0] * a.2 + l[1] * b.2 + l[2] * c.2;
                let slot = &mut best[(y * w + x) as usize];
                if slot.is_none_or(|s| z < s.0) {
                    let margin = l.iter().cloned().fold(f64::INFINITY, f64::min);
                    *slot = Some((z, l, [t[0], t[1], t[2]], margin));
                }
            }
        }
    }
    let (mut compared, mut edge, mut ill, mut coverage, mut band, mut worst) =
        (0, 0, 0, 0, 0, 0f64);
    let mut failures = Vec::new();
    let mut robust_failures = Vec::new();
    for y in 0..h {
        for x in 0..w {
            let g = frame.at(x, y);
            let covered_gpu = g[3] > 0.5;
            let Some((_, l, tri, margin)) = best[(y * w + x) as usize] else {
                if covered_gpu {
                    coverage += 1;
                }
                continue;
            };
            if !covered_gpu {
                coverage += 1;
                continue;
            }
            if margin < 2e-3 {
                edge += 1;
                continue;
            }
            if tri.iter().any(|&i| bad[i as usize]) {
                ill += 1;
                continue;
            }
            if tri.iter().any(|&i| grazing[i as usize]) {
                band += 1;
                continue;
            }
            // Perspective-correct: weights over clip w.
            let ws: Vec<f64> = (0..3).map(|k| l[k] / screen[tri[k] as usize].3).collect();
            let sum: f64 = ws.iter().sum();
            let s_max = tri.iter().map(|&i| spec[i as usize]).fold(0.0, f64::max);
            for (ch, &got) in g.iter().take(3).enumerate() {
                let want: f64 = (0..3)
                    .map(|k| ws[k] / sum * color[tri[k] as usize].to_array()[ch])
                    .sum();
                let robust_want: f64 = (0..3)
                    .map(|k| ws[k] / sum * robust_color[tri[k] as usize].to_array()[ch])
                    .sum();
                if (got as f64 - robust_want).abs() > 1e-3 {
                    robust_failures.push(format!("pixel ({x}, {y})"));
                }
                let got = got as f64;
                // What the frame's format loses in storing the value (nothing for Rgba32Float).
                let (rel, abs) = glint_runtime::storage_tolerance(frame.format);
                let tol =
                    4e-6 + 2e-5 * want.abs() + s_max * (2e-6 * shininess) + rel * want.abs() + abs;
                worst = worst.max((got - want).abs() / tol);
                if (got - want).abs() > tol && failures.len() < 10 {
                    failures.push(format!(
                        "pixel ({x}, {y}) channel {ch}: GPU {got}, f64 {want}, tolerance {tol}"
                    ));
                }
            }
            compared += 1;
        }
    }
    eprintln!(
        "compared {compared} pixels; excluded {edge} at triangle edges, {ill} ill-conditioned, {band} in the silhouette band, {coverage} coverage differences; worst error {worst:.3} of the tolerance"
    );
    assert!(compared > 5000, "too few pixels compared: {compared}");
    assert!(coverage < 200, "{coverage} coverage differences");
    robust_failures.dedup();
    (failures, robust_failures)
}

glint_testkit::harness! {
    #[needs(glint_testkit::GPU)] lecture_per_vertex_sphere_matches_the_f64_model,
    #[needs(glint_testkit::GPU)] non_uniform_scale_breaks_the_lectures_normals_and_not_the_robust_model,
}
