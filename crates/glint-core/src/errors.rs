//! naga's errors, converted once, here, into glint's [`Diagnostic`] in GLSL words: spans mapped
//! back to the user's file, arena handles (`[3]`) and IR type names replaced.

use glint_compat::{Diagnostic, LoweredStage, Span};
use naga::front::glsl::{ErrorKind, ExpectedToken};

/// The user's span for a naga span in the lowered source.
pub fn map_span(stage: &LoweredStage, span: naga::Span) -> Span {
    let fallback = Span::new(stage.file, 0, 0);
    match span.to_range() {
        Some(r) => stage.map.map(r.start, r.end).unwrap_or(fallback),
        None => fallback,
    }
}

fn token_text(t: &ExpectedToken) -> String {
    let s = t.to_string();
    let punct = [
        ("Semicolon", "';'"),
        ("LeftParen", "'('"),
        ("RightParen", "')'"),
        ("LeftBrace", "'{'"),
        ("RightBrace", "'}'"),
        ("LeftBracket", "'['"),
        ("RightBracket", "']'"),
        ("Comma", "','"),
        ("Dot", "'.'"),
        ("Assign", "'='"),
        ("Colon", "':'"),
        ("Question", "'?'"),
    ];
    for (k, v) in punct {
        if s == k {
            return v.to_string();
        }
    }
    s
}

/// Replaces glint's generated names with the user's.
pub fn user_words(s: &str) -> String {
    s.replace("glint_std140_", "")
        .replace("glint_load_", "")
        .replace("glint_at_", "")
        .replace("glint_main", "main")
}

/// A naga GLSL front-end error.
pub fn from_glsl(stage: &LoweredStage, e: &naga::front::glsl::Error) -> Diagnostic {
    let span = map_span(stage, e.meta);
    let found = e
        .meta
        .to_range()
        .and_then(|r| stage.source.get(r))
        .unwrap_or("")
        .to_string();
    let (code, msg) = match &e.kind {
        ErrorKind::InvalidToken(_, expected) => {
            let list: Vec<String> = expected.iter().map(token_text).collect();
            let list = match list.len() {
                0 => "something else".to_string(),
                1 => list[0].clone(),
                n => format!("{} or {}", list[..n - 1].join(", "), list[n - 1]),
            };
            ("E1001", format!("syntax error: expected {list}, found '{}'", user_words(&found)))
        }
        ErrorKind::EndOfFile => ("E1001", "syntax error: unexpected end of file".to_string()),
        ErrorKind::UnknownVariable(v) => ("E1002", format!("'{}' is not declared", user_words(v))),
        ErrorKind::UnknownType(t) => ("E1003", format!("unknown type '{}'", user_words(t))),
        ErrorKind::UnknownField(f) => ("E1004", format!("no field named '{f}'")),
        ErrorKind::UnknownLayoutQualifier(q) => {
            ("E1005", format!("unknown layout qualifier '{q}'"))
        }
        ErrorKind::VariableAlreadyDeclared(v) => {
            ("E1006", format!("'{}' is already declared", user_words(v)))
        }
        ErrorKind::UnsupportedMatrixWithTwoRowsInStd140 { columns } => (
            "E1010",
            format!("a struct member of type mat{columns}x2 is not supported: naga lays out every struct with std140, which it cannot do for matrices with two rows; store the columns as vec2 members"),
        ),
        ErrorKind::NotImplemented(what) => ("E1007", format!("not supported: {what}")),
        ErrorKind::SemanticError(s) => ("E1008", user_words(&lower_first(&clean(s)))),
        other => ("E1009", user_words(&lower_first(&clean(&other.to_string())))),
    };
    Diagnostic::error(code, msg).at(span, "here")
}

/// A naga validation error, with every span it carries.
pub fn from_validation(
    stage: &LoweredStage,
    module: &naga::Module,
    e: &naga::WithSpan<naga::valid::ValidationError>,
) -> Diagnostic {
    let mut chain = Vec::new();
    let mut src: Option<&dyn std::error::Error> = Some(e.as_inner());
    while let Some(s) = src {
        chain.push(describe(module, &s.to_string()));
        src = s.source();
    }
    // The innermost cause says what is wrong; the outer ones say where.
    let message = chain.last().cloned().unwrap_or_default();
    let mut d = Diagnostic::error("E1100", lower_first(&message));
    let mut first = true;
    for (span, label) in e.spans() {
        let s = map_span(stage, *span);
        let label = describe(module, label);
        if first {
            d = d.at(s, label);
            first = false;
        } else {
            d = d.also(s, label);
        }
    }
    if first {
        d = d.at(Span::new(stage.file, 0, 0), "in this shader");
    }
    for outer in chain.iter().rev().skip(1) {
        d = d.note(lower_first(outer));
    }
    d
}

