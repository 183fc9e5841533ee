//! Stage 1: splits a file into preprocessing tokens, each with its span in the user's file.

use std::rc::Rc;

use crate::diag::{Diagnostic, FileId, Span};

/// A token's spelling, or a name taken from one: a range of its file's text (the tokens of a
/// file share one allocation of it), or text of its own (a macro's paste, a generated name).
/// Compares, hashes and orders as the `str` it derefs to.
#[derive(Clone)]
pub struct Text {
    src: Rc<str>,
    start: u32,
    end: u32,
}

impl Text {
    /// `src[start..end]`, sharing `src`.
    pub fn slice(src: &Rc<str>, start: usize, end: usize) -> Self {
        Text {
            src: src.clone(),
            start: start as u32,
            end: end as u32,
        }
    }

    pub fn as_str(&self) -> &str {
        &self.src[self.start as usize..self.end as usize]
    }

    /// The bytes, without `as_str`'s check that the range falls on character boundaries.
    pub fn as_bytes(&self) -> &[u8] {
        &self.src.as_bytes()[self.start as usize..self.end as usize]
    }

    /// Where the text lies in the text it was taken from.
    pub fn offsets(&self) -> (u32, u32) {
        (self.start, self.end)
    }

    pub fn len(&self) -> usize {
        (self.end - self.start) as usize
    }

    pub fn is_empty(&self) -> bool {
        self.end == self.start
    }
}

impl std::ops::Deref for Text {
    type Target = str;
    fn deref(&self) -> &str {
        self.as_str()
    }
}

impl AsRef<str> for Text {
    fn as_ref(&self) -> &str {
        self.as_str()
    }
}

impl std::borrow::Borrow<str> for Text {
    fn borrow(&self) -> &str {
        self.as_str()
    }
}

impl From<&str> for Text {
    fn from(s: &str) -> Self {
        Text {
            src: Rc::from(s),
            start: 0,
            end: s.len() as u32,
        }
    }
}

impl From<String> for Text {
    fn from(s: String) -> Self {
        let end = s.len() as u32;
        Text {
            src: Rc::from(s),
            start: 0,
            end,
        }
    }
}

impl PartialEq for Text {
    fn eq(&self, other: &Self) -> bool {
        self.as_bytes() == other.as_bytes()
    }
}

impl Eq for Text {}

impl PartialEq<str> for Text {
    fn eq(&self, other: &str) -> bool {
        self.as_bytes() == other.as_bytes()
    }
}

impl PartialEq<&str> for Text {
    fn eq(&self, other: &&str) -> bool {
        self.as_bytes() == other.as_bytes()
    }
}

impl PartialOrd for Text {
    fn partial_cmp(&self, other: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(other))
    }
}

impl Ord for Text {
    fn cmp(&self, other: &Self) -> std::cmp::Ordering {
        self.as_bytes().cmp(other.as_bytes())
    }
}

impl std::hash::Hash for Text {
    fn hash<H: std::hash::Hasher>(&self, state: &mut H) {
        // As the `str`, so that maps keyed by `Text` can be searched with a `&str`.
        self.as_str().hash(state);
    }
}

impl std::fmt::Debug for Text {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        std::fmt::Debug::fmt(self.as_str(), f)
    }
}

impl std::fmt::Display for Text {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    Ident,
    Int,
    Float,
    Punct,
    /// `"file"` after `#include`, quotes included.
    HeaderName,
    /// A character GLSL has no use for (`'`, `"`, `$`, `@`, non-ASCII): an error only where
    /// the preprocessor keeps it, so text inside `#if 0` may hold any (glslang's rule).
    Invalid,
}

#[derive(Clone, Debug)]
pub struct Token {
    pub kind: Kind,
    pub text: Text,
    /// Where the token is in the user's file; for a token a macro produced, the macro's use.
    pub span: Span,
    /// Logical line (backslash-newline joins lines) on which the token starts, zero-based.
    pub line: u32,
    /// First token on its logical line: a `#` here starts a directive.
    pub first: bool,
    /// Whitespace or a comment before the token.
    pub space: bool,
    /// Macros that must not expand this token again: an index into the preprocessor's table
    /// of hide sets, 0 the empty set.
    pub hide: u32,
}

impl Token {
    /// A token glint writes where `self` is (its span, line and hide set): `text` of `kind`,
    /// never first on its line, with white space before it or not.
    #[must_use]
    pub fn derived(&self, text: &str, kind: Kind, space: bool) -> Token {
        let mut t = self.clone();
        t.text = Text::from(text);
        t.kind = kind;
        t.first = false;
        t.space = space;
        t
    }

