//! What `Pipeline::reload` needs besides the pipeline: a compile of the program's files at
//! run time and the comparison of its uniform layout with the app's.

use crate::Error;

/// Compiles `files` (one per stage, the stage from the extension) as `glint compile -D ...`
/// does; with the files it read (included ones among them).
pub(crate) fn compile_files(
    files: &[&std::path::Path],
    defines: &[(String, String)],
) -> Result<(glint_core::Compiled, Vec<std::path::PathBuf>), Error> {
    let mut all = glint_core::Files::new();
    let mut inputs = Vec::new();
    for path in files {
        let text = glint_core::source::read_source(path)
            .map_err(|e| Error::Reload(format!("{}: {e}", path.display())))?;
        let stage = glint_core::Stage::from_path(&path.to_string_lossy()).ok_or_else(|| {
            Error::Reload(format!(
                "{}: no stage in the file's extension",
                path.display()
            ))
        })?;
        inputs.push(all.add_stage(path.display().to_string(), text, stage));
    }
    let mut options = glint_core::Options::default();
    options.lower.defines = defines.to_vec();
    let compiled = glint_core::compile_with_includes(&mut all, &inputs, &options).map_err(|d| {
        Error::Reload(glint_core::render(
            &all,
            &d,
            glint_core::MessageFormat::Gcc,
            false,
        ))
    })?;
    let read = all
        .iter()
        .map(|(_, f)| std::path::PathBuf::from(&f.name))
        .collect();
    Ok((compiled, read))
}

/// The first difference between the layout the app has and the new one, in words.
pub(crate) fn layout_difference(
    old: &[(String, String, u32, u32)],
    new: &[(String, String, u32, u32)],
) -> Option<String> {
    for o in old {
        match new.iter().find(|n| n.0 == o.0) {
            None => return Some(format!("uniform '{}' is gone from the new shader", o.0)),
            Some(n) if n != o => {
                return Some(format!(
                    "uniform '{}' is {} at offset {} ({} bytes) in the new shader, {} at offset {} ({} bytes) in the app's struct",
                    o.0, n.1, n.2, n.3, o.1, o.2, o.3
                ))
            }
            Some(_) => {}
        }
    }
    new.iter()
        .find(|n| !old.iter().any(|o| o.0 == n.0))
        .map(|n| {
            format!(
                "uniform '{}' is new in the shader; the app's struct has no field for it",
                n.0
            )
        })
}
