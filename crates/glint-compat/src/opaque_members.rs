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
//! A function that takes such a struct whole (`vec3 shade(Material m)`, reading
//! `texture(m.diffuse, uv)`) gets the opaque members as sampler parameters of their own
//! (`Material m, sampler2D m__diffuse`), and its calls pass them (`shade(material)` becomes
//! `shade(material, material__diffuse)`): glint's sampler parameters then take it from there.
//!
//! It works on the preprocessed tokens of one stage, before parsing. Not taken (left to the
//! later stages' errors): a struct argument that is neither a uniform nor a parameter of the
//! caller (an element of a local array, a call's result), and calls nested in the arguments
//! of such a call.

use std::collections::{HashMap, HashSet};

use crate::lex::{self, arguments, closing, Kind, Text, Token};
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
    let decls = uniform_decls(&toks, &structs);
    let instances: HashMap<Text, Text> = decls
        .iter()
        .map(|d| (d.instance.clone(), d.ty.clone()))
        .collect();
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
    let used: HashSet<Text> = instances.values().cloned().chain(unused.cloned()).collect();
    if used.is_empty() {
        return toks;
    }
    // Functions that take such a struct whole get its opaque members as parameters of their
    // own; the indices of the uniform declarations are found again after.
    let arrays: HashSet<Text> = decls
        .iter()
        .filter(|d| d.dims.is_some())
        .map(|d| d.instance.clone())
        .collect();
    let toks = whole_struct_parameters(toks, &structs, &used, &instances, &arrays);
    let uniform_decls = uniform_decls(&toks, &structs);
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
                    let mut tok = toks[d.start].derived(text, kind, true);
                    tok.span = span;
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
            if let (Some(ty), Some(close)) = (instances.get(&t.text), closing(&toks, i + 1)) {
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

/// The global uniforms of the structs in `structs` (`uniform [precision] S name ([N])? ;`).
fn uniform_decls(toks: &[Token], structs: &HashMap<Text, Split>) -> Vec<UniformDecl> {
    let mut out = Vec::new();
    for (i, t) in lex::at_global_scope(toks) {
        if !t.is("uniform") {
            continue;
        }
        let mut k = i + 1;
        while toks
            .get(k)
            .is_some_and(|x| x.is("lowp") || x.is("mediump") || x.is("highp") || x.is("const"))
        {
            k += 1;
        }
        let (Some(ty), Some(name), Some(next)) = (toks.get(k), toks.get(k + 1), toks.get(k + 2))
        else {
            continue;
        };
        let dims = if next.is("[") {
            match closing(toks, k + 2) {
                Some(c) => Some((k + 2, c)),
                None => continue,
            }
        } else {
            None
        };
        let end = dims.map_or(k + 2, |(_, c)| c + 1);
        if structs.contains_key(&ty.text)
            && name.is_ident()
            && toks.get(end).is_some_and(|e| e.is(";"))
        {
            out.push(UniformDecl {
                start: i,
                end,
                instance: name.text.clone(),
                ty: ty.text.clone(),
                dims,
            });
        }
    }
    out
}

/// A function parameter `S p` of a struct `S` with opaque members becomes `S p, T1 p__m1,
/// ...` (just the opaque ones where nothing else is left of `S`); `p.m1` in its body becomes
/// `p__m1`; and each call passes them: an argument `inst` (a uniform of `S`, or a parameter
/// of `S` of the calling function) becomes `inst, inst__m1, ...`, `inst[i]` (an array of
/// them) `inst[i], inst__m1[i], ...`.
fn whole_struct_parameters(
    toks: Vec<Token>,
    structs: &HashMap<Text, Split>,
    used: &HashSet<Text>,
    instances: &HashMap<Text, Text>,
    arrays: &HashSet<Text>,
) -> Vec<Token> {
    // Functions (by name) and, per parameter, the struct it takes (if one of those).
    let mut functions: HashMap<Text, Vec<Option<Text>>> = HashMap::new();
    for (i, t) in lex::at_global_scope(&toks) {
        if !t.is_ident() || i == 0 || !toks[i - 1].is_ident() {
            continue;
        }
        if !toks.get(i + 1).is_some_and(|n| n.is("(")) {
            continue;
        }
        let Some(params) = arguments(&toks, i + 1) else {
            continue;
        };
        let types: Vec<Option<Text>> = params
            .iter()
            .map(|r| {
                toks[r.clone()]
                    .iter()
                    .find(|x| used.contains(&x.text))
                    .map(|x| x.text.clone())
            })
            .collect();
        if types.iter().any(Option::is_some) {
            functions.insert(t.text.clone(), types);
        }
    }
    if functions.is_empty() {
        return toks;
    }
    let mut out = Vec::with_capacity(toks.len() + 32);
    // The current function's struct parameters: name -> struct.
    let mut locals: HashMap<Text, Text> = HashMap::new();
    let mut depth = 0usize;
    let mut i = 0;
    while i < toks.len() {
        let t = &toks[i];
        match t.single() {
            b'{' => depth += 1,
            b'}' => {
                depth = depth.saturating_sub(1);
                if depth == 0 {
                    locals.clear();
                }
            }
            _ => {}
        }
        // A function's header: rewrite its struct parameters.
        if depth == 0 && t.is_ident() && i > 0 && toks[i - 1].is_ident() {
            if let (Some(types), true) = (
                functions.get(&t.text),
                toks.get(i + 1).is_some_and(|n| n.is("(")),
            ) {
                let Some(params) = arguments(&toks, i + 1) else {
                    // No `)`: left to the parser's error.
                    out.push(t.clone());
                    i += 1;
                    continue;
                };
                let close = params.last().map_or(i + 2, |r| r.end);
                out.push(t.clone());
                out.push(toks[i + 1].clone());
                for (k, r) in params.iter().enumerate() {
                    if k > 0 {
                        out.push(toks[r.start - 1].clone());
                    }
                    let param = &toks[r.clone()];
                    let Some(st) = types.get(k).and_then(Option::as_ref) else {
                        out.extend(param.iter().cloned());
                        continue;
                    };
                    let split = &structs[st];
                    let name = param
                        .iter()
                        .skip_while(|x| x.text != *st)
                        .nth(1)
                        .filter(|x| x.is_ident());
                    let Some(name) = name else {
                        // A prototype's unnamed parameter: the members have no names either.
                        out.extend(param.iter().cloned());
                        continue;
                    };
                    locals.insert(name.text.clone(), st.clone());
                    let mut first = true;
                    if split.rest > 0 {
                        out.extend(param.iter().cloned());
                        first = false;
                    }
                    for (mty, m) in &split.opaque {
                        if !first {
                            out.push(name.derived(",", Kind::Punct, true));
                        }
                        first = false;
                        out.push(name.derived(mty, Kind::Ident, true));
                        out.push(name.derived(&member_name(&name.text, m), Kind::Ident, true));
                    }
                }
                out.push(toks[close].clone());
                i = close + 1;
                continue;
            }
        }
        // `p.m` of a struct parameter.
        if depth > 0 && t.is_ident() && !(i > 0 && toks[i - 1].is(".")) {
            if let (Some(st), Some(dot), Some(m)) =
                (locals.get(&t.text), toks.get(i + 1), toks.get(i + 2))
            {
                if dot.is(".") && structs[st].opaque.iter().any(|(_, n)| *n == m.text) {
                    let mut tok = t.clone();
                    tok.text = Text::from(member_name(&t.text, &m.text));
                    tok.span = t.span.to(m.span);
                    out.push(tok);
                    i += 3;
                    continue;
                }
            }
        }
        // A call: pass the opaque members after each struct argument.
        if depth > 0 && t.is_ident() && toks.get(i + 1).is_some_and(|n| n.is("(")) {
            if let Some(types) = functions.get(&t.text) {
                let Some(args) = arguments(&toks, i + 1) else {
                    out.push(t.clone());
                    i += 1;
                    continue;
                };
                let close = args.last().map_or(i + 2, |r| r.end);
                out.push(t.clone());
                out.push(toks[i + 1].clone());
                for (k, r) in args.iter().enumerate() {
                    if k > 0 {
                        out.push(toks[r.start - 1].clone());
                    }
                    let arg = &toks[r.clone()];
                    let st = types.get(k).and_then(Option::as_ref);
                    let root = arg.first().filter(|a| a.is_ident());
                    let indexed =
                        arg.len() > 1 && arg[1].is("[") && closing(arg, 1) == Some(arg.len() - 1);
                    let whole = arg.len() == 1 || indexed;
                    // A parameter of the calling function (whole), or a uniform (indexed
                    // exactly when it is an array).
                    let known = root.is_some_and(|a| match locals.get(&a.text) {
                        Some(of) => Some(of) == st && !indexed,
                        None => instances.get(&a.text) == st && indexed == arrays.contains(&a.text),
                    });
                    match (st, root) {
                        (Some(st), Some(a)) if whole && known => {
                            let split = &structs[st];
                            let mut first = true;
                            if split.rest > 0 {
                                out.extend(arg.iter().cloned());
                                first = false;
                            }
                            for (_, m) in &split.opaque {
                                if !first {
                                    out.push(a.derived(",", Kind::Punct, true));
                                }
                                first = false;
                                let mut e = a.clone();
                                e.text = Text::from(member_name(&a.text, m));
                                out.push(e);
                                out.extend(arg[1..].iter().cloned());
                            }
                        }
                        _ => out.extend(arg.iter().cloned()),
                    }
                }
                out.push(toks[close].clone());
                i = close + 1;
                continue;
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
    let last = toks.len().saturating_sub(1);
    if toks.get(open).is_some_and(|t| t.is("{")) {
        closing(toks, open).unwrap_or(last)
    } else {
        open.min(last)
    }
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
    fn a_struct_passed_whole_takes_its_samplers_along() {
        let mut shown = Vec::new();
        let out = split(
            tokens("struct M { sampler2D d; float s; }; uniform M m; uniform M ms[2]; vec4 f(in M p, float k) { return texture(p.d, uv) * p.s * k; } vec4 g(M q) { return f(q, 1.0); } void main() { c = f(m, 2.0) + g(ms[1]); }"),
            &mut shown,
        );
        assert_eq!(
            text(&out),
            "struct M { float s ; } ; uniform M m ; uniform sampler2D m__d ; uniform M ms [ 2 ] ; uniform sampler2D ms__d [ 2 ] ; \
             vec4 f ( in M p , sampler2D p__d , float k ) { return texture ( p__d , uv ) * p . s * k ; } \
             vec4 g ( M q , sampler2D q__d ) { return f ( q , q__d , 1.0 ) ; } \
             void main ( ) { c = f ( m , m__d , 2.0 ) + g ( ms [ 1 ] , ms__d [ 1 ] ) ; }"
        );
        // Nothing left of the struct but samplers: only they are passed.
        let out = split(
            tokens("struct T { sampler2D a; sampler2D b; }; uniform T t; vec4 f(T x) { return texture(x.a, uv) + texture(x.b, uv); } void main() { c = f(t); }"),
            &mut shown,
        );
        assert_eq!(
            text(&out),
            "uniform sampler2D t__a ; uniform sampler2D t__b ; vec4 f ( sampler2D x__a , sampler2D x__b ) { return texture ( x__a , uv ) + texture ( x__b , uv ) ; } void main ( ) { c = f ( t__a , t__b ) ; }"
        );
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
