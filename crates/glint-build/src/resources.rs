//! The generated Rust of what Vulkan-style GLSL declares beyond uniform blocks and combined
//! samplers: buffer blocks (std430 structs, a runtime-sized array's element type and the
//! bytes a buffer of `n` elements needs), separate textures, samplers and storage textures
//! (their bind group layout entries and bind group arguments), the push-constant block
//! (wgpu's immediates), the specialization constants (WGSL overrides, typed) and a compute
//! stage's workgroup size and pipeline.

use std::fmt::Write as _;

use glint_core::reflect::{
    BufferMember, Reflection, ResourceKind, SampleType, SeparateResource, ShaderStage,
    StorageBuffer, TextureDimension,
};
use glint_core::{BlockLayout, Compiled, Program, Ty};

use crate::names::{camel_case, resource_ident, snake_case};
use crate::structs::{field, nested_struct, structs_used, StructGen};

/// One binding of a bind group: its layout entry and the `bind_group` argument it takes.
pub(crate) struct Binding {
    /// The descriptor set: the bind group.
    pub(crate) set: u32,
    pub(crate) binding: u32,
    /// The `wgpu::BindGroupLayoutEntry` expression.
    pub(crate) entry: String,
    /// The argument of `bind_group`, named after the GLSL name.
    pub(crate) arg: String,
    /// Its Rust type.
    pub(crate) arg_ty: &'static str,
    /// The `wgpu::BindingResource` expression built from the argument.
    pub(crate) resource: String,
}

/// `wgpu::ShaderStages::...` for the stages that use a resource.
pub(crate) fn visibility(stages: &[ShaderStage]) -> &'static str {
    let v = stages.contains(&ShaderStage::Vertex);
    let f = stages.contains(&ShaderStage::Fragment);
    let c = stages.contains(&ShaderStage::Compute);
    match (v, f, c) {
        (true, true, _) => "wgpu::ShaderStages::VERTEX_FRAGMENT",
        (true, false, _) => "wgpu::ShaderStages::VERTEX",
        (false, true, _) => "wgpu::ShaderStages::FRAGMENT",
        (false, false, true) => "wgpu::ShaderStages::COMPUTE",
        _ => "wgpu::ShaderStages::VERTEX_FRAGMENT",
    }
}

/// `wgpu::TextureViewDimension`'s variant for a reflected dimension.
pub(crate) fn view_dimension(d: TextureDimension) -> &'static str {
    // WebGPU has no 1D array view: glint refuses sampler1DArray before this (E0315).
    match d {
        TextureDimension::D1 | TextureDimension::D1Array => "D1",
        TextureDimension::D2 => "D2",
        TextureDimension::D2Array => "D2Array",
        TextureDimension::D3 => "D3",
        TextureDimension::Cube => "Cube",
        TextureDimension::CubeArray => "CubeArray",
    }
}

/// `wgpu::TextureSampleType` for a reflected sample type.
pub(crate) fn sample_type(t: SampleType, multisampled: bool) -> String {
    match t {
        SampleType::Sint => "wgpu::TextureSampleType::Sint".to_string(),
        SampleType::Uint => "wgpu::TextureSampleType::Uint".to_string(),
        SampleType::Depth => "wgpu::TextureSampleType::Depth".to_string(),
        SampleType::Float => format!(
            "wgpu::TextureSampleType::Float {{ filterable: {} }}",
            !multisampled
        ),
    }
}

/// wgpu's `TextureFormat` variant of a storage texel format as reflection names it (WGSL's
/// lower-case name, `rgba8unorm`): the formats naga's `StorageFormat` has, which wgpu names
/// alike.
fn texture_format(wgsl: &str) -> Option<&'static str> {
    const FORMATS: &[&str] = &[
        "R8Unorm",
        "R8Snorm",
        "R8Uint",
        "R8Sint",
        "R16Uint",
        "R16Sint",
        "R16Float",
        "Rg8Unorm",
        "Rg8Snorm",
        "Rg8Uint",
        "Rg8Sint",
        "R32Uint",
        "R32Sint",
        "R32Float",
        "Rg16Uint",
        "Rg16Sint",
        "Rg16Float",
        "Rgba8Unorm",
        "Rgba8Snorm",
        "Rgba8Uint",
        "Rgba8Sint",
        "Bgra8Unorm",
        "Rgb10a2Uint",
        "Rgb10a2Unorm",
        "Rg11b10Ufloat",
        "R64Uint",
        "Rg32Uint",
        "Rg32Sint",
        "Rg32Float",
        "Rgba16Uint",
        "Rgba16Sint",
        "Rgba16Float",
        "Rgba32Uint",
        "Rgba32Sint",
        "Rgba32Float",
        "R16Unorm",
        "R16Snorm",
        "Rg16Unorm",
        "Rg16Snorm",
        "Rgba16Unorm",
        "Rgba16Snorm",
    ];
    FORMATS
        .iter()
        .copied()
        .find(|f| f.eq_ignore_ascii_case(wgsl))
}

