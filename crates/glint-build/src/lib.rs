//! glint's build helper: in `build.rs`, compiles legacy GLSL programs to SPIR-V and WGSL with
//! glint and generates typed Rust for each: a std140 uniform struct per block (`bytemuck::Pod`,
//! glam fields, explicit padding, a constructor, compile-time layout asserts), a vertex struct
//! with its `wgpu::VertexBufferLayout`, bind group layout entries, entry points and the shader
//! bytes. The generated code depends on bytemuck, glam and wgpu only.
//!
//! ```no_run
//! // build.rs
//! fn main() -> Result<(), glint_build::Error> {
//!     glint_build::Builder::new()
//!         .program("lecture", ["glsl/lecture.vert", "glsl/lecture.frag"])
//!         .compile()?;
//!     Ok(())
//! }
//! ```
//! and in the crate: `include!(concat!(env!("OUT_DIR"), "/glint_shaders.rs"));`, then
//! `lecture::Uniforms::new(...)`, `lecture::VERTEX_BUFFER_LAYOUT`, `lecture::VERTEX_SPIRV`.
//!
//! [`Builder::try_compile`] does the same without printing, for tests and tools (like cc's
//! `try_compile`); [`Builder::compile`] also prints `cargo::rerun-if-changed` for every file
//! it reads and warnings as `cargo::warning=`; its error, returned from `main`, shows the full
//! diagnostic.

/// The README's Rust examples, compiled as doc tests so they cannot go stale.
#[cfg(doctest)]
#[doc = include_str!("../../../README.md")]
pub struct ReadmeExamples;

pub use glint_core::Target;
use std::fmt;
use std::path::{Path, PathBuf};

use glint_core::{
    compile_program, render, ClipSpace, Files, LowerOptions, MessageFormat, Options, Stage,
};

pub mod codegen;
mod names;
mod resources;
mod structs;

/// The file the generated module is written to, in the output directory.
pub const MODULE_FILE: &str = "glint_shaders.rs";

/// What a build produced.
#[derive(Clone, Debug)]
pub struct Output {
    /// The generated Rust module.
    pub module: PathBuf,
    /// Every file read (shaders), for `rerun-if-changed`.
    pub inputs: Vec<PathBuf>,
    /// Directories scanned for programs.
    pub dirs: Vec<PathBuf>,
    /// The warnings reported, one line each (`file:line:col: warning[W1001]: message`);
    /// empty when there are none.
    pub warnings: String,
    /// Every output already held what this build made: nothing was written.
    pub up_to_date: bool,
}

pub enum Error {
    /// No `OUT_DIR` and no [`Builder::out_dir`].
    NoOutDir,
    Io(PathBuf, std::io::Error),
    /// A file's stage cannot be told from its name.
    Stage(PathBuf),
    /// The shaders have errors: the rendered diagnostics, file:line:col first.
    Shader(String),
    /// glint generated Rust that does not parse: a bug in glint.
    Internal(String),
    /// A [`Builder::define`] or variant define whose name GLSL reserves or that is not an
    /// identifier: the same rule as `#define`.
    Define(String),
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::NoOutDir => {
                f.write_str("OUT_DIR is not set: call out_dir() outside a build script")
            }
            Error::Io(p, e) => write!(f, "{}: {e}", p.display()),
            Error::Stage(p) => write!(
                f,
                "{}: cannot tell the shader stage from the file name (use .vert or .frag)",
                p.display()
            ),
            Error::Shader(s) => f.write_str(s.trim_end()),
            Error::Internal(s) => write!(f, "internal error in glint-build: {s}"),
            Error::Define(s) => write!(f, "define {s}"),
        }
    }
}

/// The message itself, so that `fn main() -> Result<(), Error>` in a build script shows the
/// rendered diagnostic rather than a struct dump.
impl fmt::Debug for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            // Rust prints `Error: ` before this: the diagnostics start on a line of their own
            // (`error[E0324]: ...` whole, its source lines under it), as rustc's do.
            Error::Shader(s) => write!(f, "glint-build: the shaders have errors\n{}", s.trim_end()),
            _ => fmt::Display::fmt(self, f),
        }
    }
}

impl std::error::Error for Error {}

