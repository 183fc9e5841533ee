//! `glint lsp` through the protocol, as a process on stdio: the time from sending a change to
//! receiving its diagnostics, for the lecture's fragment shader and a 5 000-line one, and the
//! server's resident memory after thousands of edits. Run with
//! `cargo bench --bench lsp` (the numbers in BENCHMARKS.md).

#![allow(clippy::print_stdout)]

use std::io::{BufRead, BufReader, Read, Write};
use std::path::{Path, PathBuf};
use std::process::{Child, ChildStdin, ChildStdout, Command, Stdio};
use std::time::Instant;

use serde_json::{json, Value};

struct Server {
    child: Child,
    stdin: ChildStdin,
    stdout: BufReader<ChildStdout>,
    next: i64,
}

impl Server {
    fn start(root: &Path) -> Server {
        let mut child = Command::new(env!("CARGO_BIN_EXE_glint"))
            .arg("lsp")
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::null())
            .spawn()
            .expect("glint lsp starts");
        let stdin = child.stdin.take().expect("stdin");
        let stdout = BufReader::new(child.stdout.take().expect("stdout"));
        let mut s = Server {
            child,
            stdin,
            stdout,
            next: 1,
        };
        s.request(
            "initialize",
            json!({ "processId": null, "rootUri": format!("file://{}", root.display()), "capabilities": {} }),
        );
        s.send(&json!({ "jsonrpc": "2.0", "method": "initialized", "params": {} }));
        s
    }

    fn send(&mut self, v: &Value) {
        let body = v.to_string();
        write!(self.stdin, "Content-Length: {}\r\n\r\n{body}", body.len()).expect("write");
        self.stdin.flush().expect("flush");
    }

    fn receive(&mut self) -> Value {
        let mut length = 0;
        loop {
            let mut line = String::new();
            self.stdout.read_line(&mut line).expect("a header");
            let line = line.trim_end();
            if line.is_empty() {
                break;
            }
            if let Some(n) = line.strip_prefix("Content-Length: ") {
                length = n.parse().expect("a length");
            }
        }
        let mut body = vec![0; length];
        self.stdout.read_exact(&mut body).expect("a body");
        serde_json::from_slice(&body).expect("JSON")
    }

    fn request(&mut self, method: &str, params: Value) -> Value {
        let id = self.next;
        self.next += 1;
        self.send(&json!({ "jsonrpc": "2.0", "id": id, "method": method, "params": params }));
        loop {
            let v = self.receive();
            if v["id"] == json!(id) {
                return v;
            }
        }
    }

    /// Sends the text as a change and waits for the diagnostics of `uri`; the seconds between.
    fn change(&mut self, uri: &str, version: i64, text: &str) -> f64 {
        let start = Instant::now();
        self.send(&json!({ "jsonrpc": "2.0", "method": "textDocument/didChange", "params": {
            "textDocument": { "uri": uri, "version": version }, "contentChanges": [{ "text": text }] } }));
        loop {
            let v = self.receive();
            if v["method"] == "textDocument/publishDiagnostics" && v["params"]["uri"] == uri {
                return start.elapsed().as_secs_f64();
            }
        }
    }

    fn rss_kib(&self) -> u64 {
        let status = std::fs::read_to_string(format!("/proc/{}/status", self.child.id()))
            .unwrap_or_default();
        status
            .lines()
            .find_map(|l| l.strip_prefix("VmRSS:"))
            .and_then(|v| v.split_whitespace().next())
            .and_then(|n| n.parse().ok())
            .unwrap_or(0)
    }
}

fn percentile(xs: &mut [f64], p: f64) -> f64 {
    xs.sort_by(f64::total_cmp);
    xs[((xs.len() - 1) as f64 * p).round() as usize]
}

/// Opens `frag` (with `vert` beside it) and changes it `n` times, alternating two texts that
/// differ in one line; prints the median and 90th percentile latency.
fn measure(label: &str, dir: &Path, vert: &str, frag: &str, n: usize) -> Vec<f64> {
    std::fs::write(dir.join("p.vert"), vert).expect("write");
    std::fs::write(dir.join("p.frag"), frag).expect("write");
    let mut s = Server::start(dir);
    let uri = format!("file://{}", dir.join("p.frag").display());
    s.send(
        &json!({ "jsonrpc": "2.0", "method": "textDocument/didOpen", "params": {
        "textDocument": { "uri": uri, "languageId": "glsl", "version": 0, "text": frag } } }),
    );
    loop {
        let v = s.receive();
        if v["method"] == "textDocument/publishDiagnostics" && v["params"]["uri"] == uri {
            break;
        }
    }
    let edited = frag.replacen("void main", "// an edit\nvoid main", 1);
    let mut times = Vec::new();
    let rss_start = s.rss_kib();
    for i in 0..n {
        let text = if i % 2 == 0 { &edited } else { frag };
        times.push(s.change(&uri, i as i64 + 1, text));
    }
    let rss_end = s.rss_kib();
    let mut t = times.clone();
    println!(
        "{label}: {} lines, {n} changes: median {:.2} ms, p90 {:.2} ms; server RSS {} KiB after the first change, {} KiB after the last",
        frag.lines().count(),
        percentile(&mut t, 0.5) * 1e3,
        percentile(&mut t, 0.9) * 1e3,
        rss_start,
        rss_end
    );
    let _ = s.request("shutdown", Value::Null);
    s.send(&json!({ "jsonrpc": "2.0", "method": "exit" }));
    let _ = s.child.wait();
    times
}

fn main() {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let dir = std::env::temp_dir().join(format!("glint-lsp-bench-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("scratch");
    let vert = std::fs::read_to_string(root.join("shaders/glsl/lecture.vert")).expect("lecture");
    let frag = std::fs::read_to_string(root.join("shaders/glsl/lecture.frag")).expect("lecture");
    measure("lecture", &dir, &vert, &frag, 2000);
    // 5 000 lines: 999 small functions of five lines and a main that calls some of them.
    let mut big = String::from("#version 150\nin vec4 color;\nout vec4 fragColor;\n");
    for i in 0..999 {
        big.push_str(&format!(
            "float f{i}(float x)\n{{\n    float y = x * {i}.0 + 1.0;\n    return y * y;\n}}\n"
        ));
    }
    big.push_str("void main()\n{\n    fragColor = color * f1(color.x) * f998(color.y);\n}\n");
    measure("5000 lines", &dir, &vert, &big, 300);
    let _ = std::fs::remove_dir_all(&dir);
}
