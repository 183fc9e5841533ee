//! The whole pipeline: lower, naga's front end, validation, both back ends, the WGSL check,
//! reflection and diagnostic rendering. Nothing may panic (naga's panics are caught and
//! become internal errors, which are allowed), hang or overflow the stack.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Some((&first, rest)) = data.split_first() else { return };
    let text = String::from_utf8_lossy(rest);
    let (a, b) = text.split_once('\u{1}').unwrap_or((&text, ""));
    let mut files = glint_core::Files::new();
    let mut inputs = Vec::new();
    let va = files.add("a.vert", a);
    inputs.push(glint_core::Input { file: va, stage: glint_core::Stage::Vertex });
    if !b.is_empty() || first & 1 == 1 {
        let fb = files.add("b.frag", b);
        inputs.push(glint_core::Input { file: fb, stage: glint_core::Stage::Fragment });
    }
    match glint_core::compile_program(&files, &inputs, &glint_core::Options::default()) {
        Ok(c) => {
            let r = glint_core::reflect::reflect(&c);
            let _ = r.to_text();
            let _ = glint_core::render(&files, &c.warnings, glint_core::MessageFormat::Json, false);
        }
        Err(d) => {
            let _ = glint_core::render(&files, &d, glint_core::MessageFormat::Human, false);
            let _ = glint_core::render(&files, &d, glint_core::MessageFormat::Gcc, false);
        }
    }
});
