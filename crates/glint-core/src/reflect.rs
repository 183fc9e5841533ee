//! Layout of the default uniform block, read from the validated naga module (never from a
//! second table): what `glint check` prints and what the glslang oracle tests compare.

use glint_compat::Ty;

use crate::compile::Compiled;
use crate::errors::glsl_type;

/// One member of a uniform block, named as glslang's reflection names it: `s.p` for a struct
/// member, `ss.f` (element 0) for a member of an array of structs.
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize)]
pub struct MemberLayout {
    pub name: String,
    /// The GLSL type the user declared.
    pub ty: String,
    pub offset: u32,
    /// Bytes the member covers (arrays: stride times length).
    pub size: u32,
}

#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize)]
pub struct BlockLayout {
    pub name: String,
    pub set: u32,
    pub binding: u32,
    /// End of the last member, as glslang reports a block's size.
    pub size: u32,
    /// The binding size: `size` rounded up to 16.
    pub binding_size: u32,
    /// Top-level members and, below each struct, its members.
    pub members: Vec<MemberLayout>,
}

/// The layouts of the user's own uniform blocks (not buffers), by block name.
pub fn user_blocks(c: &Compiled) -> Vec<BlockLayout> {
    let mut out = Vec::new();
    for b in c.program.blocks.iter().filter(|b| !b.buffer) {
        let found = c.stages.iter().find_map(|s| {
            let (_, v) = s.module.global_variables.iter().find(|(_, v)| {
                v.space == naga::AddressSpace::Uniform
                    && v.binding
                        == Some(naga::ResourceBinding {
                            group: 0,
                            binding: b.binding,
                        })
            })?;
            Some((&s.module, v))
        });
        let Some((module, var)) = found else { continue };
        let naga::TypeInner::Struct { members, .. } = &module.types[var.ty].inner else {
            continue;
        };
        let mut list = Vec::new();
        let mut end = 0;
        for m in members {
            let size = type_size(module, m.ty);
            end = end.max(m.offset + size);
            let user = user_member_type(module, m.ty);
            walk(
                module,
                m.ty,
                &user,
                m.name.as_deref().unwrap_or(""),
                m.offset,
                &mut list,
            );
        }
        out.push(BlockLayout {
            name: b.name.clone(),
            set: 0,
            binding: b.binding,
            size: end,
            binding_size: end.div_ceil(16) * 16,
            members: list,
        });
    }
    out
}

/// The default uniform block's layout, if the program has loose uniforms.
pub fn default_block(c: &Compiled) -> Option<BlockLayout> {
    let binding = c.program.uniform_binding?;
    let is_block = |v: &naga::GlobalVariable| {
        v.space == naga::AddressSpace::Uniform
            && v.binding == Some(naga::ResourceBinding { group: 0, binding })
    };
    // Every stage that declares loose uniforms holds the whole block.
    let (module, var) = c.stages.iter().find_map(|s| {
        let (_, v) = s
            .module
            .global_variables
            .iter()
            .find(|(_, v)| is_block(v))?;
        Some((&s.module, v))
    })?;
    let naga::TypeInner::Struct { members, .. } = &module.types[var.ty].inner else {
        return None;
    };
    let mut out = Vec::new();
    let mut end = 0;
    for (m, u) in members.iter().zip(&c.program.uniforms) {
        let size = type_size(module, m.ty);
        end = end.max(m.offset + size);
        walk(module, m.ty, &u.ty, &u.name, m.offset, &mut out);
    }
    Some(BlockLayout {
        name: c.program.uniform_block_name.clone(),
        set: 0,
        binding,
        size: end,
        binding_size: end.div_ceil(16) * 16,
        members: out,
    })
}

fn walk(
    module: &naga::Module,
    ty: naga::Handle<naga::Type>,
    user: &Ty,
    name: &str,
    offset: u32,
    out: &mut Vec<MemberLayout>,
) {
    out.push(MemberLayout {
        name: name.to_string(),
        ty: user.to_string(),
        offset,
        size: type_size(module, ty),
    });
    let members_of = |h: naga::Handle<naga::Type>| match &module.types[h].inner {
        naga::TypeInner::Struct { members, .. } => Some(members.clone()),
        _ => None,
    };
    match (&module.types[ty].inner, user) {
        (naga::TypeInner::Struct { members, .. }, Ty::Struct(_)) => {
            for m in members {
                let mname = m.name.clone().unwrap_or_default();
                let mty = user_member_type(module, m.ty);
                walk(
                    module,
                    m.ty,
                    &mty,
                    &format!("{name}.{mname}"),
                    offset + m.offset,
                    out,
                );
            }
        }
        // An array of structs: each element as `a[i].m`, and element 0 again as `a.m`, the
        // two spellings glslang's reflection uses.
        (
            naga::TypeInner::Array {
                base,
                size: naga::ArraySize::Constant(n),
                stride,
            },
            Ty::Array(e, _),
        ) if members_of(*base).is_some() => {
            for i in 0..n.get() {
                walk(
                    module,
                    *base,
                    e,
                    &format!("{name}[{i}]"),
                    offset + i * stride,
                    out,
                );
            }
            for m in members_of(*base).unwrap_or_default() {
                let mname = m.name.clone().unwrap_or_default();
                let mty = user_member_type(module, m.ty);
                walk(
                    module,
                    m.ty,
                    &mty,
                    &format!("{name}.{mname}"),
                    offset + m.offset,
                    out,
                );
            }
        }
        _ => {}
    }
}

/// The user's type of a struct member as naga holds it (lowered members print as stored).
fn user_member_type(module: &naga::Module, ty: naga::Handle<naga::Type>) -> Ty {
    let s = glsl_type(module, &module.types[ty]);
    match &module.types[ty].inner {
        naga::TypeInner::Struct { .. } => Ty::Struct(s.into()),
        naga::TypeInner::Array { base, .. } => {
            if let naga::TypeInner::Struct { .. } = module.types[*base].inner {
                let n = match module.types[ty].inner {
                    naga::TypeInner::Array {
                        size: naga::ArraySize::Constant(n),
                        ..
                    } => n.get(),
                    _ => 0,
                };
                Ty::Array(
                    Box::new(Ty::Struct(glsl_type(module, &module.types[*base]).into())),
                    n,
                )
            } else {
                Ty::Opaque(s.into())
            }
        }
        _ => Ty::Opaque(s.into()),
    }
}

/// Bytes a value of `ty` covers in a buffer.
pub fn type_size(module: &naga::Module, ty: naga::Handle<naga::Type>) -> u32 {
    module.types[ty].inner.size(module.to_ctx())
}
