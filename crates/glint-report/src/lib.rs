//! `glint report`: every scene shading variant against the exact sphere, speed against error.
//! A library of its own so that the compiler's binary is glue: [`run`] measures and writes the
//! report and returns what to tell the user; it prints nothing (progress goes to a callback).
//!
//! Why one file of some 850 lines: the sweep, its tables, plots and JSON are one report's
//! views of the same rows.
//!
//! The ground truth is the analytic sphere ray-cast in f64 through each pixel centre and shaded
//! with the same model in f64 (`glint_scene::reference::ground_truth`); the error is
//! taken on the interior mask of docs/numerics.md section 5 (`image_error`). Times are medians of
//! frames drawn into reused targets (no read back) after a warm-up frame, by GPU timestamp
//! queries where the adapter has them and by wall time otherwise (the report says which).

use std::fmt::Write as _;
use std::path::Path;

use glint_runtime::{Clock, Frame};
use glint_scene::reference::{compare, ground_truth, image_error, reference, ImageError};
use glint_scene::scene::{
    render_scene, render_scene_timed, Frequency, MeshKind, Model, Program, Scene,
};
use serde_json::json;

/// Why the report could not be made: the GPU, the adapter, a file.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ReportError(pub String);

impl std::fmt::Display for ReportError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for ReportError {}

/// What the report measured, for the user: one line each.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Summary {
    pub lines: Vec<String>,
}

/// Progress of the sweep: variants measured, of how many, and the one being measured.
pub type Progress<'a> = dyn FnMut(u64, u64, &str) + 'a;

/// One measured variant.
#[derive(Clone, Debug)]
struct Row {
    size: u32,
    /// The Phong exponent alpha; Blinn-Phong runs with beta = 4 alpha.
    alpha: f64,
    lighting: &'static str,
    n_lat: u32,
    vertices: usize,
    triangles: usize,
    ms: f64,
    error: ImageError,
    /// log2 of the RMSE ratio to the previous (half as fine) level.
    order: Option<f64>,
}

impl Row {
    fn name(&self) -> String {
        format!("{} {}", self.lighting, self.n_lat)
    }
}

/// One hard case drawn by one program, against the f64 robust model of the same mesh.
#[derive(Clone, Debug)]
struct HardRow {
    case: &'static str,
    program: &'static str,
    /// The largest per-channel error over the compared pixels, linear units.
    max_error: f64,
    /// That error as a fraction of docs/numerics.md's GPU-against-f64 tolerance (above 1 fails).
    worst: f64,
    /// The same with the rasterizer's interpolation precision added to the tolerance.
    worst_raster: f64,
    compared: usize,
    /// Pixels excluded as ill-conditioned or at edges (compare's exclusions).
    excluded: usize,
    /// GPU pixels with a NaN or infinite channel.
    non_finite: usize,
    /// Against the exact image (ray-cast sphere or plane), where the scene has one: the
    /// tessellation's error included.
    exact: Option<ImageError>,
}

