//! Stage 4: lowers a linked program (one file per stage) to Vulkan-style GLSL 450 that naga
//! accepts, with a source map per stage.
//!
//! What changes, and why:
//! - loose uniforms of both stages become one std140 block at set 0, binding 0 (vertex stage's
//!   members first, then those only the fragment stage declares), so the layout is the one
//!   glslang's relaxed Vulkan mode gives `gl_DefaultUniformBlock`;
//! - types naga cannot hold in such a block (bool, matCx2, arrays of scalars and 2-vectors,
//!   structs holding them) are stored in a layout-identical form and converted at every use;
//! - combined samplers become a texture and a sampler binding;
//! - `attribute`, `varying`, `in`/`out` get locations (varyings matched by name);
//! - `gl_FragColor`/`gl_FragData`, `texture2D` and friends, `gl_VertexID`/`gl_InstanceID` get
//!   their modern forms; precision qualifiers are dropped;
//! - in `ClipSpace::Gl`, the vertex shader remaps depth from GL's [-w, w] to [0, w].
//!
//! The stages, each in a file of its own, sharing `StageCx` and `ProgramCx` (defined here,
//! with the output model and the driver, [`lower_program`]: why this file holds some 900
//! lines, the program model the other crates read and the per-stage checks of the
//! preprocessed text among them):
//! - `lower/include.rs`: the [`Loader`] `#include` reads through, and [`load_includes_with`];
//! - `lower/collect.rs`: `StageCx::collect`, what each stage declares and the version's rules;
//! - `legacy.rs`: the legacy texture functions and built-ins lowering changes;
//! - `lower/link.rs`: `ProgramCx::link`, the default block, bindings, locations, link errors;
//! - `lower/emit.rs`: `ProgramCx::emit`, each stage's GLSL 450 and its source map;
//! - `lower/rewrite.rs`: the `Rewriter`, planning the per-token edits of function bodies,
//!   into the `Edits` buffer of `lower/edits.rs`.
//!
//! Token passes that need none of that state run before parsing, in modules of their own:
//! `compat_builtins`, `reserved`, `opaque_members`, `sampler_arrays`, `texture_forms`; and
//! `polyfill`, `consteval`, `source` serve them all.

use std::collections::{HashMap, HashSet};

use crate::array_sizes;
use crate::compat_builtins;
use crate::consteval::{self, int_literal_too_big, parse_int};
use crate::diag::{Diagnostic, FileId, Files, LineDirective, Span};
use crate::lex::{Kind, Text, Token};
use crate::opaque_members;
use crate::parse::{self, ArrayDim, BlockDecl, Item, Qualifiers, Storage, TypeSpec, VarDecl};
use crate::polyfill;
use crate::pp;
use crate::reserved;
use crate::sampler_arrays;
use crate::source;
use crate::srcmap::{SourceMap, Writer};
use crate::texture_forms;
use crate::types::{
    is_builtin_type, load_element, load_expr, load_fn_name, needs_std140_lowering, push_u32,
    split_sampler, std140_padding, std140_storage, std140_struct_name, widened_member, Scalar,
    Structs, Ty,
};
use crate::version::{Stage, Version};

/// Where a vertex shader's clip-space depth ends up.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum ClipSpace {
    /// `Gl` for input below GLSL 440 and for GLSL ES, else `Native`.
    #[default]
    Auto,
    /// The shader was written for GL's [-w, w] depth: glint appends the remap to [0, w].
    Gl,
    /// The shader already writes [0, w] depth.
    Native,
}

#[derive(Clone, Debug, Default)]
pub struct Options {
    /// `-D NAME[=VALUE]`.
    pub defines: Vec<(String, String)>,
    pub clip_space: ClipSpace,
    /// `-I DIR`: where `#include "name"` may read, besides the including program's own
    /// directories. A name that resolves outside all of them is an error.
    pub include_dirs: Vec<std::path::PathBuf>,
    /// Define `inverse()` with glint's own functions ([`polyfill`]) instead of naga's
    /// built-in, for back ends that have none (naga's MSL and HLSL writers); SPIR-V and
    /// WGSL keep the built-in.
    pub polyfill_inverse: bool,
}

/// One stage of the program to lower.
#[derive(Clone, Copy, Debug)]
pub struct Input {
    pub file: FileId,
    pub stage: Stage,
}

impl Files {
    /// Adds a shader's text under `name` and returns the input that compiles it as `stage`.
    pub fn add_stage(
        &mut self,
        name: impl Into<String>,
        text: impl Into<String>,
        stage: Stage,
    ) -> Input {
        Input {
            file: self.add(name, text),
            stage,
        }
    }
}

