//! GLSL ES 3.00 and GLSL 3.30 through naga's GLSL writer: one name per resource in both
//! stages, and what a version lacks in the user's words.

use super::{naga_stage, Placed, Target, TargetError, TargetOutput};
use crate::Stage;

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

pub(super) fn write(
    target: Target,
    stage: Stage,
    module: &naga::Module,
    info: &naga::valid::ModuleInfo,
) -> Result<TargetOutput, TargetError> {
    use naga::back::glsl;
    // naga writes GLSL ES 3.00's clip distances through GL_EXT_clip_cull_distance, which
    // WebGL 2 has only as WEBGL_clip_cull_distance on some devices and glslang refuses: a
    // construct the target lacks.
    let clips = module.entry_points.iter().any(|ep| {
        ep.function
            .result
            .as_ref()
            .is_some_and(|r| match &module.types[r.ty].inner {
                naga::TypeInner::Struct { members, .. } => members.iter().any(|m| {
                    matches!(
                        m.binding,
                        Some(naga::Binding::BuiltIn(naga::BuiltIn::ClipDistances))
                    )
                }),
                _ => false,
            })
    });
    if target == Target::GlslEs300 && clips {
        return Err(TargetError {
            target,
            message: "GLSL ES 3.00 has no gl_ClipDistance, which this stage writes (WebGL 2 has it only through an extension some devices have)".into(),
            words: vec!["gl_ClipDistance".into()],
        });
    }
    // textureGather is GLSL 4.00's and GLSL ES 3.10's (naga writes it as it is).
    let gathers = || {
        crate::usage::any_expression(module, |e| {
            matches!(
                e,
                naga::Expression::ImageSample {
                    gather: Some(_),
                    ..
                }
            )
        })
    };
    if matches!(target, Target::GlslEs300 | Target::Glsl330) && gathers() {
        return Err(TargetError {
            target,
            message: format!(
                "{} has no textureGather, which this stage calls (GLSL 4.00 and GLSL ES 3.10 have it)",
                target.language()
            ),
            words: vec!["textureGather".into()],
        });
    }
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
            && !crate::words::contains(text, wanted)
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
            set: binding.group,
            binding: binding.binding,
            name: name.clone(),
            slot: "sampler uniform".into(),
        });
        if let Some(s) = mapping.sampler {
            if let Some(sb) = module.global_variables[s].binding {
                resources.push(Placed {
                    set: sb.group,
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
            set: binding.group,
            binding: binding.binding,
            name,
            slot: format!("uniform block (std140, {size} bytes)"),
        });
    }
    for (from, to) in &renames {
        text = crate::words::replace(&text, from, to);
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
        words: words.into_iter().map(Into::into).collect(),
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
