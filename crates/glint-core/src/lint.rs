//! Numerical-hazard lints over the validated naga module, each a warning with a stable code, a
//! note saying why and a suggested fix; spans map back to the user's file.
//!
//! | code | what |
//! |---|---|
//! | `W1001` | `normalize` of a sum or difference, which can be zero (`normalize(L + E)`) |
//! | `W1002` | `pow(x, y)` with `x` that can be negative, or zero with a `y` that can be 0 |
//! | `W1003` | a normal transformed by a matrix that is not a normal matrix (`M * vec4(n, 0.0)`) |
//! | `W1004` | a homogeneous light position used as a point without its w (`L.xyz - pos`) |
//! | `W1005` | the product of two uniform matrices computed per vertex |
//! | `W1007` | a uniform, vertex input or fragment input never read (unread uniforms past [`UNREAD_UNIFORMS_SHOWN`] as one warning); a vertex output never written |
//!
//! The deprecated constructs (`W1006`) are reported by the front end, where the source's words
//! are.

use glint_compat::{Diagnostic, LoweredStage, Severity, Stage};
use naga::{BinaryOperator as B, Expression as E, Handle, MathFunction as M};

use crate::errors::map_span;
use crate::model::{Compiled, CompiledStage};

/// A uniform member read by `h`: `Load(AccessIndex(GlobalVariable(uniform), i))`.
fn uniform_member<'a>(
    module: &'a naga::Module,
    f: &naga::Function,
    h: Handle<naga::Expression>,
) -> Option<(&'a str, &'a naga::TypeInner)> {
    let E::Load { pointer } = f.expressions[h] else {
        return None;
    };
    let E::AccessIndex { base, index } = f.expressions[pointer] else {
        return None;
    };
    let E::GlobalVariable(g) = f.expressions[base] else {
        return None;
    };
    let var = &module.global_variables[g];
    if var.space != naga::AddressSpace::Uniform {
        return None;
    }
    let naga::TypeInner::Struct { members, .. } = &module.types[var.ty].inner else {
        return None;
    };
    let m = members.get(index as usize)?;
    Some((m.name.as_deref().unwrap_or("?"), &module.types[m.ty].inner))
}

fn literal(f: &naga::Function, h: Handle<naga::Expression>) -> Option<f64> {
    match f.expressions[h] {
        E::Literal(naga::Literal::F32(v)) => Some(v as f64),
        E::Literal(naga::Literal::F64(v)) => Some(v),
        E::Literal(naga::Literal::AbstractFloat(v)) => Some(v),
        E::Literal(naga::Literal::I32(v)) => Some(v as f64),
        E::Literal(naga::Literal::AbstractInt(v)) => Some(v as f64),
        E::Splat { value, .. } => literal(f, value),
        _ => None,
    }
}

/// Calls `visit` on every statement of `block` and of the blocks nested in it, outer first.
fn each_statement(block: &naga::Block, visit: &mut impl FnMut(&naga::Statement)) {
    for st in block.iter() {
        visit(st);
        match st {
            naga::Statement::Block(b) => each_statement(b, visit),
            naga::Statement::If { accept, reject, .. } => {
                each_statement(accept, visit);
                each_statement(reject, visit);
            }
            naga::Statement::Loop {
                body, continuing, ..
            } => {
                each_statement(body, visit);
                each_statement(continuing, visit);
            }
            naga::Statement::Switch { cases, .. } => {
                for c in cases {
                    each_statement(&c.body, visit);
                }
            }
            _ => {}
        }
    }
}

/// The values stored to local variable `lv` (its initializer and every `Store`).
fn stores(f: &naga::Function, lv: Handle<naga::LocalVariable>) -> Vec<Handle<naga::Expression>> {
    let mut out: Vec<_> = f.local_variables[lv].init.into_iter().collect();
    each_statement(&f.body, &mut |st| {
        if let naga::Statement::Store { pointer, value } = st {
            if matches!(f.expressions[*pointer], E::LocalVariable(l) if l == lv) {
                out.push(*value);
            }
        }
    });
    out
}

/// The local variable a load reads, if it is one.
fn local_of(
    f: &naga::Function,
    h: Handle<naga::Expression>,
) -> Option<Handle<naga::LocalVariable>> {
    match f.expressions[h] {
        E::Load { pointer } => match f.expressions[pointer] {
            E::LocalVariable(l) => Some(l),
            _ => None,
        },
        _ => None,
    }
}

