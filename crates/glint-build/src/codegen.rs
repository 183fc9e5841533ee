//! Rust for a compiled program: std140 uniform structs with compile-time layout proofs,
//! constructors that take glam values, a vertex struct and its `wgpu::VertexBufferLayout`,
//! bind group layout entries, entry points and the shader bytes. The generated code depends
//! on bytemuck, glam and wgpu only.
//!
//! The module's order and its bindings live here; the structs in `structs.rs`, the modern
//! resource kinds in `resources.rs`, the name rules in `names.rs`.

use std::fmt::Write as _;

use glint_core::reflect::{self, Reflection, ShaderStage};
use glint_core::{BlockLayout, Compiled};

pub use crate::names::{camel_case, snake_case};
use crate::names::{is_keyword, resource_ident};
use crate::resources::{self, Binding};
pub use crate::structs::rust_field;
use crate::structs::{block_struct, nested_struct};

/// Items at the top of the generated file that name what a missing crate feature breaks: the
/// generated structs are `bytemuck::Pod` with glam fields, so without glam's `bytemuck`
/// feature the error (E0277, `Vec4: Pod` not satisfied) points here, at a function whose name
/// says what to turn on.
pub const FEATURE_CHECKS: &str = "const _: () = {
    /// glint's generated structs need glam's `bytemuck` feature:
    /// `glam = { version = \"0.34\", features = [\"bytemuck\"] }` in Cargo.toml.
    const fn glam_needs_its_bytemuck_feature<T: bytemuck::Pod>() {}
    glam_needs_its_bytemuck_feature::<glam::Vec4>();
    glam_needs_its_bytemuck_feature::<glam::Mat4>();
};
";

