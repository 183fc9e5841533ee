//! Arrays of samplers (`uniform sampler2D shadowMaps[4];`), which WGSL cannot hold (its binding
//! arrays are not core WebGPU): each element becomes a sampler uniform of its own,
//! `shadowMaps__0` ... (two underscores: a name GLSL keeps from users), shown and reflected as
//! `shadowMaps[0]` ..., with consecutive bindings where the array has a `layout(binding = N)`.
//!
//! Uses follow:
//! - a constant index (a literal, a macro, a global `const int`, or arithmetic on them) names
//!   its element: `shadowMaps[2]` is `shadowMaps__2`;
//! - any other index (where the version allows one: GLSL 400 or `GL_ARB_gpu_shader5`, GLSL
//!   ES 1.00's loop indices, GLSL ES 3.20; glslang refuses it elsewhere, and so does glint),
//!   where the element is a whole argument of a texture built-in
//!   (`texture(shadowMaps[i], uv)`, as in a loop over cascades; or an argument of the combined
//!   sampler constructor that is one, `texture(sampler2D(maps[i], s), uv)`), becomes a choice among the
//!   calls, one per element: `(int(i) == 0 ? texture(shadowMaps__0, uv) : int(i) == 1 ? ... :
//!   texture(shadowMaps__3, uv))`. GLSL evaluates only the chosen call, so the arguments keep
//!   their meaning; the index is evaluated once per comparison, so it must have no side
//!   effects (no `++`, no assignment, no call of a user function), and an index out of range
//!   (undefined in GLSL) reads the last element;
//! - anything else (passing the array or a non-constant element to a user function) is error
//!   E0314, naming what to write instead.
//!
//! It works on the preprocessed tokens of one stage, before parsing, after
//! [`crate::opaque_members`] (whose arrays of structs with sampler members become arrays of
//! samplers here).

use std::collections::{HashMap, HashSet};

use crate::diag::{Diagnostic, Span};
use crate::lex::{self, closing, opening, Kind, Text, Token};
use crate::parse::{eval_int, IntConsts};
use crate::types::is_opaque_name;

/// More elements than this are refused (WebGPU's default is 16 sampled textures a stage).
pub const MAX_ELEMENTS: i64 = 256;

/// Stops a program whose dynamic indices nest so deeply that the copies would explode.
const MAX_TOKENS: usize = 1 << 20;

/// The name glint gives element `k` of sampler array `array`.
pub fn element_name(array: &str, k: i64) -> String {
    format!("{array}__{k}")
}

/// The name element `k` is shown under, given the array's shown name: `tex` gives `tex[2]`;
/// `lights[].shadowMap` (an array of structs, from [`crate::opaque_members`]) gives
/// `lights[2].shadowMap`.
pub fn element_shown(array_shown: &str, k: i64) -> String {
    if array_shown.contains("[]") {
        array_shown.replacen("[]", &format!("[{k}]"), 1)
    } else {
        format!("{array_shown}[{k}]")
    }
}

struct Array {
    len: i64,
    span: Span,
}

/// Whether `toks` may declare an array of samplers (an opaque type, a name, `[`): where
/// [`split`] has anything to do.
pub fn present(toks: &[Token]) -> bool {
    toks.windows(3)
        .any(|w| w[0].is_ident() && is_opaque_name(&w[0].text) && w[1].is_ident() && w[2].is("["))
}

/// Rewrites `toks` (see the module documentation), where [`present`] says there is anything
/// to do, with `consts` the global integer constants (`crate::parse::global_int_consts`).
/// `shown` receives (generated name, GLSL name) for each element.
pub fn split(
    toks: Vec<Token>,
    consts: &IntConsts,
    dynamic: Dynamic,
    shown: &mut Vec<(String, String)>,
    diags: &mut Vec<Diagnostic>,
) -> Vec<Token> {
    let mut arrays: HashMap<Text, Array> = HashMap::new();
    let mut out = Vec::with_capacity(toks.len());
    let mut depth = 0usize;
    let mut i = 0;
    while i < toks.len() {
        let t = &toks[i];
        match t.single() {
            b'{' => depth += 1,
            b'}' => depth = depth.saturating_sub(1),
            _ => {}
        }
        if depth == 0 && t.is("uniform") {
            if let Some(end) = declaration(&toks, i, consts, &mut arrays, &mut out, shown, diags) {
                i = end + 1;
                continue;
            }
        }
        out.push(t.clone());
        i += 1;
    }
    if arrays.is_empty() {
        return out;
    }
    let functions = user_functions(&out);
    let out = constant_uses(out, &arrays, consts, diags);
    dynamic_uses(out, &arrays, &functions, dynamic, diags)
}

