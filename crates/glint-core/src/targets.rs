//! The languages glint writes besides SPIR-V and WGSL (GLSL ES 300 for WebGL2, GLSL 330 core,
//! MSL, HLSL), naga's back ends driven with one binding map that glint chooses for the whole
//! program, and where each resource ends up in each language.
//!
//! The binding map (`docs/targets.md`): glint numbers a program's resources by binding (set 0)
//! once; each target then counts every kind of resource from 0 in that order. In MSL the
//! uniform and storage buffers are `[[buffer(i)]]`, the textures `[[texture(i)]]` and the
//! samplers `[[sampler(i)]]`; in HLSL (shader model 5.1, space 0) the uniform buffers are
//! `register(b i)`, the textures and read-only buffers `t i`, the samplers `s i`, writable
//! buffers `u i`. The GLSL outputs have no binding numbers (neither ES 300 nor 330 has
//! `layout(binding)`): the app binds by name, and the same counts are the suggested texture
//! units and uniform block binding points.
//!
//! Clip space: the GLSL outputs keep GL's [-w, w] depth (glint lowers their vertex stage
//! without the depth remap), MSL and HLSL get the [0, w] of Metal and Direct3D, like SPIR-V
//! and WGSL. y is up in clip space in every target; none flips it.

use std::collections::BTreeMap;
use std::fmt::Write as _;

use crate::Stage;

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
    Sampler,
}

impl ResourceKind {
    pub fn name(self) -> &'static str {
        match self {
            ResourceKind::UniformBuffer => "uniform-buffer",
            ResourceKind::ReadOnlyBuffer => "read-only-storage-buffer",
            ResourceKind::StorageBuffer => "storage-buffer",
            ResourceKind::Texture => "texture",
            ResourceKind::Sampler => "sampler",
        }
    }
}

/// One resource of the program and its slot in each language (the binding map).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Slot {
    /// glint's binding (set 0), as SPIR-V and WGSL have it.
    pub binding: u32,
    pub kind: ResourceKind,
    /// The resource's name in the naga module (glint's name for it).
    pub name: String,
    /// Its index among the resources of its MSL argument table (`buffer`, `texture`,
    /// `sampler`).
    pub msl_index: u32,
    /// Its HLSL register class and number (space 0).
    pub hlsl_class: char,
    pub hlsl_register: u32,
}

impl Slot {
    /// `[[buffer(0)]]`, `[[texture(1)]]`, `[[sampler(1)]]`.
    pub fn msl(&self) -> String {
        let table = match self.kind {
            ResourceKind::UniformBuffer
            | ResourceKind::ReadOnlyBuffer
            | ResourceKind::StorageBuffer => "buffer",
            ResourceKind::Texture => "texture",
            ResourceKind::Sampler => "sampler",
        };
        format!("[[{table}({})]]", self.msl_index)
    }

    /// `register(b0)` (space 0, which naga leaves unwritten).
    pub fn hlsl(&self) -> String {
        format!("register({}{})", self.hlsl_class, self.hlsl_register)
    }
}

/// The program's binding map: every resource of every stage, by binding.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct BindingMap {
    pub slots: Vec<Slot>,
}

impl BindingMap {
    /// The map for resources of `modules` (a program's stages: a binding means the same
    /// resource in each).
    pub fn of<'a>(modules: impl IntoIterator<Item = &'a naga::Module>) -> BindingMap {
        let mut by_binding: BTreeMap<u32, (ResourceKind, String)> = BTreeMap::new();
        for module in modules {
            for (_, var) in module.global_variables.iter() {
                let (Some(binding), Some(kind)) = (var.binding, resource_kind(module, var)) else {
                    continue;
                };
                by_binding
                    .entry(binding.binding)
                    .or_insert_with(|| (kind, var.name.clone().unwrap_or_default()));
            }
        }
        let mut msl = [0u32; 3];
        let mut hlsl: BTreeMap<char, u32> = BTreeMap::new();
        let slots = by_binding
            .into_iter()
            .map(|(binding, (kind, name))| {
                let table = match kind {
                    ResourceKind::UniformBuffer
                    | ResourceKind::ReadOnlyBuffer
                    | ResourceKind::StorageBuffer => 0,
                    ResourceKind::Texture => 1,
                    ResourceKind::Sampler => 2,
                };
                let msl_index = msl[table];
                msl[table] += 1;
                let class = match kind {
                    ResourceKind::UniformBuffer => 'b',
                    ResourceKind::ReadOnlyBuffer | ResourceKind::Texture => 't',
                    ResourceKind::StorageBuffer => 'u',
                    ResourceKind::Sampler => 's',
                };
                let n = hlsl.entry(class).or_insert(0);
                let hlsl_register = *n;
                *n += 1;
                Slot {
                    binding,
                    kind,
                    name,
                    msl_index,
                    hlsl_class: class,
                    hlsl_register,
                }
            })
            .collect();
        BindingMap { slots }
    }

    pub fn get(&self, binding: u32) -> Option<&Slot> {
        self.slots.iter().find(|s| s.binding == binding)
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
            naga::TypeInner::Image { .. } => Some(ResourceKind::Texture),
            naga::TypeInner::Sampler { .. } => Some(ResourceKind::Sampler),
            _ => None,
        },
        _ => None,
    }
}