/// Why the program's names cannot become Rust, or `Ok`: the program's name must be a module
/// name, and no two GLSL names of one struct may become the same field (`uColor` and
/// `u_color` are both `u_color`). The message names the GLSL names and what to write instead.
///
/// # Errors
/// The first problem found.
pub fn check_names(program: &str, c: &Compiled) -> Result<(), String> {
    let ident = !program.is_empty()
        && program
            .bytes()
            .enumerate()
            .all(|(i, b)| b == b'_' || b.is_ascii_alphabetic() || (i > 0 && b.is_ascii_digit()));
    if !ident || is_keyword(program) {
        let suggestion: String = program
            .chars()
            .map(|c| if c.is_ascii_alphanumeric() { c } else { '_' })
            .collect();
        return Err(format!(
            "program name '{program}' cannot be a Rust module name: use letters, digits and '_' (for example '{suggestion}_program' or '{}')",
            snake_case(&suggestion)
        ));
    }
    let r = reflect::reflect(c);
    resources::check(program, c, &r)?;
    let mut groups: Vec<(String, Vec<&str>)> = r
        .uniform_blocks
        .iter()
        .map(|b| {
            (
                format!("{program}::{}", camel_case(&b.name)),
                b.members.iter().map(|m| m.name.as_str()).collect(),
            )
        })
        .collect();
    for b in &r.uniform_blocks {
        for m in b.members.iter().filter(|m| !m.members.is_empty()) {
            let ty = m.ty.split('[').next().unwrap_or(&m.ty);
            groups.push((
                format!("{program}::{}", camel_case(ty)),
                m.members.iter().map(|x| x.name.as_str()).collect(),
            ));
        }
    }
    for s in resources::struct_sets(&c.program).1 {
        groups.push((
            format!("{program}::{}", camel_case(&s)),
            c.program
                .struct_members(&s)
                .unwrap_or(&[])
                .iter()
                .map(|m| m.0.as_str())
                .collect(),
        ));
    }
    for b in &r.storage_buffers {
        groups.push((
            format!("{program}::{}", camel_case(&b.name)),
            b.members.iter().map(|m| m.name.as_str()).collect(),
        ));
    }
    if let Some(p) = &r.push_constants {
        groups.push((
            format!("{program}::{}", camel_case(&p.name)),
            p.members.iter().map(|m| m.name.as_str()).collect(),
        ));
    }
    groups.push((
        format!("{program}::Overrides"),
        r.overrides.iter().map(|o| o.name.as_str()).collect(),
    ));
    let args = bindings(&mut String::new(), c, &r);
    groups.push((
        format!("{program}::bind_group"),
        args.iter().map(|b| b.arg.as_str()).collect(),
    ));
    // Two Rust items of one name: a type the block or struct becomes.
    let mut types: Vec<(String, String)> = Vec::new();
    let (std140, std430) = resources::struct_sets(&c.program);
    let items = std140
        .iter()
        .chain(std430.iter().filter(|s| !std140.contains(s)))
        .map(|s| (camel_case(s), format!("struct '{s}'")))
        .chain(
            r.uniform_blocks
                .iter()
                .map(|b| (camel_case(&b.name), format!("block '{}'", b.name))),
        )
        .chain(
            r.storage_buffers
                .iter()
                .map(|b| (camel_case(&b.name), format!("buffer block '{}'", b.name))),
        )
        .chain(r.push_constants.iter().map(|b| {
            (
                camel_case(&b.name),
                format!("push-constant block '{}'", b.name),
            )
        }));
    // The names codegen adds beside them: `{Name}Values`, `{Buffer}Element`, `Vertex`,
    // `Overrides`.
    let mut items: Vec<(String, String)> = items.collect();
    let added: Vec<(String, String)> = items
        .iter()
        .map(|(rust, what)| {
            (
                format!("{rust}Values"),
                format!("the named initializer of {what}"),
            )
        })
        .chain(r.storage_buffers.iter().map(|b| {
            (
                format!("{}Element", camel_case(&b.name)),
                format!("the element type of buffer block '{}'", b.name),
            )
        }))
        .chain(
            (!r.vertex_inputs.is_empty())
                .then(|| ("Vertex".to_string(), "the vertex struct".to_string())),
        )
        .chain((!r.overrides.is_empty()).then(|| {
            (
                "Overrides".to_string(),
                "the specialization constants' struct".to_string(),
            )
        }))
        .collect();
    items.extend(added);
    for (rust, what) in items {
        if let Some((_, other)) = types.iter().find(|t| t.0 == rust) {
            return Err(format!(
                "{other} and {what} both become the Rust type {program}::{rust}: rename one of them in the GLSL"
            ));
        }
        types.push((rust, what));
    }
    groups.push((
        format!("{program}::Vertex"),
        r.vertex_inputs.iter().map(|v| v.name.as_str()).collect(),
    ));
    for (owner, names) in groups {
        for (i, a) in names.iter().enumerate() {
            if let Some(b) = names[..i].iter().find(|b| snake_case(b) == snake_case(a)) {
                return Err(format!(
                    "'{b}' and '{a}' both become the Rust field '{}' of {owner}: rename one of them in the GLSL",
                    snake_case(a)
                ));
            }
        }
    }
    Ok(())
}

/// `vertex`, `fragment`, `compute`: the generated functions' prefix.
fn short_stage_fn(s: glint_core::Stage) -> &'static str {
    match s {
        glint_core::Stage::Vertex => "vertex",
        glint_core::Stage::Fragment => "fragment",
        glint_core::Stage::Compute => "compute",
    }
}

fn stage_const(s: glint_core::Stage) -> &'static str {
    match s {
        glint_core::Stage::Vertex => "VERTEX",
        glint_core::Stage::Fragment => "FRAGMENT",
        glint_core::Stage::Compute => "COMPUTE",
    }
}

/// The module for one program. `files` names the sources (for the docs), `file_prefix` the
/// shader files written beside the generated Rust (`lecture` for `lecture.vert.spv`).
pub fn program_module(name: &str, files: &[String], c: &Compiled) -> String {
    program_module_with(name, files, c, &CodegenOptions::default())
}

