//! Renders diagnostics for people and for tools: `human` (codespan-reporting, as naga does),
//! `gcc`, `glslang` (the form glslangValidator prints, for editor plugins) and `json`.

use std::fmt::Write as _;
use std::str::FromStr;

use codespan_reporting::diagnostic as cs;
use codespan_reporting::files::SimpleFiles;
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
        file: f.name.clone(),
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

/// Renders `diags` in `format`; `color` adds ANSI colours to the human format.
pub fn render(files: &Files, diags: &[Diagnostic], format: MessageFormat, color: bool) -> String {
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
                for label in d.labels.iter().filter(|l| !l.primary) {
                    let f = files.get(label.span.file);
                    let (line, col) = f.line_col(label.span.start as usize);
                    let _ = writeln!(out, "{}:{line}:{col}: note: {}", f.name, label.message);
                }
                for n in &d.notes {
                    let _ = writeln!(out, "note: {n}");
                }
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

fn render_human(files: &Files, diags: &[Diagnostic], color: bool) -> String {
    let mut sf = SimpleFiles::new();
    let ids: Vec<usize> = files
        .iter()
        .map(|(_, f)| sf.add(f.name.clone(), f.text.clone()))
        .collect();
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
                    ids[l.span.file.0 as usize],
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
    String::from_utf8_lossy(buf.as_slice()).into_owned()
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
}