/// Whether the version lets a sampler array be indexed with a value that is not a constant
/// expression.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Dynamic {
    Allowed,
    /// Not in this version: the text says which versions allow it.
    Refused(&'static str),
}

impl Dynamic {
    /// What `version` allows, with `gpu_shader5` saying whether `GL_ARB_gpu_shader5` (or
    /// `GL_EXT_gpu_shader5`) is enabled.
    pub fn of(version: crate::version::Version, gpu_shader5: bool) -> Self {
        if version.at_least(400, 320) || version.is_es() && version.number == 100 || gpu_shader5 {
            Dynamic::Allowed
        } else if version.is_es() {
            Dynamic::Refused("GLSL ES 3.00 indexes sampler arrays with constant expressions only (GLSL ES 1.00 takes loop indices, GLSL ES 3.20 any dynamically uniform value)")
        } else {
            Dynamic::Refused("before GLSL 400 a sampler array takes constant indices only (GLSL 400, or '#extension GL_ARB_gpu_shader5 : enable', allows any dynamically uniform value)")
        }
    }
}

/// Splits the declaration whose `uniform` is at `u` when it declares an array of samplers:
/// writes one declaration an element to `out` (after taking back a `layout(...)` already
/// written) and returns the index of its `;`.
fn declaration(
    toks: &[Token],
    u: usize,
    consts: &IntConsts,
    arrays: &mut HashMap<Text, Array>,
    out: &mut Vec<Token>,
    shown: &mut Vec<(String, String)>,
    diags: &mut Vec<Diagnostic>,
) -> Option<usize> {
    let mut k = u + 1;
    while toks
        .get(k)
        .is_some_and(|x| x.is("lowp") || x.is("mediump") || x.is("highp"))
    {
        k += 1;
    }
    let (ty, name, open) = (toks.get(k)?, toks.get(k + 1)?, toks.get(k + 2)?);
    if !ty.is_ident() || !is_opaque_name(&ty.text) || !name.is_ident() || !open.is("[") {
        return None;
    }
    let close = closing(toks, k + 2)?;
    let span = name.span.to(toks[close].span);
    if !toks.get(close + 1).is_some_and(|x| x.is(";")) {
        diags.push(
            Diagnostic::error(
                "E0314",
                format!(
                    "glint lowers an array of samplers ('{}') declared alone",
                    name.text
                ),
            )
            .at(span, "declare the other names in declarations of their own"),
        );
        return Some(close + 1);
    }
    let size = &toks[k + 3..close];
    let len = match eval_int(size, consts) {
        Ok(n) if (1..=MAX_ELEMENTS).contains(&n) => n,
        Ok(n) => {
            diags.push(
                Diagnostic::error(
                    "E0314",
                    format!("an array of samplers must have 1 to {MAX_ELEMENTS} elements, not {n}"),
                )
                .at(span, "each element is a binding of its own"),
            );
            return Some(close + 1);
        }
        Err(e) => {
            let note = if size.is_empty() {
                "give the array a size".to_string()
            } else {
                e.message
            };
            diags.push(
                Diagnostic::error(
                    "E0314",
                    format!(
                        "the size of the sampler array '{}' must be a constant integer",
                        name.text
                    ),
                )
                .at(span, "each element is a binding of its own")
                .note(note),
            );
            return Some(close + 1);
        }
    };
    // A `layout(...)` before `uniform` was written already: take it back, to repeat it for
    // each element with its binding.
    let mut layout = Vec::new();
    if u > 0 && toks[u - 1].is(")") {
        if let Some(lo) = opening(toks, u - 1).filter(|&lo| lo > 0 && toks[lo - 1].is("layout")) {
            let n = u - (lo - 1);
            if out.len() >= n {
                layout = out.split_off(out.len() - n);
            }
        }
    }
    let binding = layout.iter().position(|t| t.is("binding")).and_then(|b| {
        let start = b + 2;
        let end = start
            + layout[start..]
                .iter()
                .position(|t| t.is(",") || t.is(")"))?;
        let v = eval_int(&layout[start..end], consts).ok()?;
        Some((start, end, v))
    });
    let array_shown = shown
        .iter()
        .find(|(n, _)| *n == *name.text)
        .map_or_else(|| name.text.to_string(), |(_, s)| s.clone());
    for e in 0..len {
        let element = element_name(&name.text, e);
        shown.push((element.clone(), element_shown(&array_shown, e)));
        match binding {
            Some((start, end, v)) => {
                out.extend(layout[..start].iter().cloned());
                out.push(layout[start].derived(&(v + e).to_string(), Kind::Int, true));
                out.extend(layout[end..].iter().cloned());
            }
            None => out.extend(layout.iter().cloned()),
        }
        out.extend(toks[u..k].iter().cloned());
        out.push(ty.clone());
        let mut n = name.derived(&element, Kind::Ident, true);
        n.span = span;
        out.push(n);
        out.push(toks[close + 1].clone());
    }
    arrays.insert(name.text.clone(), Array { len, span });
    Some(close + 1)
}