/// What [`program_module_with`] writes besides the layouts, bindings and stages.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct CodegenOptions {
    /// `vertex_module(device)` and friends: each stage's WGSL as a `wgpu::ShaderModule`
    /// (the app's wgpu needs its `wgsl` feature).
    pub shader_modules: bool,
    /// The macros the program was compiled with (the builder's and its variant's), written
    /// as `DEFINES` for a compile at run time to build the same variant.
    pub defines: Vec<(String, String)>,
}

/// [`program_module`] with `options`.
pub fn program_module_with(
    name: &str,
    files: &[String],
    c: &Compiled,
    options: &CodegenOptions,
) -> String {
    let r: Reflection = reflect::reflect(c);
    let program = &c.program;
    let mut out = String::new();
    let _ = writeln!(
        out,
        "#[doc = {:?}]",
        format!(
            " The program `{name}`: {}.",
            files
                .iter()
                .map(|f| format!("`{f}`"))
                .collect::<Vec<_>>()
                .join(", ")
        )
    );
    let _ = writeln!(out, "pub mod {} {{", snake_case(name));
    // Structs used by uniform blocks, then the blocks; then the buffers' and push constants'.
    for s in &resources::struct_sets(program).0 {
        nested_struct(s, program, &r, BlockLayout::Std140).write(&mut out);
    }
    for b in &r.uniform_blocks {
        block_struct(c, b).write(&mut out);
        let rust = camel_case(&b.name);
        let _ = writeln!(
            out,
            "impl {rust} {{ /// The bind group the block is in. \n pub const GROUP: u32 = {}; /// The block's binding in [`Self::GROUP`]. \n pub const BINDING: u32 = {}; /// The binding's size, bytes (the std140 block's, a multiple of 16). \n pub const SIZE: u64 = {}; /// Each member's GLSL name, type, offset and size: the layout this struct was generated for (a shader reloaded at run time must keep it). \n pub const LAYOUT: &[(&str, &str, u32, u32)] = &[{}]; }}",
            b.set,
            b.binding,
            b.size,
            b.layout()
                .iter()
                .map(|(n, t, o, sz)| format!("({n:?}, {t:?}, {o}, {sz})"))
                .collect::<Vec<_>>()
                .join(", ")
        );
    }
    resources::write_buffers(&mut out, c, &r);
    resources::write_overrides(&mut out, &r);
    // The vertex struct and its layout.
    if !r.vertex_inputs.is_empty() {
        let mut inputs = r.vertex_inputs.clone();
        inputs.sort_by_key(|i| i.location);
        out.push_str("/// One vertex, as the vertex shader's inputs take it (tightly packed).\n");
        out.push_str("#[repr(C)]\n#[derive(Clone, Copy, Debug, Default, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]\n");
        out.push_str("pub struct Vertex {\n");
        let mut attrs = Vec::new();
        let mut offset = 0u32;
        let mut asserts = Vec::new();
        for i in &inputs {
            let (comp, n) = match i.format.as_str() {
                f if f.starts_with("Float32") => (
                    "f32",
                    f.strip_prefix("Float32x")
                        .map_or(1, |k| k.parse().unwrap_or(1)),
                ),
                f if f.starts_with("Sint32") => (
                    "i32",
                    f.strip_prefix("Sint32x")
                        .map_or(1, |k| k.parse().unwrap_or(1)),
                ),
                f => (
                    "u32",
                    f.strip_prefix("Uint32x")
                        .map_or(1, |k| k.parse().unwrap_or(1)),
                ),
            };
            let ty = if i.location_count > 1 {
                format!("[[{comp}; {n}]; {}]", i.location_count)
            } else if n == 1 {
                comp.to_string()
            } else {
                format!("[{comp}; {n}]")
            };
            let _ = writeln!(
                out,
                "#[doc = {:?}] pub {}: {ty},",
                format!(" `in {} {}` at location {}", i.ty, i.name, i.location),
                snake_case(&i.name)
            );
            asserts.push((snake_case(&i.name), offset, i.name.clone()));
            for k in 0..i.location_count {
                attrs.push(format!(
                    "wgpu::VertexAttribute {{ format: wgpu::VertexFormat::{}, offset: {}, shader_location: {} }}",
                    i.format,
                    offset + k * 4 * n,
                    i.location + k
                ));
            }
            offset += 4 * n * i.location_count;
        }
        out.push_str("}\n");
        let _ = writeln!(out, "#[allow(clippy::manual_assert)] const _: () = if core::mem::size_of::<Vertex>() != {offset} {{ panic!(\"Vertex must be {offset} bytes\") }};");
        for (f, o, g) in asserts {
            let _ = writeln!(out, "const _: () = assert!(core::mem::offset_of!(Vertex, {f}) == {o}, \"vertex input '{g}' must be at offset {o}\");");
        }
        let _ = writeln!(out, "/// The vertex attributes, one per shader location.");
        let _ = writeln!(
            out,
            "pub const VERTEX_ATTRIBUTES: [wgpu::VertexAttribute; {}] = [{}];",
            attrs.len(),
            attrs.join(", ")
        );
        out.push_str("/// The vertex buffer layout of [`Vertex`].\n");
        let _ = writeln!(out, "pub const VERTEX_BUFFER_LAYOUT: wgpu::VertexBufferLayout<'static> = wgpu::VertexBufferLayout {{ array_stride: {offset}, step_mode: wgpu::VertexStepMode::Vertex, attributes: &VERTEX_ATTRIBUTES }};");
    }
    let entries = bindings(&mut out, c, &r);
    write_bindings(&mut out, name, c, &r, &entries);
    let _ = writeln!(
        out,
        "/// The macros the program was compiled with (`NAME`, `VALUE`), the builder's and its variant's: a compile at run time (glint-runtime's `Pipeline::reload`) builds the same variant with them.\npub const DEFINES: &[(&str, &str)] = &[{}];",
        options
            .defines
            .iter()
            .map(|(k, v)| format!("({k:?}, {v:?})"))
            .collect::<Vec<_>>()
            .join(", ")
    );
    for s in &c.stages {
        let k = stage_const(s.stage());
        let short = s.stage().short();
        let _ = writeln!(out, "/// The {} stage's entry point.", s.stage());
        let _ = writeln!(out, "pub const {k}_ENTRY: &str = \"main\";");
        let _ = writeln!(
            out,
            "/// The {} stage as SPIR-V (little-endian words).",
            s.stage()
        );
        let _ = writeln!(
            out,
            "pub const {k}_SPIRV: &[u8] = include_bytes!(\"{name}.{short}.spv\");"
        );
        let _ = writeln!(out, "/// The {} stage as WGSL.", s.stage());
        let _ = writeln!(
            out,
            "pub const {k}_WGSL: &str = include_str!(\"{name}.{short}.wgsl\");"
        );
        if options.shader_modules {
            let f = short_stage_fn(s.stage());
            let _ = writeln!(
                out,
                "/// The {stage} stage as a shader module, from [`{k}_WGSL`] (wgpu's `wgsl` feature).\n#[must_use]\npub fn {f}_module(device: &wgpu::Device) -> wgpu::ShaderModule {{ device.create_shader_module(wgpu::ShaderModuleDescriptor {{ label: Some(\"{name} {stage}\"), source: wgpu::ShaderSource::Wgsl({k}_WGSL.into()) }}) }}",
                stage = s.stage()
            );
        }
        for o in &s.outputs {
            let t = o.target.constant_suffix();
            if o.resources.is_empty() {
                let _ = writeln!(
                    out,
                    "/// The {} stage as {} (it binds no resource).",
                    s.stage(),
                    o.target.language()
                );
            } else {
                let _ = writeln!(
                    out,
                    "/// The {} stage as {}, binding (glint's binding: name there, slot):",
                    s.stage(),
                    o.target.language()
                );
                for r in &o.resources {
                    if r.binding == glint_core::targets::Placed::ADDED {
                        // No binding of the program's: the sizes buffer, the push constants.
                        let _ = writeln!(out, "/// - `{}`, `{}`", r.name, r.slot);
                    } else {
                        let _ = writeln!(out, "/// - {}: `{}`, `{}`", r.binding, r.name, r.slot);
                    }
                }
            }
            let _ = writeln!(
                out,
                "pub const {k}_{t}: &str = include_str!(\"{name}.{short}.{}\");",
                o.target.extension()
            );
            let _ = writeln!(
                out,
                "/// The {} stage's entry point in [`{k}_{t}`].",
                s.stage()
            );
            let _ = writeln!(out, "pub const {k}_{t}_ENTRY: &str = {:?};", o.entry_point);
        }
    }
    out.push_str("}\n");
    out
}

