//! The languages glint writes besides SPIR-V and WGSL (GLSL ES 300 for WebGL2, GLSL 330 core,
//! MSL, HLSL), naga's back ends driven with one binding map that glint chooses for the whole
//! program, and where each resource ends up in each language.
//!
//! The binding map (`docs/targets.md`): glint numbers a program's resources by descriptor set
//! and binding once; each target then counts every kind of resource from 0 in that order. In
//! MSL (one argument table a kind, whatever the set) the uniform and storage buffers are
//! `[[buffer(i)]]`, the textures `[[texture(i)]]` and the samplers `[[sampler(i)]]`; in HLSL
//! (shader model 5.1, the set's register space) the uniform buffers are `register(b i)`, the
//! textures and read-only buffers `t i`, the samplers `s i`, writable buffers `u i`, each
//! counted from 0 in its space. The GLSL outputs have no binding numbers (neither ES 300 nor 330 has
//! `layout(binding)`): the app binds by name, and the same counts are the suggested texture
//! units and uniform block binding points.
//!
//! Clip space: the GLSL outputs keep GL's [-w, w] depth (glint lowers their vertex stage
//! without the depth remap), MSL and HLSL get the [0, w] of Metal and Direct3D, like SPIR-V
//! and WGSL. y is up in clip space in every target; none flips it.
//!
//! `glsl.rs`, `msl.rs` and `hlsl.rs` drive each back end; this module holds the targets, the
//! binding map and the text helpers they share.

use std::collections::BTreeMap;

use crate::Stage;

mod glsl;
mod hlsl;
mod msl;

/// An output language.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Target {
    Spirv,
    Wgsl,
    /// GLSL ES 3.00, as WebGL2 takes it.
    GlslEs300,
    /// GLSL 3.30 core.
    Glsl330,
    /// Metal Shading Language 1.2.
    Msl,
    /// HLSL, shader model 5.1.
    Hlsl,
}

impl Target {
    /// Every target, in the order glint writes them.
    pub const ALL: [Target; 6] = [
        Target::Spirv,
        Target::Wgsl,
        Target::GlslEs300,
        Target::Glsl330,
        Target::Msl,
        Target::Hlsl,
    ];

    /// What `--target` calls it.
    pub fn name(self) -> &'static str {
        match self {
            Target::Spirv => "spirv",
            Target::Wgsl => "wgsl",
            Target::GlslEs300 => "glsl-es300",
            Target::Glsl330 => "glsl330",
            Target::Msl => "msl",
            Target::Hlsl => "hlsl",
        }
    }

    pub fn from_name(name: &str) -> Option<Target> {
        Target::ALL.into_iter().find(|t| t.name() == name)
    }

    /// Parses a comma-separated list (`spirv,wgsl,msl`): the targets in glint's order, each
    /// once.
    ///
    /// # Errors
    /// The first name that is not a target, with the list of names.
    pub fn parse_list(list: &str) -> Result<Vec<Target>, String> {
        let mut out = Vec::new();
        for name in list.split(',').map(str::trim) {
            let t = Target::from_name(name).ok_or_else(|| {
                format!(
                    "unknown target '{name}': write one or more of {}, separated by commas",
                    Target::ALL.map(Target::name).join(", ")
                )
            })?;
            if !out.contains(&t) {
                out.push(t);
            }
        }
        out.sort();
        Ok(out)
    }

    /// What follows the stage's extension in an output file's name (`lecture.vert.` +
    /// this).
    pub fn extension(self) -> &'static str {
        match self {
            Target::Spirv => "spv",
            Target::Wgsl => "wgsl",
            Target::GlslEs300 => "es300.glsl",
            Target::Glsl330 => "330.glsl",
            Target::Msl => "metal",
            Target::Hlsl => "hlsl",
        }
    }

    /// The language's own name (`GLSL ES 3.00`, `MSL`).
    pub fn language(self) -> &'static str {
        match self {
            Target::Spirv => "SPIR-V",
            Target::Wgsl => "WGSL",
            Target::GlslEs300 => "GLSL ES 3.00",
            Target::Glsl330 => "GLSL 3.30",
            Target::Msl => "MSL",
            Target::Hlsl => "HLSL",
        }
    }

    /// The upper-case word glint-build's constants use (`VERTEX_MSL`).
    pub fn constant_suffix(self) -> &'static str {
        match self {
            Target::Spirv => "SPIRV",
            Target::Wgsl => "WGSL",
            Target::GlslEs300 => "GLSL_ES300",
            Target::Glsl330 => "GLSL330",
            Target::Msl => "MSL",
            Target::Hlsl => "HLSL",
        }
    }

    /// Whether the output is GLSL (GL's clip space, resources bound by name).
    pub fn is_glsl(self) -> bool {
        matches!(self, Target::GlslEs300 | Target::Glsl330)
    }

    /// The targets written unless the user names others.
    pub const DEFAULT: [Target; 2] = [Target::Spirv, Target::Wgsl];
}