/// The functions this stage defines or declares (`T name(` at global scope).
fn user_functions(toks: &[Token]) -> HashSet<Text> {
    let mut out = HashSet::new();
    for (i, t) in lex::at_global_scope(toks) {
        if t.is_ident()
            && i > 0
            && toks[i - 1].is_ident()
            && toks.get(i + 1).is_some_and(|n| n.is("("))
        {
            out.insert(t.text.clone());
        }
    }
    out
}

/// Element `name[index]` at `at` (the name's index) with its closing `]`, if `at` is one.
fn element_at(toks: &[Token], at: usize, arrays: &HashMap<Text, Array>) -> Option<usize> {
    let t = &toks[at];
    if !t.is_ident() || !arrays.contains_key(&t.text) {
        return None;
    }
    if at > 0 && toks[at - 1].is(".") {
        return None;
    }
    if toks.get(at + 1).is_some_and(|n| n.is("[")) {
        closing(toks, at + 1)
    } else {
        None
    }
}

/// Rewrites every element with a constant index; a use of the array without an index is an
/// error.
fn constant_uses(
    toks: Vec<Token>,
    arrays: &HashMap<Text, Array>,
    consts: &IntConsts,
    diags: &mut Vec<Diagnostic>,
) -> Vec<Token> {
    let mut out = Vec::with_capacity(toks.len());
    let mut i = 0;
    while i < toks.len() {
        let t = &toks[i];
        let Some(array) = arrays.get(&t.text).filter(|_| t.is_ident()) else {
            out.push(t.clone());
            i += 1;
            continue;
        };
        if i > 0 && toks[i - 1].is(".") {
            out.push(t.clone());
            i += 1;
            continue;
        }
        let Some(close) = element_at(&toks, i, arrays) else {
            diags.push(
                Diagnostic::error(
                    "E0314",
                    format!("the sampler array '{}' is used without an index", t.text),
                )
                .at(t.span, "used whole")
                .also(array.span, "glint makes each element a binding of its own")
                .note("pass the elements one at a time (a function can take a sampler parameter)"),
            );
            out.push(t.clone());
            i += 1;
            continue;
        };
        match eval_int(&toks[i + 2..close], consts) {
            Ok(k) if (0..array.len).contains(&k) => {
                let mut e = t.derived(&element_name(&t.text, k), Kind::Ident, true);
                e.span = t.span.to(toks[close].span);
                e.space = t.space;
                e.first = t.first;
                out.push(e);
                i = close + 1;
            }
            Ok(k) => {
                diags.push(
                    Diagnostic::error(
                        "E0314",
                        format!(
                            "index {k} is out of range for the sampler array '{}' of {} elements",
                            t.text, array.len
                        ),
                    )
                    .at(t.span.to(toks[close].span), "out of range")
                    .also(array.span, "declared here"),
                );
                out.extend(toks[i..=close].iter().cloned());
                i = close + 1;
            }
            // Not a constant: the dynamic pass decides.
            Err(_) => {
                out.push(t.clone());
                i += 1;
            }
        }
    }
    out
}

