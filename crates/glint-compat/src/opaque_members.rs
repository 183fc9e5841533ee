//! Opaque members of uniform structs (LearnOpenGL's `struct Material { sampler2D diffuse;
//! sampler2D specular; float shininess; }; uniform Material material;`), which neither naga
//! nor WGSL can hold in a struct: each sampler member of a uniform of such a struct becomes a
//! uniform of its own, `material__diffuse` (two underscores: a name GLSL keeps from users),
//! shown and reflected as `material.diffuse`, as glslang reflects it; the struct keeps its
//! other members, which stay in the default block with glslang's offsets for the struct
//! without the samplers; every `material.diffuse` is rewritten to the new name.
//!
//! A struct with opaque members that nothing uses loses them too.
//!
//! An array of such structs (`uniform Light lights[4];` with a `sampler2DShadow shadowMap`)
//! gives an array of samplers, `lights__shadowMap[4]`, and `lights[i].shadowMap` becomes
//! `lights__shadowMap[i]`: [`crate::sampler_arrays`] then makes each element a uniform,
//! shown as `lights[2].shadowMap`.
//!
//! It works on the preprocessed tokens of one stage, before parsing. Not taken (left to the
//! later stages' errors): passing such a uniform whole to a function.

use std::collections::HashMap;

use crate::lex::{Kind, Text, Token};
use crate::types::is_opaque_name;

/// A struct with opaque members: their types and names, and whether other members remain.
struct Split {
    opaque: Vec<(Text, Text)>,
    rest: usize,
}

/// The name glint gives member `member` of uniform `instance` when it is opaque.
pub fn member_name(instance: &str, member: &str) -> String {
    format!("{instance}__{member}")
}