/// A member of the default uniform block, as the user declared it.
#[derive(Clone, Debug)]
pub struct Uniform {
    pub name: String,
    /// The type the user wrote.
    pub ty: Ty,
    /// The type glint stores (equal to `ty` unless it needed lowering).
    pub storage: Ty,
    /// The initializer's text, the default value.
    pub default: Option<String>,
    /// Stages that declare it.
    pub stages: Vec<Stage>,
    pub span: Span,
}

/// A uniform or buffer block the user declared.
#[derive(Clone, Debug)]
pub struct Block {
    pub name: String,
    pub instance: Option<String>,
    /// Members as the user declared them.
    pub members: Vec<(String, Ty)>,
    /// Each member's `layout(offset = N)`, where it has one (one entry a member).
    pub offsets: Vec<Option<u32>>,
    /// The descriptor set (bind group): the user's `layout(set = N)`, else 0.
    pub set: u32,
    pub binding: u32,
    pub buffer: bool,
    /// `layout(push_constant) uniform`: no set or binding (WebGPU's immediates).
    pub push_constant: bool,
    pub stages: Vec<Stage>,
    pub span: Span,
}

/// A combined sampler, split in two.
#[derive(Clone, Debug)]
pub struct Sampler {
    pub name: String,
    /// The GLSL type the user wrote (`sampler2D`).
    pub ty: String,
    /// The descriptor set of both halves: the user's `layout(set = N)`, else 0.
    pub set: u32,
    pub texture_binding: u32,
    pub sampler_binding: u32,
    /// The names glint gives the texture and the sampler.
    pub texture_name: String,
    pub sampler_name: String,
    pub comparison: bool,
    pub stages: Vec<Stage>,
    pub span: Span,
}

/// A separate texture (`texture2D`), sampler (`sampler`, `samplerShadow`) or storage image
/// (`layout(rgba8) uniform writeonly image2D`) as Vulkan's GLSL declares it: passed to naga
/// as written, at the user's set and binding (or the next free binding of its set).
#[derive(Clone, Debug)]
pub struct Resource {
    pub name: String,
    /// The GLSL type the user wrote (for a subpass input, the texture it is read from:
    /// `texture2D` for `subpassInput`).
    pub ty: String,
    pub set: u32,
    pub binding: u32,
    pub stages: Vec<Stage>,
    pub span: Span,
}

/// A vertex input, varying or fragment output.
#[derive(Clone, Debug)]
pub struct Interface {
    /// The variable's name in the lowered source.
    pub name: String,
    /// The name as the user writes it: `name`, or `Block.member` for a member of an
    /// interface block.
    pub shown: String,
    pub location: u32,
    pub ty: Ty,
    pub interpolation: Option<String>,
    pub span: Span,
}

#[derive(Clone, Debug)]
pub struct LoweredStage {
    pub stage: Stage,
    pub file: FileId,
    pub version: Version,
    /// GLSL 450 for naga.
    pub source: String,
    pub map: SourceMap,
    /// How many clip distances the vertex stage writes (`gl_ClipDistance`), if any: naga's
    /// GLSL front end declares the built-in without a size, which glint-core sets.
    pub clip_distances: Option<u32>,
    /// The specialization constant (`constant_id`) sizing each axis of a compute stage's
    /// workgroup (`local_size_x_id` and a constant declared with that id): naga writes WGSL's
    /// `@workgroup_size` as the defaults, which glint-core replaces by the overrides.
    pub workgroup_size_ids: [Option<u32>; 3],
}

/// A lowered program: the GLSL 450 of each stage and what glint decided about its interface.
#[derive(Clone, Debug)]
pub struct Program {
    pub stages: Vec<LoweredStage>,
    /// The default block's members, in block order.
    pub uniforms: Vec<Uniform>,
    /// The default block's binding (set 0), when there are loose uniforms.
    pub uniform_binding: Option<u32>,
    /// The GLSL names glint gave the default block and its instance.
    pub uniform_block_name: String,
    pub uniform_instance_name: String,
    pub blocks: Vec<Block>,
    pub samplers: Vec<Sampler>,
    /// Separate textures, samplers and storage images.
    pub resources: Vec<Resource>,
    pub vertex_inputs: Vec<Interface>,
    pub varyings: Vec<Interface>,
    pub fragment_outputs: Vec<Interface>,
    /// Whether the vertex stage got the GL depth remap.
    pub clip_remap: bool,
    /// Every struct of the program, in the order first defined: name, members.
    pub structs: Vec<(String, Vec<(String, Ty)>)>,
}

