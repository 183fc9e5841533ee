//! The main job: the lecture's own shaders, checked, compiled and their uniform layout shown.

use std::path::Path;

use glint_core::{compile_program, Files, MessageFormat, Options, Stage};

use crate::{failure_status, print_diagnostics, summary, Outcome, UsageError};

/// The lecture's per-vertex lighting program, exactly as the lecture writes it.
pub const PROGRAMS: &[(&str, &str, &str)] = &[(
    "lecture",
    shaders::LECTURE_VERT_SOURCE,
    shaders::LECTURE_FRAG_SOURCE,
)];

pub fn run(out_dir: Option<&Path>) -> Result<Outcome, UsageError> {
    let status = compile_lecture(out_dir)?;
    if status != 0 {
        return Ok(Outcome { status });
    }
    render_lecture(out_dir.unwrap_or(Path::new("target/glint-lecture")))?;
    Ok(Outcome { status })
}

/// The lecture's scene, as bundled in `scenes/lecture.toml` (the report measures it too).
pub(crate) const LECTURE_SCENE: &str = include_str!("../scenes/lecture.toml");

/// Renders the lecture's scene to a PNG, compares the GPU's floating-point frame with the f64
/// reference, and prints a short speed-against-error table against the exact sphere.
fn render_lecture(out_dir: &Path) -> Result<(), UsageError> {
    use glint_scene::reference::{compare, ground_truth, image_error, reference};
    use glint_scene::scene::{render_scene, render_scene_timed, save_png, Frequency, Scene};
    let scene = Scene::from_str(LECTURE_SCENE, Path::new("scenes/lecture.toml"))
        .map_err(|e| UsageError::new(e.to_string()))?;
    let gpu = match glint_runtime::Gpu::new(wgpu::Backends::VULKAN | wgpu::Backends::GL) {
        Ok(g) => g,
        Err(e) => {
            println!("render: skipped: {e}");
            return Ok(());
        }
    };
    println!("render: {}", gpu.describe());
    std::fs::create_dir_all(out_dir).map_err(|e| UsageError::at(out_dir, e))?;
    let png = out_dir.join("lecture.png");
    let picture = render_scene(&gpu, &scene, wgpu::TextureFormat::Rgba8UnormSrgb)
        .map_err(|e| UsageError::new(e.to_string()))?;
    save_png(&picture.frame, &png).map_err(UsageError::new)?;
    println!(
        "  scenes/lecture.toml -> {} ({}x{}, shader variant {}, uniform block {} bytes)",
        png.display(),
        picture.frame.width,
        picture.frame.height,
        picture.variant,
        picture.uniform_size
    );
    // The GPU's f32 results read back exactly; an adapter that cannot render Rgba32Float (GL on
    // llvmpipe) stores them as halves, and the comparison allows what that loses.
    let Some(float_format) = gpu.float_format() else {
        println!("  this adapter renders neither Rgba32Float nor Rgba16Float: no comparison with the f64 model");
        return Ok(());
    };
    let mut float_scene = scene.clone();
    float_scene.output.background = [0.0; 4];
    let frame = render_scene(&gpu, &float_scene, float_format)
        .map_err(|e| UsageError::new(e.to_string()))?
        .frame;
    let want = reference(&float_scene).map_err(|e| UsageError::new(e.to_string()))?;
    let (rel, _) = glint_runtime::storage_tolerance(float_format);
    let read_back = if rel > 0.0 {
        format!("{float_format:?}, so the tolerance adds 2^-10 of each value, a half's last place")
    } else {
        format!("{float_format:?}, exact")
    };
    println!(
        "  GPU against the f64 model of the same mesh (read back as {read_back}): {}",
        compare(&frame, &want)
    );
    // Speed against error: the exact sphere as ground truth.
    let truth = ground_truth(&float_scene).ok_or_else(|| {
        UsageError::new("the lecture scene has an object with no exact form to ray-cast")
    })?;
    println!(
        "  speed against error (shininess {}, {}x{}; the median of 9 frames):",
        scene.materials["lecture"].shininess, scene.output.width, scene.output.height
    );
    println!(
        "    {:<12} {:>6} {:>10} {:>10} {:>10}",
        "lighting", "N_lat", "ms", "RMSE", "max"
    );
    let mut points = Vec::new();
    let mut clock = glint_runtime::Clock::Wall;
    for frequency in [Frequency::Vertex, Frequency::Fragment] {
        for n_lat in [8u32, 16, 32, 64, 128] {
            let mut s = float_scene.clone();
            s.shading.frequency = frequency;
            s.objects[0].segments = vec![n_lat, 2 * n_lat];
            let (r, mut times, c) = render_scene_timed(&gpu, &s, float_format, 9)
                .map_err(|e| UsageError::new(e.to_string()))?;
            clock = c;
            times.sort_by(f64::total_cmp);
            let ms = times[times.len() / 2];
            let e = image_error(&r.frame, &truth);
            let name = match frequency {
                Frequency::Vertex => "per-vertex",
                Frequency::Fragment => "per-fragment",
            };
            println!(
                "    {name:<12} {n_lat:>6} {ms:>10.2} {:>10.2e} {:>10.2e}",
                e.rmse, e.max
            );
            points.push((name, n_lat, ms, e.rmse));
        }
    }
    let front: Vec<String> = points
        .iter()
        .filter(|p| !points.iter().any(|q| q.2 < p.2 && q.3 < p.3))
        .map(|p| format!("{} {}", p.0, p.1))
        .collect();
    println!(
        "    Pareto front (no variant both faster and more accurate): {}",
        front.join(", ")
    );
    println!("    times by {clock}; `glint report` measures every variant");
    Ok(())
}

