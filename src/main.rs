//! The `glint` command line: check and compile legacy GLSL programs to SPIR-V and WGSL.

// The binary is the one place that writes to stdout and stderr.
#![allow(clippy::print_stdout, clippy::print_stderr)]

use std::io::{IsTerminal, Write};
use std::path::{Path, PathBuf};

use clap::{Args, Parser, Subcommand};
use glint_core::{
    compile_program, is_internal, render, ClipSpace, Compiled, Diagnostic, Files, MessageFormat,
    Options, Severity, Stage, Target,
};

mod gpu_commands;
mod lecture;

const EXIT_STATUS: &str = "\
LINTS (warnings; -A CODE silences one, -W CODE reports it again, --deny warnings fails on any):
    W1001  normalize of a sum or difference that can be zero (normalize(L + E))
    W1002  pow of a base that can be negative, or zero with an exponent that can be 0
    W1003  a normal transformed by a matrix that is not a normal matrix (M * vec4(n, 0.0))
    W1004  a homogeneous light position used as a point without its w (L.xyz - pos)
    W1005  the product of two uniform matrices computed per vertex
    W1006  a deprecated construct (attribute, varying, gl_FragColor, texture2D) and its modern form
    W1007  a uniform or input never read, or a vertex output never written
    W1008  the program needs more than WebGPU's default limits or features (binding sizes,
           inter-stage variables, attributes, textures, samplers, push constants)

EXIT STATUS:
    0  success (warnings allowed)
    1  errors in the input shaders
    2  usage or I/O error
    3  internal error (a bug in glint or naga)";

/// glint: a GLSL toolchain and validator. Takes GLSL 110-460 and GLSL ES 100/300 as it was
/// written (loose uniforms, attribute/varying, gl_FragColor, texture2D) and produces validated
/// SPIR-V and WGSL through naga.
#[derive(Parser, Debug)]
#[command(name = "glint", version, after_help = EXIT_STATUS)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Subcommand, Debug)]
#[command(defer = true)]
enum Command {
    /// Check and compile the lecture's bundled shaders and print their uniform layout (the
    /// default when no command is given).
    Lecture {
        /// Also write the outputs here.
        #[arg(short = 'o', long)]
        out_dir: Option<PathBuf>,
    },
    /// Check a program: lower, link, compile and validate every stage; write nothing.
    Check(CommonArgs),
    /// Measure every scene shading variant of the lecture's scene against the exact sphere
    /// (ray-cast in f64): time, error, convergence order, Pareto front; writes report.md,
    /// report.json and PNGs.
    Report {
        /// Where to write the report.
        #[arg(short = 'o', long, default_value = "target/glint-report")]
        out_dir: PathBuf,
        /// One resolution (128x128), N_lat 8-64, alpha 100: under a minute without a GPU.
        #[arg(long)]
        quick: bool,
    },
    /// Render a scene file (see scenes/README.md) to a PNG through glint's scene shaders.
    Render {
        /// The scene, TOML.
        scene: PathBuf,
        /// The PNG to write.
        #[arg(short = 'o', long)]
        out: PathBuf,
        /// Which wgpu backend: vulkan, gl, or any.
        #[arg(long, default_value = "any")]
        backend: BackendArg,
        /// Print the adapter, the shader variant and its uniform size.
        #[arg(long)]
        verbose: bool,
        /// Render again whenever a file the render read changes (the scene, a mesh, a map, the
        /// scene's own shaders and what they include; polled every 100 ms), until
        /// interrupted; an error is printed and the last good image kept.
        #[arg(long)]
        watch: bool,
    },
    /// Print a program's reflection: uniform blocks with their std140 layout, textures,
    /// samplers, vertex inputs, varyings and fragment outputs.
    Reflect {
        #[command(flatten)]
        common: CommonArgs,
        /// `json` (the keys are documented in docs/reflection.md) or `text`.
        #[arg(long, default_value = "text")]
        format: ReflectFormat,
        /// Also say where each resource is in these targets (glsl-es300, glsl330, msl,
        /// hlsl; comma-separated; docs/targets.md).
        #[arg(long, value_delimiter = ',')]
        target: Vec<String>,
    },
    /// Serve the Language Server Protocol on stdin and stdout (docs/editors.md).
    Lsp,
    /// Compile a program to `<name>.<stage>.spv` and `<name>.<stage>.wgsl` (and the other
    /// targets that --target names).
    Compile {
        #[command(flatten)]
        common: CommonArgs,
        /// Output directory.
        #[arg(short = 'o', long)]
        out_dir: Option<PathBuf>,
        /// What to write (comma-separated): spirv, wgsl, glsl-es300 (WebGL2), glsl330, msl,
        /// hlsl (docs/targets.md), glsl450 (glint's lowered source). Without -o the text
        /// targets are printed.
        #[arg(
            long,
            visible_alias = "emit",
            value_delimiter = ',',
            default_value = "spirv,wgsl"
        )]
        target: Vec<String>,
        /// Write Make-style dependencies of the outputs to this file.
        #[arg(long)]
        depfile: Option<PathBuf>,
        /// Flip gl_Position.y in SPIR-V (naga's ADJUST_COORDINATE_SPACE), for raw Vulkan. Off
        /// by default: wgpu does not flip it back.
        #[arg(long)]
        flip_y: bool,
        /// Base name of the outputs (default: the first file's name without its extension).
        #[arg(long)]
        name: Option<String>,
    },
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
enum BackendArg {
    Vulkan,
    Gl,
    Any,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
enum ReflectFormat {
    Json,
    Text,
}

/// What `--target` names: a target glint's compile writes, or the lowered source.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Emit {
    Target(Target),
    Glsl450,
}

