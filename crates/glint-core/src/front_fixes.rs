//! Fixes to what naga's GLSL front end makes of valid GLSL, on its module before validation:
//! each turns an IR shape the front end writes, and naga's validator or WebGPU refuses, into
//! the one GLSL means.

/// GLSL's `barrier()` is a workgroup's control barrier, ordering its shared memory (GLSL
/// 4.60, 8.16; glslang writes `OpControlBarrier Workgroup Workgroup WorkgroupMemory`): WGSL's
/// `workgroupBarrier()`. naga's GLSL front end gives it every barrier flag, subgroups' among
/// them, which WebGPU lacks.
pub(crate) fn workgroup_barriers(module: &mut naga::Module) {
    fn block(b: &mut naga::Block) {
        use naga::Statement as S;
        for st in b.iter_mut() {
            match st {
                S::ControlBarrier(flags) if *flags == naga::Barrier::all() => {
                    *flags = naga::Barrier::WORK_GROUP;
                }
                S::Block(inner) => block(inner),
                S::If { accept, reject, .. } => {
                    block(accept);
                    block(reject);
                }
                S::Switch { cases, .. } => cases.iter_mut().for_each(|c| block(&mut c.body)),
                S::Loop {
                    body, continuing, ..
                } => {
                    block(body);
                    block(continuing);
                }
                _ => {}
            }
        }
    }
    for (_, f) in module.functions.iter_mut() {
        block(&mut f.body);
    }
    for ep in &mut module.entry_points {
        block(&mut ep.function.body);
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
