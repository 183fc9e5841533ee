//! Workgroup barriers that some invocations of a workgroup may not reach. WGSL requires
//! `workgroupBarrier()` and `storageBarrier()` in uniform control flow (WGSL 15.2, tint
//! refuses the shader otherwise); GLSL leaves `barrier()` after a divergent `return`
//! undefined, and glslang takes it. naga's validator does not check barriers, so glint does,
//! on naga's module, before WGSL is written.
//!
//! The analysis follows WGSL's and stays quiet where it is unsure (a value of a kind it does
//! not follow is uniform; the flow after a loop is as before it): a value is non-uniform when
//! it comes from an
//! invocation's own built-in (every compute built-in but the workgroup's id and count), a
//! module-scope private variable (as WGSL reads them; naga keeps GLSL's globals and
//! built-ins there), a read-write storage buffer, workgroup memory read directly or an
//! atomic, or a local variable written with one (or written under such a condition). One
//! difference is on the strict side: WGSL follows a local variable statement by statement,
//! glint once for the whole function, so a variable given a non-uniform value and later a
//! uniform one stays non-uniform here. Control flow is non-uniform inside
//! an `if` or `switch` on such a value, after a `return` or `discard` taken under one (for
//! the rest of the function; a callee's return ends the callee only), and in a whole loop
//! that a `break`, `continue` or `return` under one leaves.

use naga::{Expression as E, Handle, Statement as S};

/// A barrier some invocations may not reach: its span, and the span of what made the flow
/// non-uniform (the condition of an early `return`, or the `if` around the barrier).
pub(crate) struct Divergent {
    pub barrier: naga::Span,
    pub cause: naga::Span,
}

/// The barriers of the compute entry point `module` holds that lie in non-uniform control
/// flow (none for other stages, or a module without barriers).
pub(crate) fn divergent_barriers(module: &naga::Module) -> Option<Divergent> {
    let ep = module.entry_points.first()?;
    if ep.stage != naga::ShaderStage::Compute {
        return None;
    }
    let with_barriers = functions_with_barriers(module);
    if !with_barriers.iter().any(|b| *b) && !has_barrier(&ep.function.body, &with_barriers) {
        return None;
    }
    let mut cx = Cx {
        module,
        with_barriers,
        returns: vec![false; module.functions.len()],
        walked: vec![false; module.functions.len()],
    };
    // Which functions return non-uniform values, to a fixpoint.
    loop {
        let before = cx.returns.clone();
        for (h, f) in module.functions.iter() {
            let (_, returns) = cx.function(f, &[]);
            cx.returns[h.index()] |= returns;
        }
        if cx.returns == before {
            break;
        }
    }
    let mut found = None;
    cx.walk_for_barriers(&ep.function, &entry_arguments(&ep.function), &mut found);
    found
}

/// Per function (by index): whether it reaches a barrier, itself or through its calls.
fn functions_with_barriers(module: &naga::Module) -> Vec<bool> {
    let mut out = vec![false; module.functions.len()];
    loop {
        let mut changed = false;
        for (h, f) in module.functions.iter() {
            if !out[h.index()] && has_barrier(&f.body, &out) {
                out[h.index()] = true;
                changed = true;
            }
        }
        if !changed {
            return out;
        }
    }
}

fn has_barrier(b: &naga::Block, with: &[bool]) -> bool {
    b.iter().any(|st| match st {
        S::ControlBarrier(_) | S::MemoryBarrier(_) | S::WorkGroupUniformLoad { .. } => true,
        S::Call { function, .. } => with[function.index()],
        S::Block(inner) => has_barrier(inner, with),
        S::If { accept, reject, .. } => has_barrier(accept, with) || has_barrier(reject, with),
        S::Switch { cases, .. } => cases.iter().any(|c| has_barrier(&c.body, with)),
        S::Loop {
            body, continuing, ..
        } => has_barrier(body, with) || has_barrier(continuing, with),
        _ => false,
    })
}

/// The entry point's arguments that are non-uniform: every built-in but the workgroup's id
/// and count (an argument of another kind, a struct, counts as non-uniform too).
fn entry_arguments(f: &naga::Function) -> Vec<bool> {
    f.arguments
        .iter()
        .map(|a| {
            !matches!(
                a.binding,
                Some(naga::Binding::BuiltIn(
                    naga::BuiltIn::WorkGroupId | naga::BuiltIn::NumWorkGroups
                ))
            )
        })
        .collect()
}