/// Group 0's bindings in binding order: uniform blocks, combined samplers' textures and
/// samplers, buffers, separate textures, samplers and storage textures; the binding
/// constants of the textures and samplers are written to `out`.
fn bindings(out: &mut String, c: &Compiled, r: &Reflection) -> Vec<Binding> {
    use reflect::SampleType;
    let mut list = Vec::new();
    let program_stages: Vec<ShaderStage> =
        c.stages.iter().map(|s| s.lowered.stage.into()).collect();
    for b in &r.uniform_blocks {
        let arg = if b.default {
            "uniforms".to_string()
        } else {
            resource_ident(&b.name)
        };
        list.push(Binding {
            set: b.set,
            binding: b.binding,
            entry: format!(
                "wgpu::BindGroupLayoutEntry {{ binding: {}, visibility: {}, ty: wgpu::BindingType::Buffer {{ ty: wgpu::BufferBindingType::Uniform, has_dynamic_offset: false, min_binding_size: core::num::NonZeroU64::new({}) }}, count: None }}",
                b.binding,
                resources::visibility(&program_stages),
                b.size
            ),
            resource: format!("{arg}.as_entire_binding()"),
            arg,
            arg_ty: "&wgpu::Buffer",
        });
    }
    for t in &r.textures {
        let base = resource_ident(&t.name);
        let upper = base.trim_start_matches("r#").to_uppercase();
        let _ = writeln!(
            out,
            "/// The binding of `{}`'s texture in group {}.",
            t.name, t.set
        );
        let _ = writeln!(
            out,
            "pub const {upper}_TEXTURE_BINDING: u32 = {};",
            t.binding
        );
        list.push(Binding {
            set: t.set,
            binding: t.binding,
            entry: format!(
                "wgpu::BindGroupLayoutEntry {{ binding: {}, visibility: {}, ty: wgpu::BindingType::Texture {{ sample_type: {}, view_dimension: wgpu::TextureViewDimension::{}, multisampled: {} }}, count: None }}",
                t.binding,
                resources::visibility(&t.stages),
                resources::sample_type(t.sample_type, t.multisampled),
                resources::view_dimension(t.dimension),
                t.multisampled
            ),
            resource: format!("wgpu::BindingResource::TextureView({base})"),
            arg: base,
            arg_ty: "&wgpu::TextureView",
        });
    }
    for smp in &r.samplers {
        let filtering = r
            .textures
            .iter()
            .find(|t| t.name == smp.name)
            .is_some_and(|t| t.sample_type == SampleType::Float && !t.multisampled);
        let kind = if smp.comparison {
            "Comparison"
        } else if filtering {
            "Filtering"
        } else {
            "NonFiltering"
        };
        let base = resource_ident(&smp.name);
        let upper = base.trim_start_matches("r#").to_uppercase();
        let _ = writeln!(
            out,
            "/// The binding of `{}`'s sampler in group {}.",
            smp.name, smp.set
        );
        let _ = writeln!(
            out,
            "pub const {upper}_SAMPLER_BINDING: u32 = {};",
            smp.binding
        );
        let arg = format!("{}_sampler", base.trim_start_matches("r#"));
        list.push(Binding {
            set: smp.set,
            binding: smp.binding,
            entry: format!(
                "wgpu::BindGroupLayoutEntry {{ binding: {}, visibility: {}, ty: wgpu::BindingType::Sampler(wgpu::SamplerBindingType::{kind}), count: None }}",
                smp.binding,
                resources::visibility(&smp.stages)
            ),
            resource: format!("wgpu::BindingResource::Sampler({arg})"),
            arg,
            arg_ty: "&wgpu::Sampler",
        });
    }
    list.extend(resources::bindings(out, r));
    list.sort_by_key(|b| (b.set, b.binding));
    list
}

