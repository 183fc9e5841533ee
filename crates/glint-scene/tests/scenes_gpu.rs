//! Every bundled scene, and the hard ones, rendered on the GPU into Rgba32Float and compared
//! with the f64 reference of the same scene: per vertex and per fragment, Phong and
//! Blinn-Phong, a spotlight, a directional light on a non-uniformly scaled sphere, several
//! lights, diffuse and specular maps (bilinear, sRGB), and depth.

#![allow(clippy::print_stderr)]

use std::path::{Path, PathBuf};

use glint_runtime::Gpu;
use glint_scene::reference::{compare, reference};
use glint_scene::scene::{render_scene, Scene};

mod support {
    /// An adapter, Vulkan first, then GL (the harness runs these tests only where one exists).
    pub fn gpu() -> glint_runtime::Gpu {
        glint_runtime::Gpu::new(wgpu::Backends::VULKAN | wgpu::Backends::GL)
            .expect("the harness found an adapter")
    }

    /// The floating-point format the comparisons read back.
    pub fn float_format(gpu: &glint_runtime::Gpu) -> wgpu::TextureFormat {
        gpu.float_format()
            .expect("the adapter renders Rgba32Float or Rgba16Float")
    }
}

fn scenes_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../scenes")
}

fn check(gpu: &Gpu, mut scene: Scene, name: &str, min_compared: usize) {
    // Alpha 0 where nothing is drawn, so coverage can be read back.
    scene.output.background = [0.0; 4];
    let r = render_scene(gpu, &scene, support::float_format(gpu)).expect("renders");
    let want = reference(&scene).expect("reference");
    let c = compare(&r.frame, &want);
    eprintln!("{name} ({}): {c}", r.variant);
    assert!(
        c.compared >= min_compared,
        "{name}: only {} pixels compared",
        c.compared
    );
    assert!(
        c.coverage * 50 < c.compared,
        "{name}: {} coverage differences",
        c.coverage
    );
    assert!(c.failures.is_empty(), "{name}:\n{}", c.failures.join("\n"));
}

fn bundled_scenes_match_the_f64_reference() {
    let gpu = support::gpu();
    eprintln!("adapter: {}", gpu.describe());
    for name in [
        "lecture",
        "per_fragment",
        "spotlight",
        "directional",
        "polygon",
        "two_lights",
        "textured",
    ] {
        let scene =
            Scene::from_file(&scenes_dir().join(format!("{name}.toml"))).expect("valid scene");
        check(&gpu, scene, name, 10_000);
    }
}

fn scene(text: &str) -> Scene {
    Scene::from_str(text, Path::new("inline.toml")).expect("valid scene")
}

const LIGHT: &str = r#"
[light]
ambient = [0.1, 0.1, 0.1, 1.0]
diffuse = [0.8, 0.8, 0.8, 1.0]
specular = [0.6, 0.6, 0.6, 1.0]
position = [2.0, 3.0, 4.0, 1.0]

[materials.m]
ambient = [1.0, 1.0, 1.0, 1.0]
diffuse = [0.9, 0.5, 0.2, 1.0]
specular = [1.0, 1.0, 1.0, 1.0]
shininess = 60.0
"#;

fn every_variant_matches_the_reference() {
    let gpu = support::gpu();
    for frequency in ["vertex", "fragment"] {
        for model in ["phong", "blinn-phong"] {
            for spot in [false, true] {
                let spot = if spot {
                    "spot = { direction = [-0.4, -0.6, -0.8], cutoff = 25.0, exponent = 2.0 }"
                } else {
                    ""
                };
                let text = format!(
                    "[camera]\neye = [0.0, 0.3, 3.2]\nat = [0.0, 0.0, 0.0]\n{}\n{spot}\n[[objects]]\nmesh = \"uv-sphere\"\nsegments = [40, 60]\nmaterial = \"m\"\n[shading]\nfrequency = \"{frequency}\"\nmodel = \"{model}\"\n[output]\nwidth = 128\nheight = 128\n",
                    LIGHT.replace("position = [2.0, 3.0, 4.0, 1.0]", &format!("position = [2.0, 3.0, 4.0, 1.0]\n{spot}")),
                );
                let text = text.replacen(&format!("\n{spot}\n[[objects]]"), "\n[[objects]]", 1);
                check(
                    &gpu,
                    scene(&text),
                    &format!(
                        "{frequency} {model} {}",
                        if spot.is_empty() { "" } else { "spot" }
                    ),
                    3_000,
                );
            }
        }
    }
}