/// The hard cases of docs/numerics.md section 3 that the lecture's scene can show, each a change
/// to the scene.
fn hard_case_scenes(base: &Scene) -> Vec<(&'static str, Scene)> {
    let mut cases = vec![("the lecture's scene", base.clone())];
    let mut add = |name, f: &dyn Fn(&mut Scene)| {
        let mut s = base.clone();
        f(&mut s);
        cases.push((name, s));
    };
    add("light opposite the viewer", &|s| {
        s.lights[0].position = [0.0, -5.0, -30.0, 1.0]
    });
    add("shininess 0", &|s| {
        s.materials.values_mut().for_each(|m| m.shininess = 0.0)
    });
    add("shininess 1e4", &|s| {
        s.materials.values_mut().for_each(|m| m.shininess = 1e4)
    });
    add("grazing light (terminator across the sphere)", &|s| {
        s.lights[0].position = [10.0, 0.0, 0.0, 1.0]
    });
    add(
        "non-uniform scale (1, 1, 0.1), rotated 60 degrees about y",
        &|s| {
            s.objects[0].scale = [1.0, 1.0, 0.1];
            s.objects[0].rotate = Some([0.0, 1.0, 0.0, 60.0]);
        },
    );
    add("directional light (w = 0)", &|s| {
        s.lights[0].position = [1.0, 2.0, 3.0, 0.0]
    });
    // On a plane, which the ground truth ray-casts exactly: spotlights (the light above the
    // plane, a little to the side, pointing at (0.3, 0, -0.5); far enough that even the
    // 0.01 degree cone covers pixels) and light grazing the plane.
    for (name, cutoff, height) in [
        ("spotlight on a plane, 20 degree cutoff", 20.0, 4.0),
        ("spotlight on a plane, 2 degree cutoff", 2.0, 20.0),
        ("spotlight on a plane, 0.01 degree cutoff", 0.01, 2000.0),
    ] {
        add(name, &|s| {
            on_plane(s);
            let target = [0.3, 0.0, -0.5];
            s.lights[0].position = [target[0] + 0.2 * height, height, target[2], 1.0];
            s.lights[0].spot = Some(glint_scene::scene::SpotSpec {
                direction: [-0.2 * height, -height, 0.0],
                cutoff,
                exponent: 2.0,
            });
        });
    }
    for (name, height) in [
        ("light grazing a plane (n.l about 1e-3)", 1.2e-2),
        ("light grazing a plane (n.l about 1e-6)", 1.2e-5),
    ] {
        add(name, &|s| {
            on_plane(s);
            s.lights[0].position = [0.0, height, -12.0, 1.0];
        });
    }
    add("object and camera 1e6 from the origin", &|s| {
        s.objects[0].translate = [1e6, 0.0, 0.0];
        s.camera.eye[0] += 1e6;
        s.camera.at[0] += 1e6;
        s.lights[0].position[0] += 1e6;
    });
    cases
}

/// Replaces the scene's objects with one 8x8 square in the plane y = 0 (facing +y), seen
/// from above at an angle.
fn on_plane(s: &mut Scene) {
    let mut o = s.objects[0].clone();
    o.mesh = MeshKind::Polygon;
    o.points = vec![
        [-4.0, 0.0, -4.0],
        [-4.0, 0.0, 4.0],
        [4.0, 0.0, 4.0],
        [4.0, 0.0, -4.0],
    ];
    o.segments = Vec::new();
    o.translate = [0.0; 3];
    o.rotate = None;
    o.scale = [1.0; 3];
    s.objects = vec![o];
    s.camera.eye = [0.0, 3.0, 6.0];
    s.camera.at = [0.0, 0.0, -1.0];
}

