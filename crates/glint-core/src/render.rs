//! Renders diagnostics for people and for tools: `human` (codespan-reporting, as naga does),
//! `gcc`, `glslang` (the form glslangValidator prints, for editor plugins) and `json`.

use std::fmt::Write as _;
use std::str::FromStr;

use codespan_reporting::diagnostic as cs;
use codespan_reporting::files as cs_files;
use codespan_reporting::term::{self, termcolor};
use glint_compat::{Diagnostic, Files, Severity};

#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum MessageFormat {
    #[default]
    Human,
    Gcc,
    Glslang,
    Json,
}

impl FromStr for MessageFormat {
    type Err = String;

    fn from_str(s: &str) -> Result<Self, String> {
        Ok(match s {
            "human" => MessageFormat::Human,
            "gcc" => MessageFormat::Gcc,
            "glslang" => MessageFormat::Glslang,
            "json" => MessageFormat::Json,
            other => {
                return Err(format!(
                    "unknown message format '{other}' (expected human, gcc, glslang or json)"
                ))
            }
        })
    }
}

/// Where a diagnostic is, in the user's terms.
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize)]
pub struct Location {
    pub file: String,
    pub line: usize,
    pub column: usize,
    pub end_line: usize,
    pub end_column: usize,
}

pub fn location(files: &Files, d: &Diagnostic) -> Option<Location> {
    let span = d.primary_span()?;
    let f = files.get(span.file);
    let (line, column) = f.line_col(span.start as usize);
    let (end_line, end_column) = f.line_col(span.end as usize);
    Some(Location {
        file: f.shown_name().to_string(),
        line,
        column,
        end_line,
        end_column,
    })
}

#[derive(serde::Serialize)]
struct JsonDiagnostic<'a> {
    file: Option<&'a str>,
    line: Option<usize>,
    column: Option<usize>,
    end_line: Option<usize>,
    end_column: Option<usize>,
    severity: String,
    code: &'a str,
    message: &'a str,
    notes: &'a [String],
}

/// A problem outside the shaders (exit status 2: a missing file, a bad option), in `format`:
/// `glint: error: file: message` for people, `file: error: message` (gcc), `ERROR: file:
/// message` (glslang), and for `json` one object with the diagnostics' keys, `code` "usage",
/// no line. Ends with a newline.
pub fn usage_error(format: MessageFormat, file: Option<&str>, message: &str) -> String {
    let message = capped(message);
    let at = file.map_or_else(String::new, |f| format!("{f}: "));
    match format {
        MessageFormat::Human => format!("glint: error: {at}{message}\n"),
        MessageFormat::Gcc => match file {
            Some(f) => format!("{f}: error: {message}\n"),
            None => format!("glint: error: {message}\n"),
        },
        MessageFormat::Glslang => format!("ERROR: {at}{message}\n"),
        MessageFormat::Json => {
            let j = JsonDiagnostic {
                file,
                line: None,
                column: None,
                end_line: None,
                end_column: None,
                severity: "error".into(),
                code: "usage",
                message: &message,
                notes: &[],
            };
            format!("{}\n", serde_json::to_string(&j).unwrap_or_default())
        }
    }
}

/// Messages and notes longer than this are cut (an `#error` line can be megabytes long).
const MAX_MESSAGE_CHARS: usize = 1000;

/// `text`, cut to [`MAX_MESSAGE_CHARS`] with a note of how much was left out.
fn capped(text: &str) -> std::borrow::Cow<'_, str> {
    match text.char_indices().nth(MAX_MESSAGE_CHARS) {
        None => std::borrow::Cow::Borrowed(text),
        Some((at, _)) => std::borrow::Cow::Owned(format!(
            "{}... ({} more bytes)",
            &text[..at],
            text.len() - at
        )),
    }
}

/// One line for a diagnostic, as rustc's short form and cargo's build-script warnings want it:
/// `file:line:col: warning[W1001]: message` (no file for one without a place).
pub fn one_line(files: &Files, d: &Diagnostic) -> String {
    match location(files, d) {
        Some(l) => format!(
            "{}:{}:{}: {}[{}]: {}",
            l.file, l.line, l.column, d.severity, d.code, d.message
        ),
        None => format!("{}[{}]: {}", d.severity, d.code, d.message),
    }
}

/// `d` with its message, label messages and notes cut to [`MAX_MESSAGE_CHARS`].
fn capped_diagnostic(d: &Diagnostic) -> Diagnostic {
    let mut d = d.clone();
    d.message = capped(&d.message).into_owned();
    for l in &mut d.labels {
        l.message = capped(&l.message).into_owned();
    }
    for n in &mut d.notes {
        *n = capped(n).into_owned();
    }
    d
}