fn parse_emits(names: &[String]) -> Result<Vec<Emit>, UsageError> {
    let mut out = Vec::new();
    for n in names {
        let e = if n == "glsl450" {
            Emit::Glsl450
        } else {
            Emit::Target(
                Target::parse_list(n).map_err(|e| {
                    UsageError::new(format!("--target: {e}, or glsl450 for the lowered source"))
                })?[0],
            )
        };
        if !out.contains(&e) {
            out.push(e);
        }
    }
    Ok(out)
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
enum ClipArg {
    /// GL depth [-w, w]: remap to [0, w] (the default below GLSL 440 and for GLSL ES).
    Gl,
    /// Already [0, w]: leave gl_Position alone.
    Native,
}

#[derive(Args, Debug)]
struct CommonArgs {
    /// Shader files of one program (the stage from the extension: .vert .frag .vs .fs .vsh
    /// .fsh .comp), or directories: each holds programs grouped by file name.
    #[arg(required = true)]
    files: Vec<PathBuf>,
    /// The stage of every file, overriding the extension.
    #[arg(short = 'S', long = "stage")]
    stage: Option<String>,
    /// Define a macro: NAME or NAME=VALUE.
    #[arg(short = 'D', value_name = "NAME[=VALUE]")]
    defines: Vec<String>,
    /// A directory `#include "file"` may read from (besides each shader's own directory);
    /// a name that resolves outside them is an error.
    #[arg(short = 'I', value_name = "DIR")]
    include_dirs: Vec<PathBuf>,
    /// Clip-space convention of the vertex shader's gl_Position.
    #[arg(long, value_enum)]
    clip_space: Option<ClipArg>,
    /// How diagnostics are printed: human, gcc, glslang or json.
    #[arg(long, default_value = "human")]
    message_format: MessageFormat,
    /// Silence a warning code (W1001 ...), or `warnings` for all.
    #[arg(short = 'A', value_name = "CODE")]
    allow: Vec<String>,
    /// Report a warning code even where -A silenced it.
    #[arg(short = 'W', value_name = "CODE")]
    warn: Vec<String>,
    /// `--deny warnings`: every reported warning is an error (exit status 1).
    #[arg(long, value_name = "warnings", value_parser = ["warnings"])]
    deny: Option<String>,
}

impl CommonArgs {
    /// Applies -A, -W and --deny to a run's diagnostics.
    fn filter(&self, diags: Vec<Diagnostic>) -> Vec<Diagnostic> {
        glint_core::lint::LintLevels {
            allow: self.allow.clone(),
            warn: self.warn.clone(),
            deny_warnings: self.deny.is_some(),
        }
        .apply(diags)
    }
}

/// A problem outside the shaders (a missing file, a bad option): exit status 2, printed in the
/// chosen message format like any diagnostic.
struct UsageError {
    message: String,
    /// The file it is about, where there is one.
    file: Option<String>,
}

impl UsageError {
    fn new(message: impl std::fmt::Display) -> Self {
        UsageError {
            message: message.to_string(),
            file: None,
        }
    }

    /// A problem with `path`: `message` says what.
    fn at(path: &Path, message: impl std::fmt::Display) -> Self {
        UsageError {
            message: message.to_string(),
            file: Some(path.display().to_string()),
        }
    }
}

/// What one run produced: diagnostics to print and the worst thing that happened.
struct Outcome {
    status: u8,
}

/// mimalloc: large programs compile in half to two thirds of the time the system allocator
/// takes (BENCHMARKS.md, "Whole processes").
#[global_allocator]
static ALLOCATOR: mimalloc::MiMalloc = mimalloc::MiMalloc;

fn main() -> std::process::ExitCode {
    std::process::ExitCode::from(glint_main())
}

fn glint_main() -> u8 {
    // Panics are caught and reported as internal errors; the default hook's message would
    // only duplicate that.
    std::panic::set_hook(Box::new(|_| {}));
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            let format = requested_format();
            if e.use_stderr() && format != MessageFormat::Human {
                // A tool that asked for JSON (or gcc, glslang) gets its format for a bad
                // command line too: clap's first line, without its "error: ".
                let text = e.render().to_string();
                let first = text.lines().next().unwrap_or("");
                let msg = first.strip_prefix("error: ").unwrap_or(first);
                eprint!("{}", glint_core::render::usage_error(format, None, msg));
                return 2;
            }
            let _ = e.print();
            return if e.use_stderr() { 2 } else { 0 };
        }
    };
    let format = match &cli.command {
        Some(
            Command::Check(c)
            | Command::Reflect { common: c, .. }
            | Command::Compile { common: c, .. },
        ) => c.message_format,
        _ => MessageFormat::Human,
    };
    // Mesa's Vulkan device-select layer looks for a display session to choose a GPU and
    // prints "XDG_RUNTIME_DIR is invalid" twice on a headless machine; glint picks its
    // adapter itself, so the layer is turned off (unless the user set the variable). The
    // process has one thread here: nothing reads the environment while it changes.
    if std::env::var_os("NODEVICE_SELECT").is_none() {
        std::env::set_var("NODEVICE_SELECT", "1");
    }
    // naga's parsers recurse: glint-core compiles on a stack deep enough of its own, so every
    // command runs here, on the main thread.
    let outcome = std::panic::catch_unwind(move || run(cli, format));
    match outcome {
        Ok(code) => code,
        Err(p) => {
            let msg = p
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| p.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "unknown panic".into());
            let text = format!("internal error: {msg}");
            match format {
                MessageFormat::Human => eprintln!("glint: {text}"),
                other => eprint!("{}", glint_core::render::usage_error(other, None, &text)),
            }
            3
        }
    }
}

