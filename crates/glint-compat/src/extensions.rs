//! The GLSL extensions glint honours: glslang predefines a macro for each extension it
//! supports (`#ifdef GL_OES_standard_derivatives`), and shaders test them to choose a path.
//! glint defines the macro of an extension only where glslang does (for that profile) and
//! glint compiles what the extension adds, so that a shader's `#ifdef` takes a path glint can
//! follow and its `#else` the fallback otherwise.
//!
//! Left out, though glslang defines them: extensions whose additions glint does not lower or
//! WebGPU lacks (`GL_ARB_gpu_shader5`, `GL_ARB_texture_gather`,
//! `GL_ARB_texture_query_lod`, `GL_ARB_gpu_shader_fp64`, compute, tessellation, images,
//! storage buffers, atomic counters, subgroups, `GL_OES_EGL_image_external`,
//! `GL_EXT_blend_func_extended`, texture buffers, ...).

/// An extension glint honours: its name, and whether GLSL ES or desktop GLSL has it.
#[derive(Clone, Copy, Debug)]
pub struct Extension {
    pub name: &'static str,
    pub es: bool,
    pub desktop: bool,
}

const fn es(name: &'static str) -> Extension {
    Extension {
        name,
        es: true,
        desktop: false,
    }
}

const fn desktop(name: &'static str) -> Extension {
    Extension {
        name,
        es: false,
        desktop: true,
    }
}

/// Every extension glint honours (each checked by a corpus program or a unit test that uses
/// what it adds).
pub const EXTENSIONS: &[Extension] = &[
    // dFdx, dFdy, fwidth in GLSL ES 1.00.
    es("GL_OES_standard_derivatives"),
    // texture2DLodEXT, texture2DGradEXT, ... in fragment shaders.
    es("GL_EXT_shader_texture_lod"),
    // gl_FragDepthEXT.
    es("GL_EXT_frag_depth"),
    // sampler3D, texture3D.
    es("GL_OES_texture_3D"),
    // sampler2DShadow, shadow2DEXT, shadow2DProjEXT.
    es("GL_EXT_shadow_samplers"),
    // gl_SampleID (gl_SamplePosition has no WGSL form: error E0329).
    es("GL_OES_sample_variables"),
    // mix() of integers and booleans.
    es("GL_EXT_shader_integer_mix"),
    desktop("GL_EXT_shader_integer_mix"),
    // layout(location) on vertex inputs and fragment outputs before GLSL 330.
    desktop("GL_ARB_explicit_attrib_location"),
    // layout(location) on varyings.
    desktop("GL_ARB_separate_shader_objects"),
    // layout(binding), initializer lists, before GLSL 420.
    desktop("GL_ARB_shading_language_420pack"),
    // layout(location) on uniforms (WebGPU has no uniform locations: glint takes and ignores it).
    desktop("GL_ARB_explicit_uniform_location"),
    // dFdxFine, dFdyCoarse, ...
    desktop("GL_ARB_derivative_control"),
    // floatBitsToInt, intBitsToFloat, ...
    desktop("GL_ARB_shader_bit_encoding"),
    // packUnorm2x16, packHalf2x16, ...
    desktop("GL_ARB_shading_language_packing"),
    // texture2DLod and friends in fragment shaders, texture2DGradARB, ...
    desktop("GL_ARB_shader_texture_lod"),
    // sampler2DMS, texelFetch on it.
    desktop("GL_ARB_texture_multisample"),
    // samplerCubeArray.
    desktop("GL_ARB_texture_cube_map_array"),
    // layout(origin_upper_left, pixel_center_integer) on gl_FragCoord.
    desktop("GL_ARB_fragment_coord_conventions"),
    // gl_SampleID (gl_SamplePosition has no WGSL form: error E0329).
    desktop("GL_ARB_sample_shading"),
    // Uniform blocks before GLSL 140.
    desktop("GL_ARB_uniform_buffer_object"),
    // sampler2DRect, texture2DRect, ... (crate::texture_forms).
    desktop("GL_ARB_texture_rectangle"),
    // #include "file", which glint always takes.
    desktop("GL_GOOGLE_include_directive"),
];

/// The extensions whose macros a shader of this profile sees.
pub fn predefined(es_profile: bool) -> impl Iterator<Item = &'static str> {
    EXTENSIONS
        .iter()
        .filter(move |e| if es_profile { e.es } else { e.desktop })
        .map(|e| e.name)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_extension_names_and_unique_per_profile() {
        for e in EXTENSIONS {
            assert!(e.name.starts_with("GL_"), "{}", e.name);
            assert!(e.es || e.desktop);
        }
        for es_profile in [true, false] {
            let mut names: Vec<_> = predefined(es_profile).collect();
            let n = names.len();
            names.sort_unstable();
            names.dedup();
            assert_eq!(names.len(), n);
        }
    }
}
