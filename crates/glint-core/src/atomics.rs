//! GLSL's atomic functions in naga's IR. naga's GLSL front end has none (gfx-rs/wgpu#4372):
//! glint-compat lowers `atomicAdd(m, v)` to a call of its own function `glint_atomicAdd(inout m,
//! v)` ([`glint_compat::atomic_builtin`]), which naga's front end reads as a copy of `m` into a local,
//! the call, and a store of the local back into `m`. This pass, on the module the front end
//! made, replaces each such call and its two copies with `Statement::Atomic` on `m` itself, and
//! gives the memory it touches (a buffer's or workgroup variable's member, element or whole)
//! an atomic type, as naga's SPIR-V front end upgrades the scalars it sees used atomically.
//! A call it cannot rewrite so is left as the function call, and reported (E1400).

use naga::{
    AtomicFunction, Block, Expression, Function, Handle, Module, Scalar, Span, Statement, Type,
    TypeInner,
};

/// One atomic operation the pass could not make: the function's GLSL name and its span.
#[derive(Debug)]
pub(crate) struct Unlowered {
    pub builtin: &'static str,
    pub span: Span,
}

/// naga's operation for a GLSL atomic function.
fn function_of(builtin: &str) -> Option<AtomicFunction> {
    Some(match builtin {
        "atomicAdd" => AtomicFunction::Add,
        "atomicAnd" => AtomicFunction::And,
        "atomicExchange" => AtomicFunction::Exchange { compare: None },
        // Its comparand is the call's second argument (`rewrite_block`).
        "atomicCompSwap" => AtomicFunction::Exchange { compare: None },
        "atomicMax" => AtomicFunction::Max,
        "atomicMin" => AtomicFunction::Min,
        "atomicOr" => AtomicFunction::InclusiveOr,
        "atomicXor" => AtomicFunction::ExclusiveOr,
        _ => return None,
    })
}

/// Rewrites every call of glint's atomic functions in `module` (see the module documentation);
/// whether there were any, or the calls it could not rewrite. The module keeps the argument
/// expressions naga's front end read the memory with (loads of what is atomic now, which
/// nothing uses): [`prune`] them once the module validates.
pub(crate) fn lower(module: &mut Module) -> Result<bool, Vec<Unlowered>> {
    let atomic_fns: Vec<(Handle<Function>, &'static str)> = module
        .functions
        .iter()
        .filter_map(|(h, f)| {
            let name = f.name.as_deref()?;
            Some((h, glint_compat::atomic_builtin(name)?))
        })
        .collect();
    if atomic_fns.is_empty() {
        return Ok(false);
    }
    if atomic_fns.iter().any(|(_, b)| *b == "atomicCompSwap") {
        // The result type of a compare-exchange (the old value, whether it exchanged).
        for scalar in [Scalar::U32, Scalar::I32] {
            module.generate_predeclared_type(
                naga::PredeclaredType::AtomicCompareExchangeWeakResult(scalar),
            );
        }
    }
    let mut failures = Vec::new();
    // The memory each rewritten operation touches: (global, the access path to it).
    let mut touched: Vec<(Handle<naga::GlobalVariable>, Vec<Step>)> = Vec::new();
    let handles: Vec<Handle<Function>> = module.functions.iter().map(|(h, _)| h).collect();
    for h in handles {
        if atomic_fns.iter().any(|(f, _)| *f == h) {
            continue;
        }
        let mut f = std::mem::take(&mut module.functions[h]);
        rewrite_function(module, &mut f, &atomic_fns, &mut touched, &mut failures);
        module.functions[h] = f;
    }
    for i in 0..module.entry_points.len() {
        let mut f = std::mem::take(&mut module.entry_points[i].function);
        rewrite_function(module, &mut f, &atomic_fns, &mut touched, &mut failures);
        module.entry_points[i].function = f;
    }
    let mut globals: Vec<Handle<naga::GlobalVariable>> = touched.iter().map(|t| t.0).collect();
    globals.sort_by_key(|g| g.index());
    globals.dedup();
    for global in globals {
        let paths: Vec<&[Step]> = touched
            .iter()
            .filter(|t| t.0 == global)
            .map(|t| t.1.as_slice())
            .collect();
        let ty = module.global_variables[global].ty;
        if let Some(new) = upgrade(module, ty, &paths) {
            module.global_variables[global].ty = new;
        }
    }
    if failures.is_empty() {
        Ok(true)
    } else {
        Err(failures)
    }
}

/// Removes the expressions nothing uses from a valid module (naga's compaction, keeping every
/// function, global and named type): the loads [`lower`] left, which no WGSL `let` may hold.
pub(crate) fn prune(module: &mut Module) {
    naga::compact::compact(module, naga::compact::KeepUnused::Yes);
}

/// One step from a global to the memory an atomic operation touches.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Step {
    Member(u32),
    Element,
}

