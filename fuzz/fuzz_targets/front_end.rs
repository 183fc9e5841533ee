//! The legacy front end alone: preprocess, parse, lower. Nothing may panic or hang.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Some((&first, rest)) = data.split_first() else { return };
    let text = String::from_utf8_lossy(rest);
    let mut files = glint_compat::Files::new();
    // A program of one or two stages: the text split at the first '\u{1}'.
    let (a, b) = text.split_once('\u{1}').unwrap_or((&text, ""));
    let mut inputs = Vec::new();
    let va = files.add("a.vert", a);
    inputs.push(glint_compat::Input { file: va, stage: if first & 1 == 0 { glint_compat::Stage::Vertex } else { glint_compat::Stage::Fragment } });
    if !b.is_empty() && first & 1 == 0 {
        let fb = files.add("b.frag", b);
        inputs.push(glint_compat::Input { file: fb, stage: glint_compat::Stage::Fragment });
    }
    let options = glint_compat::Options {
        defines: if first & 2 != 0 { vec![("SPOT".into(), "1".into())] } else { Vec::new() },
        clip_space: glint_compat::ClipSpace::Auto,
        ..Default::default()
    };
    let _ = glint_compat::lower_program(&files, &inputs, &options);
});
