//! Hover, document symbols, go to definition, references and semantic tokens, over the
//! tokens of the program's files (glint's lexer) and the compile's reflection.

use std::path::{Path, PathBuf};

use glint_compat::lex::{lex, Token};
use glint_core::{FileId, Stage};
use lsp_types as lsp;

use crate::analysis::Analysis;
use crate::convert::{position, range, uri};

/// The legacy words whose lowering is not in one of glint-compat's tables (those are asked:
/// `texture_function` for the texture functions, `compat_declaration` for the
/// compatibility matrices, attributes and varyings): the word, what it is, what glint makes
/// of it.
const LEGACY: &[(&str, Legacy, &str)] = &[
    ("attribute", Legacy::Keyword, "a vertex input (`in` since GLSL 130); glint gives it a location in declaration order"),
    ("varying", Legacy::Keyword, "a vertex output and fragment input (`out` / `in` since GLSL 130), matched between the stages by name; glint gives it a location"),
    ("gl_FragColor", Legacy::Variable, "the fragment colour: glint declares an output at location 0 and writes it (`out vec4 fragColor;` since GLSL 130)"),
    ("gl_FragData", Legacy::Variable, "the fragment outputs by index: glint declares one output per index used, at that location"),
    ("ftransform", Legacy::Function, "`gl_ModelViewProjectionMatrix * gl_Vertex`: glint's uniform `gl_ModelViewProjectionMatrix` times the input at location 0"),
];

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Legacy {
    Keyword,
    Function,
    Variable,
}

/// What `word` is if it is a legacy word, and what glint makes of it.
fn legacy(word: &str) -> Option<(Legacy, String)> {
    if let Some((_, kind, what)) = LEGACY.iter().find(|(w, _, _)| *w == word) {
        return Some((*kind, (*what).to_string()));
    }
    if let Some((function, shadow)) = glint_compat::texture_function(word) {
        let what = if shadow {
            format!("glint calls `{function}()` with a comparison sampler, as a `vec4` (what this function returns)")
        } else {
            format!("glint calls `{function}()` on the sampler's texture and sampler")
        };
        return Some((Legacy::Function, what));
    }
    let declared = [Stage::Vertex, Stage::Fragment]
        .into_iter()
        .find_map(|s| glint_compat::compat_declaration(word, s))?;
    Some((
        Legacy::Variable,
        format!("a compatibility-profile built-in: glint declares `{declared}` and reflects it under this name"),
    ))
}

/// The tokens of `text` (preprocessor directives included; errors ignored).
pub fn tokens(text: &str) -> Vec<Token> {
    let mut ignored = Vec::new();
    lex(FileId(0), text, &mut ignored)
}

/// The identifier token at byte `at`.
pub fn ident_at(toks: &[Token], at: usize) -> Option<&Token> {
    toks.iter()
        .find(|t| t.is_ident() && (t.span.start as usize) <= at && at <= t.span.end as usize)
}

const TYPES: &[&str] = &[
    "void",
    "bool",
    "int",
    "uint",
    "float",
    "double",
    "vec2",
    "vec3",
    "vec4",
    "ivec2",
    "ivec3",
    "ivec4",
    "uvec2",
    "uvec3",
    "uvec4",
    "bvec2",
    "bvec3",
    "bvec4",
    "dvec2",
    "dvec3",
    "dvec4",
    "mat2",
    "mat3",
    "mat4",
    "mat2x2",
    "mat2x3",
    "mat2x4",
    "mat3x2",
    "mat3x3",
    "mat3x4",
    "mat4x2",
    "mat4x3",
    "mat4x4",
    "sampler1D",
    "sampler2D",
    "sampler3D",
    "samplerCube",
    "sampler2DShadow",
    "samplerCubeShadow",
    "sampler2DArray",
    "sampler2DArrayShadow",
    "isampler2D",
    "usampler2D",
    "sampler2DMS",
];