impl Program {
    /// The members of struct `name`.
    pub fn struct_members(&self, name: &str) -> Option<&[(String, Ty)]> {
        self.structs
            .iter()
            .find(|s| s.0 == name)
            .map(|s| s.1.as_slice())
    }

    /// The std140 alignment and size of `ty` with this program's structs.
    pub fn std140_align_size(&self, ty: &Ty) -> (u32, u32) {
        self.align_size(ty, crate::types::BlockLayout::Std140)
    }

    /// The offsets of a block's or struct's members of types `members`, in order, in a block
    /// of `layout`: each at the end of the one before rounded up to its alignment
    /// ([`Program::align_size`]; a runtime-sized array is aligned as an array).
    pub fn member_offsets<'a>(
        &self,
        members: impl IntoIterator<Item = &'a Ty>,
        layout: crate::types::BlockLayout,
    ) -> Vec<u32> {
        self.placed_offsets(members.into_iter().map(|t| (t, None)), layout)
    }

    /// A block's member offsets in `layout` ([`Program::member_offsets`]), a member placed
    /// with `layout(offset = N)` at N.
    pub fn block_offsets(&self, block: &Block, layout: crate::types::BlockLayout) -> Vec<u32> {
        let explicit = block.offsets.iter().copied().chain(std::iter::repeat(None));
        self.placed_offsets(block.members.iter().map(|m| &m.1).zip(explicit), layout)
    }

    fn placed_offsets<'a>(
        &self,
        members: impl Iterator<Item = (&'a Ty, Option<u32>)>,
        layout: crate::types::BlockLayout,
    ) -> Vec<u32> {
        let mut end = 0u32;
        members
            .map(|(t, explicit)| {
                let (a, size) = self.align_size(t, layout);
                let at = explicit.unwrap_or(end.div_ceil(a) * a);
                end = at.saturating_add(size);
                at
            })
            .collect()
    }

    /// The alignment and size of `ty` in a block of `layout` with this program's structs:
    /// the rules of `types::align_size`, the one place glint knows them.
    pub fn align_size(&self, ty: &Ty, layout: crate::types::BlockLayout) -> (u32, u32) {
        // The struct table only for a type that holds a struct (codegen asks once a member).
        fn holds_struct(ty: &Ty) -> bool {
            match ty {
                Ty::Struct(_) => true,
                Ty::Array(e, _) => holds_struct(e),
                _ => false,
            }
        }
        if !holds_struct(ty) {
            return crate::types::align_size(ty, layout, &crate::types::Structs::default());
        }
        let structs: crate::types::Structs = self
            .structs
            .iter()
            .map(|(n, ms)| {
                (
                    n.as_str().into(),
                    ms.iter()
                        .map(|(mn, t)| (mn.as_str().into(), t.clone()))
                        .collect(),
                )
            })
            .collect();
        crate::types::align_size(ty, layout, &structs)
    }
}

/// Lowers `inputs` (at most one per stage) as one program. Returns the program and its
/// warnings, or every diagnostic found (errors and warnings).
pub fn lower_program(
    files: &Files,
    inputs: &[Input],
    options: &Options,
) -> Result<(Program, Vec<Diagnostic>), Vec<Diagnostic>> {
    // Names glint made (opaque struct members, sampler array elements, compatibility
    // built-ins, later keywords): generated name -> the GLSL name.
    let mut shown_names: Vec<(String, String)> = Vec::new();
    let mut result = lower(files, inputs, options, &mut shown_names);
    // Diagnostics speak the user's names: a quoted generated name is the GLSL name.
    if !shown_names.is_empty() {
        let diags = match &mut result {
            Ok((_, d)) | Err(d) => d,
        };
        for d in diags {
            show_names(&mut d.message, &shown_names);
            for l in &mut d.labels {
                show_names(&mut l.message, &shown_names);
            }
        }
    }
    result
}

/// A name the user wrote that glint also generates (`Light__color` for member `color` of an
/// `out Light { ... }` block, `material__diffuse` for an opaque struct member, `tex__0` for a
/// sampler array's element) is an error at the user's name: the two would be one variable.
fn check_generated_names(
    stages: &[StageCx],
    shown_names: &[(String, String)],
    user: &[(String, Span)],
    diags: &mut Vec<Diagnostic>,
) {
    let mut generated: HashMap<&str, String> = HashMap::new();
    for (g, shown) in shown_names {
        generated.insert(g, shown.clone());
    }
    for s in stages {
        for b in &s.info.io_blocks {
            for (member, var, _) in &b.members {
                generated.insert(var, format!("{}.{member}", b.name));
            }
        }
    }
    let mut reported = HashSet::new();
    for (name, span) in user {
        if let Some(what) = generated.get(name.as_str()) {
            if reported.insert(name.as_str()) {
                diags.push(
                    Diagnostic::error(
                        "E0334",
                        format!("the name '{name}' is the one glint gives '{what}'"),
                    )
                    .at(*span, "this name")
                    .note("GLSL reserves names with two consecutive underscores for the implementation: rename this one"),
                );
            }
        }
    }
}

