//! Compatibility-profile built-ins (GLSL 110 to 140, and `compatibility` profiles): the
//! textbook generation of shaders reads `gl_ModelViewMatrix`, `gl_Vertex`, `gl_Normal`,
//! `ftransform()` and writes `gl_FrontColor`. WebGPU has no fixed-function state, so each
//! becomes what an application can set: the matrices loose uniforms (in the default block),
//! the vertex attributes inputs, the colours and texture coordinates varyings, each declared
//! where a stage uses it, named `glint_<name>` and shown and reflected under its GLSL name.
//! `ftransform()` is `gl_ModelViewProjectionMatrix * gl_Vertex` (GL's invariance between
//! it and the fixed-function transform is not kept).
//!
//! `gl_TextureMatrix` and `gl_TexCoord` have 4 elements (keeping the varyings within
//! WebGPU's 16). The fixed-function lighting and fog state (`gl_LightSource`,
//! `gl_FrontMaterial`, `gl_LightModel`, `gl_Fog*`) and `gl_ClipVertex` are not taken: they
//! stay the front end's error.

use crate::lex::{Kind, Text, Token};
use crate::version::{Profile, Stage, Version};

/// (built-in, the declaration glint writes for it in the vertex stage, in the fragment stage;
/// "" where the stage has no such built-in). `NAME` is replaced by the declared name.
const BUILTINS: &[(&str, &str, &str)] = &[
    ("gl_BackColor", "varying vec4 NAME;", ""),
    (
        "gl_Color",
        "attribute vec4 NAME;",
        "varying vec4 glint_gl_FrontColor;",
    ),
    ("gl_FrontColor", "varying vec4 NAME;", ""),
    (
        "gl_ModelViewMatrix",
        "uniform mat4 NAME;",
        "uniform mat4 NAME;",
    ),
    (
        "gl_ModelViewProjectionMatrix",
        "uniform mat4 NAME;",
        "uniform mat4 NAME;",
    ),
    ("gl_MultiTexCoord0", "attribute vec4 NAME;", ""),
    ("gl_MultiTexCoord1", "attribute vec4 NAME;", ""),
    ("gl_MultiTexCoord2", "attribute vec4 NAME;", ""),
    ("gl_MultiTexCoord3", "attribute vec4 NAME;", ""),
    ("gl_MultiTexCoord4", "attribute vec4 NAME;", ""),
    ("gl_MultiTexCoord5", "attribute vec4 NAME;", ""),
    ("gl_MultiTexCoord6", "attribute vec4 NAME;", ""),
    ("gl_MultiTexCoord7", "attribute vec4 NAME;", ""),
    ("gl_Normal", "attribute vec3 NAME;", ""),
    (
        "gl_NormalMatrix",
        "uniform mat3 NAME;",
        "uniform mat3 NAME;",
    ),
    (
        "gl_ProjectionMatrix",
        "uniform mat4 NAME;",
        "uniform mat4 NAME;",
    ),
    (
        "gl_TexCoord",
        "varying vec4 NAME[4];",
        "varying vec4 NAME[4];",
    ),
    (
        "gl_TextureMatrix",
        "uniform mat4 NAME[4];",
        "uniform mat4 NAME[4];",
    ),
    ("gl_Vertex", "attribute vec4 NAME;", ""),
];

/// The declaration glint writes for compatibility built-in `builtin` in `stage` (`uniform mat4
/// glint_gl_ModelViewMatrix;`), or `None` for a name that is none or a stage that has no such
/// built-in.
pub fn declaration(builtin: &str, stage: Stage) -> Option<String> {
    let b = BUILTINS.iter().find(|b| b.0 == builtin)?;
    let template = if stage == Stage::Vertex { b.1 } else { b.2 };
    (!template.is_empty()).then(|| template.replace("NAME", &declared(builtin, stage)))
}

/// Whether `version` has the compatibility built-ins.
fn has_them(version: Version) -> bool {
    !version.is_es() && (version.number <= 140 || version.profile == Profile::Compatibility)
}

/// The name glint declares for a built-in (in the fragment stage `gl_Color` is the vertex
/// stage's `gl_FrontColor`).
fn declared(builtin: &str, stage: Stage) -> String {
    if builtin == "gl_Color" && stage == Stage::Fragment {
        return "glint_gl_FrontColor".to_string();
    }
    format!("glint_{builtin}")
}