/// A declaration at the top level of a file.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Symbol {
    pub name: String,
    pub kind: lsp::SymbolKind,
    /// `uniform mat4`, `in vec4`, `struct`, `vec4 (vec3, float)`.
    pub detail: String,
    /// The name's bytes.
    pub start: usize,
    pub end: usize,
    /// The whole declaration's bytes.
    pub full: (usize, usize),
}

/// The top-level declarations of `text`: uniforms, inputs, outputs, functions, structs,
/// blocks and macros.
pub fn symbols(text: &str) -> Vec<Symbol> {
    let toks = tokens(text);
    let mut out = Vec::new();
    let mut i = 0;
    let mut stmt: Vec<&Token> = Vec::new();
    while i < toks.len() {
        let t = &toks[i];
        if t.first && t.is("#") {
            let line = t.line;
            let words: Vec<&Token> = toks[i..].iter().take_while(|x| x.line == line).collect();
            if words.len() >= 3 && words[1].is("define") && words[2].is_ident() {
                let end = words.last().map_or(t.span.end, |w| w.span.end);
                out.push(Symbol {
                    name: words[2].text.to_string(),
                    kind: lsp::SymbolKind::CONSTANT,
                    detail: "#define".into(),
                    start: words[2].span.start as usize,
                    end: words[2].span.end as usize,
                    full: (t.span.start as usize, end as usize),
                });
            }
            i += words.len();
            continue;
        }
        if t.is("{") {
            // A function body, a struct's or block's members: the statement so far names it.
            let body_end = matching(&toks, i);
            let close = toks
                .get(body_end)
                .map_or(text.len(), |c| c.span.end as usize);
            let start = stmt
                .first()
                .map_or(t.span.start as usize, |s| s.span.start as usize);
            if let Some(s) = stmt.iter().position(|x| x.is("struct")) {
                if let Some(n) = stmt.get(s + 1).filter(|n| n.is_ident()) {
                    out.push(sym(
                        n,
                        lsp::SymbolKind::STRUCT,
                        "struct".into(),
                        start,
                        close,
                    ));
                }
            } else if let Some(p) = stmt.iter().position(|x| x.is("(")) {
                if let Some(n) = p.checked_sub(1).and_then(|k| stmt.get(k)) {
                    let ret: Vec<&str> = stmt[..p - 1].iter().map(|x| x.text.as_str()).collect();
                    out.push(sym(
                        n,
                        lsp::SymbolKind::FUNCTION,
                        ret.join(" "),
                        start,
                        close,
                    ));
                }
            } else if let Some(q) = stmt.first().filter(|q| q.is_ident() && stmt.len() > 1) {
                // A block: `uniform Name { ... } instance;`
                if let Some(n) = stmt.last().filter(|n| n.is_ident() && stmt.len() > 1) {
                    out.push(sym(
                        n,
                        lsp::SymbolKind::NAMESPACE,
                        format!("{} block", q.text),
                        start,
                        close,
                    ));
                }
            }
            i = body_end + 1;
            // A struct declared with variables: `struct S { .. } s;` keeps the statement.
            if !stmt
                .iter()
                .any(|x| x.is("struct") || x.is("uniform") || x.is("in") || x.is("out"))
            {
                stmt.clear();
            } else if toks.get(i).is_some_and(|n| n.is(";")) {
                stmt.clear();
                i += 1;
            }
            continue;
        }
        if t.is(";") {
            declarations(&stmt, t.span.end as usize, &mut out);
            stmt.clear();
            i += 1;
            continue;
        }
        stmt.push(t);
        i += 1;
    }
    out
}

fn sym(n: &Token, kind: lsp::SymbolKind, detail: String, start: usize, end: usize) -> Symbol {
    Symbol {
        name: n.text.to_string(),
        kind,
        detail,
        start: n.span.start as usize,
        end: n.span.end as usize,
        full: (start, end),
    }
}

