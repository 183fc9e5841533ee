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
        // naga's type resolver words this as a Rust value dump: say it in GLSL.
        ErrorKind::SemanticError(s) if s.contains("IncompatibleOperands") => {
            let op = ["Equal", "NotEqual"]
                .into_iter()
                .find(|op| s.contains(&format!("\"{op}(")))
                .map_or("this operator", |op| if op == "Equal" { "'=='" } else { "'!='" });
            (
                "E1011",
                format!("{op} cannot take these operands here: structs and arrays cannot be compared whole in WGSL or SPIR-V; compare their members"),
            )
        }
        ErrorKind::SemanticError(s) => ("E1008", semantic(&user_words(&lower_first(&clean(s))))),
        other => ("E1009", user_words(&lower_first(&clean(&other.to_string())))),
    };
    Diagnostic::error(code, msg).at(span, "here")
}

/// A naga validation error, with every span it carries. The last span is the most specific
/// (the expression), so it is the primary one.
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
    let message = specific_message(module, e.as_inner())
        .unwrap_or_else(|| rephrase(&lower_first(chain.last().map_or("", String::as_str))));
    let mut d = Diagnostic::error("E1100", lower_first(&message));
    let spans: Vec<_> = e.spans().collect();
    for (i, (span, label)) in spans.iter().enumerate().rev() {
        let s = map_span(stage, *span);
        let label = match describe(module, label).as_str() {
            "Function" => "in this function".to_string(),
            "expression" => "this expression".to_string(),
            other => other.to_string(),
        };
        if i == spans.len() - 1 {
            d = d.at(s, label);
        } else {
            d = d.also(s, label);
        }
    }
    if spans.is_empty() {
        d = d.at(Span::new(stage.file, 0, 0), "in this shader");
    }
    for outer in chain.iter().rev().skip(1) {
        let outer = lower_first(outer);
        if let Some(name) = outer
            .strip_prefix("function ")
            .or_else(|| outer.strip_prefix("entry point "))
            .and_then(|r| r.strip_suffix(" is invalid"))
        {
            d = d.note(format!(
                "in function {}",
                name.split(" at ").next().unwrap_or(name)
            ));
        } else if !outer.ends_with("expression is invalid") {
            d = d.note(outer);
        }
    }
    d
}

/// Messages built from the error's structure, where naga's text would name IR handles.
fn specific_message(module: &naga::Module, e: &naga::valid::ValidationError) -> Option<String> {
    use naga::valid::{EntryPointError, FunctionError, LocalVariableError, ValidationError};
    let (func, fe) = match e {
        ValidationError::Function { handle, source, .. } => (&module.functions[*handle], source),
        ValidationError::EntryPoint {
            name,
            source: EntryPointError::Function(fe),
            ..
        } => {
            let ep = module.entry_points.iter().find(|ep| &ep.name == name)?;
            (&ep.function, fe)
        }
        _ => return None,
    };
    match fe {
        FunctionError::LocalVariable {
            handle,
            name,
            source: LocalVariableError::InitializerType,
        } => {
            let var = &func.local_variables[*handle];
            let want = glsl_type(module, &module.types[var.ty]);
            let got = var.init.and_then(|init| match &func.expressions[init] {
                naga::Expression::Compose { ty, .. } => Some(glsl_type(module, &module.types[*ty])),
                naga::Expression::Literal(l) => Some(literal_type(l).to_string()),
                naga::Expression::Splat { size, value } => match &func.expressions[*value] {
                    naga::Expression::Literal(l) => {
                        let t = literal_type(l);
                        let p = if t == "float" {
                            String::new()
                        } else {
                            t[..1].to_string()
                        };
                        Some(format!("{p}vec{}", *size as u8))
                    }
                    _ => None,
                },
                _ => None,
            });
            Some(match got {
                Some(got) => {
                    format!("cannot initialise '{want} {name}' with a value of type {got}")
                }
                None => format!("cannot initialise '{want} {name}' with a value of another type"),
            })
        }
        FunctionError::InvalidStoreTypes { pointer, value } => {
            let (name, ty) = variable_of(module, func, *pointer)?;
            Some(match value_type(module, func, *value) {
                Some(got) => format!("cannot assign a value of type {got} to '{name}' ({ty})"),
                None => format!("cannot assign a value of another type to '{name}' ({ty})"),
            })
        }
        FunctionError::Expression {
            source:
                naga::valid::ExpressionError::InvalidImageClass(naga::ImageClass::Sampled {
                    kind: naga::ScalarKind::Uint | naga::ScalarKind::Sint,
                    ..
                }),
            ..
        } => Some(
            "an integer texture (usampler or isampler) sampled with texture(): WGSL filters and samples float textures only; read the texel with texelFetch(t, ivec2(uv * vec2(textureSize(t, 0))), 0) (no sampler's wrap or filter applies)"
                .into(),
        ),
        FunctionError::Expression {
            source: naga::valid::ExpressionError::InvalidArrayType(_),
            ..
        } => Some(
            "'.length()' of something that is not an array, a vector or a matrix: GLSL takes it of those only"
                .into(),
        ),
        FunctionError::InvalidReturnType {
            expected_ty: None, ..
        } => Some("a void function cannot return a value".into()),
        FunctionError::InvalidReturnType { .. } => {
            Some("the returned value does not have the function's return type".into())
        }
        _ => None,
    }
}

