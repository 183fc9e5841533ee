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

pub mod compat_builtins;
pub mod consteval;
pub mod diag;
pub mod extensions;
pub mod lex;
pub mod lower;
pub mod opaque_members;
pub mod parse;
pub mod polyfill;
pub mod pp;
pub mod reserved;
pub mod sampler_arrays;
pub mod source;
pub mod srcmap;
pub mod texture_forms;
pub mod types;
pub mod version;

pub use diag::{
    Diagnostic, Diagnostics, FileId, Files, Label, LineDirective, Severity, SourceFile, Span,
};
pub use lower::{
    load_includes, lower_program, texture_function, Block, ClipSpace, Input, Interface,
    LoweredStage, Options, Program, Sampler, Uniform,
};
pub use pp::check_macro_name;
pub use srcmap::SourceMap;
pub use types::{is_std140_padding, Scalar, Ty};
pub use version::{Profile, Stage, Version};
