//! glint's test harness for tests that need something Rust does not provide: an external
//! validator on `PATH` (glslangValidator, spirv-val, spirv-dis, naga, tint) or a wgpu
//! adapter.
//!
//! A test file sets `harness = false` and ends with [`harness!`], which lists its tests and
//! what each needs. Where a need is missing, the test is reported as *ignored* in the summary
//! (`test result: ok. 5 passed; 0 failed; 2 ignored`), and the reason is printed once before
//! the tests run; it never passes without running. With `CI=true` (the one variable that
//! decides it; `.ci/run` sets it) a missing need fails the test instead.
//!
//! ```no_run
//! fn every_output_validates() { /* uses spirv-val */ }
//! fn the_gpu_draws() { /* uses an adapter */ }
//! glint_testkit::harness! {
//!     #[needs(glint_testkit::tool("spirv-val"))] every_output_validates,
//!     #[needs(glint_testkit::GPU)] the_gpu_draws,
//! }
//! ```

#![allow(clippy::print_stderr)] // the harness says why it ignores a test

use std::path::PathBuf;
use std::sync::OnceLock;

/// Whether a missing tool or adapter fails the tests that need it: `CI=true` (or `1`).
pub fn required() -> bool {
    std::env::var("CI").is_ok_and(|v| v == "true" || v == "1")
}

/// Something a test needs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Need {
    /// An executable on `PATH`.
    Tool(&'static str),
    /// A wgpu adapter on Vulkan or GL.
    Gpu,
    /// A wgpu adapter on GL (llvmpipe), for what must also work without Vulkan.
    Gl,
    /// A wgpu adapter with immediate data (push constants): `wgpu::Features::IMMEDIATES`.
    Immediates,
}

/// A wgpu adapter on Vulkan (lavapipe, or a real GPU) or GL (llvmpipe).
pub const GPU: Need = Need::Gpu;

/// A wgpu adapter on GL (llvmpipe, or a real GPU's GL driver).
pub const GL: Need = Need::Gl;

/// A wgpu adapter with immediate data (push constants), as lavapipe and Vulkan GPUs have.
pub const IMMEDIATES: Need = Need::Immediates;

/// An executable on `PATH`.
pub const fn tool(name: &'static str) -> Need {
    Need::Tool(name)
}

/// Where `name` is on `PATH`.
pub fn tool_path(name: &str) -> Option<PathBuf> {
    let path = std::env::var_os("PATH")?;
    std::env::split_paths(&path)
        .map(|d| d.join(name))
        .find(|p| p.is_file())
}

/// The Debian package that brings a tool, for the message.
fn package_of(tool: &str) -> &'static str {
    match tool {
        "glslangValidator" => "glslang-tools",
        "spirv-val" | "spirv-dis" => "spirv-tools",
        "spirv-cross" => "spirv-cross",
        "chromium" => "chromium",
        "nvim" => "neovim",
        _ => "its package",
    }
}

/// Why no adapter of `backends` can be had, or `None` when one can.
fn adapter_missing(backends: wgpu::Backends) -> Option<String> {
    let instance = wgpu::Instance::new(wgpu::InstanceDescriptor {
        backends,
        ..wgpu::InstanceDescriptor::new_without_display_handle_from_env()
    });
    match pollster::block_on(instance.request_adapter(&Default::default())) {
        Ok(_) => None,
        Err(e) => Some(format!(
            "no wgpu adapter on {backends:?} ({e}); install libvulkan1 mesa-vulkan-drivers (lavapipe) or libegl1 libegl-mesa0 libgl1-mesa-dri (llvmpipe)"
        )),
    }
}

/// [`adapter_missing`] for Vulkan or GL, and for GL alone, each probed once per test binary.
fn gpu_missing(gl_only: bool) -> Option<String> {
    static ANY: OnceLock<Option<String>> = OnceLock::new();
    static GL: OnceLock<Option<String>> = OnceLock::new();
    if gl_only {
        GL.get_or_init(|| adapter_missing(wgpu::Backends::GL))
            .clone()
    } else {
        ANY.get_or_init(|| adapter_missing(wgpu::Backends::VULKAN | wgpu::Backends::GL))
            .clone()
    }
}

