//! Whole processes on the lecture's program: `glint compile` against
//! `glslangValidator -V -R --aml --amb -l` on the same files (glslang from PATH; the benchmark
//! is skipped without it).
//!
//! `cargo bench --bench process`

use std::path::PathBuf;
use std::process::Command;

use criterion::{criterion_group, criterion_main, Criterion};

fn which(name: &str) -> Option<PathBuf> {
    std::env::split_paths(&std::env::var_os("PATH")?)
        .map(|d| d.join(name))
        .find(|p| p.is_file())
}

fn bench(c: &mut Criterion) {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let vert = root.join("shaders/glsl/lecture.vert");
    let frag = root.join("shaders/glsl/lecture.frag");
    let out = std::env::temp_dir().join(format!("glint-bench-{}", std::process::id()));
    std::fs::create_dir_all(&out).expect("temp dir");
    let mut group = c.benchmark_group("process");
    group.sample_size(30);
    group.bench_function("glint compile lecture.vert lecture.frag", |b| {
        b.iter(|| {
            let s = Command::new(env!("CARGO_BIN_EXE_glint"))
                .arg("compile")
                .arg(&vert)
                .arg(&frag)
                .arg("-o")
                .arg(&out)
                .status()
                .expect("glint runs");
            assert!(s.success());
        })
    });
    if let Some(glslang) = which("glslangValidator") {
        group.bench_function("glslangValidator -V -R --aml --amb -l", |b| {
            b.iter(|| {
                let s = Command::new(&glslang)
                    .args(["-V", "-R", "--aml", "--amb", "-l"])
                    .arg(&vert)
                    .arg(&frag)
                    .current_dir(&out)
                    .stdout(std::process::Stdio::null())
                    .status()
                    .expect("glslang runs");
                assert!(s.success());
            })
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
