//! WebGPU's limits on a compiled program: a warning (`W1008`) where the program needs more
//! than WebGPU's default limits (a device may allow more, if the app asks for it), and an
//! error (`E1201`) where the WGSL would be invalid on any device.
//!
//! The defaults are those of the WebGPU specification (section "Limits"); every warning names
//! the limit, the program's value and the declaration that goes past it.

use glint_compat::{Diagnostic, Span, Stage};

use crate::model::Compiled;

/// WebGPU's default `maxUniformBufferBindingSize`, bytes.
pub const MAX_UNIFORM_BUFFER_BINDING_SIZE: u32 = 65536;
/// `maxInterStageShaderVariables`: locations between the vertex and fragment stages.
pub const MAX_INTER_STAGE_SHADER_VARIABLES: u32 = 16;
/// `maxVertexAttributes`.
pub const MAX_VERTEX_ATTRIBUTES: u32 = 16;
/// `maxColorAttachments`.
pub const MAX_COLOR_ATTACHMENTS: u32 = 8;
/// `maxSampledTexturesPerShaderStage` and `maxSamplersPerShaderStage`.
pub const MAX_TEXTURES_PER_STAGE: usize = 16;
/// `maxUniformBuffersPerShaderStage`.
pub const MAX_UNIFORM_BUFFERS_PER_STAGE: usize = 12;
/// `maxBindingsPerBindGroup`: binding numbers are below it.
pub const MAX_BINDINGS_PER_BIND_GROUP: u32 = 1000;
/// WGSL's limit on a function's parameters (an entry point takes one per input).
pub const MAX_FUNCTION_PARAMETERS: usize = 255;
/// SPIR-V's universal limit on a struct's members (its specification's section 2.17), which
/// spirv-val and tint enforce for SPIR-V and WGSL alike.
pub const MAX_STRUCT_MEMBERS: usize = 16383;

fn exceeds(
    limit: &str,
    value: impl std::fmt::Display,
    max: impl std::fmt::Display,
    span: Span,
    what: &str,
) -> Diagnostic {
    Diagnostic::warning(
        "W1008",
        format!("{what} exceeds WebGPU's default {limit} ({value}, the default is {max})"),
    )
    .at(span, "past the limit here")
    .note(format!(
        "a WebGPU device that allows more must be asked for it (wgpu::Limits::{}); within the default every device takes it",
        snake(limit)
    ))
}

fn snake(limit: &str) -> String {
    let mut out = String::new();
    for c in limit.chars() {
        if c.is_ascii_uppercase() {
            out.push('_');
            out.push(c.to_ascii_lowercase());
        } else {
            out.push(c);
        }
    }
    out
}

