//! Fixes to what naga's GLSL front end makes of valid GLSL, on its module before validation:
//! each turns an IR shape the front end writes, and naga's validator or WebGPU refuses, into
//! the one GLSL means.
//!
//! Why one file (some 880 lines): every fix is a small pass over the same unvalidated module
//! through the walkers at the top (statements, functions, a function beside the module) and
//! `keep_functions`, which two of them share; `compile::module_of` runs them in one order.
//! The gather pass (`gathers`, the largest) is the one to move out first, with those walkers
//! made the crate's, should the file grow.

/// Calls `f` on every statement of `b` and of the blocks inside it (a statement before the
/// blocks it holds).
fn each_statement_mut(b: &mut naga::Block, f: &mut impl FnMut(&mut naga::Statement)) {
    use naga::Statement as S;
    for st in b.iter_mut() {
        f(st);
        match st {
            S::Block(inner) => each_statement_mut(inner, f),
            S::If { accept, reject, .. } => {
                each_statement_mut(accept, f);
                each_statement_mut(reject, f);
            }
            S::Switch { cases, .. } => cases
                .iter_mut()
                .for_each(|c| each_statement_mut(&mut c.body, f)),
            S::Loop {
                body, continuing, ..
            } => {
                each_statement_mut(body, f);
                each_statement_mut(continuing, f);
            }
            _ => {}
        }
    }
}

/// Calls `f` on every statement of `b` and of the blocks inside it.
fn each_statement(b: &naga::Block, f: &mut impl FnMut(&naga::Statement)) {
    use naga::Statement as S;
    for st in b.iter() {
        f(st);
        match st {
            S::Block(inner) => each_statement(inner, f),
            S::If { accept, reject, .. } => {
                each_statement(accept, f);
                each_statement(reject, f);
            }
            S::Switch { cases, .. } => cases.iter().for_each(|c| each_statement(&c.body, f)),
            S::Loop {
                body, continuing, ..
            } => {
                each_statement(body, f);
                each_statement(continuing, f);
            }
            _ => {}
        }
    }
}

/// Calls `f` on every function of `module`, entry points among them.
fn each_function_mut(module: &mut naga::Module, mut f: impl FnMut(&mut naga::Function)) {
    for (_, func) in module.functions.iter_mut() {
        f(func);
    }
    for ep in &mut module.entry_points {
        f(&mut ep.function);
    }
}

/// Calls `f` on every function of `module`, entry points among them, with the rest of the
/// module to read (the function is taken out of it meanwhile).
fn each_function_beside(
    module: &mut naga::Module,
    mut f: impl FnMut(&naga::Module, &mut naga::Function),
) {
    let handles: Vec<_> = module.functions.iter().map(|(h, _)| h).collect();
    for h in handles {
        let mut func = std::mem::take(&mut module.functions[h]);
        f(module, &mut func);
        module.functions[h] = func;
    }
    for i in 0..module.entry_points.len() {
        let mut func = std::mem::take(&mut module.entry_points[i].function);
        f(module, &mut func);
        module.entry_points[i].function = func;
    }
}

/// GLSL's `barrier()` is a workgroup's control barrier, ordering its shared memory (GLSL
/// 4.60, 8.16; glslang writes `OpControlBarrier Workgroup Workgroup WorkgroupMemory`): WGSL's
/// `workgroupBarrier()`. naga's GLSL front end gives it every barrier flag, subgroups' among
/// them, which WebGPU lacks.
pub(crate) fn workgroup_barriers(module: &mut naga::Module) {
    each_function_mut(module, |f| {
        each_statement_mut(&mut f.body, &mut |st| {
            if let naga::Statement::ControlBarrier(flags) = st {
                if *flags == naga::Barrier::all() {
                    *flags = naga::Barrier::WORK_GROUP;
                }
            }
        });
    });
}