/// Rewrites the compatibility built-ins `toks` uses (see the module documentation); `shown`
/// receives (declared name, GLSL name) for each.
pub fn lower(
    toks: Vec<Token>,
    version: Version,
    stage: Stage,
    shown: &mut Vec<(String, String)>,
) -> Vec<Token> {
    let find = |name: &str| BUILTINS.iter().find(|b| b.0 == name);
    let uses_any = toks.iter().any(|t| {
        t.is_ident()
            && (t.is("ftransform") || (t.text.starts_with("gl_") && find(&t.text).is_some()))
    });
    if !has_them(version) || !uses_any {
        return toks;
    }
    fn decl_of(b: &(&'static str, &'static str, &'static str), stage: Stage) -> &'static str {
        if stage == Stage::Vertex {
            b.1
        } else {
            b.2
        }
    }
    let mut used: Vec<(&'static str, Token)> = Vec::new();
    let mut out = Vec::with_capacity(toks.len());
    let mut i = 0;
    while i < toks.len() {
        let t = &toks[i];
        // ftransform() -> (gl_ModelViewProjectionMatrix * gl_Vertex)
        if stage == Stage::Vertex
            && t.is("ftransform")
            && toks.get(i + 1).is_some_and(|x| x.is("("))
            && toks.get(i + 2).is_some_and(|x| x.is(")"))
        {
            for (text, kind) in [
                ("(", Kind::Punct),
                ("glint_gl_ModelViewProjectionMatrix", Kind::Ident),
                ("*", Kind::Punct),
                ("glint_gl_Vertex", Kind::Ident),
                (")", Kind::Punct),
            ] {
                let mut tok = t.clone();
                tok.text = Text::from(text);
                tok.kind = kind;
                out.push(tok);
            }
            for b in ["gl_ModelViewProjectionMatrix", "gl_Vertex"] {
                if !used.iter().any(|u| u.0 == b) {
                    used.push((find(b).expect("in the table").0, t.clone()));
                }
            }
            i += 3;
            continue;
        }
        if t.is_ident() {
            if let Some(b) = find(&t.text).filter(|b| !decl_of(b, stage).is_empty()) {
                let mut tok = t.clone();
                tok.text = Text::from(declared(b.0, stage));
                out.push(tok);
                if !used.iter().any(|u| u.0 == b.0) {
                    used.push((b.0, t.clone()));
                }
                i += 1;
                continue;
            }
        }
        out.push(t.clone());
        i += 1;
    }
    if used.is_empty() {
        return out;
    }
    // The declarations first, each attributed to the built-in's first use; the attributes in
    // GL's conventional order (gl_Vertex at location 0, as applications that alias it expect).
    const ORDER: &[&str] = &[
        "gl_Vertex",
        "gl_Normal",
        "gl_Color",
        "gl_MultiTexCoord0",
        "gl_MultiTexCoord1",
        "gl_MultiTexCoord2",
        "gl_MultiTexCoord3",
        "gl_MultiTexCoord4",
        "gl_MultiTexCoord5",
        "gl_MultiTexCoord6",
        "gl_MultiTexCoord7",
    ];
    used.sort_by_key(|(b, _)| ORDER.iter().position(|o| o == b).unwrap_or(ORDER.len()));
    let mut decls: Vec<Token> = Vec::new();
    for (b, at) in &used {
        let row = find(b).expect("in the table");
        let name = declared(b, stage);
        let shown_name = if name == "glint_gl_FrontColor" {
            "gl_FrontColor"
        } else {
            b
        };
        if !shown.iter().any(|(n, _)| *n == name) {
            shown.push((name.clone(), shown_name.to_string()));
        }
        // GLSL 130 and later spell them `in` and `out`.
        let mut text = decl_of(row, stage).replace("NAME", &name);
        if version.number >= 130 {
            text = text
                .replace("attribute", "in")
                .replace("varying", if stage == Stage::Vertex { "out" } else { "in" });
        }
        let mut first = true;
        for word in split_words(&text) {
            let mut tok = at.clone();
            tok.kind = if word
                .chars()
                .next()
                .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
            {
                Kind::Ident
            } else if word.chars().all(|c| c.is_ascii_digit()) {
                Kind::Int
            } else {
                Kind::Punct
            };
            tok.text = Text::from(word.as_str());
            tok.first = first;
            tok.space = !first;
            first = false;
            decls.push(tok);
        }
    }
    decls.extend(out);
    decls
}

/// `varying vec4 NAME[4];` as its tokens' texts.
fn split_words(text: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut cur = String::new();
    for c in text.chars() {
        if c.is_ascii_alphanumeric() || c == '_' {
            cur.push(c);
        } else {
            if !cur.is_empty() {
                out.push(std::mem::take(&mut cur));
            }
            if !c.is_whitespace() {
                out.push(c.to_string());
            }
        }
    }
    if !cur.is_empty() {
        out.push(cur);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn declarations_are_what_the_lowering_writes() {
        assert_eq!(
            declaration("gl_ModelViewMatrix", Stage::Vertex).as_deref(),
            Some("uniform mat4 glint_gl_ModelViewMatrix;")
        );
        assert_eq!(
            declaration("gl_Color", Stage::Fragment).as_deref(),
            Some("varying vec4 glint_gl_FrontColor;")
        );
        assert_eq!(declaration("gl_Vertex", Stage::Fragment), None);
        assert_eq!(declaration("gl_Position", Stage::Vertex), None);
    }
}