/// Rewrites `toks` (see the module documentation). `shown` receives (generated name, GLSL
/// name) for each uniform it makes.
pub fn split(toks: Vec<Token>, shown: &mut Vec<(String, String)>) -> Vec<Token> {
    // Most programs have no struct with a sampler in it: one pass over the tokens says so.
    let mut depth = 0usize;
    let mut in_struct = false;
    let mut any = false;
    for (i, t) in toks.iter().enumerate() {
        match t.single() {
            b'{' => depth += 1,
            b'}' => {
                depth = depth.saturating_sub(1);
                if depth == 0 {
                    in_struct = false;
                }
            }
            _ if depth == 0 && t.is("struct") => in_struct = true,
            _ if in_struct && depth == 1 && t.is_ident() && is_opaque_name(&t.text) => {
                any = toks.get(i + 1).is_some_and(Token::is_ident);
            }
            _ => {}
        }
        if any {
            break;
        }
    }
    if !any {
        return toks;
    }
    let structs = find_structs(&toks);
    if structs.is_empty() {
        return toks;
    }
    // Uniforms of those structs, at global scope: instance -> struct; with the `[...]` of
    // an array of them.
    let mut instances: HashMap<Text, Text> = HashMap::new();
    let mut depth = 0usize;
    let mut uniform_decls: Vec<UniformDecl> = Vec::new();
    let mut i = 0;
    while i < toks.len() {
        let t = &toks[i];
        match t.single() {
            b'{' => depth += 1,
            b'}' => depth = depth.saturating_sub(1),
            _ => {}
        }
        if depth == 0 && t.is("uniform") {
            // uniform [precision] S name ([N])? ;
            let mut k = i + 1;
            while toks
                .get(k)
                .is_some_and(|x| x.is("lowp") || x.is("mediump") || x.is("highp") || x.is("const"))
            {
                k += 1;
            }
            if let (Some(ty), Some(name), Some(next)) =
                (toks.get(k), toks.get(k + 1), toks.get(k + 2))
            {
                let dims = next
                    .is("[")
                    .then(|| (k + 2, matching_bracket(&toks, k + 2)));
                let end = dims.map_or(k + 2, |(_, c)| c + 1);
                if structs.contains_key(&ty.text)
                    && name.is_ident()
                    && toks.get(end).is_some_and(|e| e.is(";"))
                {
                    instances.insert(name.text.clone(), ty.text.clone());
                    uniform_decls.push(UniformDecl {
                        start: i,
                        end,
                        instance: name.text.clone(),
                        ty: ty.text.clone(),
                        dims,
                    });
                }
            }
        }
        i += 1;
    }
    // A struct nothing names but its definition (raylib's `struct MaterialProperty { vec3
    // color; int useSampler; sampler2D sampler; };`, declared and never used) loses its opaque
    // members too: GLSL takes such a declaration, naga and WGSL do not.
    let mut mentions: HashMap<&Text, usize> = structs.keys().map(|k| (k, 0)).collect();
    for t in &toks {
        if let Some(n) = mentions.get_mut(&t.text) {
            *n += 1;
        }
    }
    let unused = mentions
        .into_iter()
        .filter(|&(_, n)| n == 1)
        .map(|(k, _)| k);
    let used: std::collections::HashSet<&Text> = instances.values().chain(unused).collect();
    if used.is_empty() {
        return toks;
    }
    let mut out = Vec::with_capacity(toks.len() + 16);
    let mut i = 0;
    let mut depth = 0usize;
    while i < toks.len() {
        let t = &toks[i];
        // A struct definition whose opaque members go: drop them (or the whole definition).
        if depth == 0 && t.is("struct") {
            let opens = toks.get(i + 2).is_some_and(|t| t.is("{"));
            if let Some(name) = toks.get(i + 1).filter(|n| opens && used.contains(&n.text)) {
                let s = &structs[&name.text];
                let close = matching(&toks, i + 2);
                if s.rest == 0 {
                    // Nothing left: the definition goes with its `;`.
                    i = close + 1;
                    if toks.get(i).is_some_and(|x| x.is(";")) {
                        i += 1;
                    }
                    continue;
                }
                let mut k = i;
                while k <= close {
                    let x = &toks[k];
                    if k > i + 2
                        && x.is_ident()
                        && is_opaque_name(&x.text)
                        && is_member_start(&toks, k)
                    {
                        while k < close && !toks[k].is(";") {
                            k += 1;
                        }
                        k += 1;
                        continue;
                    }
                    out.push(x.clone());
                    k += 1;
                }
                i = close + 1;
                continue;
            }
        }
        if let Some(d) = uniform_decls.iter().find(|d| d.start == i) {
            let s = &structs[&d.ty];
            if s.rest > 0 {
                out.extend(toks[d.start..=d.end].iter().cloned());
            }
            let span = toks[d.start].span.to(toks[d.end].span);
            let dims = d.dims.map_or(&[][..], |(o, c)| &toks[o..=c]);
            for (mty, m) in &s.opaque {
                let name = member_name(&d.instance, m);
                let inst = &d.instance;
                let glsl = if dims.is_empty() {
                    format!("{inst}.{m}")
                } else {
                    // The elements are shown as `inst[k].m` (crate::sampler_arrays).
                    format!("{inst}[].{m}")
                };
                shown.push((name.clone(), glsl));
                let mut push = |text: &str, kind: Kind| {
                    let mut tok = toks[d.start].clone();
                    tok.text = Text::from(text);
                    tok.kind = kind;
                    tok.span = span;
                    tok.first = false;
                    tok.space = true;
                    out.push(tok);
                };
                push("uniform", Kind::Ident);
                push(mty.as_str(), Kind::Ident);
                push(name.as_str(), Kind::Ident);
                for x in dims {
                    push(&x.text, x.kind);
                }
                push(";", Kind::Punct);
            }
            i = d.end + 1;
            continue;
        }
        // `lights[i].shadowMap` -> `lights__shadowMap[i]`.
        if t.is_ident()
            && !toks.get(i.wrapping_sub(1)).is_some_and(|p| p.is("."))
            && toks.get(i + 1).is_some_and(|n| n.is("["))
        {
            if let Some(ty) = instances.get(&t.text) {
                let close = matching_bracket(&toks, i + 1);
                if let (Some(dot), Some(m)) = (toks.get(close + 1), toks.get(close + 2)) {
                    if dot.is(".") && structs[ty].opaque.iter().any(|(_, n)| *n == m.text) {
                        let mut tok = t.clone();
                        tok.text = Text::from(member_name(&t.text, &m.text));
                        tok.span = t.span.to(m.span);
                        out.push(tok);
                        out.extend(toks[i + 1..=close].iter().cloned());
                        i = close + 3;
                        continue;
                    }
                }
            }
        }
        match t.single() {
            b'{' => depth += 1,
            b'}' => depth = depth.saturating_sub(1),
            _ => {}
        }
        // `material.diffuse` -> `material__diffuse`.
        if t.is_ident() && !toks.get(i.wrapping_sub(1)).is_some_and(|p| p.is(".")) {
            if let (Some(ty), Some(dot), Some(m)) =
                (instances.get(&t.text), toks.get(i + 1), toks.get(i + 2))
            {
                if dot.is(".") && structs[ty].opaque.iter().any(|(_, n)| *n == m.text) {
                    let mut tok = t.clone();
                    tok.text = Text::from(member_name(&t.text, &m.text));
                    tok.span = t.span.to(m.span);
                    out.push(tok);
                    i += 3;
                    continue;
                }
            }
        }
        out.push(t.clone());
        i += 1;
    }
    out
}