fn hard_cases(
    gpu: &glint_runtime::Gpu,
    base: &Scene,
    size: u32,
) -> Result<Vec<HardRow>, ReportError> {
    let mut rows = Vec::new();
    for (case, mut scene) in hard_case_scenes(base) {
        scene.output.width = size;
        scene.output.height = size;
        scene.output.background = [0.0; 4];
        scene.shading.model = Model::BlinnPhong;
        let plane = scene.objects[0].mesh == MeshKind::Polygon;
        // The lecture's and the robust program light per vertex and have no spotlight: glint's
        // scene program draws spotlights (a cone narrower than a triangle: per fragment) and,
        // on the plane, also the per-fragment lighting the plane's two triangles need.
        let programs: &[(&'static str, Program, Frequency)] = if scene.lights[0].spot.is_some() {
            &[(
                "scene (spot variant, per fragment)",
                Program::Scene,
                Frequency::Fragment,
            )]
        } else if plane {
            &[
                ("lecture", Program::Lecture, Frequency::Vertex),
                ("robust", Program::Robust, Frequency::Vertex),
                ("scene (per fragment)", Program::Scene, Frequency::Fragment),
            ]
        } else {
            &[
                ("lecture", Program::Lecture, Frequency::Vertex),
                ("robust", Program::Robust, Frequency::Vertex),
            ]
        };
        let truth = ground_truth(&scene);
        // The f64 model depends on the frequency, not on the program: one per frequency.
        let mut want: Option<(Frequency, Vec<_>)> = None;
        for &(program, which, frequency) in programs {
            scene.shading.program = which;
            scene.shading.frequency = frequency;
            if want.as_ref().is_none_or(|w| w.0 != frequency) {
                want = Some((frequency, reference(&scene).map_err(err)?));
            }
            let want = &want.as_ref().expect("computed above").1;
            let frame = render_scene(gpu, &scene, wgpu::TextureFormat::Rgba32Float)
                .map_err(err)?
                .frame;
            let non_finite = frame
                .pixels
                .iter()
                .filter(|p| p.iter().any(|c| !c.is_finite()))
                .count();
            let c = compare(&frame, want);
            rows.push(HardRow {
                case,
                program,
                max_error: c.max_error,
                worst: c.worst,
                worst_raster: c.worst_raster,
                compared: c.compared,
                excluded: c.edge + c.ill_conditioned + c.silhouette_band,
                non_finite,
                exact: truth.as_ref().map(|t| image_error(&frame, t)),
            });
        }
    }
    // A case that compares (almost) nothing proves nothing: each must compare enough pixels
    // to stand for its scene.
    if let Some(r) = rows.iter().find(|r| r.compared < MIN_COMPARED) {
        return Err(ReportError(format!(
            "hard case '{}' ({}) compared {} pixels with the f64 model, fewer than {MIN_COMPARED}: its scene or the exclusion rules leave too little to check",
            r.case, r.program, r.compared
        )));
    }
    Ok(rows)
}

/// Each hard case compares at least this many pixels with the f64 model.
const MIN_COMPARED: usize = 1000;

/// The sweep: resolutions, latitude counts, Phong exponents, frames timed per variant.
struct Sweep {
    sizes: &'static [u32],
    n_lats: &'static [u32],
    alphas: &'static [f64],
    frames: usize,
}

const FULL: Sweep = Sweep {
    sizes: &[256, 1024],
    n_lats: &[8, 16, 32, 64, 128, 256],
    alphas: &[10.0, 100.0, 1000.0],
    frames: 15,
};

const QUICK: Sweep = Sweep {
    sizes: &[128],
    n_lats: &[8, 16, 32, 64],
    alphas: &[100.0],
    frames: 7,
};

/// The lighting variants: name, frequency, model, one normal per triangle.
const LIGHTING: [(&str, Frequency, Model, bool); 5] = [
    ("faceted-blinn", Frequency::Vertex, Model::BlinnPhong, true),
    ("vertex-phong", Frequency::Vertex, Model::Phong, false),
    ("vertex-blinn", Frequency::Vertex, Model::BlinnPhong, false),
    ("fragment-phong", Frequency::Fragment, Model::Phong, false),
    (
        "fragment-blinn",
        Frequency::Fragment,
        Model::BlinnPhong,
        false,
    ),
];

fn err(e: impl std::fmt::Display) -> ReportError {
    ReportError(e.to_string())
}

/// Measures every variant of `scene` (the lecture's scene file's text, read from
/// `scene_path`) and writes `report.md`, `report.json` and the PNGs to `out_dir`; `quick`
/// takes one resolution and fewer levels. `command` is recorded in the report.
///
/// # Errors
/// No adapter, one that cannot render Rgba32Float, a scene that does not parse, a file that
/// cannot be written.
pub fn run(
    out_dir: &Path,
    quick: bool,
    command: &str,
    scene: &str,
    scene_path: &Path,
    progress: &mut Progress<'_>,
) -> Result<Summary, ReportError> {
    let sweep = if quick { &QUICK } else { &FULL };
    let base = Scene::from_str(scene, scene_path).map_err(err)?;
    let gpu = glint_runtime::Gpu::new(wgpu::Backends::VULKAN | wgpu::Backends::GL).map_err(err)?;
    let format = wgpu::TextureFormat::Rgba32Float;
    if !gpu.can_render_to(format) {
        return Err(ReportError(format!(
            "{}: cannot render Rgba32Float, which the comparison needs",
            gpu.describe()
        )));
    }
    std::fs::create_dir_all(out_dir).map_err(|e| err(format!("{}: {e}", out_dir.display())))?;

    let total =
        (sweep.sizes.len() * sweep.alphas.len() * LIGHTING.len() * sweep.n_lats.len()) as u64;
    let mut done = 0u64;
    let mut rows = Vec::new();
    let mut clock = Clock::Wall;
    for &size in sweep.sizes {
        for &alpha in sweep.alphas {
            let mut scene = base.clone();
            scene.output.width = size;
            scene.output.height = size;
            scene.output.background = [0.0; 4];
            for (lighting, frequency, model, faceted) in LIGHTING {
                let mut s = scene.clone();
                s.shading.frequency = frequency;
                s.shading.model = model;
                s.shading.faceted = faceted;
                let beta = if model == Model::BlinnPhong {
                    4.0 * alpha
                } else {
                    alpha
                };
                for m in s.materials.values_mut() {
                    m.shininess = beta;
                }
                let truth =
                    ground_truth(&s).ok_or_else(|| err("the sweep's sphere has no exact form"))?;
                let mut previous: Option<f64> = None;
                for &n_lat in sweep.n_lats {
                    progress(
                        done,
                        total,
                        &format!("{size}px alpha {alpha} {lighting} {n_lat}"),
                    );
                    s.objects[0].segments = vec![n_lat, 2 * n_lat];
                    let mesh = s.mesh(&s.objects[0]).map_err(err)?;
                    let (ms, frame, c) = time_render(&gpu, &s, format, sweep.frames)?;
                    clock = c;
                    let error = image_error(&frame, &truth);
                    let order = previous.map(|p| (p / error.rmse).log2());
                    previous = Some(error.rmse);
                    if size == sweep.sizes[0] && alpha == 100.0 && (n_lat == 8 || n_lat == 32) {
                        write_images(out_dir, lighting, n_lat, &frame, &truth)?;
                    }
                    rows.push(Row {
                        size,
                        alpha,
                        lighting,
                        n_lat,
                        vertices: mesh.positions.len(),
                        triangles: mesh.indices.len() / 3,
                        ms,
                        error,
                        order,
                    });
                    done += 1;
                }
                if size == sweep.sizes[0] && alpha == 100.0 && lighting == "vertex-phong" {
                    write_truth(out_dir, &truth, size)?;
                }
            }
        }
    }
    progress(done, total, "hard cases");
    let hard = hard_cases(&gpu, &base, sweep.sizes[0])?;
    progress(total, total, "");

    let adapter = gpu.describe();
    let md = markdown(&rows, &hard, sweep, &adapter, clock, command, quick);
    let md_path = out_dir.join("report.md");
    std::fs::write(&md_path, md).map_err(|e| err(format!("{}: {e}", md_path.display())))?;
    let json_path = out_dir.join("report.json");
    let j = serde_json::to_string_pretty(&to_json(&rows, &hard, &adapter, clock, command))
        .map_err(err)?;
    std::fs::write(&json_path, j).map_err(|e| err(format!("{}: {e}", json_path.display())))?;
    for &size in sweep.sizes {
        for &alpha in sweep.alphas {
            plot(out_dir, &rows, size, alpha)?;
        }
    }
    let mut lines = vec![format!("report: {} variants on {adapter}", rows.len())];
    for (size, alpha, front) in fronts(&rows, sweep) {
        lines.push(format!(
            "  {size}x{size}, alpha {alpha}: Pareto front {}",
            front.join(", ")
        ));
    }
    for h in &hard {
        if h.non_finite > 0 || h.worst_raster > 1.0 {
            lines.push(format!(
                "  hard case '{}', {} program: max error {:.2e} ({:.1}x the tolerance with the rasterizer's precision), {} NaN/Inf pixels",
                h.case, h.program, h.max_error, h.worst_raster, h.non_finite
            ));
        }
    }
    lines.push(format!(
        "  wrote {} and {}",
        md_path.display(),
        json_path.display()
    ));
    Ok(Summary { lines })
}

/// DejaVu Sans (Bitstream Vera licence, `crates/glint-report/src/assets/DejaVuSans.LICENSE`):
/// the plots' text.
static PLOT_FONT: &[u8] = include_bytes!("assets/DejaVuSans.ttf");

/// Registers [`PLOT_FONT`] as plotters' "sans-serif" (once per process).
fn register_plot_font() -> Result<(), ReportError> {
    static REGISTERED: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    let ok = *REGISTERED.get_or_init(|| {
        plotters::style::register_font("sans-serif", plotters::style::FontStyle::Normal, PLOT_FONT)
            .is_ok()
    });
    if ok {
        Ok(())
    } else {
        Err(err("the bundled plot font does not parse"))
    }
}

const PLOT_SIZE: (u32, u32) = (960, 640);

/// `speed-vs-error-SIZE-ALPHA.png`: time against RMSE, log-log, one line per lighting variant
/// through its N_lat levels, and the Pareto front.
fn plot(out_dir: &Path, rows: &[Row], size: u32, alpha: f64) -> Result<(), ReportError> {
    use plotters::prelude::*;
    register_plot_font()?;
    let path = out_dir.join(format!("speed-vs-error-{size}-{alpha}.png"));
    let group: Vec<&Row> = rows
        .iter()
        .filter(|r| r.size == size && r.alpha == alpha && r.error.rmse > 0.0)
        .collect();
    let (mut t0, mut t1, mut e0, mut e1) = (f64::MAX, 0.0f64, f64::MAX, 0.0f64);
    for r in &group {
        t0 = t0.min(r.ms);
        t1 = t1.max(r.ms);
        e0 = e0.min(r.error.rmse);
        e1 = e1.max(r.error.rmse);
    }
    if group.is_empty() {
        return Ok(());
    }
    let plot_err = |e: &dyn std::fmt::Display| err(format!("{}: {e}", path.display()));
    let mut pixels = vec![0u8; (PLOT_SIZE.0 * PLOT_SIZE.1 * 3) as usize];
    {
        let root = BitMapBackend::with_buffer(&mut pixels, PLOT_SIZE).into_drawing_area();
        root.fill(&WHITE).map_err(|e| plot_err(&e))?;
        let mut chart = ChartBuilder::on(&root)
            .caption(
                format!(
                    "time against RMSE, {size}x{size}, alpha {alpha} (Blinn-Phong beta = 4 alpha)"
                ),
                ("sans-serif", 22),
            )
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(70)
            .build_cartesian_2d(
                (t0 * 0.9..t1 * 1.1).log_scale(),
                (e0 * 0.5..e1 * 2.0).log_scale(),
            )
            .map_err(|e| plot_err(&e))?;
        chart
            .configure_mesh()
            .x_desc("ms per render (median)")
            .y_desc("RMSE against the exact sphere")
            .y_label_formatter(&|v| format!("{v:.0e}"))
            .label_style(("sans-serif", 15))
            .axis_desc_style(("sans-serif", 16))
            .draw()
            .map_err(|e| plot_err(&e))?;
        let colours = [
            BLACK.mix(0.5),
            RED.mix(1.0),
            BLUE.mix(1.0),
            GREEN.mix(1.0),
            MAGENTA.mix(1.0),
        ];
        for ((lighting, ..), colour) in LIGHTING.iter().zip(colours) {
            let points: Vec<(f64, f64)> = group
                .iter()
                .filter(|r| r.lighting == *lighting)
                .map(|r| (r.ms, r.error.rmse))
                .collect();
            chart
                .draw_series(LineSeries::new(points.clone(), colour))
                .map_err(|e| plot_err(&e))?
                .label(*lighting)
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], colour));
            chart
                .draw_series(points.iter().map(|p| Circle::new(*p, 3, colour.filled())))
                .map_err(|e| plot_err(&e))?;
        }
        let mut front: Vec<(f64, f64)> = group
            .iter()
            .filter(|p| {
                !group
                    .iter()
                    .any(|q| q.ms < p.ms && q.error.rmse < p.error.rmse)
            })
            .map(|r| (r.ms, r.error.rmse))
            .collect();
        front.sort_by(|a, b| a.0.total_cmp(&b.0));
        chart
            .draw_series(LineSeries::new(front, BLACK.stroke_width(2)))
            .map_err(|e| plot_err(&e))?
            .label("Pareto front")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLACK.stroke_width(2)));
        chart
            .configure_series_labels()
            .background_style(WHITE)
            .border_style(BLACK)
            .label_font(("sans-serif", 15))
            .draw()
            .map_err(|e| plot_err(&e))?;
        root.present().map_err(|e| plot_err(&e))?;
    }
    image::RgbImage::from_raw(PLOT_SIZE.0, PLOT_SIZE.1, pixels)
        .ok_or_else(|| plot_err(&"the plot buffer has the wrong size"))?
        .save(&path)
        .map_err(|e| plot_err(&e))
}