/// Renders `diags` in `format`; `color` adds ANSI colours to the human format. Messages and
/// notes are cut to 1000 characters, and a source line longer than 240 to a window around
/// the column, as rustc does.
pub fn render(files: &Files, diags: &[Diagnostic], format: MessageFormat, color: bool) -> String {
    let long = |d: &Diagnostic| {
        d.message.len() > MAX_MESSAGE_CHARS
            || d.notes.iter().any(|n| n.len() > MAX_MESSAGE_CHARS)
            || d.labels.iter().any(|l| l.message.len() > MAX_MESSAGE_CHARS)
    };
    if diags.iter().any(long) {
        let cut: Vec<Diagnostic> = diags.iter().map(capped_diagnostic).collect();
        return render_capped(files, &cut, format, color);
    }
    render_capped(files, diags, format, color)
}

fn render_capped(
    files: &Files,
    diags: &[Diagnostic],
    format: MessageFormat,
    color: bool,
) -> String {
    match format {
        MessageFormat::Human => render_human(files, diags, color),
        MessageFormat::Gcc => {
            let mut out = String::new();
            for d in diags {
                match location(files, d) {
                    Some(l) => {
                        let _ = writeln!(
                            out,
                            "{}:{}:{}: {}: {} [{}]",
                            l.file, l.line, l.column, d.severity, d.message, d.code
                        );
                    }
                    None => {
                        let _ = writeln!(out, "glint: {}: {} [{}]", d.severity, d.message, d.code);
                    }
                }
                write_secondary(files, d, &mut out, "", "note: ");
            }
            out
        }
        MessageFormat::Glslang => {
            let mut out = String::new();
            let mut errors = 0;
            for d in diags {
                let kind = match d.severity {
                    Severity::Error => {
                        errors += 1;
                        "ERROR"
                    }
                    Severity::Warning => "WARNING",
                    Severity::Note => "NOTE",
                };
                match location(files, d) {
                    Some(l) => {
                        let _ = writeln!(out, "{kind}: {}:{}: {}", l.file, l.line, d.message);
                    }
                    None => {
                        let _ = writeln!(out, "{kind}: {}", d.message);
                    }
                }
            }
            if errors > 0 {
                let _ = writeln!(
                    out,
                    "ERROR: {errors} compilation error{}.  No code generated.",
                    if errors == 1 { "" } else { "s" }
                );
            }
            out
        }
        MessageFormat::Json => {
            let mut out = String::new();
            for d in diags {
                let l = location(files, d);
                let j = JsonDiagnostic {
                    file: l.as_ref().map(|l| l.file.as_str()),
                    line: l.as_ref().map(|l| l.line),
                    column: l.as_ref().map(|l| l.column),
                    end_line: l.as_ref().map(|l| l.end_line),
                    end_column: l.as_ref().map(|l| l.end_column),
                    severity: d.severity.to_string(),
                    code: d.code,
                    message: &d.message,
                    notes: &d.notes,
                };
                out.push_str(&serde_json::to_string(&j).expect("plain data serializes"));
                out.push('\n');
            }
            out
        }
    }
}

/// Source lines longer than this are shown as a window around the label.
const MAX_SNIPPET_CHARS: usize = 240;

/// The line of `files` that a label's start is on, as (its text, its byte offset in the file).
fn label_line<'f>(files: &'f Files, l: &glint_compat::Label) -> (&'f str, usize) {
    let text = &files.get(l.span.file).text;
    let at = (l.span.start as usize).min(text.len());
    let start = text[..at].rfind('\n').map_or(0, |i| i + 1);
    let end = text[at..].find('\n').map_or(text.len(), |i| at + i);
    (&text[start..end], start)
}

/// The secondary labels of `d` (`file:line:col: message`) and then its notes, a line each,
/// every line after `lead`, `kind` before each message ("note: " in gcc's format).
fn write_secondary(files: &Files, d: &Diagnostic, out: &mut String, lead: &str, kind: &str) {
    for label in d.labels.iter().filter(|l| !l.primary) {
        let f = files.get(label.span.file);
        let (line, col) = f.line_col(label.span.start as usize);
        let _ = writeln!(
            out,
            "{lead}{}:{line}:{col}: {kind}{}",
            f.shown_name(),
            label.message
        );
    }
    for n in &d.notes {
        let _ = writeln!(out, "{lead}{kind}{n}");
    }
}