/// Whether `name` is a built-in that takes a sampler: every such GLSL function is named
/// `texture*`, `texel*` or `shadow*`.
fn takes_sampler(name: &str, functions: &HashSet<Text>) -> bool {
    (name.starts_with("texture") || name.starts_with("texel") || name.starts_with("shadow"))
        && !functions.contains(name)
}

/// Whether `name` constructs a combined sampler from a texture and a sampler
/// (`sampler2D`, `usampler3D`, `sampler2DArrayShadow`, ...; not `sampler` itself).
fn is_sampler_constructor(name: &str) -> bool {
    crate::types::opaque_stems(name).any(|n| n.len() > "sampler".len() && n.starts_with("sampler"))
}

/// Rewrites every element with a non-constant index into a choice among calls (see the module
/// documentation).
fn dynamic_uses(
    mut toks: Vec<Token>,
    arrays: &HashMap<Text, Array>,
    functions: &HashSet<Text>,
    dynamic: Dynamic,
    diags: &mut Vec<Diagnostic>,
) -> Vec<Token> {
    let mut i = 0;
    while i < toks.len() {
        let Some(close) = element_at(&toks, i, arrays) else {
            i += 1;
            continue;
        };
        let name = toks[i].text.clone();
        let index = &toks[i + 2..close];
        let span = toks[i].span.to(toks[close].span);
        let fail = |diags: &mut Vec<Diagnostic>, label: &str, note: &str| {
            let message = if matches!(dynamic, Dynamic::Refused(_)) {
                format!("the sampler array '{name}' is indexed with a value that is not a constant expression")
            } else {
                format!(
                    "the sampler array '{name}' is indexed with a value glint cannot lower here"
                )
            };
            diags.push(
                Diagnostic::error("E0314", message)
                    .at(span, label.to_string())
                    .also(
                        arrays[&name].span,
                        "glint makes each element a binding of its own",
                    )
                    .note(note.to_string()),
            );
        };
        if let Dynamic::Refused(why) = dynamic {
            fail(diags, "not a constant index", why);
            i = close + 1;
            continue;
        }
        // The call that takes the element as a whole argument, through the combined
        // sampler constructors of Vulkan's GLSL that hold it
        // (`texture(sampler2D(textures[i], samplers[j]), uv)`).
        let mut call = enclosing_call(&toks, i, close);
        while let Some((f, end)) = call.filter(|&(f, _)| is_sampler_constructor(&toks[f].text)) {
            call = enclosing_call(&toks, f, end);
        }
        let call = call.filter(|&(f, _)| takes_sampler(&toks[f].text, functions));
        let Some((f, end)) = call else {
            fail(
                diags,
                "not a whole argument of a texture function",
                "index it with a constant, or pass it straight to texture(), texelFetch() or another texture built-in",
            );
            i = close + 1;
            continue;
        };
        let side_effect = index.iter().enumerate().any(|(k, t)| {
            is_side_effect(t)
                || (t.is_ident()
                    && functions.contains(&t.text)
                    && index.get(k + 1).is_some_and(|n| n.is("(")))
        });
        if side_effect {
            fail(
                diags,
                "this index has a side effect",
                "glint compares the index with each element's number, evaluating it more than once: compute it into a variable first",
            );
            i = close + 1;
            continue;
        }
        let len = arrays[&name].len;
        let at = &toks[i];
        let mut choice = vec![at.derived("(", Kind::Punct, true)];
        for k in 0..len {
            if k + 1 < len {
                choice.push(at.derived("int", Kind::Ident, true));
                choice.push(at.derived("(", Kind::Punct, true));
                choice.extend(index.iter().cloned());
                choice.push(at.derived(")", Kind::Punct, true));
                choice.push(at.derived("==", Kind::Punct, true));
                choice.push(at.derived(&k.to_string(), Kind::Int, true));
                choice.push(at.derived("?", Kind::Punct, true));
            }
            choice.extend(toks[f..i].iter().cloned());
            let mut e = at.derived(&element_name(&name, k), Kind::Ident, true);
            e.span = span;
            choice.push(e);
            choice.extend(toks[close + 1..=end].iter().cloned());
            if k + 1 < len {
                choice.push(at.derived(":", Kind::Punct, true));
            }
        }
        choice.push(at.derived(")", Kind::Punct, true));
        if toks.len() + choice.len() > MAX_TOKENS {
            fail(
                diags,
                "too many copies",
                "the calls choosing among the elements nest too deeply: index with constants",
            );
            return toks;
        }
        choice[0].first = toks[f].first;
        choice[0].space = toks[f].space;
        toks.splice(f..=end, choice);
        // The copies may hold other elements with non-constant indices: look again from the
        // start of the choice.
        i = f;
    }
    toks
}