/// Where one resource of a stage is in one target's output.
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize)]
pub struct Placed {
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
    /// function the target lacks); empty when no word says it.
    pub words: Vec<&'static str>,
}

/// What each of naga's GLSL features is in the user's words, and the GLSL words that use it.
const GLSL_FEATURES: &[(naga::back::glsl::Features, &str, &[&str])] = {
    use naga::back::glsl::Features as F;
    &[
        (F::BUFFER_STORAGE, "storage buffers", &["buffer"]),
        (F::ARRAY_OF_ARRAYS, "arrays of arrays", &[]),
        (
            F::DOUBLE_TYPE,
            "double precision",
            &[
                "double", "dvec2", "dvec3", "dvec4", "dmat2", "dmat3", "dmat4",
            ],
        ),
        (F::FULL_IMAGE_FORMATS, "this image format", &[]),
        (
            F::MULTISAMPLED_TEXTURES,
            "multisampled textures",
            &["sampler2DMS", "isampler2DMS", "usampler2DMS"],
        ),
        (
            F::MULTISAMPLED_TEXTURE_ARRAYS,
            "multisampled texture arrays",
            &["sampler2DMSArray"],
        ),
        (
            F::CUBE_TEXTURES_ARRAY,
            "cube map arrays",
            &["samplerCubeArray", "samplerCubeArrayShadow"],
        ),
        (F::COMPUTE_SHADER, "compute shaders", &[]),
        (
            F::IMAGE_LOAD_STORE,
            "image load and store",
            &["imageLoad", "imageStore"],
        ),
        (
            F::CONSERVATIVE_DEPTH,
            "conservative depth",
            &["depth_greater", "depth_less", "depth_unchanged"],
        ),
        (
            F::NOPERSPECTIVE_QUALIFIER,
            "noperspective interpolation",
            &["noperspective"],
        ),
        (F::SAMPLE_QUALIFIER, "per-sample interpolation", &["sample"]),
        (F::CLIP_DISTANCE, "gl_ClipDistance", &["gl_ClipDistance"]),
        (F::CULL_DISTANCE, "gl_CullDistance", &["gl_CullDistance"]),
        (
            F::SAMPLE_VARIABLES,
            "sample variables",
            &[
                "gl_SampleID",
                "gl_SamplePosition",
                "gl_SampleMaskIn",
                "gl_SampleMask",
            ],
        ),
        (F::DYNAMIC_ARRAY_SIZE, "runtime-sized arrays", &[]),
        (F::TEXTURE_SAMPLES, "textureSamples", &["textureSamples"]),
        (
            F::TEXTURE_LEVELS,
            "textureQueryLevels",
            &["textureQueryLevels"],
        ),
        (F::IMAGE_SIZE, "imageSize", &["imageSize"]),
        (F::DUAL_SOURCE_BLENDING, "dual-source blending", &["index"]),
        (
            F::TEXTURE_SHADOW_LOD,
            "explicit levels of cube and array shadow lookups",
            &["textureLod", "textureGrad"],
        ),
        (F::SUBGROUP_OPERATIONS, "subgroup operations", &[]),
        (F::TEXTURE_ATOMICS, "image atomics", &["imageAtomicAdd"]),
    ]
};

fn naga_stage(stage: Stage) -> naga::ShaderStage {
    match stage {
        Stage::Vertex => naga::ShaderStage::Vertex,
        Stage::Fragment => naga::ShaderStage::Fragment,
        Stage::Compute => naga::ShaderStage::Compute,
    }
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
    let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| match target {
        Target::GlslEs300 | Target::Glsl330 => write_glsl(target, stage, module, info),
        Target::Msl => write_msl(stage, module, info, map).map_err(fail),
        Target::Hlsl => write_hlsl(stage, module, info, map).map_err(fail),
        Target::Spirv | Target::Wgsl => Err(fail("written by the compile itself".to_string())),
    }));
    match result {
        Ok(Ok(out)) => Ok(out),
        Ok(Err(e)) => Err(e),
        Err(p) => Err(fail(format!(
            "naga's {target} writer panicked: {}",
            crate::compile::panic_message(&*p)
        ))),
    }
}

