//! Times each stage of lowering on the lecture's program: `cargo run --release -p glint-compat --example phase_times`.
//! `-- --lower-only N` times N calls of `lower_program` alone (after N / 10 to warm up); under
//! `valgrind --tool=callgrind` that counts instructions, (Ir - 0.3 M) / (1.1 N) a lowering.

#![allow(clippy::print_stdout)]

use std::time::Instant;

use glint_compat::{lex, lower_program, parse, pp, Files, Options, Span, Stage};

const VERT: &str = include_str!("../../../shaders/glsl/lecture.vert");
const FRAG: &str = include_str!("../../../shaders/glsl/lecture.frag");

fn time(name: &str, n: u32, mut f: impl FnMut()) {
    for _ in 0..n / 10 {
        f();
    }
    let t = Instant::now();
    for _ in 0..n {
        f();
    }
    println!(
        "{name:<28} {:>8.2} us",
        t.elapsed().as_secs_f64() * 1e6 / n as f64
    );
}

fn main() {
    let mut files = Files::new();
    let inputs = [
        files.add_stage("lecture.vert", VERT, Stage::Vertex),
        files.add_stage("lecture.frag", FRAG, Stage::Fragment),
    ];
    let (v, f) = (inputs[0].file, inputs[1].file);
    let n = 20_000;
    let args: Vec<String> = std::env::args().collect();
    if args.get(1).is_some_and(|a| a == "--lower-only") {
        // `--lower-only N`: N timed calls (after N / 10 to warm up), for counting instructions
        // under valgrind.
        let calls = args.get(2).and_then(|a| a.parse().ok()).unwrap_or(n * 5);
        time("lower_program (everything)", calls, || {
            std::hint::black_box(
                lower_program(&files, &inputs, &Options::default()).expect("lowers"),
            );
        });
        return;
    }
    time("lex (both files)", n, || {
        let mut d = Vec::new();
        std::hint::black_box(lex::lex(v, VERT, &mut d));
        std::hint::black_box(lex::lex(f, FRAG, &mut d));
    });
    time("preprocess (incl. lex)", n, || {
        let mut d = Vec::new();
        std::hint::black_box(pp::preprocess(v, VERT, Stage::Vertex, &[], &mut d));
        std::hint::black_box(pp::preprocess(f, FRAG, Stage::Fragment, &[], &mut d));
    });
    let mut d = Vec::new();
    let pv = pp::preprocess(v, VERT, Stage::Vertex, &[], &mut d);
    let pf = pp::preprocess(f, FRAG, Stage::Fragment, &[], &mut d);
    time("parse", n, || {
        let mut d = Vec::new();
        std::hint::black_box(parse::parse(&pv.tokens, Span::new(v, 0, 0), &mut d));
        std::hint::black_box(parse::parse(&pf.tokens, Span::new(f, 0, 0), &mut d));
    });
    time("lower_program (everything)", n, || {
        std::hint::black_box(lower_program(&files, &inputs, &Options::default()).expect("lowers"));
    });
}