/// The variable a pointer expression is (not a part of one): its name and GLSL type.
fn variable_of(
    module: &naga::Module,
    func: &naga::Function,
    pointer: naga::Handle<naga::Expression>,
) -> Option<(String, String)> {
    let (name, ty) = match func.expressions[pointer] {
        naga::Expression::LocalVariable(l) => {
            let v = &func.local_variables[l];
            (v.name.clone()?, v.ty)
        }
        naga::Expression::GlobalVariable(g) => {
            let v = &module.global_variables[g];
            (v.name.clone()?, v.ty)
        }
        _ => return None,
    };
    Some((name, glsl_type(module, &module.types[ty])))
}

/// The GLSL type of a value where it can be read off the expression alone: a variable's
/// load, an argument, a literal, a constructor.
fn value_type(
    module: &naga::Module,
    func: &naga::Function,
    value: naga::Handle<naga::Expression>,
) -> Option<String> {
    match func.expressions[value] {
        naga::Expression::Load { pointer } => variable_of(module, func, pointer).map(|v| v.1),
        naga::Expression::FunctionArgument(i) => {
            let ty = func.arguments.get(i as usize)?.ty;
            Some(glsl_type(module, &module.types[ty]))
        }
        naga::Expression::Literal(ref l) => Some(literal_type(l).to_string()),
        naga::Expression::Compose { ty, .. } => Some(glsl_type(module, &module.types[ty])),
        _ => None,
    }
}

fn literal_type(l: &naga::Literal) -> &'static str {
    match l {
        naga::Literal::Bool(_) => "bool",
        naga::Literal::I32(_) | naga::Literal::AbstractInt(_) | naga::Literal::I64(_) => "int",
        naga::Literal::U32(_) | naga::Literal::U64(_) => "uint",
        naga::Literal::F64(_) => "double",
        _ => "float",
    }
}

/// naga's wording where it says less than a GLSL user needs.
fn rephrase(msg: &str) -> String {
    let table = [
        (
            "the pointer doesn't relate to a valid destination for a store",
            "cannot assign to this: it is a uniform, a shader input or a constant",
        ),
        (
            "the `if` condition is not a boolean scalar",
            "the condition of an 'if' must be a bool",
        ),
        (
            "uses operations forbidden at this stage",
            "the shader uses an operation its stage does not allow",
        ),
    ];
    for (naga, ours) in table {
        if msg.eq_ignore_ascii_case(naga) {
            return ours.to_string();
        }
    }
    if let Some(rest) = msg.strip_prefix("operation ") {
        if let Some((op, tail)) = rest.split_once(" can't work with ") {
            let sym = match op {
                "Add" => "+",
                "Subtract" => "-",
                "Multiply" => "*",
                "Divide" => "/",
                "Modulo" => "%",
                "Equal" => "==",
                "NotEqual" => "!=",
                "Less" => "<",
                "LessEqual" => "<=",
                "Greater" => ">",
                "GreaterEqual" => ">=",
                "And" => "&",
                "InclusiveOr" => "|",
                "ExclusiveOr" => "^",
                "LogicalAnd" => "&&",
                "LogicalOr" => "||",
                "ShiftLeft" => "<<",
                "ShiftRight" => ">>",
                other => other,
            };
            let operands = tail
                .replace("a value of type ", "")
                .replace("of type ", "")
                .replace(['(', ')'], "");
            return format!("no operation '{sym}' takes operands of types {operands}");
        }
    }
    msg.to_string()
}

