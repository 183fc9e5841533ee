//! The one diagnostic type of the whole pipeline, and the source files it points into.

use std::fmt;

/// Index of a file in [`Files`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct FileId(pub u32);

/// A byte range in one of the user's files.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Span {
    pub file: FileId,
    pub start: u32,
    pub end: u32,
}

impl Span {
    pub fn new(file: FileId, start: usize, end: usize) -> Self {
        Span {
            file,
            start: start as u32,
            end: end as u32,
        }
    }

    /// The smallest span covering both (same file assumed; `self`'s file wins).
    pub fn to(self, other: Span) -> Span {
        if self.file != other.file {
            return self;
        }
        Span {
            file: self.file,
            start: self.start.min(other.start),
            end: self.end.max(other.end),
        }
    }
}

/// A user's source file: its name as given on the command line and its text.
#[derive(Clone, Debug)]
pub struct SourceFile {
    /// The file's path as glint reads it (includes resolve next to it).
    pub name: String,
    pub text: String,
    line_starts: Vec<usize>,
    /// How diagnostics name the file, where that is not `name` (glint-build names files as
    /// cargo names rustc's: relative to the workspace root).
    pub shown: Option<String>,
    /// The file's live `#line` directives, in order, as the preprocessor found them (set once,
    /// by [`SourceFile::set_line_directives`]): diagnostics number lines as they say.
    line_directives: std::sync::OnceLock<Vec<LineDirective>>,
}

/// `#line N`: from the zero-based physical line `physical` on, lines are numbered from
/// `number`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LineDirective {
    pub physical: usize,
    pub number: i64,
}

impl SourceFile {
    /// The name diagnostics show: [`SourceFile::shown`], else the path.
    pub fn shown_name(&self) -> &str {
        self.shown.as_deref().unwrap_or(&self.name)
    }

    pub fn new(name: impl Into<String>, text: impl Into<String>) -> Self {
        let text = text.into();
        let mut line_starts = vec![0];
        line_starts.extend(text.match_indices('\n').map(|(i, _)| i + 1));
        SourceFile {
            shown: None,
            name: name.into(),
            text,
            line_starts,
            line_directives: std::sync::OnceLock::new(),
        }
    }

    /// Records the file's `#line` directives (the first call wins: every stage that includes
    /// the file finds the same ones).
    pub fn set_line_directives(&self, directives: Vec<LineDirective>) {
        let _ = self.line_directives.set(directives);
    }

    /// The line number diagnostics give the zero-based physical line `line`: `line + 1`, or
    /// what the last `#line` before it says.
    pub fn line_number(&self, line: usize) -> usize {
        let dirs = self.line_directives.get().map_or(&[][..], Vec::as_slice);
        match dirs.iter().rev().find(|d| d.physical <= line) {
            Some(d) => {
                let n = d.number.saturating_add((line - d.physical) as i64);
                usize::try_from(n.max(0)).unwrap_or(0)
            }
            None => line + 1,
        }
    }

    /// The zero-based physical line of a byte offset.
    pub fn line_index(&self, offset: usize) -> usize {
        let offset = offset.min(self.text.len());
        match self.line_starts.binary_search(&offset) {
            Ok(i) => i,
            Err(i) => i - 1,
        }
    }

    /// The line (numbered as `#line` directives say, see [`SourceFile::line_number`]) and
    /// one-based column (in characters) of a byte offset.
    pub fn line_col(&self, offset: usize) -> (usize, usize) {
        let (line, col) = self.physical_line_col(offset);
        (self.line_number(line - 1), col)
    }

    /// One-based physical line and column (in characters) of a byte offset, whatever `#line`
    /// says: where an editor shows it.
    pub fn physical_line_col(&self, offset: usize) -> (usize, usize) {
        let offset = offset.min(self.text.len());
        let line = match self.line_starts.binary_search(&offset) {
            Ok(i) => i,
            Err(i) => i - 1,
        };
        let start = self.line_starts[line];
        let col = self
            .text
            .get(start..offset)
            .map_or(offset - start, |s| s.chars().count());
        (line + 1, col + 1)
    }

    /// The byte range of a zero-based line, without its line break.
    pub fn line_range(&self, line: usize) -> std::ops::Range<usize> {
        let start = self
            .line_starts
            .get(line)
            .copied()
            .unwrap_or(self.text.len());
        let end = self
            .line_starts
            .get(line + 1)
            .map_or(self.text.len(), |e| e - 1);
        let end = if end > start && self.text.as_bytes().get(end - 1) == Some(&b'\r') {
            end - 1
        } else {
            end
        };
        start..end.max(start)
    }

    pub fn line_starts(&self) -> &[usize] {
        &self.line_starts
    }
}

