//! Times each stage of lowering on the lecture's program: `cargo run --release -p glint-compat --example phase_times`.

#![allow(clippy::print_stdout)]

use std::time::Instant;

use glint_compat::{lex, lower_program, parse, pp, Files, Input, Options, Span, Stage};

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
    let v = files.add("lecture.vert", VERT);
    let f = files.add("lecture.frag", FRAG);
    let inputs = [
        Input {
            file: v,
            stage: Stage::Vertex,
        },
        Input {
            file: f,
            stage: Stage::Fragment,
        },
    ];
    let n = 20_000;
    if std::env::args().any(|a| a == "--lower-only") {
        time("lower_program (everything)", n * 5, || {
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