    pub fn is(&self, text: &str) -> bool {
        // Most comparisons fail on the length or the first byte; only then call memcmp.
        let b = text.as_bytes();
        if self.text.len() != b.len() {
            return false;
        }
        let a = self.text.as_bytes();
        a.first() == b.first() && a == b
    }

    pub fn is_ident(&self) -> bool {
        self.kind == Kind::Ident
    }

    /// The byte of a one-byte punctuator (`(`, `;`, ...), 0 for any other token.
    pub fn single(&self) -> u8 {
        match (self.kind, self.text.as_bytes()) {
            (Kind::Punct, [b]) => *b,
            _ => 0,
        }
    }
}

/// The tokens outside every brace pair, with their indices: the declarations at global scope
/// (a `}` that closes a function or a struct is one of them, its `{` not).
pub(crate) fn at_global_scope(toks: &[Token]) -> impl Iterator<Item = (usize, &Token)> {
    let mut depth = 0usize;
    toks.iter().enumerate().filter(move |(_, t)| {
        match t.single() {
            b'{' => depth += 1,
            b'}' => depth = depth.saturating_sub(1),
            _ => {}
        }
        depth == 0
    })
}

/// Length of the punctuator at the start of `b` (longest match), if there is one.
fn punct_len(b: &[u8]) -> Option<usize> {
    let c = b[0];
    let n = b.get(1).copied().unwrap_or(0);
    let n2 = b.get(2).copied().unwrap_or(0);
    Some(match (c, n) {
        (b'<', b'<') | (b'>', b'>') if n2 == b'=' => 3,
        (b'.', b'.') if n2 == b'.' => 3,
        (b'+', b'+' | b'=')
        | (b'-', b'-' | b'=')
        | (b'&', b'&' | b'=')
        | (b'|', b'|' | b'=')
        | (b'^', b'^' | b'=')
        | (b'=' | b'!' | b'*' | b'/' | b'%', b'=')
        | (b'<', b'=' | b'<')
        | (b'>', b'=' | b'>')
        | (b'#', b'#') => 2,
        (
            b'+' | b'-' | b'*' | b'/' | b'%' | b'<' | b'>' | b'=' | b'!' | b'~' | b'&' | b'|'
            | b'^' | b'?' | b':' | b';' | b',' | b'.' | b'(' | b')' | b'[' | b']' | b'{' | b'}'
            | b'#',
            _,
        ) => 1,
        _ => return None,
    })
}

/// Characters GLSL does not have that are reported one by one before lexing gives up.
pub const MAX_CHAR_ERRORS: usize = 20;

/// Tokenizes `text`. Errors (an unterminated comment, a character GLSL does not have) are
/// collected; lexing goes on after them.
/// The index of the bracket that closes the one at `open` (`(`, `[` or `{`), if it closes.
pub fn closing(toks: &[Token], open: usize) -> Option<usize> {
    let (o, c) = match toks.get(open)?.single() {
        b'(' => (b'(', b')'),
        b'[' => (b'[', b']'),
        b'{' => (b'{', b'}'),
        _ => return None,
    };
    let mut depth = 0usize;
    for (k, t) in toks.iter().enumerate().skip(open) {
        let s = t.single();
        if s == o {
            depth += 1;
        } else if s == c {
            // Counted from an opener: at least 1 here.
            depth -= 1;
            if depth == 0 {
                return Some(k);
            }
        }
    }
    None
}

/// The index of the bracket that opens the one at `close` (`)`, `]` or `}`), if any.
pub fn opening(toks: &[Token], close: usize) -> Option<usize> {
    let (o, c) = match toks.get(close)?.single() {
        b')' => (b'(', b')'),
        b']' => (b'[', b']'),
        b'}' => (b'{', b'}'),
        _ => return None,
    };
    let mut depth = 0usize;
    for k in (0..=close).rev() {
        let s = toks[k].single();
        if s == c {
            depth += 1;
        } else if s == o {
            depth -= 1;
            if depth == 0 {
                return Some(k);
            }
        }
    }
    None
}

/// The token ranges of the comma-separated arguments (or parameters) of the `(` at `open`,
/// the last ending at its `)`: one empty range for `()`; `None` when it does not close.
pub fn arguments(toks: &[Token], open: usize) -> Option<Vec<std::ops::Range<usize>>> {
    let mut out = Vec::new();
    let mut depth = 0usize;
    let mut start = open + 1;
    for (k, t) in toks.iter().enumerate().skip(open) {
        match t.single() {
            b'(' | b'[' => depth += 1,
            b']' => depth = depth.saturating_sub(1),
            b')' => {
                depth = depth.saturating_sub(1);
                if depth == 0 {
                    out.push(start..k);
                    return Some(out);
                }
            }
            b',' if depth == 1 => {
                out.push(start..k);
                start = k + 1;
            }
            _ => {}
        }
    }
    None
}