fn compile_lecture(out_dir: Option<&Path>) -> Result<u8, UsageError> {
    let mut status = 0;
    for (name, vert, frag) in PROGRAMS {
        let mut files = Files::new();
        let inputs = [
            files.add_stage(format!("shaders/glsl/{name}.vert"), *vert, Stage::Vertex),
            files.add_stage(format!("shaders/glsl/{name}.frag"), *frag, Stage::Fragment),
        ];
        let compiled = match compile_program(&files, &inputs, &Options::default()) {
            Ok(c) => c,
            Err(d) => {
                print_diagnostics(&files, &d, MessageFormat::Human);
                status = failure_status(&d);
                continue;
            }
        };
        print_diagnostics(&files, &compiled.warnings, MessageFormat::Human);
        let reflection = glint_core::reflect::reflect(&compiled);
        println!("{}", summary(name, &files, &compiled, &reflection));
        if let Some(block) = reflection.default_block() {
            println!(
                "  uniform block {} (set {}, binding {}), {} bytes (binding size {}):",
                block.name,
                block.set,
                block.binding,
                block.end(),
                block.size
            );
            println!("    {:>6}  {:>5}  {:<8} name", "offset", "size", "type");
            for m in &block.flattened() {
                println!("    {:>6}  {:>5}  {:<8} {}", m.offset, m.size, m.ty, m.name);
            }
        }
        for i in &compiled.program.vertex_inputs {
            println!(
                "  vertex input  {} at location {} ({})",
                i.name, i.location, i.ty
            );
        }
        for i in &compiled.program.varyings {
            println!(
                "  varying       {} at location {} ({})",
                i.name, i.location, i.ty
            );
        }
        for i in &compiled.program.fragment_outputs {
            println!(
                "  output        {} at location {} ({})",
                i.name, i.location, i.ty
            );
        }
        for s in &compiled.stages {
            // The lecture compiles with the default options, WGSL among them.
            let wgsl = s.wgsl.as_deref().unwrap_or_default();
            println!(
                "  {} stage: {} bytes of SPIR-V, {} lines of WGSL",
                s.stage(),
                s.spirv.len() * 4,
                wgsl.lines().count()
            );
            if let Some(dir) = out_dir {
                std::fs::create_dir_all(dir).map_err(|e| UsageError::at(dir, e))?;
                let short = s.stage().short();
                for (ext, bytes) in [("spv", s.spirv_bytes()), ("wgsl", wgsl.as_bytes().to_vec())] {
                    let path = dir.join(format!("{name}.{short}.{ext}"));
                    std::fs::write(&path, bytes).map_err(|e| UsageError::at(&path, e))?;
                }
            }
        }
    }
    Ok(status)
}