/// GLSL's memory barriers (`memoryBarrierShared()`, `groupMemoryBarrier()`, ...; GLSL 4.60,
/// 8.17), which naga's front end lacks, are calls of glint-compat's empty functions: each
/// becomes naga's memory barrier on the memory it orders (glslang's `OpMemoryBarrier`). WGSL
/// has no barrier on memory alone: naga writes it as the workgroup or storage barrier, which
/// orders at least as much.
pub(crate) fn memory_barriers(module: &mut naga::Module) {
    use naga::Barrier;
    let fns: Vec<(naga::Handle<naga::Function>, Barrier)> = module
        .functions
        .iter()
        .filter_map(|(h, f)| {
            let flags = match glint_compat::barrier_builtin(f.name.as_deref()?)? {
                "memoryBarrierShared" => Barrier::WORK_GROUP,
                "memoryBarrierBuffer" => Barrier::STORAGE,
                "memoryBarrierImage" => Barrier::TEXTURE,
                _ => Barrier::STORAGE | Barrier::WORK_GROUP,
            };
            Some((h, flags))
        })
        .collect();
    if fns.is_empty() {
        return;
    }
    fn block(b: &mut naga::Block, fns: &[(naga::Handle<naga::Function>, Barrier)]) {
        use naga::Statement as S;
        for st in b.iter_mut() {
            match st {
                S::Call {
                    function,
                    result: None,
                    ..
                } => {
                    if let Some(&(_, flags)) = fns.iter().find(|(h, _)| h == function) {
                        *st = S::MemoryBarrier(flags);
                    }
                }
                S::Block(inner) => block(inner, fns),
                S::If { accept, reject, .. } => {
                    block(accept, fns);
                    block(reject, fns);
                }
                S::Switch { cases, .. } => cases.iter_mut().for_each(|c| block(&mut c.body, fns)),
                S::Loop {
                    body, continuing, ..
                } => {
                    block(body, fns);
                    block(continuing, fns);
                }
                _ => {}
            }
        }
    }
    for (_, f) in module.functions.iter_mut() {
        block(&mut f.body, &fns);
    }
    for ep in &mut module.entry_points {
        block(&mut ep.function.body, &fns);
    }
}

/// `inst.member` of a block whose whole value cannot be loaded (a buffer block ending in a
/// runtime-sized array, or holding atomics): naga's front end loads the instance, then takes
/// the member of the value, which its validator refuses ("loading of ... can't be done").
/// GLSL reads the member alone: the load moves below the member access, onto the member's
/// pointer. A load that more than one access reads is left as it is (and refused).
pub(crate) fn member_loads(module: &mut naga::Module) {
    use naga::{Expression, TypeInner};
    let unloadable = |module: &naga::Module, ty: naga::Handle<naga::Type>| {
        let TypeInner::Struct { members, .. } = &module.types[ty].inner else {
            return false;
        };
        members.iter().any(|m| match module.types[m.ty].inner {
            TypeInner::Array {
                size: naga::ArraySize::Dynamic,
                ..
            }
            | TypeInner::Atomic(_) => true,
            TypeInner::Array { base, .. } => {
                matches!(module.types[base].inner, TypeInner::Atomic(_))
            }
            _ => false,
        })
    };
    let globals: Vec<naga::Handle<naga::GlobalVariable>> = module
        .global_variables
        .iter()
        .filter(|(_, g)| unloadable(module, g.ty))
        .map(|(h, _)| h)
        .collect();
    if globals.is_empty() {
        return;
    }
    let fix = |f: &mut naga::Function| {
        let handles: Vec<naga::Handle<Expression>> = f.expressions.iter().map(|(h, _)| h).collect();
        // How many accesses read each expression.
        let mut reads: std::collections::HashMap<naga::Handle<Expression>, u32> =
            std::collections::HashMap::new();
        for (_, e) in f.expressions.iter() {
            if let Expression::AccessIndex { base, .. } | Expression::Access { base, .. } = e {
                *reads.entry(*base).or_default() += 1;
            }
        }
        for a in handles {
            let Expression::AccessIndex { base: load, index } = f.expressions[a] else {
                continue;
            };
            let Expression::Load { pointer } = f.expressions[load] else {
                continue;
            };
            if !matches!(f.expressions[pointer], Expression::GlobalVariable(g) if globals.contains(&g))
                || reads.get(&load) != Some(&1)
            {
                continue;
            }
            // The load's own handle becomes the member's pointer, the access's the load of it:
            // every handle still refers to an earlier one, and uses of the member see a value.
            f.expressions[load] = Expression::AccessIndex {
                base: pointer,
                index,
            };
            f.expressions[a] = Expression::Load { pointer: load };
        }
    };
    for (_, f) in module.functions.iter_mut() {
        fix(f);
    }
    for ep in &mut module.entry_points {
        fix(&mut ep.function);
    }
}

