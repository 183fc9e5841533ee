//! glint's one constant evaluator (`glint_compat::consteval`) on arbitrary expressions: alone,
//! and in every place that asks it (`#if`, array sizes, layout locations and bindings, constant
//! initializers). It must give a value or a located error: no panic (overflow checks are on
//! with `-a`), no stack overflow, no hang.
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
    let mut diags = Vec::new();
    let toks = glint_compat::lex::lex(glint_compat::FileId(0), &e, &mut diags);
    if let Err(err) = glint_compat::consteval::eval(&toks, "constant expression", |_| Ok(1)) {
        assert!(err.at <= toks.len());
    }
    let mut files = glint_compat::Files::new();
    let input = files.add_stage("a.vert", src, glint_compat::Stage::Vertex);
    let _ = glint_compat::lower_program(&files, &[input], &glint_compat::Options::default());
});
