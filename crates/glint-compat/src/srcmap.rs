//! The lowered source and its map back to the user's files.

use crate::diag::{Files, Span};
use crate::lex::Token;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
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
        let exact = self.is_exact(tok);
        self.record(&tok.text, tok.span, exact);
    }

    /// A token lexed from the user's file at its own place is the user's text (a token a macro
    /// produced carries its definition's text and its use's span).
    fn is_exact(&self, tok: &Token) -> bool {
        at_its_place(tok, self.files.get(tok.span.file).text.as_bytes())
    }

    /// Writes tokens that follow one another, as [`Writer::token`] would one by one, and
    /// returns how many it wrote (at least one). Where the user's text between two of them is
    /// white space that `token` would lay out the same way, that text is copied whole instead
    /// of token by token; the map still has one entry a token.
    pub fn tokens(&mut self, toks: &[Token]) -> usize {
        let Some(first) = toks.first() else {
            return 0;
        };
        self.token(first);
        if !self.map.entries.last().is_some_and(|e| e.exact) {
            return 1;
        }
        let file = self.files.get(first.span.file);
        let src = file.text.as_bytes();
        let mut n = 1;
        while let Some(b) = toks.get(n) {
            let a = &toks[n - 1];
            // `b` is the user's text at its own place in `a`'s file, after white space
            // that `space_before` would write unchanged.
            let kept = b.span.file == a.span.file
                && src
                    .get(a.span.end as usize..b.span.start as usize)
                    .is_some_and(|gap| layout_kept(gap, a, b))
                && at_its_place(b, src);
            if !kept {
                break;
            }
            n += 1;
        }
        if n == 1 {
            return 1;
        }
        let last = &toks[n - 1];
        // Output offset of the first token's end.
        let base = self.text.len() as u32;
        self.text
            .push_str(&file.text[first.span.end as usize..last.span.end as usize]);
        for t in &toks[1..n] {
            self.map.entries.push(Entry {
                out: base + (t.span.start - first.span.end),
                len: t.span.end - t.span.start,
                span: t.span,
                exact: true,
            });
        }
        self.last = Some(last.span);
        self.last_line = last.line;
        n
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

    /// Generated text on lines of its own.
    pub fn gen_lines(&mut self, text: &str, span: Span) {
        self.end_line();
        for line in text.lines() {
            let code = line.trim_start();
            self.gen_line(&line[..line.len() - code.len()], code, span);
        }
    }

    /// One generated line: `indent`, then `code` (without line breaks).
    pub fn gen_line(&mut self, indent: &str, code: &str, span: Span) {
        self.end_line();
        self.text.push_str(indent);
        self.record(code, span, false);
        self.text.push('\n');
    }

    /// Ends the line the text is on, unless it is at the start of one.
    fn end_line(&mut self) {
        if !self.text.is_empty() && !self.text.ends_with('\n') {
            self.text.push('\n');
        }
    }
}

/// Whether `tok`, in the file whose text is `src`, was lexed there at its own place.
fn at_its_place(tok: &Token, src: &[u8]) -> bool {
    tok.text.offsets() == (tok.span.start, tok.span.end)
        && src.get(tok.span.start as usize..tok.span.end as usize) == Some(tok.text.as_bytes())
}

/// Whether `space_before` writes the white space `gap` between tokens `a` and `b` as it is:
/// nothing, one space, or one or two line breaks and the next line's indentation.
fn layout_kept(gap: &[u8], a: &Token, b: &Token) -> bool {
    let word = |c: Option<&u8>| c.is_some_and(|&c| c.is_ascii_alphanumeric() || c == b'_');
    match gap {
        [] => !(word(a.text.as_bytes().last()) && word(b.text.as_bytes().first())),
        [b' '] => true,
        [b'\n', rest @ ..] => rest
            .strip_prefix(b"\n")
            .unwrap_or(rest)
            .iter()
            .all(|&c| c == b' ' || c == b'\t'),
        _ => false,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pp::preprocess;
    use crate::version::Stage;

    /// Writing runs of tokens gives the text and the map that writing them one by one does.
    #[test]
    fn runs_are_laid_out_as_single_tokens() {
        let src = "#version 420\n#define TWO 2.0\n#define F(x) (x * TWO)\nuniform float a;\n\n\n\
                   void main()  {\n\tfloat b=a+1.0; // note\n    float c = F(b) /* x */ + b;\n\
                   #ifdef GL_ES\n    c = 0.0;\n#endif\n  \n    gl_Position = vec4(c, \\\n b, 0.0, 1.0);\n}\n";
        let mut files = Files::new();
        let file = files.add("t.vert", src);
        let mut diags = Vec::new();
        let pp = preprocess(file, src, Stage::Vertex, &[], &mut diags);
        assert!(diags.is_empty(), "{diags:?}");
        let toks = &pp.tokens;
        let mut one = Writer::with_capacity(&files, 0, 0);
        for t in toks {
            one.token(t);
        }
        // Every split of the tokens into runs.
        let mut calls = 0;
        for split in [1, 2, 3, 5, 8, toks.len()] {
            let mut runs = Writer::with_capacity(&files, 0, 0);
            calls = 0;
            for chunk in toks.chunks(split) {
                let mut i = 0;
                while i < chunk.len() {
                    i += runs.tokens(&chunk[i..]);
                    calls += 1;
                }
            }
            assert_eq!(runs.text, one.text, "runs of at most {split}");
            assert_eq!(runs.map.entries, one.map.entries, "runs of at most {split}");
        }
        // Most tokens went out in runs; the double space, the comments, the macro's
        // expansion, the three line breaks and the continued line each end one.
        assert!(
            calls * 3 < toks.len(),
            "{calls} runs for {} tokens",
            toks.len()
        );
        assert!(
            one.text.contains("void main() {\n\tfloat b=a+1.0;"),
            "{}",
            one.text
        );
    }
}