/// An `out` or `inout` argument that is part of a variable (`set(v.y)`, `set(a[i])`,
/// `set(s.m)`): GLSL passes it by copy (GLSL 4.60, 6.1.1: copied in at the call, copied back
/// out when the function returns). naga's front end passes a pointer into the variable that no
/// statement evaluates (its SPIR-V writer then panics), and WGSL takes no pointer to a vector's
/// component: the call gets a local of its own, copied from the part before and back after.
pub(crate) fn out_arguments(module: &mut naga::Module) {
    use naga::{Handle, Type, TypeInner};
    // Each function's parameters: the pointee type of those GLSL passes out.
    let params: Vec<Vec<Option<Handle<Type>>>> = module
        .functions
        .iter()
        .map(|(_, f)| {
            f.arguments
                .iter()
                .map(|a| match module.types[a.ty].inner {
                    TypeInner::Pointer { base, .. } => Some(base),
                    _ => None,
                })
                .collect()
        })
        .collect();
    if params.iter().all(|p| p.iter().all(Option::is_none)) {
        return;
    }
    for (_, f) in module.functions.iter_mut() {
        copy_parts(f, &params);
    }
    for ep in &mut module.entry_points {
        copy_parts(&mut ep.function, &params);
    }
}

fn copy_parts(f: &mut naga::Function, params: &[Vec<Option<naga::Handle<naga::Type>>>]) {
    let mut emitted = vec![false; f.expressions.len()];
    mark_emitted(&f.body, &mut emitted);
    let mut body = std::mem::take(&mut f.body);
    copy_parts_in(&mut body, f, params, &mut emitted);
    f.body = body;
}

fn mark_emitted(b: &naga::Block, emitted: &mut [bool]) {
    use naga::Statement as S;
    for st in b.iter() {
        match st {
            S::Emit(r) => r.clone().for_each(|h| emitted[h.index()] = true),
            S::Block(inner) => mark_emitted(inner, emitted),
            S::If { accept, reject, .. } => {
                mark_emitted(accept, emitted);
                mark_emitted(reject, emitted);
            }
            S::Switch { cases, .. } => cases.iter().for_each(|c| mark_emitted(&c.body, emitted)),
            S::Loop {
                body, continuing, ..
            } => {
                mark_emitted(body, emitted);
                mark_emitted(continuing, emitted);
            }
            _ => {}
        }
    }
}