/// The median frame time (draw only, after a warm-up frame), the frame, and the clock.
fn time_render(
    gpu: &glint_runtime::Gpu,
    s: &Scene,
    format: wgpu::TextureFormat,
    frames: usize,
) -> Result<(f64, Frame, Clock), ReportError> {
    let (r, mut times, clock) = render_scene_timed(gpu, s, format, frames).map_err(err)?;
    times.sort_by(f64::total_cmp);
    Ok((times[times.len() / 2], r.frame, clock))
}

/// The Pareto front of each (resolution, alpha): no other variant both faster and with a
/// lower RMSE; ordered by time.
fn fronts(rows: &[Row], sweep: &Sweep) -> Vec<(u32, f64, Vec<String>)> {
    let mut out = Vec::new();
    for &size in sweep.sizes {
        for &alpha in sweep.alphas {
            let group: Vec<&Row> = rows
                .iter()
                .filter(|r| r.size == size && r.alpha == alpha)
                .collect();
            let mut front: Vec<&Row> = group
                .iter()
                .copied()
                .filter(|p| {
                    !group
                        .iter()
                        .any(|q| q.ms < p.ms && q.error.rmse < p.error.rmse)
                })
                .collect();
            front.sort_by(|a, b| a.ms.total_cmp(&b.ms));
            out.push((size, alpha, front.iter().map(|r| r.name()).collect()));
        }
    }
    out
}

