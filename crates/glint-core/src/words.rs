//! Whole words in generated or user text: an identifier not inside a longer one (the
//! targets rename naga's names with it, the language server's fixes rewrite the user's).

/// A character of a GLSL identifier.
pub fn is_ident(c: char) -> bool {
    c.is_ascii_alphanumeric() || c == '_'
}

/// The byte offsets of every whole-word `word` in `text`.
pub fn positions<'a>(text: &'a str, word: &'a str) -> impl Iterator<Item = usize> + 'a {
    text.match_indices(word).filter_map(move |(i, _)| {
        let before = text[..i].chars().next_back();
        let after = text[i + word.len()..].chars().next();
        (!before.is_some_and(is_ident) && !after.is_some_and(is_ident)).then_some(i)
    })
}

/// The byte offset of the first whole-word `word` in `text`.
pub fn first(text: &str, word: &str) -> Option<usize> {
    positions(text, word).next()
}

pub fn contains(text: &str, word: &str) -> bool {
    first(text, word).is_some()
}

pub fn count(text: &str, word: &str) -> usize {
    positions(text, word).count()
}

/// `text` with every whole-word `from` replaced by `to`.
pub fn replace(text: &str, from: &str, to: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut last = 0;
    for i in positions(text, from) {
        out.push_str(&text[last..i]);
        out.push_str(to);
        last = i + from.len();
    }
    out.push_str(&text[last..]);
    out
}
