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
//! Why one file of some 3 600 lines: collection, linking, emission and the rewriter share
//! `StageCx`, `ProgramCx` and the `Edits` buffer through private fields; splitting them is
//! issue 15's staged pipeline (`lower/{collect,link,emit,edits,rewrite/*}.rs`), not done yet.
//! Passes that need none of that state live in modules of their own: `opaque_members`,
//! `reserved`, `compat_builtins`, `polyfill`, `sampler_arrays`, `source`.

use std::collections::{HashMap, HashSet};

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

/// The directories `#include` may read from: each input's directory and the include dirs.
fn include_roots(files: &Files, inputs: &[Input], options: &Options) -> Vec<std::path::PathBuf> {
    let mut roots: Vec<std::path::PathBuf> = inputs
        .iter()
        .filter_map(|i| {
            std::path::Path::new(&files.get(i.file).name)
                .parent()
                .map(|p| p.to_path_buf())
        })
        .chain(options.include_dirs.iter().cloned())
        .map(|p| {
            if p.as_os_str().is_empty() {
                std::path::PathBuf::from(".")
            } else {
                p
            }
        })
        .filter_map(|p| p.canonicalize().ok())
        .collect();
    roots.sort();
    roots.dedup();
    roots
}

/// The file `#include "name"` in `includer` means: the includer's directory first, then the
/// include directories; it must lie inside one of `roots`.
fn resolve_include(
    files: &Files,
    includer: FileId,
    name: &str,
    options: &Options,
    roots: &[std::path::PathBuf],
) -> Result<std::path::PathBuf, String> {
    let here = std::path::Path::new(&files.get(includer).name)
        .parent()
        .map(|p| p.to_path_buf())
        .unwrap_or_default();
    let candidates = std::iter::once(here).chain(options.include_dirs.iter().cloned());
    for dir in candidates {
        let path = dir.join(name);
        let Ok(canonical) = path.canonicalize() else {
            continue;
        };
        if !roots.iter().any(|r| canonical.starts_with(r)) {
            return Err(format!(
                "{} is outside the include directories; glint reads only inside them (add one with -I)",
                canonical.display()
            ));
        }
        return Ok(path);
    }
    Err("no such file in the including file's directory or the include directories".into())
}

/// Reads every file the inputs `#include` from a live directive (one the preprocessor
/// reaches: not inside `#if 0`), transitively, into `files`, confined to the include roots and
/// under [`source`]'s limits: each file at most `MAX_SOURCE_BYTES`, the program's included
/// files together at most `MAX_INCLUDED_BYTES` and `MAX_INCLUDED_FILES`. Returns the
/// problems found, each at its directive.
///
/// It preprocesses the inputs with the files read so far, reads what the live directives then
/// name, and repeats until no directive names a file it has not read (once per level of
/// nesting); a program without `#include` costs one text search.
pub fn load_includes(files: &mut Files, inputs: &[Input], options: &Options) -> Vec<Diagnostic> {
    if !inputs
        .iter()
        .any(|i| files.get(i.file).text.contains("include"))
    {
        return Vec::new();
    }
    let roots = include_roots(files, inputs, options);
    let mut failed: HashMap<String, String> = HashMap::new();
    let mut total: u64 = 0;
    let mut count = 0;
    loop {
        let wanted: std::cell::RefCell<Vec<String>> = std::cell::RefCell::new(Vec::new());
        let resolver = |name: &str, includer: FileId| -> Result<(FileId, String), String> {
            let path = resolve_include(files, includer, name, options, &roots)?;
            let shown = path.display().to_string();
            if let Some((id, f)) = files.iter().find(|(_, f)| f.name == shown) {
                return Ok((id, f.text.clone()));
            }
            if let Some(why) = failed.get(&shown) {
                return Err(why.clone());
            }
            let mut w = wanted.borrow_mut();
            if !w.contains(&shown) {
                w.push(shown);
            }
            Err("not read yet".into())
        };
        let mut diags = Vec::new();
        for input in inputs {
            pp::preprocess_with(
                input.file,
                &files.get(input.file).text,
                input.stage,
                &options.defines,
                &resolver,
                &mut diags,
            );
        }
        let wanted = wanted.into_inner();
        if wanted.is_empty() {
            // Only the include problems: the lowering reports everything else.
            diags.retain(|d| matches!(d.code, "E0122" | "E0123"));
            return diags;
        }
        for shown in wanted {
            let why = if count >= source::MAX_INCLUDED_FILES {
                Some(format!(
                    "the program includes more than {} files",
                    source::MAX_INCLUDED_FILES
                ))
            } else {
                match source::read_source(std::path::Path::new(&shown)) {
                    Ok(text) if total + text.len() as u64 > source::MAX_INCLUDED_BYTES => {
                        Some(format!(
                            "the program's included files come to over {} bytes",
                            source::MAX_INCLUDED_BYTES
                        ))
                    }
                    Ok(text) => {
                        total += text.len() as u64;
                        count += 1;
                        files.add(shown.clone(), text);
                        None
                    }
                    Err(e) => Some(e.to_string()),
                }
            };
            if let Some(why) = why {
                failed.insert(shown, why);
            }
        }
    }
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
    pub binding: u32,
    pub buffer: bool,
    pub stages: Vec<Stage>,
    pub span: Span,
}