/// The `--message-format` on the command line, read without clap (for a command line clap
/// refuses); human when there is none or it is unknown.
fn requested_format() -> MessageFormat {
    let args: Vec<String> = std::env::args().collect();
    let value = args.iter().enumerate().find_map(|(i, a)| {
        a.strip_prefix("--message-format=")
            .map(str::to_string)
            .or_else(|| {
                (a == "--message-format")
                    .then(|| args.get(i + 1).cloned())
                    .flatten()
            })
    });
    value.and_then(|v| v.parse().ok()).unwrap_or_default()
}

/// Runs the command.
fn run(cli: Cli, format: MessageFormat) -> u8 {
    let result = match cli.command.unwrap_or(Command::Lecture { out_dir: None }) {
        Command::Lecture { out_dir } => lecture::run(out_dir.as_deref()),
        Command::Check(common) => check_or_compile(&common, None, None),
        Command::Report { out_dir, quick } => gpu_commands::report(&out_dir, quick),
        Command::Render {
            scene,
            out,
            backend,
            verbose,
            watch,
        } => {
            if watch {
                gpu_commands::watch_scene(&scene, &out, backend, verbose)
            } else {
                gpu_commands::render_scene(&scene, &out, backend, verbose)
            }
        }
        Command::Lsp => {
            return match glint_lsp::run_stdio() {
                Ok(()) => 0,
                Err(e) => {
                    eprintln!("glint lsp: {e}");
                    1
                }
            };
        }
        Command::Reflect {
            common,
            format,
            target,
        } => parse_emits(&target)
            .and_then(|targets| check_or_compile(&common, None, Some((format, targets)))),
        Command::Compile {
            common,
            out_dir,
            target,
            depfile,
            flip_y,
            name,
        } => parse_emits(&target).and_then(|emit| {
            check_or_compile(
                &common,
                Some(CompileArgs {
                    out_dir,
                    emit,
                    depfile,
                    flip_y,
                    name,
                }),
                None,
            )
        }),
    };
    match result {
        Ok(o) => o.status,
        Err(e) => {
            eprint!(
                "{}",
                glint_core::render::usage_error(format, e.file.as_deref(), &e.message)
            );
            2
        }
    }
}

