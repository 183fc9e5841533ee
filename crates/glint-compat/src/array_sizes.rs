//! A token pass before parsing: an array declared without a size takes the size of its
//! initializer (GLSL 4.60, 4.1.9: "an array declared without a size ... is sized by its
//! initializer"), which naga does not do: `float w[] = float[](0.2, 0.5, 0.3);` becomes
//! `float w[3] = float[](0.2, 0.5, 0.3);`, and so do `float[] w = float[3](...)` and an
//! initializer list, `float w[] = { 0.2, 0.5, 0.3 };`. Only the outermost size is filled;
//! an array with more dimensions is left to naga's error.

use crate::lex::{Kind, Token};

/// Fills the empty `[]` of every array declaration with an initializer (see the module
/// documentation).
pub fn fill(tokens: Vec<Token>) -> Vec<Token> {
    let mut fills: Vec<(usize, Vec<Token>)> = Vec::new();
    for i in 0..tokens.len() {
        // `name [ ] =` or `type [ ] name =`: the position of the `]` to fill before.
        let close = if is(&tokens, i, "[") && is(&tokens, i + 1, "]") {
            let named = i > 0 && tokens[i - 1].kind == Kind::Ident;
            if named && is(&tokens, i + 2, "=") {
                Some((i + 1, i + 3))
            } else if named
                && tokens.get(i + 2).is_some_and(|t| t.kind == Kind::Ident)
                && is(&tokens, i + 3, "=")
            {
                Some((i + 1, i + 4))
            } else {
                None
            }
        } else {
            None
        };
        let Some((close, init)) = close else { continue };
        if let Some(size) = initializer_size(&tokens, init) {
            fills.push((close, size));
        }
    }
    if fills.is_empty() {
        return tokens;
    }
    let mut out = Vec::with_capacity(tokens.len() + fills.len());
    let mut fills = fills.into_iter().peekable();
    for (i, t) in tokens.into_iter().enumerate() {
        if fills.peek().is_some_and(|(at, _)| *at == i) {
            out.extend(fills.next().expect("peeked").1);
        }
        out.push(t);
    }
    out
}

fn is(tokens: &[Token], i: usize, s: &str) -> bool {
    tokens.get(i).is_some_and(|t| t.is(s))
}

/// The size the initializer starting at `at` gives: `type[N](...)`'s N (its tokens), the
/// number of `type[](...)`'s arguments, or of `{ ... }`'s elements.
fn initializer_size(tokens: &[Token], at: usize) -> Option<Vec<Token>> {
    let first = tokens.get(at)?;
    let open = if first.is("{") {
        at
    } else if first.kind == Kind::Ident && is(tokens, at + 1, "[") {
        let end = (at + 2..tokens.len()).find(|&k| tokens[k].is("]"))?;
        if end > at + 2 {
            // `type[N](...)`: its own size, as written (`float[N](...)` with a constant N).
            let size = &tokens[at + 2..end];
            if size
                .iter()
                .all(|t| t.kind == Kind::Ident || t.kind == Kind::Int)
            {
                return Some(size.to_vec());
            }
            return None;
        }
        if !is(tokens, end + 1, "(") {
            return None;
        }
        end + 1
    } else {
        return None;
    };
    let count = top_level_items(tokens, open)?;
    let text = count.to_string();
    Some(vec![tokens[open].derived(&text, Kind::Int, false)])
}

/// How many comma-separated items the bracket opening at `open` holds at its own level; `None`
/// where it is never closed or holds nothing.
fn top_level_items(tokens: &[Token], open: usize) -> Option<u32> {
    let mut depth = 0u32;
    let mut items = 0u32;
    let mut any = false;
    for t in &tokens[open..] {
        match &*t.text {
            "(" | "[" | "{" => {
                depth += 1;
                if depth == 1 {
                    continue;
                }
            }
            ")" | "]" | "}" => {
                depth -= 1;
                if depth == 0 {
                    // A trailing comma (`{ a, b, }`) ends no item.
                    return (any || items > 0).then_some(items + u32::from(any));
                }
            }
            "," if depth == 1 => {
                items += u32::from(any);
                any = false;
                continue;
            }
            _ => {}
        }
        any = true;
    }
    None
}

#[cfg(test)]
mod tests {
    use crate::diag::FileId;
    use crate::lex::lex;

    fn filled(src: &str) -> String {
        let mut d = Vec::new();
        let toks = super::fill(lex(FileId(0), src, &mut d));
        assert!(d.is_empty());
        toks.iter().map(|t| &*t.text).collect::<Vec<_>>().join(" ")
    }

    #[test]
    fn the_initializer_sizes_the_array() {
        assert_eq!(
            filled("float w[] = float[](0.2, f(1.0, 2.0), v[1]);"),
            "float w [ 3 ] = float [ ] ( 0.2 , f ( 1.0 , 2.0 ) , v [ 1 ] ) ;"
        );
        assert_eq!(
            filled("const vec2[] o = vec2[](vec2(1.0), vec2(2.0));"),
            "const vec2 [ 2 ] o = vec2 [ ] ( vec2 ( 1.0 ) , vec2 ( 2.0 ) ) ;"
        );
        assert_eq!(
            filled("int a[] = int[N](1, 2);"),
            "int a [ N ] = int [ N ] ( 1 , 2 ) ;"
        );
        assert_eq!(
            filled("float a[] = { 1.0, 2.0, };"),
            "float a [ 2 ] = { 1.0 , 2.0 , } ;"
        );
        // Not a declaration with an initializer: left alone.
        assert_eq!(
            filled("buffer B { float d[]; };"),
            "buffer B { float d [ ] ; } ;"
        );
        assert_eq!(filled("x = y[];"), "x = y [ ] ;");
    }
}