/// The same value: the same expression, or loads of the same local variable.
fn same_value(
    f: &naga::Function,
    a: Handle<naga::Expression>,
    b: Handle<naga::Expression>,
) -> bool {
    a == b || local_of(f, a).is_some_and(|l| local_of(f, b) == Some(l))
}

/// Whether `h` is a `max(_, c)` / `clamp(_, c, _)` / `abs` / `exp` / ... whose value is at
/// least 0 (following a local variable to what is stored in it), and whether it can still be 0.
fn non_negative(f: &naga::Function, h: Handle<naga::Expression>) -> Option<bool> {
    if let Some(l) = local_of(f, h) {
        let values = stores(f, l);
        if values.is_empty() {
            return None;
        }
        let mut zero = false;
        for v in values {
            zero |= non_negative_value(f, v)?;
        }
        return Some(zero);
    }
    non_negative_value(f, h)
}

fn non_negative_value(f: &naga::Function, h: Handle<naga::Expression>) -> Option<bool> {
    match &f.expressions[h] {
        E::Math {
            fun: M::Max,
            arg,
            arg1: Some(b),
            ..
        } => {
            let lo = literal(f, *b).or_else(|| literal(f, *arg))?;
            (lo >= 0.0).then_some(lo == 0.0)
        }
        E::Math {
            fun: M::Clamp,
            arg1: Some(lo),
            ..
        } => {
            let lo = literal(f, *lo)?;
            (lo >= 0.0).then_some(lo == 0.0)
        }
        E::Math {
            fun: M::Abs | M::Length | M::Distance | M::Dot,
            ..
        } => Some(true),
        E::Math {
            fun: M::Exp | M::Exp2,
            ..
        } => Some(false),
        _ => literal(f, h).and_then(|v| (v >= 0.0).then_some(v == 0.0)),
    }
}

/// The span of an expression, or, where naga recorded none (its built-in calls), the union
/// of its operands' spans.
fn span_of(f: &naga::Function, h: Handle<naga::Expression>, depth: u32) -> naga::Span {
    let own = f.expressions.get_span(h);
    if own.is_defined() || depth > 8 {
        return own;
    }
    let operands: Vec<Handle<naga::Expression>> = match &f.expressions[h] {
        E::Math {
            arg,
            arg1,
            arg2,
            arg3,
            ..
        } => [Some(*arg), *arg1, *arg2, *arg3]
            .into_iter()
            .flatten()
            .collect(),
        E::Binary { left, right, .. } => vec![*left, *right],
        E::Unary { expr, .. } => vec![*expr],
        E::Load { pointer } => vec![*pointer],
        E::AccessIndex { base, .. } => vec![*base],
        E::Access { base, index } => vec![*base, *index],
        E::Swizzle { vector, .. } => vec![*vector],
        E::Compose { components, .. } => components.clone(),
        E::Splat { value, .. } => vec![*value],
        _ => Vec::new(),
    };
    let mut span = naga::Span::UNDEFINED;
    for o in operands {
        let s = span_of(f, o, depth + 1);
        if s.is_defined() {
            span = if span.is_defined() { span.until(&s) } else { s };
        }
    }
    span
}

struct Cx<'a> {
    stage: &'a LoweredStage,
    out: Vec<Diagnostic>,
}

impl Cx<'_> {
    fn warn(
        &mut self,
        f: &naga::Function,
        h: Handle<naga::Expression>,
        code: &'static str,
        msg: String,
        label: &str,
        note: &str,
    ) {
        let span = map_span(self.stage, span_of(f, h, 0));
        // One warning per place: generated code can repeat an expression at one user span.
        if self
            .out
            .iter()
            .any(|d| d.code == code && d.primary_span() == Some(span))
        {
            return;
        }
        self.out
            .push(Diagnostic::warning(code, msg).at(span, label).note(note));
    }
}

