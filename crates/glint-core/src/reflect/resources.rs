//! The reflection of what Vulkan's GLSL declares beyond uniform blocks and combined samplers:
//! buffer blocks, separate textures and samplers, storage images, push constants and
//! specialization constants, each read from the validated modules (offsets and strides are
//! naga's layout).

use super::{dimension_of, type_size, SampleType, ShaderStage, TextureDimension};
use crate::model::Compiled;

/// A buffer block: its members as naga laid them out (std430 unless the block says std140).
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct StorageBuffer {
    /// The GLSL block name.
    pub name: String,
    pub instance: Option<String>,
    pub set: u32,
    pub binding: u32,
    /// Declared `readonly`: WGSL's `var<storage, read>`.
    pub read_only: bool,
    /// Bytes before the runtime-sized array (the whole block where it has none): the least a
    /// binding may hold.
    pub size: u32,
    /// The members before the runtime-sized array.
    pub members: Vec<BufferMember>,
    /// The last member when it is a runtime-sized array (`Particle particles[];`).
    pub runtime_array: Option<RuntimeArray>,
    /// Stages that declare the block.
    pub stages: Vec<ShaderStage>,
}

#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct BufferMember {
    pub name: String,
    #[serde(rename = "type")]
    pub ty: String,
    pub offset: u32,
    pub size: u32,
    pub array_stride: Option<u32>,
    /// A struct's members (of an element, for an array of structs), offsets relative to the
    /// struct's start.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub members: Vec<BufferMember>,
    /// Stages whose code reads or writes the member (a block's own members; none listed
    /// for a struct's).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub stages: Vec<ShaderStage>,
    /// Its index among the members of naga's struct, which holds glint's padding too.
    #[serde(skip)]
    pub(crate) index: u32,
}

/// A buffer block's runtime-sized last member: a buffer for `n` elements holds
/// `offset + n * element_stride` bytes.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct RuntimeArray {
    pub name: String,
    /// The element's GLSL type.
    #[serde(rename = "type")]
    pub ty: String,
    pub offset: u32,
    pub element_stride: u32,
    /// The element's members where it is a struct, offsets relative to its start.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub members: Vec<BufferMember>,
    /// Stages whose code reads or writes the array.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub stages: Vec<ShaderStage>,
    /// Its index among the members of naga's struct.
    #[serde(skip)]
    pub(crate) index: u32,
}

/// A separate texture, sampler or storage image.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct SeparateResource {
    pub name: String,
    /// The GLSL type as declared (`texture2D`, `sampler`, `image2D`).
    #[serde(rename = "type")]
    pub ty: String,
    pub set: u32,
    pub binding: u32,
    /// `texture`, `sampler` or `storage-texture` in JSON.
    pub kind: ResourceKind,
    /// A texture's or storage texture's dimension.
    pub dimension: Option<TextureDimension>,
    /// A sampled texture's sample type.
    pub sample_type: Option<SampleType>,
    pub multisampled: bool,
    /// A sampler's: compares depth (`samplerShadow`).
    pub comparison: bool,
    /// A storage texture's texel format, as WGSL names it (`rgba8unorm`).
    pub format: Option<String>,
    /// A storage texture's access: `read`, `write` or `read_write`.
    pub access: Option<String>,
    pub stages: Vec<ShaderStage>,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum ResourceKind {
    Texture,
    Sampler,
    StorageTexture,
}

/// The push-constant block: wgpu's immediate data, set with `set_immediates`.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct PushConstants {
    pub name: String,
    pub instance: Option<String>,
    /// Bytes, the end of the last member rounded up to 4.
    pub size: u32,
    pub members: Vec<BufferMember>,
    pub stages: Vec<ShaderStage>,
}

/// A specialization constant: a WGSL `override`, set by the pipeline's `constants` under its
/// id (`"0"`) or, without one, its name.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Override {
    pub name: String,
    pub id: Option<u16>,
    #[serde(rename = "type")]
    pub ty: String,
    /// The default, as GLSL writes the literal.
    pub default: Option<String>,
}