fn copy_parts_in(
    b: &mut naga::Block,
    f: &mut naga::Function,
    params: &[Vec<Option<naga::Handle<naga::Type>>>],
    emitted: &mut Vec<bool>,
) {
    use naga::{Expression, Range, Statement as S};
    let old = std::mem::take(b);
    for (mut st, span) in old.span_into_iter() {
        let mut after = Vec::new();
        match &mut st {
            S::Block(inner) => copy_parts_in(inner, f, params, emitted),
            S::If { accept, reject, .. } => {
                copy_parts_in(accept, f, params, emitted);
                copy_parts_in(reject, f, params, emitted);
            }
            S::Switch { cases, .. } => {
                for c in cases.iter_mut() {
                    copy_parts_in(&mut c.body, f, params, emitted);
                }
            }
            S::Loop {
                body, continuing, ..
            } => {
                copy_parts_in(body, f, params, emitted);
                copy_parts_in(continuing, f, params, emitted);
            }
            S::Call {
                function,
                arguments,
                ..
            } => {
                for (i, arg) in arguments.iter_mut().enumerate() {
                    let Some(&Some(ty)) = params.get(function.index()).and_then(|p| p.get(i))
                    else {
                        continue;
                    };
                    if !matches!(
                        f.expressions[*arg],
                        Expression::Access { .. } | Expression::AccessIndex { .. }
                    ) {
                        continue;
                    }
                    // The access chain (and its indices) evaluated here, where GLSL does.
                    let mut chain = Vec::new();
                    unemitted_chain(f, *arg, emitted, &mut chain);
                    chain.sort_unstable();
                    chain.dedup();
                    for h in chain {
                        b.push(S::Emit(Range::new_from_bounds(h, h)), span);
                        emitted[h.index()] = true;
                    }
                    let part = *arg;
                    let local = f.local_variables.append(
                        naga::LocalVariable {
                            name: None,
                            ty,
                            init: None,
                        },
                        span,
                    );
                    let copy = f.expressions.append(Expression::LocalVariable(local), span);
                    let value = f
                        .expressions
                        .append(Expression::Load { pointer: part }, span);
                    b.push(S::Emit(Range::new_from_bounds(value, value)), span);
                    b.push(
                        S::Store {
                            pointer: copy,
                            value,
                        },
                        span,
                    );
                    *arg = copy;
                    after.push((part, copy));
                }
            }
            _ => {}
        }
        b.push(st, span);
        for (part, copy) in after {
            let value = f
                .expressions
                .append(Expression::Load { pointer: copy }, span);
            b.push(S::Emit(Range::new_from_bounds(value, value)), span);
            b.push(
                S::Store {
                    pointer: part,
                    value,
                },
                span,
            );
        }
    }
    emitted.resize(f.expressions.len(), true);
}

/// The expressions of an access chain that no `Emit` evaluates yet.
fn unemitted_chain(
    f: &naga::Function,
    h: naga::Handle<naga::Expression>,
    emitted: &[bool],
    out: &mut Vec<naga::Handle<naga::Expression>>,
) {
    use naga::Expression;
    let e = &f.expressions[h];
    if !e.needs_pre_emit() && !emitted.get(h.index()).copied().unwrap_or(true) {
        out.push(h);
    }
    match *e {
        Expression::Access { base, index } => {
            unemitted_chain(f, base, emitted, out);
            unemitted_chain(f, index, emitted, out);
        }
        Expression::AccessIndex { base, .. } => unemitted_chain(f, base, emitted, out),
        _ => {}
    }
}

