//! Loading what `#include` names: the directories it may read from, the resolution of a
//! name to a file, and [`load_includes`], the front end's only file reading besides the
//! stages themselves (through `crate::source`).

use super::*;

/// The directories `#include` may read from: each input's directory and the include dirs.
pub(super) fn include_roots(
    files: &Files,
    inputs: &[Input],
    options: &Options,
) -> Vec<std::path::PathBuf> {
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
pub(super) fn resolve_include(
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