/// The layout whose rules give the offsets naga gave a buffer block's members (and its
/// runtime-sized array's): std430, or std140 where the block asks for it. `None` where
/// neither does: glint's rules and naga's disagree, and no struct is generated.
pub(crate) fn buffer_layout(b: &StorageBuffer, program: &Program) -> Option<BlockLayout> {
    let block = program
        .blocks
        .iter()
        .find(|x| x.buffer && x.name == b.name)?;
    [BlockLayout::Std430, BlockLayout::Std140]
        .into_iter()
        .find(|&layout| {
            let reflected: Vec<u32> = b
                .members
                .iter()
                .map(|m| m.offset)
                .chain(b.runtime_array.as_ref().map(|a| a.offset))
                .collect();
            program.block_offsets(block, layout) == reflected
                && b.runtime_array.as_ref().is_none_or(|a| {
                    // The stride of one element of the runtime-sized array.
                    block.members.last().is_some_and(|m| match &m.1 {
                        Ty::Array(e, _) => {
                            let one = Ty::Array(e.clone(), 1);
                            program.align_size(&one, layout).1 == a.element_stride
                        }
                        _ => false,
                    })
                })
        })
}

/// Why the program's buffers, push constants and overrides cannot become Rust, or `Ok`.
pub(crate) fn check(program_name: &str, c: &Compiled, r: &Reflection) -> Result<(), String> {
    for b in &r.storage_buffers {
        if buffer_layout(b, &c.program).is_none() {
            return Err(format!(
                "buffer block '{}': naga's offsets are neither std430's nor std140's, so glint-build cannot write its struct; glint reflect lists the offsets",
                b.name
            ));
        }
    }
    if let Some(x) = r
        .resources
        .iter()
        .find(|x| x.kind == ResourceKind::StorageTexture)
        .filter(|x| x.format.as_deref().and_then(texture_format).is_none())
    {
        return Err(format!(
            "storage image '{}' has a format wgpu does not name ({}): declare it with one of WGSL's storage formats (rgba8, rgba32f, r32ui, ...)",
            x.name,
            x.format.as_deref().unwrap_or("none")
        ));
    }
    // The push-constant struct is written std430: naga's offsets must be std430's (a block
    // declared std140 is not).
    if let (Some(p), Some(block)) = (
        &r.push_constants,
        c.program.blocks.iter().find(|b| b.push_constant),
    ) {
        let rules = c.program.block_offsets(block, BlockLayout::Std430);
        let reflected: Vec<u32> = p.members.iter().map(|m| m.offset).collect();
        if rules != reflected {
            return Err(format!(
                "push-constant block '{}' is not laid out as std430 (naga's offsets {reflected:?}, std430's {rules:?}); the generated Rust writes push constants as std430: declare the block without a std140 layout",
                p.name
            ));
        }
    }
    // A struct held by a uniform block and by a buffer is one Rust struct: the two layouts
    // must place it alike.
    let (std140, std430) = struct_sets(&c.program);
    for s in std430.iter().filter(|s| std140.contains(s)) {
        let ty = Ty::Struct(s.as_str().into());
        let members = c.program.struct_members(s).unwrap_or(&[]);
        let offsets = |layout| {
            (
                c.program
                    .member_offsets(members.iter().map(|m| &m.1), layout),
                c.program.align_size(&ty, layout),
            )
        };
        if offsets(BlockLayout::Std140) != offsets(BlockLayout::Std430) {
            return Err(format!(
                "struct '{s}' is in a uniform block (std140) and in a buffer block (std430), which lay it out differently; the generated Rust has one struct per GLSL struct: declare a second struct for {program_name}'s buffer"
            ));
        }
    }
    Ok(())
}

