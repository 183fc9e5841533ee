//! Sampler types WGSL lacks, lowered to forms it has with GLSL's meaning:
//! - `sampler2DRect` and `sampler2DRectShadow` (texel coordinates) are 2D textures: every
//!   coordinate (and gradient) is divided by the texture's size, `texelFetch(r, p)` is
//!   `texelFetch(r, p, 0)`, `textureSize(r)` is `textureSize(r, 0)`;
//! - `sampler1DShadow` is a 2D depth texture of height 1: the coordinate's `t` is the middle
//!   of that row (0.5, times `q` for a projective lookup), gradients and offsets get a second
//!   component of 0, `textureSize(s, lod)` is its `.x`;
//! - `sampler1DArray` and `sampler1DArrayShadow` are 2D arrays of height 1: `(s, layer)` is
//!   `(s, 0.5, layer)`, `texelFetch`'s `(x, layer)` is `(x, 0, layer)`, `textureSize` is its
//!   `.xz`.
//!
//! The application binds a 2D texture (of height 1 for the 1D forms), which reflection
//! reports. The legacy names (`texture2DRect`, `shadow2DRect`, `shadow1D`, ...) follow: they
//! stay, and the rewriter makes them modern (`legacy::texture_function`).
//! Uses are found where the sampler (a uniform or a parameter of one of these types) is a
//! texture call's first argument; the helper functions are polyfills (`crate::polyfill`).
//!
//! It works on the preprocessed tokens of one stage, before parsing.

use std::collections::HashMap;

use crate::legacy::texture_function;
use crate::lex::{arguments, Kind, Text, Token};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Form {
    Rect,
    Shadow1D,
    Array1D,
}

/// Each type, its form and the type it becomes.
const TYPES: &[(&str, Form, &str)] = &[
    ("sampler1DArray", Form::Array1D, "sampler2DArray"),
    (
        "sampler1DArrayShadow",
        Form::Array1D,
        "sampler2DArrayShadow",
    ),
    ("sampler1DShadow", Form::Shadow1D, "sampler2DShadow"),
    ("sampler2DRect", Form::Rect, "sampler2D"),
    ("sampler2DRectShadow", Form::Rect, "sampler2DShadow"),
    ("isampler1DArray", Form::Array1D, "isampler2DArray"),
    ("usampler1DArray", Form::Array1D, "usampler2DArray"),
    ("isampler2DRect", Form::Rect, "isampler2D"),
    ("usampler2DRect", Form::Rect, "usampler2D"),
];

fn form_of(ty: &str) -> Option<(Form, &'static str)> {
    TYPES
        .iter()
        .find(|(t, _, _)| *t == ty)
        .map(|(_, f, to)| (*f, *to))
}

/// A punctuator glint writes where `at` is.
fn punct(at: &Token, text: &str) -> Token {
    at.derived(text, Kind::Punct, false)
}

/// Rewrites `toks` (see the module documentation).
pub fn lower(toks: Vec<Token>) -> Vec<Token> {
    if !toks
        .iter()
        .any(|t| t.is_ident() && form_of(&t.text).is_some())
    {
        return toks;
    }
    // The samplers of these types: uniforms and parameters (by name), and the types.
    let mut names: HashMap<Text, Form> = HashMap::new();
    let mut toks = toks;
    for i in 0..toks.len() {
        if let Some((form, to)) = form_of(&toks[i].text).filter(|_| toks[i].is_ident()) {
            if let Some(n) = toks.get(i + 1).filter(|n| n.is_ident()) {
                names.insert(n.text.clone(), form);
            }
            toks[i].text = Text::from(to);
        }
    }
    let mut out = Vec::with_capacity(toks.len() + 16);
    let mut i = 0;
    while i < toks.len() {
        let t = &toks[i];
        let call = t.is_ident() && toks.get(i + 1).is_some_and(|n| n.is("("));
        let sampler = toks
            .get(i + 2)
            .filter(|s| s.is_ident())
            .and_then(|s| names.get(&s.text).copied());
        let after = toks.get(i + 3).is_some_and(|c| c.is(",") || c.is(")"));
        let (Some(form), true, true) = (sampler, call, after) else {
            out.push(t.clone());
            i += 1;
            continue;
        };
        let Some(rewritten) = rewrite_call(&toks, i, form) else {
            out.push(t.clone());
            i += 1;
            continue;
        };
        let end = rewritten.1;
        out.extend(rewritten.0);
        i = end + 1;
    }
    out
}