struct CompileArgs {
    out_dir: Option<PathBuf>,
    emit: Vec<Emit>,
    depfile: Option<PathBuf>,
    flip_y: bool,
    name: Option<String>,
}

/// One program to compile: its files and their stages.
struct ProgramFiles {
    name: String,
    files: Vec<(PathBuf, Stage)>,
    /// Its files of a stage WebGPU lacks, and that stage's name: the program is refused.
    lacking: Vec<(PathBuf, &'static str)>,
}

impl ProgramFiles {
    fn new(name: String) -> Self {
        ProgramFiles {
            name,
            files: Vec::new(),
            lacking: Vec::new(),
        }
    }

    /// Adds a file whose stage the extension (or `-S`) names.
    fn add(&mut self, path: PathBuf, forced: Option<Stage>) {
        match stage_of(&path, forced) {
            Some(stage) => self.files.push((path, stage)),
            None => {
                let lacking = Stage::lacking_from_path(&path.to_string_lossy())
                    .expect("gather adds only files with a stage");
                self.lacking.push((path, lacking));
            }
        }
    }
}

/// Whether `path` names a shader stage: one glint compiles, or one WebGPU lacks.
fn names_a_stage(path: &Path, forced: Option<Stage>) -> bool {
    stage_of(path, forced).is_some() || Stage::lacking_from_path(&path.to_string_lossy()).is_some()
}

fn stage_of(path: &Path, forced: Option<Stage>) -> Option<Stage> {
    forced.or_else(|| Stage::from_path(&path.to_string_lossy()))
}

fn gather(common: &CommonArgs) -> Result<Vec<ProgramFiles>, UsageError> {
    let forced = match &common.stage {
        Some(s) => Some(Stage::from_name(s).ok_or_else(|| {
            UsageError::new(format!("unknown stage '{s}' (expected vert, frag or comp)"))
        })?),
        None => None,
    };
    let mut loose: Option<ProgramFiles> = None;
    let mut programs = Vec::new();
    for path in &common.files {
        if path.is_dir() {
            let mut entries: Vec<PathBuf> = std::fs::read_dir(path)
                .map_err(|e| UsageError::at(path, e))?
                .filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|p| p.is_file() && names_a_stage(p, forced))
                .collect();
            entries.sort();
            let mut by_name: Vec<ProgramFiles> = Vec::new();
            for p in entries {
                let stem = Stage::program_name(&p);
                let at = match by_name.iter().position(|g| g.name == stem) {
                    Some(at) => at,
                    None => {
                        by_name.push(ProgramFiles::new(stem));
                        by_name.len() - 1
                    }
                };
                by_name[at].add(p, forced);
            }
            if by_name.is_empty() {
                return Err(UsageError::at(
                    path,
                    "no shader files (.vert, .frag, .vs, .fs, .vsh, .fsh, .comp) in this directory",
                ));
            }
            programs.extend(by_name);
        } else {
            if !names_a_stage(path, forced) {
                return Err(UsageError::at(
                    path,
                    "cannot tell the stage from the file name; name it .vert, .frag or .comp, or pass -S vert|frag|comp",
                ));
            }
            loose
                .get_or_insert_with(|| ProgramFiles::new(Stage::program_name(path)))
                .add(path.clone(), forced);
        }
    }
    if let Some(loose) = loose {
        programs.insert(0, loose);
    }
    for p in &mut programs {
        p.files.sort_by_key(|f| f.1);
    }
    for p in &programs {
        let mut stages: Vec<Stage> = p.files.iter().map(|f| f.1).collect();
        stages.sort();
        if stages.windows(2).any(|w| w[0] == w[1]) {
            return Err(UsageError::new(format!(
                "program '{}' has two files for the same stage; give one file per stage",
                p.name
            )));
        }
    }
    Ok(programs)
}