fn markdown(
    rows: &[Row],
    hard: &[HardRow],
    sweep: &Sweep,
    adapter: &str,
    clock: Clock,
    command: &str,
    quick: bool,
) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "# glint report: speed against error\n");
    let _ = writeln!(s, "- adapter: {adapter}");
    let _ = writeln!(s, "- target format: Rgba32Float (linear), compared on the interior mask (true n.v > 0.2); silhouette pixels excluded and counted");
    let _ = writeln!(
        s,
        "- command: `{command}`{}",
        if quick { " (quick)" } else { "" }
    );
    let _ = writeln!(s, "- date: {}", utc_date());
    let _ = writeln!(s, "- scene: scenes/lecture.toml (one point light, the lecture's material, a UV sphere with N_lat rings and 2 N_lat segments)");
    let _ = writeln!(s, "- ground truth: the analytic sphere ray-cast in f64 through each pixel centre, shaded with the same model in f64 (for the hard cases on a plane, the plane ray-cast the same way)");
    let _ = writeln!(s, "- time: the median of {} frames drawn into reused targets after one warm-up frame (no read back), measured by {clock}", sweep.frames);
    let _ = writeln!(s, "- Blinn-Phong runs with beta = 4 alpha, and each variant is compared with the exact image of its own model; the order column is log2(RMSE(N/2) / RMSE(N))");
    let _ = writeln!(s, "- faceted-blinn is the O(h) baseline: one Newell normal per triangle, no shared vertices, lit per vertex (the colour still varies with the light and view vectors across a face)");
    let _ = writeln!(s, "- the spotlight hard cases are drawn by glint's spot variant: the lecture's and the robust programs have no spotlight; its cone test compares 1 - cos(phi) = |(-L) - D|^2 / 2 with 2 sin^2(cutoff / 2) from the CPU, so a 0.01 degree cone survives f32\n");
    let front = fronts(rows, sweep);
    for (size, alpha, names) in &front {
        let _ = writeln!(s, "## {size}x{size}, alpha = {alpha}\n");
        let _ = writeln!(
            s,
            "| variant | N_lat | vertices | triangles | ms | RMSE | max | PSNR (sRGB) | order | interior | coverage diff |"
        );
        let _ = writeln!(s, "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|");
        for r in rows.iter().filter(|r| r.size == *size && r.alpha == *alpha) {
            let _ = writeln!(
                s,
                "| {} | {} | {} | {} | {:.2} | {:.2e} | {:.2e} | {:.1} | {} | {} | {} |",
                r.lighting,
                r.n_lat,
                r.vertices,
                r.triangles,
                r.ms,
                r.error.rmse,
                r.error.max,
                r.error.psnr_srgb,
                r.order.map_or("-".to_string(), |o| format!("{o:.2}")),
                r.error.interior,
                r.error.coverage_differences
            );
        }
        let _ = writeln!(s, "\nPareto front (by time): {}\n", names.join(", "));
        let _ = writeln!(
            s,
            "![time against RMSE](speed-vs-error-{size}-{alpha}.png)\n"
        );
        for target in [1e-2, 1e-3, 1e-4] {
            let best = rows
                .iter()
                .filter(|r| r.size == *size && r.alpha == *alpha && r.error.rmse <= target)
                .min_by(|a, b| a.ms.total_cmp(&b.ms));
            let _ = writeln!(
                s,
                "- fastest with RMSE <= {target:.0e}: {}",
                best.map_or("none in this sweep".to_string(), |r| format!(
                    "{} ({:.2} ms, RMSE {:.2e})",
                    r.name(),
                    r.ms,
                    r.error.rmse
                ))
            );
        }
        let _ = writeln!(s);
    }
    let _ = writeln!(
        s,
        "## Hard cases ({0}x{0}, Blinn-Phong; the sphere N_lat 32, the plane two triangles)\n",
        sweep.sizes[0]
    );
    let _ = writeln!(s, "Each program against the f64 robust model of the same mesh, interpolated as the program does (per vertex or per fragment): `tolerance` is the largest error as a fraction of the GPU-against-f64 tolerance of docs/numerics.md section 2 (above 1 fails); `with raster` adds to that tolerance, per pixel, how far the reference colour moves when the barycentric weights move by the rasterizer's precision (vertex positions snapped to 1/256 pixel): interpolating across a step (the specular switch at shininess 0, where the specular term jumps from 0 to ks at the terminator) or across a sliver triangle (the flattened sphere's rim) is ill-conditioned in the weights, and an error within `with raster` <= 1 is the rasterizer's, not the lighting's; excluded pixels are at triangle edges, ill-conditioned (|n.l| < 1e-4, 1 + l.v < 1e-4, within 1 % of a spot's edge in 1 - cos) or in the silhouette band. Then against the exact image (the sphere or the plane ray-cast in f64; none for the scaled sphere, an ellipsoid), on the interior mask and with nothing excluded: there the per-vertex programs' tessellation error shows, and the ill-conditioned pixels count.\n");
    let _ = writeln!(
        s,
        "| case | program | max error | tolerance | with raster | compared | excluded | NaN/Inf pixels | RMSE, exact | max, exact |"
    );
    let _ = writeln!(s, "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|");
    for h in hard {
        let (rmse, max) = h.exact.map_or(("-".to_string(), "-".to_string()), |e| {
            (format!("{:.2e}", e.rmse), format!("{:.2e}", e.max))
        });
        let _ = writeln!(
            s,
            "| {} | {} | {:.2e} | {:.2} | {:.2} | {} | {} | {} | {rmse} | {max} |",
            h.case,
            h.program,
            h.max_error,
            h.worst,
            h.worst_raster,
            h.compared,
            h.excluded,
            h.non_finite
        );
    }
    let _ = writeln!(s);
    let _ = writeln!(s, "## Images\n");
    let _ = writeln!(s, "`truth.png` is the ground truth of the Phong model at the first resolution (alpha 100); `VARIANT-N.png` the render and `VARIANT-N-error.png` its error against the exact image of its own model, |GPU - truth| per channel scaled so 0.05 is white, for N_lat 8 and 32.\n");
    let _ = writeln!(s, "| | N_lat 8 | error | N_lat 32 | error |");
    let _ = writeln!(s, "|---|---|---|---|---|");
    let _ = writeln!(s, "| ground truth (Phong) | ![truth](truth.png) | | | |");
    for (lighting, ..) in LIGHTING {
        let _ = writeln!(
            s,
            "| {lighting} | ![{lighting} 8]({lighting}-8.png) | ![{lighting} 8 error]({lighting}-8-error.png) | ![{lighting} 32]({lighting}-32.png) | ![{lighting} 32 error]({lighting}-32-error.png) |"
        );
    }
    s
}