fn lower_first(s: &str) -> String {
    let mut c = s.chars();
    match c.next() {
        Some(f) if !s.starts_with("GL") && !s.starts_with("SPIR") => {
            f.to_lowercase().collect::<String>() + c.as_str()
        }
        _ => s.to_string(),
    }
}

fn clean(s: &str) -> String {
    s.replace("naga::ir::", "").replace("naga::", "")
}

/// Rewrites `[N]` handles: `[N] (of type [M])` -> `a value of type T`, `type [M]` -> `type T`,
/// any other handle is dropped.
fn describe(module: &naga::Module, s: &str) -> String {
    let s = clean(s);
    let mut out = String::new();
    let mut rest = s.as_str();
    while let Some(open) = rest.find('[') {
        let Some(close) = rest[open..].find(']') else {
            break;
        };
        let inner = &rest[open + 1..open + close];
        let Ok(n) = inner.parse::<usize>() else {
            out.push_str(&rest[..=open]);
            rest = &rest[open + 1..];
            continue;
        };
        let before = &rest[..open];
        let after = &rest[open + close + 1..];
        if before.ends_with("type ") || before.ends_with("Type ") {
            out.push_str(before);
            out.push('\'');
            out.push_str(&type_name(module, n));
            out.push('\'');
            rest = after;
        } else if let Some(tail) = after.strip_prefix(" (of type [") {
            let end = tail.find("])").unwrap_or(0);
            let m = tail[..end].parse::<usize>().unwrap_or(usize::MAX);
            out.push_str(before);
            out.push_str(&format!("a value of type '{}'", type_name(module, m)));
            rest = tail.get(end + 2..).unwrap_or("");
        } else {
            out.push_str(before.trim_end_matches(' '));
            rest = after;
        }
    }
    out.push_str(rest);
    user_words(&out.replace("Expression", "expression").replace("  ", " "))
}

/// The GLSL spelling of naga's type `n`.
pub fn type_name(module: &naga::Module, n: usize) -> String {
    let Some((_, ty)) = module.types.iter().nth(n) else {
        return "?".into();
    };
    glsl_type(module, ty)
}

pub fn glsl_type(module: &naga::Module, ty: &naga::Type) -> String {
    use naga::{ScalarKind as K, TypeInner as T};
    let scalar = |s: naga::Scalar| match (s.kind, s.width) {
        (K::Bool, _) => "bool",
        (K::Sint, _) => "int",
        (K::Uint, _) => "uint",
        (K::Float, 8) => "double",
        (K::Float, _) => "float",
        _ => "?",
    };
    let prefix = |s: naga::Scalar| match s.kind {
        K::Bool => "b",
        K::Sint => "i",
        K::Uint => "u",
        K::Float if s.width == 8 => "d",
        _ => "",
    };
    match &ty.inner {
        T::Scalar(s) => scalar(*s).to_string(),
        T::Vector { size, scalar: s } => format!("{}vec{}", prefix(*s), *size as u8),
        T::Matrix { columns, rows, .. } if *columns as u8 == *rows as u8 => {
            format!("mat{}", *columns as u8)
        }
        T::Matrix { columns, rows, .. } => format!("mat{}x{}", *columns as u8, *rows as u8),
        T::Array { base, size, .. } => {
            let n = match size {
                naga::ArraySize::Constant(n) => n.to_string(),
                _ => String::new(),
            };
            format!("{}[{n}]", glsl_type(module, &module.types[*base]))
        }
        T::Struct { .. } => user_words(ty.name.as_deref().unwrap_or("struct")),
        T::Image { .. } => "texture".into(),
        T::Sampler { comparison: true } => "samplerShadow".into(),
        T::Sampler { .. } => "sampler".into(),
        T::Pointer { base, .. } => glsl_type(module, &module.types[*base]),
        _ => ty.name.clone().unwrap_or_else(|| "value".into()),
    }
}