pub fn lex(file: FileId, text: &str, diags: &mut Vec<Diagnostic>) -> Vec<Token> {
    let bytes = text.as_bytes();
    // About one token per five bytes of real shaders; growing the vector costs more than this.
    let mut tokens: Vec<Token> = Vec::with_capacity(text.len() / 5 + 16);
    let mut i = 0;
    let mut line = 0u32;
    let mut first = true;
    let mut space = false;
    let mut bad = 0;
    let src: Rc<str> = Rc::from(text);
    while i < bytes.len() {
        let c = bytes[i];
        match c {
            b'\n' => {
                line += 1;
                first = true;
                space = true;
                i += 1;
            }
            b'\\' if bytes.get(i + 1) == Some(&b'\n') => i += 2,
            b'\\' if bytes.get(i + 1) == Some(&b'\r') && bytes.get(i + 2) == Some(&b'\n') => i += 3,
            b' ' | b'\t' | b'\r' | 0x0b | 0x0c => {
                space = true;
                i += 1;
            }
            b'/' if bytes.get(i + 1) == Some(&b'/') => {
                // A line comment runs to the end of the line; a backslash-newline continues it.
                while i < bytes.len() && bytes[i] != b'\n' {
                    if bytes[i] == b'\\' && bytes.get(i + 1) == Some(&b'\n') {
                        i += 1;
                    }
                    i += 1;
                }
                space = true;
            }
            b'/' if bytes.get(i + 1) == Some(&b'*') => {
                let start = i;
                i += 2;
                loop {
                    if i + 1 >= bytes.len() {
                        diags.push(
                            Diagnostic::error("E0001", "unterminated block comment")
                                .at(Span::new(file, start, start + 2), "comment starts here"),
                        );
                        i = bytes.len();
                        break;
                    }
                    if bytes[i] == b'*' && bytes[i + 1] == b'/' {
                        i += 2;
                        break;
                    }
                    if bytes[i] == b'\n' {
                        line += 1;
                        first = true;
                    }
                    i += 1;
                }
                space = true;
            }
            _ => {
                let start = i;
                // `#include "name"`: the only place GLSL has a quoted string.
                let after_include = || {
                    tokens.len() >= 2
                        && tokens[tokens.len() - 1].line == line
                        && tokens[tokens.len() - 2].line == line
                        && tokens[tokens.len() - 2].first
                        && tokens[tokens.len() - 2].is("#")
                        && tokens[tokens.len() - 1].is("include")
                };
                let kind = if c == b'"' && after_include() {
                    i += 1;
                    while i < bytes.len() && bytes[i] != b'"' && bytes[i] != b'\n' {
                        i += 1;
                    }
                    if i < bytes.len() && bytes[i] == b'"' {
                        i += 1;
                        Some(Kind::HeaderName)
                    } else {
                        diags.push(
                            Diagnostic::error("E0004", "unterminated file name in #include")
                                .at(Span::new(file, start, i), "needs a closing '\"'"),
                        );
                        None
                    }
                } else if c.is_ascii_alphabetic() || c == b'_' {
                    while i < bytes.len() && (bytes[i].is_ascii_alphanumeric() || bytes[i] == b'_')
                    {
                        i += 1;
                    }
                    Some(Kind::Ident)
                } else if c.is_ascii_digit()
                    || (c == b'.' && bytes.get(i + 1).is_some_and(u8::is_ascii_digit))
                {
                    Some(lex_number(bytes, &mut i))
                } else if let Some(n) = punct_len(&bytes[i..]) {
                    i += n;
                    Some(Kind::Punct)
                } else {
                    let ch = text[i..].chars().next().unwrap_or('\u{fffd}');
                    i += ch.len_utf8();
                    bad += 1;
                    if bad > MAX_CHAR_ERRORS {
                        diags.push(
                            Diagnostic::error(
                                "E0003",
                                "too many unexpected characters; is this a GLSL source file?",
                            )
                            .at(Span::new(file, start, i), "giving up here"),
                        );
                        return Vec::new();
                    }
                    Some(Kind::Invalid)
                };
                if let Some(kind) = kind {
                    let text = Text::slice(&src, start, i);
                    tokens.push(Token {
                        kind,
                        text,
                        span: Span::new(file, start, i),
                        line,
                        first,
                        space,
                        hide: 0,
                    });
                    // `#pragma` takes any text to the end of its line (`#pragma parameter
                    // GAMMA "Gamma" 2.2 1.0 3.0 0.1`), and glint honours none: the text is
                    // read past, not lexed, so its quotes are not stray characters.
                    let n = tokens.len();
                    if n >= 2
                        && tokens[n - 1].is("pragma")
                        && tokens[n - 2].is("#")
                        && tokens[n - 2].first
                        && tokens[n - 2].line == line
                    {
                        while i < bytes.len() && bytes[i] != b'\n' {
                            i += if bytes[i] == b'\\' && bytes.get(i + 1) == Some(&b'\n') {
                                2
                            } else {
                                1
                            };
                        }
                    }
                }
                first = false;
                space = false;
            }
        }
    }
    tokens
}