/// The index of the `}` closing the `{` at `open` (or the last token).
fn matching(toks: &[Token], open: usize) -> usize {
    let mut depth = 0;
    for (j, t) in toks.iter().enumerate().skip(open) {
        if t.is("{") {
            depth += 1;
        } else if t.is("}") {
            depth -= 1;
            if depth == 0 {
                return j;
            }
        }
    }
    toks.len().saturating_sub(1)
}

/// `uniform vec4 a, b[2] = ...;`: a symbol per declarator.
fn declarations(stmt: &[&Token], end: usize, out: &mut Vec<Symbol>) {
    let Some(first) = stmt.first() else { return };
    if stmt.iter().any(|t| t.is("(")) && !stmt.iter().any(|t| t.is("=")) {
        // A prototype: `vec4 f(vec3);`
        if let Some(p) = stmt.iter().position(|x| x.is("(")) {
            if let Some(n) = p
                .checked_sub(1)
                .and_then(|k| stmt.get(k))
                .filter(|n| n.is_ident())
            {
                let ret: Vec<&str> = stmt[..p - 1].iter().map(|x| x.text.as_str()).collect();
                out.push(sym(
                    n,
                    lsp::SymbolKind::FUNCTION,
                    ret.join(" "),
                    first.span.start as usize,
                    end,
                ));
            }
        }
        return;
    }
    let qualifiers = [
        "uniform",
        "in",
        "out",
        "attribute",
        "varying",
        "const",
        "flat",
        "smooth",
        "noperspective",
        "centroid",
        "highp",
        "mediump",
        "lowp",
        "invariant",
        "precision",
    ];
    if first.is("precision") || first.is("layout") && stmt.len() < 4 {
        return;
    }
    let mut k = 0;
    // Skip `layout(...)`.
    if first.is("layout") {
        let mut depth = 0;
        for (j, t) in stmt.iter().enumerate() {
            if t.is("(") {
                depth += 1;
            } else if t.is(")") {
                depth -= 1;
                if depth == 0 {
                    k = j + 1;
                    break;
                }
            }
        }
    }
    let mut words: Vec<&str> = Vec::new();
    while k < stmt.len() && qualifiers.contains(&stmt[k].text.as_str()) {
        words.push(stmt[k].text.as_str());
        k += 1;
    }
    let Some(ty) = stmt.get(k).filter(|t| t.is_ident()) else {
        return;
    };
    let kind = if words.contains(&"uniform") {
        lsp::SymbolKind::FIELD
    } else if words.iter().any(|w| ["in", "attribute"].contains(w)) {
        lsp::SymbolKind::PROPERTY
    } else if words.iter().any(|w| ["out", "varying"].contains(w)) {
        lsp::SymbolKind::EVENT
    } else if words.contains(&"const") {
        lsp::SymbolKind::CONSTANT
    } else {
        lsp::SymbolKind::VARIABLE
    };
    let mut detail = words.join(" ");
    if !detail.is_empty() {
        detail.push(' ');
    }
    detail.push_str(&ty.text);
    // Declarators: the identifiers after the type at bracket depth 0, before '=' or '['.
    let mut depth = 0;
    let mut expect_name = true;
    for t in &stmt[k + 1..] {
        if t.is("(") || t.is("[") || t.is("{") {
            depth += 1;
        } else if t.is(")") || t.is("]") || t.is("}") {
            depth -= 1;
        } else if depth == 0 && t.is(",") {
            expect_name = true;
        } else if depth == 0 && expect_name && t.is_ident() {
            out.push(sym(t, kind, detail.clone(), first.span.start as usize, end));
            expect_name = false;
        }
    }
}

