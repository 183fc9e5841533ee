//! `examples/compute-app`, an application outside the workspace (glint-build as its build
//! dependency by path, glint-runtime as a dependency), built and run as a user would: it runs
//! Vulkan-style GLSL compute programs and draws what one wrote, from the generated items and
//! glint-runtime's dispatch and read back. Each result is checked
//! here against the CPU: a particle step over a std430 struct array with a std140 block (bit
//! for bit), the same step with its specialization constant overridden, a histogram made
//! with atomics (exact) at its workgroup's default width and at a width a specialization
//! constant sets, a storage image written by compute and drawn through a separate
//! texture and sampler (pixel by pixel), and an array scaled by a push constant where the
//! adapter has immediates.

#![allow(clippy::print_stderr)]

use std::collections::HashMap;
use std::path::PathBuf;
use std::sync::OnceLock;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .canonicalize()
        .expect("the workspace root")
}

/// What the app printed, its lines grouped by their first word.
fn output() -> &'static HashMap<String, Vec<Vec<String>>> {
    static OUT: OnceLock<HashMap<String, Vec<Vec<String>>>> = OnceLock::new();
    OUT.get_or_init(|| {
        let root = root();
        let app = glint_testkit::example_app(&root, "compute-app");
        let stdout = glint_testkit::run_app(&app, &root.join("target/app-test"));
        let _ = std::fs::remove_dir_all(&app);
        let mut map: HashMap<String, Vec<Vec<String>>> = HashMap::new();
        for line in stdout.lines() {
            let mut words = line.split(' ').map(str::to_string);
            let head = words.next().expect("a word");
            map.entry(head).or_default().push(words.collect());
        }
        map
    })
}

fn lines(head: &str) -> &'static [Vec<String>] {
    output()
        .get(head)
        .map(Vec::as_slice)
        .unwrap_or_else(|| panic!("the app printed no '{head}' line"))
}

fn f32s(words: &[String]) -> Vec<f32> {
    words.iter().map(|w| w.parse().expect("an f32")).collect()
}

fn u32s(words: &[String]) -> Vec<u32> {
    words.iter().map(|w| w.parse().expect("a u32")).collect()
}

/// The particle step of `particles.comp` in f32 on the CPU: `[position, mass, velocity, age]`.
fn step(p: &[f32], drag: f32, dt: f32, gravity: [f32; 3]) -> Vec<f32> {
    let mut out = p.to_vec();
    for k in 0..3 {
        out[4 + k] = p[4 + k] * drag + gravity[k] * dt;
        out[k] = p[k] + out[4 + k] * dt;
    }
    out[7] = p[7] + dt;
    out
}

fn a_particle_step_over_std430_structs_equals_the_cpu_bit_for_bit_with_and_without_its_override() {
    let start: Vec<Vec<f32>> = lines("particle-in").iter().map(|l| f32s(l)).collect();
    let sim = &lines("sim")[0];
    let (dt, gravity) = {
        let v = f32s(&sim[..4]);
        (v[0], [v[1], v[2], v[3]])
    };
    let count: usize = sim[4].parse().expect("count");
    assert_eq!(start.len(), count);
    let out = lines("particle-out");
    assert_eq!(out.len(), 2 * count, "two runs of every particle");
    let mut drags = Vec::new();
    for (i, line) in out.iter().enumerate() {
        let drag: f32 = line[0].parse().expect("drag");
        if !drags.contains(&drag) {
            drags.push(drag);
        }
        let got = f32s(&line[1..]);
        let want = step(&start[i % count], drag, dt, gravity);
        let bits = |v: &[f32]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(
            bits(&got),
            bits(&want),
            "particle {} with drag {drag}: GPU {got:?}, CPU {want:?}",
            i % count
        );
    }
    // The default (the GLSL's 1.0) and the override (0.5) both ran, and the override changed
    // the result.
    assert_eq!(drags, [1.0, 0.5]);
    assert_ne!(out[1][5..], out[count + 1][5..]);
}

fn a_histogram_made_with_atomics_equals_the_cpus_at_both_workgroup_widths() {
    let values = u32s(&lines("values")[0]);
    let mut want = [0u32; 16];
    for v in &values {
        want[(v % 16) as usize] += 1;
    }
    let runs = lines("bins");
    assert_eq!(runs.len(), 2, "the default width and the overridden one");
    // `WORKGROUP_SIZE` is the constant's default; a pipeline that sets the constant runs its
    // width (`widest`, one past the largest local invocation id, measured on the GPU).
    assert_eq!(u32s(&lines("workgroup-size")[0]), [32, 1, 1]);
    for (run, width) in runs.iter().zip([32, 8]) {
        let v = u32s(run);
        assert_eq!(v[0], width, "the constant's value");
        assert_eq!(v[1], width, "the width the GPU ran with GROUP = {width}");
        let bins = &v[2..];
        assert_eq!(bins, want, "the GPU's bins and the CPU's at width {width}");
        assert_eq!(bins.iter().sum::<u32>() as usize, values.len());
    }
}

fn a_storage_image_written_by_compute_draws_through_a_separate_texture_and_sampler() {
    let ramp = lines("ramp");
    assert_eq!(ramp.len(), 16 * 16, "every pixel printed");
    for l in ramp {
        let v = u32s(l);
        let (x, y) = (v[0], v[1]);
        // `gradient.comp` stores (x / 15, y / 15, 0.5, 1) into an rgba8 image; the render
        // program reads the texel at each pixel's centre with a nearest sampler and writes
        // it to an Rgba8Unorm frame: each channel is its unorm8 value, within one step of
        // the conversion's rounding.
        let unorm = |f: f64| (f * 255.0).round();
        let want = [
            unorm(f64::from(x) / 15.0),
            unorm(f64::from(y) / 15.0),
            unorm(0.5),
            255.0,
        ];
        for c in 0..4 {
            let got = f64::from(v[2 + c]);
            assert!(
                (got - want[c]).abs() <= 1.0,
                "pixel ({x}, {y}) channel {c}: GPU {got}, CPU {}",
                want[c]
            );
        }
    }
}

fn a_push_constant_changes_the_result() {
    assert!(
        !output().contains_key("scale"),
        "the app skipped the push constants on an adapter that has immediates"
    );
    let factor: f32 = lines("scale-factor")[0][0].parse().expect("factor");
    let data = f32s(&lines("data-in")[0]);
    let out = f32s(&lines("data-out")[0]);
    assert_eq!(data.len(), out.len());
    for (i, (d, o)) in data.iter().zip(&out).enumerate() {
        assert_eq!(o.to_bits(), (d * factor).to_bits(), "element {i}");
    }
    assert_ne!(data, out);
}

glint_testkit::harness! {
    #[needs(glint_testkit::GPU)] a_particle_step_over_std430_structs_equals_the_cpu_bit_for_bit_with_and_without_its_override,
    #[needs(glint_testkit::GPU)] a_histogram_made_with_atomics_equals_the_cpus_at_both_workgroup_widths,
    #[needs(glint_testkit::GPU)] a_storage_image_written_by_compute_draws_through_a_separate_texture_and_sampler,
    #[needs(glint_testkit::IMMEDIATES)] a_push_constant_changes_the_result,
}