/// Three lights (a point light, a directional light, and a third that is a spotlight when
/// `spot`) and a material with maps when `textured`.
fn lights_and_maps(frequency: &str, model: &str, spot: bool, textured: bool) -> Scene {
    let cone = if spot {
        "spot = { direction = [-0.3, -1.0, -0.2], cutoff = 35.0, exponent = 3.0 }"
    } else {
        ""
    };
    let maps = if textured {
        "diffuse_map = \"maps/wood_diffuse.png\"\nspecular_map = \"maps/wood_specular.png\""
    } else {
        ""
    };
    let text = format!(
        "[camera]\neye = [0.0, 0.6, 3.2]\nat = [0.0, 0.0, 0.0]\n\
         [[lights]]\nambient = [0.1, 0.1, 0.1, 1.0]\ndiffuse = [0.7, 0.6, 0.5, 1.0]\nspecular = [0.6, 0.6, 0.6, 1.0]\nposition = [2.0, 3.0, 4.0, 1.0]\n\
         [[lights]]\nambient = [0.0, 0.02, 0.04, 1.0]\ndiffuse = [0.2, 0.3, 0.5, 1.0]\nspecular = [0.3, 0.3, 0.5, 1.0]\nposition = [-1.0, 0.2, 0.4, 0.0]\n\
         [[lights]]\nambient = [0.0, 0.0, 0.0, 1.0]\ndiffuse = [0.5, 0.5, 0.3, 1.0]\nspecular = [0.5, 0.5, 0.4, 1.0]\nposition = [0.5, 3.0, 0.5, 1.0]\n{cone}\n\
         [materials.m]\nambient = [1.0, 1.0, 1.0, 1.0]\ndiffuse = [0.9, 0.8, 0.7, 1.0]\nspecular = [1.0, 1.0, 1.0, 1.0]\nshininess = 30.0\n{maps}\n\
         [[objects]]\nmesh = \"uv-sphere\"\nsegments = [40, 60]\nrotate = [0.0, 1.0, 0.0, 20.0]\nmaterial = \"m\"\n\
         [shading]\nfrequency = \"{frequency}\"\nmodel = \"{model}\"\n[output]\nwidth = 128\nheight = 128\n"
    );
    Scene::from_str(&text, &scenes_dir().join("inline.toml")).expect("valid scene")
}

fn several_lights_and_maps_in_every_variant_match_the_reference() {
    let gpu = support::gpu();
    for frequency in ["vertex", "fragment"] {
        for model in ["phong", "blinn-phong"] {
            for spot in [false, true] {
                for textured in [false, true] {
                    if textured && frequency == "vertex" {
                        continue;
                    }
                    let s = lights_and_maps(frequency, model, spot, textured);
                    let v = s.variant();
                    assert!(v.lights && v.spot == spot && v.textured == textured);
                    check(
                        &gpu,
                        s,
                        &format!("3 lights, {frequency} {model} spot {spot} maps {textured}"),
                        3_000,
                    );
                }
            }
        }
    }
}

fn one_light_with_maps_matches_the_reference() {
    // The textured variants without light arrays: the [light] form, with and without a cone;
    // the specular map read as sRGB here (data elsewhere).
    let gpu = support::gpu();
    for spot in [
        "",
        "spot = { direction = [-0.4, -0.6, -0.8], cutoff = 25.0, exponent = 2.0 }",
    ] {
        let text = format!(
            "[camera]\neye = [0.0, 0.3, 3.2]\nat = [0.0, 0.0, 0.0]\n{}\ndiffuse_map = \"maps/tiles_diffuse.png\"\nspecular_map = \"maps/wood_specular.png\"\nspecular_map_srgb = true\n[[objects]]\nmesh = \"cube\"\nrotate = [1.0, 1.0, 0.0, 35.0]\nmaterial = \"m\"\n[shading]\nfrequency = \"fragment\"\n[output]\nwidth = 128\nheight = 128\n",
            LIGHT.replace("position = [2.0, 3.0, 4.0, 1.0]", &format!("position = [2.0, 3.0, 4.0, 1.0]\n{spot}")),
        );
        let s = Scene::from_str(&text, &scenes_dir().join("inline.toml")).expect("valid scene");
        assert!(s.variant().textured && !s.variant().lights);
        check(&gpu, s, &format!("one light, maps, {spot}"), 3_000);
    }
}