/// A uniform declaration of a struct with opaque members: its tokens from `uniform` to `;`.
struct UniformDecl {
    start: usize,
    end: usize,
    instance: Text,
    ty: Text,
    /// The `[` and `]` of an array of them.
    dims: Option<(usize, usize)>,
}

/// The index of the `]` that closes the `[` at `open` (or the last token).
fn matching_bracket(toks: &[Token], open: usize) -> usize {
    let mut depth = 0usize;
    for (k, t) in toks.iter().enumerate().skip(open) {
        match t.single() {
            b'[' => depth += 1,
            b']' => {
                depth = depth.saturating_sub(1);
                if depth == 0 {
                    return k;
                }
            }
            _ => {}
        }
    }
    toks.len().saturating_sub(1)
}

/// Whether the opaque type at `k` starts a member declaration (after `{` or `;`, or a
/// precision qualifier that does).
fn is_member_start(toks: &[Token], k: usize) -> bool {
    let mut p = k;
    while p > 0 {
        let prev = &toks[p - 1];
        if prev.is("lowp") || prev.is("mediump") || prev.is("highp") {
            p -= 1;
            continue;
        }
        return prev.is("{") || prev.is(";");
    }
    false
}

/// The index of the `}` that closes the `{` at `open` (or the last token; `open` itself when
/// it is no `{`).
fn matching(toks: &[Token], open: usize) -> usize {
    if !toks.get(open).is_some_and(|t| t.is("{")) {
        return open.min(toks.len().saturating_sub(1));
    }
    let mut depth = 0usize;
    for (k, t) in toks.iter().enumerate().skip(open) {
        match t.single() {
            b'{' => depth += 1,
            b'}' => {
                depth = depth.saturating_sub(1);
                if depth == 0 {
                    return k;
                }
            }
            _ => {}
        }
    }
    toks.len().saturating_sub(1)
}