#[derive(Clone, Debug)]
struct ProgramSpec {
    name: String,
    files: Vec<PathBuf>,
    defines: Vec<(String, String)>,
}

/// Configures and runs a build of shader programs.
#[derive(Clone, Debug, Default)]
pub struct Builder {
    programs: Vec<ProgramSpec>,
    dirs: Vec<PathBuf>,
    defines: Vec<(String, String)>,
    include_dirs: Vec<PathBuf>,
    clip_space: ClipSpace,
    out_dir: Option<PathBuf>,
    base: Option<PathBuf>,
    levels: glint_core::lint::LintLevels,
    /// (program, code) pairs of [`Builder::allow_in`].
    program_levels: Vec<(String, String)>,
    /// The targets besides SPIR-V and WGSL ([`Builder::targets`]).
    targets: Vec<glint_core::Target>,
    /// [`Builder::shader_modules`].
    shader_modules: bool,
}

impl Builder {
    pub fn new() -> Self {
        Builder::default()
    }

    /// A program: its name (the generated module's) and its files, one per stage.
    pub fn program<P: AsRef<Path>>(self, name: &str, files: impl IntoIterator<Item = P>) -> Self {
        self.variant(name, files, &[])
    }

    /// A variant of a program compiled with its own `#define`s (added to the builder's).
    pub fn variant<P: AsRef<Path>>(
        mut self,
        name: &str,
        files: impl IntoIterator<Item = P>,
        defines: &[(&str, &str)],
    ) -> Self {
        self.programs.push(ProgramSpec {
            name: name.to_string(),
            files: files
                .into_iter()
                .map(|p| p.as_ref().to_path_buf())
                .collect(),
            defines: defines
                .iter()
                .map(|(a, b)| (a.to_string(), b.to_string()))
                .collect(),
        });
        self
    }

    /// Every program in a directory: files grouped by name (`a.vert` + `a.frag` is `a`).
    pub fn dir(mut self, path: impl AsRef<Path>) -> Self {
        self.dirs.push(path.as_ref().to_path_buf());
        self
    }

    /// `#define NAME VALUE` for every program.
    pub fn define(mut self, name: &str, value: &str) -> Self {
        self.defines.push((name.to_string(), value.to_string()));
        self
    }

    /// A directory `#include "file"` may read from, besides each shader's own directory.
    pub fn include_dir(mut self, path: impl AsRef<Path>) -> Self {
        self.include_dirs.push(path.as_ref().to_path_buf());
        self
    }

    pub fn clip_space(mut self, c: ClipSpace) -> Self {
        self.clip_space = c;
        self
    }

    /// Where to write (default: `OUT_DIR`).
    pub fn out_dir(mut self, path: impl AsRef<Path>) -> Self {
        self.out_dir = Some(path.as_ref().to_path_buf());
        self
    }

    /// Where relative shader paths start (default: `CARGO_MANIFEST_DIR`, else the current
    /// directory).
    pub fn base_dir(mut self, path: impl AsRef<Path>) -> Self {
        self.base = Some(path.as_ref().to_path_buf());
        self
    }

    fn base(&self) -> Option<PathBuf> {
        self.base
            .clone()
            .or_else(|| std::env::var_os("CARGO_MANIFEST_DIR").map(PathBuf::from))
    }

    fn resolve(&self, p: &Path) -> PathBuf {
        if p.is_absolute() {
            return p.to_path_buf();
        }
        match self
            .base
            .clone()
            .or_else(|| std::env::var_os("CARGO_MANIFEST_DIR").map(PathBuf::from))
        {
            Some(b) => b.join(p),
            None => p.to_path_buf(),
        }
    }

