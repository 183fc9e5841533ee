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

/// The byte offset of the first whole-word `word` in `text` outside its comments (`//` to
/// the line's end, `/* */`), as GLSL source has them.
pub fn first_in_code(text: &str, word: &str) -> Option<usize> {
    let b = text.as_bytes();
    // The comments' byte ranges, in order.
    let mut comments = Vec::new();
    let mut i = 0;
    while i + 1 < b.len() {
        match (b[i], b[i + 1]) {
            (b'/', b'/') => {
                let end = text[i..].find('\n').map_or(b.len(), |n| i + n);
                comments.push(i..end);
                i = end;
            }
            (b'/', b'*') => {
                let end = text[i + 2..].find("*/").map_or(b.len(), |n| i + 2 + n + 2);
                comments.push(i..end);
                i = end;
            }
            _ => i += 1,
        }
    }
    positions(text, word).find(|p| !comments.iter().any(|c| c.contains(p)))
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_word_in_a_comment_is_not_its_use() {
        let text = "// f here\n/* f, f */ x = f(1); // f";
        assert_eq!(first_in_code(text, "f"), Some(text.find("f(").unwrap()));
        assert_eq!(first_in_code("// f", "f"), None);
    }
}