/// The stages whose module declares a global that `is` picks, and the first such global
/// with its module.
fn declared(
    c: &Compiled,
    is: impl Fn(&naga::GlobalVariable) -> bool,
) -> (
    Vec<ShaderStage>,
    Option<(&naga::Module, &naga::GlobalVariable)>,
) {
    let mut stages = Vec::new();
    let mut first = None;
    for s in &c.stages {
        if let Some((_, v)) = s.module.global_variables.iter().find(|(_, v)| is(v)) {
            stages.push(ShaderStage::from(s.stage()));
            first.get_or_insert((&s.module, v));
        }
    }
    (stages, first)
}

/// The members of the struct `ty` as naga laid them out, and its runtime-sized last member.
fn buffer_members(
    module: &naga::Module,
    ty: naga::Handle<naga::Type>,
) -> (Vec<BufferMember>, Option<RuntimeArray>) {
    let naga::TypeInner::Struct { members, .. } = &module.types[ty].inner else {
        return (Vec::new(), None);
    };
    let mut out = Vec::new();
    let mut runtime = None;
    for (index, m) in crate::usage::user_members(members) {
        let name = m.name.clone().unwrap_or_default();
        let inner = &module.types[m.ty].inner;
        let stride = match inner {
            naga::TypeInner::Array { stride, .. } => Some(*stride),
            _ => None,
        };
        if let naga::TypeInner::Array {
            base,
            size: naga::ArraySize::Dynamic,
            stride,
        } = inner
        {
            runtime = Some(RuntimeArray {
                name,
                ty: crate::errors::glsl_type(module, &module.types[*base]),
                offset: m.offset,
                element_stride: *stride,
                members: struct_members(module, *base),
                stages: Vec::new(),
                index,
            });
            continue;
        }
        out.push(BufferMember {
            name,
            ty: crate::errors::glsl_type(module, &module.types[m.ty]),
            offset: m.offset,
            size: type_size(module, m.ty),
            array_stride: stride,
            members: struct_members(module, m.ty),
            stages: Vec::new(),
            index,
        });
    }
    (out, runtime)
}

/// The members of the struct `ty` holds (`ty` itself or its arrays' element), as naga laid
/// them out; none for other types.
fn struct_members(module: &naga::Module, ty: naga::Handle<naga::Type>) -> Vec<BufferMember> {
    match module.types[ty].inner {
        naga::TypeInner::Array { base, .. } => struct_members(module, base),
        naga::TypeInner::Struct { .. } => buffer_members(module, ty).0,
        _ => Vec::new(),
    }
}

/// Each of a block's members (and its runtime-sized array) gets the stages whose code reads or
/// writes it; `is` picks the block's global in a stage's module. The members are in naga's
/// order, the runtime-sized array last.
fn set_member_stages(
    c: &Compiled,
    members: &mut [BufferMember],
    runtime_array: Option<&mut RuntimeArray>,
    is: impl Fn(&naga::GlobalVariable) -> bool,
) {
    let used: Vec<(ShaderStage, std::collections::HashSet<u32>)> = c
        .stages
        .iter()
        .map(|s| {
            (
                ShaderStage::from(s.stage()),
                crate::usage::used_buffer_members(s, &is),
            )
        })
        .collect();
    let stages_of = |index: u32| -> Vec<ShaderStage> {
        used.iter()
            .filter(|(_, u)| u.contains(&index))
            .map(|(s, _)| *s)
            .collect()
    };
    for m in members.iter_mut() {
        m.stages = stages_of(m.index);
    }
    if let Some(a) = runtime_array {
        a.stages = stages_of(a.index);
    }
}

pub(super) fn storage_buffers(c: &Compiled) -> Vec<StorageBuffer> {
    c.program
        .blocks
        .iter()
        .filter(|b| b.buffer)
        .filter_map(|b| {
            let binding = naga::ResourceBinding {
                group: b.set,
                binding: b.binding,
            };
            let (stages, first) = declared(c, |v| v.binding == Some(binding));
            let (module, var) = first?;
            let naga::AddressSpace::Storage { access } = var.space else {
                return None;
            };
            let (mut members, mut runtime_array) = buffer_members(module, var.ty);
            set_member_stages(c, &mut members, runtime_array.as_mut(), |v| {
                v.binding == Some(binding)
            });
            let size = runtime_array
                .as_ref()
                .map_or_else(|| type_size(module, var.ty), |r| r.offset);
            Some(StorageBuffer {
                name: b.name.clone(),
                instance: b.instance.clone(),
                set: b.set,
                binding: b.binding,
                read_only: !access.contains(naga::StorageAccess::STORE),
                size,
                members,
                runtime_array,
                stages,
            })
        })
        .collect()
}

