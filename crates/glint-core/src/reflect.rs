//! The reflection: uniform blocks with their std140 layout, textures, samplers and a program's
//! interface, read from the validated naga modules (never from a second table). One layout
//! model, [`UniformBlock`]; glslang's flattened listing ([`MemberLayout`]) is a view of it.

use glint_compat::{Stage, Ty};

use crate::model::Compiled;
use crate::usage::user_members;

mod resources;
mod text;
pub use resources::{
    BufferMember, Override, PushConstants, ResourceKind, RuntimeArray, SeparateResource,
    StorageBuffer,
};

/// One entry of a uniform block's layout as glslang's reflection lists it: every member, and
/// below each struct its members, named `s.p`; an array of structs both as `ss[i].f` for each
/// element and as `ss.f` (element 0). A view of [`UniformBlock`], made by
/// [`UniformBlock::flattened`].
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize)]
pub struct MemberLayout {
    pub name: String,
    /// The GLSL type the user declared.
    pub ty: String,
    /// From the block's start.
    pub offset: u32,
    /// Bytes the member covers (arrays: stride times length).
    pub size: u32,
}

/// Bytes a value of `ty` covers in a buffer.
pub fn type_size(module: &naga::Module, ty: naga::Handle<naga::Type>) -> u32 {
    module.types[ty].inner.size(module.to_ctx())
}

/// Everything a host program needs to drive a compiled program: its uniform blocks with their
/// std140 layout, textures and samplers, vertex inputs, varyings and fragment outputs. Read
/// from the validated naga modules; documented in `docs/reflection.md`.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Reflection {
    pub uniform_blocks: Vec<UniformBlock>,
    pub textures: Vec<Texture>,
    pub samplers: Vec<SamplerBinding>,
    pub vertex_inputs: Vec<VertexInput>,
    pub varyings: Vec<Varying>,
    pub fragment_outputs: Vec<FragmentOutput>,
    /// Buffer blocks (`layout(std430) buffer`), laid out as naga laid out the validated module.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub storage_buffers: Vec<StorageBuffer>,
    /// Separate textures and samplers and storage images, as Vulkan's GLSL declares them.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub resources: Vec<SeparateResource>,
    /// The `layout(push_constant)` block (wgpu's immediates).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub push_constants: Option<PushConstants>,
    /// Specialization constants (`layout(constant_id = N) const`): WGSL overrides.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub overrides: Vec<Override>,
    /// A compute stage's `local_size_x`, `_y`, `_z`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub workgroup_size: Option<[u32; 3]>,
    /// The specialization constant (`local_size_x_id`) sizing each axis of the workgroup,
    /// where one does: `workgroup_size` holds its default, a pipeline's `constants` the size.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub workgroup_size_ids: Option<[Option<u16>; 3]>,
    /// Where each resource is in each target besides SPIR-V and WGSL that the compile wrote
    /// (absent when none was asked for).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub targets: Vec<TargetReflection>,
}

impl Reflection {
    /// The block of loose uniforms, if the program has any.
    pub fn default_block(&self) -> Option<&UniformBlock> {
        self.uniform_blocks.iter().find(|b| b.default)
    }
}

impl UniformBlock {
    /// Each member's GLSL name, type, offset and size: what glint-build writes into the
    /// generated struct (`Uniforms::LAYOUT`) and what a reload compares with it.
    pub fn layout(&self) -> Vec<(String, String, u32, u32)> {
        self.members
            .iter()
            .map(|m| (m.name.clone(), m.ty.clone(), m.offset, m.size))
            .collect()
    }

    /// The end of the last member: the block's size as glslang's reflection reports it
    /// (`size`, the binding size, is this rounded up to 16).
    pub fn end(&self) -> u32 {
        self.members
            .iter()
            .map(|m| m.offset + m.size)
            .max()
            .unwrap_or(0)
    }