/// Why the first Vulkan or GL adapter has no immediates, or `None` when it has them.
fn immediates_missing() -> Option<String> {
    static MISSING: OnceLock<Option<String>> = OnceLock::new();
    MISSING
        .get_or_init(|| {
            let instance = wgpu::Instance::new(wgpu::InstanceDescriptor {
                backends: wgpu::Backends::VULKAN | wgpu::Backends::GL,
                ..wgpu::InstanceDescriptor::new_without_display_handle_from_env()
            });
            let adapter =
                pollster::block_on(instance.request_adapter(&Default::default())).ok()?;
            (!adapter.features().contains(wgpu::Features::IMMEDIATES)).then(|| {
                format!(
                    "the adapter ({}) has no immediate data (wgpu::Features::IMMEDIATES, push constants)",
                    adapter.get_info().name
                )
            })
        })
        .clone()
}

impl Need {
    /// Why this need is not met here, or `None`.
    pub fn missing(self) -> Option<String> {
        match self {
            Need::Tool(t) => tool_path(t)
                .is_none()
                .then(|| format!("{t} is not on PATH (install {})", package_of(t))),
            Need::Gpu => gpu_missing(false),
            Need::Gl => gpu_missing(true),
            Need::Immediates => gpu_missing(false).or_else(immediates_missing),
        }
    }
}

/// One test: its name, what it needs, its body.
pub struct Test {
    name: &'static str,
    needs: Vec<Need>,
    body: Box<dyn FnOnce() + Send + std::panic::UnwindSafe>,
}

impl std::fmt::Debug for Test {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Test")
            .field("name", &self.name)
            .field("needs", &self.needs)
            .finish_non_exhaustive()
    }
}

impl Test {
    pub fn new(name: &'static str, body: fn()) -> Self {
        Test {
            name,
            needs: Vec::new(),
            body: Box::new(body),
        }
    }

    #[must_use]
    pub fn needs(mut self, needs: &[Need]) -> Self {
        self.needs.extend_from_slice(needs);
        self
    }
}