/// `pow` expressions chosen only where their base is positive: `x > c ? pow(x, y) : ...`
/// with `c >= 0`.
fn guarded_pows(f: &naga::Function) -> Vec<Handle<naga::Expression>> {
    let mut out = Vec::new();
    // A ternary is lowered to an `If` storing into a local: pows emitted in its accept block.
    fn pows_in(
        f: &naga::Function,
        block: &naga::Block,
        base: Handle<naga::Expression>,
        out: &mut Vec<Handle<naga::Expression>>,
    ) {
        for st in block.iter() {
            match st {
                naga::Statement::Emit(range) => {
                    for h in range.clone() {
                        if let E::Math {
                            fun: M::Pow, arg, ..
                        } = f.expressions[h]
                        {
                            if same_value(f, arg, base) {
                                out.push(h);
                            }
                        }
                    }
                }
                naga::Statement::Block(b) => pows_in(f, b, base, out),
                naga::Statement::If { accept, reject, .. } => {
                    pows_in(f, accept, base, out);
                    pows_in(f, reject, base, out);
                }
                _ => {}
            }
        }
    }
    each_statement(&f.body, &mut |st| {
        if let naga::Statement::If {
            condition, accept, ..
        } = st
        {
            if let E::Binary {
                op: B::Greater,
                left,
                right,
            } = f.expressions[*condition]
            {
                if literal(f, right).is_some_and(|c| c >= 0.0) {
                    pows_in(f, accept, left, &mut out);
                }
            }
        }
    });
    for (_, e) in f.expressions.iter() {
        let E::Select {
            condition, accept, ..
        } = e
        else {
            continue;
        };
        let E::Binary {
            op: B::Greater,
            left,
            right,
        } = f.expressions[*condition]
        else {
            continue;
        };
        if !literal(f, right).is_some_and(|c| c >= 0.0) {
            continue;
        }
        if let E::Math {
            fun: M::Pow, arg, ..
        } = f.expressions[*accept]
        {
            if same_value(f, arg, left) {
                out.push(*accept);
            }
        }
    }
    out
}

/// Whether `h`'s operands read component w (index 3) of a uniform member.
fn reads_w(
    module: &naga::Module,
    f: &naga::Function,
    h: Handle<naga::Expression>,
    depth: u32,
) -> bool {
    if depth > 6 {
        return false;
    }
    match &f.expressions[h] {
        E::AccessIndex { base, index: 3 } if uniform_member(module, f, *base).is_some() => true,
        E::Binary { left, right, .. } => {
            reads_w(module, f, *left, depth + 1) || reads_w(module, f, *right, depth + 1)
        }
        E::Splat { value, .. } => reads_w(module, f, *value, depth + 1),
        _ => false,
    }
}

fn lint_function(
    cx: &mut Cx,
    module: &naga::Module,
    f: &naga::Function,
    info: &naga::valid::FunctionInfo,
    vertex: bool,
) {
    let guarded = guarded_pows(f);
    for (h, e) in f.expressions.iter() {
        if info[h].ref_count == 0 {
            continue;
        }
        match e {
            E::Math { fun: M::Normalize, arg, .. } => {
                if let E::Binary { op: op @ (B::Add | B::Subtract), .. } = f.expressions[*arg] {
                    // The note speaks of what the expression is: a sum (the halfway vector
                    // of two directions) or a difference (of two positions).
                    let (message, note) = if op == B::Add {
                        (
                            "normalize of a sum that can be zero",
                            "normalize(0) is undefined on the GPU (NaN): a sum of two directions, such as the halfway vector L + E, is zero where they point opposite ways (the light exactly opposite the viewer); check dot(v, v) > 1e-12 first or use a fallback",
                        )
                    } else {
                        (
                            "normalize of a difference that can be zero",
                            "normalize(0) is undefined on the GPU (NaN): a difference of two positions, such as light position minus surface point, is zero where they meet (a surface point at the light); check dot(v, v) > 1e-12 first or use a fallback",
                        )
                    };
                    cx.warn(
                        f, h, "W1001",
                        message.into(),
                        "zero when the two vectors cancel",
                        note,
                    );
                }
            }
            E::Math { fun: M::Pow, arg, arg1: Some(y), .. } => match non_negative(f, *arg) {
                None => cx.warn(
                    f, h, "W1002",
                    "pow of a base that can be negative".into(),
                    "the base is not clamped",
                    "pow(x, y) is undefined on the GPU for x < 0 (NaN through exp2(y log2 x)); clamp the base: pow(max(x, 0.0), y)",
                ),
                Some(true) if !literal(f, *y).is_some_and(|v| v > 0.0) && !guarded.contains(&h) => cx.warn(
                    f, h, "W1002",
                    "pow(0, y) is undefined for y <= 0, and this exponent can be 0".into(),
                    "the base can be 0 here",
                    "pow(0, 0) is NaN on GPUs that compute pow as exp2(y log2 x); define it: y == 0.0 ? 1.0 : pow(x, y), or reject a shininess of 0 on the CPU",
                ),
                _ => {}
            },
            E::Binary { op: B::Multiply, left, right } => {
                let lm = uniform_member(module, f, *left);
                if let (Some((name, naga::TypeInner::Matrix { .. })), E::Compose { components, .. }) = (lm, &f.expressions[*right]) {
                    let w0 = components.len() == 2 && literal(f, components[1]) == Some(0.0)
                        || components.len() == 4 && literal(f, components[3]) == Some(0.0);
                    if w0 && !name.to_ascii_lowercase().contains("normal") {
                        cx.warn(
                            f, h, "W1003",
                            format!("a direction transformed by '{name}', which is not a normal matrix"),
                            "wrong for normals under non-uniform scale",
                            "normals transform by the inverse-transpose of the upper 3x3 (or its cofactor matrix, right even when singular); compute it on the CPU and upload a mat3 NormalMatrix",
                        );
                    }
                }
                if vertex {
                    if let (Some((a, naga::TypeInner::Matrix { .. })), Some((b, naga::TypeInner::Matrix { .. }))) =
                        (lm, uniform_member(module, f, *right))
                    {
                        cx.warn(
                            f, h, "W1005",
                            format!("'{a} * {b}' multiplies two uniform matrices for every vertex"),
                            "the same for every vertex",
                            "upload the product as one uniform (computed once on the CPU, in double precision) and multiply the vertex by it",
                        );
                    }
                }
            }
            E::Binary { op: B::Subtract, left, right } if !reads_w(module, f, *right, 0) => {
                if let E::Swizzle { size: naga::VectorSize::Tri, vector, .. } = f.expressions[*left] {
                    if let Some((name, naga::TypeInner::Vector { size: naga::VectorSize::Quad, .. })) = uniform_member(module, f, vector) {
                        if name.to_ascii_lowercase().contains("light") {
                            cx.warn(
                                f, h, "W1004",
                                format!("the homogeneous position '{name}' used as a point without its w"),
                                "wrong for a directional light (w = 0)",
                                "use LightPosition.xyz - LightPosition.w * pos: right for points (w = 1) and directions (w = 0)",
                            );
                        }
                    }
                }
            }
            _ => {}
        }
    }
}