fn write_glsl(
    target: Target,
    stage: Stage,
    module: &naga::Module,
    info: &naga::valid::ModuleInfo,
) -> Result<TargetOutput, TargetError> {
    use naga::back::glsl;
    let version = if target == Target::GlslEs300 {
        glsl::Version::Embedded {
            version: 300,
            is_webgl: true,
        }
    } else {
        glsl::Version::Desktop(330)
    };
    let options = glsl::Options {
        version,
        // The module keeps GL's clip space already; nothing to flip.
        writer_flags: glsl::WriterFlags::empty(),
        ..glsl::Options::default()
    };
    let pipeline = glsl::PipelineOptions {
        shader_stage: naga_stage(stage),
        entry_point: "main".into(),
        multiview: None,
    };
    let mut text = String::new();
    let reflection = glsl::Writer::new(
        &mut text,
        module,
        info,
        &options,
        &pipeline,
        naga::proc::BoundsCheckPolicies::default(),
    )
    .and_then(|mut w| w.write())
    .map_err(|e| glsl_error(target, e))?;

    // naga names each stage's copy of a resource for that stage (`_group_0_binding_1_fs`,
    // `Uniforms_block_0Fragment`); in a linked GL program the two stages' blocks and
    // sampler uniforms must have one name. glint's bindings mean the same resource in every
    // stage, so each gets its glint name where that word is free in the text, else naga's
    // name without the stage.
    let suffix = match stage {
        Stage::Vertex => "vs",
        Stage::Fragment => "fs",
        Stage::Compute => "cs",
    };
    let stage_word = match stage {
        Stage::Vertex => "Vertex",
        Stage::Fragment => "Fragment",
        Stage::Compute => "Compute",
    };
    let mut renames: Vec<(String, String)> = Vec::new();
    let mut resources = Vec::new();
    let mut taken: Vec<String> = Vec::new();
    let mut free_name = |text: &str, wanted: &str, fallback: String| -> String {
        let ok = !wanted.is_empty()
            && !wanted.starts_with("gl_")
            && !wanted.contains("__")
            && !contains_word(text, wanted)
            && !taken.iter().any(|t| t == wanted);
        let name = if ok { wanted.to_string() } else { fallback };
        taken.push(name.clone());
        name
    };
    let mut mappings: Vec<(&String, &glsl::TextureMapping)> =
        reflection.texture_mapping.iter().collect();
    mappings.sort_by_key(|(name, _)| name.as_str());
    for (naga_name, mapping) in mappings {
        let tex = &module.global_variables[mapping.texture];
        let Some(binding) = tex.binding else { continue };
        let fallback = naga_name
            .strip_suffix(&format!("_{suffix}"))
            .unwrap_or(naga_name)
            .to_string();
        let name = free_name(&text, tex.name.as_deref().unwrap_or(""), fallback);
        renames.push((naga_name.clone(), name.clone()));
        resources.push(Placed {
            binding: binding.binding,
            name: name.clone(),
            slot: "sampler uniform".into(),
        });
        if let Some(s) = mapping.sampler {
            if let Some(sb) = module.global_variables[s].binding {
                resources.push(Placed {
                    binding: sb.binding,
                    name,
                    slot: "sampler uniform (with its texture)".into(),
                });
            }
        }
    }
    let mut blocks: Vec<(&naga::Handle<naga::GlobalVariable>, &String)> =
        reflection.uniforms.iter().collect();
    blocks.sort_by_key(|(h, _)| h.index());
    for (&handle, block_name) in blocks {
        let var = &module.global_variables[handle];
        let Some(binding) = var.binding else { continue };
        let Some(base) = block_name.strip_suffix(stage_word) else {
            continue;
        };
        // `{struct}_block_{id}` without the id: one name in every stage.
        let stable = base
            .rfind("_block_")
            .map_or(base, |i| &base[..i + "_block".len()]);
        let name = free_name(&text, stable, base.to_string());
        renames.push((block_name.clone(), name.clone()));
        let instance = format!(
            "_group_{}_binding_{}_{suffix}",
            binding.group, binding.binding
        );
        let instance_name = free_name(
            &text,
            var.name.as_deref().unwrap_or(""),
            format!("_group_{}_binding_{}", binding.group, binding.binding),
        );
        renames.push((instance, instance_name));
        // The block's one member is the struct, whose std140 size rounds up to 16: the
        // size GL checks a bound buffer range against.
        let size = module.types[var.ty]
            .inner
            .size(module.to_ctx())
            .next_multiple_of(16);
        resources.push(Placed {
            binding: binding.binding,
            name,
            slot: format!("uniform block (std140, {size} bytes)"),
        });
    }
    for (from, to) in &renames {
        text = replace_word(&text, from, to);
    }
    resources.sort_by_key(|p| p.binding);
    Ok(TargetOutput {
        target,
        source: text,
        entry_point: "main".into(),
        resources,
    })
}