/// Where `name` is declared in `text`: the top-level symbols of that name, and any
/// declaration `TYPE name` (a local or a parameter) or `struct name`.
pub fn declarations_of(text: &str, name: &str) -> Vec<(usize, usize)> {
    let all = symbols(text);
    let mut out: Vec<(usize, usize)> = all
        .iter()
        .filter(|s| s.name == name)
        .map(|s| (s.start, s.end))
        .collect();
    let toks = tokens(text);
    let structs: Vec<&str> = all
        .iter()
        .filter(|s| s.kind == lsp::SymbolKind::STRUCT)
        .map(|s| s.name.as_str())
        .collect();
    for w in toks.windows(2) {
        let (ty, n) = (&w[0], &w[1]);
        if n.is(name)
            && ty.is_ident()
            && (TYPES.contains(&ty.text.as_str()) || structs.iter().any(|s| ty.is(s)))
        {
            let at = (n.span.start as usize, n.span.end as usize);
            if !out.contains(&at) {
                out.push(at);
            }
        }
    }
    out.sort_unstable();
    out
}

fn location(path: &Path, text: &str, start: usize, end: usize) -> Option<lsp::Location> {
    Some(lsp::Location::new(uri(path)?, range(text, start, end)))
}

/// Every file of the program the analysis read, with its text.
fn program_texts(a: &Analysis) -> Vec<(PathBuf, &str)> {
    a.files
        .iter()
        .map(|(_, f)| (PathBuf::from(&f.name), f.text.as_str()))
        .collect()
}

/// Go to definition: an `#include` goes to the file; a name to its declarations in every
/// file of the program (a varying to both stages'), a local one to the nearest before it.
pub fn definition(a: &Analysis, path: &Path, text: &str, at: usize) -> Vec<lsp::Location> {
    let line_start = text[..at.min(text.len())].rfind('\n').map_or(0, |i| i + 1);
    let line = text[line_start..].lines().next().unwrap_or("");
    if let Some(rest) = line.trim_start().strip_prefix('#') {
        if let Some(name) = rest.trim_start().strip_prefix("include") {
            let name = name.trim().trim_matches(['"', '<', '>']);
            let target = path.parent().map(|d| d.join(name));
            let found = a
                .files
                .iter()
                .map(|(_, f)| PathBuf::from(&f.name))
                .find(|p| Some(p) == target.as_ref() || p.ends_with(name))
                .or(target.filter(|t| t.is_file()));
            return found
                .and_then(|p| Some(lsp::Location::new(uri(&p)?, lsp::Range::default())))
                .into_iter()
                .collect();
        }
    }
    let toks = tokens(text);
    let Some(word) = ident_at(&toks, at) else {
        return Vec::new();
    };
    let name = word.text.as_str();
    // A local: the nearest declaration before the use, in this file's function.
    let here = declarations_of(text, name);
    let globals: Vec<(usize, usize)> = symbols(text)
        .into_iter()
        .filter(|s| s.name == name)
        .map(|s| (s.start, s.end))
        .collect();
    let locals: Vec<&(usize, usize)> = here.iter().filter(|d| !globals.contains(d)).collect();
    if let Some(d) = locals
        .iter()
        .rev()
        .find(|d| d.0 <= word.span.start as usize)
    {
        return location(path, text, d.0, d.1).into_iter().collect();
    }
    let mut out = Vec::new();
    for (p, t) in program_texts(a) {
        for s in symbols(t).into_iter().filter(|s| s.name == name) {
            out.extend(location(&p, t, s.start, s.end));
        }
    }
    out
}

/// Every use of the name at `at` in the program's files.
pub fn references(a: &Analysis, text: &str, at: usize) -> Vec<lsp::Location> {
    let toks = tokens(text);
    let Some(word) = ident_at(&toks, at) else {
        return Vec::new();
    };
    let mut out = Vec::new();
    for (p, t) in program_texts(a) {
        for tok in tokens(t)
            .iter()
            .filter(|x| x.is_ident() && x.is(&word.text))
        {
            out.extend(location(
                &p,
                t,
                tok.span.start as usize,
                tok.span.end as usize,
            ));
        }
    }
    out
}