impl std::fmt::Display for Target {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// What a resource is, as the targets count them.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum ResourceKind {
    UniformBuffer,
    /// A storage buffer the stages only read.
    ReadOnlyBuffer,
    StorageBuffer,
    Texture,
    /// A storage image (`image2D`): HLSL's `RWTexture`, a `u` register.
    StorageTexture,
    Sampler,
}

impl ResourceKind {
    pub fn name(self) -> &'static str {
        match self {
            ResourceKind::UniformBuffer => "uniform-buffer",
            ResourceKind::ReadOnlyBuffer => "read-only-storage-buffer",
            ResourceKind::StorageBuffer => "storage-buffer",
            ResourceKind::Texture => "texture",
            ResourceKind::StorageTexture => "storage-texture",
            ResourceKind::Sampler => "sampler",
        }
    }

    /// The MSL argument table it is in: `buffer`, `texture` or `sampler`.
    pub fn msl_table(self) -> &'static str {
        match self {
            ResourceKind::UniformBuffer
            | ResourceKind::ReadOnlyBuffer
            | ResourceKind::StorageBuffer => "buffer",
            ResourceKind::Texture | ResourceKind::StorageTexture => "texture",
            ResourceKind::Sampler => "sampler",
        }
    }

    /// Its HLSL register class: `b`, `t`, `u` or `s`.
    pub fn hlsl_class(self) -> char {
        match self {
            ResourceKind::UniformBuffer => 'b',
            ResourceKind::ReadOnlyBuffer | ResourceKind::Texture => 't',
            ResourceKind::StorageBuffer | ResourceKind::StorageTexture => 'u',
            ResourceKind::Sampler => 's',
        }
    }
}

/// One resource of the program and its slot in each language (the binding map).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Slot {
    /// glint's descriptor set and binding, as SPIR-V and WGSL have them.
    pub set: u32,
    pub binding: u32,
    pub kind: ResourceKind,
    /// The resource's name in the naga module (glint's name for it).
    pub name: String,
    /// Its index among the resources of its MSL argument table (`buffer`, `texture`,
    /// `sampler`).
    pub msl_index: u32,
    /// Its HLSL register number in its set's space, in its kind's class
    /// ([`ResourceKind::hlsl_class`]).
    pub hlsl_register: u32,
}

impl Slot {
    /// `[[buffer(0)]]`, `[[texture(1)]]`, `[[sampler(1)]]`.
    pub fn msl(&self) -> String {
        format!("[[{}({})]]", self.kind.msl_table(), self.msl_index)
    }

    /// `register(b0)` (space 0, which naga leaves unwritten), `register(t1, space2)`.
    pub fn hlsl(&self) -> String {
        match self.set {
            0 => format!("register({}{})", self.kind.hlsl_class(), self.hlsl_register),
            set => format!(
                "register({}{}, space{set})",
                self.kind.hlsl_class(),
                self.hlsl_register
            ),
        }
    }
}

/// The program's binding map: every resource of every stage, by binding.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct BindingMap {
    pub slots: Vec<Slot>,
}