struct Cx<'a> {
    module: &'a naga::Module,
    with_barriers: Vec<bool>,
    /// Functions (by index) whose result can be non-uniform with uniform arguments.
    returns: Vec<bool>,
    /// Functions (by index) already walked for barriers.
    walked: Vec<bool>,
}

/// One function's values: which expressions and locals are non-uniform.
struct Values {
    exprs: Vec<bool>,
    locals: Vec<bool>,
}

impl Cx<'_> {
    /// Settles one function's values, and whether a result it returns is non-uniform.
    fn function(&mut self, f: &naga::Function, args: &[bool]) -> (Values, bool) {
        let mut v = Values {
            exprs: vec![false; f.expressions.len()],
            locals: vec![false; f.local_variables.len()],
        };
        loop {
            let before = (v.exprs.clone(), v.locals.clone());
            self.settle(f, args, &mut v);
            let mut returns = false;
            self.stores(f, &f.body, false, &mut v, &mut returns);
            if (v.exprs.clone(), v.locals.clone()) == before {
                return (v, returns);
            }
        }
    }

    /// Each expression's uniformity from its operands (the arena is in order).
    fn settle(&self, f: &naga::Function, args: &[bool], v: &mut Values) {
        for (h, e) in f.expressions.iter() {
            let x = |h: Handle<E>| v.exprs[h.index()];
            let opt = |h: Option<Handle<E>>| h.is_some_and(x);
            let non_uniform = match *e {
                E::FunctionArgument(i) => args.get(i as usize).copied().unwrap_or(false),
                // A pointer is as uniform as its indices; what a load reads through it is
                // non-uniform where the memory is (`arrayLength` of a read-write buffer is
                // uniform, its elements are not).
                E::GlobalVariable(_) => false,
                E::LocalVariable(_) => false,
                E::Load { pointer } => x(pointer) || self.memory_non_uniform(f, pointer, v),
                E::Access { base, index } => x(base) || x(index),
                E::AccessIndex { base, .. } => x(base),
                E::Splat { value, .. } => x(value),
                E::Swizzle { vector, .. } => x(vector),
                E::Compose { ref components, .. } => components.iter().any(|c| x(*c)),
                E::Unary { expr, .. } | E::Derivative { expr, .. } | E::As { expr, .. } => x(expr),
                E::Binary { left, right, .. } => x(left) || x(right),
                E::Select {
                    condition,
                    accept,
                    reject,
                } => x(condition) || x(accept) || x(reject),
                E::Relational { argument, .. } => x(argument),
                E::Math {
                    arg,
                    arg1,
                    arg2,
                    arg3,
                    ..
                } => x(arg) || opt(arg1) || opt(arg2) || opt(arg3),
                E::ImageSample {
                    image,
                    sampler,
                    coordinate,
                    array_index,
                    offset,
                    depth_ref,
                    ..
                } => {
                    x(image)
                        || x(sampler)
                        || x(coordinate)
                        || opt(array_index)
                        || opt(offset)
                        || opt(depth_ref)
                }
                E::ImageLoad {
                    image,
                    coordinate,
                    array_index,
                    sample,
                    level,
                } => x(image) || x(coordinate) || opt(array_index) || opt(sample) || opt(level),
                E::ImageQuery { image, .. } => x(image),
                E::ArrayLength(a) => x(a),
                E::AtomicResult { .. } | E::SubgroupBallotResult => true,
                E::SubgroupOperationResult { .. } => true,
                // Set by the call statement (below).
                E::CallResult(_) => v.exprs[h.index()],
                // Constants, literals, overrides, and kinds glint does not write: uniform, so
                // that the check never refuses what tint takes.
                _ => false,
            };
            v.exprs[h.index()] = non_uniform;
        }
    }

    /// Whether the memory `pointer` reaches holds non-uniform values: WGSL reads module-scope
    /// private variables (where naga keeps GLSL's globals and its built-ins, such as
    /// `gl_WorkGroupID`), workgroup memory and read-write storage as non-uniform; a local as
    /// what was stored in it.
    fn memory_non_uniform(&self, f: &naga::Function, mut pointer: Handle<E>, v: &Values) -> bool {
        loop {
            match f.expressions[pointer] {
                E::Access { base, .. } | E::AccessIndex { base, .. } => pointer = base,
                E::LocalVariable(l) => return v.locals[l.index()],
                E::GlobalVariable(g) => {
                    return match self.module.global_variables[g].space {
                        naga::AddressSpace::Private | naga::AddressSpace::WorkGroup => true,
                        naga::AddressSpace::Storage { access } => {
                            access.contains(naga::StorageAccess::STORE)
                        }
                        _ => false,
                    }
                }
                // A function's argument: a value (GLSL passes copies).
                _ => return false,
            }
        }
    }

    /// The stores and calls of `b` (`divergent`: the flow there is non-uniform): a variable
    /// written with a non-uniform value, or under a non-uniform condition, is non-uniform.
    fn stores(
        &mut self,
        f: &naga::Function,
        b: &naga::Block,
        divergent: bool,
        v: &mut Values,
        returns: &mut bool,
    ) {
        for st in b.iter() {
            match *st {
                S::Store { pointer, value } => {
                    let non_uniform = divergent || v.exprs[value.index()];
                    if non_uniform {
                        self.mark(f, pointer, v);
                    }
                }
                S::Call {
                    function,
                    ref arguments,
                    result: Some(r),
                } => {
                    let args = arguments.iter().any(|a| v.exprs[a.index()]);
                    v.exprs[r.index()] = divergent || args || self.returns[function.index()];
                }
                S::Atomic {
                    result: Some(r), ..
                } => v.exprs[r.index()] = true,
                S::Return { value: Some(value) } => *returns |= divergent || v.exprs[value.index()],
                S::Block(ref inner) => self.stores(f, inner, divergent, v, returns),
                S::If {
                    condition,
                    ref accept,
                    ref reject,
                } => {
                    let d = divergent || v.exprs[condition.index()];
                    self.stores(f, accept, d, v, returns);
                    self.stores(f, reject, d, v, returns);
                }
                S::Switch {
                    selector,
                    ref cases,
                } => {
                    let d = divergent || v.exprs[selector.index()];
                    for c in cases {
                        self.stores(f, &c.body, d, v, returns);
                    }
                }
                S::Loop {
                    ref body,
                    ref continuing,
                    ..
                } => {
                    self.stores(f, body, divergent, v, returns);
                    self.stores(f, continuing, divergent, v, returns);
                }
                _ => {}
            }
        }
    }

    /// The local variable a pointer expression writes becomes non-uniform.
    fn mark(&self, f: &naga::Function, mut pointer: Handle<E>, v: &mut Values) {
        loop {
            match f.expressions[pointer] {
                E::Access { base, .. } | E::AccessIndex { base, .. } => pointer = base,
                E::LocalVariable(l) => {
                    v.locals[l.index()] = true;
                    return;
                }
                _ => return,
            }
        }
    }

    /// Finds the first barrier in non-uniform flow in `f` (entered in uniform flow).
    fn walk_for_barriers(
        &mut self,
        f: &naga::Function,
        args: &[bool],
        found: &mut Option<Divergent>,
    ) {
        let (v, _) = self.function(f, args);
        let mut flow = Flow::default();
        self.block(f, &f.body, &v, None, &mut flow, found);
    }

    /// Walks `b`; `cause` is why the flow here is non-uniform (`None`: it is uniform).
    /// Returns the cause that makes the flow after `b` non-uniform, if `b` exits early.
    fn block(
        &mut self,
        f: &naga::Function,
        b: &naga::Block,
        v: &Values,
        cause: Option<naga::Span>,
        flow: &mut Flow,
        found: &mut Option<Divergent>,
    ) -> Option<naga::Span> {
        for (st, span) in b.span_iter() {
            if found.is_some() {
                return None;
            }
            let here = cause.or(flow.returned).or(flow.broke);
            match *st {
                S::ControlBarrier(_) | S::MemoryBarrier(_) | S::WorkGroupUniformLoad { .. } => {
                    if let Some(c) = here {
                        *found = Some(Divergent {
                            barrier: *span,
                            cause: c,
                        });
                    }
                }
                S::Call { function, .. } if self.with_barriers[function.index()] => {
                    if let Some(c) = here {
                        *found = Some(Divergent {
                            barrier: *span,
                            cause: c,
                        });
                    } else if !self.walked[function.index()] {
                        // Entered in uniform flow with uniform arguments, a callee is walked
                        // once; an early return inside it ends only the callee.
                        self.walked[function.index()] = true;
                        let callee = &self.module.functions[function];
                        let (cv, _) = self.function(callee, &[]);
                        self.block(callee, &callee.body, &cv, None, &mut Flow::default(), found);
                    }
                }
                S::Return { .. } | S::Kill => {
                    if let Some(c) = cause {
                        flow.returned.get_or_insert(c);
                    }
                }
                S::Break | S::Continue => {
                    if let Some(c) = cause {
                        flow.broke.get_or_insert(c);
                    }
                }
                S::Block(ref inner) => {
                    self.block(f, inner, v, here, flow, found);
                }
                S::If {
                    condition,
                    ref accept,
                    ref reject,
                } => {
                    let c = here.or_else(|| {
                        v.exprs[condition.index()].then(|| expression_span(f, condition, *span))
                    });
                    self.block(f, accept, v, c, flow, found);
                    self.block(f, reject, v, c, flow, found);
                }
                S::Switch {
                    selector,
                    ref cases,
                } => {
                    let c = here.or_else(|| {
                        v.exprs[selector.index()].then(|| expression_span(f, selector, *span))
                    });
                    // A `break` in a case ends the switch only.
                    let outer = flow.broke;
                    for case in cases {
                        self.block(f, &case.body, v, c, flow, found);
                    }
                    flow.broke = outer;
                }
                S::Loop {
                    ref body,
                    ref continuing,
                    ..
                } => {
                    // A break, continue or return under a non-uniform condition makes the
                    // whole loop non-uniform, as WGSL's analysis reads it; after the loop the
                    // flow is as before (WGSL may say otherwise: glint stays quiet there).
                    let exits = diverging_exit(f, body, v, here, false)
                        .or_else(|| diverging_exit(f, continuing, v, here, false));
                    let mut inner = Flow {
                        returned: flow.returned,
                        broke: exits,
                    };
                    self.block(f, body, v, here, &mut inner, found);
                    self.block(f, continuing, v, here, &mut inner, found);
                    flow.returned = inner.returned;
                }
                _ => {}
            }
        }
        None
    }
}

