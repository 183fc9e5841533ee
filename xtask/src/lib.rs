//! glint's project tasks, as a library so that tests run the very code `cargo xtask` runs.
//!
//! [`build_playground`] builds the playground site (crates/glint-wasm for
//! `wasm32-unknown-unknown` in release, wasm-bindgen's `--target web` glue, the page of
//! `crates/glint-wasm/web/` and the lecture's shaders) into a folder any static web host
//! serves; [`serve`] serves a folder on 127.0.0.1 (std only, GET and HEAD).
//!
//! ```no_run
//! let site = xtask::build_playground(&xtask::BuildOptions::new("target/playground"))?;
//! xtask::serve(&site, std::net::TcpListener::bind("127.0.0.1:8000")?)?;
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

use std::fmt;
use std::io::{BufRead as _, BufReader, Write as _};
use std::net::{TcpListener, TcpStream};
use std::path::{Path, PathBuf};
use std::process::Command;

/// The workspace's root (this crate's parent folder).
pub fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .map_or_else(|| PathBuf::from("."), Path::to_path_buf)
}

/// What went wrong in a task.
#[derive(Debug)]
pub enum Error {
    /// A file or folder could not be read or written.
    Io(PathBuf, std::io::Error),
    /// A tool could not be started or failed: its command and why.
    Tool(String, String),
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::Io(path, e) => write!(f, "{}: {e}", path.display()),
            Error::Tool(cmd, why) => write!(f, "{cmd}: {why}"),
        }
    }
}

impl std::error::Error for Error {}

/// How [`build_playground`] builds.
#[derive(Clone, Debug)]
pub struct BuildOptions {
    /// The site's folder (created; files of earlier builds are replaced).
    pub out: PathBuf,
    /// cargo's target folder for the wasm build; `None`: `target/playground-build` under the
    /// workspace's target folder, apart from the native builds, so that a build from inside
    /// `cargo test` waits on no lock.
    pub target_dir: Option<PathBuf>,
}

impl BuildOptions {
    pub fn new(out: impl Into<PathBuf>) -> Self {
        BuildOptions {
            out: out.into(),
            target_dir: None,
        }
    }
}

/// The wasm-bindgen version the workspace pins (`wasm-bindgen = "=X"` in the root
/// Cargo.toml): the CLI must be the same version.
pub fn pinned_wasm_bindgen() -> Result<String, Error> {
    let manifest = workspace_root().join("Cargo.toml");
    let text = std::fs::read_to_string(&manifest).map_err(|e| Error::Io(manifest.clone(), e))?;
    text.lines()
        .find_map(|l| l.trim().strip_prefix("wasm-bindgen = \"="))
        .and_then(|rest| rest.split('"').next())
        .map(str::to_string)
        .ok_or_else(|| {
            Error::Tool(
                manifest.display().to_string(),
                "no `wasm-bindgen = \"=X\"` pin in [workspace.dependencies]".into(),
            )
        })
}

/// The wasm-bindgen CLI: `$WASM_BINDGEN`, else `wasm-bindgen` on the PATH, else in
/// `~/.cargo/bin`.
fn wasm_bindgen_cli() -> PathBuf {
    if let Some(p) = std::env::var_os("WASM_BINDGEN") {
        return PathBuf::from(p);
    }
    let on_path = std::env::var_os("PATH")
        .map(|paths| std::env::split_paths(&paths).any(|d| d.join("wasm-bindgen").is_file()))
        .unwrap_or(false);
    match std::env::var_os("HOME") {
        Some(home) if !on_path => Path::new(&home).join(".cargo/bin/wasm-bindgen"),
        _ => PathBuf::from("wasm-bindgen"),
    }
}

fn run(cmd: &mut Command) -> Result<String, Error> {
    let shown = format!("{cmd:?}");
    let out = cmd
        .output()
        .map_err(|e| Error::Tool(shown.clone(), e.to_string()))?;
    if !out.status.success() {
        return Err(Error::Tool(
            shown,
            format!("{}\n{}", out.status, String::from_utf8_lossy(&out.stderr)),
        ));
    }
    Ok(String::from_utf8_lossy(&out.stdout).into_owned())
}