/// `lecture` for `lecture.vert`, `lecture.vert.glsl` and `dir/lecture.frag`.
fn parse_defines(defines: &[String]) -> Result<Vec<(String, String)>, UsageError> {
    defines
        .iter()
        .map(|d| {
            let (name, value) = d.split_once('=').unwrap_or((d, "1"));
            glint_core::check_macro_name(name)
                .map_err(|why| UsageError::new(format!("-D {d}: {why}")))?;
            Ok((name.to_string(), value.to_string()))
        })
        .collect()
}

/// Reads a shader file (glint_compat::source: regular files only, at most 4 MiB, UTF-8).
pub(crate) fn read_source(path: &Path) -> Result<String, UsageError> {
    glint_core::source::read_source(path).map_err(|e| UsageError::at(path, e))
}

fn color_for(format: MessageFormat) -> bool {
    format == MessageFormat::Human
        && std::io::stderr().is_terminal()
        && std::env::var_os("NO_COLOR").is_none()
}

pub(crate) fn print_diagnostics(files: &Files, diags: &[Diagnostic], format: MessageFormat) {
    if diags.is_empty() {
        return;
    }
    let text = render(files, diags, format, color_for(format));
    // A closed stderr (`2>&-`, a reader gone) loses the diagnostics, not the outputs.
    let _ = std::io::stderr().write_all(text.as_bytes());
}

/// Set once stdout's reader has gone (`glint compile ... --target wgsl | head`): the rest of
/// what glint prints there is dropped, and the command goes on to its usual exit status.
static STDOUT_GONE: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

/// Prints `text` on stdout. A closed pipe ends printing quietly (see [`STDOUT_GONE`]);
/// another error (a full disk behind `>`) is a usage error: the output is incomplete.
fn print_out(text: &str) -> Result<(), UsageError> {
    use std::sync::atomic::Ordering;
    if STDOUT_GONE.load(Ordering::Relaxed) {
        return Ok(());
    }
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        Ok(()) => Ok(()),
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => {
            STDOUT_GONE.store(true, Ordering::Relaxed);
            Ok(())
        }
        Err(e) => Err(UsageError::new(format!("cannot write to stdout: {e}"))),
    }
}

/// Exit status for a set of diagnostics from a failed compile.
pub(crate) fn failure_status(diags: &[Diagnostic]) -> u8 {
    if diags.iter().any(is_internal) {
        3
    } else {
        1
    }
}