/// Removes GL_EXT_nonuniform_qualifier's `nonuniformEXT`, the qualifier (`nonuniformEXT int
/// i;`) and the constructor (`textures[nonuniformEXT(i)]`, which is its argument): it tells a
/// Vulkan driver that an index into an array of descriptors may differ between invocations,
/// and glint's WGSL and SPIR-V index no such array (each element of a sampler array is a
/// binding of its own, chosen by comparing the index: `sampler_arrays`), so it has nothing to
/// say there.
fn drop_nonuniform(tokens: &mut Vec<Token>) {
    let mut first = None;
    tokens.retain_mut(|t| {
        if t.is("nonuniformEXT") {
            first = Some(t.first);
            return false;
        }
        if let Some(f) = first.take() {
            t.first |= f;
            t.space = true;
        }
        true
    });
}

/// Replaces each `'generated'` in `text` with `'shown'`.
fn show_names(text: &mut String, shown_names: &[(String, String)]) {
    if !text.contains('\'') {
        return;
    }
    for (generated, shown) in shown_names {
        let quoted = format!("'{generated}'");
        if text.contains(&quoted) {
            *text = text.replace(&quoted, &format!("'{shown}'"));
        }
    }
}

fn lower(
    files: &Files,
    inputs: &[Input],
    options: &Options,
    shown_names: &mut Vec<(String, String)>,
) -> Result<(Program, Vec<Diagnostic>), Vec<Diagnostic>> {
    let mut diags = Vec::new();
    let mut stages: Vec<StageCx> = Vec::new();
    // Names the user wrote with two underscores (GLSL reserves them, glslang only warns):
    // glint's generated names have them, so a user name must not be one.
    let mut double_underscore: Vec<(String, Span)> = Vec::new();
    // The lowering reads no files: `load_includes_with` read them and recorded which file
    // each directive means.
    let resolver = |name: &str, includer: FileId| -> Result<(FileId, String), String> {
        files
            .included(includer, name)
            .map(|id| (id, files.get(id).text.clone()))
            .ok_or_else(|| {
                "the file was not loaded (glint_compat::load_includes reads included files)"
                    .to_string()
            })
    };
    for input in inputs {
        let text = &files.get(input.file).text;
        let pre = pp::preprocess_with(
            input.file,
            text,
            input.stage,
            &options.defines,
            &resolver,
            &mut diags,
        );
        // (Spaces and tabs before it are fine, as glslang reads it.)
        if let Some(span) = pre.version.span.filter(|s| {
            pre.version.is_es()
                && pre.version.number >= 300
                && text.as_bytes()[..(s.start as usize).min(text.len())]
                    .iter()
                    .any(|&b| b != b' ' && b != b'\t')
        }) {
            // GLSL ES 3.00, 3.3: "The #version directive must be present in the first line
            // of a shader"; glslang refuses even a comment or blank line before it.
            diags.push(
                Diagnostic::warning(
                    "W0104",
                    "in GLSL ES 3.00 and later, #version must be the first line of the file",
                )
                .at(span, "after other text")
                .note("glslangValidator and WebGL2 refuse a comment or blank line before it: move it to the first line"),
            );
        }
        for (name, _, span) in &pre.extensions {
            let why = match name.as_str() {
                "GL_EXT_debug_printf" => "WebGPU's shaders cannot print: write the values to a storage buffer and read it back",
                "GL_EXT_buffer_reference" | "GL_EXT_buffer_reference2" | "GL_EXT_buffer_reference_uvec2" => "WebGPU has no pointers into buffers: bind each buffer as a storage buffer and pass indices into it instead of addresses",
                _ => continue,
            };
            if pp::enabled(&pre.extensions, name) {
                diags.push(
                    Diagnostic::error("E0345", format!("{name} has no WebGPU form"))
                        .at(*span, "this extension")
                        .note(why),
                );
            }
        }
        // (A `#version` out of place is error E0104 already.)
        if pre.version.span.is_none() && !diags.iter().any(|d| d.code == "E0104") {
            // GLSL (1.10, 3.3) reads a file without `#version` as 1.10; GLSL ES and
            // glslangValidator (whose default is ES 1.00) read it as ES 1.00, whose rules
            // differ (precision, reserved words, built-ins): say which glint took.
            let first = text.find('\n').unwrap_or(text.len());
            diags.push(
                Diagnostic::warning(
                    "W0102",
                    "this file has no #version: glint reads it as GLSL 1.10, as desktop GL does; glslangValidator and GLSL ES read it as ES 1.00",
                )
                .at(Span::new(input.file, 0, first), "no #version before this")
                .note("write '#version 110' on the first line for desktop GL, or '#version 100' for WebGL 1 and GLSL ES"),
            );
        }
        // Diagnostics number lines as `#line` says, in each file it appears in.
        let mut by_file: Vec<(FileId, Vec<LineDirective>)> = Vec::new();
        for &(file, end, number) in &pre.line_directives {
            let physical = files.get(file).line_index(end) + 1;
            let d = LineDirective { physical, number };
            match by_file.iter_mut().find(|(f, _)| *f == file) {
                Some((_, v)) => v.push(d),
                None => by_file.push((file, vec![d])),
            }
        }
        for (file, dirs) in by_file {
            files.get(file).set_line_directives(dirs);
        }
        // One pass over the tokens: characters GLSL has no use for, integer literals over
        // 32 bits, later versions' keywords used as names, and whether any struct may hold a
        // sampler (only then does the opaque-member pass run).
        let mut tokens = compat_builtins::lower(
            pre.tokens,
            pre.version,
            input.stage,
            shown_names,
            &mut diags,
        );
        let mut struct_seen = false;
        // GLSL ES 1.00's GL_EXT_frag_depth: gl_FragDepthEXT is gl_FragDepth.
        let frag_depth_ext = pre.version.is_es()
            && input.stage == Stage::Fragment
            && pp::enabled(&pre.extensions, "GL_EXT_frag_depth");
        // The identifier before (`float patch` declares a name): only a later keyword asks
        // whether it is a type.
        let mut previous: Option<Text> = None;
        for i in 0..tokens.len() {
            let name_follows = tokens.get(i + 1).is_some_and(|n| n.kind == Kind::Ident);
            let t = &mut tokens[i];
            let before = std::mem::replace(
                &mut previous,
                (t.kind == Kind::Ident).then(|| t.text.clone()),
            );
            let declared = || before.as_deref().is_some_and(crate::types::is_builtin_type);
            match t.kind {
                Kind::Invalid => {
                    let ch = t.text.chars().next().unwrap_or('\u{fffd}');
                    diags.push(
                        Diagnostic::error("E0002", format!("unexpected character {ch:?} in GLSL source"))
                            .at(t.span, "not a GLSL character"),
                    );
                }
                Kind::Int if int_literal_too_big(&t.text) => diags.push(
                    Diagnostic::error("E0117", format!("integer literal '{}' does not fit in 32 bits", t.text))
                        .at(t.span, "too big")
                        .note("GLSL's int and uint are 32 bits: 4294967295 (0xFFFFFFFF) is the largest literal; use a float for larger values"),
                ),
                Kind::Ident if t.is("gl_FragDepthEXT") && !frag_depth_ext => diags.push(
                    Diagnostic::error("E0333", "'gl_FragDepthEXT' needs GLSL ES with '#extension GL_EXT_frag_depth : enable' in a fragment shader")
                        .at(t.span, "not declared here")
                        .note("write '#extension GL_EXT_frag_depth : enable' after #version, or use gl_FragDepth (GLSL 110 and later, GLSL ES 3.00)"),
                ),
                Kind::Ident if reserved::reserved_in(&t.text, pre.version) && declared() => diags.push(
                    Diagnostic::error("E0118", format!("'{}' is a keyword in {}", t.text, pre.version))
                        .at(t.span, "not a name in this version")
                        .note("use another name (earlier versions leave this word to users, and glint renames it there)"),
                ),
                Kind::Ident if reserved::is_reserved(&t.text) => diags.push(
                    Diagnostic::error("E0118", format!("'{}' is a reserved word in GLSL", t.text))
                        .at(t.span, "reserved for future use")
                        .note("GLSL reserves it in every version (as glslang does): use another name"),
                ),
                Kind::Ident => {
                    struct_seen |= t.is("struct");
                    // Bytes: `str::contains`'s searcher costs more to set up than this scan.
                    if t.text.as_bytes().windows(2).any(|w| w == b"__") {
                        double_underscore.push((t.text.to_string(), t.span));
                    }
                    reserved::rename_one(t, pre.version, name_follows, shown_names);
                }
                _ => {}
            }
        }
        if struct_seen {
            tokens = opaque_members::split(tokens, shown_names);
        }
        if pp::enabled(&pre.extensions, "GL_EXT_nonuniform_qualifier") {
            drop_nonuniform(&mut tokens);
        }
        let gpu_shader5 = pp::enabled(&pre.extensions, "GL_ARB_gpu_shader5")
            || pp::enabled(&pre.extensions, "GL_EXT_gpu_shader5");
        let dynamic = sampler_arrays::Dynamic::of(pre.version, gpu_shader5);
        let eof = Span::new(input.file, text.len(), text.len());
        if sampler_arrays::present(&tokens) {
            // The split sizes and indexes arrays with the global integer constants, as the
            // collection will: parsed here by the same rule (the parse's own errors come from
            // the parse after the split).
            let items = parse::parse(&tokens, eof, &mut Vec::new());
            let consts = parse::global_int_consts(&items, &tokens);
            tokens = sampler_arrays::split(tokens, &consts, dynamic, shown_names, &mut diags);
        }
        tokens = texture_forms::lower(tokens);
        tokens = array_sizes::fill(tokens);
        let items = parse::parse(&tokens, eof, &mut diags);
        stages.push(StageCx {
            input: *input,
            version: pre.version,
            toks: tokens,
            items,
            info: StageInfo {
                pack420: pp::enabled(&pre.extensions, "GL_ARB_shading_language_420pack"),
                ..StageInfo::default()
            },
        });
    }
    if diags.iter().any(Diagnostic::is_error) {
        return Err(diags);
    }
    for s in &mut stages {
        s.collect(&mut diags);
        s.check_clip_distances(&mut diags);
    }
    if !double_underscore.is_empty() {
        check_generated_names(&stages, shown_names, &double_underscore, &mut diags);
    }
    if diags.iter().any(Diagnostic::is_error) {
        return Err(diags);
    }
    let mut cx = ProgramCx::new(&stages, options);
    cx.link(&stages, &mut diags);
    if diags.iter().any(Diagnostic::is_error) {
        return Err(diags);
    }
    let mut lowered = Vec::new();
    for i in 0..stages.len() {
        lowered.push(cx.emit(files, &stages, i, &mut diags));
    }
    if diags.iter().any(Diagnostic::is_error) {
        return Err(diags);
    }
    let mut structs: Vec<(String, Vec<(String, Ty)>)> = Vec::new();
    for s in &stages {
        for (name, members, _, _) in &s.info.structs {
            if !structs.iter().any(|x| *x.0 == **name) {
                let members = members
                    .iter()
                    .map(|(n, t)| (n.to_string(), t.clone()))
                    .collect();
                structs.push((name.to_string(), members));
            }
        }
    }
    // The names the user wrote, where glint renamed (opaque struct members, later keywords).
    let show = |name: &mut String| {
        if let Some((_, shown)) = shown_names.iter().find(|(n, _)| n == name) {
            name.clone_from(shown);
        }
    };
    let mut samplers = cx.samplers;
    samplers.iter_mut().for_each(|s| show(&mut s.name));
    let mut resources = cx.resources;
    resources.iter_mut().for_each(|r| show(&mut r.name));
    let mut uniforms = cx.uniforms;
    uniforms.iter_mut().for_each(|u| show(&mut u.name));
    let (mut vertex_inputs, mut varyings, mut fragment_outputs) =
        (cx.vertex_inputs, cx.varyings, cx.fragment_outputs);
    for i in vertex_inputs
        .iter_mut()
        .chain(&mut varyings)
        .chain(&mut fragment_outputs)
    {
        if shown_names.iter().any(|(n, _)| *n == i.name) {
            show(&mut i.name);
            show(&mut i.shown);
        }
    }
    let program = Program {
        structs,
        stages: lowered,
        uniforms,
        uniform_binding: cx.uniform_binding,
        uniform_block_name: cx.block_name,
        uniform_instance_name: cx.instance_name,
        blocks: cx.blocks.into_iter().map(|b| b.info).collect(),
        samplers,
        resources,
        vertex_inputs,
        varyings,
        fragment_outputs,
        clip_remap: cx.clip_remap,
    };
    Ok((program, diags))
}