/// The structs uniform blocks hold (std140) and those buffer blocks and the push-constant
/// block hold (std430), each inner ones first.
pub(crate) fn struct_sets(program: &Program) -> (Vec<String>, Vec<String>) {
    let mut std140 = Vec::new();
    for u in &program.uniforms {
        structs_used(&u.ty, program, &mut std140);
    }
    let mut std430 = Vec::new();
    for b in &program.blocks {
        let list = if b.buffer || b.push_constant {
            &mut std430
        } else {
            &mut std140
        };
        for (_, t) in &b.members {
            structs_used(t, program, list);
        }
    }
    (std140, std430)
}

/// The struct of a buffer's (or the push-constant block's) members before its runtime-sized
/// array, at their reflected offsets, `size` bytes long.
fn members_struct<'a>(
    rust_name: String,
    doc: String,
    members: &[BufferMember],
    declared: &[(String, Ty)],
    size: u32,
    program: &'a Program,
    layout: BlockLayout,
) -> StructGen<'a> {
    StructGen {
        rust_name,
        doc,
        layout,
        members: members
            .iter()
            .zip(declared)
            .map(|(m, (n, t))| (n.clone(), t.clone(), m.offset))
            .collect(),
        size,
        program,
        defaults: vec![None; members.len()],
    }
}

/// The Rust type of one element of a runtime-sized array of `elem`: an element of the
/// array's field, so that it spans the array's stride (a `vec3` element is `[f32; 4]`).
fn element_type(elem: &Ty, program: &Program, layout: BlockLayout) -> String {
    match elem {
        Ty::Struct(s) => camel_case(s),
        t => {
            let one = field(&Ty::Array(Box::new(t.clone()), 1), program, layout).storage;
            one.strip_prefix('[')
                .and_then(|x| x.strip_suffix("; 1]"))
                .map_or(one.clone(), str::to_string)
        }
    }
}