pub(super) fn separate_resources(c: &Compiled) -> Vec<SeparateResource> {
    c.program
        .resources
        .iter()
        .filter_map(|r| {
            let binding = naga::ResourceBinding {
                group: r.set,
                binding: r.binding,
            };
            let (stages, first) = declared(c, |v| v.binding == Some(binding));
            let (module, var) = first?;
            let mut out = SeparateResource {
                name: r.name.clone(),
                ty: r.ty.clone(),
                set: r.set,
                binding: r.binding,
                kind: ResourceKind::Sampler,
                dimension: None,
                sample_type: None,
                multisampled: false,
                comparison: false,
                format: None,
                access: None,
                stages,
            };
            match module.types[var.ty].inner {
                naga::TypeInner::Sampler { comparison } => out.comparison = comparison,
                naga::TypeInner::Image {
                    dim,
                    arrayed,
                    class,
                } => {
                    out.dimension = Some(dimension_of(dim, arrayed));
                    match class {
                        naga::ImageClass::Storage { format, access } => {
                            out.kind = ResourceKind::StorageTexture;
                            out.format = Some(storage_format_name(format));
                            out.access = Some(
                                match (
                                    access.contains(naga::StorageAccess::LOAD),
                                    access.contains(naga::StorageAccess::STORE),
                                ) {
                                    (true, true) => "read_write",
                                    (true, false) => "read",
                                    _ => "write",
                                }
                                .into(),
                            );
                        }
                        naga::ImageClass::Sampled { kind, multi } => {
                            out.kind = ResourceKind::Texture;
                            out.multisampled = multi;
                            out.sample_type = Some(match kind {
                                naga::ScalarKind::Sint => SampleType::Sint,
                                naga::ScalarKind::Uint => SampleType::Uint,
                                _ => SampleType::Float,
                            });
                        }
                        naga::ImageClass::Depth { multi } => {
                            out.kind = ResourceKind::Texture;
                            out.multisampled = multi;
                            out.sample_type = Some(SampleType::Depth);
                        }
                        naga::ImageClass::External => return None,
                    }
                }
                _ => return None,
            }
            Some(out)
        })
        .collect()
}

/// WGSL's name of a storage texel format (`rgba8unorm`).
fn storage_format_name(format: naga::StorageFormat) -> String {
    // naga's WGSL names, as its writer spells them: lower-case, the variant's own words.
    format!("{format:?}").to_lowercase()
}

pub(super) fn push_constants(c: &Compiled) -> Option<PushConstants> {
    let b = c.program.blocks.iter().find(|b| b.push_constant)?;
    let (stages, first) = declared(c, |v| v.space == naga::AddressSpace::Immediate);
    let (module, var) = first?;
    let (mut members, _) = buffer_members(module, var.ty);
    set_member_stages(c, &mut members, None, |v| {
        v.space == naga::AddressSpace::Immediate
    });
    Some(PushConstants {
        name: b.name.clone(),
        instance: b.instance.clone(),
        size: type_size(module, var.ty).div_ceil(4) * 4,
        members,
        stages,
    })
}

pub(super) fn overrides(c: &Compiled) -> Vec<Override> {
    let mut out: Vec<Override> = Vec::new();
    for s in &c.stages {
        let m = &s.module;
        for (_, o) in m.overrides.iter() {
            let name = o.name.clone().unwrap_or_default();
            if out.iter().any(|x| x.name == name) {
                continue;
            }
            let default = o.init.and_then(|e| match m.global_expressions[e] {
                naga::Expression::Literal(l) => Some(match l {
                    naga::Literal::F32(v) => format!("{v:?}"),
                    naga::Literal::I32(v) => v.to_string(),
                    naga::Literal::U32(v) => format!("{v}u"),
                    naga::Literal::Bool(v) => v.to_string(),
                    other => format!("{other:?}"),
                }),
                _ => None,
            });
            out.push(Override {
                name,
                id: o.id,
                ty: crate::errors::glsl_type(m, &m.types[o.ty]),
                default,
            });
        }
    }
    out
}
