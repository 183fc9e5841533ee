//! What the server knows: the open documents, which files form a program (the files of a
//! directory that share a base name, as `glint check DIR` groups them, or a `glint.toml`), and
//! one compile of a program: its files, its diagnostics, its reflection.

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use glint_core::{
    compile_with_includes, Compiled, Diagnostic, FileId, Files, Input, Options, Stage,
};

/// The largest file the server reads from disk (the CLI's limit).
const MAX_FILE: u64 = 4 << 20;

/// One program of a `glint.toml`.
#[derive(Clone, Debug, Default, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ProgramConfig {
    pub name: String,
    /// Its files, one per stage, relative to the `glint.toml`.
    pub files: Vec<PathBuf>,
    #[serde(default)]
    pub defines: std::collections::BTreeMap<String, String>,
    /// Where `#include` may read, relative to the `glint.toml`.
    #[serde(default)]
    pub include: Vec<PathBuf>,
}

/// `glint.toml`: the programs of a folder, where grouping by name is not what the user wants.
#[derive(Clone, Debug, Default, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Config {
    #[serde(default, rename = "program")]
    pub programs: Vec<ProgramConfig>,
}

/// The files of one program, and how to compile it.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct ProgramKey {
    pub name: String,
    pub files: Vec<(PathBuf, Stage)>,
    pub defines: Vec<(String, String)>,
    pub include_dirs: Vec<PathBuf>,
}

/// The open documents and where the workspace is.
#[derive(Debug, Default)]
pub struct Workspace {
    pub root: Option<PathBuf>,
    open: HashMap<PathBuf, String>,
}

impl Workspace {
    pub fn new(root: Option<PathBuf>) -> Self {
        Workspace {
            root,
            open: HashMap::new(),
        }
    }

    pub fn open(&mut self, path: PathBuf, text: String) {
        self.open.insert(path, text);
    }

    pub fn close(&mut self, path: &Path) {
        self.open.remove(path);
    }

    pub fn is_open(&self, path: &Path) -> bool {
        self.open.contains_key(path)
    }

    pub fn open_paths(&self) -> impl Iterator<Item = &PathBuf> {
        self.open.keys()
    }

    /// The document's text: the editor's where it is open, else the file's (a regular file
    /// within the size limit).
    pub fn text(&self, path: &Path) -> Option<String> {
        if let Some(t) = self.open.get(path) {
            return Some(t.clone());
        }
        let meta = std::fs::metadata(path).ok()?;
        if !meta.is_file() || meta.len() > MAX_FILE {
            return None;
        }
        std::fs::read_to_string(path).ok()
    }

    /// The program `path` belongs to: the `glint.toml` program listing it (the nearest
    /// `glint.toml` in its folder or above, up to the workspace root), else the files of its
    /// folder with its base name and a stage extension. `None` for a file that is no stage.
    pub fn program_of(&self, path: &Path) -> Option<ProgramKey> {
        if let Some(k) = self.configured_program(path) {
            return Some(k);
        }
        Stage::from_path(&path.to_string_lossy())?;
        let dir = path.parent()?;
        let name = Stage::program_name(path);
        let mut files: Vec<(PathBuf, Stage)> = Vec::new();
        let mut candidates: Vec<PathBuf> = std::fs::read_dir(dir)
            .map(|rd| rd.filter_map(|e| e.ok().map(|e| e.path())).collect())
            .unwrap_or_default();
        candidates.extend(
            self.open
                .keys()
                .filter(|p| p.parent() == Some(dir))
                .cloned(),
        );
        candidates.sort();
        candidates.dedup();
        for p in candidates {
            if Stage::program_name(&p) != name {
                continue;
            }
            let Some(stage) = Stage::from_path(&p.to_string_lossy()) else {
                continue;
            };
            // One file per stage: the document asked about wins, then the first by name.
            if p == path {
                files.retain(|(_, s)| *s != stage);
            } else if files.iter().any(|(_, s)| *s == stage) {
                continue;
            }
            files.push((p, stage));
        }
        files.sort_by_key(|(_, s)| *s as u8);
        Some(ProgramKey {
            name,
            files,
            defines: Vec::new(),
            include_dirs: Vec::new(),
        })
    }

