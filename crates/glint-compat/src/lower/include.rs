//! Loading what `#include` names: the [`Loader`] a caller gives (the file system's,
//! [`FsLoader`], for the CLI, glint-build and the language server; [`MemoryLoader`] for
//! texts held in memory, such as a browser page's tabs), and [`load_includes_with`], which
//! reads through it every file a program's live directives name. The lowering itself reads
//! nothing: it takes what this recorded in [`Files`].

use super::*;

/// Where `#include "name"` finds its file. The front end asks it only through
/// [`load_includes_with`]; the names it returns are the files' names in [`Files`] (what
/// diagnostics show, and what a nested include resolves against).
pub trait Loader {
    /// The name of the file `#include "name"` in the file named `includer` means, or why
    /// there is none.
    ///
    /// # Errors
    /// The message shown after `cannot include "name": `.
    fn resolve(&self, includer: &str, name: &str) -> Result<String, String>;

    /// The text of a file [`Loader::resolve`] named.
    ///
    /// # Errors
    /// Why it cannot be read, shown as `resolve`'s errors are.
    fn load(&self, resolved: &str) -> Result<String, String>;
}

/// The file system, as `glint` and glint-build read it: a name resolves in the including
/// file's directory, then in the include directories, and must lie inside one of the
/// inputs' directories or the include directories; each file is read by
/// [`source::read_source`] (its limits, regular files only, UTF-8).
#[derive(Clone, Debug)]
pub struct FsLoader {
    roots: Vec<std::path::PathBuf>,
    include_dirs: Vec<std::path::PathBuf>,
}

impl FsLoader {
    /// The loader for `inputs` (their directories) and `options.include_dirs`.
    pub fn new(files: &Files, inputs: &[Input], options: &Options) -> Self {
        FsLoader {
            roots: include_roots(files, inputs, options),
            include_dirs: options.include_dirs.clone(),
        }
    }
}

impl Loader for FsLoader {
    fn resolve(&self, includer: &str, name: &str) -> Result<String, String> {
        let here = std::path::Path::new(includer)
            .parent()
            .map(|p| p.to_path_buf())
            .unwrap_or_default();
        let candidates = std::iter::once(here).chain(self.include_dirs.iter().cloned());
        for dir in candidates {
            let path = dir.join(name);
            let Ok(canonical) = path.canonicalize() else {
                continue;
            };
            if !self.roots.iter().any(|r| canonical.starts_with(r)) {
                return Err(format!(
                    "{} is outside the include directories; glint reads only inside them (add one with -I)",
                    canonical.display()
                ));
            }
            return Ok(path.display().to_string());
        }
        Err("no such file in the including file's directory or the include directories".into())
    }

    fn load(&self, resolved: &str) -> Result<String, String> {
        source::read_source(std::path::Path::new(resolved)).map_err(|e| e.to_string())
    }
}

/// Files held in memory by name (a page's tabs, an editor's buffers, a test's texts): `#include
/// "name"` means the file called `name`, whoever includes it; there are no directories.
#[derive(Clone, Debug, Default)]
pub struct MemoryLoader {
    files: HashMap<String, String>,
}

impl MemoryLoader {
    pub fn new() -> Self {
        MemoryLoader::default()
    }

    /// Adds (or replaces) the file `name`.
    pub fn add(&mut self, name: impl Into<String>, text: impl Into<String>) {
        self.files.insert(name.into(), text.into());
    }
}

impl<N: Into<String>, T: Into<String>> FromIterator<(N, T)> for MemoryLoader {
    fn from_iter<I: IntoIterator<Item = (N, T)>>(iter: I) -> Self {
        MemoryLoader {
            files: iter
                .into_iter()
                .map(|(n, t)| (n.into(), t.into()))
                .collect(),
        }
    }
}

impl Loader for MemoryLoader {
    fn resolve(&self, _includer: &str, name: &str) -> Result<String, String> {
        if self.files.contains_key(name) {
            Ok(name.to_string())
        } else {
            Err("no file of that name".into())
        }
    }

    fn load(&self, resolved: &str) -> Result<String, String> {
        let text = self
            .files
            .get(resolved)
            .ok_or_else(|| "no file of that name".to_string())?;
        if text.len() as u64 > source::MAX_SOURCE_BYTES {
            return Err(source::ReadError::TooLarge.to_string());
        }
        Ok(text.clone())
    }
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

/// [`load_includes_with`] through the file system ([`FsLoader`]): what `glint` and
/// glint-build read.
pub fn load_includes(files: &mut Files, inputs: &[Input], options: &Options) -> Vec<Diagnostic> {
    if !mentions_include(files, inputs) {
        return Vec::new();
    }
    let loader = FsLoader::new(files, inputs, options);
    load_includes_with(files, inputs, options, &loader)
}

/// Whether any input's text says `include` (a program without one costs this search).
fn mentions_include(files: &Files, inputs: &[Input]) -> bool {
    inputs
        .iter()
        .any(|i| files.get(i.file).text.contains("include"))
}

/// Reads every file the inputs `#include` from a live directive (one the preprocessor
/// reaches: not inside `#if 0`), transitively, into `files` through `loader`, under
/// [`source`]'s limits: each file at most `MAX_SOURCE_BYTES`, the program's included
/// files together at most `MAX_INCLUDED_BYTES` and `MAX_INCLUDED_FILES`; and records in
/// `files` which file each directive means, for the lowering. Returns the problems found,
/// each at its directive.
///
/// It preprocesses the inputs with the files read so far, reads what the live directives then
/// name, and repeats until no directive names a file it has not read (once per level of
/// nesting); a program without `#include` costs one text search.
pub fn load_includes_with(
    files: &mut Files,
    inputs: &[Input],
    options: &Options,
    loader: &dyn Loader,
) -> Vec<Diagnostic> {
    if !mentions_include(files, inputs) {
        return Vec::new();
    }
    let mut failed: HashMap<String, String> = HashMap::new();
    let mut total: u64 = 0;
    let mut count = 0;
    loop {
        let wanted: std::cell::RefCell<Vec<String>> = std::cell::RefCell::new(Vec::new());
        let resolved: std::cell::RefCell<Vec<(FileId, String, FileId)>> =
            std::cell::RefCell::new(Vec::new());
        let resolver = |name: &str, includer: FileId| -> Result<(FileId, String), String> {
            let shown = loader.resolve(&files.get(includer).name, name)?;
            if let Some((id, f)) = files.iter().find(|(_, f)| f.name == shown) {
                resolved.borrow_mut().push((includer, name.to_string(), id));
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
            for (includer, name, id) in resolved.into_inner() {
                files.record_include(includer, name, id);
            }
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
                match loader.load(&shown) {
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
                    Err(e) => Some(e),
                }
            };
            if let Some(why) = why {
                failed.insert(shown, why);
            }
        }
    }
}