fn glsl_error(target: Target, e: naga::back::glsl::Error) -> TargetError {
    let language = target.language();
    let (message, words) = match e {
        naga::back::glsl::Error::MissingFeatures(missing) => {
            let mut names = Vec::new();
            let mut words = Vec::new();
            for (f, name, w) in GLSL_FEATURES {
                if missing.contains(*f) {
                    names.push(*name);
                    words.extend_from_slice(w);
                }
            }
            if names.is_empty() {
                names.push("a feature");
            }
            (
                format!(
                    "{language} has no {}, which this stage uses",
                    names.join(", ")
                ),
                words,
            )
        }
        naga::back::glsl::Error::UnsupportedExternal(name) => {
            let word = GLSL_EXTERNALS.iter().copied().find(|w| *w == name);
            (
                format!("{language} has no {name}, which this stage calls"),
                word.into_iter().collect(),
            )
        }
        e => (e.to_string(), Vec::new()),
    };
    TargetError {
        target,
        message,
        words,
    }
}

/// The built-in functions naga's GLSL writer may lack in an older version (its
/// `UnsupportedExternal`), to point at their use.
const GLSL_EXTERNALS: &[&str] = &[
    "packUnorm4x8",
    "packSnorm4x8",
    "unpackUnorm4x8",
    "unpackSnorm4x8",
    "packUnorm2x16",
    "packSnorm2x16",
    "unpackUnorm2x16",
    "unpackSnorm2x16",
    "packHalf2x16",
    "unpackHalf2x16",
    "bitfieldExtract",
    "bitfieldInsert",
    "bitfieldReverse",
    "bitCount",
    "findLSB",
    "findMSB",
    "fma",
    "frexp",
    "ldexp",
    "modf",
];