/// A preprocessing number: digits, letters, `.`, and a sign after an exponent.
fn lex_number(bytes: &[u8], i: &mut usize) -> Kind {
    let start = *i;
    let hex = bytes[start] == b'0' && matches!(bytes.get(start + 1), Some(b'x' | b'X'));
    while *i < bytes.len() {
        let c = bytes[*i];
        let exponent_sign =
            (c == b'+' || c == b'-') && !hex && matches!(bytes.get(*i - 1), Some(b'e' | b'E'));
        if c.is_ascii_alphanumeric() || c == b'.' || c == b'_' || exponent_sign {
            *i += 1;
        } else {
            break;
        }
    }
    let s = &bytes[start..*i];
    let is_float = !hex
        && (s.contains(&b'.')
            || s.iter().any(|&c| c == b'e' || c == b'E')
            || s.ends_with(b"f")
            || s.ends_with(b"F"));
    if is_float {
        Kind::Float
    } else {
        Kind::Int
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn text_is_its_str_in_comparisons_hashes_and_maps() {
        let src: Rc<str> = Rc::from("uniform vec4 color;");
        let name = Text::slice(&src, 13, 18);
        assert_eq!(name.as_str(), "color");
        assert_eq!(name, Text::from("color"));
        let (colour, co) = (Text::from("colour"), Text::from("co"));
        assert!(name < colour && name > co);
        let mut map = std::collections::HashMap::new();
        map.insert(name, 1);
        assert_eq!(map.get("color"), Some(&1));
        assert_eq!(map.get(&Text::from(String::from("color"))), Some(&1));
        assert_eq!(map.get("vec4"), None);
    }

    fn texts(src: &str) -> Vec<String> {
        let mut d = Vec::new();
        let t = lex(FileId(0), src, &mut d);
        assert!(d.is_empty(), "{d:?}");
        t.iter().map(|t| t.text.to_string()).collect()
    }

    #[test]
    fn punctuation_is_longest_match() {
        assert_eq!(texts("a<<=b>>c"), ["a", "<<=", "b", ">>", "c"]);
    }

    #[test]
    fn numbers_with_exponents_and_suffixes() {
        assert_eq!(
            texts("1.5e-3+2u*0x1F-.5f"),
            ["1.5e-3", "+", "2u", "*", "0x1F", "-", ".5f"]
        );
    }

    #[test]
    fn comments_and_continuations_are_space() {
        let mut d = Vec::new();
        let t = lex(FileId(0), "a /* x\n */ b // c\\\n d\ne", &mut d);
        let v: Vec<_> = t
            .iter()
            .map(|t| (t.text.to_string(), t.line, t.first))
            .collect();
        assert_eq!(
            v,
            [
                ("a".into(), 0, true),
                ("b".into(), 1, true),
                ("e".into(), 2, true)
            ]
        );
    }

    #[test]
    fn unterminated_comment_is_an_error() {
        let mut d = Vec::new();
        lex(FileId(0), "a /* b", &mut d);
        assert_eq!(d.len(), 1);
        assert_eq!(d[0].message, "unterminated block comment");
    }

    #[test]
    fn stray_characters_are_tokens_the_preprocessor_judges() {
        // The lowering reports one where the preprocessor keeps it (not inside `#if 0`).
        let mut d = Vec::new();
        let t = lex(FileId(0), "a @ b", &mut d);
        assert!(d.is_empty());
        let kinds: Vec<Kind> = t.iter().map(|t| t.kind).collect();
        assert_eq!(kinds, [Kind::Ident, Kind::Invalid, Kind::Ident]);
        assert_eq!(&*t[1].text, "@");
    }

    #[test]
    fn pragma_text_is_read_past() {
        let mut d = Vec::new();
        let t = lex(
            FileId(0),
            "#pragma parameter G \"Gamma \\\n(sRGB)\" 2.2 1.0 3.0 0.1\n  # pragma x @\na",
            &mut d,
        );
        assert!(d.is_empty());
        let v: Vec<(&str, u32)> = t.iter().map(|t| (&*t.text, t.line)).collect();
        assert_eq!(
            v,
            [("#", 0), ("pragma", 0), ("#", 1), ("pragma", 1), ("a", 2)]
        );
    }
}
