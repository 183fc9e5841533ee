//! Between glint's byte offsets and diagnostics and the protocol's positions (lines and
//! UTF-16 code units, the protocol's default encoding) and diagnostics.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use glint_core::{Diagnostic, Severity};
use lsp_types as lsp;

use crate::analysis::Analysis;

/// The protocol position of byte `offset` in `text`.
pub fn position(text: &str, offset: usize) -> lsp::Position {
    let offset = floor_char(text, offset.min(text.len()));
    let line_start = text[..offset].rfind('\n').map_or(0, |i| i + 1);
    let line = text[..line_start].matches('\n').count();
    let character = text[line_start..offset].encode_utf16().count();
    lsp::Position::new(line as u32, character as u32)
}

/// The byte offset of protocol position `pos` in `text` (clamped to the line's end, and to
/// the text's end past its last line).
pub fn offset(text: &str, pos: lsp::Position) -> usize {
    let mut start = 0;
    for _ in 0..pos.line {
        match text[start..].find('\n') {
            Some(i) => start += i + 1,
            None => return text.len(),
        }
    }
    let line_end = text[start..].find('\n').map_or(text.len(), |i| start + i);
    let mut units = 0u32;
    for (i, c) in text[start..line_end].char_indices() {
        if units >= pos.character {
            return start + i;
        }
        units += c.len_utf16() as u32;
    }
    line_end
}

fn floor_char(text: &str, mut i: usize) -> usize {
    while !text.is_char_boundary(i) {
        i -= 1;
    }
    i
}

pub fn range(text: &str, start: usize, end: usize) -> lsp::Range {
    lsp::Range::new(position(text, start), position(text, end.max(start)))
}

pub fn uri(path: &Path) -> Option<lsp::Uri> {
    let s = path.to_str()?;
    let mut out = String::from("file://");
    for b in s.bytes() {
        match b {
            b'a'..=b'z' | b'A'..=b'Z' | b'0'..=b'9' | b'/' | b'-' | b'_' | b'.' | b'~' => {
                out.push(b as char);
            }
            _ => out.push_str(&format!("%{b:02X}")),
        }
    }
    out.parse().ok()
}

/// The path of a `file://` URI (percent-decoded); `None` for any other scheme.
pub fn path(uri: &lsp::Uri) -> Option<PathBuf> {
    let s = uri.as_str().strip_prefix("file://")?;
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' && i + 2 < bytes.len() {
            if let Ok(b) = u8::from_str_radix(&s[i + 1..i + 3], 16) {
                out.push(b);
                i += 3;
                continue;
            }
        }
        out.push(bytes[i]);
        i += 1;
    }
    String::from_utf8(out).ok().map(PathBuf::from)
}

fn severity(s: Severity) -> lsp::DiagnosticSeverity {
    match s {
        Severity::Error => lsp::DiagnosticSeverity::ERROR,
        Severity::Warning => lsp::DiagnosticSeverity::WARNING,
        _ => lsp::DiagnosticSeverity::INFORMATION,
    }
}

/// The analysis's diagnostics by file, each in the file of its primary label; a diagnostic
/// with labels in other files (a link error names both stages) is also shown in each of
/// them, at its label there, the other places as related information.
pub fn diagnostics(a: &Analysis) -> BTreeMap<PathBuf, Vec<lsp::Diagnostic>> {
    let mut out: BTreeMap<PathBuf, Vec<lsp::Diagnostic>> = BTreeMap::new();
    for (path, _) in &a.key.files {
        out.entry(path.clone()).or_default();
    }
    for d in &a.diagnostics {
        let places = places(a, d);
        let Some(primary) = places.first() else {
            continue;
        };
        let mut shown_in = vec![primary.0.clone()];
        for (i, (file, range, _)) in places.iter().enumerate() {
            if i > 0 && shown_in.contains(file) {
                continue;
            }
            shown_in.push(file.clone());
            let related: Vec<lsp::DiagnosticRelatedInformation> = places
                .iter()
                .enumerate()
                .filter(|(j, _)| *j != i)
                .filter_map(|(_, (f, r, m))| {
                    Some(lsp::DiagnosticRelatedInformation {
                        location: lsp::Location::new(uri(f)?, *r),
                        message: if m.is_empty() {
                            d.message.clone()
                        } else {
                            m.clone()
                        },
                    })
                })
                .collect();
            let mut message = d.message.clone();
            for n in &d.notes {
                message.push_str("\nnote: ");
                message.push_str(n);
            }
            out.entry(file.clone()).or_default().push(lsp::Diagnostic {
                range: *range,
                severity: Some(severity(d.severity)),
                code: Some(lsp::NumberOrString::String(d.code.to_string())),
                source: Some("glint".into()),
                message,
                related_information: (!related.is_empty()).then_some(related),
                ..lsp::Diagnostic::default()
            });
        }
    }
    out
}

/// Each label of `d` as (file, range, message), the primary first; a diagnostic without a
/// label is placed at the start of the program's first file.
fn places(a: &Analysis, d: &Diagnostic) -> Vec<(PathBuf, lsp::Range, String)> {
    let mut labels: Vec<&glint_compat::Label> = d.labels.iter().collect();
    labels.sort_by_key(|l| !l.primary);
    let mut out: Vec<(PathBuf, lsp::Range, String)> = labels
        .into_iter()
        .filter(|l| a.files.iter().any(|(id, _)| id == l.span.file))
        .map(|l| {
            let f = a.files.get(l.span.file);
            (
                PathBuf::from(&f.name),
                range(&f.text, l.span.start as usize, l.span.end as usize),
                l.message.clone(),
            )
        })
        .collect();
    if out.is_empty() {
        if let Some((p, _)) = a.key.files.first() {
            out.push((p.clone(), lsp::Range::default(), String::new()));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn positions_count_utf16_units() {
        // 'é' is one UTF-16 unit and two bytes; the emoji two units and four bytes.
        let text = "ab\n\u{e9}x\u{1F600}y\n";
        assert_eq!(position(text, 0), lsp::Position::new(0, 0));
        assert_eq!(position(text, 3), lsp::Position::new(1, 0));
        assert_eq!(position(text, 6), lsp::Position::new(1, 2));
        assert_eq!(position(text, 10), lsp::Position::new(1, 4));
        for i in [0, 1, 2, 3, 5, 6, 10, 11, 12] {
            assert_eq!(offset(text, position(text, i)), i, "offset {i}");
        }
        assert_eq!(offset(text, lsp::Position::new(0, 99)), 2);
        assert_eq!(offset(text, lsp::Position::new(9, 0)), text.len());
    }

    #[test]
    fn uris_round_trip() {
        let p = PathBuf::from("/tmp/a b/l\u{e9}cture.vert");
        let u = uri(&p).expect("a uri");
        assert_eq!(u.as_str(), "file:///tmp/a%20b/l%C3%A9cture.vert");
        assert_eq!(path(&u), Some(p));
    }
}
