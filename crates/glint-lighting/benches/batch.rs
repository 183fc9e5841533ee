//! The batch evaluator against the scalar glam path and the f64 model, per vertex of a lit
//! sphere: a cache-resident batch (16 Ki vertices) and one that is not (1 Mi vertices).
//!
//! `cargo bench -p glint-lighting --bench batch`

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use glint_lighting::batch::{shade, shade_f64, shade_scalar_glam, Colors};
use glint_lighting::scene::{lecture_scene, SphereSoa};

fn bench(c: &mut Criterion) {
    let (light, material, mv, u) = lecture_scene(100.0);
    let mut group = c.benchmark_group("per-vertex lighting");
    for n in [16 << 10, 64 << 10, 1 << 20] {
        let s = SphereSoa::with_vertices(n);
        let (mut r, mut g, mut b) = (
            vec![0f32; s.len()],
            vec![0f32; s.len()],
            vec![0f32; s.len()],
        );
        group.throughput(Throughput::Elements(s.len() as u64));
        group.bench_with_input(BenchmarkId::new("batch, 2 threads", n), &n, |bch, _| {
            bch.iter(|| {
                shade(
                    &u,
                    s.vertices(),
                    Colors {
                        r: &mut r,
                        g: &mut g,
                        b: &mut b,
                    },
                    2,
                )
                .expect("lengths")
            })
        });
        group.bench_with_input(BenchmarkId::new("batch, 1 thread", n), &n, |bch, _| {
            bch.iter(|| {
                shade(
                    &u,
                    s.vertices(),
                    Colors {
                        r: &mut r,
                        g: &mut g,
                        b: &mut b,
                    },
                    1,
                )
                .expect("lengths")
            })
        });
        group.bench_with_input(
            BenchmarkId::new("scalar glam f32, 1 thread", n),
            &n,
            |bch, _| {
                bch.iter(|| {
                    shade_scalar_glam(
                        &u,
                        s.vertices(),
                        Colors {
                            r: &mut r,
                            g: &mut g,
                            b: &mut b,
                        },
                    )
                })
            },
        );
        if n <= 16 << 10 {
            group.bench_with_input(BenchmarkId::new("f64 model, 1 thread", n), &n, |bch, _| {
                bch.iter(|| shade_f64(&light, &material, &mv, s.vertices()))
            });
        }
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