fn faceted_scenes_and_the_lecture_and_robust_programs_match_the_reference() {
    let gpu = support::gpu();
    for shading in [
        "faceted = true",
        "frequency = \"fragment\"\nfaceted = true",
        "program = \"lecture\"",
        "program = \"robust\"",
    ] {
        let text = format!(
            "[camera]\neye = [0.0, 0.3, 3.2]\nat = [0.0, 0.0, 0.0]\n{LIGHT}\n[[objects]]\nmesh = \"uv-sphere\"\nsegments = [24, 36]\nmaterial = \"m\"\n[shading]\n{shading}\n[output]\nwidth = 128\nheight = 128\n"
        );
        check(&gpu, scene(&text), shading, 3_000);
    }
}

fn the_near_object_hides_the_far_one() {
    // Two spheres overlapping on screen, GL-style projection: depth works only if the vertex
    // shader's clip-space remap does.
    let gpu = support::gpu();
    let text = format!(
        "[camera]\neye = [0.0, 0.0, 5.0]\nat = [0.0, 0.0, 0.0]\n{LIGHT}\n[[objects]]\nmesh = \"uv-sphere\"\ntranslate = [0.4, 0.0, -1.5]\nmaterial = \"m\"\n[[objects]]\nmesh = \"icosphere\"\nsegments = [4]\nscale = [0.6, 0.6, 0.6]\ntranslate = [-0.3, 0.0, 0.5]\nmaterial = \"m\"\n[output]\nwidth = 160\nheight = 120\n"
    );
    check(&gpu, scene(&text), "depth", 1_500);
}

fn per_fragment_lighting_converges_to_the_exact_sphere() {
    // Against the ray-cast ground truth the per-fragment error falls like h^2: halving the
    // triangles' size quarters it.
    let gpu = support::gpu();
    let format = support::float_format(&gpu);
    // Halves (Rgba16Float, where the adapter cannot render Rgba32Float) resolve about 2^-11 of
    // a value: N_lat 64's error (3e-4 in f32) is at that floor, so the order is measured
    // where the error lies above it.
    let levels: &[u32] = if format == wgpu::TextureFormat::Rgba32Float {
        &[8, 16, 32, 64]
    } else {
        &[8, 16, 32]
    };
    let mut errors = Vec::new();
    for &n_lat in levels {
        let text = format!(
            "[camera]\neye = [0.0, 0.3, 3.2]\nat = [0.0, 0.0, 0.0]\n{LIGHT}\n[[objects]]\nmesh = \"uv-sphere\"\nsegments = [{n_lat}, {}]\nmaterial = \"m\"\n[shading]\nfrequency = \"fragment\"\n[output]\nwidth = 200\nheight = 200\nbackground = [0.0, 0.0, 0.0, 0.0]\n",
            2 * n_lat
        );
        let s = scene(&text);
        let r = render_scene(&gpu, &s, format).expect("renders");
        let e = glint_scene::reference::image_error(
            &r.frame,
            &glint_scene::reference::ground_truth(&s).expect("a sphere has an exact form"),
        );
        eprintln!(
            "N_lat {n_lat}: RMSE {:.3e}, max {:.3e}, PSNR {:.1} dB over {} interior pixels",
            e.rmse, e.max, e.psnr_srgb, e.interior
        );
        assert!(e.interior > 10_000);
        errors.push(e.rmse);
    }
    for w in errors.windows(2) {
        let order = (w[0] / w[1]).log2();
        assert!(
            order > 1.5,
            "observed order {order:.2} between tessellations: {errors:?}"
        );
    }
}