/// Every file a run reads, so that a [`Span`] can be shown.
#[derive(Clone, Debug, Default)]
pub struct Files {
    files: Vec<SourceFile>,
    /// Which file each `#include "name"` in a file means, as `load_includes_with` found.
    includes: Vec<(FileId, String, FileId)>,
}

impl Files {
    pub fn new() -> Self {
        Files::default()
    }

    pub fn add(&mut self, name: impl Into<String>, text: impl Into<String>) -> FileId {
        self.files.push(SourceFile::new(name, text));
        FileId(self.files.len() as u32 - 1)
    }

    /// Sets how diagnostics name each file: `show` maps a file's path to its shown name
    /// (`None` keeps the path).
    pub fn set_shown_names(&mut self, mut show: impl FnMut(&str) -> Option<String>) {
        for f in &mut self.files {
            f.shown = show(&f.name);
        }
    }

    /// Records that `#include "name"` in `includer` means `file` (what `load_includes_with`
    /// found through its loader; the lowering reads no files and asks [`Files::included`]).
    pub fn record_include(&mut self, includer: FileId, name: String, file: FileId) {
        if self.included(includer, &name).is_none() {
            self.includes.push((includer, name, file));
        }
    }

    /// The file `#include "name"` in `includer` means, if one was recorded.
    pub fn included(&self, includer: FileId, name: &str) -> Option<FileId> {
        self.includes
            .iter()
            .find(|(i, n, _)| *i == includer && n == name)
            .map(|&(_, _, f)| f)
    }

    pub fn get(&self, id: FileId) -> &SourceFile {
        &self.files[id.0 as usize]
    }

    /// How many files there are.
    pub fn len(&self) -> usize {
        self.files.len()
    }

    pub fn is_empty(&self) -> bool {
        self.files.is_empty()
    }

    pub fn iter(&self) -> impl Iterator<Item = (FileId, &SourceFile)> {
        self.files
            .iter()
            .enumerate()
            .map(|(i, f)| (FileId(i as u32), f))
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Severity {
    Note,
    Warning,
    Error,
}

impl fmt::Display for Severity {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Severity::Note => "note",
            Severity::Warning => "warning",
            Severity::Error => "error",
        })
    }
}

/// A span with a message, shown under the source line.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Label {
    pub span: Span,
    pub message: String,
    pub primary: bool,
}

/// What glint tells the user: severity, a stable code, a message, places in the user's files
/// (the first primary label is *the* location) and notes.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Diagnostic {
    pub severity: Severity,
    pub code: &'static str,
    pub message: String,
    pub labels: Vec<Label>,
    pub notes: Vec<String>,
}

impl Diagnostic {
    pub fn new(severity: Severity, code: &'static str, message: impl Into<String>) -> Self {
        Diagnostic {
            severity,
            code,
            message: message.into(),
            labels: Vec::new(),
            notes: Vec::new(),
        }
    }

    pub fn error(code: &'static str, message: impl Into<String>) -> Self {
        Self::new(Severity::Error, code, message)
    }

    pub fn warning(code: &'static str, message: impl Into<String>) -> Self {
        Self::new(Severity::Warning, code, message)
    }

    /// Adds the primary label.
    pub fn at(mut self, span: Span, message: impl Into<String>) -> Self {
        self.labels.push(Label {
            span,
            message: message.into(),
            primary: true,
        });
        self
    }

    /// Adds a secondary label.
    pub fn also(mut self, span: Span, message: impl Into<String>) -> Self {
        self.labels.push(Label {
            span,
            message: message.into(),
            primary: false,
        });
        self
    }

    pub fn note(mut self, note: impl Into<String>) -> Self {
        self.notes.push(note.into());
        self
    }

    /// The span the diagnostic is reported at, if any.
    pub fn primary_span(&self) -> Option<Span> {
        self.labels
            .iter()
            .find(|l| l.primary)
            .or(self.labels.first())
            .map(|l| l.span)
    }

    pub fn is_error(&self) -> bool {
        self.severity == Severity::Error
    }
}

impl fmt::Display for Diagnostic {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}[{}]: {}", self.severity, self.code, self.message)
    }
}

/// The diagnostics of one run, in the order they were found.
#[derive(Clone, Debug, Default)]
pub struct Diagnostics(pub Vec<Diagnostic>);

impl Diagnostics {
    pub fn push(&mut self, d: Diagnostic) {
        self.0.push(d);
    }

    pub fn has_errors(&self) -> bool {
        self.0.iter().any(Diagnostic::is_error)
    }

    pub fn extend(&mut self, other: impl IntoIterator<Item = Diagnostic>) {
        self.0.extend(other);
    }
}