fn rewrite_function(
    module: &Module,
    f: &mut Function,
    atomic_fns: &[(Handle<Function>, &'static str)],
    touched: &mut Vec<(Handle<naga::GlobalVariable>, Vec<Step>)>,
    failures: &mut Vec<Unlowered>,
) {
    let mut body = std::mem::take(&mut f.body);
    rewrite_block(module, f, &mut body, atomic_fns, touched, failures);
    f.body = body;
}

fn rewrite_block(
    module: &Module,
    f: &mut Function,
    block: &mut Block,
    atomic_fns: &[(Handle<Function>, &'static str)],
    touched: &mut Vec<(Handle<naga::GlobalVariable>, Vec<Step>)>,
    failures: &mut Vec<Unlowered>,
) {
    let old = std::mem::take(block);
    let items: Vec<(Statement, Span)> = old.span_into_iter().collect();
    let mut out = Block::with_capacity(items.len());
    let mut skip_store_of: Option<Handle<Expression>> = None;
    let mut i = 0;
    while i < items.len() {
        let (mut st, span) = items[i].clone();
        i += 1;
        // The store back from the spill local after a rewritten call: gone with the call.
        if let (Some(local), Statement::Store { value, .. }) = (skip_store_of, &st) {
            if matches!(f.expressions[*value], Expression::Load { pointer } if pointer == local) {
                skip_store_of = None;
                continue;
            }
        }
        match &mut st {
            Statement::Call {
                function,
                arguments,
                result,
            } => {
                if let Some(&(_, builtin)) = atomic_fns.iter().find(|(h, _)| h == function) {
                    match atomic_of(module, f, &items[i..], arguments) {
                        Some((pointer, local, global, path)) => {
                            let mut fun = function_of(builtin)
                                .expect("every atomic polyfill has an operation");
                            let mut value = arguments[1];
                            if builtin == "atomicCompSwap" {
                                fun = AtomicFunction::Exchange {
                                    compare: Some(arguments[1]),
                                };
                                value = arguments[2];
                            }
                            let scalar = pointee_scalar(module, f, local);
                            // A compare-exchange's result is a struct: its old value goes
                            // through the spill local, which the call's result then loads.
                            // (A compare-exchange whose result is unused gets one too: the
                            // loop below reads it.)
                            let mut old_value = None;
                            let mut atomic_result = *result;
                            let exchange_type = scalar.and_then(|scalar| {
                                let exchange =
                                    naga::PredeclaredType::AtomicCompareExchangeWeakResult(scalar);
                                module
                                    .special_types
                                    .predeclared_types
                                    .get(&exchange)
                                    .copied()
                            });
                            match (exchange_type, scalar) {
                                (Some(ty), _) if builtin == "atomicCompSwap" => {
                                    let res = f.expressions.append(
                                        Expression::AtomicResult {
                                            ty,
                                            comparison: true,
                                        },
                                        span,
                                    );
                                    atomic_result = Some(res);
                                    old_value = Some((*result, res));
                                }
                                (_, Some(scalar)) => {
                                    if let Some(r) = *result {
                                        f.expressions[r] = Expression::AtomicResult {
                                            ty: scalar_type(module, scalar),
                                            comparison: false,
                                        };
                                    }
                                }
                                // Memory of another scalar: naga's validator refuses it.
                                _ => {}
                            }
                            // The copy into the spill local before the call goes too.
                            remove_last_store_to(&mut out, local);
                            let atomic = Statement::Atomic {
                                pointer,
                                fun,
                                value,
                                result: atomic_result,
                            };
                            match old_value {
                                None => out.push(atomic, span),
                                Some((r, res)) => {
                                    // GLSL's compare-exchange is strong, WGSL's weak (it may fail
                                    // though the values are equal): it is tried again until it
                                    // exchanged or the value differs.
                                    let mut append = |e| f.expressions.append(e, span);
                                    let old = append(Expression::AccessIndex {
                                        base: res,
                                        index: 0,
                                    });
                                    let exchanged = append(Expression::AccessIndex {
                                        base: res,
                                        index: 1,
                                    });
                                    let differs = append(Expression::Binary {
                                        op: naga::BinaryOperator::NotEqual,
                                        left: old,
                                        right: arguments[1],
                                    });
                                    let done = append(Expression::Binary {
                                        op: naga::BinaryOperator::LogicalOr,
                                        left: exchanged,
                                        right: differs,
                                    });
                                    let mut body = Block::with_capacity(3);
                                    body.push(atomic, span);
                                    body.push(
                                        Statement::Emit(naga::Range::new_from_bounds(old, done)),
                                        span,
                                    );
                                    body.push(
                                        Statement::Store {
                                            pointer: local,
                                            value: old,
                                        },
                                        span,
                                    );
                                    // The exit in the body, not as the loop's `break_if`: naga's
                                    // MSL writer cannot read the atomic's result there.
                                    let mut exit = Block::with_capacity(1);
                                    exit.push(Statement::Break, span);
                                    body.push(
                                        Statement::If {
                                            condition: done,
                                            accept: exit,
                                            reject: Block::new(),
                                        },
                                        span,
                                    );
                                    out.push(
                                        Statement::Loop {
                                            body,
                                            continuing: Block::new(),
                                            break_if: None,
                                        },
                                        span,
                                    );
                                    if let Some(r) = r {
                                        f.expressions[r] = Expression::Load { pointer: local };
                                        out.push(
                                            Statement::Emit(naga::Range::new_from_bounds(r, r)),
                                            span,
                                        );
                                    }
                                }
                            }
                            skip_store_of = Some(local);
                            if !touched.iter().any(|(g, p)| *g == global && *p == path) {
                                touched.push((global, path));
                            }
                            continue;
                        }
                        None => failures.push(Unlowered { builtin, span }),
                    }
                }
            }
            Statement::Block(b) => rewrite_block(module, f, b, atomic_fns, touched, failures),
            Statement::If { accept, reject, .. } => {
                rewrite_block(module, f, accept, atomic_fns, touched, failures);
                rewrite_block(module, f, reject, atomic_fns, touched, failures);
            }
            Statement::Switch { cases, .. } => {
                for c in cases.iter_mut() {
                    rewrite_block(module, f, &mut c.body, atomic_fns, touched, failures);
                }
            }
            Statement::Loop {
                body, continuing, ..
            } => {
                rewrite_block(module, f, body, atomic_fns, touched, failures);
                rewrite_block(module, f, continuing, atomic_fns, touched, failures);
            }
            _ => {}
        }
        out.push(st, span);
    }
    *block = out;
}

/// For a call of an atomic function with `arguments` (the spill local, the value; for a
/// compare-exchange the spill local, the comparand, the value): the
/// memory's pointer (the store back after the call writes to it), the spill local, and the
/// global and path the pointer reaches. `None` where the call does not have that shape.
#[allow(clippy::type_complexity)]
fn atomic_of(
    module: &Module,
    f: &Function,
    after: &[(Statement, Span)],
    arguments: &[Handle<Expression>],
) -> Option<(
    Handle<Expression>,
    Handle<Expression>,
    Handle<naga::GlobalVariable>,
    Vec<Step>,
)> {
    let (Some(local), 2..=3) = (arguments.first(), arguments.len()) else {
        return None;
    };
    if !matches!(f.expressions[*local], Expression::LocalVariable(_)) {
        return None;
    }
    // The store back: the first store after the call whose value loads the local.
    let pointer = after.iter().find_map(|(st, _)| match st {
        Statement::Store { pointer, value }
            if matches!(f.expressions[*value], Expression::Load { pointer: p } if p == *local) =>
        {
            Some(*pointer)
        }
        _ => None,
    })?;
    let (global, path) = path_of(module, f, pointer)?;
    Some((pointer, *local, global, path))
}

/// The global a pointer expression reaches and the steps to it, for memory atomics may touch
/// (storage buffers and workgroup variables).
fn path_of(
    module: &Module,
    f: &Function,
    mut e: Handle<Expression>,
) -> Option<(Handle<naga::GlobalVariable>, Vec<Step>)> {
    let mut steps = Vec::new();
    let global = loop {
        match f.expressions[e] {
            Expression::GlobalVariable(g) => break g,
            Expression::AccessIndex { base, index } => {
                steps.push((base, Some(index)));
                e = base;
            }
            Expression::Access { base, .. } => {
                steps.push((base, None));
                e = base;
            }
            _ => return None,
        }
    };
    let var = &module.global_variables[global];
    if !matches!(
        var.space,
        naga::AddressSpace::Storage { .. } | naga::AddressSpace::WorkGroup
    ) {
        return None;
    }
    // From the global down, each step's kind from the type it indexes.
    let mut ty = var.ty;
    let mut path = Vec::new();
    for &(_, index) in steps.iter().rev() {
        match (&module.types[ty].inner, index) {
            (TypeInner::Struct { members, .. }, Some(k)) => {
                ty = members.get(k as usize)?.ty;
                path.push(Step::Member(k));
            }
            (TypeInner::Array { base, .. }, _) => {
                ty = *base;
                path.push(Step::Element);
            }
            _ => return None,
        }
    }
    matches!(
        module.types[ty].inner,
        TypeInner::Scalar(Scalar {
            kind: naga::ScalarKind::Uint | naga::ScalarKind::Sint,
            width: 4
        }) | TypeInner::Atomic(_)
    )
    .then_some((global, path))
}

/// The scalar the spill local holds.
fn pointee_scalar(module: &Module, f: &Function, local: Handle<Expression>) -> Option<Scalar> {
    let Expression::LocalVariable(l) = f.expressions[local] else {
        return None;
    };
    match module.types[f.local_variables[l].ty].inner {
        TypeInner::Scalar(s) => Some(s),
        _ => None,
    }
}

fn scalar_type(module: &Module, scalar: Scalar) -> Handle<Type> {
    module
        .types
        .get(&Type {
            name: None,
            inner: TypeInner::Scalar(scalar),
        })
        .expect("the spill local's type is in the arena")
}

/// Removes the last `Store` into `local` from `out` (the copy into the spill local).
fn remove_last_store_to(out: &mut Block, local: Handle<Expression>) {
    let items: Vec<(Statement, Span)> = std::mem::take(out).span_into_iter().collect();
    let last = items
        .iter()
        .rposition(|(st, _)| matches!(st, Statement::Store { pointer, .. } if *pointer == local));
    for (k, (st, span)) in items.into_iter().enumerate() {
        if Some(k) != last {
            out.push(st, span);
        }
    }
}

/// `ty` with the memory at each of `paths` atomic: one new type for each level on the way
/// (the old ones stay for whatever else uses them). `None` where nothing changes.
fn upgrade(module: &mut Module, ty: Handle<Type>, paths: &[&[Step]]) -> Option<Handle<Type>> {
    let t = module.types[ty].clone();
    let inner = match t.inner {
        TypeInner::Scalar(s) if paths.iter().any(|p| p.is_empty()) => TypeInner::Atomic(s),
        TypeInner::Array { base, size, stride } => {
            let rest: Vec<&[Step]> = paths
                .iter()
                .filter_map(|p| p.split_first().filter(|(s, _)| **s == Step::Element))
                .map(|(_, rest)| rest)
                .collect();
            TypeInner::Array {
                base: upgrade(module, base, &rest)?,
                size,
                stride,
            }
        }
        TypeInner::Struct { mut members, span } => {
            let mut changed = false;
            for (k, m) in members.iter_mut().enumerate() {
                let rest: Vec<&[Step]> = paths
                    .iter()
                    .filter_map(|p| p.split_first())
                    .filter(|(s, _)| **s == Step::Member(k as u32))
                    .map(|(_, rest)| rest)
                    .collect();
                if rest.is_empty() {
                    continue;
                }
                if let Some(new) = upgrade(module, m.ty, &rest) {
                    m.ty = new;
                    changed = true;
                }
            }
            if !changed {
                return None;
            }
            TypeInner::Struct { members, span }
        }
        _ => return None,
    };
    let span = module.types.get_span(ty);
    Some(module.types.insert(
        Type {
            name: t.name,
            inner,
        },
        span,
    ))
}
