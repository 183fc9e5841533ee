//! `cargo xtask playground [--out DIR] [--serve [PORT]]`: builds the playground site (default
//! `target/playground`) and, with `--serve`, serves it on 127.0.0.1 (port 8000 by default).

#![allow(clippy::print_stdout, clippy::print_stderr)] // the task's binary reports

use std::path::PathBuf;
use std::process::ExitCode;

const USAGE: &str = "usage: cargo xtask playground [--out DIR] [--serve [PORT]]

  --out DIR      where to build the site (default: target/playground)
  --serve [PORT] then serve it on http://127.0.0.1:PORT/ (default 8000)

The folder is a static site: copy it to any web host (it needs .wasm served as
application/wasm, as every common host does).";

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.first().map(String::as_str) != Some("playground") {
        eprintln!("{USAGE}");
        return ExitCode::from(2);
    }
    let mut out = xtask::workspace_root().join("target/playground");
    let mut serve: Option<u16> = None;
    let mut rest = args[1..].iter().peekable();
    while let Some(arg) = rest.next() {
        match arg.as_str() {
            "--out" => match rest.next() {
                Some(dir) => out = PathBuf::from(dir),
                None => {
                    eprintln!("--out needs a folder\n\n{USAGE}");
                    return ExitCode::from(2);
                }
            },
            "--serve" => {
                serve = Some(8000);
                if let Some(port) = rest.peek().and_then(|p| p.parse::<u16>().ok()) {
                    serve = Some(port);
                    rest.next();
                }
            }
            "-h" | "--help" => {
                println!("{USAGE}");
                return ExitCode::SUCCESS;
            }
            other => {
                eprintln!("unknown argument '{other}'\n\n{USAGE}");
                return ExitCode::from(2);
            }
        }
    }
    let site = match xtask::build_playground(&xtask::BuildOptions::new(out)) {
        Ok(site) => site,
        Err(e) => {
            eprintln!("error: {e}");
            return ExitCode::FAILURE;
        }
    };
    println!("built the playground into {}", site.display());
    if let Some(port) = serve {
        let listener = match std::net::TcpListener::bind(("127.0.0.1", port)) {
            Ok(l) => l,
            Err(e) => {
                eprintln!("error: cannot listen on 127.0.0.1:{port}: {e}");
                return ExitCode::FAILURE;
            }
        };
        println!("serving it on http://127.0.0.1:{port}/ (Ctrl-C stops)");
        if let Err(e) = xtask::serve(&site, listener) {
            eprintln!("error: {e}");
            return ExitCode::FAILURE;
        }
    }
    ExitCode::SUCCESS
}