/// The global structs with opaque members.
fn find_structs(toks: &[Token]) -> HashMap<Text, Split> {
    let mut out = HashMap::new();
    let mut depth = 0usize;
    let mut i = 0;
    while i < toks.len() {
        let t = &toks[i];
        if depth == 0 && t.is("struct") {
            if let (Some(name), Some(open)) = (toks.get(i + 1), toks.get(i + 2)) {
                if name.is_ident() && open.is("{") {
                    let close = matching(toks, i + 2);
                    let mut opaque = Vec::new();
                    let mut rest = 0;
                    let mut k = i + 3;
                    while k < close {
                        let x = &toks[k];
                        if x.is_ident() && is_member_start(toks, k) {
                            let opaque_ty = is_opaque_name(&x.text);
                            // type name (, name)* ;
                            let mut n = k + 1;
                            while n < close && !toks[n].is(";") {
                                if toks[n].is_ident()
                                    && (toks[n - 1].is_ident() || toks[n - 1].is(","))
                                {
                                    if opaque_ty {
                                        opaque.push((x.text.clone(), toks[n].text.clone()));
                                    } else {
                                        rest += 1;
                                    }
                                }
                                n += 1;
                            }
                            k = n + 1;
                            continue;
                        }
                        k += 1;
                    }
                    if !opaque.is_empty() {
                        out.insert(name.text.clone(), Split { opaque, rest });
                    }
                    i = close + 1;
                    continue;
                }
            }
        }
        match t.single() {
            b'{' => depth += 1,
            b'}' => depth = depth.saturating_sub(1),
            _ => {}
        }
        i += 1;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::diag::FileId;

    fn tokens(src: &str) -> Vec<Token> {
        let mut d = Vec::new();
        crate::lex::lex(FileId(0), src, &mut d)
    }

    fn text(toks: &[Token]) -> String {
        toks.iter().map(|t| &*t.text).collect::<Vec<_>>().join(" ")
    }

    #[test]
    fn sampler_members_become_uniforms_and_uses_follow() {
        let mut shown = Vec::new();
        let out = split(
            tokens("struct M { sampler2D d; float s; }; uniform M m; void f() { texture(m.d, uv) * m.s; }"),
            &mut shown,
        );
        assert_eq!(
            text(&out),
            "struct M { float s ; } ; uniform M m ; uniform sampler2D m__d ; void f ( ) { texture ( m__d , uv ) * m . s ; }"
        );
        assert_eq!(shown, [("m__d".to_string(), "m.d".to_string())]);
    }

    #[test]
    fn an_array_of_such_structs_gives_arrays_of_samplers() {
        let mut shown = Vec::new();
        let out = split(
            tokens("struct L { sampler2D m; vec3 c; }; uniform L l[N + 1]; void f() { texture(l[i].m, uv) * l[i].c; }"),
            &mut shown,
        );
        assert_eq!(
            text(&out),
            "struct L { vec3 c ; } ; uniform L l [ N + 1 ] ; uniform sampler2D l__m [ N + 1 ] ; void f ( ) { texture ( l__m [ i ] , uv ) * l [ i ] . c ; }"
        );
        assert_eq!(shown, [("l__m".to_string(), "l[].m".to_string())]);
    }

    #[test]
    fn an_unused_struct_loses_its_opaque_members() {
        let mut shown = Vec::new();
        let out = split(
            tokens("struct P { vec3 c; sampler2D sampler; }; struct Q { sampler2D t; }; void main() { }"),
            &mut shown,
        );
        assert_eq!(text(&out), "struct P { vec3 c ; } ; void main ( ) { }");
        assert!(shown.is_empty());
        // A struct something names is left to the later passes.
        let src = "struct P { sampler2D t; }; vec4 f(P p) { return texture(p.t, vec2(0.0)); }";
        assert_eq!(text(&split(tokens(src), &mut shown)), text(&tokens(src)));
    }

    /// Found by fuzzing: `struct S` followed by no `{` (a later definition of `S` has one)
    /// ran the brace counter below zero.
    #[test]
    fn a_struct_name_without_a_body_is_left_alone() {
        let mut shown = Vec::new();
        let src = "struct S x; }; uniform S s; struct S { sampler2D t; float f; };";
        let out = split(tokens(src), &mut shown);
        assert!(!out.is_empty());
        assert_eq!(matching(&tokens("} { }"), 0), 0);
    }
}