/// A diagnostic whose primary label is on a very long line, by hand in codespan's layout:
/// the line cut to a window of [`MAX_SNIPPET_CHARS`] around the label, with `...` where it was
/// cut, the column the user's.
fn render_windowed(files: &Files, d: &Diagnostic, out: &mut String) {
    let Some(l) = d.labels.iter().find(|l| l.primary) else {
        return;
    };
    let (line_text, line_start) = label_line(files, l);
    let f = files.get(l.span.file);
    let (line, column) = f.line_col(l.span.start as usize);
    let gutter = line.to_string().len();
    let pad = " ".repeat(gutter);
    let _ = writeln!(out, "{}[{}]: {}", d.severity, d.code, d.message);
    let _ = writeln!(out, "{pad} ┌─ {}:{line}:{column}", f.shown_name());
    let _ = writeln!(out, "{pad} │");
    // The window, in bytes of the line, on character boundaries.
    let at = (l.span.start as usize - line_start).min(line_text.len());
    let width = ((l.span.end - l.span.start) as usize).clamp(1, MAX_SNIPPET_CHARS / 2);
    let floor = |mut i: usize| {
        while !line_text.is_char_boundary(i) {
            i -= 1;
        }
        i
    };
    let from = floor(at.saturating_sub(MAX_SNIPPET_CHARS / 4));
    let to = floor((at + width + MAX_SNIPPET_CHARS / 2).min(line_text.len()));
    let (lead, tail) = (
        if from > 0 { "..." } else { "" },
        if to < line_text.len() { "..." } else { "" },
    );
    let _ = writeln!(out, "{line} │ {lead}{}{tail}", &line_text[from..to]);
    let caret_at = lead.len() + line_text[from..at].chars().count();
    let carets = line_text[at..floor((at + width).min(line_text.len()))]
        .chars()
        .count()
        .max(1);
    let _ = writeln!(
        out,
        "{pad} │ {}{} {}",
        " ".repeat(caret_at),
        "^".repeat(carets),
        l.message
    );
    write_secondary(files, d, out, &format!("{pad} = "), "");
    out.push('\n');
}

fn render_human(files: &Files, diags: &[Diagnostic], color: bool) -> String {
    let windowed = |d: &Diagnostic| {
        d.labels
            .iter()
            .any(|l| label_line(files, l).0.len() > MAX_SNIPPET_CHARS)
    };
    if diags.iter().any(windowed) {
        // One at a time, in order: the long-line ones by hand, the others by codespan.
        let mut out = String::new();
        for d in diags {
            if windowed(d) {
                render_windowed(files, d, &mut out);
            } else {
                out.push_str(&render_human(files, std::slice::from_ref(d), color));
            }
        }
        return out;
    }
    let sf = CodespanFiles(files);
    let mut buf = if color {
        termcolor::Buffer::ansi()
    } else {
        termcolor::Buffer::no_color()
    };
    let config = term::Config::default();
    for d in diags {
        let sev = match d.severity {
            Severity::Error => cs::Severity::Error,
            Severity::Warning => cs::Severity::Warning,
            Severity::Note => cs::Severity::Note,
        };
        let labels = d
            .labels
            .iter()
            .map(|l| {
                let style = if l.primary {
                    cs::LabelStyle::Primary
                } else {
                    cs::LabelStyle::Secondary
                };
                cs::Label::new(
                    style,
                    l.span.file.0 as usize,
                    l.span.start as usize..l.span.end as usize,
                )
                .with_message(l.message.clone())
            })
            .collect();
        let diag = cs::Diagnostic::new(sev)
            .with_code(d.code)
            .with_message(d.message.clone())
            .with_labels(labels)
            .with_notes(d.notes.clone());
        if term::emit(&mut buf, &config, &sf, &diag).is_err() {
            let _ = std::io::Write::write_all(
                &mut buf,
                format!("{}: {}\n", d.severity, d.message).as_bytes(),
            );
        }
    }
    // codespan writes the sources' text (valid UTF-8) and its own: checked, not copied.
    String::from_utf8(buf.into_inner())
        .unwrap_or_else(|e| String::from_utf8_lossy(e.as_bytes()).into_owned())
}

/// glint's files as codespan reads them: codespan numbers lines as [`SourceFile::line_number`]
/// does (following `#line`), and shows each file's own text.
struct CodespanFiles<'a>(&'a Files);

impl CodespanFiles<'_> {
    fn file(&self, id: usize) -> Result<&glint_compat::SourceFile, cs_files::Error> {
        let id = u32::try_from(id).map_err(|_| cs_files::Error::FileMissing)?;
        if (id as usize) < self.0.len() {
            Ok(self.0.get(glint_compat::FileId(id)))
        } else {
            Err(cs_files::Error::FileMissing)
        }
    }
}