/// The call (its name's index and its `)`) of which `toks[at..=close]` is a whole argument.
fn enclosing_call(toks: &[Token], at: usize, close: usize) -> Option<(usize, usize)> {
    let before = toks.get(at.checked_sub(1)?)?;
    let after = toks.get(close + 1)?;
    if !(before.is("(") || before.is(",")) || !(after.is(",") || after.is(")")) {
        return None;
    }
    // Back to the unmatched `(`.
    let mut depth = 0usize;
    let mut k = at;
    while k > 0 {
        k -= 1;
        match toks[k].single() {
            b')' | b']' => depth += 1,
            b'(' | b'[' if depth > 0 => depth -= 1,
            b'(' => break,
            b'[' | b'{' | b'}' | b';' => return None,
            _ => {}
        }
    }
    if !toks[k].is("(") || k == 0 || !toks[k - 1].is_ident() {
        return None;
    }
    Some((k - 1, closing(toks, k)?))
}

/// `++`, `--` or an assignment operator.
fn is_side_effect(t: &Token) -> bool {
    t.kind == Kind::Punct
        && (t.is("++")
            || t.is("--")
            || (t.text.ends_with('=') && !matches!(&*t.text, "==" | "!=" | "<=" | ">=")))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::diag::FileId;

    fn tokens(src: &str) -> Vec<Token> {
        let mut d = Vec::new();
        crate::lex::lex(FileId(0), src, &mut d)
    }

    /// The split as the lowering calls it: with the global constants of the parsed tokens.
    fn split_parsed(
        src: &str,
        dynamic: Dynamic,
        shown: &mut Vec<(String, String)>,
        diags: &mut Vec<Diagnostic>,
    ) -> Vec<Token> {
        let toks = tokens(src);
        let eof = Span::new(FileId(0), src.len(), src.len());
        let items = crate::parse::parse(&toks, eof, &mut Vec::new());
        let consts = crate::parse::global_int_consts(&items, &toks);
        split(toks, &consts, dynamic, shown, diags)
    }

    fn run(src: &str) -> (String, Vec<(String, String)>, Vec<Diagnostic>) {
        let mut shown = Vec::new();
        let mut diags = Vec::new();
        let out = split_parsed(src, Dynamic::Allowed, &mut shown, &mut diags);
        let text = out.iter().map(|t| &*t.text).collect::<Vec<_>>().join(" ");
        (text, shown, diags)
    }

    #[test]
    fn elements_become_uniforms() {
        let (text, shown, d) = run("const int N = 2; uniform sampler2D t[N]; void main() { c = texture(t[1], uv) + texture(t[N - 2], uv); }");
        assert!(d.is_empty(), "{d:?}");
        assert_eq!(
            text,
            "const int N = 2 ; uniform sampler2D t__0 ; uniform sampler2D t__1 ; void main ( ) { c = texture ( t__1 , uv ) + texture ( t__0 , uv ) ; }"
        );
        assert_eq!(
            shown,
            [
                ("t__0".to_string(), "t[0]".to_string()),
                ("t__1".to_string(), "t[1]".to_string())
            ]
        );
    }

    #[test]
    fn every_declarator_of_a_const_list_sizes_and_indexes() {
        // The second constant of a list, and one made from the first.
        let (text, _, d) = run("const int A = 1, N = A + 1; uniform sampler2D t[N]; void main() { c = texture(t[A], uv); }");
        assert!(d.is_empty(), "{d:?}");
        assert!(
            text.contains("uniform sampler2D t__0 ; uniform sampler2D t__1 ; void main ( ) { c = texture ( t__1 , uv ) ; }"),
            "{text}"
        );
    }

    #[test]
    fn a_dynamic_index_chooses_among_calls() {
        let (text, _, d) =
            run("uniform sampler2D t[3]; void main() { for (int i = 0; i < 3; i++) c += texture(t[i], uv * s[i]); }");
        assert!(d.is_empty(), "{d:?}");
        assert!(
            text.contains("c += ( int ( i ) == 0 ? texture ( t__0 , uv * s [ i ] ) : int ( i ) == 1 ? texture ( t__1 , uv * s [ i ] ) : texture ( t__2 , uv * s [ i ] ) ) ;"),
            "{text}"
        );
    }

    #[test]
    fn a_dynamic_index_inside_a_combined_sampler_constructor_chooses_among_calls() {
        let (text, _, d) = run(
            "uniform texture2D t; uniform sampler s[2]; void main() { c = texture(sampler2D(t, s[k]), uv); }",
        );
        assert!(d.is_empty(), "{d:?}");
        assert!(
            text.contains("c = ( int ( k ) == 0 ? texture ( sampler2D ( t , s__0 ) , uv ) : texture ( sampler2D ( t , s__1 ) , uv ) ) ;"),
            "{text}"
        );
        // Not inside a texture function: still refused.
        let (_, _, d) = run("uniform texture2D t; uniform sampler s[2]; void f(sampler2D x); void main() { f(sampler2D(t, s[k])); }");
        assert_eq!(d.len(), 1, "{d:?}");
    }

    #[test]
    fn versions_before_400_take_constant_indices_only() {
        let mut diags = Vec::new();
        let v330 = crate::version::Version {
            number: 330,
            profile: crate::version::Profile::Core,
            span: None,
        };
        let dynamic = Dynamic::of(v330, false);
        let src =
            "uniform sampler2D t[2]; void main() { c = texture(t[i], uv) + texture(t[1], uv); }";
        split_parsed(src, dynamic, &mut Vec::new(), &mut diags);
        assert_eq!(diags.len(), 1, "{diags:?}");
        assert!(diags[0].notes[0].contains("GLSL 400"), "{diags:?}");
        assert_eq!(Dynamic::of(v330, true), Dynamic::Allowed);
    }

    #[test]
    fn bindings_count_up_from_the_layout() {
        let (text, _, d) = run("layout(binding = 3) uniform sampler2D t[2];");
        assert!(d.is_empty(), "{d:?}");
        assert_eq!(
            text,
            "layout ( binding = 3 ) uniform sampler2D t__0 ; layout ( binding = 4 ) uniform sampler2D t__1 ;"
        );
    }

    #[test]
    fn what_it_cannot_lower_is_e0314() {
        for src in [
            "uniform sampler2D t[2]; void main() { f(t); }",
            "uniform sampler2D t[2]; void main() { f(t[i]); }",
            "uniform sampler2D t[2]; void main() { c = texture(t[i++], uv); }",
            "uniform sampler2D t[2]; void main() { c = texture(t[2], uv); }",
            "uniform sampler2D t[0];",
            "uniform sampler2D t[n];",
        ] {
            let (_, _, d) = run(src);
            assert_eq!(d.len(), 1, "{src}: {d:?}");
            assert_eq!(d[0].code, "E0314", "{src}");
        }
    }

    #[test]
    fn the_shown_name_of_an_array_of_structs_element() {
        assert_eq!(
            element_shown("lights[].shadowMap", 2),
            "lights[2].shadowMap"
        );
        assert_eq!(element_shown("tex", 0), "tex[0]");
    }
}