/// Globals of `space` that no function reads (naga adds a reference to every global to every
/// function; only those something refers to count).
fn unread_globals(
    s: &CompiledStage,
    space: naga::AddressSpace,
) -> Vec<Handle<naga::GlobalVariable>> {
    let module = &s.module;
    module
        .global_variables
        .iter()
        .filter(|(_, v)| v.space == space)
        .filter(|(g, _)| {
            !module.functions.iter().any(|(fh, f)| {
                f.expressions.iter().any(|(h, e)| {
                    matches!(e, E::GlobalVariable(x) if x == g) && s.info[fh][h].ref_count > 0
                })
            })
        })
        .map(|(g, _)| g)
        .collect()
}

/// Private globals some user function stores to (directly or through a member or element).
fn written_globals(s: &CompiledStage) -> Vec<Handle<naga::GlobalVariable>> {
    fn root(
        f: &naga::Function,
        mut h: Handle<naga::Expression>,
    ) -> Option<Handle<naga::GlobalVariable>> {
        loop {
            match f.expressions[h] {
                E::GlobalVariable(g) => return Some(g),
                E::AccessIndex { base, .. } | E::Access { base, .. } => h = base,
                _ => return None,
            }
        }
    }
    let mut out = Vec::new();
    for (_, f) in s.module.functions.iter() {
        each_statement(&f.body, &mut |st| match st {
            naga::Statement::Store { pointer, .. } => out.extend(root(f, *pointer)),
            // An `out` argument: a pointer handed to the callee counts as a write.
            naga::Statement::Call { arguments, .. } => {
                out.extend(arguments.iter().filter_map(|a| root(f, *a)));
            }
            _ => {}
        });
    }
    out
}