fn to_json(
    rows: &[Row],
    hard: &[HardRow],
    adapter: &str,
    clock: Clock,
    command: &str,
) -> serde_json::Value {
    json!({
        "hard_cases": hard.iter().map(|h| json!({
            "case": h.case,
            "program": h.program,
            "max_error": h.max_error,
            "tolerance_fraction": h.worst,
            "tolerance_fraction_with_raster": h.worst_raster,
            "compared": h.compared,
            "excluded": h.excluded,
            "non_finite": h.non_finite,
            "exact": h.exact.map(|e| json!({
                "rmse": e.rmse,
                "max": e.max,
                "interior": e.interior,
                "coverage_differences": e.coverage_differences,
            })),
        })).collect::<Vec<_>>(),
        "adapter": adapter,
        "command": command,
        "date": utc_date(),
        "target_format": "Rgba32Float",
        "time": format!("median ms per frame after a warm-up frame, no read back, by {clock}"),
        "rows": rows.iter().map(|r| json!({
            "size": r.size,
            "alpha": r.alpha,
            "variant": r.lighting,
            "n_lat": r.n_lat,
            "vertices": r.vertices,
            "triangles": r.triangles,
            "ms": r.ms,
            "rmse": r.error.rmse,
            "max": r.error.max,
            "psnr_srgb": if r.error.psnr_srgb.is_finite() { json!(r.error.psnr_srgb) } else { json!(null) },
            "order": r.order,
            "interior": r.error.interior,
            "coverage_differences": r.error.coverage_differences,
        })).collect::<Vec<_>>(),
    })
}