struct StageCx {
    input: Input,
    version: Version,
    toks: Vec<Token>,
    items: Vec<Item>,
    info: StageInfo,
}

impl StageCx {
    /// Whether the stage names the variable `d` declares anywhere but in its declaration.
    fn reads(&self, d: &IoDecl) -> bool {
        let decl = self.items[d.item].range();
        self.toks
            .iter()
            .enumerate()
            .any(|(i, t)| !decl.contains(&i) && t.kind == Kind::Ident && *t.text == *d.name)
    }
}

#[derive(Default)]
struct StageInfo {
    /// `#extension GL_ARB_shading_language_420pack` (`{ }` initializer lists before 420).
    pack420: bool,
    /// A fragment output has `layout(index = 1)`: dual-source blending, whose outputs keep
    /// their indices; without one, `index = 0` is dropped.
    dual_source: bool,
    consts: crate::parse::IntConsts,
    /// Struct name -> (members, item index, span of the name).
    structs: Vec<StructInfo>,
    uniforms: Vec<UniformDecl>,
    samplers: Vec<SamplerDecl>,
    /// Separate textures, samplers and storage images: declaration, set, binding.
    resources: Vec<ResourceDecl>,
    io: Vec<IoDecl>,
    /// Interface blocks of stage inputs or outputs, their members flattened into `io`.
    io_blocks: Vec<IoBlock>,
    /// The names of the functions the stage declares (a set: a program may have thousands).
    functions: HashSet<Text>,
    /// Uniform blocks: name, instance, members (name, type, span).
    blocks: Vec<BlockInfo>,
    /// Buffer and push-constant blocks, as `blocks` (their members get no std140 lowering;
    /// a runtime-sized last member is an array of length 0).
    buffer_blocks: Vec<BlockInfo>,
    frag_color: Option<Span>,
    frag_data: Vec<(u32, Span)>,
    writes_position: bool,
    /// The first use of `gl_PointSize` (vertex stage): kept in a private variable.
    point_size: Option<Span>,
    /// The fragment stage reads `gl_PointCoord` (warned once; each use is the point's centre).
    point_coord: bool,
    /// `out float gl_ClipDistance[N];` (vertex stage): N.
    clip_declared: Option<u32>,
    /// The first use of `gl_ClipDistance` (vertex stage), the largest constant index used
    /// plus one, and whether some index is not a constant.
    clip_used: Option<(Span, u32, bool)>,
}