/// Runs `tests` as libtest does (filters, `--ignored`, `--list`, threads), each unmet need
/// making its test ignored (or, with `CI=true`, failed); exits with the harness's status.
pub fn run(tests: Vec<Test>) -> ! {
    let args = libtest_mimic::Arguments::from_args();
    let strict = required();
    let mut skipped: Vec<(String, &'static str)> = Vec::new();
    let trials: Vec<libtest_mimic::Trial> = tests
        .into_iter()
        .map(|t| {
            let missing: Vec<String> = t.needs.iter().filter_map(|n| n.missing()).collect();
            let name = t.name;
            let body = t.body;
            if missing.is_empty() {
                return libtest_mimic::Trial::test(name, move || {
                    std::panic::catch_unwind(body).map_err(|p| {
                        let msg = p
                            .downcast_ref::<String>()
                            .cloned()
                            .or_else(|| p.downcast_ref::<&str>().map(|s| (*s).to_string()))
                            .unwrap_or_else(|| "panicked".into());
                        libtest_mimic::Failed::from(msg)
                    })
                });
            }
            let why = missing.join("; ");
            if strict {
                return libtest_mimic::Trial::test(name, move || {
                    Err(format!("required with CI=true: {why}").into())
                });
            }
            skipped.push((why, name));
            libtest_mimic::Trial::test(name, || Ok(())).with_ignored_flag(true)
        })
        .collect();
    if !skipped.is_empty() {
        skipped.sort();
        let mut i = 0;
        while i < skipped.len() {
            let why = &skipped[i].0;
            let names: Vec<&str> = skipped[i..]
                .iter()
                .take_while(|s| &s.0 == why)
                .map(|s| s.1)
                .collect();
            i += names.len();
            eprintln!("ignored ({why}): {}", names.join(", "));
        }
    }
    libtest_mimic::run(&args, trials).exit()
}

/// Ends a `harness = false` test file: `main` runs the listed test functions, each with what
/// it needs in `#[needs(...)]` (see the crate documentation).
#[macro_export]
macro_rules! harness {
    ($($(#[needs($($need:expr),* $(,)?)])? $name:ident),* $(,)?) => {
        fn main() {
            $crate::run(vec![
                $($crate::Test::new(stringify!($name), $name)$(.needs(&[$($need),*]))?),*
            ]);
        }
    };
}

/// Copies the directory `from` to `to`, recursively, leaving out any `target` directory (for
/// the tests that build a copy of a crate or of glint itself).
///
/// # Panics
/// When a file cannot be read or written: the test cannot go on.
pub fn copy_dir(from: &std::path::Path, to: &std::path::Path) {
    std::fs::create_dir_all(to).expect("create the directory");
    for entry in std::fs::read_dir(from).expect("read the directory") {
        let entry = entry.expect("a directory entry");
        let (path, name) = (entry.path(), entry.file_name());
        if name == "target" {
            continue;
        }
        if path.is_dir() {
            copy_dir(&path, &to.join(&name));
        } else {
            std::fs::copy(&path, to.join(&name)).expect("copy a file");
        }
    }
}

/// An example application of the workspace (`examples/NAME`, a crate outside it) copied to a
/// scratch directory as a user would have it: its path dependencies on glint's crates
/// (`path = "../../crates/..."`) pointed at `root`'s, and `root`'s lock file beside it (the
/// same versions, nothing to fetch). Returns the copy's directory.
pub fn example_app(root: &std::path::Path, name: &str) -> PathBuf {
    let app = std::env::temp_dir().join(format!("glint-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&app);
    copy_dir(&root.join("examples").join(name), &app);
    let manifest = std::fs::read_to_string(app.join("Cargo.toml")).expect("manifest");
    let mut out = String::new();
    let mut rest = manifest.as_str();
    let from = "path = \"../../crates/";
    while let Some(at) = rest.find(from) {
        let tail = &rest[at + from.len()..];
        let end = tail.find('"').expect("a closing quote");
        out.push_str(&rest[..at]);
        out.push_str(&format!(
            "path = {:?}",
            root.join("crates").join(&tail[..end])
        ));
        rest = &tail[end + 1..];
    }
    out.push_str(rest);
    std::fs::write(app.join("Cargo.toml"), out).expect("manifest");
    std::fs::copy(root.join("Cargo.lock"), app.join("Cargo.lock")).expect("lock");
    app
}

/// `cargo run --offline --quiet` in `app` (an [`example_app`]) with `target_dir` as its
/// target directory: its standard output, after asserting that it succeeded and that
/// building it printed no warning.
pub fn run_app(app: &std::path::Path, target_dir: &std::path::Path) -> String {
    let out =
        std::process::Command::new(std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into()))
            .args(["run", "--offline", "--quiet"])
            .env("CARGO_TARGET_DIR", target_dir)
            .current_dir(app)
            .output()
            .expect("cargo runs");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    assert!(!stderr.contains("warning"), "{stderr}");
    String::from_utf8_lossy(&out.stdout).into_owned()
}

/// Asserts that a WebGL2 frame (`theirs`: RGBA8 bytes, rows from the top, as wgpu's) draws
/// what wgpu's frame (`ours`: its pixels, values in [0, 1]) draws, within the WebGL2
/// comparison's tolerance: more than 1000 pixels covered (alpha > 0) in both, at most 1 % of
/// the frame covered in one only, and over the pixels covered in both a mean difference
/// under 0.5/255, at most 1 % of them over 2/255 and none over 8/255 (each the largest
/// channel's difference). Returns a line describing the comparison, for the test's output.
pub fn assert_frames_match(ours: &[[f32; 4]], theirs: &[u8]) -> String {
    assert_eq!(theirs.len(), ours.len() * 4, "frames of the same size");
    let (mut covered, mut one_only, mut worst) = (0usize, 0usize, 0u8);
    let mut histogram = [0usize; 256];
    for (p, theirs) in ours.iter().zip(theirs.chunks_exact(4)) {
        let ours: Vec<u8> = p.iter().map(|c| (c * 255.0).round() as u8).collect();
        if (ours[3] > 0) != (theirs[3] > 0) {
            one_only += 1;
            continue;
        }
        if ours[3] > 0 {
            covered += 1;
            let d = (0..4)
                .map(|c| ours[c].abs_diff(theirs[c]))
                .max()
                .unwrap_or(0);
            histogram[d as usize] += 1;
            worst = worst.max(d);
        }
    }
    assert!(covered > 1000, "only {covered} pixels covered in both");
    assert!(
        one_only * 100 <= ours.len(),
        "{one_only} pixels covered in one frame only"
    );
    let mean = histogram
        .iter()
        .enumerate()
        .map(|(d, n)| d * n)
        .sum::<usize>() as f64
        / covered as f64;
    let over = histogram[3..].iter().sum::<usize>();
    assert!(mean < 0.5, "mean difference {mean}/255");
    assert!(over * 100 <= covered, "{over} pixels differ by over 2/255");
    assert!(worst <= 8, "covered pixels differ by up to {worst}/255");
    format!(
        "{covered} pixels covered in both, {one_only} in one; difference histogram {:?}, mean {mean:.3}/255",
        &histogram[..=worst as usize]
    )
}