/// A member of a buffer block or of the push-constant block (or of a struct either holds):
/// its std430 offset, size and strides as naga laid them out, and its block.
fn buffer_hover(r: &glint_core::reflect::Reflection, name: &str) -> Option<String> {
    use glint_core::reflect::BufferMember;
    fn find<'a>(list: &'a [BufferMember], name: &str) -> Option<(&'a BufferMember, bool)> {
        list.iter()
            .find(|m| m.name == name)
            .map(|m| (m, true))
            .or_else(|| {
                list.iter()
                    .find_map(|m| find(&m.members, name).map(|(x, _)| (x, false)))
            })
    }
    let line = |m: &BufferMember, top: bool| {
        let mut s = format!(
            "std430: offset {}{}, size {}",
            m.offset,
            if top { "" } else { " in its struct" },
            m.size
        );
        if let Some(st) = m.array_stride {
            s.push_str(&format!(", array stride {st}"));
        }
        s
    };
    for b in &r.storage_buffers {
        let access = if b.read_only {
            "read-only"
        } else {
            "read-write"
        };
        let block = format!(
            "buffer block `{}` (set {}, binding {}, {access}), {} bytes{}",
            b.name,
            b.set,
            b.binding,
            b.size,
            if b.runtime_array.is_some() {
                " before its runtime-sized array"
            } else {
                ""
            }
        );
        if let Some(a) = b.runtime_array.as_ref().filter(|a| a.name == name) {
            return Some(format!(
                "**buffer member** `{} {}[]`

std430: runtime-sized, offset {}, element stride {}: a buffer of n elements holds {} + n * {} bytes

{block}",
                a.ty, a.name, a.offset, a.element_stride, a.offset, a.element_stride
            ));
        }
        let nested = b.runtime_array.as_ref().map_or(&[][..], |a| &a.members[..]);
        if let Some((m, top)) =
            find(&b.members, name).or_else(|| find(nested, name).map(|(m, _)| (m, false)))
        {
            return Some(format!(
                "**buffer member** `{} {}`

{}

{block}",
                m.ty,
                m.name,
                line(m, top)
            ));
        }
    }
    let p = r.push_constants.as_ref()?;
    let (m, top) = find(&p.members, name)?;
    Some(format!(
        "**push constant** `{} {}`

{}

push-constant block `{}` (immediate data), {} bytes",
        m.ty,
        m.name,
        line(m, top),
        p.name,
        p.size
    ))
}

/// Hover: a uniform's std140 layout, binding and generated Rust field; a varying's two
/// declarations and location; a vertex input's location and format; what a legacy built-in
/// becomes.
pub fn hover(a: &Analysis, path: &Path, text: &str, at: usize) -> Option<lsp::Hover> {
    let toks = tokens(text);
    let word = ident_at(&toks, at)?;
    let name = word.text.as_str();
    let compiled = hover_text(a, path, name);
    let markdown = match (legacy(name), compiled) {
        (Some((_, what)), Some(c)) => format!("**{name}** (legacy GLSL)\n\n{what}\n\n---\n\n{c}"),
        (Some((_, what)), None) => format!("**{name}** (legacy GLSL)\n\n{what}"),
        (None, c) => c?,
    };
    Some(lsp::Hover {
        contents: lsp::HoverContents::Markup(lsp::MarkupContent {
            kind: lsp::MarkupKind::Markdown,
            value: markdown,
        }),
        range: Some(range(
            text,
            word.span.start as usize,
            word.span.end as usize,
        )),
    })
}