    /// The layout as glslang's reflection lists it ([`MemberLayout`]), in declaration order.
    pub fn flattened(&self) -> Vec<MemberLayout> {
        let mut out = Vec::new();
        for m in &self.members {
            flatten(m, &m.name, m.offset, &mut out);
        }
        out
    }
}

/// `m` at `offset` from the block's start, named `name`, and what glslang lists below it.
fn flatten(m: &Member, name: &str, offset: u32, out: &mut Vec<MemberLayout>) {
    out.push(MemberLayout {
        name: name.to_string(),
        ty: m.ty.clone(),
        offset,
        size: m.size,
    });
    if m.members.is_empty() {
        return;
    }
    if let (Some(n), Some(stride)) = (m.array_length, m.array_stride) {
        // An array of structs: its members (`Member::members`) are element 0's.
        let element = Member {
            ty: m.ty.split('[').next().unwrap_or_default().to_string(),
            size: stride,
            array_length: None,
            array_stride: None,
            ..m.clone()
        };
        for i in 0..n {
            flatten(&element, &format!("{name}[{i}]"), offset + i * stride, out);
        }
    }
    for inner in &m.members {
        flatten(
            inner,
            &format!("{name}.{}", inner.name),
            offset + inner.offset,
            out,
        );
    }
}

/// One target's entry points and resource slots (docs/targets.md).
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct TargetReflection {
    /// `glsl-es300`, `glsl330`, `msl`, `hlsl`.
    pub target: String,
    pub stages: Vec<TargetStage>,
}

#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct TargetStage {
    pub stage: String,
    /// The entry point's name in this target (`main_` in MSL).
    pub entry_point: String,
    /// Each resource the stage uses: glint's binding, its name in the output, and what binds
    /// it there (`[[texture(0)]]`, `register(t0)`, `uniform block`).
    pub resources: Vec<crate::targets::Placed>,
}

#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct UniformBlock {
    /// The GLSL block name; `Uniforms` (glint's name) for the loose uniforms.
    pub name: String,
    /// The instance name, if the block has one.
    pub instance: Option<String>,
    /// The block of loose uniforms (glslang's `gl_DefaultUniformBlock`).
    pub default: bool,
    pub set: u32,
    pub binding: u32,
    /// The binding size: the end of the last member rounded up to 16.
    pub size: u32,
    pub members: Vec<Member>,
}

#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Member {
    /// The GLSL name.
    pub name: String,
    /// The GLSL type as declared (`vec4`, `float[4]`, `Light[2]`).
    #[serde(rename = "type")]
    pub ty: String,
    pub offset: u32,
    /// Bytes the member covers (an array: stride times length).
    pub size: u32,
    pub array_length: Option<u32>,
    pub array_stride: Option<u32>,
    pub matrix_stride: Option<u32>,
    /// The GLSL initializer, the member's default value.
    pub default: Option<String>,
    /// Stages whose code reads the member (`vertex`, `fragment` in JSON).
    pub stages: Vec<ShaderStage>,
    /// A struct's members (of element 0, for an array of structs), offsets relative to the
    /// struct's start.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub members: Vec<Member>,
}

#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Texture {
    /// The GLSL sampler's name.
    pub name: String,
    /// The texture's name in the SPIR-V and WGSL.
    pub texture_name: String,
    pub set: u32,
    pub binding: u32,
    /// `1d`, `2d`, `2d-array`, `3d`, `cube`, `cube-array` in JSON.
    pub dimension: TextureDimension,
    /// `float`, `sint`, `uint` or `depth` in JSON.
    pub sample_type: SampleType,
    pub multisampled: bool,
    pub stages: Vec<ShaderStage>,
}

/// A texture's view dimension, as the validated module declares it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
pub enum TextureDimension {
    #[serde(rename = "1d")]
    D1,
    #[serde(rename = "1d-array")]
    D1Array,
    #[serde(rename = "2d")]
    D2,
    #[serde(rename = "2d-array")]
    D2Array,
    #[serde(rename = "3d")]
    D3,
    #[serde(rename = "cube")]
    Cube,
    #[serde(rename = "cube-array")]
    CubeArray,
}

