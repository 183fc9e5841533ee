//! MSL through naga's MSL writer, each resource at the binding map's index.

use std::collections::BTreeMap;

use super::{naga_stage, name_from_text, BindingMap, Placed, ResourceKind, Target, TargetOutput};
use crate::Stage;

pub(super) fn write(
    stage: Stage,
    module: &naga::Module,
    info: &naga::valid::ModuleInfo,
    map: &BindingMap,
) -> Result<TargetOutput, String> {
    use naga::back::msl;
    let mut resources = msl::EntryPointResources::default();
    let mut placed = Vec::new();
    let mut next_buffer = 0u8;
    for (var, b, slot) in map.bound(module) {
        let index = u8::try_from(slot.msl_index)
            .map_err(|_| format!("{} needs MSL index {}", slot.name, slot.msl_index))?;
        let mut target = msl::BindTarget::default();
        match slot.kind {
            ResourceKind::UniformBuffer | ResourceKind::ReadOnlyBuffer => {
                target.buffer = Some(index);
                next_buffer = next_buffer.max(index.saturating_add(1));
            }
            ResourceKind::StorageBuffer => {
                target.buffer = Some(index);
                target.mutable = true;
                next_buffer = next_buffer.max(index.saturating_add(1));
            }
            ResourceKind::Texture | ResourceKind::StorageTexture => target.texture = Some(index),
            ResourceKind::Sampler => {
                target.sampler = Some(msl::BindSamplerTarget::Resource(index));
            }
        }
        resources.resources.insert(b, target);
        placed.push(Placed {
            set: b.group,
            binding: b.binding,
            name: var.name.clone().unwrap_or_default(),
            slot: slot.msl(),
        });
    }
    // A runtime-sized array's length comes from a buffer of the bound buffers' sizes, which
    // Metal has no query for: the first buffer index after the program's own.
    resources.sizes_buffer = Some(next_buffer);
    // The push-constant block (naga's immediates): the buffer index after that.
    let immediates = module
        .global_variables
        .iter()
        .find(|(_, v)| v.space == naga::AddressSpace::Immediate);
    if let Some((_, v)) = immediates {
        let index = next_buffer.saturating_add(1);
        resources.immediates_buffer = Some(index);
        placed.push(Placed {
            set: 0,
            binding: Placed::ADDED,
            name: v.name.clone().unwrap_or_default(),
            slot: format!("[[buffer({index})]]"),
        });
    }
    let options = msl::Options {
        lang_version: (1, 2),
        per_entry_point_map: BTreeMap::from([("main".to_string(), resources)]),
        fake_missing_bindings: false,
        ..msl::Options::default()
    };
    let pipeline = msl::PipelineOptions {
        entry_point: Some((naga_stage(stage), "main".into())),
        ..msl::PipelineOptions::default()
    };
    let (text, translation) =
        msl::write_string(module, info, &options, &pipeline).map_err(|e| e.to_string())?;
    let entry_point = match translation.entry_point_names.into_iter().next() {
        Some(Ok(name)) => name,
        Some(Err(e)) => return Err(e.to_string()),
        None => return Err("no entry point was written".into()),
    };
    name_from_text(&mut placed, &text, " ");
    if text.contains("_buffer_sizes") {
        placed.push(Placed {
            set: 0,
            binding: Placed::ADDED,
            name: "_buffer_sizes".into(),
            slot: format!("[[buffer({next_buffer})]]"),
        });
    }
    placed.sort_by_key(|p| (p.binding == Placed::ADDED, p.set, p.binding));
    Ok(TargetOutput {
        target: Target::Msl,
        source: text,
        entry_point,
        resources: placed,
    })
}
