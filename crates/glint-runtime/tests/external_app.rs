//! `examples/lit-app`, an application outside the workspace (glint-build as its build
//! dependency by path), built and run as a user would: it draws a textured quad lit by two
//! point lights from the generated items alone. Every pixel is checked against the f64 value
//! of its GLSL (the texture sampled as `Texels::sample` models the GPU's sampler, with its
//! allowance); then an edit of the file its fragment shader includes reaches the app's frame.

#![allow(clippy::print_stderr)]

use std::path::PathBuf;

use glint_runtime::Texels;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .canonicalize()
        .expect("the workspace root")
}

/// What the app printed: its inputs and its frame.
struct Output {
    texels: Texels,
    lights: Vec<([f64; 3], [f64; 3])>,
    ambient: [f64; 3],
    /// `(x, y, rgb)`.
    pixels: Vec<(u32, u32, [f64; 3])>,
    float: bool,
}

fn parse(stdout: &str) -> Output {
    let mut out = Output {
        texels: Texels::solid([0; 4]),
        lights: Vec::new(),
        ambient: [0.0; 3],
        pixels: Vec::new(),
        float: false,
    };
    let nums =
        |s: &str| -> Vec<f64> { s.split(' ').map(|v| v.parse().expect("a number")).collect() };
    for line in stdout.lines() {
        let (head, rest) = line.split_once(' ').expect("a line of words");
        match head {
            "format" => out.float = rest == "Rgba32Float",
            "texels" => {
                let v = nums(rest);
                out.texels = Texels {
                    width: v[0] as u32,
                    height: v[1] as u32,
                    rgba: v[2..].iter().map(|b| *b as u8).collect(),
                };
            }
            "light" => {
                let v = nums(rest);
                out.lights.push(([v[0], v[1], v[2]], [v[3], v[4], v[5]]));
            }
            "ambient" => {
                let v = nums(rest);
                out.ambient = [v[0], v[1], v[2]];
            }
            _ => {
                let v = nums(line);
                out.pixels
                    .push((v[0] as u32, v[1] as u32, [v[2], v[3], v[4]]));
            }
        }
    }
    out
}

/// `lit.frag` in f64 at a pixel centre of the 64x64 frame, scaled by `diffuse` (what the
/// edited include multiplies Lambert by), and the tolerance per channel.
fn expected(o: &Output, x: u32, y: u32, diffuse: f64) -> ([f64; 3], [f64; 3]) {
    let (px, py) = (
        (f64::from(x) + 0.5) / 32.0 - 1.0,
        1.0 - (f64::from(y) + 0.5) / 32.0,
    );
    let uv = [(px + 1.0) / 2.0, (1.0 - py) / 2.0];
    let (base, allowance) = o.texels.sample(uv, false);
    let mut color = [0.0; 3];
    let mut factor = o.ambient;
    for (pos, col) in &o.lights {
        let d = [pos[0] - px, pos[1] - py, pos[2]];
        let lambert = (d[2] / (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt()).max(0.0) * diffuse;
        for c in 0..3 {
            factor[c] += lambert * col[c];
        }
    }
    let mut tol = [0.0; 3];
    for c in 0..3 {
        color[c] = factor[c] * base[c];
        // f32 arithmetic and interpolation, the sampler's allowance, and the 8-bit target's
        // rounding where the adapter cannot render Rgba32Float.
        tol[c] = 2e-5
            + 1e-5 * color[c]
            + allowance[c] * factor[c]
            + if o.float { 0.0 } else { 0.5 / 255.0 };
    }
    (color, tol)
}

fn check(o: &Output, diffuse: f64) -> f64 {
    assert_eq!(o.pixels.len(), 64 * 64, "every pixel printed");
    assert_eq!(o.lights.len(), 2);
    let mut worst = 0.0f64;
    let mut failures = Vec::new();
    for &(x, y, got) in &o.pixels {
        let (want, tol) = expected(o, x, y, diffuse);
        for c in 0..3 {
            let err = (got[c] - want[c]).abs();
            worst = worst.max(err / tol[c]);
            if err > tol[c] && failures.len() < 10 {
                failures.push(format!(
                    "pixel ({x}, {y}) channel {c}: GPU {}, f64 {}, tolerance {}",
                    got[c], want[c], tol[c]
                ));
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    worst
}

fn an_app_outside_the_workspace_draws_a_textured_two_light_quad_from_the_generated_items() {
    let root = root();
    let app = glint_testkit::example_app(&root, "lit-app");
    let run = || parse(&glint_testkit::run_app(&app, &root.join("target/app-test")));
    let first = run();
    let worst = check(&first, 1.0);
    eprintln!("the app's frame: worst error {worst:.3} of the tolerance");
    let common = app.join("glsl/common.glsl");
    let text = std::fs::read_to_string(&common).expect("include");
    std::fs::write(&common, text.replace("return max(", "return 0.5 * max(")).expect("edit");
    let second = run();
    let worst = check(&second, 0.5);
    eprintln!("after the edit of common.glsl: worst error {worst:.3} of the tolerance");
    let _ = std::fs::remove_dir_all(&app);
}

glint_testkit::harness! {
    #[needs(glint_testkit::GPU)] an_app_outside_the_workspace_draws_a_textured_two_light_quad_from_the_generated_items,
}