impl TextureDimension {
    /// The name in JSON and text (`2d-array`).
    pub fn name(self) -> &'static str {
        match self {
            TextureDimension::D1 => "1d",
            TextureDimension::D1Array => "1d-array",
            TextureDimension::D2 => "2d",
            TextureDimension::D2Array => "2d-array",
            TextureDimension::D3 => "3d",
            TextureDimension::Cube => "cube",
            TextureDimension::CubeArray => "cube-array",
        }
    }
}

impl std::fmt::Display for TextureDimension {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// What sampling a texture returns.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum SampleType {
    Float,
    Sint,
    Uint,
    /// A depth texture (sampled through a comparison sampler).
    Depth,
}

impl std::fmt::Display for SampleType {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            SampleType::Float => "float",
            SampleType::Sint => "sint",
            SampleType::Uint => "uint",
            SampleType::Depth => "depth",
        })
    }
}

/// The dual-source blend source of the fragment output `name`, from the fragment module's
/// entry point (`@blend_src(1)`).
fn blend_src(c: &Compiled, name: &str) -> Option<u32> {
    c.stages.iter().find_map(|s| {
        let ep = s
            .module
            .entry_points
            .iter()
            .find(|ep| ep.stage == naga::ShaderStage::Fragment)?;
        let r = ep.function.result.as_ref()?;
        let naga::TypeInner::Struct { members, .. } = &s.module.types[r.ty].inner else {
            return None;
        };
        members.iter().find_map(|m| match m.binding {
            Some(naga::Binding::Location { blend_src, .. }) if m.name.as_deref() == Some(name) => {
                blend_src
            }
            _ => None,
        })
    })
}

/// The dimension, sample type and multisampling of the texture at `binding` in any stage's
/// module.
fn image_of(
    c: &Compiled,
    binding: naga::ResourceBinding,
) -> Option<(TextureDimension, SampleType, bool)> {
    c.stages.iter().find_map(|s| {
        let (_, v) = s
            .module
            .global_variables
            .iter()
            .find(|(_, v)| v.binding == Some(binding))?;
        let naga::TypeInner::Image {
            dim,
            arrayed,
            class,
        } = s.module.types[v.ty].inner
        else {
            return None;
        };
        let dimension = dimension_of(dim, arrayed);
        let (sample, multi) = match class {
            naga::ImageClass::Sampled { kind, multi } => (
                match kind {
                    naga::ScalarKind::Sint => SampleType::Sint,
                    naga::ScalarKind::Uint => SampleType::Uint,
                    _ => SampleType::Float,
                },
                multi,
            ),
            naga::ImageClass::Depth { multi } => (SampleType::Depth, multi),
            _ => return None,
        };
        Some((dimension, sample, multi))
    })
}

/// A texture's view dimension from naga's image type.
pub(crate) fn dimension_of(dim: naga::ImageDimension, arrayed: bool) -> TextureDimension {
    use naga::ImageDimension as D;
    match (dim, arrayed) {
        (D::D1, false) => TextureDimension::D1,
        (D::D1, true) => TextureDimension::D1Array,
        (D::D2, false) => TextureDimension::D2,
        (D::D2, true) => TextureDimension::D2Array,
        (D::D3, _) => TextureDimension::D3,
        (D::Cube, false) => TextureDimension::Cube,
        (D::Cube, true) => TextureDimension::CubeArray,
    }
}

#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct SamplerBinding {
    /// The GLSL sampler's name.
    pub name: String,
    /// The sampler's name in the SPIR-V and WGSL.
    pub sampler_name: String,
    pub set: u32,
    pub binding: u32,
    pub comparison: bool,
    pub stages: Vec<ShaderStage>,
}