/// An 8x8 floor lit by a spotlight `height` above the point (0.3, 0, -0.5), per fragment.
fn spot_on_a_plane(cutoff: f64, height: f64) -> Scene {
    let text = format!(
        "[camera]\neye = [0.0, 3.0, 6.0]\nat = [0.0, 0.0, -1.0]\n[light]\nambient = [0.2, 0.2, 0.2, 1.0]\ndiffuse = [1.0, 1.0, 1.0, 1.0]\nspecular = [1.0, 1.0, 1.0, 1.0]\nposition = [{}, {height}, -0.5, 1.0]\nspot = {{ direction = [{}, {}, 0.0], cutoff = {cutoff}, exponent = 2.0 }}\n[materials.m]\nambient = [1.0, 0.0, 1.0, 1.0]\ndiffuse = [1.0, 0.8, 0.0, 1.0]\nspecular = [1.0, 1.0, 1.0, 1.0]\nshininess = 100.0\n[[objects]]\nmesh = \"polygon\"\npoints = [[-4.0, 0.0, -4.0], [-4.0, 0.0, 4.0], [4.0, 0.0, 4.0], [4.0, 0.0, -4.0]]\nmaterial = \"m\"\n[shading]\nfrequency = \"fragment\"\n[output]\nwidth = 160\nheight = 160\nbackground = [0.0, 0.0, 0.0, 0.0]\n",
        0.3 + 0.2 * height,
        -0.2 * height,
        -height
    );
    scene(&text)
}

fn a_spotlight_of_a_hundredth_of_a_degree_lights_the_exact_plane() {
    // cos(0.01 degrees) = 1 - 1.5e-8 is 1.0 in f32: a shader that compares cosines draws an
    // empty cone. glint's compares 1 - cos without cancellation, and its cone on the plane
    // covers the pixels the exact (ray-cast) plane does.
    let gpu = support::gpu();
    for (cutoff, height) in [(20.0, 4.0), (0.01, 2000.0)] {
        let s = spot_on_a_plane(cutoff, height);
        let r = render_scene(&gpu, &s, support::float_format(&gpu)).expect("renders");
        let truth = glint_scene::reference::ground_truth(&s).expect("a plane has an exact form");
        // Lit: well above the ambient term (0.2, 0, 0.2).
        let lit = |c: [f64; 3]| c[1] > 0.1;
        let lit_truth = truth.iter().flatten().filter(|(c, _)| lit(*c)).count();
        let lit_gpu = r
            .frame
            .pixels
            .iter()
            .filter(|p| lit([p[0] as f64, p[1] as f64, p[2] as f64]))
            .count();
        let e = glint_scene::reference::image_error(&r.frame, &truth);
        eprintln!(
            "cutoff {cutoff} degrees: {lit_truth} pixels lit exactly, {lit_gpu} on the GPU; RMSE {:.2e}, max {:.2e}",
            e.rmse, e.max
        );
        assert!(lit_truth > 20, "the cone covers only {lit_truth} pixels");
        assert!(
            lit_gpu.abs_diff(lit_truth) * 20 <= lit_truth,
            "{lit_gpu} pixels lit on the GPU, {lit_truth} exactly"
        );
        assert!(e.interior > 10_000);
        assert!(
            e.max < 1e-2,
            "max error {:.3e} against the exact plane",
            e.max
        );
        check(&gpu, s, "spot on a plane", 10_000);
    }
}

glint_testkit::harness! {
    #[needs(glint_testkit::GPU)] bundled_scenes_match_the_f64_reference,
    #[needs(glint_testkit::GPU)] every_variant_matches_the_reference,
    #[needs(glint_testkit::GPU)] several_lights_and_maps_in_every_variant_match_the_reference,
    #[needs(glint_testkit::GPU)] one_light_with_maps_matches_the_reference,
    #[needs(glint_testkit::GPU)] faceted_scenes_and_the_lecture_and_robust_programs_match_the_reference,
    #[needs(glint_testkit::GPU)] the_near_object_hides_the_far_one,
    #[needs(glint_testkit::GPU)] per_fragment_lighting_converges_to_the_exact_sphere,
    #[needs(glint_testkit::GPU)] a_spotlight_of_a_hundredth_of_a_degree_lights_the_exact_plane,
}