impl BindingMap {
    /// The map for resources of `modules` (a program's stages: a set and binding mean the
    /// same resource in each).
    pub fn of<'a>(modules: impl IntoIterator<Item = &'a naga::Module>) -> BindingMap {
        let mut by_binding: BTreeMap<(u32, u32), (ResourceKind, String)> = BTreeMap::new();
        for module in modules {
            for (_, var) in module.global_variables.iter() {
                let (Some(binding), Some(kind)) = (var.binding, resource_kind(module, var)) else {
                    continue;
                };
                by_binding
                    .entry((binding.group, binding.binding))
                    .or_insert_with(|| (kind, var.name.clone().unwrap_or_default()));
            }
        }
        // Each MSL table counts from 0 in set and binding order, and each HLSL register class
        // from 0 in each set's space.
        let mut msl: BTreeMap<&str, u32> = BTreeMap::new();
        let mut hlsl: BTreeMap<(u32, char), u32> = BTreeMap::new();
        let next = |n: &mut u32| {
            let i = *n;
            *n += 1;
            i
        };
        let slots = by_binding
            .into_iter()
            .map(|((set, binding), (kind, name))| Slot {
                set,
                binding,
                kind,
                name,
                msl_index: next(msl.entry(kind.msl_table()).or_insert(0)),
                hlsl_register: next(hlsl.entry((set, kind.hlsl_class())).or_insert(0)),
            })
            .collect();
        BindingMap { slots }
    }

    pub fn get(&self, set: u32, binding: u32) -> Option<&Slot> {
        self.slots
            .iter()
            .find(|s| s.set == set && s.binding == binding)
    }

    /// The global variables of `module` that the map places: each with its binding and slot.
    pub(crate) fn bound<'m>(
        &'m self,
        module: &'m naga::Module,
    ) -> impl Iterator<Item = (&'m naga::GlobalVariable, naga::ResourceBinding, &'m Slot)> {
        module.global_variables.iter().filter_map(|(_, var)| {
            let b = var.binding?;
            Some((var, b, self.get(b.group, b.binding)?))
        })
    }
}

fn resource_kind(module: &naga::Module, var: &naga::GlobalVariable) -> Option<ResourceKind> {
    match var.space {
        naga::AddressSpace::Uniform => Some(ResourceKind::UniformBuffer),
        naga::AddressSpace::Storage { access } => {
            Some(if access.contains(naga::StorageAccess::STORE) {
                ResourceKind::StorageBuffer
            } else {
                ResourceKind::ReadOnlyBuffer
            })
        }
        naga::AddressSpace::Handle => match module.types[var.ty].inner {
            naga::TypeInner::Image {
                class: naga::ImageClass::Storage { .. },
                ..
            } => Some(ResourceKind::StorageTexture),
            naga::TypeInner::Image { .. } => Some(ResourceKind::Texture),
            naga::TypeInner::Sampler { .. } => Some(ResourceKind::Sampler),
            _ => None,
        },
        _ => None,
    }
}

fn binding_or_null<S: serde::Serializer>(b: &u32, s: S) -> Result<S::Ok, S::Error> {
    if *b == Placed::ADDED {
        s.serialize_none()
    } else {
        s.serialize_u32(*b)
    }
}

impl Placed {
    /// The binding of what a target adds beside the program's resources.
    pub const ADDED: u32 = u32::MAX;
}

/// Where one resource of a stage is in one target's output.
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize)]
pub struct Placed {
    /// The program's descriptor set (0 for what the target adds).
    pub set: u32,
    /// The program's binding, or [`Placed::ADDED`] for what the target adds: MSL's buffer of
    /// runtime-sized arrays' sizes, the push-constant block (`null` in JSON).
    #[serde(serialize_with = "binding_or_null")]
    pub binding: u32,
    /// The name an app looks it up by: the GLSL uniform block or sampler uniform, or the MSL
    /// or HLSL parameter/global.
    pub name: String,
    /// `[[texture(0)]]`, `register(t0, space0)`, or for GLSL what binds it (`uniform block`,
    /// `sampler uniform`, the texture and its sampler both being one GLSL sampler).
    pub slot: String,
}

/// One stage in one target.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct TargetOutput {
    pub target: Target,
    pub source: String,
    /// The entry point's name in the output (`main_` in MSL, where `main` is reserved).
    pub entry_point: String,
    pub resources: Vec<Placed>,
}

/// Why a target could not express a stage.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct TargetError {
    pub target: Target,
    pub message: String,
    /// GLSL words whose first use in the stage's source is where to point (the built-in or
    /// function the target lacks, or the user's resource the target cannot place); empty
    /// when no word says it.
    pub words: Vec<std::borrow::Cow<'static, str>>,
}