#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct VertexInput {
    pub name: String,
    pub location: u32,
    #[serde(rename = "type")]
    pub ty: String,
    /// The wgpu `VertexFormat` of one location (`Float32x4`).
    pub format: String,
    /// Locations it takes (a mat4 takes 4, each `format`).
    pub location_count: u32,
}

#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Varying {
    pub name: String,
    pub location: u32,
    #[serde(rename = "type")]
    pub ty: String,
    /// `smooth` (perspective-correct, the default), `flat` or `noperspective` in JSON.
    pub interpolation: Interpolation,
}

#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct FragmentOutput {
    pub name: String,
    pub location: u32,
    #[serde(rename = "type")]
    pub ty: String,
    /// Its source in dual-source blending (`layout(index = 1)`: 1); absent without it.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub blend_src: Option<u32>,
}

/// A shader stage, as reflection names it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum ShaderStage {
    Vertex,
    Fragment,
    Compute,
}

impl From<glint_compat::Stage> for ShaderStage {
    fn from(s: glint_compat::Stage) -> Self {
        match s {
            glint_compat::Stage::Vertex => ShaderStage::Vertex,
            glint_compat::Stage::Fragment => ShaderStage::Fragment,
            glint_compat::Stage::Compute => ShaderStage::Compute,
        }
    }
}

impl std::fmt::Display for ShaderStage {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            ShaderStage::Vertex => "vertex",
            ShaderStage::Fragment => "fragment",
            ShaderStage::Compute => "compute",
        })
    }
}

/// How a varying is interpolated.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Interpolation {
    /// Perspective-correct, GLSL's default.
    Smooth,
    Flat,
    Noperspective,
}

impl Interpolation {
    /// The qualifier the user wrote (`flat`, `noperspective`, `smooth`), if any.
    fn of(qualifier: Option<&str>) -> Self {
        match qualifier {
            Some("flat") => Interpolation::Flat,
            Some("noperspective") => Interpolation::Noperspective,
            _ => Interpolation::Smooth,
        }
    }
}

impl std::fmt::Display for Interpolation {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Interpolation::Smooth => "smooth",
            Interpolation::Flat => "flat",
            Interpolation::Noperspective => "noperspective",
        })
    }
}

/// The wgpu `VertexFormat` for one location of a vertex input of type `ty`, and how many
/// locations it takes.
pub fn vertex_format(ty: &Ty) -> Option<(&'static str, u32)> {
    use glint_compat::Scalar as S;
    Some(match ty {
        Ty::Scalar(S::Float) => ("Float32", 1),
        Ty::Vector(S::Float, 2) => ("Float32x2", 1),
        Ty::Vector(S::Float, 3) => ("Float32x3", 1),
        Ty::Vector(S::Float, 4) => ("Float32x4", 1),
        Ty::Scalar(S::Int) => ("Sint32", 1),
        Ty::Vector(S::Int, 2) => ("Sint32x2", 1),
        Ty::Vector(S::Int, 3) => ("Sint32x3", 1),
        Ty::Vector(S::Int, 4) => ("Sint32x4", 1),
        Ty::Scalar(S::Uint) => ("Uint32", 1),
        Ty::Vector(S::Uint, 2) => ("Uint32x2", 1),
        Ty::Vector(S::Uint, 3) => ("Uint32x3", 1),
        Ty::Vector(S::Uint, 4) => ("Uint32x4", 1),
        Ty::Matrix(c, 2) => ("Float32x2", *c as u32),
        Ty::Matrix(c, 3) => ("Float32x3", *c as u32),
        Ty::Matrix(c, _) => ("Float32x4", *c as u32),
        Ty::Array(e, n) => {
            let (f, k) = vertex_format(e)?;
            (f, k * n)
        }
        _ => return None,
    })
}