fn check_or_compile(
    common: &CommonArgs,
    compile: Option<CompileArgs>,
    reflect: Option<(ReflectFormat, Vec<Emit>)>,
) -> Result<Outcome, UsageError> {
    let emits = compile
        .as_ref()
        .map(|c| c.emit.as_slice())
        .or(reflect.as_ref().map(|r| r.1.as_slice()))
        .unwrap_or_default();
    let mut targets: Vec<Target> = emits
        .iter()
        .filter_map(|e| match e {
            Emit::Target(t) => Some(*t),
            Emit::Glsl450 => None,
        })
        .collect();
    targets.sort();
    let programs = gather(common)?;
    let defines = parse_defines(&common.defines)?;
    let options = Options {
        lower: glint_core::LowerOptions {
            defines,
            clip_space: match common.clip_space {
                Some(ClipArg::Gl) => ClipSpace::Gl,
                Some(ClipArg::Native) => ClipSpace::Native,
                None => ClipSpace::Auto,
            },
            include_dirs: common.include_dirs.clone(),
            ..glint_core::LowerOptions::default()
        },
        spv_flip_y: compile.as_ref().is_some_and(|c| c.flip_y),
        // `glint check` and `glint reflect` judge a program for every default target; a
        // compile writes WGSL only when asked to (and then checks it).
        wgsl: compile.is_none() || targets.contains(&Target::Wgsl),
        verify_wgsl: true,
        lints: true,
        targets,
    };
    let mut status = 0u8;
    for p in &programs {
        let mut files = Files::new();
        if !p.lacking.is_empty() {
            let mut diags = Vec::new();
            for (path, stage) in &p.lacking {
                let text = read_source(path)?;
                let first_line = text.find('\n').unwrap_or(text.len());
                let id = files.add(path.display().to_string(), text);
                diags.push(
                    Diagnostic::error(
                        "E0119",
                        format!("{stage} shader has no WebGPU form: WebGPU has vertex, fragment and compute stages only"),
                    )
                    .at(glint_core::Span::new(id, 0, first_line), "this file's stage")
                    .note("move the work into the vertex or fragment shader, or into a compute pass that writes a storage buffer the vertex shader reads"),
                );
            }
            print_diagnostics(&files, &diags, common.message_format);
            status = status.max(1);
            continue;
        }
        let mut inputs = Vec::new();
        for (path, stage) in &p.files {
            let text = read_source(path)?;
            inputs.push(files.add_stage(path.display().to_string(), text, *stage));
        }
        let include_errors = glint_core::load_includes(&mut files, &inputs, &options.lower);
        if !include_errors.is_empty() {
            print_diagnostics(&files, &include_errors, common.message_format);
            status = status.max(1);
            continue;
        }
        match compile_program(&files, &inputs, &options) {
            Err(diags) => {
                let diags = common.filter(diags);
                print_diagnostics(&files, &diags, common.message_format);
                status = status.max(failure_status(&diags));
            }
            Ok(mut c) => {
                c.warnings = common.filter(std::mem::take(&mut c.warnings));
                print_diagnostics(&files, &c.warnings, common.message_format);
                if c.warnings.iter().any(Diagnostic::is_error) {
                    status = status.max(1);
                    continue;
                }
                if let Some((format, _)) = &reflect {
                    let r = glint_core::reflect::reflect(&c);
                    match format {
                        ReflectFormat::Json => print_out(&format!(
                            "{}\n",
                            serde_json::to_string_pretty(&r).expect("reflection serializes")
                        ))?,
                        ReflectFormat::Text => print_out(&r.to_text())?,
                    }
                    continue;
                }
                match &compile {
                    None => {
                        if common.message_format != MessageFormat::Json {
                            let r = glint_core::reflect::reflect(&c);
                            print_out(&format!("{}\n", summary(&p.name, &files, &c, &r)))?;
                        }
                    }
                    Some(args) => write_outputs(args, &p.name, &files, &c)?,
                }
            }
        }
    }
    Ok(Outcome { status })
}

