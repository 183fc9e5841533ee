//! HLSL (shader model 5.1) through naga's HLSL writer, each resource at the binding map's
//! register, samplers moved out of naga's sampler heap.

use std::fmt::Write as _;

use super::{naga_stage, name_from_text, BindingMap, Placed, ResourceKind, Target, TargetOutput};
use crate::Stage;

pub(super) fn write(
    stage: Stage,
    module: &naga::Module,
    info: &naga::valid::ModuleInfo,
    map: &BindingMap,
) -> Result<TargetOutput, String> {
    use naga::back::hlsl;
    let mut binding_map = hlsl::BindingMap::new();
    let mut placed = Vec::new();
    let mut next_cbuffer = 0u32;
    let mut sampler_groups = std::collections::BTreeSet::new();
    for (var, b, slot) in map.bound(module) {
        if slot.kind == ResourceKind::UniformBuffer && b.group == 0 {
            next_cbuffer = next_cbuffer.max(slot.hlsl_register + 1);
        }
        // naga reaches samplers through a heap and an index buffer (how wgpu's Direct3D 12
        // back end binds them); the index it uses is the binding, which the rewrite below
        // turns into the sampler's own register.
        let register = if slot.kind == ResourceKind::Sampler {
            sampler_groups.insert(b.group);
            b.binding
        } else {
            slot.hlsl_register
        };
        let space = u8::try_from(b.group)
            .ok()
            .filter(|&s| s < u8::MAX)
            .ok_or_else(|| {
                format!(
                    "{} is in descriptor set {}, past HLSL's register spaces",
                    slot.name, b.group
                )
            })?;
        binding_map.insert(
            b,
            hlsl::BindTarget {
                space,
                register,
                ..hlsl::BindTarget::default()
            },
        );
        placed.push(Placed {
            set: b.group,
            binding: b.binding,
            name: var.name.clone().unwrap_or_default(),
            slot: slot.hlsl(),
        });
    }
    // Where naga's sampler index buffers (one a set) would be; the rewrite removes them.
    let sampler_buffer_binding_map: hlsl::SamplerIndexBufferBindingMap = sampler_groups
        .iter()
        .map(|&group| {
            let target = hlsl::BindTarget {
                space: u8::MAX,
                register: group,
                ..hlsl::BindTarget::default()
            };
            (hlsl::SamplerIndexBufferKey { group }, target)
        })
        .collect();
    // The push-constant block (naga's immediates) is a constant buffer of its own, in the
    // first `b` register after the uniform blocks'.
    let immediates = module
        .global_variables
        .iter()
        .find(|(_, v)| v.space == naga::AddressSpace::Immediate);
    if let Some((_, v)) = immediates {
        placed.push(Placed {
            set: 0,
            binding: Placed::ADDED,
            name: v.name.clone().unwrap_or_default(),
            slot: format!("register(b{next_cbuffer})"),
        });
    }
    let options = hlsl::Options {
        shader_model: hlsl::ShaderModel::V5_1,
        binding_map,
        sampler_buffer_binding_map,
        immediates_target: immediates.map(|_| hlsl::BindTarget {
            space: 0,
            register: next_cbuffer,
            ..hlsl::BindTarget::default()
        }),
        fake_missing_bindings: false,
        ..hlsl::Options::default()
    };
    let pipeline = hlsl::PipelineOptions {
        entry_point: Some((naga_stage(stage), "main".into())),
    };
    let mut text = String::new();
    let reflection = hlsl::Writer::new(&mut text, &options, &pipeline)
        .write(module, info, None)
        .map_err(|e| e.to_string())?;
    let entry_point = match reflection.entry_point_names.into_iter().next() {
        Some(Ok(name)) => name,
        Some(Err(e)) => return Err(e.to_string()),
        None => return Err("no entry point was written".into()),
    };
    let text = hlsl_direct_samplers(&text, map)?;
    name_from_text(&mut placed, &text, " : ");
    placed.sort_by_key(|p| (p.binding == Placed::ADDED, p.set, p.binding));
    Ok(TargetOutput {
        target: Target::Hlsl,
        source: text,
        entry_point,
        resources: placed,
    })
}

/// Rewrites naga's sampler-heap lookups
/// (`static const SamplerState s = nagaSamplerHeap[nagaGroup0SamplerIndexArray[2]];`: set 0,
/// binding 2) into samplers at registers of their own (`SamplerState s : register(s0);`),
/// which Direct3D 11 and 12 apps bind directly, and drops the heaps and index buffers when
/// nothing else reads them.
fn hlsl_direct_samplers(text: &str, map: &BindingMap) -> Result<String, String> {
    const HEAPS: [(&str, &str); 2] = [
        ("SamplerState", "nagaSamplerHeap"),
        ("SamplerComparisonState", "nagaComparisonSamplerHeap"),
    ];
    let mut out = String::with_capacity(text.len());
    for line in text.lines() {
        let mut rewritten = None;
        for (ty, heap) in HEAPS {
            let Some(rest) = line
                .strip_prefix("static const ")
                .and_then(|r| r.strip_prefix(ty))
                .and_then(|r| r.strip_prefix(' '))
            else {
                continue;
            };
            let Some((name, lookup)) = rest.split_once(" = ") else {
                continue;
            };
            let Some((group, index)) = lookup
                .strip_prefix(heap)
                .and_then(|r| r.strip_prefix("[nagaGroup"))
                .and_then(|r| r.strip_suffix("]];"))
                .and_then(|r| r.split_once("SamplerIndexArray["))
            else {
                continue;
            };
            let unexpected = || format!("unexpected sampler lookup in naga's HLSL: {line}");
            let set: u32 = group.parse().map_err(|_| unexpected())?;
            let binding: u32 = index.parse().map_err(|_| unexpected())?;
            let slot = map
                .get(set, binding)
                .ok_or_else(|| format!("no sampler at set {set}, binding {binding}"))?;
            rewritten = Some(format!("{ty} {name} : {};", slot.hlsl()));
        }
        match rewritten {
            Some(l) => out.push_str(&l),
            None => out.push_str(line),
        }
        out.push('\n');
    }
    // The heaps and the index buffer are declared on lines of their own: a line holding the
    // only occurrence of one of their names is its declaration, and nothing reads it.
    let mut sets: Vec<u32> = map
        .slots
        .iter()
        .filter(|s| s.kind == ResourceKind::Sampler)
        .map(|s| s.set)
        .collect();
    sets.dedup();
    let unread: Vec<String> = [
        "nagaSamplerHeap".to_string(),
        "nagaComparisonSamplerHeap".into(),
    ]
    .into_iter()
    .chain(
        sets.iter()
            .map(|g| format!("nagaGroup{g}SamplerIndexArray")),
    )
    .filter(|name| crate::words::count(&out, name) == 1)
    .collect();
    let mut kept = String::with_capacity(out.len());
    for line in out.lines() {
        if unread.iter().any(|name| crate::words::contains(line, name)) {
            continue;
        }
        let _ = writeln!(kept, "{line}");
    }
    if !text.ends_with('\n') {
        kept.pop();
    }
    Ok(kept)
}