fn member_of(
    module: &naga::Module,
    program: &glint_compat::Program,
    m: &naga::StructMember,
    name: &str,
    user: &Ty,
    base: u32,
) -> Member {
    let size = type_size(module, m.ty);
    let (array_length, array_stride, elem) = match (&module.types[m.ty].inner, user) {
        (
            naga::TypeInner::Array {
                base,
                size: naga::ArraySize::Constant(n),
                stride,
            },
            Ty::Array(e, len),
        ) => {
            // A lowered matCx2 array holds C vec4s an element; the user's length is `len`.
            let _ = n;
            (
                Some(*len),
                Some(*stride * (n.get() / *len).max(1)),
                Some((*base, &**e)),
            )
        }
        _ => (None, None, None),
    };
    // A std140 matrix's column stride is its alignment (glint-compat's rules).
    let matrix_stride = match elem.map_or(user, |e| e.1) {
        t @ Ty::Matrix(..) => Some(program.std140_align_size(t).0),
        _ => None,
    };
    let struct_name = match elem.map_or(user, |e| e.1) {
        Ty::Struct(s) => Some(s.to_string()),
        _ => None,
    };
    let mut members = Vec::new();
    if let Some(sname) = struct_name {
        let sty = elem.map_or(m.ty, |e| e.0);
        if let (naga::TypeInner::Struct { members: nm, .. }, Some(um)) =
            (&module.types[sty].inner, program.struct_members(&sname))
        {
            for (k, (_, inner)) in user_members(nm).enumerate() {
                let Some((uname, uty)) = um.get(k) else {
                    continue;
                };
                members.push(member_of(module, program, inner, uname, uty, 0));
            }
        }
    }
    Member {
        name: name.to_string(),
        ty: user.to_string(),
        offset: base + m.offset,
        size,
        array_length,
        array_stride,
        matrix_stride,
        default: None,
        stages: Vec::new(),
        members,
    }
}

/// A struct's members are read wherever the struct is.
fn set_stages(m: &mut Member, stages: &[ShaderStage]) {
    m.stages = stages.to_vec();
    for inner in &mut m.members {
        set_stages(inner, stages);
    }
}

/// A block to reflect: name, instance, whether it is the default block, set and binding,
/// and its members as the user declared them (name, type, initializer).
type BlockSource = (
    String,
    Option<String>,
    bool,
    naga::ResourceBinding,
    Vec<(String, Ty, Option<String>)>,
);