/// A struct definition: name, members, item index, the name's span.
type StructInfo = (Text, Vec<(Text, Ty)>, usize, Span);

/// A uniform block: name, instance, members (name, type, span).
type BlockInfo = (Text, Option<Text>, Vec<(Text, Ty, Span)>);

struct UniformDecl {
    name: Text,
    ty: Ty,
    span: Span,
    init: Option<String>,
    item: usize,
}

struct SamplerDecl {
    name: Text,
    ty: Text,
    /// The user's `layout(set = N)`, else 0.
    set: u32,
    binding: Option<u32>,
    span: Span,
}

/// A separate texture, sampler or storage image of one stage (see [`Resource`]).
struct ResourceDecl {
    name: Text,
    ty: Text,
    set: u32,
    binding: Option<u32>,
    /// The item that declares it.
    item: usize,
    span: Span,
}

/// An `in`/`out` interface block: naga takes no such blocks, so each member becomes a
/// variable of its own, named `Block__member` (two underscores: GLSL reserves such names for
/// the implementation, so no user variable has one), matched by that name between the stages
/// as GLSL matches blocks by their name and members by theirs.
struct IoBlock {
    name: Text,
    span: Span,
    instance: Option<Text>,
    /// Member name, the variable it becomes, its type.
    members: Vec<(Text, Text, Ty)>,
}

