//! The lowered source and its map back to the user's files.

use crate::diag::{Files, Span};
use crate::lex::Token;

#[derive(Clone, Copy, Debug)]
struct Entry {
    out: u32,
    len: u32,
    span: Span,
    /// The output text is the user's text, byte for byte, so offsets inside map exactly.
    exact: bool,
}

/// Maps byte offsets of lowered GLSL back to spans in the user's files. Every byte of the
/// lowered text that is not white space belongs to some entry.
#[derive(Clone, Debug, Default)]
pub struct SourceMap {
    entries: Vec<Entry>,
}

impl SourceMap {
    /// The user's span for the lowered range `start..end`.
    pub fn map(&self, start: usize, end: usize) -> Option<Span> {
        let first = self.find(start)?;
        let mut span = self.point(first, start);
        if end > start {
            if let Some(last) = self.find(end.saturating_sub(1)) {
                let e = self.point(last, end.saturating_sub(1));
                if e.file == span.file && e.start >= span.start {
                    span.end = e.end.max(span.end);
                    if self.entries[last].exact {
                        span.end = e.start + 1;
                    }
                }
            }
        }
        Some(span)
    }

    fn find(&self, offset: usize) -> Option<usize> {
        let offset = offset as u32;
        let i = self.entries.partition_point(|e| e.out <= offset);
        if i == 0 {
            return (!self.entries.is_empty()).then_some(0);
        }
        // Offsets in white space between entries belong to the entry before them.
        Some(i - 1)
    }

    fn point(&self, i: usize, offset: usize) -> Span {
        let e = self.entries[i];
        let delta = (offset as u32).saturating_sub(e.out);
        if e.exact && delta < e.len {
            Span {
                file: e.span.file,
                start: e.span.start + delta,
                end: e.span.start + delta + 1,
            }
        } else {
            e.span
        }
    }
}

/// Writes lowered GLSL, keeping the user's line breaks and indentation between tokens.
#[derive(Debug)]
pub struct Writer<'a> {
    files: &'a Files,
    pub text: String,
    map: SourceMap,
    last: Option<Span>,
    last_line: u32,
}

impl<'a> Writer<'a> {
    pub fn new(files: &'a Files) -> Self {
        Self::with_capacity(files, 0, 0)
    }

    /// A writer with room for `bytes` of text and `entries` map entries (about one a token),
    /// so that writing does not grow them again and again.
    pub fn with_capacity(files: &'a Files, bytes: usize, entries: usize) -> Self {
        Writer {
            files,
            text: String::with_capacity(bytes),
            map: SourceMap {
                entries: Vec::with_capacity(entries),
            },
            last: None,
            last_line: 0,
        }
    }

    pub fn finish(mut self) -> (String, SourceMap) {
        if !self.text.ends_with('\n') {
            self.text.push('\n');
        }
        (self.text, self.map)
    }

    fn record(&mut self, text: &str, span: Span, exact: bool) {
        let out = self.text.len() as u32;
        self.text.push_str(text);
        self.map.entries.push(Entry {
            out,
            len: text.len() as u32,
            span,
            exact,
        });
        self.last = Some(span);
    }

    /// White space before `tok`, as the user wrote it: line breaks (at most one blank line)
    /// with the line's indentation, or one space.
    fn space_before(&mut self, tok: &Token) {
        // The lowered text is ASCII (the lexer rejects anything else outside comments), so
        // its last byte is its last character.
        let mut prev = self.text.as_bytes().last().copied();
        if tok.first && !matches!(prev, None | Some(b'\n')) {
            let lines = tok.line.saturating_sub(self.last_line).clamp(1, 2);
            for _ in 0..lines {
                self.text.push('\n');
            }
            prev = Some(b'\n');
        }
        if matches!(prev, None | Some(b'\n')) {
            if tok.first {
                let file = self.files.get(tok.span.file);
                let start = (tok.span.start as usize).min(file.text.len());
                let before = &file.text.as_bytes()[..start];
                let line_start = before
                    .iter()
                    .rposition(|&b| b == b'\n')
                    .map_or(0, |i| i + 1);
                let n = before[line_start..]
                    .iter()
                    .take_while(|&&b| b == b' ' || b == b'\t')
                    .count();
                self.text.push_str(&file.text[line_start..line_start + n]);
            }
        } else {
            let prev = prev.unwrap_or(b' ');
            let adjacent = self
                .last
                .is_some_and(|l| l.file == tok.span.file && l.end == tok.span.start);
            let next = tok.text.as_bytes().first().copied().unwrap_or(b' ');
            let word = |c: u8| c.is_ascii_alphanumeric() || c == b'_';
            let glue = (word(prev) && word(next)) || (!adjacent && !word(prev) && !word(next));
            if (tok.space || glue) && !prev.is_ascii_whitespace() {
                self.text.push(' ');
            }
        }
        self.last_line = tok.line;
    }

    /// The user's token, as written.
    pub fn token(&mut self, tok: &Token) {
        self.space_before(tok);
        // A token lexed from the user's file at its own place is the user's text (a token a
        // macro produced carries its definition's text and its use's span).
        let exact = tok.text.offsets() == (tok.span.start, tok.span.end) && {
            let f = self.files.get(tok.span.file);
            f.text
                .as_bytes()
                .get(tok.span.start as usize..tok.span.end as usize)
                == Some(tok.text.as_bytes())
        };
        self.record(&tok.text, tok.span, exact);
    }

    /// Text that takes the place of `tok`, laid out where `tok` would be.
    pub fn replace(&mut self, tok: &Token, text: &str) {
        // A deleted token keeps only its line break; the next token brings its own spacing.
        if !text.is_empty() || tok.first {
            self.space_before(tok);
        }
        if !text.is_empty() {
            self.record(text, tok.span, false);
        }
    }

    /// Generated text, reported at `span` if naga complains about it.
    pub fn gen(&mut self, text: &str, span: Span) {
        if !text.is_empty() {
            let prev = self.text.as_bytes().last().copied().unwrap_or(b'\n');
            let next = text.as_bytes().first().copied().unwrap_or(b' ');
            if (prev.is_ascii_alphanumeric() || prev == b'_')
                && (next.is_ascii_alphanumeric() || next == b'_')
            {
                self.text.push(' ');
            }
            self.record(text, span, false);
        }
    }

    /// One generated line: `indent`, then `parts` (without line breaks) as one entry.
    pub fn gen_line(&mut self, indent: &str, parts: &[&str], span: Span) {
        if !self.text.is_empty() && !self.text.ends_with('\n') {
            self.text.push('\n');
        }
        self.text.push_str(indent);
        let out = self.text.len() as u32;
        for p in parts {
            self.text.push_str(p);
        }
        self.map.entries.push(Entry {
            out,
            len: self.text.len() as u32 - out,
            span,
            exact: false,
        });
        self.last = Some(span);
        self.text.push('\n');
    }

    /// Generated text on lines of its own.
    pub fn gen_lines(&mut self, text: &str, span: Span) {
        if !self.text.is_empty() && !self.text.ends_with('\n') {
            self.text.push('\n');
        }
        for line in text.lines() {
            let indent = line.len() - line.trim_start().len();
            self.text.push_str(&line[..indent]);
            self.record(line.trim_start(), span, false);
            self.text.push('\n');
        }
    }
}