    fn configured_program(&self, path: &Path) -> Option<ProgramKey> {
        let mut dir = path.parent();
        while let Some(d) = dir {
            let toml_path = d.join("glint.toml");
            if let Some(text) = self.text(&toml_path) {
                let config: Config = toml::from_str(&text).ok()?;
                for p in config.programs {
                    let files: Vec<PathBuf> = p.files.iter().map(|f| d.join(f)).collect();
                    if !files.iter().any(|f| same_file(f, path)) {
                        continue;
                    }
                    let files = files
                        .into_iter()
                        .filter_map(|f| {
                            let s = Stage::from_path(&f.to_string_lossy())?;
                            Some((f, s))
                        })
                        .collect();
                    return Some(ProgramKey {
                        name: p.name,
                        files,
                        defines: p.defines.into_iter().collect(),
                        include_dirs: p.include.iter().map(|i| d.join(i)).collect(),
                    });
                }
                return None;
            }
            if self.root.as_deref() == Some(d) {
                break;
            }
            dir = d.parent();
        }
        None
    }
}

fn same_file(a: &Path, b: &Path) -> bool {
    a == b
        || match (a.canonicalize(), b.canonicalize()) {
            (Ok(x), Ok(y)) => x == y,
            _ => false,
        }
}

/// One compile of a program.
#[derive(Debug)]
pub struct Analysis {
    pub key: ProgramKey,
    /// Every file the compile read: the program's, then what they include. Each file's name
    /// is its path.
    pub files: Files,
    pub inputs: Vec<Input>,
    pub compiled: Option<Compiled>,
    /// The last compile of the program that succeeded, while this one fails (a half-typed
    /// line): hover still shows the layout it had.
    pub previous: Option<Compiled>,
    /// Errors and warnings, in the user's files.
    pub diagnostics: Vec<Diagnostic>,
}

impl Analysis {
    /// Compiles `key` with the workspace's texts (a panic anywhere is an internal error
    /// diagnostic: `compile_program` catches it).
    pub fn run(ws: &Workspace, key: &ProgramKey) -> Analysis {
        let mut files = Files::new();
        let mut inputs = Vec::new();
        for (path, stage) in &key.files {
            let text = ws.text(path).unwrap_or_default();
            inputs.push(files.add_stage(path.display().to_string(), text, *stage));
        }
        let lower = glint_core::LowerOptions {
            defines: key.defines.clone(),
            include_dirs: key.include_dirs.clone(),
            ..glint_core::LowerOptions::default()
        };
        let options = Options {
            lower,
            ..Options::default()
        };
        let (compiled, diagnostics) = match compile_with_includes(&mut files, &inputs, &options) {
            Ok(mut c) => {
                let d = std::mem::take(&mut c.warnings);
                (Some(c), d)
            }
            Err(d) => (None, d),
        };
        Analysis {
            key: key.clone(),
            files,
            inputs,
            compiled,
            previous: None,
            diagnostics,
        }
    }

    /// This compile, or the last that succeeded.
    pub fn last_good(&self) -> Option<&Compiled> {
        self.compiled.as_ref().or(self.previous.as_ref())
    }

    /// The file id of `path` among the files this compile read.
    pub fn file_of(&self, path: &Path) -> Option<FileId> {
        let name = path.display().to_string();
        self.files
            .iter()
            .find(|(_, f)| f.name == name)
            .map(|(id, _)| id)
    }

    pub fn path(&self, id: FileId) -> PathBuf {
        PathBuf::from(&self.files.get(id).name)
    }

    /// The stage of the program file `id` (`None` for an included file).
    pub fn stage_of(&self, id: FileId) -> Option<Stage> {
        self.inputs.iter().find(|i| i.file == id).map(|i| i.stage)
    }
}
