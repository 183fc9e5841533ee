//! The preprocessor alone on arbitrary text: directives, object- and function-like macros,
//! `##`, nested calls. Its time and memory must stay bounded by its budgets (run with
//! `-rss_limit_mb=512`: a thousand nested function-like macros once took 670 MB).
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    let mut diags = Vec::new();
    let defines = vec![("SPOT".to_string(), "1".to_string())];
    let _ = glint_compat::preprocess(
        glint_compat::FileId(0),
        &text,
        glint_compat::Stage::Fragment,
        &defines,
        &mut diags,
    );
});