    /// The programs, with the directories expanded.
    fn all_programs(&self) -> Result<Vec<ProgramSpec>, Error> {
        let mut out = self.programs.clone();
        for d in &self.dirs {
            let dir = self.resolve(d);
            let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
                .map_err(|e| Error::Io(dir.clone(), e))?
                .filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|p| Stage::from_path(&p.to_string_lossy()).is_some())
                .collect();
            files.sort();
            for f in files {
                let stem = f
                    .file_name()
                    .map(|n| {
                        n.to_string_lossy()
                            .split('.')
                            .next()
                            .unwrap_or("")
                            .to_string()
                    })
                    .unwrap_or_default();
                let rel = d.join(f.file_name().unwrap_or_default());
                match out.iter_mut().find(|p| p.name == stem) {
                    Some(p) => p.files.push(rel),
                    None => out.push(ProgramSpec {
                        name: stem,
                        files: vec![rel],
                        defines: Vec::new(),
                    }),
                }
            }
        }
        Ok(out)
    }

    /// Warnings with this code (`W1005`), or every warning (`warnings`), are not reported.
    /// Also write every program in these targets (GLSL ES 300, GLSL 330, MSL, HLSL:
    /// docs/targets.md); each stage's text is then a constant of the program's module
    /// (`VERTEX_MSL`, with `VERTEX_MSL_ENTRY` its entry point's name there). SPIR-V and
    /// WGSL are always written.
    #[must_use]
    pub fn targets(mut self, targets: &[glint_core::Target]) -> Self {
        for t in targets {
            if !self.targets.contains(t) {
                self.targets.push(*t);
            }
        }
        self.targets.sort();
        self
    }

    /// Also generate `vertex_module(device)` and `fragment_module(device)`: each stage's WGSL
    /// as a `wgpu::ShaderModule`. The app's wgpu needs its `wgsl` feature
    /// (`wgpu = { version = "30", features = ["wgsl"] }`), which is why it is asked for.
    #[must_use]
    pub fn shader_modules(mut self) -> Self {
        self.shader_modules = true;
        self
    }

    pub fn allow(mut self, code: &str) -> Self {
        self.levels.allow.push(code.to_string());
        self
    }

    /// Warnings with this code are reported even where [`Builder::allow`] silenced them.
    pub fn warn(mut self, code: &str) -> Self {
        self.levels.warn.push(code.to_string());
        self
    }

    /// Every reported warning fails the build, as an error.
    pub fn deny_warnings(mut self) -> Self {
        self.levels.deny_warnings = true;
        self
    }

    /// [`Builder::allow`] for one program only (by its name).
    pub fn allow_in(mut self, program: &str, code: &str) -> Self {
        self.program_levels
            .push((program.to_string(), code.to_string()));
        self
    }

    /// The lint levels of one program: the builder's, then its own.
    fn levels_of(&self, program: &str) -> glint_core::lint::LintLevels {
        let own = glint_core::lint::LintLevels {
            allow: self
                .program_levels
                .iter()
                .filter(|(p, _)| p == program)
                .map(|(_, c)| c.clone())
                .collect(),
            ..Default::default()
        };
        self.levels.and(&own)
    }

    /// Compiles every program and writes the generated module and the shaders into the output
    /// directory; prints nothing. Each output is written only when its bytes change (so cargo
    /// recompiles nothing after a rebuild that changed nothing), through a temporary file
    /// renamed into place (so parallel builds never see half a file). There is no up-to-date
    /// stamp: cargo reruns a build script when a file it was told of changes and when the
    /// build script or glint itself is rebuilt, and every rerun compiles again, so a newer glint
    /// always writes its own output and warnings are reported on every run.
    ///
    /// # Errors
    /// Shader errors (rendered), unreadable files, no output directory.
    pub fn try_compile(&self) -> Result<Output, Error> {
        self.build().1
    }

    /// [`Builder::try_compile`], also returning every file it read or tried to read, when it
    /// fails too.
    #[allow(clippy::too_many_lines)]
    fn build(&self) -> (Vec<PathBuf>, Result<Output, Error>) {
        let mut inputs: Vec<PathBuf> = Vec::new();
        let result = self.build_into(&mut inputs);
        (inputs, result)
    }

    fn build_into(&self, inputs: &mut Vec<PathBuf>) -> Result<Output, Error> {
        let out_dir = match &self.out_dir {
            Some(d) => d.clone(),
            None => std::env::var_os("OUT_DIR")
                .map(PathBuf::from)
                .ok_or(Error::NoOutDir)?,
        };
        let programs = self.all_programs()?;
        for (name, _) in self
            .defines
            .iter()
            .chain(programs.iter().flat_map(|p| &p.defines))
        {
            glint_core::check_macro_name(name)
                .map_err(|why| Error::Define(format!("{name}: {why}")))?;
        }
        let mut sources = Vec::new();
        for p in &programs {
            let mut files = Vec::new();
            for f in &p.files {
                let path = self.resolve(f);
                if !inputs.contains(&path) {
                    inputs.push(path.clone());
                }
                let text = glint_core::source::read_source(&path)
                    .map_err(|e| Error::Io(path.clone(), std::io::Error::other(e)))?;
                let stage = Stage::from_path(&path.to_string_lossy())
                    .ok_or_else(|| Error::Stage(path.clone()))?;
                files.push((f.clone(), path, text, stage));
            }
            files.sort_by_key(|f| f.3);
            // The program as glint sees it, with what it includes.
            let mut fs = Files::new();
            let mut ins = Vec::new();
            for (rel, _, text, stage) in &files {
                ins.push(fs.add_stage(rel.display().to_string(), text.clone(), *stage));
            }
            let mut defines = self.defines.clone();
            defines.extend(p.defines.iter().cloned());
            // Includes resolve next to each shader and in the include directories.
            let mut include_dirs: Vec<PathBuf> = files
                .iter()
                .filter_map(|f| f.1.parent().map(Path::to_path_buf))
                .collect();
            include_dirs.extend(self.include_dirs.iter().map(|d| self.resolve(d)));
            let lower = LowerOptions {
                defines,
                clip_space: self.clip_space,
                include_dirs,
                ..LowerOptions::default()
            };
            let include_errors = glint_core::load_includes(&mut fs, &ins, &lower);
            // Diagnostics name files as cargo names rustc's: relative to the workspace root,
            // so a click in a terminal there opens them.
            if let Some(base) = self.base() {
                let root = display_root(&base);
                fs.set_shown_names(|name| {
                    let path = base.join(name);
                    let path = path.canonicalize().unwrap_or(path);
                    path.strip_prefix(&root)
                        .ok()
                        .map(|p| p.display().to_string())
                        .or_else(|| Some(path.display().to_string()))
                });
            }
            for (id, f) in fs.iter() {
                if !ins.iter().any(|i| i.file == id) {
                    let path = PathBuf::from(&f.name);
                    if !inputs.contains(&path) {
                        inputs.push(path);
                    }
                }
            }
            sources.push((p, files, fs, ins, lower, include_errors));
        }
        let dirs: Vec<PathBuf> = self.dirs.iter().map(|d| self.resolve(d)).collect();
        let module = out_dir.join(MODULE_FILE);
        std::fs::create_dir_all(&out_dir).map_err(|e| Error::Io(out_dir.clone(), e))?;
        let mut generated = String::new();
        let mut warnings = Vec::new();
        let mut errors = String::new();
        let mut names: Vec<String> = Vec::new();
        for s in &sources {
            for x in &s.1 {
                let n = x.0.display().to_string();
                if !names.contains(&n) {
                    names.push(n);
                }
            }
        }
        let mut shaders = Vec::new();
        for (p, files, fs, ins, lower, include_errors) in &sources {
            if !include_errors.is_empty() {
                errors.push_str(&render(fs, include_errors, MessageFormat::Human, false));
                continue;
            }
            let options = Options {
                lower: lower.clone(),
                targets: self.targets.clone(),
                ..Options::default()
            };
            let levels = self.levels_of(&p.name);
            match compile_program(fs, ins, &options) {
                Err(d) => {
                    errors.push_str(&render(fs, &levels.apply(d), MessageFormat::Human, false))
                }
                Ok(c) => {
                    let reported = levels.apply(c.warnings.clone());
                    let (denied, warned): (Vec<_>, Vec<_>) = reported
                        .into_iter()
                        .partition(glint_core::Diagnostic::is_error);
                    if !denied.is_empty() {
                        errors.push_str(&render(fs, &denied, MessageFormat::Human, false));
                    }
                    warnings.extend(warned.iter().map(|d| glint_core::render::one_line(fs, d)));
                    for s in &c.stages {
                        let short = s.stage().short();
                        shaders.push((format!("{}.{short}.spv", p.name), s.spirv_bytes()));
                        // Always written: the options above keep WGSL on.
                        if let Some(wgsl) = &s.wgsl {
                            shaders.push((
                                format!("{}.{short}.wgsl", p.name),
                                wgsl.clone().into_bytes(),
                            ));
                        }
                        for o in &s.outputs {
                            shaders.push((
                                format!("{}.{short}.{}", p.name, o.target.extension()),
                                o.source.clone().into_bytes(),
                            ));
                        }
                    }
                    if let Err(why) = codegen::check_names(&p.name, &c) {
                        let files: Vec<String> =
                            files.iter().map(|f| f.0.display().to_string()).collect();
                        errors.push_str(&format!("error: {}: {why}\n", files.join(", ")));
                        continue;
                    }
                    let file_names: Vec<String> =
                        files.iter().map(|f| f.0.display().to_string()).collect();
                    let options = codegen::CodegenOptions {
                        shader_modules: self.shader_modules,
                        defines: lower.defines.clone(),
                    };
                    generated.push_str(&codegen::program_module_with(
                        &p.name,
                        &file_names,
                        &c,
                        &options,
                    ));
                }
            }
        }
        if !errors.is_empty() {
            return Err(Error::Shader(errors));
        }
        let header = format!(
            "// Generated by glint-build from {}. Do not edit.\n",
            names.join(", ")
        );
        let body = codegen::format(&(codegen::FEATURE_CHECKS.to_string() + &generated))
            .map_err(Error::Internal)?;
        let mut written = false;
        for (name, bytes) in shaders {
            written |= write_if_changed(&out_dir.join(name), &bytes)?;
        }
        written |= write_if_changed(&module, (header + &body).as_bytes())?;
        // The stamp earlier versions kept would only mislead a reader of the directory.
        let _ = std::fs::remove_file(out_dir.join("glint-build.hash"));
        Ok(Output {
            module,
            inputs: inputs.clone(),
            dirs,
            warnings: warnings.join("\n"),
            up_to_date: !written,
        })
    }

    /// For `build.rs`: [`Builder::try_compile`], telling cargo every file it reads, the files
    /// the shaders `#include` among them (`cargo::rerun-if-changed`), and every warning, one
    /// line each (`cargo::warning=file:line:col: warning[W1001]: message`). Return its error
    /// from `main` and cargo shows the full diagnostic (an [`Error`]'s `Debug` is its message)
    /// and fails the build, with no panic.
    ///
    /// # Errors
    /// As [`Builder::try_compile`].
    #[allow(clippy::print_stdout)] // cargo reads a build script's standard output
    pub fn compile(&self) -> Result<Output, Error> {
        for d in &self.dirs {
            println!("cargo::rerun-if-changed={}", self.resolve(d).display());
        }
        // Rerun on any change to what was read or tried, even when reading failed.
        let (inputs, result) = self.build();
        let mut seen = inputs;
        if let Ok(programs) = self.all_programs() {
            for f in programs.iter().flat_map(|p| &p.files) {
                let path = self.resolve(f);
                if !seen.contains(&path) {
                    seen.push(path);
                }
            }
        }
        for path in &seen {
            println!("cargo::rerun-if-changed={}", path.display());
        }
        let out = result?;
        for line in out.warnings.lines() {
            println!("cargo::warning={line}");
        }
        Ok(out)
    }
}

/// The directory diagnostics' paths are relative to: the nearest directory at or above
/// `base` whose `Cargo.toml` has a `[workspace]` table (where cargo runs rustc for a
/// workspace), else `base` itself (a package of its own).
fn display_root(base: &Path) -> PathBuf {
    let base = base.canonicalize().unwrap_or_else(|_| base.to_path_buf());
    base.ancestors()
        .find(|d| {
            std::fs::read_to_string(d.join("Cargo.toml"))
                .is_ok_and(|t| t.lines().any(|l| l.trim() == "[workspace]"))
        })
        .map_or_else(|| base.clone(), Path::to_path_buf)
}

/// Writes `bytes` to `path` unless it holds them already (then not even its time changes, so
/// nothing that depends on it rebuilds): into a temporary file beside it, renamed over it, so
/// a reader (or a parallel build) sees the old file or the new one, never part of either.
/// Returns whether it wrote.
fn write_if_changed(path: &Path, bytes: &[u8]) -> Result<bool, Error> {
    if glint_core::source::holds(path, bytes) {
        return Ok(false);
    }
    glint_core::source::replace_atomic(path, bytes)
        .map_err(|e| Error::Io(path.to_path_buf(), e))?;
    Ok(true)
}