/// The first `break`, `continue`, `return` or `discard` of a loop's block `b` (not of a loop
/// inside it; a `break` inside a switch ends the switch) taken under a non-uniform condition:
/// that condition's span. `cause`: the flow at `b` is non-uniform already.
fn diverging_exit(
    f: &naga::Function,
    b: &naga::Block,
    v: &Values,
    cause: Option<naga::Span>,
    in_switch: bool,
) -> Option<naga::Span> {
    for (st, span) in b.span_iter() {
        let found = match *st {
            S::Break if !in_switch => cause,
            S::Continue | S::Return { .. } | S::Kill => cause,
            S::Block(ref inner) => diverging_exit(f, inner, v, cause, in_switch),
            S::If {
                condition,
                ref accept,
                ref reject,
            } => {
                let c = cause.or_else(|| {
                    v.exprs[condition.index()].then(|| expression_span(f, condition, *span))
                });
                diverging_exit(f, accept, v, c, in_switch)
                    .or_else(|| diverging_exit(f, reject, v, c, in_switch))
            }
            S::Switch {
                selector,
                ref cases,
            } => {
                let c = cause.or_else(|| {
                    v.exprs[selector.index()].then(|| expression_span(f, selector, *span))
                });
                cases
                    .iter()
                    .find_map(|case| diverging_exit(f, &case.body, v, c, true))
            }
            _ => None,
        };
        if found.is_some() {
            return found;
        }
    }
    None
}

/// What made the flow non-uniform so far in a function.
#[derive(Default)]
struct Flow {
    /// A `return` or `discard` taken under a non-uniform condition.
    returned: Option<naga::Span>,
    /// A `break` or `continue` so taken, in the loop being walked.
    broke: Option<naga::Span>,
}

fn expression_span(f: &naga::Function, e: Handle<E>, fallback: naga::Span) -> naga::Span {
    let s = f.expressions.get_span(e);
    if s == naga::Span::default() {
        fallback
    } else {
        s
    }
}