/// naga's GLSL front-end wording, in the terms glslang users know.
fn semantic(msg: &str) -> String {
    if msg.contains("cannot be in the left hand side") {
        return "cannot assign to, increment or decrement this: it is not a variable".into();
    }
    if msg == "variable cannot be used in LHS position" {
        return "cannot assign to this: it is a constant, a uniform or a shader input".into();
    }
    if let Some(name) = msg.strip_prefix("unknown function ") {
        return format!("no function {name} matches these arguments");
    }
    // naga's type resolution refusing a built-in's arguments: `BuiltinArgumentsInvalid("Dot")`.
    if let Some(fun) = msg
        .strip_prefix("can't resolve type: BuiltinArgumentsInvalid(\"")
        .and_then(|r| r.strip_suffix("\")"))
    {
        let name = lower_first(fun);
        return match fun {
            "Dot" => "dot() needs two vectors of one size here: glint takes dot() of two floats where one of them is a float variable or literal, not here (the dot product of two floats is their product: write a * b)".into(),
            _ => format!("{name}() does not take arguments of these types"),
        };
    }
    msg.to_string()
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
    debug_types(&s.replace("naga::ir::", "").replace("naga::", ""))
}

/// Replaces Debug-printed IR types (`Vector { size: Tri, scalar: Scalar { kind: Float, width: 4 } }`)
/// with GLSL names (`vec3`).
fn debug_types(s: &str) -> String {
    let mut out = String::new();
    let mut rest = s;
    loop {
        let starts = ["Scalar(Scalar {", "Vector {", "Matrix {"];
        let Some((at, _)) = starts
            .iter()
            .filter_map(|p| rest.find(p).map(|i| (i, *p)))
            .min_by_key(|x| x.0)
        else {
            break;
        };
        // The balanced extent of the Debug text.
        let mut depth = 0i32;
        let mut end = rest.len();
        for (i, c) in rest[at..].char_indices() {
            match c {
                '{' | '(' => depth += 1,
                '}' | ')' => {
                    depth -= 1;
                    if depth == 0 {
                        end = at + i + 1;
                        break;
                    }
                }
                _ => {}
            }
        }
        let text = &rest[at..end];
        let kind = |t: &str| {
            if t.contains("kind: Bool") {
                "b"
            } else if t.contains("kind: Sint") {
                "i"
            } else if t.contains("kind: Uint") {
                "u"
            } else {
                ""
            }
        };
        let size = |t: &str, key: &str| -> u8 {
            match t.split(key).nth(1).map(|r| r.trim_start()) {
                Some(r) if r.starts_with("Bi") => 2,
                Some(r) if r.starts_with("Tri") => 3,
                _ => 4,
            }
        };
        let glsl = if text.starts_with("Scalar") {
            match kind(text) {
                "b" => "bool".to_string(),
                "i" => "int".to_string(),
                "u" => "uint".to_string(),
                _ => "float".to_string(),
            }
        } else if text.starts_with("Vector") {
            format!("{}vec{}", kind(text), size(text, "size:"))
        } else {
            let (c, r) = (size(text, "columns:"), size(text, "rows:"));
            if c == r {
                format!("mat{c}")
            } else {
                format!("mat{c}x{r}")
            }
        };
        out.push_str(&rest[..at]);
        out.push_str(&glsl);
        rest = &rest[end..];
    }
    out.push_str(rest);
    out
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
        T::Scalar(s) | T::Atomic(s) => scalar(*s).to_string(),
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

/// The message of a caught panic.
pub fn panic_message(p: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = p.downcast_ref::<&str>() {
        s.to_string()
    } else if let Some(s) = p.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown panic".into()
    }
}