/// Storage a stage never writes becomes read-only: every stage's buffers, and a vertex
/// shader's images. WebGPU's vertex stage may only read storage (WebGPU 9.1.3: no
/// `read_write` storage buffer or writable storage texture is visible to a vertex shader),
/// while GLSL's `buffer` and `image2D` are read-write unless declared `readonly`; and a buffer
/// the vertex shader reads is one bind group entry with the fragment shader's, so the fragment
/// stage must read it alike where it does not write it. The program is the same. What a
/// vertex shader writes is returned, with the span of its declaration, for an error.
pub(crate) fn storage_read_only(
    module: &mut naga::Module,
) -> Vec<(naga::Handle<naga::GlobalVariable>, naga::Span)> {
    use naga::{AddressSpace, Expression, ImageClass, Statement as S, StorageAccess, TypeInner};
    let vertex = module.entry_points.first().map(|ep| ep.stage) == Some(naga::ShaderStage::Vertex);
    let writable = |module: &naga::Module, g: &naga::GlobalVariable| match g.space {
        AddressSpace::Storage { access } => access.contains(StorageAccess::STORE),
        AddressSpace::Handle if vertex => matches!(
            module.types[g.ty].inner,
            TypeInner::Image { class: ImageClass::Storage { access, .. }, .. }
                if access.contains(StorageAccess::STORE)
        ),
        _ => false,
    };
    let candidates: Vec<_> = module
        .global_variables
        .iter()
        .filter(|(_, g)| writable(module, g))
        .map(|(h, _)| h)
        .collect();
    if candidates.is_empty() {
        return Vec::new();
    }
    // The global a pointer or image expression starts from.
    fn root(
        f: &naga::Function,
        mut e: naga::Handle<Expression>,
    ) -> Option<naga::Handle<naga::GlobalVariable>> {
        loop {
            match f.expressions[e] {
                Expression::Access { base, .. } | Expression::AccessIndex { base, .. } => e = base,
                Expression::GlobalVariable(g) => return Some(g),
                _ => return None,
            }
        }
    }
    fn written(f: &naga::Function, out: &mut Vec<naga::Handle<naga::GlobalVariable>>) {
        each_statement(&f.body, &mut |st| match st {
            S::Store { pointer, .. } | S::Atomic { pointer, .. } => out.extend(root(f, *pointer)),
            S::ImageStore { image, .. } | S::ImageAtomic { image, .. } => {
                out.extend(root(f, *image))
            }
            _ => {}
        });
    }
    // The functions the entry point calls, directly or not: naga's front end keeps every
    // function, and one nothing calls writes nothing.
    fn calls(b: &naga::Block, out: &mut Vec<naga::Handle<naga::Function>>) {
        each_statement(b, &mut |st| {
            if let S::Call { function, .. } = st {
                out.push(*function);
            }
        });
    }
    let mut stored = Vec::new();
    let mut pending = Vec::new();
    let mut reached = vec![false; module.functions.len()];
    for ep in &module.entry_points {
        written(&ep.function, &mut stored);
        calls(&ep.function.body, &mut pending);
    }
    while let Some(h) = pending.pop() {
        if std::mem::replace(&mut reached[h.index()], true) {
            continue;
        }
        let f = &module.functions[h];
        written(f, &mut stored);
        calls(&f.body, &mut pending);
    }
    let mut refused = Vec::new();
    for h in candidates {
        if stored.contains(&h) {
            if vertex {
                refused.push((h, module.global_variables.get_span(h)));
            }
            continue;
        }
        let ty = module.global_variables[h].ty;
        match module.global_variables[h].space {
            AddressSpace::Storage { .. } => {
                module.global_variables[h].space = AddressSpace::Storage {
                    access: StorageAccess::LOAD,
                };
            }
            _ => {
                let mut image = module.types[ty].clone();
                if let TypeInner::Image {
                    class: ImageClass::Storage { access, .. },
                    ..
                } = &mut image.inner
                {
                    *access = StorageAccess::LOAD;
                }
                let span = module.types.get_span(ty);
                module.global_variables[h].ty = module.types.insert(image, span);
            }
        }
    }
    refused
}

/// A switch case that ends in `return`, `discard` or `continue` cannot fall through: naga's
/// front end marks every case without a final `break` as falling through, which WGSL cannot
/// express (E1203 before). Such cases end where they are.
pub(crate) fn switch_cases_that_end(module: &mut naga::Module) {
    use naga::Statement as S;
    fn ends(b: &naga::Block) -> bool {
        match b.last() {
            Some(S::Return { .. } | S::Kill | S::Continue | S::Break) => true,
            Some(S::Block(inner)) => ends(inner),
            Some(S::If { accept, reject, .. }) => ends(accept) && ends(reject),
            _ => false,
        }
    }
    each_function_mut(module, |f| {
        each_statement_mut(&mut f.body, &mut |st| {
            if let S::Switch { cases, .. } = st {
                for c in cases.iter_mut().filter(|c| c.fall_through && ends(&c.body)) {
                    c.fall_through = false;
                }
            }
        });
    });
}