impl<'a> cs_files::Files<'a> for CodespanFiles<'a> {
    type FileId = usize;
    type Name = &'a str;
    type Source = &'a str;

    fn name(&'a self, id: usize) -> Result<&'a str, cs_files::Error> {
        Ok(self.file(id)?.shown_name())
    }

    fn source(&'a self, id: usize) -> Result<&'a str, cs_files::Error> {
        Ok(&self.file(id)?.text)
    }

    fn line_index(&'a self, id: usize, byte_index: usize) -> Result<usize, cs_files::Error> {
        Ok(self.file(id)?.line_index(byte_index))
    }

    fn line_number(&'a self, id: usize, line_index: usize) -> Result<usize, cs_files::Error> {
        Ok(self.file(id)?.line_number(line_index))
    }

    fn line_range(
        &'a self,
        id: usize,
        line_index: usize,
    ) -> Result<std::ops::Range<usize>, cs_files::Error> {
        let f = self.file(id)?;
        let starts = f.line_starts();
        let start = |i: usize| match i.cmp(&starts.len()) {
            std::cmp::Ordering::Less => Ok(starts[i]),
            std::cmp::Ordering::Equal => Ok(f.text.len()),
            std::cmp::Ordering::Greater => Err(cs_files::Error::LineTooLarge {
                given: i,
                max: starts.len() - 1,
            }),
        };
        Ok(start(line_index)?..start(line_index + 1)?)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glint_compat::Span;

    fn one() -> (Files, Vec<Diagnostic>) {
        let mut files = Files::new();
        let f = files.add("a.frag", "void main() {\n  x = 1.0;\n}\n");
        let d = Diagnostic::error("E1001", "'x' is not declared").at(Span::new(f, 16, 17), "here");
        (files, vec![d])
    }

    #[test]
    fn gcc_and_glslang_forms() {
        let (files, d) = one();
        assert_eq!(
            render(&files, &d, MessageFormat::Gcc, false),
            "a.frag:2:3: error: 'x' is not declared [E1001]\n"
        );
        assert_eq!(
            render(&files, &d, MessageFormat::Glslang, false),
            "ERROR: a.frag:2: 'x' is not declared\nERROR: 1 compilation error.  No code generated.\n"
        );
    }

    #[test]
    fn json_has_the_documented_keys() {
        let (files, d) = one();
        let v: serde_json::Value =
            serde_json::from_str(render(&files, &d, MessageFormat::Json, false).trim())
                .expect("valid JSON");
        assert_eq!(v["file"], "a.frag");
        assert_eq!(
            (v["line"].as_u64(), v["column"].as_u64()),
            (Some(2), Some(3))
        );
        assert_eq!(
            (v["end_line"].as_u64(), v["end_column"].as_u64()),
            (Some(2), Some(4))
        );
        assert_eq!(v["severity"], "error");
        assert_eq!(v["code"], "E1001");
    }

    #[test]
    fn human_shows_the_line_and_a_caret() {
        let (files, d) = one();
        let s = render(&files, &d, MessageFormat::Human, false);
        assert!(s.contains("error[E1001]: 'x' is not declared"), "{s}");
        assert!(s.contains("┌─ a.frag:2:3"), "{s}");
        assert!(s.contains("  x = 1.0;"), "{s}");
        assert!(s.contains("^ here"), "{s}");
    }

    #[test]
    fn long_lines_and_messages_are_cut() {
        let mut files = Files::new();
        let mut text = "x".repeat(1 << 20);
        text.push_str(" bad ");
        text.push_str(&"y".repeat(1 << 20));
        let f = files.add("long.frag", text);
        let at = (1 << 20) + 1;
        let d =
            Diagnostic::error("E1001", "m".repeat(1 << 20)).at(Span::new(f, at, at + 3), "here");
        let s = render(&files, &[d], MessageFormat::Human, false);
        assert!(s.len() < 3000, "{} bytes", s.len());
        assert!(s.contains("┌─ long.frag:1:1048578"), "{s}");
        assert!(
            s.contains("1 │ ...xxxx") && s.contains("xxxx bad yyyy") && s.contains("yyyy...\n"),
            "{s}"
        );
        assert!(s.contains("^^^ here"), "{s}");
        assert!(s.contains("... (1047576 more bytes)"), "{s}");
        // The caret stands under the label.
        let snippet = s.lines().find(|l| l.contains(" bad ")).expect("snippet");
        let caret = s.lines().find(|l| l.contains("^^^")).expect("caret");
        assert_eq!(snippet.find(" bad ").map(|i| i + 1), caret.find('^'));
    }
}
