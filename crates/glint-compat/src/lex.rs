//! Stage 1: splits a file into preprocessing tokens, each with its span in the user's file.

use std::rc::Rc;

use crate::diag::{Diagnostic, FileId, Span};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    Ident,
    Int,
    Float,
    Punct,
}

#[derive(Clone, Debug)]
pub struct Token {
    pub kind: Kind,
    pub text: Rc<str>,
    /// Where the token is in the user's file; for a token a macro produced, the macro's use.
    pub span: Span,
    /// Logical line (backslash-newline joins lines) on which the token starts, zero-based.
    pub line: u32,
    /// First token on its logical line: a `#` here starts a directive.
    pub first: bool,
    /// Whitespace or a comment before the token.
    pub space: bool,
    /// Macros that must not expand this token again (the preprocessor's hide set).
    pub hide: Rc<[u32]>,
}

impl Token {
    pub fn is(&self, text: &str) -> bool {
        &*self.text == text
    }

    pub fn is_ident(&self) -> bool {
        self.kind == Kind::Ident
    }
}

const PUNCT3: &[&str] = &["<<=", ">>=", "..."];
const PUNCT2: &[&str] = &[
    "++", "--", "&&", "||", "^^", "==", "!=", "<=", ">=", "+=", "-=", "*=", "/=", "%=", "&=", "|=",
    "^=", "<<", ">>", "##",
];
const PUNCT1: &str = "+-*/%<>=!~&|^?:;,.()[]{}#";

/// Characters GLSL does not have that are reported one by one before lexing gives up.
pub const MAX_CHAR_ERRORS: usize = 20;

/// Tokenizes `text`. Errors (an unterminated comment, a character GLSL does not have) are
/// collected; lexing goes on after them.
pub fn lex(file: FileId, text: &str, diags: &mut Vec<Diagnostic>) -> Vec<Token> {
    let bytes = text.as_bytes();
    let mut tokens = Vec::new();
    let mut i = 0;
    let mut line = 0u32;
    let mut first = true;
    let mut space = false;
    let empty: Rc<[u32]> = Rc::from(Vec::new());
    let mut bad = 0;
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
            b'\\' if bytes.get(i + 1) == Some(&b'\r') && bytes.get(i + 2) == Some(&b'\n') => {
                i += 3
            }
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
                let kind = if c.is_ascii_alphabetic() || c == b'_' {
                    while i < bytes.len() && (bytes[i].is_ascii_alphanumeric() || bytes[i] == b'_')
                    {
                        i += 1;
                    }
                    Some(Kind::Ident)
                } else if c.is_ascii_digit()
                    || (c == b'.' && bytes.get(i + 1).is_some_and(u8::is_ascii_digit))
                {
                    Some(lex_number(bytes, &mut i))
                } else if let Some(p) = PUNCT3
                    .iter()
                    .chain(PUNCT2)
                    .find(|p| bytes[i..].starts_with(p.as_bytes()))
                {
                    i += p.len();
                    Some(Kind::Punct)
                } else if PUNCT1.as_bytes().contains(&c) {
                    i += 1;
                    Some(Kind::Punct)
                } else {
                    let ch = text[i..].chars().next().unwrap_or('\u{fffd}');
                    i += ch.len_utf8();
                    bad += 1;
                    if bad > MAX_CHAR_ERRORS {
                        diags.push(
                            Diagnostic::error("E0003", "too many unexpected characters; is this a GLSL source file?")
                                .at(Span::new(file, start, i), "giving up here"),
                        );
                        return Vec::new();
                    }
                    diags.push(
                        Diagnostic::error(
                            "E0002",
                            format!("unexpected character {ch:?} in GLSL source"),
                        )
                        .at(Span::new(file, start, i), "not a GLSL character"),
                    );
                    None
                };
                if let Some(kind) = kind {
                    tokens.push(Token {
                        kind,
                        text: Rc::from(&text[start..i]),
                        span: Span::new(file, start, i),
                        line,
                        first,
                        space,
                        hide: empty.clone(),
                    });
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
        if c.is_ascii_alphanumeric() || c == b'.' || c == b'_' {
            *i += 1;
        } else if (c == b'+' || c == b'-')
            && !hex
            && matches!(bytes.get(*i - 1), Some(b'e' | b'E'))
        {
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
        assert_eq!(texts("1.5e-3+2u*0x1F-.5f"), ["1.5e-3", "+", "2u", "*", "0x1F", "-", ".5f"]);
    }

    #[test]
    fn comments_and_continuations_are_space() {
        let mut d = Vec::new();
        let t = lex(FileId(0), "a /* x\n */ b // c\\\n d\ne", &mut d);
        let v: Vec<_> = t.iter().map(|t| (t.text.to_string(), t.line, t.first)).collect();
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
    fn stray_character_is_reported_once() {
        let mut d = Vec::new();
        let t = lex(FileId(0), "a @ b", &mut d);
        assert_eq!(t.len(), 2);
        assert_eq!(d[0].message, "unexpected character '@' in GLSL source");
    }
}