/// A combined sampler, split in two.
#[derive(Clone, Debug)]
pub struct Sampler {
    pub name: String,
    /// The GLSL type the user wrote (`sampler2D`).
    pub ty: String,
    pub texture_binding: u32,
    pub sampler_binding: u32,
    /// The names glint gives the texture and the sampler.
    pub texture_name: String,
    pub sampler_name: String,
    pub comparison: bool,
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
    // Canonicalizing the roots costs system calls: only a program that includes pays them.
    let roots = std::cell::OnceCell::new();
    let resolver = |name: &str, includer: FileId| -> Result<(FileId, String), String> {
        let roots = roots.get_or_init(|| include_roots(files, inputs, options));
        let path = resolve_include(files, includer, name, options, roots)?;
        let shown = path.display().to_string();
        files
            .iter()
            .find(|(_, f)| f.name == shown)
            .map(|(id, f)| (id, f.text.clone()))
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
            && pre
                .extensions
                .iter()
                .any(|(n, b, _)| n == "GL_EXT_frag_depth" && b != "disable");
        // Whether the token before is a built-in type (`float patch` declares a name).
        let mut after_type = false;
        for t in &mut tokens {
            let declared = std::mem::replace(
                &mut after_type,
                t.kind == Kind::Ident && crate::types::is_builtin_type(&t.text),
            );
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
                Kind::Ident if declared && reserved::reserved_in(&t.text, pre.version) => diags.push(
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
                    if t.text.contains("__") {
                        double_underscore.push((t.text.to_string(), t.span));
                    }
                    reserved::rename_one(t, pre.version, shown_names);
                }
                _ => {}
            }
        }
        if struct_seen {
            tokens = opaque_members::split(tokens, shown_names);
        }
        let gpu_shader5 = pre.extensions.iter().any(|(n, b, _)| {
            (n == "GL_ARB_gpu_shader5" || n == "GL_EXT_gpu_shader5") && b != "disable"
        });
        let dynamic = sampler_arrays::Dynamic::of(pre.version, gpu_shader5);
        tokens = sampler_arrays::split(tokens, dynamic, shown_names, &mut diags);
        tokens = texture_forms::lower(tokens);
        let eof = Span::new(input.file, text.len(), text.len());
        let items = parse::parse(&tokens, eof, &mut diags);
        stages.push(StageCx {
            input: *input,
            version: pre.version,
            toks: tokens,
            items,
            info: StageInfo::default(),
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

#[derive(Default)]
struct StageInfo {
    consts: HashMap<Text, i64>,
    /// Struct name -> (members, item index, span of the name).
    structs: Vec<StructInfo>,
    uniforms: Vec<UniformDecl>,
    samplers: Vec<SamplerDecl>,
    io: Vec<IoDecl>,
    /// Interface blocks of stage inputs or outputs, their members flattened into `io`.
    io_blocks: Vec<IoBlock>,
    /// The names of the functions the stage declares (a set: a program may have thousands).
    functions: HashSet<Text>,
    /// Uniform blocks: name, instance, members (name, type, span).
    blocks: Vec<BlockInfo>,
    frag_color: Option<Span>,
    frag_data: Vec<(u32, Span)>,
    writes_position: bool,
    /// The first use of `gl_PointSize` (vertex stage): kept in a private variable.
    point_size: Option<Span>,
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
    binding: Option<u32>,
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

const COMPAT_BUILTINS: &[&str] = &[
    "gl_Vertex",
    "gl_Normal",
    "gl_Color",
    "gl_SecondaryColor",
    "gl_MultiTexCoord0",
    "gl_MultiTexCoord1",
    "gl_MultiTexCoord2",
    "gl_MultiTexCoord3",
    "gl_MultiTexCoord4",
    "gl_MultiTexCoord5",
    "gl_MultiTexCoord6",
    "gl_MultiTexCoord7",
    "gl_FogCoord",
    "gl_ModelViewMatrix",
    "gl_ProjectionMatrix",
    "gl_ModelViewProjectionMatrix",
    "gl_NormalMatrix",
    "gl_TextureMatrix",
    "gl_ModelViewMatrixInverse",
    "gl_FrontColor",
    "gl_BackColor",
    "gl_TexCoord",
    "gl_LightSource",
    "gl_FrontMaterial",
    "gl_LightModel",
    "gl_FogFragCoord",
    "gl_ClipVertex",
    "ftransform",
];

/// Every legacy texture function: its name, its modern name, and whether its result was a
/// vec4 that the modern call returns as a float (the shadow functions).
const TEXTURE_FUNCTIONS: &[(&str, &str, bool)] = &[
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

/// `vec2(1.0, 2.0, 3.0)`: a vector constructor given more literal scalars than it has
/// components (naga drops the extra ones; GLSL rejects them).
fn literal_constructor_overflow(name: &str, toks: &[Token], open: usize) -> bool {
    let Some(Ty::Vector(_, n)) = Ty::from_name(name, |_| false) else {
        return false;
    };
    let mut args = 1;
    let mut i = open + 1;
    while let Some(t) = toks.get(i) {
        match &*t.text {
            ")" => return args > n as usize,
            "," => args += 1,
            "-" | "+" => {}
            _ if matches!(t.kind, Kind::Int | Kind::Float) || t.is("true") || t.is("false") => {}
            _ => return false,
        }
        i += 1;
    }
    false
}

/// Whether `io` can be a stage input or output of `stage` (reported where not).
fn io_ok(io: &IoDecl, stage: Stage, diags: &mut Vec<Diagnostic>) -> bool {
    let (name, ty, span) = (io.shown(), &io.ty, io.span);
    let first = io.location.unwrap_or(0);
    if u64::from(first) + u64::from(ty.location_count()) > u64::from(MAX_LOCATION) + 1 {
        diags.push(
            Diagnostic::error(
                "E0327",
                format!(
                    "'{name}' of type {ty} takes {} locations from location {first}; glint takes locations 0 to {MAX_LOCATION}",
                    ty.location_count()
                ),
            )
            .at(span, "too many locations"),
        );
        return false;
    }
    let interpolation = io.interpolation.as_deref();
    let output = io.output;
    let integer = matches!(ty.scalar(), Some(Scalar::Int | Scalar::Uint));
    let problem = if matches!(ty, Ty::Struct(_) | Ty::Opaque(_))
        || matches!(ty, Ty::Array(e, _) if matches!(**e, Ty::Struct(_)))
    {
        (
            "E0319",
            format!("'{name}': stage inputs and outputs of type '{ty}' are not supported"),
            "struct or opaque interface variable",
        )
    } else if ty.scalar() == Some(Scalar::Bool) {
        (
            "E0320",
            format!("'{name}': stage inputs and outputs cannot be bool"),
            "bool interface variable",
        )
    } else if integer && stage == Stage::Fragment && !output && interpolation != Some("flat") {
        (
            "E0321",
            format!("integer fragment input '{name}' must be qualified 'flat'"),
            "integers are not interpolated",
        )
    } else {
        return true;
    };
    diags.push(Diagnostic::error(problem.0, problem.1).at(span, problem.2));
    false
}

fn tok_span(toks: &[Token], r: &std::ops::Range<usize>) -> Span {
    let first = toks[r.start].span;
    let last = toks[r.end.max(r.start + 1) - 1].span;
    first.to(last)
}

impl StageCx {
    fn err(&self, d: Diagnostic, diags: &mut Vec<Diagnostic>) {
        diags.push(d);
    }

    /// A function declared and called but defined nowhere in the stage is a link error (as
    /// glslang's "No function definition (body) found"), at the first call and the declaration.
    fn check_undefined_functions(&self, diags: &mut Vec<Diagnostic>) {
        let mut declared: Vec<(&Text, usize)> = Vec::new();
        let mut defined: HashSet<&Text> = HashSet::new();
        let mut bodies = Vec::new();
        for item in &self.items {
            if let Item::Function(f) = item {
                match &f.body {
                    Some(b) => {
                        defined.insert(&f.name);
                        bodies.push(b.clone());
                    }
                    None => declared.push((&f.name, f.name_tok)),
                }
            }
        }
        for (name, decl) in declared {
            if defined.contains(name) {
                continue;
            }
            let call = bodies.iter().flat_map(Clone::clone).find(|&i| {
                self.toks[i].text == *name && self.toks.get(i + 1).is_some_and(|t| t.is("("))
            });
            if let Some(call) = call {
                diags.push(
                    Diagnostic::error(
                        "E0407",
                        format!("function '{name}' is called but never defined"),
                    )
                    .at(self.toks[call].span, "called here")
                    .also(self.toks[decl].span, "declared here, without a body")
                    .note("define it in this shader: glint links one file per stage"),
                );
            }
        }
    }

    /// The value of the constant integer expression `range` (integer literals and integer
    /// `const`s declared before), or why it has none.
    fn const_eval(&self, range: &std::ops::Range<usize>) -> Result<i64, consteval::EvalError> {
        consteval::eval(&self.toks[range.clone()], "constant expression", |t| {
            self.info
                .consts
                .get(&t.text)
                .copied()
                .ok_or_else(|| format!("'{}' is not a constant integer", t.text))
        })
    }

    /// The value of `layout(key = N)` in `quals`, range-checked: `None` when there is no such
    /// qualifier, and `None` with an error at the value in `diags` when it is not a constant
    /// integer in `0..=max`.
    fn layout_u32(
        &self,
        quals: &Qualifiers,
        key: &str,
        max: u32,
        diags: &mut Vec<Diagnostic>,
    ) -> Option<u32> {
        let r = quals.layout_value(key)?;
        let span = tok_span(&self.toks, r);
        let error = match self.const_eval(r) {
            Ok(v) if (0..=i64::from(max)).contains(&v) => return Some(v as u32),
            Ok(v) => Diagnostic::error(
                "E0327",
                format!("layout({key} = {v}) is out of range: it must be from 0 to {max}"),
            )
            .at(span, "out of range"),
            Err(e) => Diagnostic::error(
                "E0328",
                format!("layout({key} = ...) must be a constant integer expression"),
            )
            .at(self.eval_error_span(r, &e), e.message),
        };
        diags.push(error);
        None
    }

    fn array_len(&self, dim: &ArrayDim) -> Result<u32, Diagnostic> {
        let span = tok_span(&self.toks, &dim.range);
        if dim.size.is_empty() {
            return Err(Diagnostic::error("E0301", "array size is missing")
                .at(span, "this array needs a size"));
        }
        match self.const_eval(&dim.size) {
            Ok(n) if n > 0 && n <= 1 << 20 => Ok(n as u32),
            Ok(n) => Err(Diagnostic::error(
                "E0302",
                format!("array size must be positive and at most 1048576, found {n}"),
            )
            .at(span, "here")),
            Err(e) => Err(Diagnostic::error(
                "E0303",
                "array size must be a constant integer expression",
            )
            .at(self.eval_error_span(&dim.size, &e), e.message)),
        }
    }

    /// Where an evaluation error in the expression `range` points: the token it names, or the
    /// whole expression when it ended too early.
    fn eval_error_span(&self, range: &std::ops::Range<usize>, e: &consteval::EvalError) -> Span {
        if range.start + e.at < range.end {
            self.toks[range.start + e.at].span
        } else {
            tok_span(&self.toks, range)
        }
    }

    fn resolve(&self, ty: &TypeSpec, dims: &[ArrayDim]) -> Result<Ty, Diagnostic> {
        let structs = &self.info.structs;
        let mut t =
            Ty::from_name(&ty.name, |n| structs.iter().any(|s| &*s.0 == n)).ok_or_else(|| {
                Diagnostic::error("E0304", format!("unknown type '{}'", ty.name))
                    .at(self.toks[ty.name_tok].span, "not a type")
            })?;
        if matches!(
            t,
            Ty::Scalar(Scalar::Double) | Ty::Vector(Scalar::Double, _)
        ) || (ty.name.starts_with("dmat"))
        {
            return Err(Diagnostic::error(
                "E0305",
                format!(
                    "'{}' (double precision) is not supported by glint's targets",
                    ty.name
                ),
            )
            .at(self.toks[ty.name_tok].span, "WGSL has no f64"));
        }
        for d in ty.array.iter().rev().chain(dims.iter().rev()) {
            t = Ty::Array(Box::new(t), self.array_len(d)?);
        }
        Ok(t)
    }

    /// Gathers what lowering needs to know, and reports what the version forbids.
    fn collect(&mut self, diags: &mut Vec<Diagnostic>) {
        let stage = self.input.stage;
        let v = self.version;
        let items = std::mem::take(&mut self.items);
        for (idx, item) in items.iter().enumerate() {
            match item {
                Item::Struct(s) => self.collect_struct(s, idx, diags),
                Item::Var(var) => {
                    if let Some(def) = &var.ty.def {
                        self.collect_struct(def, idx, diags);
                    }
                    self.collect_var(var, idx, diags);
                }
                Item::Function(f) => {
                    if !self.info.functions.contains(&f.name) {
                        self.info.functions.insert(f.name.clone());
                    }
                    if f.name.starts_with("gl_") {
                        self.err(
                            Diagnostic::error(
                                "E0306",
                                format!("'{}': names beginning with 'gl_' are reserved", f.name),
                            )
                            .at(self.toks[f.name_tok].span, "reserved name"),
                            diags,
                        );
                    }
                }
                Item::Block(b) => self.collect_block(b, idx, diags),
                _ => {}
            }
        }
        self.items = items;
        self.check_undefined_functions(diags);
        // Built-ins used anywhere.
        let mut precision_float = false;
        let mut checked_precision = !(v.is_es() && stage == Stage::Fragment);
        for (i, t) in self.toks.iter().enumerate() {
            // Only a GLSL ES fragment shader needs a default float precision.
            if !checked_precision && !precision_float {
                if t.is("precision") && self.toks.get(i + 2).is_some_and(|t| t.is("float")) {
                    precision_float = true;
                }
                let qualified = i > 0
                    && (parse::is_precision(&self.toks[i - 1].text)
                        || self.toks[i - 1].is("precision"));
                let float_type = || {
                    matches!(Ty::from_name(&t.text, |_| false),
                        Some(ty) if ty.scalar() == Some(Scalar::Float) && !ty.is_opaque())
                };
                if !precision_float && !qualified && float_type() {
                    checked_precision = true;
                    diags.push(
                        Diagnostic::error("E0307", format!("'{}' has no precision: a GLSL ES fragment shader needs a default precision for float", t.text))
                            .at(t.span, "no precision qualifier")
                            .note("add 'precision mediump float;' (or highp) at the top of the shader"),
                    );
                }
            }
            if !t.is_ident() || (i > 0 && self.toks[i - 1].is(".")) {
                continue;
            }
            // Every name below starts with one of these bytes (vector constructors too).
            if !matches!(
                t.text.as_bytes()[0],
                b'f' | b't' | b'd' | b'g' | b'v' | b'i' | b'u' | b'b' | b's'
            ) {
                continue;
            }
            match &*t.text {
                "float"
                    if !v.has_implicit_conversions()
                        && self.toks.get(i + 1).is_some_and(Token::is_ident)
                        && self.toks.get(i + 2).is_some_and(|t| t.is("="))
                        && self.toks.get(i + 3).is_some_and(|t| t.kind == Kind::Int)
                        && self.toks.get(i + 4).is_some_and(|t| t.is(";") || t.is(",")) =>
                {
                    let lit = &self.toks[i + 3];
                    diags.push(
                        Diagnostic::error("E0325", format!("cannot initialise 'float {}' with the int '{}': {v} has no implicit conversions", self.toks[i + 1].text, lit.text))
                            .at(lit.span, "an int")
                            .note(format!("write '{}.0'", lit.text)),
                    );
                }
                "texture" | "textureProj" | "textureLod" | "textureProjLod" | "textureGrad"
                | "textureOffset" | "texelFetch" | "textureSize"
                    if !v.at_least(130, 300)
                        && self.toks.get(i + 1).is_some_and(|t| t.is("("))
                        && !self.info.functions.contains(t.text.as_str()) =>
                {
                    diags.push(
                        Diagnostic::error("E0326", format!("'{}' is not available in {v}", t.text))
                            .at(t.span, "needs GLSL 130 or GLSL ES 300")
                            .note("use texture2D, textureCube and their friends"),
                    );
                }
                "discard" if stage != Stage::Fragment => diags.push(
                    Diagnostic::error("E0322", format!("'discard' is only allowed in a fragment shader, not in a {stage} shader"))
                        .at(t.span, "not a fragment shader"),
                ),
                name if self.toks.get(i + 1).is_some_and(|n| n.is("(")) && literal_constructor_overflow(name, &self.toks, i + 1) => {
                    diags.push(
                        Diagnostic::error("E0323", format!("too many arguments to the '{name}' constructor"))
                            .at(t.span, "more components than the type has"),
                    );
                }
                "gl_Position" | "gl_PointSize" | "gl_VertexID" | "gl_InstanceID" if stage == Stage::Fragment => diags.push(
                    Diagnostic::error("E0332", format!("'{}' is a vertex shader built-in, and this is a fragment shader", t.text))
                        .at(t.span, "vertex stage only")
                        .note("the stage comes from the file's extension (.vert, .frag) or -S; is this file compiled as the right stage?"),
                ),
                "gl_FragCoord" | "gl_FrontFacing" | "gl_FragDepth" | "gl_FragColor" | "gl_FragData" | "gl_PointCoord" if stage == Stage::Vertex => diags.push(
                    Diagnostic::error("E0332", format!("'{}' is a fragment shader built-in, and this is a vertex shader", t.text))
                        .at(t.span, "fragment stage only")
                        .note("the stage comes from the file's extension (.vert, .frag) or -S; is this file compiled as the right stage?"),
                ),
                "gl_Position" => self.info.writes_position = true,
                // Its redeclaration, `out float gl_ClipDistance[N];`.
                "gl_ClipDistance" if i > 0 && self.toks[i - 1].is("float") => {}
                "gl_ClipDistance" if stage == Stage::Vertex => {
                    let index = match (self.toks.get(i + 1), self.toks.get(i + 2), self.toks.get(i + 3)) {
                        (Some(o), Some(n), Some(c)) if o.is("[") && n.kind == Kind::Int && c.is("]") => {
                            parse_int(&n.text).and_then(|k| u32::try_from(k).ok())
                        }
                        _ => None,
                    };
                    let used = self.info.clip_used.get_or_insert((t.span, 0, false));
                    match index {
                        Some(k) => used.1 = used.1.max(k.saturating_add(1)),
                        None => used.2 = true,
                    }
                }
                "gl_ClipDistance" | "gl_CullDistance" => diags.push(
                    Diagnostic::error("E0329", format!("'{}' has no WGSL form here", t.text))
                        .at(t.span, "not a vertex output")
                        .note(if t.is("gl_CullDistance") {
                            "WGSL has no cull distances: discard in the fragment shader instead"
                        } else {
                            "WGSL's clip distances are vertex outputs only: pass the value to the fragment shader in a varying of your own"
                        }),
                ),
                "gl_PointSize" if stage == Stage::Vertex && self.info.point_size.is_none() => {
                    self.info.point_size = Some(t.span);
                    diags.push(
                        Diagnostic::warning("W0303", "gl_PointSize has no WGSL form: WebGPU draws every point one pixel wide")
                            .at(t.span, "kept in a private variable, which nothing reads")
                            .note("to draw larger points in WebGPU, draw each one as a quad (two triangles) of the size you want"),
                    );
                }
                "gl_PointCoord" if stage == Stage::Fragment => diags.push(
                    Diagnostic::error("E0329", "gl_PointCoord has no WGSL form: WebGPU has no point sprites")
                        .at(t.span, "a point's own coordinate")
                        .note("draw each point as a quad and pass the corner's coordinate (0 to 1) as a varying; read that instead"),
                ),
                "gl_SamplePosition" if stage == Stage::Fragment => diags.push(
                    Diagnostic::error("E0329", "gl_SamplePosition has no WGSL form: WebGPU gives a sample's index, not its position")
                        .at(t.span, "the sample's position in the pixel")
                        .note("the standard sample positions of WebGPU's 4x multisampling are fixed: index a constant table of them with gl_SampleID"),
                ),
                "gl_FragColor" | "gl_FragData" if stage == Stage::Fragment => {
                    if !v.has_legacy_builtins() {
                        diags.push(
                            Diagnostic::error("E0308", format!("'{}' is not available in {v}", t.text))
                                .at(t.span, "removed in GLSL 420 core and GLSL ES 300")
                                .note("declare an output ('out vec4 fragColor;') and write to it"),
                        );
                    } else if t.is("gl_FragColor") {
                        if self.info.frag_color.is_none() && v.at_least(130, 300) {
                            diags.push(
                                Diagnostic::warning("W1006", "'gl_FragColor' is deprecated since GLSL 130")
                                    .at(t.span, "deprecated")
                                    .note("declare 'out vec4 fragColor;' and write to it"),
                            );
                        }
                        self.info.frag_color.get_or_insert(t.span);
                    } else {
                        match (self.toks.get(i + 1), self.toks.get(i + 2), self.toks.get(i + 3)) {
                            (Some(o), Some(n), Some(c))
                                if o.is("[") && n.kind == Kind::Int && c.is("]") =>
                            {
                                match parse_int(&n.text) {
                                    Some(k @ 0..=7) => self.info.frag_data.push((k as u32, t.span)),
                                    _ => diags.push(
                                        Diagnostic::error("E0331", format!("gl_FragData index {} is out of range", n.text))
                                            .at(n.span, "out of range")
                                            .note("gl_FragData has gl_MaxDrawBuffers elements; glint gives 8 (WebGPU's maxColorAttachments): indices 0 to 7"),
                                    ),
                                }
                            }
                            _ => diags.push(
                                Diagnostic::error("E0309", "gl_FragData must be indexed with a constant integer")
                                    .at(t.span, "glint maps each element to its own output"),
                            ),
                        }
                    }
                }
                name if (name.starts_with("gl_") || name == "ftransform") && COMPAT_BUILTINS.contains(&name) => diags.push(
                    Diagnostic::error("E0310", format!("compatibility-profile built-in '{name}' is not supported"))
                        .at(t.span, "fixed-function state")
                        .note("declare a vertex input or a uniform for it and set it from the application"),
                ),
                name if v.has_legacy_builtins()
                    && v.at_least(130, 300)
                    && texture_function(name).is_some()
                    && !self.info.functions.contains(name)
                    && self.toks.get(i + 1).is_some_and(|t| t.is("(")) =>
                {
                    diags.push(
                        Diagnostic::warning("W1006", format!("'{name}' is deprecated since GLSL 130"))
                            .at(t.span, "deprecated")
                            .note(format!("use '{}'", texture_function(name).map_or("texture", |f| f.0))),
                    );
                }
                name if !v.has_legacy_builtins()
                    && texture_function(name).is_some()
                    && !self.info.functions.contains(name)
                    && self.toks.get(i + 1).is_some_and(|t| t.is("(")) =>
                {
                    diags.push(
                        Diagnostic::error("E0311", format!("'{name}' is not available in {v}"))
                            .at(t.span, "removed in GLSL 420 core and GLSL ES 300")
                            .note(format!("use '{}'", texture_function(name).map_or("texture", |f| f.0))),
                    );
                }
                _ => {}
            }
        }
        if let (Some(c), Some(d)) = (self.info.frag_color, self.info.frag_data.first()) {
            diags.push(
                Diagnostic::error(
                    "E0312",
                    "a shader may not write both gl_FragColor and gl_FragData",
                )
                .at(d.1, "gl_FragData used here")
                .also(c, "gl_FragColor used here"),
            );
        }
    }

    fn collect_struct(&mut self, s: &parse::StructDef, idx: usize, diags: &mut Vec<Diagnostic>) {
        let mut members = Vec::new();
        for m in &s.members {
            for d in &m.decls {
                match self.resolve(&m.ty, &d.array) {
                    Ok(t) => members.push((d.name.clone(), t)),
                    Err(e) => diags.push(e),
                }
            }
        }
        if let Some((name, tok)) = &s.name {
            self.info
                .structs
                .push((name.clone(), members, idx, self.toks[*tok].span));
        }
    }

    fn collect_block(&mut self, b: &BlockDecl, idx: usize, diags: &mut Vec<Diagnostic>) {
        let storage = b.quals.storage();
        if matches!(storage, Some(Storage::In | Storage::Out)) && &*b.name != "gl_PerVertex" {
            self.collect_io_block(b, idx, storage == Some(Storage::Out), diags);
            return;
        }
        let mut members = Vec::new();
        let last = b.members.len().saturating_sub(1);
        for (mi, m) in b.members.iter().enumerate() {
            for d in &m.decls {
                // A buffer's last member may be a runtime-sized array: `float data[];`.
                let runtime = storage == Some(Storage::Buffer)
                    && mi == last
                    && d.array.first().is_some_and(|a| a.size.is_empty());
                if runtime {
                    match self.resolve(&m.ty, &d.array[1..]) {
                        Ok(t) => members.push((
                            d.name.clone(),
                            Ty::Array(Box::new(t), 0),
                            self.toks[d.name_tok].span,
                        )),
                        Err(e) => diags.push(e),
                    }
                    continue;
                }
                match self.resolve(&m.ty, &d.array) {
                    Ok(t) => members.push((d.name.clone(), t, self.toks[d.name_tok].span)),
                    Err(e) => diags.push(e),
                }
            }
        }
        if storage == Some(Storage::Uniform) {
            self.info.blocks.push((
                b.name.clone(),
                b.instance.as_ref().map(|i| i.name.clone()),
                members,
            ));
        }
    }

    /// An `in`/`out` block: its members become stage inputs or outputs of their own.
    fn collect_io_block(
        &mut self,
        b: &BlockDecl,
        idx: usize,
        output: bool,
        diags: &mut Vec<Diagnostic>,
    ) {
        let stage = self.input.stage;
        let v = self.version;
        let span = self.toks[b.name_tok].span;
        let error = |message: String, label: &str| {
            Diagnostic::error("E0313", message).at(span, label.to_string())
        };
        if v.is_es() || v.number < 150 {
            diags.push(error(
                format!("interface blocks for stage inputs and outputs are not available in {v}"),
                "needs desktop GLSL 150 or later",
            ));
            return;
        }
        if (stage == Stage::Vertex) != output {
            diags.push(error(
                format!(
                    "'{}' block in a {stage} shader: vertex inputs and fragment outputs cannot be blocks",
                    if output { "out" } else { "in" }
                ),
                "not allowed here",
            ));
            return;
        }
        if b.instance.as_ref().is_some_and(|i| !i.array.is_empty()) {
            diags.push(error(
                format!("arrays of interface block '{}' are not supported", b.name),
                "array of blocks",
            ));
            return;
        }
        if let Some((q, tok)) = &b.quals.interpolation {
            diags.push(
                Diagnostic::error(
                    "E0313",
                    format!("'{q}' cannot qualify an interface block, only its members"),
                )
                .at(self.toks[*tok].span, "on the block"),
            );
            return;
        }
        let mut location = self.layout_u32(&b.quals, "location", MAX_LOCATION, diags);
        let mut members = Vec::new();
        for m in &b.members {
            let interpolation = m.quals.interpolation.as_ref().map(|i| i.0.clone());
            if let Some(l) = self.layout_u32(&m.quals, "location", MAX_LOCATION, diags) {
                location = Some(l);
            }
            for d in &m.decls {
                let ty = match self.resolve(&m.ty, &d.array) {
                    Ok(t) => t,
                    Err(e) => {
                        diags.push(e);
                        continue;
                    }
                };
                let name = Text::from(format!("{}__{}", b.name, d.name));
                // Members after one with a location take the locations that follow.
                let next = location.map(|l| l.saturating_add(ty.location_count()));
                let io = IoDecl {
                    name: name.clone(),
                    shown: Some(format!("{}.{}", b.name, d.name)),
                    ty: ty.clone(),
                    output,
                    interpolation: interpolation.clone(),
                    location,
                    span: self.toks[d.name_tok].span,
                    item: idx,
                    decl: members.len(),
                };
                if !io_ok(&io, stage, diags) {
                    continue;
                }
                members.push((d.name.clone(), name, ty));
                self.info.io.push(io);
                location = next;
            }
        }
        self.info.io_blocks.push(IoBlock {
            name: b.name.clone(),
            span,
            instance: b.instance.as_ref().map(|i| i.name.clone()),
            members,
        });
    }

    /// How many clip distances the vertex stage writes: the redeclared size, else the largest
    /// constant index used plus one.
    fn clip_distances(&self) -> Option<u32> {
        let (_, used, _) = self.info.clip_used?;
        Some(self.info.clip_declared.unwrap_or(used))
    }

    /// The clip distances' checks, once the stage is collected: a size to give them, within
    /// WebGPU's 8, and the device feature they need.
    fn check_clip_distances(&self, diags: &mut Vec<Diagnostic>) {
        let Some((span, used, dynamic)) = self.info.clip_used else {
            return;
        };
        if dynamic && self.info.clip_declared.is_none() {
            diags.push(
                Diagnostic::error("E0335", "gl_ClipDistance is indexed with a value that is not a constant, and has no size")
                    .at(span, "how many clip distances?")
                    .note("redeclare it with its size: 'out float gl_ClipDistance[2];'"),
            );
            return;
        }
        let n = self.info.clip_declared.unwrap_or(used);
        if n > MAX_CLIP_DISTANCES || n < used {
            diags.push(
                Diagnostic::error("E0335", format!("{} clip distances: WebGPU has at most {MAX_CLIP_DISTANCES}, and every index must be below the size", n.max(used)))
                    .at(span, "here"),
            );
            return;
        }
        diags.push(
            Diagnostic::warning("W0306", "gl_ClipDistance needs WebGPU's optional 'clip-distances' feature")
                .at(span, format!("{n} clip distance{}", if n == 1 { "" } else { "s" }))
                .note("the WGSL says 'enable clip_distances;': request wgpu::Features::CLIP_DISTANCES when creating the device (adapters without it refuse the shader)"),
        );
    }

    fn collect_var(&mut self, var: &VarDecl, idx: usize, diags: &mut Vec<Diagnostic>) {
        let stage = self.input.stage;
        let v = self.version;
        if builtin_redeclaration(var, stage) {
            // Dropped from the lowered source: naga knows the built-in as declared.
            if let Some(dim) = var.decls[0]
                .array
                .first()
                .filter(|_| var.decls[0].name == "gl_ClipDistance")
            {
                match self.array_len(dim) {
                    Ok(n) => self.info.clip_declared = Some(n),
                    Err(e) => diags.push(e),
                }
            }
            return;
        }
        for d in &var.decls {
            let note = match &*d.name {
                "gl_FragCoord" => Some("glint keeps 'in vec4 gl_FragCoord;' with at most origin_upper_left: WebGPU's fragment coordinates have their origin at the top left and pixel centers at .5, so pixel_center_integer (and the GL default origin, bottom left) have no form here"),
                "gl_FragDepth" => Some("glint keeps 'out float gl_FragDepth;', with or without a depth layout qualifier (depth_any, depth_greater, depth_less, depth_unchanged)"),
                "gl_ClipDistance" => Some("glint keeps 'out float gl_ClipDistance[N];' in a vertex shader: WGSL's clip distances are vertex outputs"),
                "gl_CullDistance" => Some("WGSL has no cull distances: discard in the fragment shader instead"),
                _ => None,
            };
            if let Some(note) = note {
                diags.push(
                    Diagnostic::error(
                        "E0330",
                        format!(
                            "this redeclaration of the built-in '{}' is not supported",
                            d.name
                        ),
                    )
                    .at(self.toks[d.name_tok].span, "redeclared here")
                    .note(note),
                );
            } else if d.name.starts_with("gl_") {
                diags.push(
                    Diagnostic::error(
                        "E0306",
                        format!("'{}': names beginning with 'gl_' are reserved", d.name),
                    )
                    .at(self.toks[d.name_tok].span, "reserved name"),
                );
            }
        }
        let Some((storage, stok)) = var.quals.storage else {
            return;
        };
        let stok_span = self.toks[stok].span;
        match storage {
            Storage::Const => {
                let is_int = matches!(&*var.ty.name, "int" | "uint");
                for d in &var.decls {
                    if let (true, Some(init)) = (is_int && d.array.is_empty(), &d.init) {
                        if let Ok(value) = self.const_eval(init) {
                            self.info.consts.insert(d.name.clone(), value);
                        }
                    }
                }
            }
            Storage::Uniform => {
                for d in &var.decls {
                    let ty = match self.resolve(&var.ty, &d.array) {
                        Ok(t) => t,
                        Err(e) => {
                            diags.push(e);
                            continue;
                        }
                    };
                    let span = self.toks[d.name_tok].span;
                    if ty.is_opaque() {
                        if matches!(ty, Ty::Array(..)) {
                            diags.push(
                                Diagnostic::error(
                                    "E0314",
                                    format!("arrays of samplers ('{}') are not supported", d.name),
                                )
                                .at(span, "sampler array"),
                            );
                            continue;
                        }
                        if split_sampler(&var.ty.name).is_none() {
                            let note = match var.ty.name.as_str() {
                                "samplerBuffer" | "isamplerBuffer" | "usamplerBuffer" => "WGSL has no buffer textures: read a storage buffer instead",
                                _ => "glint splits combined samplers of 1D, 2D, 3D, cube and 2D and cube array textures (and lowers rectangle, 1D shadow and 1D array ones to 2D forms)",
                            };
                            diags.push(
                                Diagnostic::error(
                                    "E0315",
                                    format!("uniform type '{}' is not supported", var.ty.name),
                                )
                                .at(self.toks[var.ty.name_tok].span, "no WGSL form")
                                .note(note),
                            );
                            continue;
                        }
                        let binding = self.layout_u32(&var.quals, "binding", MAX_BINDING, diags);
                        self.info.samplers.push(SamplerDecl {
                            name: d.name.clone(),
                            ty: var.ty.name.clone(),
                            binding,
                            span,
                        });
                        continue;
                    }
                    let init = d.init.as_ref().map(|r| {
                        self.toks[r.clone()]
                            .iter()
                            .map(|t| &*t.text)
                            .collect::<Vec<_>>()
                            .join(" ")
                    });
                    self.info.uniforms.push(UniformDecl {
                        name: d.name.clone(),
                        ty,
                        span,
                        init,
                        item: idx,
                    });
                }
            }
            Storage::Attribute | Storage::Varying | Storage::In | Storage::Out => {
                let word = &*self.toks[stok].text;
                let legacy = matches!(storage, Storage::Attribute | Storage::Varying);
                if legacy && !v.has_attribute_varying() {
                    diags.push(
                        Diagnostic::error("E0316", format!("'{word}' is a reserved word in {v}"))
                            .at(stok_span, "removed in GLSL ES 300")
                            .note(if storage == Storage::Attribute {
                                "use 'in'"
                            } else {
                                "use 'out' in the vertex shader and 'in' in the fragment shader"
                            }),
                    );
                    return;
                }
                if !legacy && !v.has_in_out_globals() {
                    diags.push(
                        Diagnostic::error(
                            "E0317",
                            format!("'{word}' at global scope is not available in {v}"),
                        )
                        .at(stok_span, "needs GLSL 130 or GLSL ES 300")
                        .note(
                            if stage == Stage::Vertex && storage == Storage::In {
                                "use 'attribute'"
                            } else {
                                "use 'varying'"
                            },
                        ),
                    );
                    return;
                }
                if storage == Storage::Attribute && stage != Stage::Vertex {
                    diags.push(
                        Diagnostic::error("E0318", "'attribute' declares vertex inputs and cannot be used in a fragment shader")
                            .at(stok_span, "not a vertex shader"),
                    );
                    return;
                }
                if legacy && v.at_least(130, 300) && !v.is_es() {
                    diags.push(
                        Diagnostic::warning(
                            "W1006",
                            format!("'{word}' is deprecated since GLSL 130"),
                        )
                        .at(stok_span, "deprecated")
                        .note(if storage == Storage::Attribute {
                            "use 'in'"
                        } else {
                            "use 'out' in the vertex shader and 'in' in the fragment shader"
                        }),
                    );
                }
                let output = match storage {
                    Storage::Out => true,
                    Storage::Varying => stage == Stage::Vertex,
                    _ => false,
                };
                let location = self.layout_u32(&var.quals, "location", MAX_LOCATION, diags);
                let interpolation = var.quals.interpolation.as_ref().map(|i| i.0.clone());
                for (k, d) in var.decls.iter().enumerate() {
                    let ty = match self.resolve(&var.ty, &d.array) {
                        Ok(t) => t,
                        Err(e) => {
                            diags.push(e);
                            continue;
                        }
                    };
                    let io = IoDecl {
                        name: d.name.clone(),
                        shown: None,
                        ty,
                        output,
                        interpolation: interpolation.clone(),
                        location: if k == 0 {
                            location
                        } else {
                            location.map(|l| l + k as u32)
                        },
                        span: self.toks[d.name_tok].span,
                        item: idx,
                        decl: k,
                    };
                    if io_ok(&io, stage, diags) {
                        self.info.io.push(io);
                    }
                }
            }
            _ => {}
        }
    }
}

/// WebGPU's `maxClipDistances` (and GL's minimum `gl_MaxClipDistances`).
const MAX_CLIP_DISTANCES: u32 = 8;

/// The largest `layout(location = N)` glint takes (GL's and WebGPU's limits are far lower; a
/// larger number is a typo or an attack, and location arithmetic stays far from overflow).
const MAX_LOCATION: u32 = 1023;
/// The largest `layout(binding = N)` glint takes.
const MAX_BINDING: u32 = 65535;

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

impl ProgramCx {
    fn new(stages: &[StageCx], options: &Options) -> Self {
        let vertex = stages.iter().find(|s| s.input.stage == Stage::Vertex);
        let clip_remap = vertex.is_some_and(|v| match options.clip_space {
            ClipSpace::Gl => true,
            ClipSpace::Native => false,
            ClipSpace::Auto => v.version.is_es() || v.version.number < 440,
        } && v.info.writes_position);
        let mut cx = ProgramCx {
            polyfill_inverse: options.polyfill_inverse,
            uniforms: Vec::new(),
            uniform_binding: None,
            block_name: String::new(),
            instance_name: String::new(),
            blocks: Vec::new(),
            samplers: Vec::new(),
            vertex_inputs: Vec::new(),
            varyings: Vec::new(),
            fragment_outputs: Vec::new(),
            locations: vec![HashMap::new(); stages.len()],
            block_members: Vec::new(),
            structs: Structs::new(),
            struct_home: HashMap::new(),
            frag_color_name: String::new(),
            frag_data_names: Vec::new(),
            clip_remap,
            generated: Vec::new(),
            sampler_param_suffix: String::new(),
        };
        cx.block_name = cx.fresh(stages, "Uniforms");
        cx.instance_name = cx.fresh(stages, "uniforms");
        cx.frag_color_name = cx.fresh(stages, "fragColor");
        cx.sampler_param_suffix = "_sampler".into();
        cx
    }

    /// `base`, or `base_`, `base__`, ... : a name no user identifier and no earlier generated
    /// name has.
    fn fresh(&mut self, stages: &[StageCx], base: &str) -> String {
        let mut name = base.to_string();
        while self.is_taken(stages, &name) {
            name.push('_');
        }
        self.generated.push(name.clone());
        name
    }

    fn is_taken(&self, stages: &[StageCx], name: &str) -> bool {
        self.generated.iter().any(|g| g == name)
            || stages
                .iter()
                .any(|s| s.toks.iter().any(|t| t.is_ident() && t.is(name)))
    }

    fn link(&mut self, stages: &[StageCx], diags: &mut Vec<Diagnostic>) {
        // Structs of both stages.
        for (si, s) in stages.iter().enumerate() {
            for (name, members, _, span) in &s.info.structs {
                match self.structs.get(name) {
                    Some(existing) if existing != members => {
                        let (hs, hspan) = self.struct_home[name];
                        let _ = hs;
                        diags.push(
                            Diagnostic::error(
                                "E0401",
                                format!("struct '{name}' is defined differently in the two stages"),
                            )
                            .at(*span, "this definition")
                            .also(hspan, "differs from this one"),
                        );
                    }
                    Some(_) => {}
                    None => {
                        self.structs.insert(name.clone(), members.clone());
                        self.struct_home.insert(name.clone(), (si, *span));
                    }
                }
            }
        }
        for s in stages {
            for (block, instance, members) in &s.info.blocks {
                for (name, ty, _) in members {
                    let known = self
                        .block_members
                        .iter()
                        .any(|m| m.block == *block && m.name == *name);
                    if !known && needs_std140_lowering(ty, &self.structs) {
                        self.block_members.push(BlockMember {
                            block: block.clone(),
                            instance: instance.clone(),
                            name: name.clone(),
                            ty: ty.clone(),
                        });
                    }
                }
            }
        }
        // The default block: vertex stage first, then what only later stages declare.
        let mut order: Vec<usize> = (0..stages.len()).collect();
        order.sort_by_key(|&i| stages[i].input.stage);
        // Uniform name -> index in `self.uniforms` (a program may declare thousands).
        let mut by_name: HashMap<String, usize> = self
            .uniforms
            .iter()
            .enumerate()
            .map(|(i, u)| (u.name.clone(), i))
            .collect();
        for &si in &order {
            let s = &stages[si];
            for u in &s.info.uniforms {
                if let Some(existing) = by_name.get(u.name.as_str()).map(|&i| &mut self.uniforms[i])
                {
                    if existing.ty != u.ty {
                        diags.push(
                            Diagnostic::error(
                                "E0402",
                                format!(
                                    "uniform '{}' is declared {} in one stage and {} in another",
                                    u.name, existing.ty, u.ty
                                ),
                            )
                            .at(u.span, format!("declared {} here", u.ty))
                            .also(existing.span, format!("declared {} here", existing.ty)),
                        );
                    } else if !existing.stages.contains(&s.input.stage) {
                        existing.stages.push(s.input.stage);
                    }
                    continue;
                }
                by_name.insert(u.name.to_string(), self.uniforms.len());
                self.uniforms.push(Uniform {
                    name: u.name.as_str().to_owned(),
                    storage: std140_storage(&u.ty, &self.structs),
                    ty: u.ty.clone(),
                    default: u.init.clone(),
                    stages: vec![s.input.stage],
                    span: u.span,
                });
            }
        }
        // Bindings: explicit ones are kept; the default block takes 0 when free, then user
        // blocks, then each sampler's texture and sampler.
        let mut used: HashSet<u32> = HashSet::new();
        for &si in &order {
            let s = &stages[si];
            for item in &s.items {
                if let Item::Block(b) = item {
                    // Only uniform and buffer blocks take bindings (stage input and output
                    // blocks became variables of their own).
                    if &*b.name == "gl_PerVertex"
                        || !matches!(b.quals.storage(), Some(Storage::Uniform | Storage::Buffer))
                    {
                        continue;
                    }
                    let explicit = s.layout_u32(&b.quals, "binding", MAX_BINDING, diags);
                    if let Some(e) = self.blocks.iter_mut().find(|e| e.info.name == *b.name) {
                        if !e.info.stages.contains(&s.input.stage) {
                            e.info.stages.push(s.input.stage);
                        }
                        if e.explicit.is_none() {
                            e.explicit = explicit;
                        }
                        continue;
                    }
                    if let Some(e) = explicit {
                        used.insert(e);
                    }
                    let members = s
                        .info
                        .blocks
                        .iter()
                        .find(|x| x.0 == b.name)
                        .map(|x| {
                            x.2.iter()
                                .map(|(n, t, _)| (n.as_str().to_owned(), t.clone()))
                                .collect()
                        })
                        .unwrap_or_default();
                    self.blocks.push(UserBlock {
                        info: Block {
                            name: b.name.as_str().to_owned(),
                            instance: b.instance.as_ref().map(|i| i.name.as_str().to_owned()),
                            members,
                            binding: explicit.unwrap_or(0),
                            buffer: b.quals.storage() == Some(Storage::Buffer),
                            stages: vec![s.input.stage],
                            span: s.toks[b.name_tok].span,
                        },
                        explicit,
                    });
                }
            }
            for smp in &s.info.samplers {
                if let Some(b) = smp.binding {
                    used.insert(b);
                }
            }
        }
        let mut next = 0u32;
        let mut take = |used: &mut HashSet<u32>| {
            while used.contains(&next) {
                next += 1;
            }
            used.insert(next);
            next
        };
        if !self.uniforms.is_empty() {
            self.uniform_binding = Some(take(&mut used));
        }
        for b in &mut self.blocks {
            b.info.binding = match b.explicit {
                Some(e) => e,
                None => take(&mut used),
            };
        }
        for &si in &order {
            let s = &stages[si];
            for smp in &s.info.samplers {
                if let Some(e) = self.samplers.iter_mut().find(|e| *e.name == *smp.name) {
                    if e.ty != *smp.ty {
                        diags.push(
                            Diagnostic::error(
                                "E0402",
                                format!(
                                    "uniform '{}' is declared {} in one stage and {} in another",
                                    smp.name, e.ty, smp.ty
                                ),
                            )
                            .at(smp.span, "here")
                            .also(e.span, "and here"),
                        );
                    }
                    if !e.stages.contains(&s.input.stage) {
                        e.stages.push(s.input.stage);
                    }
                    continue;
                }
                let (_, comparison) = split_sampler(&smp.ty).expect("checked in collect");
                let texture_binding = smp.binding.unwrap_or_else(|| take(&mut used));
                let sampler_binding = take(&mut used);
                let sampler_name = format!("{}{}", smp.name, self.sampler_param_suffix);
                let sampler_name = self.fresh(stages, &sampler_name);
                self.samplers.push(Sampler {
                    name: smp.name.as_str().to_owned(),
                    ty: smp.ty.as_str().to_owned(),
                    texture_binding,
                    sampler_binding,
                    texture_name: smp.name.as_str().to_owned(),
                    sampler_name,
                    comparison,
                    stages: vec![s.input.stage],
                    span: smp.span,
                });
            }
        }
        self.assign_locations(stages, diags);
        if let Some(span) = stages
            .iter()
            .find(|s| s.input.stage == Stage::Fragment)
            .and_then(|s| s.info.frag_color)
        {
            self.fragment_outputs.push(Interface {
                name: "gl_FragColor".into(),
                shown: "gl_FragColor".into(),
                location: 0,
                ty: Ty::Vector(Scalar::Float, 4),
                interpolation: None,
                span,
            });
        }
        // Names for gl_FragData[n].
        let mut indices: Vec<u32> = stages
            .iter()
            .flat_map(|s| s.info.frag_data.iter().map(|d| d.0))
            .collect();
        indices.sort_unstable();
        indices.dedup();
        for k in indices {
            let n = self.fresh(stages, &format!("fragData{k}"));
            self.frag_data_names.push((k, n));
        }
    }

    fn assign_locations(&mut self, stages: &[StageCx], diags: &mut Vec<Diagnostic>) {
        let vert = stages.iter().position(|s| s.input.stage == Stage::Vertex);
        let frag = stages.iter().position(|s| s.input.stage == Stage::Fragment);
        let number = |decls: Vec<&IoDecl>| -> Vec<(IoDecl, u32)> {
            let mut used: HashSet<u32> = HashSet::new();
            for d in &decls {
                if let Some(l) = d.location {
                    used.extend(l..l.saturating_add(d.ty.location_count()));
                }
            }
            let mut next = 0;
            decls
                .into_iter()
                .map(|d| {
                    let l = d.location.unwrap_or_else(|| {
                        let n = d.ty.location_count();
                        while (next..next + n).any(|l| used.contains(&l)) {
                            next += 1;
                        }
                        used.extend(next..next + n);
                        let l = next;
                        next += n;
                        l
                    });
                    (d.clone(), l)
                })
                .collect()
        };
        let iface = |d: &IoDecl, l: u32| Interface {
            name: d.name.to_string(),
            shown: d.shown().to_owned(),
            location: l,
            ty: d.ty.clone(),
            interpolation: d.interpolation.as_ref().map(|i| i.to_string()),
            span: d.span,
        };
        if let Some(vi) = vert {
            let io = &stages[vi].info.io;
            for (d, l) in number(io.iter().filter(|d| !d.output).collect()) {
                self.locations[vi].insert(d.name.clone(), l);
                self.vertex_inputs.push(iface(&d, l));
            }
            for (d, l) in number(io.iter().filter(|d| d.output).collect()) {
                self.locations[vi].insert(d.name.clone(), l);
                self.varyings.push(iface(&d, l));
            }
        }
        if let Some(fi) = frag {
            let io = &stages[fi].info.io;
            let inputs: Vec<&IoDecl> = io.iter().filter(|d| !d.output).collect();
            if let Some(vi) = vert {
                // A block matches the other stage's block of its name member by member.
                for fb in &stages[fi].info.io_blocks {
                    let Some(vb) = stages[vi].info.io_blocks.iter().find(|b| b.name == fb.name)
                    else {
                        continue;
                    };
                    let same = |a: &IoBlock, b: &IoBlock| {
                        a.members.len() == b.members.len()
                            && a.members
                                .iter()
                                .zip(&b.members)
                                .all(|(x, y)| x.0 == y.0 && x.2 == y.2)
                    };
                    if !same(fb, vb) {
                        diags.push(
                            Diagnostic::error(
                                "E0406",
                                format!(
                                    "interface block '{}' has different members in the two stages",
                                    fb.name
                                ),
                            )
                            .at(fb.span, "fragment input block")
                            .also(vb.span, "vertex output block")
                            .note("both stages need the same members, of the same types, in the same order"),
                        );
                    }
                }
                let vouts: Vec<&IoDecl> = stages[vi].info.io.iter().filter(|d| d.output).collect();
                for d in &inputs {
                    match vouts.iter().find(|v| v.name == d.name) {
                        None => diags.push(
                            Diagnostic::error(
                                "E0403",
                                format!(
                                    "fragment input '{}' has no matching vertex output",
                                    d.shown()
                                ),
                            )
                            .at(d.span, "read here")
                            .note(format!(
                                "the vertex shader declares no output named '{}'",
                                d.shown()
                            )),
                        ),
                        Some(v) if v.ty != d.ty => diags.push(
                            Diagnostic::error(
                                "E0404",
                                format!(
                                    "fragment input '{}' is {} but the vertex output is {}",
                                    d.shown(),
                                    d.ty,
                                    v.ty
                                ),
                            )
                            .at(d.span, format!("declared {} here", d.ty))
                            .also(v.span, format!("declared {} here", v.ty)),
                        ),
                        Some(v) => {
                            let l = self.locations[vi][&v.name];
                            if let Some(explicit) = d.location.filter(|e| *e != l) {
                                diags.push(
                                    Diagnostic::error("E0405", format!("fragment input '{}' is at location {explicit} but the vertex output is at location {l}", d.shown()))
                                        .at(d.span, "here")
                                        .also(v.span, "vertex output"),
                                );
                            }
                            self.locations[fi].insert(d.name.clone(), l);
                        }
                    }
                }
                for v in &vouts {
                    if !inputs.iter().any(|d| d.name == v.name) {
                        diags.push(
                            Diagnostic::warning(
                                "W0401",
                                format!(
                                    "vertex output '{}' is not read by the fragment shader",
                                    v.shown()
                                ),
                            )
                            .at(v.span, "written but never read"),
                        );
                    }
                }
            } else {
                for (d, l) in number(inputs) {
                    self.locations[fi].insert(d.name.clone(), l);
                    self.varyings.push(iface(&d, l));
                }
            }
            let outputs: Vec<&IoDecl> = io.iter().filter(|d| d.output).collect();
            for (d, l) in number(outputs) {
                self.locations[fi].insert(d.name.clone(), l);
                self.fragment_outputs.push(iface(&d, l));
            }
        }
    }

    /// Structs the block needs, inner ones first.
    fn struct_order(&self, ty: &Ty, out: &mut Vec<Text>) {
        match ty {
            Ty::Struct(s) => {
                if out.contains(s) {
                    return;
                }
                if let Some(members) = self.structs.get(s) {
                    for (_, t) in members {
                        self.struct_order(t, out);
                    }
                }
                out.push(s.clone());
            }
            Ty::Array(e, _) => self.struct_order(e, out),
            _ => {}
        }
    }

    fn emit(
        &self,
        files: &Files,
        stages: &[StageCx],
        si: usize,
        diags: &mut Vec<Diagnostic>,
    ) -> LoweredStage {
        let s = &stages[si];
        let stage = s.input.stage;
        let toks = &s.toks;
        // The lowered text is about the user's, with the uniform block and locations added.
        let mut w = Writer::with_capacity(
            files,
            files.get(s.input.file).text.len() * 5 / 4 + 1024,
            toks.len() + 64,
        );
        let file_start = Span::new(s.input.file, 0, 0);
        w.gen_lines("#version 450", s.version.span.unwrap_or(file_start));

        // Rewrites inside function bodies and initializers.
        let mut edits = Edits::new(toks.len());
        let mut rw = Rewriter::new(self, s, &mut edits, diags);
        rw.plan();

        // Built-ins glint defines itself, before anything can call them.
        for p in &rw.polyfills {
            w.gen_lines(p.definition, file_start);
        }
        if let Some(span) = s.info.point_size {
            w.gen_lines(&format!("float {POINT_SIZE_VARIABLE} = 1.0;"), span);
        }

        // Fragment outputs for gl_FragColor / gl_FragData.
        if stage == Stage::Fragment {
            if let Some(span) = s.info.frag_color {
                w.gen_lines(
                    &format!("layout(location = 0) out vec4 {};", self.frag_color_name),
                    span,
                );
            }
            for (k, name) in &self.frag_data_names {
                if let Some(span) = s.info.frag_data.iter().find(|d| d.0 == *k).map(|d| d.1) {
                    w.gen_lines(&format!("layout(location = {k}) out vec4 {name};"), span);
                }
            }
        }

        let has_uniforms = !s.info.uniforms.is_empty();
        let first_uniform_item = s.info.uniforms.iter().map(|u| u.item).min();
        // Structs emitted with the uniform block, so their own definitions later are dropped.
        let mut injected: HashSet<Text> = HashSet::new();
        let mut emitted: HashSet<Text> = HashSet::new();
        let mut needed = Vec::new();
        if has_uniforms {
            for u in &self.uniforms {
                self.struct_order(&u.ty, &mut needed);
            }
            for name in &needed {
                let defined_before = s
                    .info
                    .structs
                    .iter()
                    .any(|d| d.0 == *name && Some(d.2) < first_uniform_item);
                if !defined_before {
                    injected.insert(name.clone());
                }
            }
        }

        for (idx, item) in s.items.iter().enumerate() {
            if Some(idx) == first_uniform_item {
                self.emit_uniform_section(&mut w, &needed, &injected, &mut emitted, file_start);
            }
            match item {
                Item::Empty(_) | Item::Precision(_) => {}
                Item::QualifierOnly(q, r) => {
                    if q.other.iter().any(|&i| toks[i].is("invariant")) {
                        diags.push(
                            Diagnostic::warning(
                                "W0301",
                                "'invariant' is dropped: naga does not keep it",
                            )
                            .at(tok_span(toks, r), "ignored"),
                        );
                    } else {
                        emit_range(&mut w, toks, r.clone(), &edits);
                    }
                }
                Item::Struct(def) => {
                    let skip = def.name.as_ref().is_some_and(|n| injected.contains(&n.0));
                    if !skip {
                        emit_range(&mut w, toks, def.range.start..item.range().end, &edits);
                    }
                }
                Item::Var(var) => self.emit_var(&mut w, s, si, idx, var, &edits, &injected),
                Item::Block(b) => self.emit_block(&mut w, s, si, idx, b, &edits, &mut emitted),
                Item::Function(f) => {
                    emit_range(&mut w, toks, f.range.clone(), &edits);
                }
            }
        }
        if has_uniforms && first_uniform_item.is_none() {
            self.emit_uniform_section(&mut w, &needed, &injected, &mut emitted, file_start);
        }
        let (source, map) = w.finish();
        LoweredStage {
            stage,
            file: s.input.file,
            version: s.version,
            source,
            map,
            clip_distances: s.clip_distances(),
        }
    }

    /// Layout-identical structs for the structs in `needed` that need lowering, and their
    /// converters; each once per stage.
    fn emit_std140_structs(
        &self,
        w: &mut Writer,
        needed: &[Text],
        emitted: &mut HashSet<Text>,
        fallback: Span,
    ) {
        for name in needed {
            let span = self.struct_home.get(name).map_or(fallback, |h| h.1);
            let ty = Ty::Struct(name.clone());
            if !needs_std140_lowering(&ty, &self.structs) || !emitted.insert(name.clone()) {
                continue;
            }
            let members = &self.structs[name];
            let shadow = std140_struct_name(name);
            let pad = std140_padding(members.iter().map(|(_, t)| t), &self.structs);
            let mut next_pad = 0;
            let mut body = String::new();
            for (k, (m, t)) in members.iter().enumerate() {
                body.push_str("    ");
                pad.declare(k, &mut next_pad, &mut body);
                std140_storage(t, &self.structs).declare_into(m, &mut body);
                body.push_str(";\n");
            }
            if pad.after > 0 {
                body.push_str("    ");
                pad.declare(members.len(), &mut next_pad, &mut body);
                body.push('\n');
            }
            w.gen_lines(&format!("struct {shadow} {{\n{body}}};"), span);
            // Member by member: naga gives arrays inside structs the std140 stride, so a
            // constructor's `float[2](...)` would not have the member's type.
            let mut body = Vec::new();
            // A widened member (matCx2 declared matCx3) takes its value converted.
            let widen = |t: &Ty, e: String| match widened_member(t) {
                Some(w) => format!("{w}({e})"),
                None => e,
            };
            for (m, t) in members {
                match t {
                    Ty::Array(e, n) if needs_std140_lowering(t, &self.structs) => {
                        for i in 0..*n {
                            let load =
                                load_element(e, &format!("v.{m}"), &i.to_string(), &self.structs);
                            body.push(format!("    r.{m}[{i}] = {};", widen(e, load)));
                        }
                    }
                    _ => body.push(format!(
                        "    r.{m} = {};",
                        widen(t, load_expr(t, &format!("v.{m}"), &self.structs))
                    )),
                }
            }
            w.gen_lines(
                &format!(
                    "{name} {}({shadow} v) {{\n    {name} r;\n{}\n    return r;\n}}",
                    load_fn_name(name),
                    body.join("\n")
                ),
                span,
            );
        }
    }

    /// `ElemTy at(int i)` for a lowered array, so `a[i]` reads one element.
    fn emit_at_fn(
        &self,
        w: &mut Writer,
        ty: &Ty,
        base: &str,
        name: impl FnOnce() -> String,
        span: Span,
    ) {
        if let (true, Ty::Array(e, _)) = (needs_std140_lowering(ty, &self.structs), ty) {
            w.gen_lines(
                &format!(
                    "{e} {}(int i) {{\n    return {};\n}}",
                    name(),
                    load_element(e, base, "i", &self.structs)
                ),
                span,
            );
        }
    }

    fn emit_uniform_section(
        &self,
        w: &mut Writer,
        needed: &[Text],
        injected: &HashSet<Text>,
        emitted: &mut HashSet<Text>,
        fallback: Span,
    ) {
        // User structs the block needs but this stage has not defined yet.
        for name in needed {
            let span = self.struct_home.get(name).map_or(fallback, |h| h.1);
            if injected.contains(name) {
                let members = &self.structs[name];
                let body: Vec<String> = members
                    .iter()
                    .map(|(m, t)| {
                        format!("    {};", widened_member(t).unwrap_or(t.clone()).declare(m))
                    })
                    .collect();
                w.gen_lines(&format!("struct {name} {{\n{}\n}};", body.join("\n")), span);
            }
        }
        self.emit_std140_structs(w, needed, emitted, fallback);
        let binding = self.uniform_binding.unwrap_or(0);
        w.gen_lines(
            &format!(
                "layout(std140, set = 0, binding = {binding}) uniform {} {{",
                self.block_name
            ),
            self.uniforms.first().map_or(fallback, |u| u.span),
        );
        let mut line = String::new();
        let pad = std140_padding(self.uniforms.iter().map(|u| &u.ty), &self.structs);
        let mut next_pad = 0;
        for (k, u) in self.uniforms.iter().enumerate() {
            line.clear();
            pad.declare(k, &mut next_pad, &mut line);
            u.storage.declare_into(&u.name, &mut line);
            line.push(';');
            w.gen_line("    ", &line, u.span);
        }
        w.gen_lines("};", self.uniforms.first().map_or(fallback, |u| u.span));
        for u in &self.uniforms {
            self.emit_at_fn(w, &u.ty, &u.name, || at_fn_name(&u.name), u.span);
        }
    }

    #[allow(clippy::too_many_arguments)]
    fn emit_var(
        &self,
        w: &mut Writer,
        s: &StageCx,
        si: usize,
        idx: usize,
        var: &VarDecl,
        edits: &Edits,
        injected: &HashSet<Text>,
    ) {
        if builtin_redeclaration(var, s.input.stage) {
            return;
        }
        let toks = &s.toks;
        match var.quals.storage() {
            Some(Storage::Uniform) => {
                // A struct defined inside a uniform declaration lives on without it.
                if let Some(def) = &var.ty.def {
                    if def.name.as_ref().is_some_and(|n| !injected.contains(&n.0)) {
                        emit_range(w, toks, def.range.clone(), edits);
                        w.gen(";", toks[def.range.start].span);
                    }
                }
                for d in &var.decls {
                    let Some(smp) = self.samplers.iter().find(|x| *x.name == *d.name) else {
                        continue;
                    };
                    let (tex_ty, cmp) = split_sampler(&smp.ty).expect("checked in collect");
                    let span = toks[d.name_tok].span;
                    w.gen_lines(
                        &format!(
                            "layout(set = 0, binding = {}) uniform {tex_ty} {};\nlayout(set = 0, binding = {}) uniform {} {};",
                            smp.texture_binding,
                            smp.texture_name,
                            smp.sampler_binding,
                            if cmp { "samplerShadow" } else { "sampler" },
                            smp.sampler_name
                        ),
                        span,
                    );
                }
            }
            Some(Storage::Attribute | Storage::Varying | Storage::In | Storage::Out) => {
                let start = toks[var.range.start].span;
                for io in s.info.io.iter().filter(|d| d.item == idx) {
                    self.emit_io(w, s, si, io, &var.quals, &[], start);
                }
            }
            _ => emit_range(w, toks, var.range.clone(), edits),
        }
    }

    /// A stage input or output on its own line: `layout(location = 2) flat out vec3 n;`, with
    /// the qualifiers of `quals` and `more` (an interface block's and its member's).
    #[allow(clippy::too_many_arguments)]
    fn emit_io(
        &self,
        w: &mut Writer,
        s: &StageCx,
        si: usize,
        io: &IoDecl,
        quals: &parse::Qualifiers,
        more: &[&parse::Qualifiers],
        decl_start: Span,
    ) {
        let toks = &s.toks;
        let l = self.locations[si].get(&io.name).copied().unwrap_or(0);
        // What follows the location: the other layout qualifiers, interpolation, `in`/`out`.
        let mut tail = String::with_capacity(32);
        let all = std::iter::once(quals).chain(more.iter().copied());
        for (k, v, _) in all.clone().flat_map(|q| &q.layout) {
            if &**k == "location" {
                continue;
            }
            tail.push_str(", ");
            tail.push_str(k);
            if let Some(r) = v {
                tail.push_str(" = ");
                for t in &toks[r.clone()] {
                    tail.push_str(&t.text);
                }
            }
        }
        tail.push(')');
        if let Some(i) = &io.interpolation {
            tail.push(' ');
            tail.push_str(i);
        }
        for &o in all.flat_map(|q| &q.other) {
            tail.push(' ');
            tail.push_str(&toks[o].text);
        }
        tail.push_str(if io.output { " out " } else { " in " });
        let qualified = |location: u32, out: &mut String| {
            out.push_str("layout(location = ");
            push_u32(out, location);
            out.push_str(&tail);
        };
        if let Ty::Matrix(c, r) = io.ty {
            // naga takes no matrix between stages or from vertex buffers: one vector a column
            // at consecutive locations, and the matrix a private variable copied from or to
            // them in main ([`matrix_io_copies`]).
            let mut out = String::new();
            for k in 0..u32::from(c) {
                qualified(l + k, &mut out);
                out.push_str(&format!("vec{r} {};\n", matrix_column(&io.name, k)));
            }
            io.ty.declare_into(&io.name, &mut out);
            out.push(';');
            w.gen_lines(&out, io.span);
            return;
        }
        let mut text = String::with_capacity(64);
        qualified(l, &mut text);
        let qualifiers = text.len();
        io.ty.declare_into(&io.name, &mut text);
        text.push(';');
        w.gen_lines("", decl_start);
        w.gen(&text[..qualifiers], decl_start);
        w.gen(&text[qualifiers..], io.span);
        w.gen_lines("", io.span);
    }

    #[allow(clippy::too_many_arguments)]
    fn emit_block(
        &self,
        w: &mut Writer,
        s: &StageCx,
        si: usize,
        idx: usize,
        b: &BlockDecl,
        edits: &Edits,
        emitted: &mut HashSet<Text>,
    ) {
        let toks = &s.toks;
        if &*b.name == "gl_PerVertex" {
            return;
        }
        if matches!(b.quals.storage(), Some(Storage::In | Storage::Out)) {
            // Each member on its own, in the order collect_io_block numbered them.
            let start = toks[b.range.start].span;
            let decls = b
                .members
                .iter()
                .flat_map(|m| m.decls.iter().map(move |_| m));
            for (k, m) in decls.enumerate() {
                if let Some(io) = s.info.io.iter().find(|d| d.item == idx && d.decl == k) {
                    self.emit_io(w, s, si, io, &b.quals, &[&m.quals], start);
                }
            }
            return;
        }
        let mut needed = Vec::new();
        for x in self.block_members.iter().filter(|x| *x.block == *b.name) {
            self.struct_order(&x.ty, &mut needed);
        }
        self.emit_std140_structs(w, &needed, emitted, toks[b.name_tok].span);
        let info = self
            .blocks
            .iter()
            .find(|x| x.info.name == *b.name)
            .map(|x| &x.info);
        let Some(info) = info else { return };
        let mut layout: Vec<String> = b
            .quals
            .layout
            .iter()
            .filter(|(k, _, _)| !matches!(&**k, "binding" | "set" | "shared" | "packed" | "std140"))
            .map(|(k, v, _)| match v {
                Some(r) => format!(
                    "{k} = {}",
                    toks[r.clone()].iter().map(|t| &*t.text).collect::<String>()
                ),
                None => k.to_string(),
            })
            .collect();
        if !info.buffer && !layout.iter().any(|l| l == "std430") {
            layout.insert(0, "std140".into());
        } else if info.buffer && !layout.iter().any(|l| l == "std430" || l == "std140") {
            layout.insert(0, "std430".into());
        }
        layout.push(format!("set = 0, binding = {}", info.binding));
        let span = toks[b.name_tok].span;
        w.gen_lines("", span);
        w.gen(
            &format!(
                "layout({}) {} ",
                layout.join(", "),
                if info.buffer { "buffer" } else { "uniform" }
            ),
            toks[b.range.start].span,
        );
        let lowered = |m: &str| {
            self.block_members
                .iter()
                .find(|x| *x.block == *b.name && *x.name == *m)
        };
        if b.quals.storage() != Some(Storage::Uniform)
            || !b
                .members
                .iter()
                .flat_map(|m| &m.decls)
                .any(|d| lowered(&d.name).is_some())
        {
            // The rest of the block as written, from its name on.
            emit_range(w, toks, b.name_tok..b.range.end, edits);
            return;
        }
        w.token(&toks[b.name_tok]);
        w.gen(" {", span);
        let pad = std140_padding(info.members.iter().map(|(_, t)| t), &self.structs);
        let mut next_pad = 0;
        let mut k = 0;
        for m in &b.members {
            for d in &m.decls {
                let dspan = toks[d.name_tok].span;
                let mut padding = String::new();
                pad.declare(k, &mut next_pad, &mut padding);
                k += 1;
                match lowered(&d.name) {
                    Some(x) => {
                        let decl = std140_storage(&x.ty, &self.structs).declare(&x.name);
                        w.gen_lines(&format!("    {padding}{decl};"), dspan);
                    }
                    None => {
                        w.gen_lines("", dspan);
                        if !toks[m.range.start].first {
                            w.gen("    ", dspan);
                        }
                        if !padding.is_empty() {
                            w.gen(&padding, dspan);
                        }
                        emit_range(w, toks, m.quals.range.start..m.ty.range.end, edits);
                        emit_range(w, toks, d.range.clone(), edits);
                        w.gen(";", dspan);
                    }
                }
            }
        }
        w.gen_lines("", span);
        let close = b
            .instance
            .as_ref()
            .map_or(b.range.end - 2, |i| i.range.start - 1);
        emit_range(w, toks, close..b.range.end, edits);
        for x in self.block_members.iter().filter(|x| *x.block == *b.name) {
            self.emit_at_fn(w, &x.ty, &x.base(), || x.at_fn(), span);
        }
    }
}

fn at_fn_name(uniform: &str) -> String {
    format!("glint_at_{uniform}")
}

/// Per-token rewrites: replacement text (empty deletes) and text appended after.
struct Edits {
    /// Per token: 1 + the index of its entry in `edits`, 0 for a token left as it is (most
    /// tokens; a zeroed vector costs next to nothing).
    slot: Vec<u32>,
    edits: Vec<TokenEdit>,
}

#[derive(Default)]
struct TokenEdit {
    replace: Option<String>,
    append: Option<String>,
    /// Wrappers opened before the token, each with the token it closes after.
    prepend: Vec<(usize, String)>,
}

impl Edits {
    fn new(n: usize) -> Self {
        Edits {
            slot: vec![0; n],
            edits: Vec::new(),
        }
    }

    fn at(&mut self, i: usize) -> &mut TokenEdit {
        if self.slot[i] == 0 {
            self.edits.push(TokenEdit::default());
            self.slot[i] = self.edits.len() as u32;
        }
        &mut self.edits[self.slot[i] as usize - 1]
    }

    fn get(&self, i: usize) -> Option<&TokenEdit> {
        match self.slot[i] {
            0 => None,
            k => Some(&self.edits[k as usize - 1]),
        }
    }

    /// Wraps tokens `i..=end`: `open` before `i`, `close` after `end`. Of the wrappers opened
    /// at one token the one reaching furthest is outermost (the first, among equals).
    fn wrap(&mut self, i: usize, end: usize, open: &str, close: &str) {
        self.at(i).prepend.push((end, open.to_string()));
        self.after(end, close);
    }

    fn set(&mut self, i: usize, text: impl Into<String>) {
        self.at(i).replace = Some(text.into());
    }

    fn after(&mut self, i: usize, text: &str) {
        self.at(i)
            .append
            .get_or_insert_with(String::new)
            .push_str(text);
    }
}

/// Whether `toks[i]` starts a use of a block's `member`: `instance.member` (the tokens after
/// `i` it takes: 2) or, for a block without an instance name, `member` itself (0).
fn member_access(toks: &[Token], i: usize, instance: Option<&str>, member: &str) -> Option<usize> {
    let t = &toks[i];
    match instance {
        None => t.is(member).then_some(0),
        Some(inst) => (t.is(inst)
            && toks.get(i + 1).is_some_and(|d| d.is("."))
            && toks.get(i + 2).is_some_and(|m| m.is(member)))
        .then_some(2),
    }
}

/// What a value of type `ty` holds for member accesses: a struct, or an array of one.
fn struct_holder(ty: &Ty) -> Option<Holder> {
    match ty {
        Ty::Struct(s) => Some(Holder::Struct(s.clone())),
        Ty::Array(e, _) => struct_holder(e),
        _ => None,
    }
}

/// The index of a one-component swizzle (`y`, `g`, `t`: 1).
fn component(swizzle: &str) -> Option<usize> {
    let c = swizzle.chars().next().filter(|_| swizzle.len() == 1)?;
    ["xyzw", "rgba", "stpq"].iter().find_map(|set| set.find(c))
}

/// The first token of the postfix expression that ends at `toks[last]` (`a.b[i].c(x)`):
/// names, member accesses, indexing, calls, or one parenthesized expression.
fn chain_start(toks: &[Token], matching: &[usize], last: usize) -> usize {
    let mut j = last;
    loop {
        let t = &toks[j];
        if t.is("]") || t.is(")") {
            let open = matching[j];
            if open == usize::MAX || open == 0 {
                return j;
            }
            if t.is(")") && !toks[open - 1].is_ident() {
                return open;
            }
            j = open - 1;
            if t.is("]") {
                continue;
            }
        }
        if j >= 2 && toks[j - 1].is(".") {
            j -= 2;
            continue;
        }
        return j;
    }
}

fn emit_range(w: &mut Writer, toks: &[Token], r: std::ops::Range<usize>, edits: &Edits) {
    let mut i = r.start;
    while i < r.end {
        let Some(e) = edits.get(i) else {
            // A run of tokens left as they are.
            let mut j = i + 1;
            while j < r.end && edits.get(j).is_none() {
                j += 1;
            }
            while i < j {
                i += w.tokens(&toks[i..j]);
            }
            continue;
        };
        if !e.prepend.is_empty() {
            let mut p: Vec<&(usize, String)> = e.prepend.iter().collect();
            p.sort_by_key(|x| std::cmp::Reverse(x.0));
            let text: String = p.iter().map(|x| x.1.as_str()).collect();
            w.gen(&text, toks[i].span);
        }
        match &e.replace {
            Some(t) => w.replace(&toks[i], t),
            None => w.token(&toks[i]),
        }
        if let Some(a) = &e.append {
            w.gen(a, toks[i].span);
        }
        i += 1;
    }
}

/// The vector glint declares for column `k` of a matrix input or output: `m__c0`.
fn matrix_column(name: &str, k: u32) -> String {
    let mut s = String::with_capacity(name.len() + 5);
    s.push_str(name);
    s.push_str("__c");
    push_u32(&mut s, k);
    s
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

/// Whether the body's last statement is a `return` (so control cannot fall off the end).
fn ends_with_return(toks: &[Token], body: &std::ops::Range<usize>) -> bool {
    // The last `;` before the closing brace, and the statement it ends.
    let inner = body.start + 1..body.end.saturating_sub(1);
    if inner.is_empty() || !toks[inner.end - 1].is(";") {
        return false;
    }
    let mut k = inner.end - 1;
    while k > inner.start {
        let t = &toks[k - 1];
        if t.is(";") || t.is("{") || t.is("}") {
            break;
        }
        k -= 1;
    }
    toks[k].is("return")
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

/// Built-in names the rewriter changes besides [`TEXTURE_FUNCTIONS`] (sorted, for binary
/// search).
const LEGACY_NAMES: &[&str] = &[
    "gl_FragColor",
    "gl_FragData",
    "gl_FragDepthEXT",
    "gl_InstanceID",
    "gl_PointSize",
    "gl_VertexID",
    "texture",
    "textureOffset",
    "textureProj",
];

/// Whether the rewriter may change the built-in `name`.
fn is_legacy_name(name: &str) -> bool {
    LEGACY_NAMES.binary_search(&name).is_ok() || texture_function(name).is_some()
}

/// Plans the per-token rewrites of one stage.
struct Rewriter<'a> {
    cx: &'a ProgramCx,
    s: &'a StageCx,
    edits: &'a mut Edits,
    diags: &'a mut Vec<Diagnostic>,
    matching: Vec<usize>,
    struct_names: HashSet<Text>,
    /// Sorted names that may need a rewrite; every other identifier is left as it is.
    interesting: Vec<&'a str>,
    /// Structs with a matCx2 member (or an array of them), which glint declares as matCx3
    /// ([`widened_member`]): per member, its declared type when widened.
    widened_structs: HashMap<Text, Vec<Option<Ty>>>,
    /// What the names outside functions hold, where it is a struct or a block instance:
    /// for telling `s.m` of a struct with widened members from a swizzle.
    global_types: HashMap<Text, Holder>,
    /// Functions returning a struct: name -> struct.
    returns: HashMap<Text, Text>,
    /// The built-ins called here that glint defines itself ([`polyfill`]), in first use order.
    polyfills: Vec<&'static polyfill::Polyfill>,
    /// The loose uniforms this stage declares, by name.
    stage_uniforms: HashMap<&'a str, &'a Uniform>,
}

/// What a name holds, as far as member accesses need to know.
#[derive(Clone, Debug, PartialEq)]
enum Holder {
    /// A struct (or an array of it: indexing keeps the struct).
    Struct(Text),
    /// A uniform block's instance: block index in the stage's blocks.
    Block(usize),
}

impl<'a> Rewriter<'a> {
    fn new(
        cx: &'a ProgramCx,
        s: &'a StageCx,
        edits: &'a mut Edits,
        diags: &'a mut Vec<Diagnostic>,
    ) -> Self {
        let toks = &s.toks;
        let mut matching = vec![usize::MAX; toks.len()];
        let mut stack = Vec::new();
        for (i, t) in toks.iter().enumerate() {
            match t.single() {
                b'(' | b'[' | b'{' => stack.push(i),
                b')' | b']' | b'}' => {
                    if let Some(o) = stack.pop() {
                        matching[o] = i;
                        matching[i] = o;
                    }
                }
                _ => {}
            }
        }
        let struct_names = s.info.structs.iter().map(|x| x.0.clone()).collect();
        let mut interesting: Vec<&str> = Vec::new();
        interesting.extend(cx.uniforms.iter().map(|u| u.name.as_str()));
        interesting.extend(cx.samplers.iter().map(|u| u.name.as_str()));
        for m in &cx.block_members {
            interesting.push(m.instance.as_ref().unwrap_or(&m.name));
        }
        for b in &s.info.io_blocks {
            match &b.instance {
                Some(i) => interesting.push(i),
                None => interesting.extend(b.members.iter().map(|m| m.0.as_str())),
            }
        }
        interesting.sort_unstable();
        interesting.dedup();
        let mut widened_structs = HashMap::new();
        for (name, members) in &cx.structs {
            let wide: Vec<Option<Ty>> = members.iter().map(|(_, t)| widened_member(t)).collect();
            if wide.iter().any(Option::is_some) {
                widened_structs.insert(name.clone(), wide);
            }
        }
        let mut global_types = HashMap::new();
        let mut returns = HashMap::new();
        if !widened_structs.is_empty() {
            for u in &cx.uniforms {
                if let Some(h) = struct_holder(&u.ty) {
                    global_types.insert(Text::from(u.name.as_str()), h);
                }
            }
            for (k, (_, instance, members)) in s.info.blocks.iter().enumerate() {
                match instance {
                    Some(i) => {
                        global_types.insert(i.clone(), Holder::Block(k));
                    }
                    None => {
                        for (m, t, _) in members {
                            if let Some(h) = struct_holder(t) {
                                global_types.insert(m.clone(), h);
                            }
                        }
                    }
                }
            }
            for item in &s.items {
                match item {
                    Item::Var(v) if cx.structs.contains_key(&v.ty.name) => {
                        for d in &v.decls {
                            global_types.insert(d.name.clone(), Holder::Struct(v.ty.name.clone()));
                        }
                    }
                    Item::Function(f) if cx.structs.contains_key(&f.ret.name) => {
                        returns.insert(f.name.clone(), f.ret.name.clone());
                    }
                    _ => {}
                }
            }
        }
        Rewriter {
            cx,
            s,
            edits,
            diags,
            matching,
            struct_names,
            interesting,
            widened_structs,
            global_types,
            returns,
            polyfills: Vec::new(),
            stage_uniforms: cx
                .uniforms
                .iter()
                .filter(|u| u.stages.contains(&s.input.stage))
                .map(|u| (u.name.as_str(), u))
                .collect(),
        }
    }

    /// The user's struct declarations: a matCx2 member is declared matCx3.
    fn widen_struct_members(&mut self) {
        let s: &'a StageCx = self.s;
        let mut defs: Vec<&parse::StructDef> = Vec::new();
        for item in &s.items {
            match item {
                Item::Struct(d) => defs.push(d),
                Item::Var(v) => defs.extend(v.ty.def.as_deref()),
                _ => {}
            }
        }
        for def in defs {
            for m in &def.members {
                if let Some(Ty::Matrix(c, 2)) = Ty::from_name(&m.ty.name, |_| false) {
                    self.edits.set(m.ty.name_tok, Ty::Matrix(c, 3).name());
                }
            }
        }
    }

    /// The widened member `toks[m]` names, after its `.`, if the expression before the `.`
    /// is a struct that has it: that member's user type, and where that expression starts.
    fn widened_member_at(&self, m: usize, scopes: &[HashMap<Text, Text>]) -> Option<(Ty, usize)> {
        let toks = &self.s.toks;
        let last = m.checked_sub(2)?;
        let start = chain_start(toks, &self.matching, last);
        let mut j = start;
        let t = &toks[j];
        let mut holder = if toks.get(j + 1).is_some_and(|n| n.is("(")) && t.is_ident() {
            j = self.matching[j + 1].checked_add(1)?;
            if self.cx.structs.contains_key(&t.text) {
                Holder::Struct(t.text.clone())
            } else {
                Holder::Struct(self.returns.get(&t.text)?.clone())
            }
        } else if t.is_ident() {
            j += 1;
            match scopes.iter().rev().find_map(|sc| sc.get(&t.text)) {
                Some(st) => Holder::Struct(st.clone()),
                None => self.global_types.get(&t.text)?.clone(),
            }
        } else {
            return None;
        };
        // Member accesses and indexing up to the `.` before `m`.
        while j < m - 1 {
            let x = &toks[j];
            if x.is("[") {
                j = self.matching[j].checked_add(1)?;
            } else if x.is(".") {
                let name = &toks.get(j + 1)?.text;
                let ty = match &holder {
                    Holder::Struct(st) => self
                        .cx
                        .structs
                        .get(st)?
                        .iter()
                        .find(|(n, _)| n == name)?
                        .1
                        .clone(),
                    Holder::Block(k) => self.s.info.blocks[*k]
                        .2
                        .iter()
                        .find(|(n, ..)| n == name)?
                        .1
                        .clone(),
                };
                holder = struct_holder(&ty)?;
                j += 2;
            } else {
                return None;
            }
        }
        let Holder::Struct(st) = holder else {
            return None;
        };
        let (_, ty) = self
            .cx
            .structs
            .get(&st)?
            .iter()
            .find(|(n, _)| *n == toks[m].text)?;
        widened_member(ty).map(|_| (ty.clone(), start))
    }

    /// A use of a widened member `toks[m]` (after its `.`): reads convert back to the user's
    /// matCx2, whole writes convert the value to matCx3, a column is its `.xy`. `start` is where
    /// the expression before the `.` begins.
    fn widened_access(&mut self, m: usize, ty: Ty, start: usize) {
        let s: &'a StageCx = self.s;
        let toks = &s.toks;
        let t = &toks[m];
        let (cols, array) = match &ty {
            Ty::Matrix(c, _) => (*c, false),
            Ty::Array(e, _) => match **e {
                Ty::Matrix(c, _) => (c, true),
                _ => return,
            },
            _ => return,
        };
        let user = Ty::Matrix(cols, 2).name();
        let wide = Ty::Matrix(cols, 3).name();
        let unsupported = |what: &str| {
            Diagnostic::error("E0341", format!("{what} of the {user} struct member '{}' is not supported", t.text))
                .at(t.span, "here")
                .note("glint stores matCx2 struct members as matCx3 (naga cannot lay out matCx2 in a struct)")
        };
        // The end of the matrix value: the member, or its `[i]`.
        let mut end = m;
        if array {
            match toks.get(m + 1) {
                Some(n) if n.is("[") && self.matching[m + 1] != usize::MAX => {
                    end = self.matching[m + 1];
                }
                Some(n) if n.is(".") => return, // `.length()`
                _ => {
                    let d = unsupported("reading or writing the whole array");
                    self.diags.push(d.note("index it: a[i]"));
                    return;
                }
            }
        }
        let is_op =
            |i: usize, ops: &[&str]| toks.get(i).is_some_and(|n| ops.iter().any(|o| n.is(o)));
        if is_op(end + 1, &["+=", "-=", "*=", "/=", "++", "--"])
            || (start > 0 && is_op(start - 1, &["++", "--"]))
        {
            let d = unsupported("a compound assignment");
            self.diags.push(d.note("write it out: s.m = s.m * x"));
            return;
        }
        // The right-hand side of an assignment whose operator is toks[op]: its last token.
        let rhs_end = |op: usize| {
            let mut j = op + 1;
            while j < toks.len() {
                let x = &toks[j];
                if x.is("(") || x.is("[") || x.is("{") {
                    match self.matching[j] {
                        usize::MAX => break,
                        c => j = c + 1,
                    }
                    continue;
                }
                if x.is(";") || x.is(",") || x.is(")") || x.is("]") || x.is("}") {
                    break;
                }
                j += 1;
            }
            (j > op + 1).then(|| j - 1)
        };
        if is_op(end + 1, &["["]) {
            // A column: a vec3 holding the user's vec2 (its third component kept 0, or 1
            // under * and /, so nothing divides 0 by 0).
            let close = self.matching[end + 1];
            if close == usize::MAX {
                return;
            }
            if is_op(close + 1, &["=", "+=", "-="]) {
                if let Some(last) = rhs_end(close + 1) {
                    self.edits.wrap(close + 2, last, "vec3(vec2(", "), 0.0)");
                }
            } else if is_op(close + 1, &["*=", "/="]) {
                if let Some(last) = rhs_end(close + 1) {
                    self.edits.wrap(close + 2, last, "vec3(vec2(", "), 1.0)");
                }
            } else if is_op(close + 1, &["."]) {
                // naga cannot assign through a swizzle of a matrix column: one component is
                // an index instead.
                let assigned = is_op(close + 3, &["=", "+=", "-=", "*=", "/=", "++", "--"])
                    || is_op(start.wrapping_sub(1), &["++", "--"]);
                if let Some(sw) = toks.get(close + 2).filter(|_| assigned) {
                    match component(&sw.text) {
                        Some(k) => {
                            self.edits.set(close + 1, "");
                            self.edits.set(close + 2, format!("[{k}]"));
                        }
                        None => {
                            let d = unsupported("assigning through a swizzle of a column");
                            self.diags
                                .push(d.note("assign the components one at a time: m[i][0] = v.x"));
                        }
                    }
                }
            } else if !is_op(close + 1, &["["]) {
                self.edits.after(close, ".xy");
            }
            return;
        }
        if is_op(end + 1, &["="]) {
            if let Some(last) = rhs_end(end + 1) {
                self.edits.wrap(end + 2, last, &format!("{wide}("), ")");
            }
            return;
        }
        self.edits.wrap(start, end, &format!("{user}("), ")");
    }

    /// `S(...)` for a struct with widened members: those arguments convert to matCx3.
    fn widened_constructor(&mut self, name: usize, members: &[Option<Ty>]) {
        let s: &'a StageCx = self.s;
        let toks = &s.toks;
        let open = name + 1;
        let close = self.matching[open];
        if close == usize::MAX {
            return;
        }
        let mut args = Vec::new();
        let (mut j, mut first) = (open + 1, open + 1);
        while j < close {
            let x = &toks[j];
            if (x.is("(") || x.is("[") || x.is("{")) && self.matching[j] != usize::MAX {
                j = self.matching[j] + 1;
                continue;
            }
            if x.is(",") {
                args.push(first..j);
                first = j + 1;
            }
            j += 1;
        }
        if first < close {
            args.push(first..close);
        }
        if args.len() != members.len() {
            return; // naga reports the count
        }
        for (r, w) in args.iter().zip(members) {
            match w {
                Some(w @ Ty::Matrix(..)) if !r.is_empty() => {
                    self.edits.wrap(r.start, r.end - 1, &format!("{w}("), ")");
                }
                Some(_) => self.diags.push(
                    Diagnostic::error(
                        "E0341",
                        "constructing a struct with an array of matCx2 member is not supported",
                    )
                    .at(toks[name].span, "here")
                    .note("glint stores matCx2 struct members as matCx3 (naga cannot lay out matCx2 in a struct): declare the struct variable and assign the array's elements one by one"),
                ),
                None => {}
            }
        }
    }

    fn plan(&mut self) {
        self.widen_struct_members();
        let toks = &self.s.toks;
        // Precision qualifiers go everywhere; naga has none.
        for (i, t) in toks.iter().enumerate() {
            if parse::is_precision(&t.text) {
                self.edits.set(i, "");
            }
        }
        for item in &self.s.items {
            match item {
                Item::Function(f) => {
                    // naga takes no parameter without a name (`float f(vec4);`): name it.
                    for (k, p) in f.params.iter().enumerate() {
                        if p.name.is_none() && p.ty.name.as_str() != "void" {
                            let last = p.ty.range.end.max(p.ty.name_tok + 1) - 1;
                            self.edits.after(last, &format!(" glint_arg{k}"));
                        }
                    }
                    // GLSL lets a non-void function fall off its end (the value is undefined);
                    // naga does not: a return of a zero value ends it, as naga zeroes locals.
                    if let Some(body) = f.body.as_ref().filter(|_| f.ret.name.as_str() != "void") {
                        if !ends_with_return(&self.s.toks, body) {
                            let ret = &self.s.toks[f.ret.range.clone()];
                            let ty: String =
                                ret.iter().map(|t| &*t.text).collect::<Vec<_>>().join(" ");
                            self.edits.after(
                                body.end - 2,
                                &format!(" {{ {ty} glint_undefined; return glint_undefined; }}"),
                            );
                        }
                    }
                    let mut params: HashMap<Text, Text> = HashMap::new();
                    let mut shadow: Vec<Text> = Vec::new();
                    // Struct-typed parameters, for the member accesses of widened structs.
                    let mut struct_params: HashMap<Text, Text> = HashMap::new();
                    for p in &f.params {
                        let is_sampler = split_sampler(&p.ty.name).is_some();
                        if let Some((name, _)) = &p.name {
                            if self.cx.structs.contains_key(&p.ty.name) {
                                struct_params.insert(name.clone(), p.ty.name.clone());
                            }
                            if is_sampler {
                                params.insert(name.clone(), p.ty.name.clone());
                            } else {
                                shadow.push(name.clone());
                            }
                        }
                        if let Some((tex, _)) = split_sampler(&p.ty.name) {
                            // `in sampler2D s` -> `texture2D s, sampler s_sampler`
                            for &q in p.quals.storage.iter().map(|(_, i)| i) {
                                self.edits.set(q, "");
                            }
                            self.edits.set(p.ty.name_tok, tex);
                            let cmp = p.ty.name.ends_with("Shadow");
                            let stype = if cmp { "samplerShadow" } else { "sampler" };
                            let (last, sname) = match &p.name {
                                Some((n, i)) => {
                                    (*i, format!(" {n}{}", self.cx.sampler_param_suffix))
                                }
                                None => (p.ty.name_tok, String::new()),
                            };
                            self.edits.after(last, &format!(", {stype}{sname}"));
                        }
                    }
                    if self.s.input.stage == Stage::Vertex
                        && !self.s.info.writes_position
                        && &*f.name == "main"
                    {
                        // GL leaves the position undefined; glslang takes such a shader, WGSL
                        // needs one: the origin, said once.
                        if let Some(body) = &f.body {
                            self.edits.after(body.start, " gl_Position = vec4(0.0);");
                            self.diags.push(
                                Diagnostic::warning("W0304", "the vertex shader never writes gl_Position")
                                    .at(self.s.toks[f.name_tok].span, "glint writes vec4(0.0) at the start of main")
                                    .note("every vertex lands on the origin and nothing is drawn; write gl_Position"),
                            );
                        }
                    }
                    if &*f.name == "main" {
                        if let Some(body) = &f.body {
                            let (enter, exit) = matrix_io_copies(&self.s.info.io);
                            if !enter.is_empty() {
                                self.edits.after(body.start, &enter);
                            }
                            let remap = self.s.input.stage == Stage::Vertex && self.cx.clip_remap;
                            if remap || !exit.is_empty() {
                                self.at_main_exits(body.clone(), &exit, remap);
                            }
                        }
                    }
                    if let Some(body) = &f.body {
                        self.body(body.clone(), &params, shadow, struct_params);
                    }
                }
                Item::Var(v) if v.quals.storage() != Some(Storage::Uniform) => {
                    for d in &v.decls {
                        if let Some(init) = &d.init {
                            self.body(init.clone(), &HashMap::new(), Vec::new(), HashMap::new());
                        }
                    }
                }
                _ => {}
            }
        }
    }

    /// Outside fragment shaders GL samples the base level where there are no derivatives;
    /// naga wants that said: `texture(s, uv)` becomes `textureLod(s, uv, 0.0)`.
    fn explicit_lod<'n>(&mut self, modern: &'n str, close: usize) -> &'n str {
        if self.s.input.stage == Stage::Fragment {
            return modern;
        }
        let lod = match modern {
            "texture" => "textureLod",
            "textureProj" => "textureProjLod",
            "textureOffset" => "textureLodOffset",
            other => return other,
        };
        if lod == "textureLodOffset" {
            // textureLodOffset(s, P, lod, offset): the level goes before the offset.
            let toks = &self.s.toks;
            let mut depth = 0;
            let mut last_comma = None;
            for (k, t) in toks
                .iter()
                .enumerate()
                .take(close)
                .skip(self.matching[close] + 1)
            {
                match &*t.text {
                    "(" | "[" | "{" => depth += 1,
                    ")" | "]" | "}" => depth -= 1,
                    "," if depth == 0 => last_comma = Some(k),
                    _ => {}
                }
            }
            let Some(c) = last_comma else { return modern };
            self.edits.after(c, " 0.0,");
        } else {
            self.edits.after(close - 1, ", 0.0");
        }
        lod
    }

    /// Before every `return` of `main` and at its end: `exit` (the matrix outputs' copies to
    /// their columns) and, with `remap`, GL's clip-space depth [-w, w] to [0, w].
    fn at_main_exits(&mut self, body: std::ops::Range<usize>, exit: &str, remap: bool) {
        const REMAP: &str = "gl_Position.z = (gl_Position.z + gl_Position.w) * 0.5;";
        let toks = &self.s.toks;
        let both = format!("{exit}{}", if remap { REMAP } else { "" });
        for i in body.clone() {
            if !toks[i].is("return") {
                continue;
            }
            let Some(end) = (i..body.end).find(|&k| toks[k].is(";")) else {
                continue;
            };
            self.edits.set(i, format!("{{ {both} return"));
            self.edits.after(end, " }");
        }
        // The last statement before `}`: after the token preceding it.
        let mut tail = String::new();
        if !exit.is_empty() {
            tail.push_str(&format!("\n    {}", exit.trim_end()));
        }
        if remap {
            tail.push_str(&format!(
                "\n    // GL clip-space depth [-w, w] to [0, w]\n    {REMAP}"
            ));
        }
        tail.push('\n');
        self.edits.after(body.end - 2, &tail);
    }

    /// Whether the name at `i` (with any `.field` and `[index]` after it) is assigned to.
    fn assigns(&self, i: usize) -> bool {
        let toks = &self.s.toks;
        if i > 0 && (toks[i - 1].is("++") || toks[i - 1].is("--")) {
            return true;
        }
        let mut k = i + 1;
        loop {
            match toks.get(k) {
                Some(t) if t.is(".") => k += 2,
                Some(t) if t.is("[") => k = self.matching[k] + 1,
                _ => break,
            }
        }
        toks.get(k).is_some_and(|t| {
            matches!(
                &*t.text,
                "=" | "+="
                    | "-="
                    | "*="
                    | "/="
                    | "%="
                    | "<<="
                    | ">>="
                    | "&="
                    | "|="
                    | "^="
                    | "++"
                    | "--"
            )
        })
    }

    /// The lowered block member named at `i`: `m` for a block without an instance, `inst.m`.
    fn block_member(&self, i: usize) -> Option<&'a BlockMember> {
        let toks = &self.s.toks;
        self.cx
            .block_members
            .iter()
            .find(|x| member_access(toks, i, x.instance.as_deref(), &x.name).is_some())
    }

    /// The variable an interface block's member at `toks[i]` (`inst.member`, or `member` of a
    /// block without an instance name) becomes, and how many tokens after `i` the access
    /// takes.
    fn io_member(&self, i: usize) -> Option<(&'a Text, usize)> {
        let toks = &self.s.toks;
        self.s.info.io_blocks.iter().find_map(|b| {
            b.members.iter().find_map(|(member, var, _)| {
                member_access(toks, i, b.instance.as_deref(), member).map(|skip| (var, skip))
            })
        })
    }

    /// The loose uniform `name` of this stage: one only another stage declares is not in scope
    /// here (the fragment shader may call its output what the vertex shader calls a uniform).
    fn uniform(&self, name: &str) -> Option<&'a Uniform> {
        self.stage_uniforms.get(name).copied()
    }

    fn body(
        &mut self,
        range: std::ops::Range<usize>,
        sampler_params: &HashMap<Text, Text>,
        params: Vec<Text>,
        struct_params: HashMap<Text, Text>,
    ) {
        let toks = &self.s.toks;
        let stage = self.s.input.stage;
        // The first bytes and the lengths (up to 63) of the names that may need a rewrite.
        let (first_bytes, lengths) = LEGACY_NAMES
            .iter()
            .copied()
            .chain(TEXTURE_FUNCTIONS.iter().map(|f| f.0))
            .chain(self.interesting.iter().copied())
            .chain(sampler_params.keys().map(|n| &**n))
            .chain(polyfill::builtins().map(|n| n as &str))
            .filter_map(|n| Some((*n.as_bytes().first()?, n.len())))
            .filter(|&(b, _)| b < 128)
            .fold((0u128, 0u64), |(m, l), (b, n)| {
                (m | 1u128 << b, l | 1u64 << n.min(63))
            });
        let mut scopes: Vec<Vec<Text>> = vec![params];
        // Struct-typed locals and parameters, by scope, for member accesses.
        let mut struct_vars: Vec<HashMap<Text, Text>> = vec![struct_params];
        // The struct a declaration statement declares, and the call depth it started at.
        let mut declaring: Option<(Text, usize)> = None;
        let mut calls: Vec<bool> = Vec::new();
        let mut i = range.start;
        while i < range.end {
            let t = &toks[i];
            let prev = i.checked_sub(1).map(|p| &toks[p]);
            let next = toks.get(i + 1);
            let single = t.single();
            if !self.widened_structs.is_empty() && t.is_ident() {
                if let Some(p) = prev.filter(|p| p.is_ident() || p.is(",")) {
                    let ty = if p.is(",") {
                        declaring
                            .as_ref()
                            .filter(|(_, depth)| *depth == calls.len())
                            .map(|d| d.0.clone())
                    } else {
                        self.cx
                            .structs
                            .contains_key(&p.text)
                            .then(|| p.text.clone())
                    };
                    if let Some(ty) = ty {
                        if p.is_ident() {
                            declaring = Some((ty.clone(), calls.len()));
                        }
                        if let Some(sc) = struct_vars.last_mut() {
                            sc.insert(t.text.clone(), ty);
                        }
                    }
                }
            }
            match single {
                b';' => declaring = None,
                b'{' => {
                    scopes.push(Vec::new());
                    struct_vars.push(HashMap::new());
                }
                b'}' => {
                    scopes.pop();
                    struct_vars.pop();
                }
                b'(' => calls.push(
                    prev.is_some_and(|p| p.is_ident() && self.s.info.functions.contains(&p.text)),
                ),
                b')' => {
                    calls.pop();
                }
                _ if t.is("precision") => {
                    while i < range.end && !toks[i].is(";") {
                        self.edits.set(i, "");
                        i += 1;
                    }
                    if i < range.end {
                        self.edits.set(i, "");
                    }
                }
                _ => {}
            }
            if t.is_ident() && !self.widened_structs.is_empty() {
                if prev.is_some_and(|p| p.is(".")) {
                    if let Some((w, start)) = self.widened_member_at(i, &struct_vars) {
                        self.widened_access(i, w, start);
                    }
                } else if next.is_some_and(|n| n.is("(")) {
                    if let Some(members) = self.widened_structs.get(&t.text).cloned() {
                        self.widened_constructor(i, &members);
                    }
                }
            }
            if !t.is_ident() || prev.is_some_and(|p| p.is(".")) {
                i += 1;
                continue;
            }
            // Only names that may need a rewrite matter, declared or used: a local that
            // nobody rewrites can shadow nothing that is rewritten. Most names fail on their
            // first byte.
            let name = &*t.text;
            let first = name.as_bytes()[0];
            if (first >= 128
                || first_bytes & (1u128 << first) == 0
                || lengths & (1u64 << name.len().min(63)) == 0)
                || (!sampler_params.contains_key(name)
                    && !is_legacy_name(name)
                    && polyfill::of(name).is_none()
                    && self.interesting.binary_search(&name).is_err())
            {
                i += 1;
                continue;
            }
            if let Some(p) = polyfill::of(name)
                .filter(|p| !p.optional || self.cx.polyfill_inverse)
                .filter(|_| next.is_some_and(|n| n.is("(")))
            {
                self.edits.set(i, p.name);
                if !self.polyfills.iter().any(|q| q.name == p.name) {
                    self.polyfills.push(p);
                }
                i += 1;
                continue;
            }
            let declares = prev.is_some_and(|p| {
                p.is_ident() && (is_builtin_type(&p.text) || self.struct_names.contains(&p.text))
            });
            if declares {
                if let Some(s) = scopes.last_mut() {
                    s.push(t.text.clone());
                }
                i += 1;
                continue;
            }
            if scopes.iter().any(|s| s.contains(&t.text)) {
                i += 1;
                continue;
            }
            if let Some(u) = self.uniform(name) {
                if self.assigns(i) {
                    self.diags.push(
                        Diagnostic::error("E0324", format!("cannot assign to uniform '{name}'"))
                            .at(t.span, "uniforms are read-only in shaders")
                            .also(u.span, "declared here"),
                    );
                }
            }
            let direct_arg = calls.last() == Some(&true)
                && prev.is_some_and(|p| p.is("(") || p.is(","))
                && next.is_some_and(|n| n.is(",") || n.is(")"));
            if let Some(sty) = sampler_params.get(name) {
                let sname = format!("{name}{}", self.cx.sampler_param_suffix);
                let text = if direct_arg {
                    format!("{name}, {sname}")
                } else {
                    format!("{sty}({name}, {sname})")
                };
                self.edits.set(i, text);
            } else if let Some(smp) = self.cx.samplers.iter().find(|s| s.name == name) {
                let text = if direct_arg {
                    format!("{}, {}", smp.texture_name, smp.sampler_name)
                } else {
                    format!("{}({}, {})", smp.ty, smp.texture_name, smp.sampler_name)
                };
                self.edits.set(i, text);
            } else if let Some(u) = self
                .uniform(name)
                .filter(|u| needs_std140_lowering(&u.ty, &self.cx.structs))
            {
                let indexed = next.is_some_and(|n| n.is("[")) && matches!(u.ty, Ty::Array(..));
                if indexed {
                    let open = i + 1;
                    let close = self.matching[open];
                    self.edits.set(i, format!("{}(int(", at_fn_name(&u.name)));
                    self.edits.set(open, "");
                    self.edits.set(close, "))");
                } else {
                    self.edits.set(
                        i,
                        format!("({})", load_expr(&u.ty, &u.name, &self.cx.structs)),
                    );
                }
            } else if let Some((var, skip)) = self.io_member(i) {
                self.edits.set(i, var.as_str());
                for k in 1..=skip {
                    self.edits.set(i + k, "");
                }
            } else if let Some(x) = self.block_member(i) {
                let skip = member_access(toks, i, x.instance.as_deref(), &x.name).unwrap_or(0);
                for k in 1..=skip {
                    self.edits.set(i + k, "");
                }
                let after = i + skip + 1;
                let indexed =
                    toks.get(after).is_some_and(|n| n.is("[")) && matches!(x.ty, Ty::Array(..));
                if indexed {
                    let close = self.matching[after];
                    self.edits.set(i, format!("{}(int(", x.at_fn()));
                    self.edits.set(after, "");
                    self.edits.set(close, "))");
                } else {
                    self.edits.set(
                        i,
                        format!("({})", load_expr(&x.ty, &x.base(), &self.cx.structs)),
                    );
                }
            } else if name == "gl_FragColor" && stage == Stage::Fragment {
                self.edits.set(i, self.cx.frag_color_name.clone());
            } else if name == "gl_FragDepthEXT" && stage == Stage::Fragment {
                self.edits.set(i, "gl_FragDepth");
            } else if name == "gl_FragData" && stage == Stage::Fragment {
                if let (Some(n), true) = (toks.get(i + 2), i + 3 < toks.len()) {
                    let k = parse_int(&n.text).unwrap_or(0) as u32;
                    if let Some((_, fname)) = self.cx.frag_data_names.iter().find(|d| d.0 == k) {
                        self.edits.set(i, fname.clone());
                        self.edits.set(i + 1, "");
                        self.edits.set(i + 2, "");
                        self.edits.set(i + 3, "");
                    }
                }
            } else if name == "gl_PointSize" && self.s.input.stage == Stage::Vertex {
                self.edits.set(i, POINT_SIZE_VARIABLE);
            } else if name == "gl_VertexID" {
                self.edits.set(i, "int(gl_VertexIndex)");
            } else if name == "gl_InstanceID" {
                self.edits.set(i, "int(gl_InstanceIndex)");
                self.diags.push(
                    Diagnostic::warning("W0302", "gl_InstanceID becomes gl_InstanceIndex, which counts from the draw's first instance")
                        .at(t.span, "differs from GL when the first instance (base instance) is not 0"),
                );
            } else if let (Some((modern, shadow)), true) = (
                texture_function(name),
                next.is_some_and(|n| n.is("(")) && !self.s.info.functions.contains(name),
            ) {
                let close = self.matching[i + 1];
                let modern = self.explicit_lod(modern, close);
                if shadow {
                    self.edits.set(i, format!("vec4({modern}"));
                    self.edits.after(close, ")");
                } else {
                    self.edits.set(i, modern);
                }
            } else if matches!(name, "texture" | "textureProj" | "textureOffset")
                && next.is_some_and(|n| n.is("("))
                && !self.s.info.functions.contains(name)
            {
                let close = self.matching[i + 1];
                let modern = self.explicit_lod(name, close);
                if modern != name {
                    self.edits.set(i, modern);
                }
            }
            i += 1;
        }
    }
}

#[cfg(test)]
mod tests;