/// The std430 structs buffers hold (those uniform blocks do not already give), each buffer's
/// struct and constants, and the push-constant block's struct.
pub(crate) fn write_buffers(out: &mut String, c: &Compiled, r: &Reflection) {
    let program = &c.program;
    let (std140, std430) = struct_sets(program);
    for s in std430.iter().filter(|s| !std140.contains(s)) {
        nested_struct(s, program, r, BlockLayout::Std430).write(out);
    }
    for b in &r.storage_buffers {
        let Some(block) = program.blocks.iter().find(|x| x.buffer && x.name == b.name) else {
            continue;
        };
        let layout = buffer_layout(b, program).unwrap_or(BlockLayout::Std430);
        let rules = layout.name();
        let rust = camel_case(&b.name);
        let access = if b.read_only {
            "read-only"
        } else {
            "read-write"
        };
        let doc = format!(
            " Buffer block `{}` ({rules}, {access}, set {}, binding {}){}.",
            b.name,
            b.set,
            b.binding,
            match &b.runtime_array {
                Some(a) => format!(
                    ": its members before the runtime-sized `{}[] {}`, {} bytes; a buffer of n elements is [`{rust}::size_for`]`(n)` bytes, the elements [`{rust}Element`]s from [`{rust}::ARRAY_OFFSET`]",
                    a.ty, a.name, a.offset
                ),
                None => format!(", {} bytes", b.size),
            }
        );
        let fixed = if b.runtime_array.is_some() {
            &block.members[..block.members.len().saturating_sub(1)]
        } else {
            &block.members[..]
        };
        if fixed.is_empty() {
            let _ = writeln!(
                out,
                "#[doc = {doc:?}]\n#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]\npub struct {rust};"
            );
        } else {
            members_struct(
                rust.clone(),
                doc,
                &b.members,
                fixed,
                b.size,
                program,
                layout,
            )
            .write(out);
        }
        let _ = writeln!(
            out,
            "impl {rust} {{ /// The bind group the buffer is in.\npub const GROUP: u32 = {}; /// The buffer's binding in [`Self::GROUP`].\npub const BINDING: u32 = {}; /// Declared `readonly`: bound as a read-only storage buffer.\npub const READ_ONLY: bool = {}; /// Bytes of the members before the runtime-sized array (the whole block where it has none).\npub const SIZE: u64 = {}; }}",
            b.set, b.binding, b.read_only, b.size
        );
        if let Some(a) = &b.runtime_array {
            let elem = block
                .members
                .last()
                .map(|m| match &m.1 {
                    Ty::Array(e, _) => (**e).clone(),
                    t => t.clone(),
                })
                .unwrap_or(Ty::Void);
            let ty = element_type(&elem, program, layout);
            let _ = writeln!(
                out,
                "/// One element of `{}`'s runtime-sized `{} {}[]` ({} bytes apart).\npub type {rust}Element = {ty};",
                b.name, a.ty, a.name, a.element_stride
            );
            let _ = writeln!(
                out,
                "#[allow(clippy::manual_assert)] const _: () = if core::mem::size_of::<{rust}Element>() != {} {{ panic!(\"{rust}Element must be {} bytes, the array's stride\") }};",
                a.element_stride, a.element_stride
            );
            let _ = writeln!(
                out,
                "impl {rust} {{ /// Where the runtime-sized `{}` starts, bytes.\npub const ARRAY_OFFSET: u64 = {}; /// Bytes from one element of `{}` to the next.\npub const ARRAY_STRIDE: u64 = {}; /// The bytes a buffer holding `n` elements of `{}` needs.\n#[must_use]\npub const fn size_for(n: u64) -> u64 {{ Self::ARRAY_OFFSET + n * Self::ARRAY_STRIDE }} }}",
                a.name, a.offset, a.name, a.element_stride, a.name
            );
        }
    }
    if let (Some(p), Some(block)) = (
        &r.push_constants,
        program.blocks.iter().find(|b| b.push_constant),
    ) {
        let rust = camel_case(&p.name);
        let doc = format!(
            " The push-constant block `{}` (std430, {} bytes): wgpu's immediate data, set with `set_immediates(0, bytemuck::bytes_of(&value))`; the device needs `wgpu::Features::IMMEDIATES` and a `max_immediate_size` of at least [`{rust}::SIZE`].",
            p.name, p.size
        );
        members_struct(
            rust.clone(),
            doc,
            &p.members,
            &block.members,
            p.size,
            program,
            BlockLayout::Std430,
        )
        .write(out);
        let _ = writeln!(
            out,
            "impl {rust} {{ /// Bytes of immediate data the pipeline layout reserves.\npub const SIZE: u32 = {}; /// The stages that declare the block.\npub const STAGES: wgpu::ShaderStages = {}; }}",
            p.size,
            visibility(&p.stages)
        );
    }
}

/// The bind group entries of the buffers and the separate textures, samplers and storage
/// textures, with the binding constants of the latter.
pub(crate) fn bindings(out: &mut String, r: &Reflection) -> Vec<Binding> {
    let mut list = Vec::new();
    for b in &r.storage_buffers {
        let arg = resource_ident(b.instance.as_deref().unwrap_or(&b.name));
        let min = b
            .runtime_array
            .as_ref()
            .map_or(b.size, |a| a.offset + a.element_stride);
        list.push(Binding {
            set: b.set,
            binding: b.binding,
            entry: format!(
                "wgpu::BindGroupLayoutEntry {{ binding: {}, visibility: {}, ty: wgpu::BindingType::Buffer {{ ty: wgpu::BufferBindingType::Storage {{ read_only: {} }}, has_dynamic_offset: false, min_binding_size: core::num::NonZeroU64::new({min}) }}, count: None }}",
                b.binding,
                visibility(&b.stages),
                b.read_only
            ),
            resource: format!("{arg}.as_entire_binding()"),
            arg,
            arg_ty: "&wgpu::Buffer",
        });
    }
    for x in &r.resources {
        list.push(resource_binding(out, x));
    }
    list
}