fn hover_text(a: &Analysis, path: &Path, name: &str) -> Option<String> {
    let c = a.last_good()?;
    let r = glint_core::reflect::reflect(c);
    let p = &c.program;
    for b in &r.uniform_blocks {
        let Some(m) = b.members.iter().find(|m| m.name == name) else {
            continue;
        };
        let mut s = format!("**uniform** `{} {}`\n\n", m.ty, m.name);

        let uniform = p.uniforms.iter().find(|u| u.name == name);
        let align = uniform.map(|u| p.std140_align_size(&u.storage).0);
        s.push_str(&format!("std140: offset {}, size {}", m.offset, m.size));
        if let Some(al) = align {
            s.push_str(&format!(", alignment {al}"));
        }
        if let Some(st) = m.array_stride {
            s.push_str(&format!(", array stride {st}"));
        }
        if let Some(st) = m.matrix_stride {
            s.push_str(&format!(", matrix stride {st}"));
        }
        s.push_str(&format!(
            "\n\nblock `{}` (set {}, binding {}), {} bytes",
            b.name, b.set, b.binding, b.size
        ));
        if b.default {
            if let Some(u) = uniform {
                let (field, ty) = glint_build::codegen::rust_field(&u.name, &u.ty, p);
                s.push_str(&format!(
                    "\n\nRust (glint-build): `{}::Uniforms::{field}: {ty}`",
                    a.key.name
                ));
            }
        }
        if !m.stages.is_empty() {
            let stages: Vec<String> = m.stages.iter().map(ToString::to_string).collect();
            s.push_str(&format!("\n\nread by: {}", stages.join(", ")));
        }
        return Some(s);
    }
    if let Some(s) = buffer_hover(&r, name) {
        return Some(s);
    }
    if let Some(x) = r.resources.iter().find(|x| x.name == name) {
        let mut s = format!(
            "**{}** `{} {}`: set {}, binding {}",
            match x.kind {
                glint_core::reflect::ResourceKind::Texture => "texture",
                glint_core::reflect::ResourceKind::Sampler => "sampler",
                glint_core::reflect::ResourceKind::StorageTexture => "storage texture",
            },
            x.ty,
            x.name,
            x.set,
            x.binding
        );
        if let (Some(f), Some(acc)) = (&x.format, &x.access) {
            s.push_str(&format!(", format {f}, access {acc}"));
        }
        return Some(s);
    }
    if let Some(t) = r.textures.iter().find(|t| t.name == name) {
        let sampler = r.samplers.iter().find(|s| s.name == name);
        let mut s = format!(
            "**texture** `{}` ({} {}): set {}, binding {}",
            t.name, t.dimension, t.sample_type, t.set, t.binding
        );
        if let Some(sm) = sampler {
            s.push_str(&format!(
                "\n\nits sampler `{}`: binding {}",
                sm.sampler_name, sm.binding
            ));
        }
        return Some(s);
    }
    if let Some(v) = r.varyings.iter().find(|v| v.name == name) {
        let mut s = format!(
            "**varying** `{} {}` at location {} ({})\n",
            v.ty, v.name, v.location, v.interpolation
        );
        for (id, f) in a.files.iter() {
            let stage = a.stage_of(id);
            for (start, _) in declarations_of(&f.text, name) {
                let line_start = f.text[..start].rfind('\n').map_or(0, |i| i + 1);
                let line = f.text[line_start..].lines().next().unwrap_or("").trim();
                let pos = position(&f.text, start);
                let file = Path::new(&f.name)
                    .file_name()
                    .map_or_else(|| f.name.clone(), |n| n.to_string_lossy().into_owned());
                s.push_str(&format!(
                    "\n- {}: `{line}` ({file}:{})",
                    stage.map_or_else(|| "include".to_string(), |st| st.to_string()),
                    pos.line + 1
                ));
            }
        }
        return Some(s);
    }
    let stage = a.file_of(path).and_then(|id| a.stage_of(id));
    if stage == Some(Stage::Vertex) {
        if let Some(i) = r.vertex_inputs.iter().find(|i| i.name == name) {
            return Some(format!(
                "**vertex input** `{} {}` at location {} (`wgpu::VertexFormat::{}`)",
                i.ty, i.name, i.location, i.format
            ));
        }
    }
    if let Some(o) = r.fragment_outputs.iter().find(|o| o.name == name) {
        return Some(format!(
            "**fragment output** `{} {}` at location {}",
            o.ty, o.name, o.location
        ));
    }
    None
}

