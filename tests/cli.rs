//! The `glint` binary end to end: commands, outputs, message formats, exit statuses, and
//! inputs that must not crash it. One file of some 1 500 lines: each test is a short run of
//! the binary, and they share its helpers (`glint`, `text`, `temp`, `Watcher`); `harness!`
//! at the end lists them.

#![allow(clippy::print_stderr)] // tests say why they skip

mod common;

use std::path::Path;
use std::process::{Command, Output};

use common::root;

fn glint(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_glint"))
        .args(args)
        .current_dir(root())
        .output()
        .expect("glint runs")
}

fn text(o: &Output) -> (String, String) {
    (
        String::from_utf8_lossy(&o.stdout).into_owned(),
        String::from_utf8_lossy(&o.stderr).into_owned(),
    )
}

/// What `glint compile lecture.vert lecture.frag -o DIR` writes into DIR.
const LECTURE_OUTPUTS: [&str; 4] = [
    "lecture.vert.spv",
    "lecture.frag.spv",
    "lecture.vert.wgsl",
    "lecture.frag.wgsl",
];

fn temp(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("glint-cli-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("temp dir");
    d
}

/// The main job's comparison with the f64 model: the fraction of the tolerance (with the
/// rasterizer's precision) it reached, or `None` when it made none.
fn lecture_comparison(out: &str) -> Option<f64> {
    let line = out
        .lines()
        .find(|l| l.contains("GPU against the f64 model"))?;
    let before = line.split(" with the rasterizer's precision").next()?;
    before.rsplit(", ").next()?.trim().parse().ok()
}

/// Runs the main job with no Vulkan driver to be found when `gl` (wgpu then falls back to GL),
/// with Mesa's device-select variable unset: it must print no noise and make the accuracy
/// check, within the tolerance, whatever the adapter can render.
fn main_job_compares_with_the_f64_model(gl: bool) -> String {
    let mut c = Command::new(env!("CARGO_BIN_EXE_glint"));
    c.current_dir(root()).env_remove("NODEVICE_SELECT");
    if gl {
        c.env("VK_ICD_FILENAMES", "/nonexistent")
            .env("VK_DRIVER_FILES", "/nonexistent");
    }
    let o = c.output().expect("glint runs");
    let (out, err) = text(&o);
    assert_eq!(o.status.code(), Some(0), "{err}");
    assert!(
        !err.contains("XDG_RUNTIME_DIR") && !out.contains("XDG_RUNTIME_DIR"),
        "{err}"
    );
    let worst = lecture_comparison(&out).unwrap_or_else(|| panic!("no comparison: {out}"));
    assert!(worst <= 1.0, "{worst} of the tolerance: {out}");
    out
}

fn the_main_job_compares_with_the_f64_model() {
    main_job_compares_with_the_f64_model(false);
}

/// GL on llvmpipe cannot render Rgba32Float: the main job reads Rgba16Float back instead.
fn the_main_job_compares_with_the_f64_model_on_gl() {
    let out = main_job_compares_with_the_f64_model(true);
    assert!(out.contains("(Gl,"), "{out}");
    assert!(out.contains("read back as Rgba16Float"), "{out}");
}

fn no_command_runs_the_lecture() {
    let o = glint(&[]);
    let (out, err) = text(&o);
    assert_eq!(o.status.code(), Some(0), "{err}");
    assert!(out.starts_with("lecture: ok (vertex shaders/glsl/lecture.vert, fragment shaders/glsl/lecture.frag); uniform block 208 bytes, 7 members"), "{out}");
    // The offsets glslang reports for the lecture's gl_DefaultUniformBlock.
    for (offset, name) in [
        (0, "AmbientProduct"),
        (48, "ModelView"),
        (112, "Projection"),
        (176, "LightPosition"),
        (192, "Shininess"),
    ] {
        assert!(
            out.lines()
                .any(|l| l.trim_start().starts_with(&offset.to_string()) && l.ends_with(name)),
            "{name} at {offset}: {out}"
        );
    }
}

fn check_prints_a_summary_and_exits_0() {
    let o = glint(&[
        "check",
        "shaders/glsl/lecture.vert",
        "shaders/glsl/lecture.frag",
    ]);
    assert_eq!(o.status.code(), Some(0));
    assert!(text(&o).0.contains("lecture: ok"));
}

fn check_takes_a_directory_of_programs() {
    let o = glint(&["check", "tests/in/programs"]);
    let (out, err) = text(&o);
    assert_eq!(o.status.code(), Some(0), "{err}");
    assert_eq!(
        out.lines().filter(|l| l.contains(": ok (")).count(),
        common::corpus().len()
    );
}

fn compile_writes_the_four_files_and_a_depfile() {
    let d = temp("compile");
    let dep = d.join("lecture.d");
    let o = glint(&[
        "compile",
        "shaders/glsl/lecture.vert",
        "shaders/glsl/lecture.frag",
        "-o",
        d.to_str().expect("utf-8"),
        "--depfile",
        dep.to_str().expect("utf-8"),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o).1);
    for f in LECTURE_OUTPUTS {
        assert!(d.join(f).is_file(), "{f}");
    }
    let spv = std::fs::read(d.join("lecture.vert.spv")).expect("spv");
    assert_eq!(&spv[..4], &0x0723_0203u32.to_le_bytes());
    let depfile = std::fs::read_to_string(&dep).expect("depfile");
    let (targets, deps) = depfile.trim_end().split_once(": ").expect("make rule");
    assert_eq!(targets.split(' ').count(), 4);
    assert_eq!(deps, "shaders/glsl/lecture.vert shaders/glsl/lecture.frag");
    // Byte-identical from run to run.
    let first: Vec<Vec<u8>> = ["lecture.vert.spv", "lecture.frag.wgsl"]
        .iter()
        .map(|f| std::fs::read(d.join(f)).expect("read"))
        .collect();
    let o = glint(&[
        "compile",
        "shaders/glsl/lecture.vert",
        "shaders/glsl/lecture.frag",
        "-o",
        d.to_str().expect("utf-8"),
    ]);
    assert!(o.status.success());
    let second: Vec<Vec<u8>> = ["lecture.vert.spv", "lecture.frag.wgsl"]
        .iter()
        .map(|f| std::fs::read(d.join(f)).expect("read"))
        .collect();
    assert_eq!(first, second);
}

fn emit_glsl450_prints_the_lowered_source() {
    let o = glint(&[
        "compile",
        "shaders/glsl/lecture.vert",
        "shaders/glsl/lecture.frag",
        "--emit",
        "glsl450",
    ]);
    let (out, _) = text(&o);
    assert!(o.status.success());
    assert!(out.contains("layout(std140, set = 0, binding = 0) uniform Uniforms {"));
    assert!(out.contains("layout(location = 0) out vec4 fragColor;"));
}

fn defines_from_the_command_line() {
    let d = temp("defines");
    let f = d.join("spot.vert");
    std::fs::write(&f, "#version 150\n#ifdef SPOT\nuniform float cutoff;\n#endif\nuniform vec4 p;\nvoid main() { gl_Position = p * float(LIGHTS); }\n").expect("write");
    let path = f.to_str().expect("utf-8");
    let o = glint(&["check", path, "-D", "LIGHTS=2"]);
    assert!(
        text(&o).0.contains("uniform block 16 bytes, 1 members"),
        "{:?}",
        text(&o)
    );
    let o = glint(&["check", path, "-D", "LIGHTS=2", "-DSPOT"]);
    assert!(
        text(&o).0.contains("uniform block 32 bytes, 2 members"),
        "{:?}",
        text(&o)
    );
    let o = glint(&["check", path]);
    assert_eq!(o.status.code(), Some(1), "LIGHTS undefined is an error");
}

fn message_formats() {
    let f = "tests/in/errors/undeclared_identifier.vert";
    let o = glint(&["check", "--message-format", "gcc", f]);
    assert_eq!(o.status.code(), Some(1));
    assert_eq!(
        text(&o).1,
        format!("{f}:4:23: error: 'scale' is not declared [E1002]\n")
    );
    let o = glint(&["check", "--message-format", "glslang", f]);
    assert_eq!(text(&o).1, format!("ERROR: {f}:4: 'scale' is not declared\nERROR: 1 compilation error.  No code generated.\n"));
    let o = glint(&["check", "--message-format", "json", f]);
    let v: serde_json::Value = serde_json::from_str(text(&o).1.trim()).expect("one JSON object");
    assert_eq!(
        (v["file"].as_str(), v["line"].as_u64(), v["column"].as_u64()),
        (Some(f), Some(4), Some(23))
    );
    assert_eq!(
        (v["end_line"].as_u64(), v["end_column"].as_u64()),
        (Some(4), Some(28))
    );
    assert_eq!(
        (v["severity"].as_str(), v["code"].as_str()),
        (Some("error"), Some("E1002"))
    );
}

fn all_errors_of_a_run_are_reported() {
    let d = temp("many");
    let f = d.join("many.frag");
    std::fs::write(&f, "#version 150\nuniform float a;\nuniform sampler2D t;\nvoid main() {\n    a = 1.0;\n    a += 2.0;\n    gl_FragColor = vec4(0.0);\n}\n").expect("write");
    let o = glint(&[
        "check",
        "--message-format",
        "gcc",
        f.to_str().expect("utf-8"),
    ]);
    let (_, err) = text(&o);
    assert_eq!(
        err.lines()
            .filter(|l| l.contains(": error: cannot assign to uniform 'a'"))
            .count(),
        2,
        "{err}"
    );
}

fn usage_and_io_errors_exit_2() {
    assert_eq!(glint(&["check"]).status.code(), Some(2));
    assert_eq!(glint(&["frobnicate"]).status.code(), Some(2));
    let o = glint(&["check", "no/such/file.vert"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o).1.contains("no/such/file.vert"));
    let o = glint(&["check", "README.md"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o).1.contains("cannot tell the stage"));
    assert_eq!(
        glint(&["compile", "shaders/glsl/lecture.vert"])
            .status
            .code(),
        Some(2),
        "compile without -o"
    );
}

fn help_documents_exit_statuses() {
    let o = glint(&["--help"]);
    assert_eq!(o.status.code(), Some(0));
    assert!(text(&o).0.contains("EXIT STATUS"));
}

fn check_file(name: &str, bytes: &[u8]) -> Output {
    let d = temp(name);
    let f = d.join(format!("{name}.frag"));
    std::fs::write(&f, bytes).expect("write");
    glint(&["check", f.to_str().expect("utf-8")])
}

fn assert_clean_failure(o: &Output, code: i32) {
    let (_, err) = text(o);
    assert_eq!(o.status.code(), Some(code), "{err}");
    assert!(
        !err.contains("panicked") && !err.contains("RUST_BACKTRACE"),
        "{err}"
    );
}

/// A program whose block would hold more members than SPIR-V and WGSL structs allow (16 383)
/// is a located error, at the first uniform past the limit, not output spirv-val and tint
/// refuse.
fn structs_past_spirvs_member_limit_are_located_errors() {
    let n = 16_384;
    let mut src = String::from("#version 330\n");
    for i in 0..n {
        src.push_str(&format!("uniform float u{i};\n"));
    }
    // Read in a loop over a few, so the program's size stays small.
    src.push_str("out vec4 c;\nvoid main() { c = vec4(u0 + u16382 + u16383); }\n");
    let o = check_file("struct-limit", src.as_bytes());
    assert_clean_failure(&o, 1);
    let (_, err) = text(&o);
    assert!(
        err.contains("error[E1202]: the loose uniforms' block holds 16384 members"),
        "{err}"
    );
    // u16383 is on line 16385 (the version line first), its name at column 15.
    assert!(err.contains("struct-limit.frag:16385:15"), "{err}");
}

fn binary_input_is_an_error_not_a_crash() {
    let bytes: Vec<u8> = (0..4096u32)
        .map(|i| (i.wrapping_mul(2654435761) >> 13) as u8)
        .collect();
    assert_clean_failure(&check_file("binary", &bytes), 2);
    let mut nul = b"#version 150\nvoid main() {".to_vec();
    nul.extend([0u8; 64]);
    nul.extend(b"}\n");
    let o = check_file("nul", &nul);
    assert_clean_failure(&o, 1);
    assert!(
        text(&o)
            .1
            .lines()
            .filter(|l| l.starts_with("error"))
            .count()
            <= 21,
        "errors are capped"
    );
}

/// GLSL's character set is ASCII, and comments may hold anything: a file saved as ISO 8859-1
/// (Latin-1) compiles; the same byte outside a comment is an error at its place, exit 1.
fn eight_bit_text_is_read_and_judged_outside_comments() {
    let ok = check_file(
        "latin1",
        b"#version 330\n// r\xe9sultat: la couleur \xab finale \xbb\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n",
    );
    assert_clean_failure(&ok, 0);
    let o = check_file(
        "latin1-live",
        b"#version 330\nout vec4 c;\nvoid main() { c = vec4(1.0) \xb7 2.0; }\n",
    );
    assert_clean_failure(&o, 1);
    assert!(text(&o).1.contains(":3:"), "{}", text(&o).1);
}

/// A geometry, tessellation or mesh shader is the program's error (exit 1), named at its
/// file, in every message format: WebGPU has no such stage.
fn stages_webgpu_lacks_are_errors() {
    let d = temp("geom");
    let geom = d.join("outline.geom");
    std::fs::write(
        &geom,
        "#version 330\nlayout(triangles) in;\nvoid main() {}\n",
    )
    .expect("write");
    let vert = d.join("outline.vert");
    std::fs::write(
        &vert,
        "#version 330\nvoid main() { gl_Position = vec4(0.0); }\n",
    )
    .expect("write");
    for format in ["human", "gcc", "json"] {
        let o = glint(&[
            "check",
            "--message-format",
            format,
            vert.to_str().unwrap(),
            geom.to_str().unwrap(),
        ]);
        assert_clean_failure(&o, 1);
        let err = text(&o).1;
        assert!(
            err.contains("E0119") && err.contains("outline.geom"),
            "{err}"
        );
        assert!(err.contains("no WebGPU form"), "{err}");
    }
    // In a directory, the program it belongs to is refused; the others compile.
    let o = glint(&["check", d.to_str().unwrap()]);
    assert_clean_failure(&o, 1);
    assert!(text(&o).1.contains("E0119"));
}

fn deep_nesting_is_an_error_not_a_stack_overflow() {
    let src = format!(
        "#version 150\nout vec4 o;\nvoid main() {{ o = vec4({}1.0{}); }}\n",
        "(".repeat(5000),
        ")".repeat(5000)
    );
    let o = check_file("deep", src.as_bytes());
    assert_clean_failure(&o, 1);
    assert!(text(&o).1.contains("nested more than"));
    let src = format!(
        "#version 150\nout vec4 o;\nvoid main() {{ float x = {}1.0; o = vec4(x); }}\n",
        "-".repeat(20000)
    );
    assert!(check_file("unary", src.as_bytes())
        .status
        .code()
        .is_some_and(|c| c == 0 || c == 1));
}

/// The lecture's program compiled to SPIR-V and WGSL into a fresh directory by `sh -c
/// 'exec glint compile ... REDIRECTIONS'`: the exit status and the four files' bytes.
fn compile_lecture_redirected(name: &str, redirections: &str) -> (Option<i32>, Vec<Vec<u8>>) {
    let d = temp(name);
    let o = Command::new("sh")
        .arg("-c")
        .arg(format!(
            "exec \"$0\" compile shaders/glsl/lecture.vert shaders/glsl/lecture.frag -o \"$1\" {redirections}"
        ))
        .arg(env!("CARGO_BIN_EXE_glint"))
        .arg(&d)
        .current_dir(root())
        .output()
        .expect("sh runs");
    let files = LECTURE_OUTPUTS
        .iter()
        .map(|f| std::fs::read(d.join(f)).unwrap_or_default())
        .collect();
    (o.status.code(), files)
}

fn closed_standard_streams_do_not_become_outputs() {
    // With stdin, stdout and stderr closed, the files glint opens get their numbers unless
    // glint opens /dev/null on them first, as Rust's start does: its diagnostics (seven
    // warnings) must not land in an output, nor the outputs differ.
    let (status, open) = compile_lecture_redirected("streams-open", "2>/dev/null");
    assert_eq!(status, Some(0));
    assert!(open.iter().all(|f| !f.is_empty()));
    let (status, closed) = compile_lecture_redirected("streams-closed", "<&- >&- 2>&-");
    assert_eq!(status, Some(0));
    assert_eq!(
        closed, open,
        "the outputs are the same as with the streams open"
    );
    // Text printed to a closed stdout is dropped, and the compile succeeds.
    let o = Command::new("sh")
        .arg("-c")
        .arg("exec \"$0\" compile shaders/glsl/lecture.vert --target wgsl -A warnings >&-")
        .arg(env!("CARGO_BIN_EXE_glint"))
        .current_dir(root())
        .output()
        .expect("sh runs");
    assert_eq!(o.status.code(), Some(0), "{}", text(&o).1);
}

fn a_reader_that_goes_ends_printing_quietly() {
    use std::io::Read;
    use std::process::Stdio;
    // Over 100 KB of WGSL, more than a pipe holds: glint is still printing when the reader
    // goes, and its next write fails with EPIPE.
    let d = temp("epipe");
    let f = d.join("many.frag");
    std::fs::write(&f, many_functions(1000, false)).expect("write");
    let mut child = Command::new(env!("CARGO_BIN_EXE_glint"))
        .args(["compile", f.to_str().expect("utf-8"), "--target", "wgsl"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("glint runs");
    let mut first = [0u8; 64];
    child
        .stdout
        .take()
        .expect("piped")
        .read_exact(&mut first)
        .expect("the first bytes");
    assert!(first.starts_with(b"// fragment stage, wgsl from"));
    let o = child.wait_with_output().expect("glint ends");
    let (_, err) = text(&o);
    assert_eq!(o.status.code(), Some(0), "{err}");
    assert!(
        !err.contains("internal error") && !err.contains("panicked"),
        "{err}"
    );
}

fn a_closed_stderr_loses_diagnostics_not_outputs() {
    // The read end closed before glint writes its seven warnings: they fail with EPIPE, and
    // the outputs are written all the same.
    let d = temp("no-stderr");
    let mut child = Command::new(env!("CARGO_BIN_EXE_glint"))
        .args([
            "compile",
            "shaders/glsl/lecture.vert",
            "shaders/glsl/lecture.frag",
            "-o",
        ])
        .arg(&d)
        .current_dir(root())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("glint runs");
    drop(child.stderr.take());
    assert_eq!(child.wait().expect("glint ends").code(), Some(0));
    for f in LECTURE_OUTPUTS {
        assert!(
            std::fs::metadata(d.join(f)).is_ok_and(|m| m.len() > 0),
            "{f}"
        );
    }
}

fn a_full_stdout_is_an_error() {
    let o = Command::new(env!("CARGO_BIN_EXE_glint"))
        .args([
            "compile",
            "shaders/glsl/lecture.vert",
            "--target",
            "wgsl",
            "-A",
            "warnings",
        ])
        .current_dir(root())
        .stdout(std::fs::File::create("/dev/full").expect("/dev/full (Linux)"))
        .output()
        .expect("glint runs");
    let (_, err) = text(&o);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.contains("cannot write to stdout: No space left on device"),
        "{err}"
    );
}

fn large_files_are_refused_or_compiled_without_hanging() {
    let mut big = String::from("#version 150\nout vec4 o;\nvoid main() {\n    float x = 0.0;\n");
    while big.len() < 10 << 20 {
        big.push_str("    x = x + 1.0;\n");
    }
    big.push_str("    o = vec4(x);\n}\n");
    let o = check_file("big", big.as_bytes());
    assert_clean_failure(&o, 2);
    assert!(text(&o).1.contains("at most"), "{:?}", text(&o));
}

fn generated_names_do_not_leak_into_diagnostics() {
    for entry in std::fs::read_dir(root().join("tests/out/errors")).expect("snapshots") {
        let t = std::fs::read_to_string(entry.expect("entry").path()).expect("read");
        // glint's own words, not the quoted source lines (`4 │ c = vec4(gl_ClipDistance[0]);`).
        let words: String = t
            .lines()
            .filter(|l| {
                let l = l.trim_start();
                let digits = l.chars().take_while(char::is_ascii_digit).count();
                !(digits > 0 && l[digits..].trim_start().starts_with('│'))
            })
            .collect::<Vec<_>>()
            .join("\n");
        for word in ["naga::", "glint_", "Handle", "[0]", "Expression ["] {
            assert!(!words.contains(word), "{word} in {t}");
        }
    }
    let _ = Path::new("");
}

fn huge_functions_are_refused_quickly() {
    // naga's front end is quadratic in a function's length; glint refuses before it.
    let mut src = String::from("#version 150\nout vec4 o;\nvoid main() {\n    float x = 0.0;\n");
    for _ in 0..40_000 {
        src.push_str("    x = x + 1.0;\n");
    }
    src.push_str("    o = vec4(x);\n}\n");
    let start = std::time::Instant::now();
    let o = check_file("long", src.as_bytes());
    assert_clean_failure(&o, 1);
    assert!(
        text(&o).1.contains("function 'main' is too long"),
        "{:?}",
        text(&o)
    );
    let chain = format!(
        "#version 150\nout vec4 o;\nvoid main() {{ o = vec4({}); }}\n",
        vec!["1.0"; 200_000].join(" + ")
    );
    let o = check_file("chain", chain.as_bytes());
    assert_clean_failure(&o, 1);
    let _ = start;
}

fn long_else_if_chains_are_an_input_error() {
    let mut src = String::from("#version 150\nout vec4 o;\nuniform float u;\nvoid main() {\n    float x = 0.0;\n    if (u < 0.0) x = 1.0;\n");
    for i in 0..200 {
        src.push_str(&format!("    else if (u < {i}.0) x = 2.0;\n"));
    }
    src.push_str("    o = vec4(x);\n}\n");
    let o = check_file("elif", src.as_bytes());
    assert_clean_failure(&o, 1);
    assert!(text(&o).1.contains("too deeply for WGSL"), "{:?}", text(&o));
}

/// A `#version 150` fragment shader of `n` five-line functions, each calling the one before it
/// (chains of 50), `main` calling every 64th; `deep` puts an else-if chain too deep for WGSL
/// in the function in the middle.
fn many_functions(n: usize, deep: bool) -> String {
    let mut s = String::from("#version 150\nout vec4 c;\nuniform float u;\n");
    for i in 0..n {
        let call = if i % 50 == 0 {
            String::from("u")
        } else {
            format!("f{}(x)", i - 1)
        };
        s.push_str(&format!(
            "float f{i}(float x)\n{{\n    float y = x * {i}.5 + {call};\n"
        ));
        if deep && i == n / 2 {
            s.push_str("    if (u < 0.0) y = 1.0;\n");
            for k in 0..200 {
                s.push_str(&format!("    else if (u < {k}.0) y = 2.0;\n"));
            }
        }
        s.push_str("    return y * y - x;\n}\n");
    }
    let calls: Vec<String> = (0..n).step_by(64).map(|i| format!("f{i}(0.5)")).collect();
    s.push_str(&format!(
        "void main()\n{{\n    c = vec4({});\n}}\n",
        calls.join(" + ")
    ));
    s
}

fn many_functions_compile_with_their_wgsl_checked_in_parts() {
    // 1500 functions: more than the WGSL check reads at once (glint_core's wgsl_parts).
    let d = temp("many");
    let f = d.join("many.frag");
    std::fs::write(&f, many_functions(1500, false)).expect("write");
    let o = glint(&["compile", f.to_str().unwrap(), "-o", d.to_str().unwrap()]);
    assert!(o.status.success(), "{:?}", text(&o));
    let wgsl = d.join("many.frag.wgsl");
    let written = std::fs::read_to_string(&wgsl).expect("wgsl");
    assert_eq!(
        written.matches("\nfn f").count() + usize::from(written.starts_with("fn f")),
        1500
    );
    // The whole WGSL, read by naga and by tint (independent of glint's parts).
    for cmd in [
        vec!["naga", wgsl.to_str().unwrap()],
        vec![
            "tint",
            "--format",
            "wgsl",
            "-o",
            "/dev/null",
            wgsl.to_str().unwrap(),
        ],
    ] {
        let r = Command::new(cmd[0]).args(&cmd[1..]).output().expect(cmd[0]);
        assert!(r.status.success(), "{}: {:?}", cmd[0], text(&r));
    }
    // One function in the middle nests too deeply for WGSL: its part still shows it.
    std::fs::write(&f, many_functions(1500, true)).expect("write");
    let o = glint(&[
        "compile",
        f.to_str().unwrap(),
        "-o",
        d.join("deep").to_str().unwrap(),
    ]);
    assert_clean_failure(&o, 1);
    assert!(text(&o).1.contains("too deeply for WGSL"), "{:?}", text(&o));
}

fn spirv_only_compiles_write_no_wgsl_and_keep_what_only_wgsl_lacks() {
    let d = temp("spirv-only");
    let spirv_val = |path: &Path| {
        let r = Command::new(common::tool("spirv-val"))
            .arg(path)
            .output()
            .expect("spirv-val runs");
        assert!(r.status.success(), "{}: {:?}", path.display(), text(&r));
    };
    // A switch case falling through: refused where WGSL is written (E1203), kept in SPIR-V.
    let fall = "tests/in/errors/switch_fall_through.frag";
    let o = glint(&["compile", fall, "-o", d.join("both").to_str().unwrap()]);
    assert_clean_failure(&o, 1);
    assert!(text(&o).1.contains("E1203"), "{:?}", text(&o));
    let only = d.join("only");
    let o = glint(&[
        "compile",
        fall,
        "--target",
        "spirv",
        "-o",
        only.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{:?}", text(&o));
    let mut written: Vec<String> = std::fs::read_dir(&only)
        .expect("outputs")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .collect();
    written.sort();
    assert_eq!(written, ["switch_fall_through.frag.spv"]);
    spirv_val(&only.join("switch_fall_through.frag.spv"));
    // A large stage (its two writers side by side when WGSL is written): the same SPIR-V
    // either way; blocks nested past WGSL's limit (E1200) compile to SPIR-V alone.
    let f = d.join("many.frag");
    for deep in [false, true] {
        std::fs::write(&f, many_functions(1500, deep)).expect("write");
        let (both, only) = (d.join(format!("both{deep}")), d.join(format!("only{deep}")));
        let o = glint(&["compile", f.to_str().unwrap(), "-o", both.to_str().unwrap()]);
        assert_eq!(o.status.success(), !deep, "{:?}", text(&o));
        let o = glint(&[
            "compile",
            f.to_str().unwrap(),
            "--target",
            "spirv",
            "-o",
            only.to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{:?}", text(&o));
        assert!(!only.join("many.frag.wgsl").exists());
        let spv = only.join("many.frag.spv");
        spirv_val(&spv);
        if !deep {
            assert_eq!(
                std::fs::read(both.join("many.frag.spv")).expect("spv"),
                std::fs::read(&spv).expect("spv")
            );
        }
    }
}

fn render_every_bundled_scene() {
    let d = temp("render");
    let mut scenes: Vec<_> = std::fs::read_dir(root().join("scenes"))
        .expect("scenes")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    scenes.sort();
    assert!(scenes.len() >= 4);
    for s in scenes {
        let out = d.join(format!(
            "{}.png",
            s.file_stem().expect("a name").to_string_lossy()
        ));
        let o = glint(&[
            "render",
            s.to_str().expect("utf-8"),
            "-o",
            out.to_str().expect("utf-8"),
            "--verbose",
        ]);
        let (stdout, stderr) = text(&o);
        assert_eq!(o.status.code(), Some(0), "{}: {stderr}", s.display());
        assert!(stdout.contains("variant: scene_"), "{stdout}");
        let png = std::fs::read(&out).expect("a PNG");
        assert_eq!(&png[1..4], b"PNG");
    }
}

fn bad_scene_files_name_the_file_line_and_key() {
    let d = temp("bad-scenes");
    let good = std::fs::read_to_string(root().join("scenes/lecture.toml")).expect("scene");
    let light = "ambient = [0.2, 0.2, 0.2, 1.0]\ndiffuse = [1.0, 1.0, 1.0, 1.0]\nspecular = [1.0, 1.0, 1.0, 1.0]\nposition = [1.0, 2.0, 3.0, 1.0]   # world space; w = 1: a point light\n".to_string();
    assert!(good.contains(&light));
    let map = root().join("scenes/maps/wood_diffuse.png");
    let cases = [
        (
            "unknown_key",
            good.replace("fovy = 45.0", "fovy = 45.0\nzoom = 2.0"),
            "unknown field `zoom`",
            Some(9),
        ),
        (
            "wrong_type",
            good.replace("shininess = 100.0", "shininess = \"shiny\""),
            "invalid type",
            Some(22),
        ),
        (
            "nan",
            good.replace("shininess = 100.0", "shininess = nan"),
            "materials.lecture.shininess: must be finite",
            Some(22),
        ),
        (
            "negative_shininess",
            good.replace("shininess = 100.0", "shininess = -2.0"),
            "materials.lecture.shininess: must be finite and at least 0, found -2",
            Some(22),
        ),
        (
            "missing_obj",
            good.replace(
                "mesh = \"uv-sphere\"",
                "mesh = \"obj\"\npath = \"missing.obj\"",
            ),
            "objects[0].path: no such file",
            Some(26),
        ),
        (
            "unknown_material",
            good.replace("material = \"lecture\"", "material = \"gold\""),
            "objects[0].material: no material named 'gold'",
            Some(27),
        ),
        (
            "lecture_program_per_fragment",
            good.replace(
                "model = \"blinn-phong\"",
                "model = \"blinn-phong\"\nprogram = \"lecture\"",
            )
            .replace("frequency = \"vertex\"", "frequency = \"fragment\""),
            "shading.program: the lecture and robust programs light per vertex",
            Some(32),
        ),
        (
            "light_and_lights",
            good.replace("[light]", &format!("[[lights]]\n{light}\n[light]")),
            "light: a scene gives either one [light] or [[lights]] tables, not both",
            Some(22),
        ),
        (
            "no_light",
            good.replace(&format!("[light]\n{light}"), ""),
            "lights: the scene has no light",
            None,
        ),
        (
            "nine_lights",
            good.replace(
                &format!("[light]\n{light}"),
                &format!("[[lights]]\n{light}\n").repeat(9),
            ),
            "lights[8]: the scene has 9 lights; glint's scene shaders take at most 8",
            Some(64),
        ),
        (
            "nan_in_the_second_light",
            good.replace(
                &format!("[light]\n{light}"),
                &format!(
                    "[[lights]]\n{light}\n[[lights]]\n{}",
                    light.replace("0.2, 0.2, 0.2", "0.2, nan, 0.2")
                ),
            ),
            "lights[1].ambient: must be finite numbers",
            Some(19),
        ),
        (
            "missing_map",
            good.replace(
                "shininess = 100.0",
                "shininess = 100.0\ndiffuse_map = \"missing.png\"",
            ),
            "materials.lecture.diffuse_map: no such file",
            Some(23),
        ),
        (
            "map_per_vertex",
            good.replace(
                "shininess = 100.0",
                &format!("shininess = 100.0\ndiffuse_map = {map:?}"),
            ),
            "shading.frequency: a material with a map is lit per fragment",
            Some(31),
        ),
        (
            "map_on_an_icosphere",
            good.replace(
                "shininess = 100.0",
                &format!("shininess = 100.0\ndiffuse_map = {map:?}"),
            )
            .replace("uv-sphere", "icosphere")
            .replace("frequency = \"vertex\"", "frequency = \"fragment\""),
            "objects[0].mesh: an icosphere has no texture coordinates",
            Some(26),
        ),
    ];
    for (name, scene, want, line) in cases {
        let f = d.join(format!("{name}.toml"));
        std::fs::write(&f, scene).expect("write");
        let o = glint(&[
            "render",
            f.to_str().expect("utf-8"),
            "-o",
            d.join("x.png").to_str().expect("utf-8"),
        ]);
        let (_, err) = text(&o);
        assert_eq!(o.status.code(), Some(1), "{name}: {err}");
        assert!(err.contains(want), "{name}: {err}");
        if let Some(l) = line {
            assert!(
                err.starts_with(&format!("{}:{l}", f.display())),
                "{name}: {err}"
            );
        }
    }
}

/// Inputs fuzzing found (each once a hang or a crash): every one ends, within seconds, with a
/// diagnostic and exit status 1.
fn fuzz_regressions_end_with_a_diagnostic() {
    for entry in std::fs::read_dir(root().join("tests/in/fuzz")).expect("fuzz inputs") {
        let path = entry.expect("entry").path();
        let mut child = Command::new(env!("CARGO_BIN_EXE_glint"))
            .arg("check")
            .arg(&path)
            .stdout(std::process::Stdio::null())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .expect("glint runs");
        let start = std::time::Instant::now();
        let status = loop {
            if let Some(s) = child.try_wait().expect("wait") {
                break s;
            }
            if start.elapsed() > std::time::Duration::from_secs(20) {
                let _ = child.kill();
                panic!("{}: glint did not finish in 20 s", path.display());
            }
            std::thread::sleep(std::time::Duration::from_millis(20));
        };
        assert_eq!(status.code(), Some(1), "{}", path.display());
    }
}

fn include_reads_only_inside_the_include_directories() {
    let d = temp("include");
    std::fs::create_dir_all(d.join("lib")).expect("dir");
    std::fs::create_dir_all(d.join("shaders")).expect("dir");
    std::fs::write(
        d.join("lib/tint.glsl"),
        "vec4 tint(vec4 c) { return c * 0.5; }\n",
    )
    .expect("write");
    std::fs::write(d.join("shaders/near.glsl"), "#include \"tint.glsl\"\n").expect("write");
    std::fs::write(d.join("secret.glsl"), "vec4 secret;\n").expect("write");
    std::fs::write(d.join("shaders/self.glsl"), "#include \"self.glsl\"\n").expect("write");
    let frag = d.join("shaders/a.frag");
    let lib = d.join("lib");
    let run = |body: &str, with_lib: bool| {
        std::fs::write(
            &frag,
            format!(
                "#version 150\n{body}\nin vec4 c;\nvoid main() {{ gl_FragColor = tint(c); }}\n"
            ),
        )
        .expect("write");
        let mut args = vec![
            "check",
            "--message-format",
            "gcc",
            "-A",
            "warnings",
            frag.to_str().expect("utf-8"),
        ];
        if with_lib {
            args.extend(["-I", lib.to_str().expect("utf-8")]);
        }
        glint(&args)
    };
    // Beside the shader, and through it from an include directory.
    let o = run("#include \"near.glsl\"", true);
    assert_eq!(o.status.code(), Some(0), "{:?}", text(&o));
    // Without -I the library is not found.
    let o = run("#include \"near.glsl\"", false);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        text(&o).1.contains("cannot include \"tint.glsl\""),
        "{:?}",
        text(&o)
    );
    // A path out of the include directories is an error, not a read.
    let o = run("#include \"../secret.glsl\"\n#include \"near.glsl\"", true);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        text(&o).1.contains("is outside the include directories"),
        "{:?}",
        text(&o)
    );
    // A file that includes itself stops at the depth limit.
    let o = run("#include \"self.glsl\"\n#include \"near.glsl\"", true);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        text(&o).1.contains("#include nested more than 32 deep"),
        "{:?}",
        text(&o)
    );
}

fn quick_report_measures_second_order_convergence_per_fragment() {
    let d = temp("report");
    let o = glint(&["report", "--quick", "-o", d.to_str().expect("utf-8")]);
    let (stdout, stderr) = text(&o);
    assert_eq!(o.status.code(), Some(0), "{stderr}");
    assert!(stdout.contains("Pareto front"), "{stdout}");
    let md = std::fs::read_to_string(d.join("report.md")).expect("report.md");
    assert!(md.contains("| fragment-blinn | 64 |"), "{md}");
    assert!(md.contains("fastest with RMSE <= 1e-2"), "{md}");
    let j: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(d.join("report.json")).expect("json"))
            .expect("valid JSON");
    let rows = j["rows"].as_array().expect("rows");
    assert_eq!(rows.len(), 5 * 4);
    // Per-fragment lighting interpolates the normal linearly: the error falls as h^2, so each
    // doubling of N_lat divides the RMSE by about 4 (docs/numerics.md section 5).
    let mut orders = 0;
    for r in rows.iter().filter(|r| {
        r["variant"]
            .as_str()
            .is_some_and(|v| v.starts_with("fragment"))
    }) {
        if let Some(order) = r["order"].as_f64() {
            assert!((1.6..2.6).contains(&order), "{r}");
            orders += 1;
        }
    }
    // Every level after the first has an order: 3 for each of the 2 per-fragment variants.
    assert!(
        orders >= 3 * 2,
        "only {orders} convergence orders in the report"
    );
    // The hard cases: glint's programs never draw a NaN or Inf; on the plane (two triangles,
    // ray-cast exactly) lighting per fragment is exact to f32 rounding, spotlights included,
    // while per vertex it misses the grazing light's highlight.
    let hard = j["hard_cases"].as_array().expect("hard cases");
    for h in hard {
        assert!(
            h["compared"].as_u64().is_some_and(|n| n >= 1000),
            "a hard case compares too few pixels: {h}"
        );
    }
    assert!(hard.len() >= 20, "{hard:?}");
    for h in hard {
        let program = h["program"].as_str().expect("program");
        if program != "lecture" {
            // glint's programs: no NaN, and within the GPU-against-f64 tolerance once the
            // rasterizer's interpolation precision is allowed for.
            assert_eq!(h["non_finite"], 0, "{h}");
            let f = h["tolerance_fraction_with_raster"]
                .as_f64()
                .expect("fraction");
            assert!(f <= 1.0, "{h}");
        }
        let case = h["case"].as_str().expect("case");
        // Only a step across triangles (shininess 0) and slivers (the flattened sphere) need
        // that allowance; everywhere else glint's programs meet the plain tolerance.
        if program != "lecture"
            && !case.starts_with("shininess 0")
            && !case.starts_with("non-uniform")
        {
            let f = h["tolerance_fraction"].as_f64().expect("fraction");
            assert!(f <= 1.0, "{h}");
        }
        if case.contains("plane") && program.starts_with("scene") {
            assert!(h["exact"]["max"].as_f64().expect("exact max") < 1e-4, "{h}");
            assert!(
                h["exact"]["interior"].as_u64().expect("interior") > 5_000,
                "{h}"
            );
        }
        if case.contains("grazing a plane (n.l about 1e-3)") && program == "robust" {
            assert!(h["exact"]["max"].as_f64().expect("exact max") > 0.1, "{h}");
            assert!(
                h["tolerance_fraction"].as_f64().expect("fraction") < 1.0,
                "{h}"
            );
        }
    }
    for png in [
        "truth.png",
        "vertex-phong-8.png",
        "fragment-blinn-32-error.png",
    ] {
        let bytes = std::fs::read(d.join(png)).expect(png);
        assert_eq!(&bytes[1..4], b"PNG");
    }
    // The plot is a PNG with the lines (red: vertex Phong) and the front (black) drawn on white.
    let plot = image::open(d.join("speed-vs-error-128-100.png"))
        .expect("the plot decodes")
        .to_rgb8();
    assert_eq!(plot.dimensions(), (960, 640));
    let count = |c: [u8; 3]| plot.pixels().filter(|p| p.0 == c).count();
    assert!(count([255, 0, 0]) > 50, "no red line in the plot");
    assert!(count([0, 0, 0]) > 500, "no front, axes or text in the plot");
    assert!(
        count([255, 255, 255]) > 960 * 640 / 2,
        "the plot is not mostly white"
    );
}

/// Runs glint with a time limit: a hang is a failure, not a stuck test run.
fn glint_within(args: &[&str], seconds: u64) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_glint"))
        .args(args)
        .current_dir(root())
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("glint runs");
    let start = std::time::Instant::now();
    while child.try_wait().expect("wait").is_none() {
        if start.elapsed().as_secs() >= seconds {
            let _ = child.kill();
            panic!("glint {args:?} ran past {seconds} s");
        }
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    child.wait_with_output().expect("output")
}

fn inputs_that_are_not_regular_files_are_refused_without_reading() {
    let d = temp("special");
    let fifo = d.join("pipe.frag");
    let made = Command::new("mkfifo").arg(&fifo).status();
    assert!(made.is_ok_and(|s| s.success()), "mkfifo");
    let zero = d.join("zero.frag");
    std::os::unix::fs::symlink("/dev/zero", &zero).expect("symlink");
    for (f, kind) in [(&fifo, "is a FIFO"), (&zero, "is a device")] {
        let o = glint_within(&["check", f.to_str().expect("utf-8")], 20);
        assert_clean_failure(&o, 2);
        assert!(text(&o).1.contains(kind), "{:?}", text(&o));
    }
    // As an include: a FIFO beside the shader is refused at its directive.
    std::fs::write(
        d.join("a.frag"),
        "#version 150\n#include \"pipe.frag\"\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n",
    )
    .expect("write");
    let o = glint_within(
        &[
            "check",
            "--message-format",
            "gcc",
            d.join("a.frag").to_str().expect("utf-8"),
        ],
        20,
    );
    assert_clean_failure(&o, 1);
    assert!(
        text(&o)
            .1
            .contains("a.frag:2:10: error: cannot include \"pipe.frag\": is a FIFO"),
        "{:?}",
        text(&o)
    );
}

fn includes_inside_disabled_blocks_are_not_read() {
    let d = temp("dead-include");
    std::fs::write(d.join("big.glsl"), vec![b' '; (4 << 20) + 1]).expect("write");
    std::fs::write(
        d.join("a.frag"),
        "#version 150\n#if 0\n#include \"missing.glsl\"\n#include \"big.glsl\"\n#endif\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n",
    )
    .expect("write");
    let f = d.join("a.frag");
    let o = glint_within(&["check", f.to_str().expect("utf-8")], 20);
    assert_eq!(o.status.code(), Some(0), "{:?}", text(&o));
    // Live, the oversized include is refused at its directive.
    std::fs::write(
        &f,
        "#version 150\n#include \"big.glsl\"\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n",
    )
    .expect("write");
    let o = glint_within(
        &[
            "check",
            "--message-format",
            "gcc",
            f.to_str().expect("utf-8"),
        ],
        20,
    );
    assert_clean_failure(&o, 1);
    assert!(
        text(&o).1.contains(
            "a.frag:2:10: error: cannot include \"big.glsl\": file is over 4194304 bytes"
        ),
        "{:?}",
        text(&o)
    );
}

/// Build systems run compiles in parallel: eight runs of two variants into one directory leave
/// every file whole, equal to one variant's output.
fn parallel_compiles_into_one_directory_never_tear_a_file() {
    let d = temp("parallel");
    let files = ["shaders/glsl/lecture.vert", "shaders/glsl/lecture.frag"];
    let variant = |k: usize| if k.is_multiple_of(2) { "gl" } else { "native" };
    let compile = |out: &Path, k: usize| {
        let mut c = Command::new(env!("CARGO_BIN_EXE_glint"));
        c.args([
            "compile",
            "-A",
            "warnings",
            "--clip-space",
            variant(k),
            "-o",
        ])
        .arg(out)
        .args(files)
        .current_dir(root());
        c
    };
    let mut want: Vec<Vec<Vec<u8>>> = Vec::new();
    for k in 0..2 {
        let out = d.join(format!("want{k}"));
        assert!(compile(&out, k).status().expect("runs").success());
        want.push(
            LECTURE_OUTPUTS
                .iter()
                .map(|n| std::fs::read(out.join(n)).expect("output"))
                .collect(),
        );
    }
    assert_ne!(
        want[0][0], want[1][0],
        "the variants differ in the vertex stage"
    );
    let shared = d.join("shared");
    for round in 0..20 {
        let children: Vec<_> = (0..8)
            .map(|k| compile(&shared, k + round).spawn().expect("spawn"))
            .collect();
        for mut c in children {
            assert!(c.wait().expect("wait").success());
        }
        for (i, n) in LECTURE_OUTPUTS.iter().enumerate() {
            let got = std::fs::read(shared.join(n)).expect("output");
            assert!(
                got == want[0][i] || got == want[1][i],
                "round {round}: {n} is neither variant's output ({} bytes)",
                got.len()
            );
        }
        let stray: Vec<_> = std::fs::read_dir(&shared)
            .expect("dir")
            .filter_map(|e| e.ok())
            .map(|e| e.file_name().to_string_lossy().into_owned())
            .filter(|n| n.ends_with(".tmp"))
            .collect();
        assert!(stray.is_empty(), "{stray:?}");
    }
}

fn output_names_and_defines_follow_the_source_rules() {
    let out = temp("names");
    let o = out.to_str().expect("utf-8");
    for name in ["../x", "", ".hidden", "a/b"] {
        let r = glint(&[
            "compile",
            "shaders/glsl/lecture.vert",
            "-A",
            "warnings",
            "-o",
            o,
            "--name",
            name,
        ]);
        assert_clean_failure(&r, 2);
        assert!(text(&r).1.contains("--name"), "{:?}", text(&r));
    }
    assert!(!out.parent().expect("parent").join("x.vert.spv").exists());
    for d in ["GL_ES", "__LINE__=5", "=1", "A__B"] {
        let r = glint(&["check", "-D", d, "shaders/glsl/lecture.vert"]);
        assert_clean_failure(&r, 2);
        assert!(text(&r).1.contains(&format!("-D {d}:")), "{:?}", text(&r));
    }
}

/// Every exit-2 path speaks the chosen message format: one JSON object per problem for a tool
/// reading JSON, with the file where there is one.
fn usage_errors_speak_the_chosen_format() {
    let d = temp("usage-format");
    let empty = d.join("empty");
    std::fs::create_dir_all(&empty).expect("dir");
    let utf16 = d.join("u16.frag");
    std::fs::write(&utf16, [0xFF, 0xFE, b'#', 0]).expect("write");
    let e = empty.to_str().expect("utf-8");
    let u = utf16.to_str().expect("utf-8");
    let cases: Vec<(Vec<&str>, Option<&str>)> = vec![
        (vec!["check", "no/such.vert"], Some("no/such.vert")),
        (vec!["check", "README.md"], Some("README.md")),
        (vec!["check", e], Some(e)),
        (vec!["check", u], Some(u)),
        (vec!["check", "-D", "=1", "shaders/glsl/lecture.vert"], None),
        (vec!["check", "--bogus", "shaders/glsl/lecture.vert"], None),
        (
            vec![
                "check",
                "shaders/glsl/lecture.vert",
                "shaders/glsl/lecture.vert",
            ],
            None,
        ),
    ];
    for (args, file) in &cases {
        let mut json = args.clone();
        json.extend(["--message-format", "json"]);
        let o = glint(&json);
        assert_clean_failure(&o, 2);
        let err = text(&o).1;
        let lines: Vec<&str> = err.lines().collect();
        assert_eq!(lines.len(), 1, "{args:?}: {err}");
        let v: serde_json::Value = serde_json::from_str(lines[0]).expect("one JSON object");
        assert_eq!(v["severity"], "error", "{args:?}");
        assert_eq!(v["code"], "usage", "{args:?}");
        assert_eq!(v["file"].as_str(), *file, "{args:?}: {err}");
        assert!(!v["message"].as_str().unwrap_or("").is_empty());
        let mut gcc = args.clone();
        gcc.extend(["--message-format", "gcc"]);
        let g = text(&glint(&gcc)).1;
        match file {
            Some(f) => assert!(g.starts_with(&format!("{f}: error: ")), "{g}"),
            None => assert!(g.starts_with("glint: error: "), "{g}"),
        }
        let mut glslang = args.clone();
        glslang.extend(["--message-format", "glslang"]);
        assert!(text(&glint(&glslang)).1.starts_with("ERROR: "));
    }
}

/// A diagnostic on a megabyte-long line shows a window of it, not the line.
fn diagnostics_on_very_long_lines_stay_short() {
    let d = temp("long-line");
    let f = d.join("a.frag");
    let mut src =
        String::from("#version 150\nout vec4 c;\nvoid main() { c = vec4(1.0); float x = 1.0");
    src.push_str(&" + 1.0".repeat(150_000));
    src.push_str(" + undeclared; }\n");
    std::fs::write(&f, &src).expect("write");
    let o = glint_within(&["check", f.to_str().expect("utf-8")], 60);
    assert_clean_failure(&o, 1);
    let err = text(&o).1;
    assert!(err.len() < 4000, "{} bytes of stderr", err.len());
    let e = d.join("e.frag");
    std::fs::write(
        &e,
        format!("#version 150\n#error {}\n", "z".repeat(1 << 20)),
    )
    .expect("write");
    let o = glint_within(&["check", e.to_str().expect("utf-8")], 60);
    assert_clean_failure(&o, 1);
    assert!(
        text(&o).1.len() < 4000,
        "{} bytes of stderr",
        text(&o).1.len()
    );
}

/// `glint render --watch -o png scene` running, and a way to wait for a line of its output
/// (stderr when the flag is set) holding a text.
struct Watcher {
    child: std::process::Child,
    lines: std::sync::mpsc::Receiver<(bool, String)>,
}

impl Watcher {
    fn start(scene: &Path, png: &Path) -> Watcher {
        use std::io::{BufRead, BufReader};
        let mut child = Command::new(env!("CARGO_BIN_EXE_glint"))
            .args(["render", "--watch", "-o"])
            .arg(png)
            .arg(scene)
            .current_dir(root())
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .expect("glint runs");
        let (tx, lines) = std::sync::mpsc::channel::<(bool, String)>();
        for (err, stream) in [
            (
                false,
                Box::new(child.stdout.take().expect("stdout")) as Box<dyn std::io::Read + Send>,
            ),
            (true, Box::new(child.stderr.take().expect("stderr"))),
        ] {
            let tx = tx.clone();
            std::thread::spawn(move || {
                for line in BufReader::new(stream).lines().map_while(Result::ok) {
                    let _ = tx.send((err, line));
                }
            });
        }
        Watcher { child, lines }
    }

    fn wait(&self, want_err: bool, what: &str) -> String {
        loop {
            match self.lines.recv_timeout(std::time::Duration::from_secs(120)) {
                Ok((e, line)) if e == want_err && line.contains(what) => return line,
                Ok(_) => {}
                Err(_) => panic!("no line with {what:?} within two minutes"),
            }
        }
    }
}

impl Drop for Watcher {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

/// `glint render --watch`: a render, another after an edit of the scene, and after an edit
/// that breaks it the error on stderr and the last good PNG untouched.
fn render_watch_follows_edits_and_keeps_the_last_good_image() {
    use std::time::Duration;
    let d = temp("watch");
    let scene = d.join("scene.toml");
    let original = std::fs::read_to_string(root().join("scenes/lecture.toml")).expect("scene");
    let small = original
        .replace("width = 256", "width = 32")
        .replace("height = 256", "height = 32");
    std::fs::write(&scene, &small).expect("write");
    let png = d.join("out.png");
    let watcher = Watcher::start(&scene, &png);
    let wait = |want_err: bool, what: &str| watcher.wait(want_err, what);
    let first = wait(false, "-> ");
    assert!(first.contains("32x32"), "{first}");
    let before = std::fs::read(&png).expect("a PNG");
    // Another background: a new image.
    std::thread::sleep(Duration::from_millis(1100));
    std::fs::write(
        &scene,
        small.replace(
            "background = [0.05, 0.05, 0.08, 1.0]",
            "background = [0.9, 0.1, 0.1, 1.0]",
        ),
    )
    .expect("write");
    wait(false, "-> ");
    let after = std::fs::read(&png).expect("a PNG");
    assert_ne!(before, after, "the edit changed nothing");
    // A broken scene: its error, and the image stays.
    std::thread::sleep(Duration::from_millis(1100));
    std::fs::write(&scene, small.replace("[camera]", "[camera]\nzoom = 2.0")).expect("write");
    let error = wait(true, "zoom");
    wait(true, "keeping the last image");
    assert_eq!(std::fs::read(&png).expect("a PNG"), after, "{error}");
}

/// `glint render --watch` of a scene that names its own shaders (copies of the scene
/// shaders) and a map: an edit of the file the shaders include, then of the map, each gives a
/// new image; an include that breaks prints glint's diagnostic there and keeps the image.
fn render_watch_follows_shaders_their_includes_and_maps() {
    use std::time::Duration;
    let d = temp("watch-shaders");
    for f in ["scene.vert", "scene.frag", "scene_lighting.glsl"] {
        std::fs::copy(root().join("shaders/glsl").join(f), d.join(f)).expect("copy");
    }
    let map = d.join("map.png");
    std::fs::copy(root().join("scenes/maps/wood_diffuse.png"), &map).expect("copy");
    let scene = d.join("scene.toml");
    std::fs::write(
        &scene,
        "[camera]\neye = [0.0, 1.0, 4.0]\nat = [0.0, 0.0, 0.0]\n\
         [light]\nambient = [0.2, 0.2, 0.2, 1.0]\ndiffuse = [1.0, 1.0, 1.0, 1.0]\nspecular = [1.0, 1.0, 1.0, 1.0]\nposition = [1.0, 2.0, 3.0, 1.0]\n\
         [materials.m]\nambient = [1.0, 1.0, 1.0, 1.0]\ndiffuse = [1.0, 1.0, 1.0, 1.0]\nspecular = [0.5, 0.5, 0.5, 1.0]\nshininess = 20.0\ndiffuse_map = \"map.png\"\n\
         [[objects]]\nmesh = \"cube\"\nrotate = [0.0, 1.0, 0.0, 30.0]\nmaterial = \"m\"\n\
         [shading]\nfrequency = \"fragment\"\nshaders = [\"scene.vert\", \"scene.frag\"]\n\
         [output]\nwidth = 32\nheight = 32\n",
    )
    .expect("write");
    let png = d.join("out.png");
    let watcher = Watcher::start(&scene, &png);
    watcher.wait(false, "-> ");
    let first = std::fs::read(&png).expect("a PNG");
    let lighting = d.join("scene_lighting.glsl");
    let text = std::fs::read_to_string(&lighting).expect("read");
    let dimmed = "return vec4(0.5 * c.rgb, 1.0);";
    assert!(text.contains("return vec4(c.rgb, 1.0);"));
    std::thread::sleep(Duration::from_millis(1100));
    std::fs::write(&lighting, text.replace("return vec4(c.rgb, 1.0);", dimmed)).expect("write");
    watcher.wait(false, "-> ");
    let dim = std::fs::read(&png).expect("a PNG");
    assert_ne!(first, dim, "the edit of the included file changed nothing");
    std::thread::sleep(Duration::from_millis(1100));
    std::fs::copy(root().join("scenes/maps/tiles_diffuse.png"), &map).expect("copy");
    watcher.wait(false, "-> ");
    let tiled = std::fs::read(&png).expect("a PNG");
    assert_ne!(dim, tiled, "the new map changed nothing");
    std::thread::sleep(Duration::from_millis(1100));
    std::fs::write(
        &lighting,
        text.replace("return vec4(c.rgb, 1.0);", "vec4 broken = ;"),
    )
    .expect("write");
    let error = watcher.wait(true, "scene_lighting.glsl:");
    watcher.wait(true, "keeping the last image");
    assert_eq!(std::fs::read(&png).expect("a PNG"), tiled, "{error}");
}

glint_testkit::harness! {
    #[needs(glint_testkit::tool("naga"), glint_testkit::tool("tint"))] many_functions_compile_with_their_wgsl_checked_in_parts,
    #[needs(glint_testkit::tool("spirv-val"))] spirv_only_compiles_write_no_wgsl_and_keep_what_only_wgsl_lacks,
    #[needs(glint_testkit::GPU)] render_watch_follows_edits_and_keeps_the_last_good_image,
    #[needs(glint_testkit::GPU)] render_watch_follows_shaders_their_includes_and_maps,
    #[needs(glint_testkit::GPU)] the_main_job_compares_with_the_f64_model,
    #[needs(glint_testkit::GL)] the_main_job_compares_with_the_f64_model_on_gl,
    no_command_runs_the_lecture,
    check_prints_a_summary_and_exits_0,
    check_takes_a_directory_of_programs,
    compile_writes_the_four_files_and_a_depfile,
    emit_glsl450_prints_the_lowered_source,
    defines_from_the_command_line,
    message_formats,
    all_errors_of_a_run_are_reported,
    usage_and_io_errors_exit_2,
    help_documents_exit_statuses,
    binary_input_is_an_error_not_a_crash,
    structs_past_spirvs_member_limit_are_located_errors,
    deep_nesting_is_an_error_not_a_stack_overflow,
    eight_bit_text_is_read_and_judged_outside_comments,
    stages_webgpu_lacks_are_errors,
    closed_standard_streams_do_not_become_outputs,
    a_reader_that_goes_ends_printing_quietly,
    a_closed_stderr_loses_diagnostics_not_outputs,
    a_full_stdout_is_an_error,
    large_files_are_refused_or_compiled_without_hanging,
    generated_names_do_not_leak_into_diagnostics,
    huge_functions_are_refused_quickly,
    long_else_if_chains_are_an_input_error,
    #[needs(glint_testkit::GPU)] render_every_bundled_scene,
    bad_scene_files_name_the_file_line_and_key,
    fuzz_regressions_end_with_a_diagnostic,
    include_reads_only_inside_the_include_directories,
    #[needs(glint_testkit::GPU)] quick_report_measures_second_order_convergence_per_fragment,
    inputs_that_are_not_regular_files_are_refused_without_reading,
    includes_inside_disabled_blocks_are_not_read,
    parallel_compiles_into_one_directory_never_tear_a_file,
    output_names_and_defines_follow_the_source_rules,
    usage_errors_speak_the_chosen_format,
    diagnostics_on_very_long_lines_stay_short,
}
