//! The legacy built-in names lowering changes, one table each: the texture functions
//! (`texture2D` -> `texture`) and the other built-ins the rewriter replaces. The version rules
//! (`lower/collect.rs`), the rewriter and `texture_forms` ask these, and the language server's hover asks
//! [`texture_function`].

/// Every legacy texture function: its name, its modern name, and whether its result was a
/// vec4 that the modern call returns as a float (the shadow functions).
pub(crate) const TEXTURE_FUNCTIONS: &[(&str, &str, bool)] = &[
    ("shadow1D", "texture", true),
    ("shadow1DGradARB", "textureGrad", true),
    ("shadow1DLod", "textureLod", true),
    ("shadow1DProj", "textureProj", true),
    ("shadow1DProjLod", "textureProjLod", true),
    ("shadow2D", "texture", true),
    // GL_EXT_shadow_samplers (GLSL ES 1.00): a float, as the modern call gives.
    ("shadow2DEXT", "texture", false),
    ("shadow2DGradARB", "textureGrad", true),
    ("shadow2DLod", "textureLod", true),
    ("shadow2DProj", "textureProj", true),
    ("shadow2DProjEXT", "textureProj", false),
    ("shadow2DProjGradARB", "textureProjGrad", true),
    ("shadow2DProjLod", "textureProjLod", true),
    ("shadow2DRect", "texture", true),
    ("shadow2DRectProj", "textureProj", true),
    ("texture1D", "texture", false),
    ("texture1DGradARB", "textureGrad", false),
    ("texture1DLod", "textureLod", false),
    ("texture1DProj", "textureProj", false),
    ("texture1DProjGradARB", "textureProjGrad", false),
    ("texture1DProjLod", "textureProjLod", false),
    ("texture2D", "texture", false),
    ("texture2DGradARB", "textureGrad", false),
    ("texture2DGradEXT", "textureGrad", false),
    ("texture2DLod", "textureLod", false),
    ("texture2DLodEXT", "textureLod", false),
    ("texture2DProj", "textureProj", false),
    ("texture2DProjGradARB", "textureProjGrad", false),
    ("texture2DProjGradEXT", "textureProjGrad", false),
    ("texture2DProjLod", "textureProjLod", false),
    ("texture2DProjLodEXT", "textureProjLod", false),
    ("texture2DRect", "texture", false),
    ("texture2DRectProj", "textureProj", false),
    ("texture3D", "texture", false),
    ("texture3DGradARB", "textureGrad", false),
    ("texture3DLod", "textureLod", false),
    ("texture3DProj", "textureProj", false),
    ("texture3DProjGradARB", "textureProjGrad", false),
    ("texture3DProjLod", "textureProjLod", false),
    ("textureCube", "texture", false),
    ("textureCubeGradARB", "textureGrad", false),
    ("textureCubeGradEXT", "textureGrad", false),
    ("textureCubeLod", "textureLod", false),
    ("textureCubeLodEXT", "textureLod", false),
];

/// The modern name of a legacy texture function (`texture2DProj` -> `textureProj`), and
/// whether its result was a vec4 that the modern call returns as a float (the shadow
/// functions).
pub fn texture_function(name: &str) -> Option<(&'static str, bool)> {
    let k = TEXTURE_FUNCTIONS
        .binary_search_by(|(n, _, _)| n.cmp(&name))
        .ok()?;
    let (_, modern, shadow) = TEXTURE_FUNCTIONS[k];
    Some((modern, shadow))
}

/// Built-in names the rewriter changes besides [`TEXTURE_FUNCTIONS`] (sorted, for binary
/// search).
pub(crate) const LEGACY_NAMES: &[&str] = &[
    "gl_FragColor",
    "gl_FragData",
    "gl_FragDepthEXT",
    "gl_InstanceID",
    "gl_InstanceIndex",
    "gl_PointCoord",
    "gl_PointSize",
    "gl_PrimitiveID",
    "gl_SampleID",
    "gl_VertexID",
    "gl_VertexIndex",
    "subpassLoad",
    "texture",
    "textureOffset",
    "textureProj",
];

/// Whether the rewriter may change the built-in `name`.
pub(crate) fn is_legacy_name(name: &str) -> bool {
    LEGACY_NAMES.binary_search(&name).is_ok() || texture_function(name).is_some()
}