/// The wgpu objects of group 0 and the pipeline's stages built from the generated items
/// alone: `BIND_GROUP_LAYOUT_ENTRIES`, `bind_group_layout`, `pipeline_layout`, `bind_group`
/// (one argument per resource, in binding order, named after the GLSL names), and
/// `vertex_state` and `fragment_state`, or `WORKGROUP_SIZE` and `compute_pipeline`, for the
/// stages the program has.
fn write_bindings(
    out: &mut String,
    program: &str,
    c: &Compiled,
    r: &Reflection,
    bindings: &[Binding],
) {
    // Set 0's items keep the plain names; another set N's are `bind_group_N...`.
    let mut sets: Vec<u32> = bindings.iter().map(|b| b.set).collect();
    sets.push(0);
    sets.sort_unstable();
    sets.dedup();
    for &set in &sets {
        let (entries_name, layout_fn, group_fn) = if set == 0 {
            (
                "BIND_GROUP_LAYOUT_ENTRIES".to_string(),
                "bind_group_layout".to_string(),
                "bind_group".to_string(),
            )
        } else {
            (
                format!("BIND_GROUP_{set}_LAYOUT_ENTRIES"),
                format!("bind_group_{set}_layout"),
                format!("bind_group_{set}"),
            )
        };
        let list: Vec<&Binding> = bindings.iter().filter(|b| b.set == set).collect();
        let _ = writeln!(
            out,
            "/// The program's bind group {set} (descriptor set {set}), in binding order."
        );
        let _ = writeln!(
            out,
            "pub const {entries_name}: [wgpu::BindGroupLayoutEntry; {}] = [{}];",
            list.len(),
            list.iter()
                .map(|b| b.entry.as_str())
                .collect::<Vec<_>>()
                .join(", ")
        );
        let _ = writeln!(
            out,
            "/// Group {set}'s layout ([`{entries_name}`]).\n#[must_use]\npub fn {layout_fn}(device: &wgpu::Device) -> wgpu::BindGroupLayout {{ device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {{ label: Some(\"{program} group {set}\"), entries: &{entries_name} }}) }}"
        );
        let params: Vec<String> = list
            .iter()
            .map(|b| format!("{}: {}", b.arg, b.arg_ty))
            .collect();
        let entries: Vec<String> = list
            .iter()
            .map(|b| {
                format!(
                    "wgpu::BindGroupEntry {{ binding: {}, resource: {} }}",
                    b.binding, b.resource
                )
            })
            .collect();
        let docs: Vec<String> = list
            .iter()
            .map(|b| format!("`{}` at {}", b.arg.trim_start_matches("r#"), b.binding))
            .collect();
        let comma = if params.is_empty() { "" } else { ", " };
        let _ = writeln!(
            out,
            "/// Group {set}'s bind group (`layout` from [`{layout_fn}`]), each resource at its binding: {}.\n#[must_use]\n#[allow(clippy::too_many_arguments)]\npub fn {group_fn}(device: &wgpu::Device, layout: &wgpu::BindGroupLayout{comma}{}) -> wgpu::BindGroup {{ device.create_bind_group(&wgpu::BindGroupDescriptor {{ label: Some(\"{program} group {set}\"), layout, entries: &[{}] }}) }}",
            if docs.is_empty() { "none".to_string() } else { docs.join(", ") },
            params.join(", "),
            entries.join(", ")
        );
    }
    let (immediates, immediates_doc) = match &r.push_constants {
        Some(p) => (
            format!("{}::SIZE", camel_case(&p.name)),
            format!(
                ", and [`{}::SIZE`] bytes of immediate data for the push constants",
                camel_case(&p.name)
            ),
        ),
        None => ("0".to_string(), String::new()),
    };
    // One layout argument per set the program uses; a set between them it leaves empty.
    let last = sets.last().copied().unwrap_or(0);
    let params: String = sets
        .iter()
        .filter(|&&s| s != 0)
        .map(|s| format!(", layout_{s}: &wgpu::BindGroupLayout"))
        .collect();
    let layouts: Vec<String> = (0..=last)
        .map(|s| match s {
            0 => "Some(layout)".to_string(),
            s if sets.contains(&s) => format!("Some(layout_{s})"),
            _ => "None".to_string(),
        })
        .collect();
    let sets_doc = if sets.len() > 1 {
        format!(
            ", and `layout_N` (from `bind_group_N_layout`) as group N for the program's other sets ({})",
            sets[1..]
                .iter()
                .map(u32::to_string)
                .collect::<Vec<_>>()
                .join(", ")
        )
    } else {
        String::new()
    };
    let _ = writeln!(
        out,
        "/// A pipeline layout with `layout` (from [`bind_group_layout`]) as group 0{sets_doc}{immediates_doc}.\n#[must_use]\npub fn pipeline_layout(device: &wgpu::Device, layout: &wgpu::BindGroupLayout{params}) -> wgpu::PipelineLayout {{ device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {{ label: Some(\"{program}\"), bind_group_layouts: &[{}], immediate_size: {immediates} }}) }}",
        layouts.join(", ")
    );
    let has = |stage| c.stages.iter().any(|s| s.stage() == stage);
    if has(glint_core::Stage::Vertex) {
        if r.vertex_inputs.is_empty() {
            let _ = writeln!(out, "/// The vertex stage of a render pipeline: `module` holds [`VERTEX_WGSL`] or [`VERTEX_SPIRV`]; the program takes no vertex buffer.\n#[must_use]\npub fn vertex_state(module: &wgpu::ShaderModule) -> wgpu::VertexState<'_> {{ wgpu::VertexState {{ module, entry_point: Some(VERTEX_ENTRY), compilation_options: wgpu::PipelineCompilationOptions::default(), buffers: &[] }} }}");
        } else {
            let _ = writeln!(out, "/// The vertex stage of a render pipeline: `module` holds [`VERTEX_WGSL`] or [`VERTEX_SPIRV`], one vertex buffer of [`Vertex`].\n#[must_use]\npub fn vertex_state(module: &wgpu::ShaderModule) -> wgpu::VertexState<'_> {{ wgpu::VertexState {{ module, entry_point: Some(VERTEX_ENTRY), compilation_options: wgpu::PipelineCompilationOptions::default(), buffers: &[Some(VERTEX_BUFFER_LAYOUT)] }} }}");
        }
    }
    if has(glint_core::Stage::Fragment) {
        let _ = writeln!(out, "/// The fragment stage of a render pipeline: `module` holds [`FRAGMENT_WGSL`] or [`FRAGMENT_SPIRV`], writing `targets` (one per fragment output location).\n#[must_use]\npub fn fragment_state<'a>(module: &'a wgpu::ShaderModule, targets: &'a [Option<wgpu::ColorTargetState>]) -> wgpu::FragmentState<'a> {{ wgpu::FragmentState {{ module, entry_point: Some(FRAGMENT_ENTRY), compilation_options: wgpu::PipelineCompilationOptions::default(), targets }} }}");
    }
    if has(glint_core::Stage::Compute) {
        resources::write_compute(out, program, r);
    }
}

/// Formats generated Rust with prettyplease, in-process: the same input gives the same bytes
/// on every machine, whatever toolchain components are installed (no rustfmt is run).
///
/// # Errors
/// The text is not valid Rust (a bug in glint's generator): the parser's message.
pub fn format(source: &str) -> Result<String, String> {
    let file =
        syn::parse_file(source).map_err(|e| format!("generated Rust does not parse: {e}"))?;
    Ok(prettyplease::unparse(&file))
}
