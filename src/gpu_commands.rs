//! The commands that draw with wgpu: `glint render` (once, or `--watch`) and `glint report`,
//! glue over glint-runtime and glint-report that prints what they return.

use std::path::{Path, PathBuf};

use crate::{lecture, BackendArg, Outcome, UsageError};

/// `glint report`: the measurement is glint-report's; here, its progress bar and summary.
pub(crate) fn report(out_dir: &Path, quick: bool) -> Result<Outcome, UsageError> {
    let command: Vec<String> = std::env::args().collect();
    let bar = indicatif::ProgressBar::new(0);
    if let Ok(style) =
        indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} {msg} [{elapsed}]")
    {
        bar.set_style(style);
    }
    let mut progress = |done: u64, total: u64, what: &str| {
        bar.set_length(total);
        bar.set_position(done);
        bar.set_message(what.to_string());
    };
    let summary = glint_report::run(
        out_dir,
        quick,
        &command.join(" "),
        lecture::LECTURE_SCENE,
        Path::new("scenes/lecture.toml"),
        &mut progress,
    );
    bar.finish_and_clear();
    match summary {
        Ok(s) => {
            for line in s.lines {
                println!("{line}");
            }
            Ok(Outcome { status: 0 })
        }
        Err(e) => {
            eprintln!("glint report: {e}");
            Ok(Outcome { status: 2 })
        }
    }
}

fn gpu_for(backend: BackendArg) -> Result<glint_runtime::Gpu, UsageError> {
    let backends = match backend {
        BackendArg::Vulkan => wgpu::Backends::VULKAN,
        BackendArg::Gl => wgpu::Backends::GL,
        BackendArg::Any => wgpu::Backends::VULKAN | wgpu::Backends::GL,
    };
    glint_runtime::Gpu::new(backends).map_err(|e| UsageError::new(e.to_string()))
}

pub(crate) fn render_scene(
    path: &Path,
    out: &Path,
    backend: BackendArg,
    verbose: bool,
) -> Result<Outcome, UsageError> {
    let gpu = gpu_for(backend)?;
    render_once(&gpu, path, out, verbose).map(|(outcome, _)| outcome)
}

/// `glint render --watch`: renders, then again each time a file the scene reads changes
/// (modification time or size, polled every 100 ms). A scene that does not parse or render
/// prints its error and leaves the last good PNG in place; each render prints one line. Runs
/// until interrupted.
pub(crate) fn watch_scene(
    path: &Path,
    out: &Path,
    backend: BackendArg,
    verbose: bool,
) -> Result<Outcome, UsageError> {
    use glint_scene::scene::Scene;
    let gpu = gpu_for(backend)?;
    let stamp = |files: &[PathBuf]| -> Vec<Option<(std::time::SystemTime, u64)>> {
        files
            .iter()
            .map(|f| {
                std::fs::metadata(f)
                    .ok()
                    .and_then(|m| Some((m.modified().ok()?, m.len())))
            })
            .collect()
    };
    let mut seen: Option<Vec<Option<(std::time::SystemTime, u64)>>> = None;
    let mut files = vec![path.to_path_buf()];
    loop {
        let now = stamp(&files);
        if seen.as_ref() != Some(&now) {
            // The files a scene reads can change with the scene (and a shader's includes with
            // the shader): after a render, what it read; after an error, what the scene
            // names as well as what the last render read.
            let (outcome, read) = render_once(&gpu, path, out, verbose)?;
            let before = files.clone();
            match read {
                Some(read) => files = read,
                None => {
                    if let Ok(scene) = Scene::from_file(path) {
                        for f in scene.files() {
                            if !files.contains(&f) {
                                files.push(f);
                            }
                        }
                    }
                }
            }
            // Stamped before the render, so that an edit during it renders again.
            seen = Some(if files == before { now } else { stamp(&files) });
            if outcome.status != 0 {
                eprintln!("glint render --watch: keeping the last image; waiting for a change");
            }
            use std::io::Write as _;
            let _ = std::io::stdout().flush();
        }
        std::thread::sleep(std::time::Duration::from_millis(100));
    }
}

/// Renders the scene once: the outcome and, after a render, every file it read.
fn render_once(
    gpu: &glint_runtime::Gpu,
    path: &Path,
    out: &Path,
    verbose: bool,
) -> Result<(Outcome, Option<Vec<PathBuf>>), UsageError> {
    use glint_scene::scene::{render_scene, save_png, RenderError, Scene};
    let scene = match Scene::from_file(path) {
        Ok(s) => s,
        Err(e) => {
            eprintln!("{e}");
            return Ok((Outcome { status: 1 }, None));
        }
    };
    let rendered = match render_scene(gpu, &scene, wgpu::TextureFormat::Rgba8UnormSrgb) {
        Ok(r) => r,
        Err(RenderError::Scene(e)) => {
            eprintln!("{e}");
            return Ok((Outcome { status: 1 }, None));
        }
        Err(RenderError::Shader(e)) => {
            eprint!("{e}");
            if !e.ends_with('\n') {
                eprintln!();
            }
            return Ok((Outcome { status: 1 }, None));
        }
        Err(e) => return Err(UsageError::new(e.to_string())),
    };
    save_png(&rendered.frame, out).map_err(UsageError::new)?;
    if verbose {
        println!("adapter: {}", rendered.adapter);
        println!(
            "variant: {} (uniform block {} bytes)",
            rendered.variant, rendered.uniform_size
        );
    }
    println!(
        "{}: {}x{} -> {}",
        path.display(),
        rendered.frame.width,
        rendered.frame.height,
        out.display()
    );
    Ok((Outcome { status: 0 }, Some(rendered.files)))
}
