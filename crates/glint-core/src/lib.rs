//! glint's compiler core: compiles a legacy GLSL program (lowered by `glint-compat`) through
//! naga's GLSL front end and validator to SPIR-V and WGSL, converts naga's errors into glint's
//! [`Diagnostic`]s in the user's own files, and renders them.
//!
//! ```
//! use glint_core::{compile_program, Files, Options, Stage};
//!
//! let mut files = Files::new();
//! let vert = files.add_stage(
//!     "lecture.vert",
//!     "#version 150\nin vec4 vPosition;\nuniform mat4 ModelView;\nvoid main() { gl_Position = ModelView * vPosition; }\n",
//!     Stage::Vertex,
//! );
//! let compiled = compile_program(&files, &[vert], &Options::default()).unwrap();
//! assert_eq!(compiled.stages[0].spirv[0], 0x0723_0203); // the SPIR-V magic number
//! // WGSL too, with the default options.
//! let wgsl = compiled.stages[0].wgsl.as_deref().unwrap();
//! assert!(wgsl.contains("var<uniform> uniforms: Uniforms;"));
//! ```

mod atomics;
pub mod compile;
pub mod errors;
mod front_fixes;
pub mod limits;
pub mod lint;
mod model;
pub mod reflect;
pub mod render;
pub mod targets;
mod uniformity;
mod usage;
mod wgsl_parts;
pub mod words;
mod workgroup;

pub use compile::{
    compile_program, compile_with_includes, compile_with_loader, is_internal, COMPILE_STACK,
};
pub use glint_compat::{
    check_macro_name, load_includes, load_includes_with, source, FsLoader, Loader, MemoryLoader,
    Options as LowerOptions,
};
pub use glint_compat::{
    BlockLayout, ClipSpace, Diagnostic, FileId, Files, Input, Program, Scalar, Severity, Span,
    Stage, Ty,
};
pub use model::{Compiled, CompiledStage, Options};
pub use render::{render, MessageFormat};
pub use targets::{BindingMap, Target, TargetOutput};