impl IoDecl {
    fn shown(&self) -> &str {
        self.shown.as_deref().unwrap_or(&self.name)
    }
}

#[derive(Clone)]
struct IoDecl {
    name: Text,
    /// How the user writes it where that is not `name`: `Block.member`.
    shown: Option<String>,
    ty: Ty,
    output: bool,
    interpolation: Option<Text>,
    location: Option<u32>,
    span: Span,
    /// The declaration's item and declarator index.
    item: usize,
    decl: usize,
}

fn tok_span(toks: &[Token], r: &std::ops::Range<usize>) -> Span {
    let first = toks[r.start].span;
    let last = toks[r.end.max(r.start + 1) - 1].span;
    first.to(last)
}

/// The largest `layout(binding = N)` glint takes.
const MAX_BINDING: u32 = 65535;

/// The largest descriptor set (bind group) a layout may name: WebGPU's default
/// maxBindGroups is 4, its adapters' limit at most 8.
const MAX_SET: u32 = 7;

struct UserBlock {
    info: Block,
    explicit: Option<u32>,
}

/// A member of a user's uniform block stored in a lowered form.
struct BlockMember {
    block: Text,
    instance: Option<Text>,
    name: Text,
    ty: Ty,
}

impl BlockMember {
    /// The GLSL expression that names the stored member.
    fn base(&self) -> String {
        match &self.instance {
            Some(i) => format!("{i}.{}", self.name),
            None => self.name.to_string(),
        }
    }