fn write_msl(
    stage: Stage,
    module: &naga::Module,
    info: &naga::valid::ModuleInfo,
    map: &BindingMap,
) -> Result<TargetOutput, String> {
    use naga::back::msl;
    let mut resources = msl::EntryPointResources::default();
    let mut placed = Vec::new();
    for (_, var) in module.global_variables.iter() {
        let Some(b) = var.binding else { continue };
        let Some(slot) = map.get(b.binding) else {
            continue;
        };
        let index = u8::try_from(slot.msl_index)
            .map_err(|_| format!("{} needs MSL index {}", slot.name, slot.msl_index))?;
        let mut target = msl::BindTarget::default();
        match slot.kind {
            ResourceKind::UniformBuffer | ResourceKind::ReadOnlyBuffer => {
                target.buffer = Some(index);
            }
            ResourceKind::StorageBuffer => {
                target.buffer = Some(index);
                target.mutable = true;
            }
            ResourceKind::Texture => target.texture = Some(index),
            ResourceKind::Sampler => {
                target.sampler = Some(msl::BindSamplerTarget::Resource(index));
            }
        }
        resources.resources.insert(b, target);
        placed.push(Placed {
            binding: b.binding,
            name: var.name.clone().unwrap_or_default(),
            slot: slot.msl(),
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
    placed.sort_by_key(|p| p.binding);
    Ok(TargetOutput {
        target: Target::Msl,
        source: text,
        entry_point,
        resources: placed,
    })
}

fn write_hlsl(
    stage: Stage,
    module: &naga::Module,
    info: &naga::valid::ModuleInfo,
    map: &BindingMap,
) -> Result<TargetOutput, String> {
    use naga::back::hlsl;
    let mut binding_map = hlsl::BindingMap::new();
    let mut placed = Vec::new();
    for (_, var) in module.global_variables.iter() {
        let Some(b) = var.binding else { continue };
        let Some(slot) = map.get(b.binding) else {
            continue;
        };
        // naga reaches samplers through a heap and an index buffer (how wgpu's Direct3D 12
        // back end binds them); the index it uses is the binding, which the rewrite below
        // turns into the sampler's own register.
        let register = if slot.kind == ResourceKind::Sampler {
            b.binding
        } else {
            slot.hlsl_register
        };
        binding_map.insert(
            b,
            hlsl::BindTarget {
                space: 0,
                register,
                ..hlsl::BindTarget::default()
            },
        );
        placed.push(Placed {
            binding: b.binding,
            name: var.name.clone().unwrap_or_default(),
            slot: slot.hlsl(),
        });
    }
    // Where naga's sampler index buffer would be; the rewrite removes it.
    let sampler_buffer_binding_map = hlsl::SamplerIndexBufferBindingMap::from([(
        hlsl::SamplerIndexBufferKey { group: 0 },
        hlsl::BindTarget {
            space: u8::MAX,
            register: 0,
            ..hlsl::BindTarget::default()
        },
    )]);
    let options = hlsl::Options {
        shader_model: hlsl::ShaderModel::V5_1,
        binding_map,
        sampler_buffer_binding_map,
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
    placed.sort_by_key(|p| p.binding);
    Ok(TargetOutput {
        target: Target::Hlsl,
        source: text,
        entry_point,
        resources: placed,
    })
}

/// Rewrites naga's sampler-heap lookups
/// (`static const SamplerState s = nagaSamplerHeap[nagaGroup0SamplerIndexArray[2]];`) into
/// samplers at registers of their own (`SamplerState s : register(s0, space0);`), which
/// Direct3D 11 and 12 apps bind directly, and drops the heaps when nothing else reads them.
fn hlsl_direct_samplers(text: &str, map: &BindingMap) -> Result<String, String> {
    const SAMPLER_INDEX_BUFFER: &str = "nagaGroup0SamplerIndexArray";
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
            let Some(index) = lookup
                .strip_prefix(heap)
                .and_then(|r| r.strip_prefix('['))
                .and_then(|r| r.strip_prefix(SAMPLER_INDEX_BUFFER))
                .and_then(|r| r.strip_prefix('['))
                .and_then(|r| r.strip_suffix("]];"))
            else {
                continue;
            };
            let binding: u32 = index
                .parse()
                .map_err(|_| format!("unexpected sampler lookup in naga's HLSL: {line}"))?;
            let slot = map
                .get(binding)
                .ok_or_else(|| format!("no sampler at binding {binding}"))?;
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
    let unread: Vec<&str> = [
        "nagaSamplerHeap",
        "nagaComparisonSamplerHeap",
        SAMPLER_INDEX_BUFFER,
    ]
    .into_iter()
    .filter(|name| count_word(&out, name) == 1)
    .collect();
    let mut kept = String::with_capacity(out.len());
    for line in out.lines() {
        if unread.iter().any(|name| contains_word(line, name)) {
            continue;
        }
        let _ = writeln!(kept, "{line}");
    }
    if !text.ends_with('\n') {
        kept.pop();
    }
    Ok(kept)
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
        let start = before.rfind(|c: char| !is_ident(c)).map_or(0, |j| j + 1);
        if start < before.len() {
            p.name = before[start..].to_string();
        }
    }
}

fn is_ident(c: char) -> bool {
    c.is_ascii_alphanumeric() || c == '_'
}

fn word_positions<'a>(text: &'a str, word: &'a str) -> impl Iterator<Item = usize> + 'a {
    text.match_indices(word).filter_map(move |(i, _)| {
        let before = text[..i].chars().next_back();
        let after = text[i + word.len()..].chars().next();
        (!before.is_some_and(is_ident) && !after.is_some_and(is_ident)).then_some(i)
    })
}

/// The byte offset of the first whole-word `word` in `text`.
pub fn first_word(text: &str, word: &str) -> Option<usize> {
    word_positions(text, word).next()
}

fn contains_word(text: &str, word: &str) -> bool {
    word_positions(text, word).next().is_some()
}

fn count_word(text: &str, word: &str) -> usize {
    word_positions(text, word).count()
}

/// `text` with every whole-word `from` replaced by `to`.
fn replace_word(text: &str, from: &str, to: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut last = 0;
    for i in word_positions(text, from) {
        out.push_str(&text[last..i]);
        out.push_str(to);
        last = i + from.len();
    }
    out.push_str(&text[last..]);
    out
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
            replace_word("a _g_fs _g_fsx x_g_fs _g_fs;", "_g_fs", "u"),
            "a u _g_fsx x_g_fs u;"
        );
        assert!(!contains_word("uTexture", "uTex"));
    }
}
