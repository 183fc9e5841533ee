//! The constant evaluators on arbitrary expressions: the lowering's (array sizes, layout
//! locations and bindings, constant initializers) and the preprocessor's (`#if`). Each must
//! give a value or a located error: no panic (overflow checks are on with `-a`), no stack
//! overflow, no hang.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    // One line of expression text: a newline would end the directive.
    let e: String = String::from_utf8_lossy(data)
        .chars()
        .filter(|c| *c != '\n' && *c != '\r' && *c != '\\')
        .take(4096)
        .collect();
    let src = format!(
        "#version 430\n#if {e}\n#endif\nconst int k = {e};\nlayout(location = {e}) in vec4 p;\nlayout(binding = {e}) uniform sampler2D s;\nout float a[{e}];\nvoid main() {{ gl_Position = p * float(k); }}\n"
    );
    let mut files = glint_compat::Files::new();
    let input = files.add_stage("a.vert", src, glint_compat::Stage::Vertex);
    let _ = glint_compat::lower_program(&files, &[input], &glint_compat::Options::default());
});