fn resource_binding(out: &mut String, x: &SeparateResource) -> Binding {
    let arg = resource_ident(&x.name);
    let upper = arg.trim_start_matches("r#").to_uppercase();
    let _ = writeln!(
        out,
        "/// The binding of `{} {}` in group {}.\npub const {upper}_BINDING: u32 = {};",
        x.ty, x.name, x.set, x.binding
    );
    let dim = view_dimension(x.dimension.unwrap_or(TextureDimension::D2));
    let (ty, arg_ty, resource) = match x.kind {
        ResourceKind::Sampler => (
            format!(
                "wgpu::BindingType::Sampler(wgpu::SamplerBindingType::{})",
                if x.comparison {
                    "Comparison"
                } else {
                    "Filtering"
                }
            ),
            "&wgpu::Sampler",
            format!("wgpu::BindingResource::Sampler({arg})"),
        ),
        ResourceKind::Texture => (
            format!(
                "wgpu::BindingType::Texture {{ sample_type: {}, view_dimension: wgpu::TextureViewDimension::{dim}, multisampled: {} }}",
                sample_type(x.sample_type.unwrap_or(SampleType::Float), x.multisampled),
                x.multisampled
            ),
            "&wgpu::TextureView",
            format!("wgpu::BindingResource::TextureView({arg})"),
        ),
        ResourceKind::StorageTexture => {
            let access = match x.access.as_deref() {
                Some("read") => "ReadOnly",
                Some("read_write") => "ReadWrite",
                _ => "WriteOnly",
            };
            let format = x
                .format
                .as_deref()
                .and_then(texture_format)
                .unwrap_or("Rgba8Unorm");
            (
                format!(
                    "wgpu::BindingType::StorageTexture {{ access: wgpu::StorageTextureAccess::{access}, format: wgpu::TextureFormat::{format}, view_dimension: wgpu::TextureViewDimension::{dim} }}"
                ),
                "&wgpu::TextureView",
                format!("wgpu::BindingResource::TextureView({arg})"),
            )
        }
    };
    Binding {
        set: x.set,
        binding: x.binding,
        entry: format!(
            "wgpu::BindGroupLayoutEntry {{ binding: {}, visibility: {}, ty: {ty}, count: None }}",
            x.binding,
            visibility(&x.stages)
        ),
        arg,
        arg_ty,
        resource,
    }
}

/// A Rust literal of the override's type from its GLSL default (`1.5`, `3`, `4u`, `true`).
fn override_value(ty: &str, default: Option<&str>) -> (&'static str, String) {
    let d = default.unwrap_or("");
    match ty {
        "bool" => ("bool", (d == "true").to_string()),
        "int" => (
            "i32",
            format!("{}_i32", d.parse::<i32>().unwrap_or_default()),
        ),
        "uint" => (
            "u32",
            format!(
                "{}_u32",
                d.trim_end_matches(['u', 'U'])
                    .parse::<u32>()
                    .unwrap_or_default()
            ),
        ),
        _ => (
            "f32",
            format!("{:?}_f32", d.parse::<f32>().unwrap_or_default()),
        ),
    }
}

/// `Overrides`, the specialization constants typed, with their GLSL defaults, and the
/// `constants()` a pipeline's compilation options take.
pub(crate) fn write_overrides(out: &mut String, r: &Reflection) {
    if r.overrides.is_empty() {
        return;
    }
    out.push_str("/// The program's specialization constants (`layout(constant_id = N) const`), WGSL overrides set when a pipeline is made: `Overrides { name: value, ..Default::default() }.constants()` is `wgpu::PipelineCompilationOptions::constants`.\n#[derive(Clone, Copy, Debug, PartialEq)]\npub struct Overrides {\n");
    let mut defaults = Vec::new();
    let mut constants = Vec::new();
    for o in &r.overrides {
        let (rust, value) = override_value(&o.ty, o.default.as_deref());
        let field = snake_case(&o.name);
        let key = o.id.map_or_else(|| o.name.clone(), |id| id.to_string());
        let _ = writeln!(
            out,
            "/// `{} {}`{}.\npub {field}: {rust},",
            o.ty,
            o.name,
            o.id.map(|id| format!(", constant_id {id}"))
                .unwrap_or_default()
        );
        defaults.push(format!("{field}: {value}"));
        let as_f64 = if rust == "bool" {
            format!("if self.{field} {{ 1.0 }} else {{ 0.0 }}")
        } else {
            format!("f64::from(self.{field})")
        };
        constants.push(format!("({key:?}, {as_f64})"));
    }
    out.push_str("}\n");
    let _ = writeln!(
        out,
        "impl Default for Overrides {{ /// The GLSL defaults.\nfn default() -> Self {{ Self {{ {} }} }} }}",
        defaults.join(", ")
    );
    let _ = writeln!(
        out,
        "impl Overrides {{ /// The values keyed as WGSL names the overrides (the constant_id, else the name).\n#[must_use]\npub fn constants(&self) -> [(&'static str, f64); {}] {{ [{}] }}{} }}",
        constants.len(),
        constants.join(", "),
        workgroup_size_by(r)
    );
}