fn srgb8(c: f64) -> u8 {
    (glint_lighting::srgb_encode(c.clamp(0.0, 1.0)) * 255.0).round() as u8
}

fn save(img: &image::RgbaImage, path: &Path) -> Result<(), ReportError> {
    img.save(path)
        .map_err(|e| err(format!("{}: {e}", path.display())))
}

fn write_truth(
    out_dir: &Path,
    truth: &[Option<([f64; 3], f64)>],
    size: u32,
) -> Result<(), ReportError> {
    let mut img = image::RgbaImage::new(size, size);
    for (i, t) in truth.iter().enumerate() {
        let p = t.map_or([0, 0, 0, 255], |(c, _)| {
            [srgb8(c[0]), srgb8(c[1]), srgb8(c[2]), 255]
        });
        img.put_pixel(i as u32 % size, i as u32 / size, image::Rgba(p));
    }
    save(&img, &out_dir.join("truth.png"))
}

fn write_images(
    out_dir: &Path,
    lighting: &str,
    n_lat: u32,
    frame: &Frame,
    truth: &[Option<([f64; 3], f64)>],
) -> Result<(), ReportError> {
    let (w, h) = (frame.width, frame.height);
    let mut render = image::RgbaImage::new(w, h);
    let mut heat = image::RgbaImage::new(w, h);
    for (i, p) in frame.pixels.iter().enumerate() {
        let (x, y) = (i as u32 % w, i as u32 / w);
        render.put_pixel(
            x,
            y,
            image::Rgba([
                srgb8(p[0] as f64),
                srgb8(p[1] as f64),
                srgb8(p[2] as f64),
                255,
            ]),
        );
        let e = match truth[i] {
            Some((c, _)) if p[3] > 0.5 => {
                let e = |k: usize| ((p[k] as f64 - c[k]).abs() / 0.05).min(1.0);
                [e(0), e(1), e(2)].map(|v| (v * 255.0).round() as u8)
            }
            // One side covers the pixel and the other does not: marked blue.
            Some(_) => [0, 0, 255],
            None if p[3] > 0.5 => [0, 0, 255],
            None => [0, 0, 0],
        };
        heat.put_pixel(x, y, image::Rgba([e[0], e[1], e[2], 255]));
    }
    save(&render, &out_dir.join(format!("{lighting}-{n_lat}.png")))?;
    save(
        &heat,
        &out_dir.join(format!("{lighting}-{n_lat}-error.png")),
    )
}