/// Writes one stage's validated module in `target` (GLSL, MSL or HLSL; SPIR-V and WGSL are
/// written by the compile itself). For GLSL the module must be the one lowered for GL's clip
/// space.
///
/// # Errors
/// What the back end said when the target cannot express the module, or a panic inside it.
pub fn write(
    target: Target,
    stage: Stage,
    module: &naga::Module,
    info: &naga::valid::ModuleInfo,
    map: &BindingMap,
) -> Result<TargetOutput, TargetError> {
    let fail = |message: String| TargetError {
        target,
        message,
        words: Vec::new(),
    };
    let (module, info) = without_overrides(module, info).map_err(fail)?;
    let (module, info) = (&*module, &*info);
    let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| match target {
        Target::GlslEs300 | Target::Glsl330 => glsl::write(target, stage, module, info),
        Target::Msl => msl::write(stage, module, info, map).map_err(fail),
        Target::Hlsl => hlsl::write(stage, module, info, map).map_err(fail),
        Target::Spirv | Target::Wgsl => Err(fail("written by the compile itself".to_string())),
    }));
    match result {
        Ok(Ok(out)) => Ok(out),
        Ok(Err(e)) => Err(e),
        Err(p) => Err(fail(format!(
            "naga's {target} writer panicked: {}",
            crate::errors::panic_message(&*p)
        ))),
    }
}

/// Each resource's name as the back end wrote it (naga's namer may have changed glint's):
/// the identifier before `sep` and its slot's first occurrence.
fn name_from_text(placed: &mut [Placed], text: &str, sep: &str) {
    for p in placed {
        let needle = format!("{sep}{}", p.slot);
        let Some(i) = text.find(&needle) else {
            continue;
        };
        let before = &text[..i];
        let start = before
            .rfind(|c: char| !crate::words::is_ident(c))
            .map_or(0, |j| j + 1);
        if start < before.len() {
            p.name = before[start..].to_string();
        }
    }
}

/// naga's name for a stage.
pub(crate) fn naga_stage(stage: Stage) -> naga::ShaderStage {
    match stage {
        Stage::Vertex => naga::ShaderStage::Vertex,
        Stage::Fragment => naga::ShaderStage::Fragment,
        Stage::Compute => naga::ShaderStage::Compute,
    }
}

/// `module` with its specialization constants (`layout(constant_id = N) const`, naga's
/// overrides) replaced by their defaults, for the writers that take no overrides (SPIR-V,
/// GLSL, MSL, HLSL: naga writes none of them as specialization constants); WGSL keeps them
/// as `override` declarations, which a WebGPU pipeline sets. Borrowed where there are none.
///
/// # Errors
/// naga's message where a default cannot be evaluated.
pub(crate) fn without_overrides<'a>(
    module: &'a naga::Module,
    info: &'a naga::valid::ModuleInfo,
) -> Result<
    (
        std::borrow::Cow<'a, naga::Module>,
        std::borrow::Cow<'a, naga::valid::ModuleInfo>,
    ),
    String,
> {
    if module.overrides.is_empty() {
        return Ok((
            std::borrow::Cow::Borrowed(module),
            std::borrow::Cow::Borrowed(info),
        ));
    }
    naga::back::pipeline_constants::process_overrides(
        module,
        info,
        None,
        &naga::back::PipelineConstants::default(),
    )
    .map_err(|e| e.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn target_lists_parse_in_glint_order() {
        assert_eq!(
            Target::parse_list("msl,spirv,msl").unwrap(),
            vec![Target::Spirv, Target::Msl]
        );
        let e = Target::parse_list("spirv,metal").unwrap_err();
        assert!(e.starts_with("unknown target 'metal'"), "{e}");
        assert!(e.contains("glsl-es300"), "{e}");
    }

    #[test]
    fn words_are_replaced_whole() {
        assert_eq!(
            crate::words::replace("a _g_fs _g_fsx x_g_fs _g_fs;", "_g_fs", "u"),
            "a u _g_fsx x_g_fs u;"
        );
        assert!(!crate::words::contains("uTexture", "uTex"));
    }
}