/// `.length()` of a vector or a matrix (GLSL 4.60, 5.9: its number of components or columns,
/// a constant `int`): naga's front end makes it an `ArrayLength`, which its validator takes of
/// runtime-sized arrays only. It becomes the number, which no statement emits.
pub(crate) fn vector_lengths(module: &mut naga::Module) {
    use naga::{Expression, TypeInner};
    fn count(inner: &TypeInner, types: &naga::UniqueArena<naga::Type>) -> Option<u32> {
        match *inner {
            TypeInner::Vector { size, .. }
            | TypeInner::ValuePointer {
                size: Some(size), ..
            } => Some(size as u32),
            TypeInner::Matrix { columns, .. } => Some(columns as u32),
            TypeInner::Pointer { base, .. } => count(&types[base].inner, types),
            _ => None,
        }
    }
    let lengths = |module: &naga::Module, f: &naga::Function| {
        let mut found = Vec::new();
        if !f
            .expressions
            .iter()
            .any(|(_, e)| matches!(e, Expression::ArrayLength(_)))
        {
            return found;
        }
        let ctx = naga::proc::ResolveContext::with_locals(module, &f.local_variables, &f.arguments);
        // Every expression's type, in order (each refers to earlier ones only).
        let mut types: Vec<naga::proc::TypeResolution> = Vec::with_capacity(f.expressions.len());
        for (h, e) in f.expressions.iter() {
            if let Expression::ArrayLength(of) = *e {
                if let Some(n) = types
                    .get(of.index())
                    .and_then(|t| count(t.inner_with(&module.types), &module.types))
                {
                    found.push((h, n));
                }
            }
            let past = |p: naga::Handle<Expression>| {
                types
                    .get(p.index())
                    .ok_or(naga::proc::ResolveError::InvalidAccess {
                        expr: p,
                        indexed: false,
                    })
            };
            match ctx.resolve(e, past) {
                Ok(t) => types.push(t),
                // An expression the validator will refuse: nothing after it is looked at.
                Err(_) => break,
            }
        }
        found
    };
    each_function_beside(module, |module, f| {
        let found = lengths(module, f);
        if found.is_empty() {
            return;
        }
        for &(h, n) in &found {
            f.expressions[h] = Expression::Literal(naga::Literal::U32(n));
        }
        let literals: std::collections::HashSet<_> = found.iter().map(|&(h, _)| h).collect();
        unemit(&mut f.body, &literals);
    });
}

/// `b` with the expressions of `out` left out of its `Emit` statements (and those of the blocks
/// inside it): an emit range around one is split in two.
fn unemit(b: &mut naga::Block, out: &std::collections::HashSet<naga::Handle<naga::Expression>>) {
    use naga::Statement as S;
    let old = std::mem::take(b);
    for (mut st, span) in old.span_into_iter() {
        match &mut st {
            S::Emit(range) if range.clone().any(|h| out.contains(&h)) => {
                let mut run: Option<(
                    naga::Handle<naga::Expression>,
                    naga::Handle<naga::Expression>,
                )> = None;
                for h in range.clone() {
                    if out.contains(&h) {
                        if let Some((first, last)) = run.take() {
                            b.push(S::Emit(naga::Range::new_from_bounds(first, last)), span);
                        }
                    } else {
                        run = Some(run.map_or((h, h), |(first, _)| (first, h)));
                    }
                }
                if let Some((first, last)) = run {
                    b.push(S::Emit(naga::Range::new_from_bounds(first, last)), span);
                }
                continue;
            }
            S::Block(inner) => unemit(inner, out),
            S::If { accept, reject, .. } => {
                unemit(accept, out);
                unemit(reject, out);
            }
            S::Switch { cases, .. } => cases.iter_mut().for_each(|c| unemit(&mut c.body, out)),
            S::Loop {
                body, continuing, ..
            } => {
                unemit(body, out);
                unemit(continuing, out);
            }
            _ => {}
        }
        b.push(st, span);
    }
}