    fn at_fn(&self) -> String {
        format!("glint_at_{}_{}", self.block, self.name)
    }
}

/// Decisions that span both stages: the uniform block, bindings, locations, names.
struct ProgramCx {
    uniforms: Vec<Uniform>,
    uniform_binding: Option<u32>,
    block_name: String,
    instance_name: String,
    blocks: Vec<UserBlock>,
    samplers: Vec<Sampler>,
    resources: Vec<Resource>,
    /// Fragment inputs nothing reads and no vertex output feeds: left out of the stage.
    dropped_inputs: HashSet<Text>,
    vertex_inputs: Vec<Interface>,
    varyings: Vec<Interface>,
    fragment_outputs: Vec<Interface>,
    /// Location of every interface declaration, per stage: (name) -> location.
    locations: Vec<HashMap<Text, u32>>,
    /// Members of the user's uniform blocks whose types need lowering.
    block_members: Vec<BlockMember>,
    structs: Structs,
    /// Where each struct is defined: stage index, members' declaration span.
    struct_home: HashMap<Text, (usize, Span)>,
    frag_color_name: String,
    frag_data_names: Vec<(u32, String)>,
    clip_remap: bool,
    /// The names glint has generated.
    generated: Vec<String>,
    sampler_param_suffix: String,
    /// [`Options::polyfill_inverse`].
    polyfill_inverse: bool,
}

fn at_fn_name(uniform: &str) -> String {
    format!("glint_at_{uniform}")
}

/// For the matrix inputs and outputs of a stage: the statements that fill each input matrix
/// from its columns (at the start of main) and that copy each output matrix to its columns
/// (at every exit of main).
fn matrix_io_copies(io: &[IoDecl]) -> (String, String) {
    let (mut enter, mut exit) = (String::new(), String::new());
    for d in io {
        let Ty::Matrix(c, _) = d.ty else { continue };
        let cols: Vec<String> = (0..u32::from(c))
            .map(|k| matrix_column(&d.name, k))
            .collect();
        if d.output {
            for (k, col) in cols.iter().enumerate() {
                exit.push_str(&format!("{col} = {}[{k}]; ", d.name));
            }
        } else {
            enter.push_str(&format!(" {} = {}({});", d.name, d.ty, cols.join(", ")));
        }
    }
    (enter, exit)
}

/// Whether `var` redeclares a built-in in a way glint keeps the meaning of by dropping the
/// declaration: `out float gl_ClipDistance[N];` (its size noted), `out float gl_FragDepth;` (with a depth layout qualifier, an optimization
/// hint) and `in vec4 gl_FragCoord;` with at most `origin_upper_left`, WebGPU's own origin
/// (with pixel centers at .5). Anything else stays the error it is.
fn builtin_redeclaration(var: &VarDecl, stage: Stage) -> bool {
    if var.decls.len() != 1 {
        return false;
    }
    if stage == Stage::Vertex {
        // `out float gl_ClipDistance[N];`: naga declares it; glint gives it its size.
        let d = &var.decls[0];
        return d.name == "gl_ClipDistance"
            && var.quals.storage() == Some(Storage::Out)
            && &*var.ty.name == "float"
            && d.array.len() == 1
            && var.quals.layout.is_empty();
    }
    let name = &*var.decls[0].name;
    let layout = |allowed: &[&str]| {
        var.quals
            .layout
            .iter()
            .all(|(k, _, _)| allowed.contains(&&**k))
    };
    match (name, var.quals.storage()) {
        ("gl_FragDepth", Some(Storage::Out)) => {
            &*var.ty.name == "float"
                && layout(&[
                    "depth_any",
                    "depth_greater",
                    "depth_less",
                    "depth_unchanged",
                ])
        }
        ("gl_FragCoord", Some(Storage::In)) => {
            &*var.ty.name == "vec4" && layout(&["origin_upper_left"])
        }
        _ => false,
    }
}

/// Where a vertex shader's writes to `gl_PointSize` go (WGSL has no point size).
const POINT_SIZE_VARIABLE: &str = "glint_PointSize";

mod collect;
mod edits;
mod emit;
mod include;
mod link;
mod rewrite;

pub use crate::legacy::texture_function;
use crate::legacy::{is_legacy_name, LEGACY_NAMES, TEXTURE_FUNCTIONS};
use edits::Edits;
use emit::matrix_column;
pub use include::{load_includes, load_includes_with, FsLoader, Loader, MemoryLoader};
use rewrite::Rewriter;

#[cfg(test)]
mod tests;
