//! What each stage's code reads: the one analysis the reflection (a member's `stages`) and
//! the lints (W1007, a uniform no stage reads) share, over the validated modules; and the
//! walk over a module's functions and expressions that the compile's checks ask.

use std::collections::HashSet;

use crate::model::{Compiled, CompiledStage};

/// Every function of `module`, entry points included.
pub(crate) fn functions(module: &naga::Module) -> impl Iterator<Item = &naga::Function> {
    module
        .functions
        .iter()
        .map(|(_, f)| f)
        .chain(module.entry_points.iter().map(|e| &e.function))
}

/// Whether any function of `module` has an expression `is` picks.
pub(crate) fn any_expression(
    module: &naga::Module,
    is: impl Fn(&naga::Expression) -> bool,
) -> bool {
    functions(module).any(|f| f.expressions.iter().any(|(_, e)| is(e)))
}

/// The uniform global at `binding` in a stage's module, if the stage declares it.
pub(crate) fn uniform_global(
    module: &naga::Module,
    binding: naga::ResourceBinding,
) -> Option<(naga::Handle<naga::GlobalVariable>, &naga::GlobalVariable)> {
    module
        .global_variables
        .iter()
        .find(|(_, v)| v.space == naga::AddressSpace::Uniform && v.binding == Some(binding))
}

/// The default block's binding: set 0, where glint places it.
pub(crate) fn default_block(binding: u32) -> naga::ResourceBinding {
    naga::ResourceBinding { group: 0, binding }
}

/// The first stage's module declaring the uniform global at `binding`, and the global (every
/// stage that declares a block holds all of it).
pub(crate) fn block_in(
    c: &Compiled,
    binding: naga::ResourceBinding,
) -> Option<(&naga::Module, &naga::GlobalVariable)> {
    c.stages
        .iter()
        .find_map(|s| uniform_global(&s.module, binding).map(|(_, v)| (&s.module, v)))
}

/// Member indices (naga's, padding counted) of the uniform global at `binding` that a
/// stage's code reads: member accesses that something refers to (naga's GLSL front end adds
/// an access for every block member to every function, used or not).
pub(crate) fn used_members(stage: &CompiledStage, binding: naga::ResourceBinding) -> HashSet<u32> {
    match uniform_global(&stage.module, binding) {
        Some((handle, _)) => members_read(stage, handle),
        None => HashSet::new(),
    }
}

/// [`used_members`] for the buffer block (storage or push-constant global) `is` picks.
pub(crate) fn used_buffer_members(
    stage: &CompiledStage,
    is: impl Fn(&naga::GlobalVariable) -> bool,
) -> HashSet<u32> {
    match stage.module.global_variables.iter().find(|(_, v)| is(v)) {
        Some((handle, _)) => members_read(stage, handle),
        None => HashSet::new(),
    }
}

/// Whether any function of `module` (entry points among them) names the global `handle`.
pub(crate) fn references(
    module: &naga::Module,
    handle: naga::Handle<naga::GlobalVariable>,
) -> bool {
    module
        .functions
        .iter()
        .map(|(_, f)| f)
        .chain(module.entry_points.iter().map(|e| &e.function))
        .any(|f| {
            f.expressions
                .iter()
                .any(|(_, e)| matches!(e, naga::Expression::GlobalVariable(g) if *g == handle))
        })
}

/// Member indices of the global `handle` that a stage's code reads.
fn members_read(stage: &CompiledStage, handle: naga::Handle<naga::GlobalVariable>) -> HashSet<u32> {
    let module = &stage.module;
    let mut used = HashSet::new();
    let functions = module
        .functions
        .iter()
        .map(|(h, f)| (f, &stage.info[h]))
        .chain(
            module
                .entry_points
                .iter()
                .enumerate()
                .map(|(i, e)| (&e.function, stage.info.get_entry_point(i))),
        );
    for (f, info) in functions {
        for (h, e) in f.expressions.iter() {
            if let naga::Expression::AccessIndex { base, index } = e {
                // Through the global's pointer, or through a load of the whole of it.
                let of_global = |x: naga::Handle<naga::Expression>| matches!(f.expressions[x], naga::Expression::GlobalVariable(g) if g == handle);
                let on = match f.expressions[*base] {
                    naga::Expression::Load { pointer } => of_global(pointer),
                    _ => of_global(*base),
                };
                if on && info[h].ref_count > 0 {
                    used.insert(*index);
                }
            }
        }
    }
    used
}

/// The program's loose uniforms (indices into `Program::uniforms`) that no stage reads.
pub(crate) fn unread_uniforms(c: &Compiled) -> Vec<usize> {
    let Some(binding) = c.program.uniform_binding.map(default_block) else {
        return Vec::new();
    };
    let Some((module, var)) = block_in(c, binding) else {
        return Vec::new();
    };
    let naga::TypeInner::Struct { members, .. } = &module.types[var.ty].inner else {
        return Vec::new();
    };
    let used: Vec<HashSet<u32>> = c.stages.iter().map(|s| used_members(s, binding)).collect();
    user_members(members)
        .map(|(index, _)| index)
        .enumerate()
        .take(c.program.uniforms.len())
        .filter(|(_, index)| !used.iter().any(|u| u.contains(index)))
        .map(|(k, _)| k)
        .collect()
}

/// The members of a block or struct that the user declared, with their index in naga's struct:
/// all but the padding glint adds for std140 (`glint_compat::is_std140_padding`).
pub(crate) fn user_members(
    members: &[naga::StructMember],
) -> impl Iterator<Item = (u32, &naga::StructMember)> {
    (0u32..).zip(members).filter(|(_, m)| {
        !m.name
            .as_deref()
            .is_some_and(glint_compat::is_std140_padding)
    })
}