/// Builds the site into `options.out` and returns that folder: `index.html`, its CSS and
/// JavaScript, `pkg/` (the .wasm and wasm-bindgen's glue) and `shaders/` (the lecture's
/// program, which the page opens first).
///
/// # Errors
/// cargo or wasm-bindgen fails (a wasm-bindgen of another version than the pinned one is
/// refused, naming both), or a file cannot be copied.
pub fn build_playground(options: &BuildOptions) -> Result<PathBuf, Error> {
    let root = workspace_root();
    let target_dir = match &options.target_dir {
        Some(d) => d.clone(),
        None => std::env::var_os("CARGO_TARGET_DIR")
            .map_or_else(|| root.join("target"), PathBuf::from)
            .join("playground-build"),
    };
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    run(Command::new(cargo)
        .current_dir(&root)
        .args([
            "build",
            "--release",
            "--target",
            "wasm32-unknown-unknown",
            "--package",
            "glint-wasm",
            "--lib",
        ])
        .env("CARGO_TARGET_DIR", &target_dir))?;
    let wasm = target_dir.join("wasm32-unknown-unknown/release/glint_wasm.wasm");

    let pinned = pinned_wasm_bindgen()?;
    let cli = wasm_bindgen_cli();
    let version = run(Command::new(&cli).arg("--version"))?;
    if version.split_whitespace().nth(1) != Some(pinned.as_str()) {
        return Err(Error::Tool(
            cli.display().to_string(),
            format!(
                "is {}, the workspace pins wasm-bindgen {pinned}: cargo install wasm-bindgen-cli --version ={pinned} --locked",
                version.trim()
            ),
        ));
    }
    let out = &options.out;
    let pkg = out.join("pkg");
    std::fs::create_dir_all(&pkg).map_err(|e| Error::Io(pkg.clone(), e))?;
    run(Command::new(&cli)
        .args(["--target", "web", "--no-typescript", "--out-dir"])
        .arg(&pkg)
        .arg(&wasm))?;

    copy_dir(&root.join("crates/glint-wasm/web"), out)?;
    let shaders = out.join("shaders");
    std::fs::create_dir_all(&shaders).map_err(|e| Error::Io(shaders.clone(), e))?;
    for name in ["lecture.vert", "lecture.frag"] {
        let from = root.join("shaders/glsl").join(name);
        std::fs::copy(&from, shaders.join(name)).map_err(|e| Error::Io(from, e))?;
    }
    Ok(out.clone())
}

fn copy_dir(from: &Path, to: &Path) -> Result<(), Error> {
    std::fs::create_dir_all(to).map_err(|e| Error::Io(to.to_path_buf(), e))?;
    let entries = std::fs::read_dir(from).map_err(|e| Error::Io(from.to_path_buf(), e))?;
    for entry in entries {
        let entry = entry.map_err(|e| Error::Io(from.to_path_buf(), e))?;
        let path = entry.path();
        let dest = to.join(entry.file_name());
        if path.is_dir() {
            copy_dir(&path, &dest)?;
        } else {
            std::fs::copy(&path, &dest).map_err(|e| Error::Io(path.clone(), e))?;
        }
    }
    Ok(())
}

/// The Content-Type of a file the site holds.
fn content_type(path: &Path) -> &'static str {
    match path.extension().and_then(|e| e.to_str()) {
        Some("html") => "text/html; charset=utf-8",
        Some("js") => "text/javascript; charset=utf-8",
        Some("css") => "text/css; charset=utf-8",
        Some("wasm") => "application/wasm",
        Some("json") => "application/json",
        Some("png") => "image/png",
        Some("svg") => "image/svg+xml",
        _ => "text/plain; charset=utf-8",
    }
}

/// Serves the files under `dir` to every connection `listener` accepts, one at a time, until
/// accepting fails. Only GET and HEAD; paths with `..` are refused; `/` is `index.html`.
///
/// # Errors
/// The listener fails.
pub fn serve(dir: &Path, listener: TcpListener) -> Result<(), Error> {
    for stream in listener.incoming() {
        let stream = stream.map_err(|e| Error::Io(dir.to_path_buf(), e))?;
        // A client that goes away mid-request costs only its own connection.
        let _ = answer(dir, stream);
    }
    Ok(())
}

fn answer(dir: &Path, stream: TcpStream) -> std::io::Result<()> {
    stream.set_read_timeout(Some(std::time::Duration::from_secs(10)))?;
    let mut reader = BufReader::new(&stream);
    let mut request = String::new();
    reader.read_line(&mut request)?;
    loop {
        let mut header = String::new();
        if reader.read_line(&mut header)? == 0 || header == "\r\n" || header == "\n" {
            break;
        }
    }
    let mut parts = request.split_whitespace();
    let method = parts.next().unwrap_or("");
    let target = parts.next().unwrap_or("/");
    let path = target.split(['?', '#']).next().unwrap_or("/");
    let relative = path.trim_start_matches('/');
    let relative = if relative.is_empty() || relative.ends_with('/') {
        format!("{relative}index.html")
    } else {
        relative.to_string()
    };
    let file = dir.join(&relative);
    let body = if (method == "GET" || method == "HEAD") && !relative.split('/').any(|c| c == "..") {
        std::fs::read(&file).ok()
    } else {
        None
    };
    let mut out = &stream;
    match body {
        Some(body) => {
            write!(
                out,
                "HTTP/1.1 200 OK\r\nContent-Type: {}\r\nContent-Length: {}\r\nCache-Control: no-cache\r\nConnection: close\r\n\r\n",
                content_type(&file),
                body.len()
            )?;
            if method == "GET" {
                out.write_all(&body)?;
            }
        }
        None => {
            let msg = b"not found\n";
            write!(
                out,
                "HTTP/1.1 404 Not Found\r\nContent-Type: text/plain\r\nContent-Length: {}\r\nConnection: close\r\n\r\n",
                msg.len()
            )?;
            out.write_all(msg)?;
        }
    }
    out.flush()
}