/// `Overrides::workgroup_size` where a constant sizes an axis of the compute workgroup
/// (`local_size_x_id`), else nothing: the size a pipeline made with these values runs.
fn workgroup_size_by(r: &Reflection) -> String {
    let (Some(sizes), Some(ids)) = (r.workgroup_size, r.workgroup_size_ids) else {
        return String::new();
    };
    let axes: Vec<String> = sizes
        .iter()
        .zip(ids)
        .map(|(size, id)| {
            let o = id.and_then(|id| r.overrides.iter().find(|o| o.id == Some(id)));
            match o {
                Some(o) if o.ty == "uint" => format!("self.{}", snake_case(&o.name)),
                Some(o) => format!("self.{} as u32", snake_case(&o.name)),
                None => size.to_string(),
            }
        })
        .collect();
    format!(
        "\n/// The workgroup's size with these values (`local_size_x_id` names a constant): dispatch `n.div_ceil(size[0])` workgroups for `n` invocations; `WORKGROUP_SIZE` is the defaults'.\n#[must_use]\npub fn workgroup_size(&self) -> [u32; 3] {{ [{}] }}",
        axes.join(", ")
    )
}

/// `WORKGROUP_SIZE` and `compute_pipeline` for a program with a compute stage.
pub(crate) fn write_compute(out: &mut String, program_name: &str, r: &Reflection) {
    let [x, y, z] = r.workgroup_size.unwrap_or([1, 1, 1]);
    let _ = writeln!(
        out,
        "/// The compute stage's `local_size_x`, `_y`, `_z`: dispatch `n.div_ceil(WORKGROUP_SIZE[0])` workgroups for `n` invocations.\npub const WORKGROUP_SIZE: [u32; 3] = [{x}, {y}, {z}];"
    );
    let _ = writeln!(
        out,
        "/// The compute pipeline: `module` holds [`COMPUTE_WGSL`] or [`COMPUTE_SPIRV`], `layout` is [`pipeline_layout`]'s.\n#[must_use]\npub fn compute_pipeline(device: &wgpu::Device, layout: &wgpu::PipelineLayout, module: &wgpu::ShaderModule) -> wgpu::ComputePipeline {{ compute_pipeline_with(device, layout, module, &[]) }}"
    );
    let _ = writeln!(
        out,
        "/// [`compute_pipeline`] with the overrides' values (`constants`, as [`Overrides`]'s `constants()` gives them where the program has any).\n#[must_use]\npub fn compute_pipeline_with(device: &wgpu::Device, layout: &wgpu::PipelineLayout, module: &wgpu::ShaderModule, constants: &[(&str, f64)]) -> wgpu::ComputePipeline {{ device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {{ label: Some(\"{program_name}\"), layout: Some(layout), module, entry_point: Some(COMPUTE_ENTRY), compilation_options: wgpu::PipelineCompilationOptions {{ constants, ..Default::default() }}, cache: None }}) }}"
    );
}

#[cfg(test)]
mod tests {
    use super::*;

    fn compiled(src: &str) -> Compiled {
        let mut files = glint_core::Files::new();
        let id = files.add("t.comp", src.to_string());
        let input = glint_core::Input {
            file: id,
            stage: glint_core::Stage::Compute,
        };
        glint_core::compile_program(&files, &[input], &glint_core::Options::default())
            .expect("compiles")
    }

    #[test]
    fn buffer_layouts_are_told_by_glint_compats_rules() {
        let c = compiled(
            "#version 450\nlayout(local_size_x = 1) in;\nlayout(std430, binding = 0) buffer B { uint count; uint values[]; };\nvoid main() { values[0] = count; }\n",
        );
        let r = glint_core::reflect::reflect(&c);
        let b = &r.storage_buffers[0];
        assert_eq!(buffer_layout(b, &c.program), Some(BlockLayout::Std430));
    }
}