/// The functions in an order where each comes after every function it calls. naga's front end
/// numbers a function where it is first declared: a prototype (`float f(float);`, GLSL 4.60,
/// 6.1.2) numbers it before the functions its later body calls, which its validator refuses
/// ("not processed yet"; with an `out` parameter among the callee's, it panicked). GLSL has
/// no recursion, so the calls order every function; a cycle is left for the validator.
pub(crate) fn call_order(module: &mut naga::Module) {
    use naga::{Function, Handle};
    let calls: Vec<Vec<Handle<Function>>> = module
        .functions
        .iter()
        .map(|(_, f)| {
            let mut out = Vec::new();
            each_statement(&f.body, &mut |st| {
                if let naga::Statement::Call { function, .. } = st {
                    out.push(*function);
                }
            });
            out
        })
        .collect();
    if calls
        .iter()
        .enumerate()
        .all(|(k, c)| c.iter().all(|h| h.index() < k))
    {
        return;
    }
    // Callees first (depth first, each function after what it calls), else as declared.
    fn visit(k: usize, calls: &[Vec<Handle<Function>>], state: &mut [u8], order: &mut Vec<usize>) {
        if state[k] != 0 {
            return; // done, or on the path (a cycle)
        }
        state[k] = 1;
        for c in &calls[k] {
            if c.index() < calls.len() {
                visit(c.index(), calls, state, order);
            }
        }
        state[k] = 2;
        order.push(k);
    }
    let mut state = vec![0u8; calls.len()];
    let mut order = Vec::with_capacity(calls.len());
    for k in 0..calls.len() {
        visit(k, &calls, &mut state, &mut order);
    }
    keep_functions(module, &order);
}

/// `module`'s functions, those at the indices `order` lists, in that order; every call is
/// renumbered (a call of a function left out keeps its old handle: leave out only what
/// nothing calls).
fn keep_functions(module: &mut naga::Module, order: &[usize]) {
    use naga::{Function, Handle, Statement as S};
    let mut old: Vec<Option<(Function, naga::Span)>> = module
        .functions
        .drain()
        .map(|(_, f, span)| Some((f, span)))
        .collect();
    let mut new_handle = vec![None; old.len()];
    for &k in order {
        if let Some((f, span)) = old[k].take() {
            new_handle[k] = Some(module.functions.append(f, span));
        }
    }
    let renumber = |h: &mut Handle<Function>| {
        if let Some(n) = new_handle.get(h.index()).copied().flatten() {
            *h = n;
        }
    };
    each_function_mut(module, |f: &mut Function| {
        for (_, e) in f.expressions.iter_mut() {
            if let naga::Expression::CallResult(h) = e {
                renumber(h);
            }
        }
        each_statement_mut(&mut f.body, &mut |st| {
            if let S::Call { function, .. } = st {
                renumber(function);
            }
        });
    });
}

