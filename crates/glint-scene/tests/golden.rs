//! Golden PNGs of the bundled scenes (sRGB, 8 bits): each render is compared with
//! `scenes/golden/NAME.png` by a metric and a threshold (no channel off by more than 3/255,
//! at most 0.5 % of pixels off by more than 1/255). On a mismatch `NAME-actual.png` and
//! `NAME-diff.png` are written beside the golden; a missing golden is a failure
//! (`GLINT_BLESS=1` writes it, to be reviewed).

#![allow(clippy::print_stderr)]

use std::path::PathBuf;

use glint_runtime::{Frame, Gpu};
use glint_scene::scene::{render_scene, save_png, Scene};

fn load(path: &std::path::Path) -> Option<image::RgbaImage> {
    image::open(path).ok().map(|i| i.to_rgba8())
}

fn bundled_scenes_match_their_golden_images() {
    let gpu = Gpu::new(wgpu::Backends::VULKAN | wgpu::Backends::GL)
        .expect("the harness found an adapter");
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../scenes");
    let bless = std::env::var("GLINT_BLESS").is_ok_and(|v| v == "1");
    let mut failures = Vec::new();
    for name in [
        "lecture",
        "per_fragment",
        "spotlight",
        "directional",
        "polygon",
        "two_lights",
        "textured",
    ] {
        let scene = Scene::from_file(&dir.join(format!("{name}.toml"))).expect("valid scene");
        let r = render_scene(&gpu, &scene, wgpu::TextureFormat::Rgba8UnormSrgb).expect("renders");
        let golden = dir.join("golden").join(format!("{name}.png"));
        if bless {
            save_png(&r.frame, &golden).expect("write golden");
            continue;
        }
        let Some(want) = load(&golden) else {
            failures.push(format!(
                "{name}: no golden at {} (run with GLINT_BLESS=1 and review it)",
                golden.display()
            ));
            continue;
        };
        let actual = to_image(&r.frame);
        let (worst, off) = metric(&actual, &want);
        let total = (actual.width() * actual.height()) as usize;
        eprintln!("{name}: worst channel difference {worst}/255, {off} of {total} pixels off by more than 1/255");
        if actual.dimensions() != want.dimensions() || worst > 3 || off * 200 > total {
            let _ = actual.save(golden.with_file_name(format!("{name}-actual.png")));
            let _ =
                diff_image(&actual, &want).save(golden.with_file_name(format!("{name}-diff.png")));
            failures.push(format!("{name}: differs from its golden (worst {worst}/255, {off} pixels); see {name}-actual.png and {name}-diff.png"));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

fn to_image(f: &Frame) -> image::RgbaImage {
    image::RgbaImage::from_fn(f.width, f.height, |x, y| {
        image::Rgba(
            f.at(x, y)
                .map(|c| (c.clamp(0.0, 1.0) * 255.0).round() as u8),
        )
    })
}

/// The largest channel difference and how many pixels differ by more than 1.
fn metric(a: &image::RgbaImage, b: &image::RgbaImage) -> (u8, usize) {
    if a.dimensions() != b.dimensions() {
        return (255, usize::MAX / 400);
    }
    let mut worst = 0;
    let mut off = 0;
    for (p, q) in a.pixels().zip(b.pixels()) {
        let d = (0..4).map(|k| p[k].abs_diff(q[k])).max().unwrap_or(0);
        worst = worst.max(d);
        if d > 1 {
            off += 1;
        }
    }
    (worst, off)
}

fn diff_image(a: &image::RgbaImage, b: &image::RgbaImage) -> image::RgbaImage {
    image::RgbaImage::from_fn(a.width(), a.height(), |x, y| {
        let (p, q) = (
            a.get_pixel(x, y),
            b.get_pixel(x.min(b.width() - 1), y.min(b.height() - 1)),
        );
        let d = (0..3).map(|k| p[k].abs_diff(q[k])).max().unwrap_or(0);
        image::Rgba([d.saturating_mul(32), 0, 0, 255])
    })
}

glint_testkit::harness! {
    #[needs(glint_testkit::GPU)] bundled_scenes_match_their_golden_images,
}
