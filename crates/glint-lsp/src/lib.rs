//! `glint lsp`: glint as a language server over stdio (lsp-server and lsp-types, as
//! rust-analyzer builds on them). On every burst of changes it compiles the whole program of
//! the changed file (the files of its folder that share its base name, or a `glint.toml`
//! program) and publishes every diagnostic in the file it belongs to; it answers hover (a
//! uniform's std140 layout, binding and generated Rust field; a varying's two declarations;
//! what a legacy built-in becomes), go to definition and references across the program's
//! stages, document symbols, semantic tokens for the legacy words, and code actions with the
//! lints' mechanical fixes. `docs/editors.md` says how to use it.
//!
//! - `analysis`: the workspace, the programs, one compile;
//! - `convert`: positions (UTF-16) and diagnostics in the protocol's terms;
//! - `features`: hover, symbols, definitions, references, semantic tokens;
//! - `fixes`: the code actions' edits;
//! - `server`: the protocol loop.

pub mod analysis;
pub mod convert;
pub mod features;
pub mod fixes;
pub mod server;

pub use server::{run_stdio, serve, Server};
