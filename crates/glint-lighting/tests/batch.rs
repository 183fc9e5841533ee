//! The batch evaluator against the f64 model, and across thread counts.

use glint_lighting::batch::{shade, shade_f64, shade_scalar_glam, Colors};
use glint_lighting::scene::{lecture_scene, SphereSoa};

fn run(s: &SphereSoa, u: &glint_lighting::batch::Uniforms, threads: usize) -> Vec<[f32; 3]> {
    let (mut r, mut g, mut b) = (
        vec![0f32; s.len()],
        vec![0f32; s.len()],
        vec![0f32; s.len()],
    );
    shade(
        u,
        s.vertices(),
        Colors {
            r: &mut r,
            g: &mut g,
            b: &mut b,
        },
        threads,
    )
    .expect("lengths");
    (0..s.len()).map(|i| [r[i], g[i], b[i]]).collect()
}

#[test]
fn batch_is_within_tolerance_of_f64_and_has_no_nan() {
    for shininess in [0.0, 1.0, 10.0, 100.0, 1000.0] {
        let (light, material, mv, u) = lecture_scene(shininess);
        let s = SphereSoa::with_vertices(20_000);
        let want = shade_f64(&light, &material, &mv, s.vertices());
        let got = run(&s, &u, 2);
        for (g, w) in got.iter().zip(&want) {
            for (g, w) in g.iter().zip(w) {
                assert!(g.is_finite());
                // docs/numerics.md section 2, with ks Is S <= 1 and the specular term's beta.
                let tol = 4e-6 + 2e-5 * w.abs() + 2e-6 * shininess.max(1.0) * 2.0;
                assert!(
                    (*g as f64 - w).abs() <= tol,
                    "shininess {shininess}: {g} vs {w}"
                );
            }
        }
    }
}

#[test]
fn threads_do_not_change_the_result() {
    let (_, _, _, u) = lecture_scene(100.0);
    let s = SphereSoa::with_vertices(50_000);
    assert_eq!(run(&s, &u, 1), run(&s, &u, 2));
    assert_eq!(run(&s, &u, 1), run(&s, &u, 3));
}

#[test]
fn scalar_glam_path_agrees_with_the_batch() {
    let (_, _, _, u) = lecture_scene(100.0);
    let s = SphereSoa::with_vertices(5_000);
    let batch = run(&s, &u, 1);
    let (mut r, mut g, mut b) = (
        vec![0f32; s.len()],
        vec![0f32; s.len()],
        vec![0f32; s.len()],
    );
    shade_scalar_glam(
        &u,
        s.vertices(),
        Colors {
            r: &mut r,
            g: &mut g,
            b: &mut b,
        },
    );
    for (i, c) in batch.iter().enumerate() {
        assert!(
            (c[0] - r[i]).abs() < 1e-4 && (c[1] - g[i]).abs() < 1e-4 && (c[2] - b[i]).abs() < 1e-4
        );
    }
}