/// `textureGather` (GLSL 4.60, 8.9.4), which naga's GLSL front end lacks: glint-compat calls
/// its polyfill instead ([`glint_compat::gather_builtin`]), with the texture, the sampler, the
/// coordinate and the component (a constant) or, with a shadow sampler, the reference depth.
/// Each call becomes the gather itself. Returns the spans of calls whose component is not a
/// constant from 0 to 3 (GLSL requires one), which are left as they are.
pub(crate) fn gathers(module: &mut naga::Module) -> Vec<naga::Span> {
    use naga::{Expression, Handle, Statement as S};
    let gather_fns: Vec<Handle<naga::Function>> = module
        .functions
        .iter()
        .filter(|(_, f)| f.name.as_deref().is_some_and(glint_compat::gather_builtin))
        .map(|(h, _)| h)
        .collect();
    if gather_fns.is_empty() {
        return Vec::new();
    }
    // The fourth parameter of each overload: a float is a reference depth.
    let depth_ref = |module: &naga::Module, f: Handle<naga::Function>| {
        module.functions[f].arguments.get(3).is_some_and(|a| {
            matches!(
                module.types[a.ty].inner,
                naga::TypeInner::Scalar(naga::Scalar {
                    kind: naga::ScalarKind::Float,
                    ..
                })
            )
        })
    };
    let constant = |module: &naga::Module, f: &naga::Function, e: Handle<Expression>| {
        let literal = match f.expressions[e] {
            Expression::Literal(l) => l,
            Expression::Constant(c) => match module.global_expressions[module.constants[c].init] {
                Expression::Literal(l) => l,
                _ => return None,
            },
            _ => return None,
        };
        match literal {
            naga::Literal::I32(n) => u32::try_from(n).ok(),
            naga::Literal::U32(n) => Some(n),
            _ => None,
        }
    };
    let mut refused = Vec::new();
    // The textures a reference depth is compared with: depth textures (naga's front end makes
    // them so where `texture()` takes them with a shadow sampler; here nothing did).
    let mut depth_images = Vec::new();
    each_function_beside(module, |module, f| {
        let mut calls = Vec::new();
        each_statement(&f.body, &mut |st| {
            if let S::Call {
                function,
                arguments,
                result: Some(r),
            } = st
            {
                if gather_fns.contains(function) {
                    calls.push((*function, arguments.clone(), *r));
                }
            }
        });
        let mut made = Vec::new();
        for (function, args, r) in calls {
            let (comparing, component) = match args.get(3) {
                Some(_) if depth_ref(module, function) => (true, Some(0)),
                Some(&c) => (false, constant(module, f, c)),
                None => (false, Some(0)),
            };
            let component = match component {
                Some(0) => naga::SwizzleComponent::X,
                Some(1) => naga::SwizzleComponent::Y,
                Some(2) => naga::SwizzleComponent::Z,
                Some(3) => naga::SwizzleComponent::W,
                _ => {
                    refused.push(f.expressions.get_span(r));
                    continue;
                }
            };
            if comparing {
                if let Expression::GlobalVariable(g) = f.expressions[args[0]] {
                    depth_images.push(g);
                }
            }
            f.expressions[r] = Expression::ImageSample {
                image: args[0],
                sampler: args[1],
                gather: Some(component),
                coordinate: args[2],
                array_index: None,
                offset: None,
                level: naga::SampleLevel::Zero,
                depth_ref: comparing.then(|| args[3]),
                clamp_to_edge: false,
            };
            made.push(r);
        }
        if made.is_empty() {
            return;
        }
        each_statement_mut(&mut f.body, &mut |st| {
            if let S::Call {
                result: Some(r), ..
            } = st
            {
                if made.contains(r) {
                    *st = S::Emit(naga::Range::new_from_bounds(*r, *r));
                }
            }
        });
    });
    // The overloads' bodies go, as nothing calls them now (where every call was made a gather).
    if refused.is_empty() {
        let kept: Vec<usize> = module
            .functions
            .iter()
            .filter(|(h, _)| !gather_fns.contains(h))
            .map(|(h, _)| h.index())
            .collect();
        keep_functions(module, &kept);
    }
    for g in depth_images {
        let ty = module.global_variables[g].ty;
        if let naga::TypeInner::Image {
            dim,
            arrayed,
            class: naga::ImageClass::Sampled { multi: false, .. },
        } = module.types[ty].inner
        {
            let span = module.types.get_span(ty);
            module.global_variables[g].ty = module.types.insert(
                naga::Type {
                    name: None,
                    inner: naga::TypeInner::Image {
                        dim,
                        arrayed,
                        class: naga::ImageClass::Depth { multi: false },
                    },
                },
                span,
            );
        }
    }
    refused
}