/// The semantic token legend: legacy keywords, functions and variables, all `deprecated`.
pub fn legend() -> lsp::SemanticTokensLegend {
    lsp::SemanticTokensLegend {
        token_types: vec![
            lsp::SemanticTokenType::KEYWORD,
            lsp::SemanticTokenType::FUNCTION,
            lsp::SemanticTokenType::VARIABLE,
        ],
        token_modifiers: vec![lsp::SemanticTokenModifier::DEPRECATED],
    }
}

/// The legacy words of `text` as semantic tokens (relative positions, UTF-16 lengths).
pub fn semantic_tokens(text: &str) -> Vec<lsp::SemanticToken> {
    let mut out = Vec::new();
    let (mut line, mut col) = (0u32, 0u32);
    for t in tokens(text).iter().filter(|t| t.is_ident()) {
        let Some((kind, _)) = legacy(&t.text) else {
            continue;
        };
        let pos = position(text, t.span.start as usize);
        let delta_line = pos.line - line;
        let delta_start = if delta_line == 0 {
            pos.character - col
        } else {
            pos.character
        };
        out.push(lsp::SemanticToken {
            delta_line,
            delta_start,
            length: t.text.encode_utf16().count() as u32,
            token_type: match kind {
                Legacy::Keyword => 0,
                Legacy::Function => 1,
                Legacy::Variable => 2,
            },
            token_modifiers_bitset: 1,
        });
        line = pos.line;
        col = pos.character;
    }
    out
}

/// The document symbols of `text`.
#[allow(deprecated)] // `DocumentSymbol::deprecated` has to be written
pub fn document_symbols(text: &str) -> Vec<lsp::DocumentSymbol> {
    symbols(text)
        .into_iter()
        .map(|s| lsp::DocumentSymbol {
            name: s.name,
            detail: Some(s.detail),
            kind: s.kind,
            tags: None,
            deprecated: None,
            range: range(text, s.full.0, s.full.1),
            selection_range: range(text, s.start, s.end),
            children: None,
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn symbols_of_a_legacy_shader() {
        let text = "#version 150\n#define N 4\nin vec4 vPosition;\nuniform mat4 ModelView, Projection;\nout vec4 color;\nstruct Light { vec4 p; };\nuniform Light lights[N];\nvec4 shade(vec3 n) { return vec4(n, 1.0); }\nvoid main() { color = shade(vPosition.xyz); }\n";
        let got: Vec<(String, lsp::SymbolKind, String)> = symbols(text)
            .into_iter()
            .map(|s| (s.name, s.kind, s.detail))
            .collect();
        let want = [
            ("N", lsp::SymbolKind::CONSTANT, "#define"),
            ("vPosition", lsp::SymbolKind::PROPERTY, "in vec4"),
            ("ModelView", lsp::SymbolKind::FIELD, "uniform mat4"),
            ("Projection", lsp::SymbolKind::FIELD, "uniform mat4"),
            ("color", lsp::SymbolKind::EVENT, "out vec4"),
            ("Light", lsp::SymbolKind::STRUCT, "struct"),
            ("lights", lsp::SymbolKind::FIELD, "uniform Light"),
            ("shade", lsp::SymbolKind::FUNCTION, "vec4"),
            ("main", lsp::SymbolKind::FUNCTION, "void"),
        ];
        let want: Vec<(String, lsp::SymbolKind, String)> = want
            .iter()
            .map(|(n, k, d)| (n.to_string(), *k, d.to_string()))
            .collect();
        assert_eq!(got, want);
    }

    #[test]
    fn locals_and_parameters_are_declarations() {
        let text = "float f(vec3 n) { float d = dot(n, n); return d; }\n";
        assert_eq!(declarations_of(text, "n"), vec![(13, 14)]);
        assert_eq!(declarations_of(text, "d"), vec![(24, 25)]);
    }
}