/// The diagnostics of WebGPU's limits for `c`.
pub fn check(c: &Compiled) -> Vec<Diagnostic> {
    let mut out = Vec::new();
    let p = &c.program;
    for b in p.blocks.iter().filter(|b| b.push_constant) {
        out.push(
            Diagnostic::warning(
                "W1008",
                format!("push-constant block '{}' needs a WebGPU feature the default device lacks", b.name),
            )
            .at(b.span, "immediate data")
            .note("wgpu has push constants as immediates: ask the adapter for wgpu::Features::IMMEDIATES and give the pipeline layout an immediate size; browsers' WebGPU has no such feature yet"),
        );
    }
    // The blocks' sizes from the modules (cheap); the reflection only for a block past it.
    let too_big = c.stages.iter().any(|s| {
        s.module.global_variables.iter().any(|(_, v)| {
            v.space == naga::AddressSpace::Uniform
                && s.module.types[v.ty].inner.size(s.module.to_ctx())
                    > MAX_UNIFORM_BUFFER_BINDING_SIZE
        })
    });
    let reflection = too_big.then(|| crate::reflect::reflect(c));
    for b in reflection.iter().flat_map(|r| &r.uniform_blocks) {
        if b.size > MAX_UNIFORM_BUFFER_BINDING_SIZE {
            // The loose uniform that passes the limit, else the block's first.
            let span = if b.default {
                b.members
                    .iter()
                    .find(|m| m.offset + m.size > MAX_UNIFORM_BUFFER_BINDING_SIZE)
                    .and_then(|m| p.uniforms.iter().find(|u| u.name == m.name))
                    .or(p.uniforms.first())
                    .map(|u| u.span)
            } else {
                p.blocks.iter().find(|x| x.name == b.name).map(|x| x.span)
            };
            if let Some(span) = span {
                out.push(exceeds(
                    "maxUniformBufferBindingSize",
                    format!("{} bytes", b.size),
                    format!("{MAX_UNIFORM_BUFFER_BINDING_SIZE} bytes"),
                    span,
                    &format!("uniform block '{}'", b.name),
                ));
            }
        }
    }
    fn past(list: &[glint_compat::Interface], max: u32) -> Option<(&glint_compat::Interface, u32)> {
        let end = |v: &glint_compat::Interface| v.location.saturating_add(v.ty.location_count());
        let first = list.iter().find(|v| end(v) > max)?;
        Some((first, list.iter().map(end).max().unwrap_or(0)))
    }
    if let Some((v, n)) = past(&p.varyings, MAX_INTER_STAGE_SHADER_VARIABLES) {
        out.push(exceeds(
            "maxInterStageShaderVariables",
            format!("{n} locations"),
            MAX_INTER_STAGE_SHADER_VARIABLES,
            v.span,
            &format!("varying '{}'", v.shown),
        ));
    }
    if let Some((v, n)) = past(&p.vertex_inputs, MAX_VERTEX_ATTRIBUTES) {
        out.push(exceeds(
            "maxVertexAttributes",
            format!("{n} locations"),
            MAX_VERTEX_ATTRIBUTES,
            v.span,
            &format!("vertex input '{}'", v.shown),
        ));
    }
    if let Some((v, n)) = past(&p.fragment_outputs, MAX_COLOR_ATTACHMENTS) {
        out.push(exceeds(
            "maxColorAttachments",
            format!("{n} outputs"),
            MAX_COLOR_ATTACHMENTS,
            v.span,
            &format!("fragment output '{}'", v.shown),
        ));
    }
    for stage in [Stage::Vertex, Stage::Fragment, Stage::Compute] {
        let samplers: Vec<_> = p
            .samplers
            .iter()
            .filter(|s| s.stages.contains(&stage))
            .collect();
        if let Some(s) = samplers.get(MAX_TEXTURES_PER_STAGE) {
            out.push(exceeds(
                "maxSampledTexturesPerShaderStage",
                format!("{} in the {stage} stage", samplers.len()),
                MAX_TEXTURES_PER_STAGE,
                s.span,
                &format!("sampler '{}'", s.name),
            ));
            out.push(exceeds(
                "maxSamplersPerShaderStage",
                format!("{} in the {stage} stage", samplers.len()),
                MAX_TEXTURES_PER_STAGE,
                s.span,
                &format!("sampler '{}'", s.name),
            ));
        }
        let blocks: Vec<Span> = p
            .uniforms
            .iter()
            .filter(|u| u.stages.contains(&stage))
            .take(1)
            .map(|u| u.span)
            .chain(
                p.blocks
                    .iter()
                    .filter(|b| !b.buffer && b.stages.contains(&stage))
                    .map(|b| b.span),
            )
            .collect();
        if let Some(span) = blocks.get(MAX_UNIFORM_BUFFERS_PER_STAGE) {
            out.push(exceeds(
                "maxUniformBuffersPerShaderStage",
                format!("{} in the {stage} stage", blocks.len()),
                MAX_UNIFORM_BUFFERS_PER_STAGE,
                *span,
                "uniform block",
            ));
        }
    }
    let bindings = p
        .samplers
        .iter()
        .map(|s| {
            (
                s.texture_binding.max(s.sampler_binding),
                s.span,
                s.name.as_str(),
            )
        })
        .chain(
            p.blocks
                .iter()
                .map(|b| (b.binding, b.span, b.name.as_str())),
        );
    if let Some((b, span, name)) = bindings
        .filter(|b| b.0 >= MAX_BINDINGS_PER_BIND_GROUP)
        .min_by_key(|b| b.0)
    {
        out.push(exceeds(
            "maxBindingsPerBindGroup",
            format!("binding {b}"),
            format!("bindings below {MAX_BINDINGS_PER_BIND_GROUP}"),
            span,
            &format!("'{name}'"),
        ));
    }
    // Every vertex input needs a wgpu vertex format (the front end refuses the types that
    // have none; should one get through, it is an error here, not a guess in the reflection).
    for i in &p.vertex_inputs {
        if crate::reflect::vertex_format(&i.ty).is_none() {
            out.push(
                Diagnostic::error(
                    "E1202",
                    format!(
                        "vertex input '{}' of type {} has no wgpu vertex format",
                        i.shown, i.ty
                    ),
                )
                .at(i.span, "no vertex format")
                .note("vertex inputs are float, int or uint scalars, vectors and matrices"),
            );
        }
    }
    // Invalid WGSL on any device: an entry point takes one parameter per input.
    for s in &c.stages {
        for ep in &s.module.entry_points {
            let n = ep.function.arguments.len();
            if n <= MAX_FUNCTION_PARAMETERS {
                continue;
            }
            let inputs = match s.stage() {
                Stage::Vertex => &p.vertex_inputs,
                _ => &p.varyings,
            };
            let span = inputs
                .get(MAX_FUNCTION_PARAMETERS)
                .or(inputs.last())
                .map_or(Span::new(s.lowered.file, 0, 0), |v| v.span);
            out.push(
                Diagnostic::error(
                    "E1201",
                    format!(
                        "the {} stage takes {n} inputs; a WGSL entry point takes at most {MAX_FUNCTION_PARAMETERS} parameters",
                        s.stage()
                    ),
                )
                .at(span, "one too many from here")
                .note("pack the values into vectors (four floats to a vec4) or arrays"),
            );
        }
    }
    // Invalid SPIR-V and WGSL on any device: a struct of more members than SPIR-V allows
    // (the loose uniforms' block above all, with glint's std140 padding among them).
    let mut reported: Vec<&str> = Vec::new();
    for s in &c.stages {
        for (_, ty) in s.module.types.iter() {
            let naga::TypeInner::Struct { members, .. } = &ty.inner else {
                continue;
            };
            let name = ty.name.as_deref().unwrap_or("");
            if members.len() <= MAX_STRUCT_MEMBERS || reported.contains(&name) {
                continue;
            }
            reported.push(name);
            // The first of the user's members past the limit, else the block's declaration.
            let first_past = members[MAX_STRUCT_MEMBERS..]
                .iter()
                .filter_map(|m| m.name.as_deref())
                .find(|n| !glint_compat::is_std140_padding(n));
            let span = first_past
                .and_then(|n| p.uniforms.iter().find(|u| u.name == n).map(|u| u.span))
                .or_else(|| p.blocks.iter().find(|b| b.name == name).map(|b| b.span))
                .or_else(|| p.uniforms.first().map(|u| u.span))
                .unwrap_or(Span::new(s.lowered.file, 0, 0));
            let what = if name == p.uniform_block_name {
                format!("the loose uniforms' block holds {} members", members.len())
            } else {
                format!("'{name}' has {} members", members.len())
            };
            out.push(
                Diagnostic::error(
                    "E1202",
                    format!(
                        "{what} (glint's std140 padding counted); a SPIR-V or WGSL struct holds at most {MAX_STRUCT_MEMBERS}"
                    ),
                )
                .at(span, "past the limit from here")
                .note("group the values into arrays, vectors or uniform blocks of their own"),
            );
        }
    }
    out
}
