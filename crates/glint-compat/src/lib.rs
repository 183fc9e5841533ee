//! glint's legacy GLSL front end: preprocesses GLSL 110-460 and GLSL ES 100/300 as users wrote
//! it and lowers each program to Vulkan-style GLSL 450 that naga accepts, with a source map
//! from every byte of the output back to the user's file. It knows nothing of naga.
//!
//! ```
//! use glint_compat::{lower_program, Files, Input, Options, Stage};
//!
//! let mut files = Files::new();
//! let inputs = [
//!     files.add_stage(
//!         "shader.vert",
//!         "#version 150\nin vec4 vPosition;\nuniform mat4 ModelView;\nvoid main() { gl_Position = ModelView * vPosition; }\n",
//!         Stage::Vertex,
//!     ),
//!     files.add_stage("shader.frag", "#version 150\nvoid main() { gl_FragColor = vec4(1.0); }\n", Stage::Fragment),
//! ];
//! let (program, warnings) = lower_program(&files, &inputs, &Options::default()).unwrap();
//! // gl_FragColor is deprecated since GLSL 130: glint says so, and lowers it.
//! assert_eq!(warnings[0].code, "W1006");
//! assert!(program.stages[0].source.contains("layout(std140, set = 0, binding = 0) uniform Uniforms {"));
//! assert!(program.stages[1].source.contains("layout(location = 0) out vec4 fragColor;"));
//! ```

// The pipeline's stages and passes are the crate's own; what other crates use is re-exported
// below: the entry points (`lower_program`, `load_includes`, `preprocess`), the output model
// (`Program`, `LoweredStage`, ...), diagnostics and files, the types and their std140 rules,
// and the tables editors and tests ask (texture functions, compatibility built-ins,
// extensions). `lex` (tokens, for editors), `source` (reading shader files) and `consteval`
// (the constant evaluator) are public modules.
mod array_sizes;
mod compat_builtins;
pub mod consteval;
mod diag;
mod extensions;
mod legacy;
pub mod lex;
mod lower;
mod opaque_members;
mod parse;
mod polyfill;
mod pp;
mod reserved;
mod sampler_arrays;
pub mod source;
mod srcmap;
mod texture_forms;
mod types;
mod version;

pub use compat_builtins::{constant as builtin_constant, declaration as compat_declaration};
pub use diag::{
    Diagnostic, Diagnostics, FileId, Files, Label, LineDirective, Severity, SourceFile, Span,
};
pub use extensions::{Extension, EXTENSIONS};
pub use lower::{
    load_includes, load_includes_with, lower_program, texture_function, Block, ClipSpace, FsLoader,
    Input, Interface, Loader, LoweredStage, MemoryLoader, Options, Program, Resource, Sampler,
    Uniform,
};
pub use polyfill::{atomic_builtin, barrier_builtin, gather_builtin};
pub use pp::{check_macro_name, preprocess, Preprocessed};
pub use srcmap::SourceMap;
pub use types::{align_size, is_std140_padding, BlockLayout, Scalar, Ty};
pub use version::{since_table, Profile, Stage, Version, DESKTOP_VERSIONS, ES_VERSIONS, NEVER};