/// Today's date, UTC, as YYYY-MM-DD.
fn utc_date() -> String {
    civil_date(
        std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map_or(0, |d| d.as_secs()),
    )
}

/// Seconds since the Unix epoch as a UTC YYYY-MM-DD (the civil-from-days algorithm).
fn civil_date(secs: u64) -> String {
    let z = (secs / 86_400) as i64 + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z - era * 146_097;
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = doy - (153 * mp + 2) / 5 + 1;
    let m = if mp < 10 { mp + 3 } else { mp - 9 };
    let y = yoe + era * 400 + i64::from(m <= 2);
    format!("{y:04}-{m:02}-{d:02}")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pareto_front_drops_dominated_variants() {
        let row = |lighting, ms, rmse| Row {
            size: 64,
            alpha: 100.0,
            lighting,
            n_lat: 8,
            vertices: 0,
            triangles: 0,
            ms,
            error: ImageError {
                rmse,
                ..ImageError::default()
            },
            order: None,
        };
        let rows = [row("a", 1.0, 0.1), row("b", 2.0, 0.2), row("c", 3.0, 0.01)];
        let sweep = Sweep {
            sizes: &[64],
            n_lats: &[8],
            alphas: &[100.0],
            frames: 1,
        };
        let f = fronts(&rows, &sweep);
        assert_eq!(f[0].2, ["a 8", "c 8"]);
    }

    #[test]
    fn civil_dates_match_date_u() {
        // Checked with `date -u -d @SECS +%F`.
        assert_eq!(civil_date(0), "1970-01-01");
        assert_eq!(civil_date(951_782_400), "2000-02-29");
        assert_eq!(civil_date(1_796_947_200), "2026-12-11");
    }
}