/// Lint warnings for a compiled program.
pub fn lint(c: &Compiled) -> Vec<Diagnostic> {
    let mut all = Vec::new();
    for s in &c.stages {
        let mut cx = Cx {
            stage: &s.lowered,
            out: Vec::new(),
        };
        let vertex = s.stage() == Stage::Vertex;
        for (h, f) in s.module.functions.iter() {
            lint_function(&mut cx, &s.module, f, &s.info[h], vertex);
        }
        // Vertex and fragment inputs no code reads.
        let inputs: Vec<&glint_compat::Interface> = match s.stage() {
            Stage::Vertex => c.program.vertex_inputs.iter().collect(),
            Stage::Fragment => c.program.varyings.iter().collect(),
            Stage::Compute => Vec::new(),
        };
        let unread = unread_globals(s, naga::AddressSpace::Private);
        for i in inputs {
            let hit = unread
                .iter()
                .find(|g| s.module.global_variables[**g].name.as_deref() == Some(i.name.as_str()));
            if let Some(g) = hit {
                // Point at this stage's own declaration: a varying's recorded span is the
                // first stage that declared it.
                let own = map_span(&s.lowered, s.module.global_variables.get_span(*g));
                let span = if own.end > own.start && own.file == s.lowered.file {
                    own
                } else {
                    i.span
                };
                cx.out.push(
                    Diagnostic::warning(
                        "W1007",
                        format!("input '{}' is declared and never read", i.shown),
                    )
                    .at(span, "never read")
                    .note("remove it, or read it: an unread input still takes a location"),
                );
            }
        }
        // Vertex outputs no code writes.
        if s.stage() == Stage::Vertex {
            let written = written_globals(s);
            for o in &c.program.varyings {
                let declared = s.module.global_variables.iter().find(|(_, v)| {
                    v.space == naga::AddressSpace::Private
                        && v.name.as_deref() == Some(o.name.as_str())
                });
                if let Some((g, _)) = declared {
                    if !written.contains(&g) {
                        cx.out.push(
                            Diagnostic::warning("W1007", format!("output '{}' is declared and never written", o.shown))
                                .at(o.span, "never written")
                                .note("the next stage reads whatever the GPU leaves there; write it or remove it"),
                        );
                    }
                }
            }
        }
        all.extend(cx.out);
    }
    // Uniforms no stage reads: each one up to UNREAD_UNIFORMS_SHOWN, then one warning for the
    // rest (a generated program can declare thousands).
    let unread = crate::usage::unread_uniforms(c);
    let (shown, rest) = unread.split_at(unread.len().min(UNREAD_UNIFORMS_SHOWN));
    for &k in shown {
        let u = &c.program.uniforms[k];
        all.push(
            Diagnostic::warning(
                "W1007",
                format!("uniform '{}' is declared and never read", u.name),
            )
            .at(u.span, "never read")
            .note("it still takes space in the uniform block; remove it if nothing sets it"),
        );
    }
    if let Some(&first) = rest.first() {
        let names: Vec<&str> = rest
            .iter()
            .take(8)
            .map(|&k| c.program.uniforms[k].name.as_str())
            .collect();
        let more = if rest.len() > names.len() {
            ", ..."
        } else {
            ""
        };
        all.push(
            Diagnostic::warning(
                "W1007",
                format!(
                    "{} more uniforms are declared and never read: {}{more}",
                    rest.len(),
                    names.join(", ")
                ),
            )
            .at(c.program.uniforms[first].span, "the first of them")
            .note("they still take space in the uniform block; remove them if nothing sets them"),
        );
    }
    all
}

/// Unread uniforms reported one by one; the rest are one warning.
pub const UNREAD_UNIFORMS_SHOWN: usize = 16;

/// What a user said about warnings: `-A CODE` (or `warnings`), `-W CODE`, `--deny warnings`.
/// The one statement of how they combine, for the CLI and the build helper.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct LintLevels {
    /// Codes silenced (`warnings` silences all).
    pub allow: Vec<String>,
    /// Codes reported even where `allow` silences them.
    pub warn: Vec<String>,
    /// Every reported warning becomes an error.
    pub deny_warnings: bool,
}

impl LintLevels {
    /// Drops the silenced warnings and, with `deny_warnings`, makes the rest errors; errors
    /// and notes pass unchanged.
    pub fn apply(&self, diags: Vec<Diagnostic>) -> Vec<Diagnostic> {
        diags
            .into_iter()
            .filter(|d| {
                d.severity != Severity::Warning
                    || self.warn.iter().any(|w| w == d.code)
                    || !self.allow.iter().any(|a| a == d.code || a == "warnings")
            })
            .map(|mut d| {
                if self.deny_warnings && d.severity == Severity::Warning {
                    d.severity = Severity::Error;
                }
                d
            })
            .collect()
    }

    /// These levels with `other`'s added (a program's own on top of a build's).
    #[must_use]
    pub fn and(&self, other: &LintLevels) -> LintLevels {
        let mut out = self.clone();
        out.allow.extend(other.allow.iter().cloned());
        out.warn.extend(other.warn.iter().cloned());
        out.deny_warnings |= other.deny_warnings;
        out
    }
}