/// `glint check`'s line for a program that compiled, with `r` its reflection.
pub(crate) fn summary(
    name: &str,
    files: &Files,
    c: &Compiled,
    r: &glint_core::reflect::Reflection,
) -> String {
    let stages: Vec<String> = c
        .stages
        .iter()
        .map(|s| format!("{} {}", s.stage(), files.get(s.lowered.file).name))
        .collect();
    let warnings = c
        .warnings
        .iter()
        .filter(|w| w.severity == Severity::Warning)
        .count();
    let mut line = format!("{name}: ok ({})", stages.join(", "));
    if let Some(b) = r.default_block() {
        line.push_str(&format!(
            "; uniform block {} bytes, {} members",
            b.size,
            c.program.uniforms.len()
        ));
    }
    if !c.program.samplers.is_empty() {
        line.push_str(&format!("; {} sampler(s)", c.program.samplers.len()));
    }
    if warnings > 0 {
        line.push_str(&format!("; {warnings} warning(s)"));
    }
    line
}

fn write_outputs(
    args: &CompileArgs,
    default_name: &str,
    files: &Files,
    c: &Compiled,
) -> Result<(), UsageError> {
    let name = args.name.as_deref().unwrap_or(default_name);
    if let Some(n) = &args.name {
        if n.is_empty() || n.starts_with('.') || n.contains(['/', '\\', '\0']) {
            return Err(UsageError::new(format!(
                "--name '{n}': a program name is a file name without '/', '\\' or a leading '.' (outputs are NAME.vert.spv and so on, inside -o)"
            )));
        }
    }
    let Some(dir) = &args.out_dir else {
        // Without -o the text targets are printed; SPIR-V needs a file.
        if !args.emit.contains(&Emit::Target(Target::Spirv)) {
            for e in &args.emit {
                for s in &c.stages {
                    let file = &files.get(s.lowered.file).name;
                    let (what, text) = match e {
                        Emit::Glsl450 => ("lowered", s.lowered.source.as_str()),
                        Emit::Target(t) => (t.name(), s.output(*t).unwrap_or_default()),
                    };
                    print_out(&format!("// {} stage, {what} from {file}\n", s.stage()))?;
                    print_out(text)?;
                }
            }
            return Ok(());
        }
        return Err(UsageError::new("compile needs an output directory (-o DIR), or --target with text targets only (wgsl, glsl-es300, glsl330, msl, hlsl, glsl450) to print them"));
    };
    std::fs::create_dir_all(dir).map_err(|e| UsageError::at(dir, e))?;
    let mut written = Vec::new();
    for s in &c.stages {
        let stage = s.stage().short();
        let mut outputs: Vec<(PathBuf, Vec<u8>)> = Vec::new();
        for e in &args.emit {
            let (ext, bytes) = match e {
                Emit::Glsl450 => ("450.glsl", s.lowered.source.clone().into_bytes()),
                Emit::Target(Target::Spirv) => (Target::Spirv.extension(), s.spirv_bytes()),
                Emit::Target(t) => (
                    t.extension(),
                    s.output(*t).unwrap_or_default().as_bytes().to_vec(),
                ),
            };
            outputs.push((dir.join(format!("{name}.{stage}.{ext}")), bytes));
        }
        for (path, bytes) in outputs {
            glint_core::source::write_atomic(&path, &bytes)
                .map_err(|e| UsageError::at(&path, e))?;
            written.push(path);
        }
    }
    if let Some(dep) = &args.depfile {
        let escape = |p: &str| p.replace(' ', "\\ ");
        let targets: Vec<String> = written
            .iter()
            .map(|p| escape(&p.display().to_string()))
            .collect();
        let deps: Vec<String> = files.iter().map(|(_, f)| escape(&f.name)).collect();
        let text = format!("{}: {}\n", targets.join(" "), deps.join(" "));
        glint_core::source::write_atomic(dep, text.as_bytes())
            .map_err(|e| UsageError::at(dep, e))?;
    }
    Ok(())
}