/// The program's reflection.
pub fn reflect(c: &Compiled) -> Reflection {
    let p = &c.program;
    let mut uniform_blocks = Vec::new();
    let mut blocks: Vec<BlockSource> = Vec::new();
    if let Some(b) = p.uniform_binding {
        blocks.push((
            p.uniform_block_name.clone(),
            None,
            true,
            crate::usage::default_block(b),
            p.uniforms
                .iter()
                .map(|u| (u.name.clone(), u.ty.clone(), u.default.clone()))
                .collect(),
        ));
    }
    // Push-constant blocks have no binding (and are not reflected yet).
    for b in p.blocks.iter().filter(|b| !b.buffer && !b.push_constant) {
        blocks.push((
            b.name.clone(),
            b.instance.clone(),
            false,
            naga::ResourceBinding {
                group: b.set,
                binding: b.binding,
            },
            b.members
                .iter()
                .map(|(n, t)| (n.clone(), t.clone(), None))
                .collect(),
        ));
    }
    for (name, instance, default, binding, users) in blocks {
        let Some((module, var)) = crate::usage::block_in(c, binding) else {
            continue;
        };
        let naga::TypeInner::Struct { members: nm, .. } = &module.types[var.ty].inner else {
            continue;
        };
        let mut members = Vec::new();
        let mut end = 0;
        // Per stage, which members its code reads (once: a block may have thousands).
        let used: Vec<(Stage, std::collections::HashSet<u32>)> = c
            .stages
            .iter()
            .map(|s| (s.stage(), crate::usage::used_members(s, binding)))
            .collect();
        for (k, (index, m)) in user_members(nm).enumerate() {
            let Some((uname, uty, udefault)) = users.get(k) else {
                continue;
            };
            let mut member = member_of(module, p, m, uname, uty, 0);
            end = end.max(member.offset + member.size);
            member.default = udefault.clone();
            let stages: Vec<ShaderStage> = used
                .iter()
                .filter(|(_, u)| u.contains(&index))
                .map(|(s, _)| ShaderStage::from(*s))
                .collect();
            set_stages(&mut member, &stages);
            members.push(member);
        }
        uniform_blocks.push(UniformBlock {
            name,
            instance,
            default,
            set: binding.group,
            binding: binding.binding,
            size: end.div_ceil(16) * 16,
            members,
        });
    }
    let stages_of =
        |v: &[glint_compat::Stage]| v.iter().map(|s| ShaderStage::from(*s)).collect::<Vec<_>>();
    let textures = p
        .samplers
        .iter()
        .filter_map(|s| {
            // Every texture glint declares is in some stage's validated module.
            let (dimension, sample_type, multisampled) = image_of(
                c,
                naga::ResourceBinding {
                    group: s.set,
                    binding: s.texture_binding,
                },
            )?;
            Some(Texture {
                name: s.name.clone(),
                texture_name: s.texture_name.clone(),
                set: s.set,
                binding: s.texture_binding,
                dimension,
                sample_type,
                multisampled,
                stages: stages_of(&s.stages),
            })
        })
        .collect();
    let samplers = p
        .samplers
        .iter()
        .map(|s| SamplerBinding {
            name: s.name.clone(),
            sampler_name: s.sampler_name.clone(),
            set: s.set,
            binding: s.sampler_binding,
            comparison: s.comparison,
            stages: stages_of(&s.stages),
        })
        .collect();
    let vertex_inputs = p
        .vertex_inputs
        .iter()
        .map(|i| {
            let (format, location_count) = vertex_format(&i.ty).unwrap_or(("Float32x4", 1));
            VertexInput {
                name: i.name.clone(),
                location: i.location,
                ty: i.ty.to_string(),
                format: format.into(),
                location_count,
            }
        })
        .collect();
    let varyings = p
        .varyings
        .iter()
        .map(|i| Varying {
            name: i.name.clone(),
            location: i.location,
            ty: i.ty.to_string(),
            interpolation: Interpolation::of(i.interpolation.as_deref()),
        })
        .collect();
    let fragment_outputs = p
        .fragment_outputs
        .iter()
        .map(|i| FragmentOutput {
            name: i.name.clone(),
            location: i.location,
            ty: i.ty.to_string(),
            blend_src: blend_src(c, &i.name),
        })
        .collect();
    let mut targets: Vec<TargetReflection> = Vec::new();
    for stage in &c.stages {
        for out in &stage.outputs {
            let i = match targets.iter().position(|t| t.target == out.target.name()) {
                Some(i) => i,
                None => {
                    targets.push(TargetReflection {
                        target: out.target.name().into(),
                        stages: Vec::new(),
                    });
                    targets.len() - 1
                }
            };
            targets[i].stages.push(TargetStage {
                stage: stage.stage().to_string(),
                entry_point: out.entry_point.clone(),
                resources: out.resources.clone(),
            });
        }
    }
    Reflection {
        uniform_blocks,
        textures,
        samplers,
        vertex_inputs,
        varyings,
        fragment_outputs,
        storage_buffers: resources::storage_buffers(c),
        resources: resources::separate_resources(c),
        push_constants: resources::push_constants(c),
        overrides: resources::overrides(c),
        workgroup_size: c.stages.iter().find_map(|s| {
            s.module
                .entry_points
                .iter()
                .find(|e| e.stage == naga::ShaderStage::Compute)
                .map(|e| e.workgroup_size)
        }),
        workgroup_size_ids: c
            .stages
            .iter()
            .map(|s| s.lowered.workgroup_size_ids)
            .find(|ids| ids.iter().any(Option::is_some))
            .map(|ids| ids.map(|id| id.and_then(|id| u16::try_from(id).ok()))),
        targets,
    }
}