/// The call at `at` (`name ( sampler , ... )`) rewritten for `form`, and the index of its `)`;
/// `None` for a function that is no texture built-in.
fn rewrite_call(toks: &[Token], at: usize, form: Form) -> Option<(Vec<Token>, usize)> {
    let name = &*toks[at].text;
    // Legacy names keep theirs (the rewriter makes them modern, `shadow*` wrapped in vec4).
    let modern = match texture_function(name) {
        Some((m, _)) => m,
        None if name.starts_with("texture") || name.starts_with("texel") => name,
        None => return None,
    };
    let args = arguments(toks, at + 1)?;
    let close = args.last().map_or(at + 2, |r| r.end);
    let sampler = &toks[at + 2];
    let size = |out: &mut Vec<Token>| {
        // vec2(textureSize(s, 0)), spelled so that the version's checks do not take it for a
        // call the user wrote (`crate::polyfill` names it textureSize).
        out.push(sampler.derived("vec2", Kind::Ident, false));
        out.push(punct(sampler, "("));
        out.push(sampler.derived("glint_texture_size", Kind::Ident, false));
        out.push(punct(sampler, "("));
        out.push(sampler.clone());
        out.push(punct(sampler, ","));
        out.push(sampler.derived("0", Kind::Int, false));
        out.push(punct(sampler, ")"));
        out.push(punct(sampler, ")"));
    };
    let grad = modern.contains("Grad");
    let offset = modern.contains("Offset");
    let mut out = vec![toks[at].clone(), toks[at + 1].clone()];
    for (k, r) in args.iter().enumerate() {
        if k > 0 {
            out.push(toks[r.start - 1].clone());
        }
        let arg = &toks[r.clone()];
        let at_arg = arg.first().unwrap_or(sampler);
        let wrap = |out: &mut Vec<Token>, helper: &str, with_size: bool| {
            out.push(at_arg.derived(helper, Kind::Ident, false));
            out.push(punct(at_arg, "("));
            out.extend(arg.iter().cloned());
            if with_size {
                out.push(punct(at_arg, ","));
                size(out);
            }
            out.push(punct(at_arg, ")"));
        };
        let is_coord = k == 1 && modern != "textureSize";
        let is_grad = grad && (k == 2 || k == 3);
        let is_offset = offset && k == args.len() - 1 - usize::from(modern.ends_with("Bias"));
        match form {
            Form::Rect if (is_coord || is_grad) && modern != "texelFetch" => {
                wrap(&mut out, "glint_rect_coord", true);
            }
            Form::Shadow1D if is_coord => wrap(&mut out, "glint_1d_shadow_coord", false),
            // A constructor, not a function: an offset must stay a constant expression.
            Form::Shadow1D | Form::Array1D if is_grad || (is_offset && k > 1) => {
                let (ty, zero) = if is_grad {
                    ("vec2", "0.0")
                } else {
                    ("ivec2", "0")
                };
                out.push(at_arg.derived(ty, Kind::Ident, false));
                out.push(punct(at_arg, "("));
                out.extend(arg.iter().cloned());
                out.push(punct(at_arg, ","));
                out.push(at_arg.derived(
                    zero,
                    if is_grad { Kind::Float } else { Kind::Int },
                    false,
                ));
                out.push(punct(at_arg, ")"));
            }
            Form::Array1D if is_coord && modern.starts_with("texelFetch") => {
                wrap(&mut out, "glint_1d_array_texel", false);
            }
            Form::Array1D if is_coord => wrap(&mut out, "glint_1d_array_coord", false),
            _ => out.extend(arg.iter().cloned()),
        }
    }
    // texelFetch(rect, p) and textureSize(rect) take a level of 0.
    if form == Form::Rect
        && ((modern == "texelFetch" && args.len() == 2)
            || (modern == "textureSize" && args.len() == 1))
    {
        out.push(punct(sampler, ","));
        out.push(sampler.derived("0", Kind::Int, false));
    }
    out.push(toks[close].clone());
    if modern == "textureSize" {
        match form {
            Form::Shadow1D => {
                out.push(punct(sampler, "."));
                out.push(sampler.derived("x", Kind::Ident, false));
            }
            Form::Array1D => {
                out.push(punct(sampler, "."));
                out.push(sampler.derived("xz", Kind::Ident, false));
            }
            Form::Rect => {}
        }
    }
    Some((out, close))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::diag::FileId;

    fn run(src: &str) -> String {
        let mut d = Vec::new();
        let out = lower(crate::lex::lex(FileId(0), src, &mut d));
        out.iter().map(|t| &*t.text).collect::<Vec<_>>().join(" ")
    }

    #[test]
    fn rect_coordinates_are_normalized() {
        assert_eq!(
            run("uniform sampler2DRect r; void main() { c = texture2DRect(r, p) + texelFetch(r, q) + vec4(textureSize(r), 0, 0); }"),
            "uniform sampler2D r ; void main ( ) { c = texture2DRect ( r , glint_rect_coord ( p , vec2 ( glint_texture_size ( r , 0 ) ) ) ) + texelFetch ( r , q , 0 ) + vec4 ( textureSize ( r , 0 ) , 0 , 0 ) ; }"
        );
        assert_eq!(
            run("uniform sampler2DRectShadow r; void main() { c = shadow2DRect(r, p); }"),
            "uniform sampler2DShadow r ; void main ( ) { c = shadow2DRect ( r , glint_rect_coord ( p , vec2 ( glint_texture_size ( r , 0 ) ) ) ) ; }"
        );
    }

    #[test]
    fn one_dimensional_forms_gain_a_row() {
        assert_eq!(
            run("uniform sampler1DShadow s; void main() { c = shadow1D(s, p); d = textureSize(s, 0); }"),
            "uniform sampler2DShadow s ; void main ( ) { c = shadow1D ( s , glint_1d_shadow_coord ( p ) ) ; d = textureSize ( s , 0 ) . x ; }"
        );
        assert_eq!(
            run("uniform sampler1DArray a; void main() { c = texture(a, p) + textureOffset(a, p, 2) + texelFetch(a, q, 0); }"),
            "uniform sampler2DArray a ; void main ( ) { c = texture ( a , glint_1d_array_coord ( p ) ) + textureOffset ( a , glint_1d_array_coord ( p ) , ivec2 ( 2 , 0 ) ) + texelFetch ( a , glint_1d_array_texel ( q ) , 0 ) ; }"
        );
    }

    #[test]
    fn parameters_of_these_types_follow() {
        assert_eq!(
            run("float f(sampler1DShadow s, vec3 p) { return texture(s, p); }"),
            "float f ( sampler2DShadow s , vec3 p ) { return texture ( s , glint_1d_shadow_coord ( p ) ) ; }"
        );
    }
}
