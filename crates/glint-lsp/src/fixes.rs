//! The mechanical fixes of glint's lints, as text edits of one file: W1006 (the deprecated
//! constructs: `attribute`, `varying`, `gl_FragColor`, `texture2D`...), W1001 (normalize of a
//! difference, divided by its length kept off zero instead), W1002 (pow of a base kept above
//! zero) and W1007 (an unread uniform or input, removed). Each fix, applied, compiles
//! and silences its warning (`tests/protocol.rs` applies every fix in the corpus).

use glint_core::{words, Diagnostic, Stage};

/// One replacement in a file: bytes `start..end` become `text`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Edit {
    pub start: usize,
    pub end: usize,
    pub text: String,
}

/// A fix: its title and its edits (sorted, not overlapping).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Fix {
    pub title: String,
    pub edits: Vec<Edit>,
}

/// Applies `edits` (sorted, not overlapping) to `text`.
pub fn apply(text: &str, edits: &[Edit]) -> String {
    let mut out = String::with_capacity(text.len());
    let mut last = 0;
    for e in edits {
        out.push_str(&text[last..e.start]);
        out.push_str(&e.text);
        last = e.end;
    }
    out.push_str(&text[last..]);
    out
}

/// The fix of warning `d`, whose primary span is `start..end` in `text` (a file of `stage`).
pub fn fix(
    d: &Diagnostic,
    text: &str,
    start: usize,
    end: usize,
    stage: Option<Stage>,
) -> Option<Fix> {
    if start > end || end > text.len() {
        return None;
    }
    let word = &text[start..end];
    match d.code {
        "W1006" => deprecated(d, text, start, end, word, stage),
        "W1001" => {
            let (call, args) = call_around(text, start, end, "normalize")?;
            let v = args.first()?;
            Some(Fix {
                title: "divide by the length kept off zero (defined at zero)".into(),
                edits: vec![Edit {
                    start: call.0,
                    end: call.1,
                    text: format!("(({v}) / max(length({v}), 1e-12))"),
                }],
            })
        }
        "W1002" => {
            let (call, args) = call_around(text, start, end, "pow")?;
            let [x, y] = args.as_slice() else {
                return None;
            };
            // max() takes a scalar or a vector base alike: pow(1e-30, y) is 1 for y = 0 and
            // (for the exponents of lighting) 0 otherwise, the limits at a zero base.
            Some(Fix {
                title: "keep pow's base above zero (max(x, 1e-30))".into(),
                edits: vec![Edit {
                    start: call.0,
                    end: call.1,
                    text: format!("pow(max({x}, 1e-30), {y})"),
                }],
            })
        }
        "W1007" if d.message.starts_with("uniform ") || d.message.starts_with("input ") => {
            remove_declaration(text, start, end, word)
        }
        _ => None,
    }
}

fn deprecated(
    d: &Diagnostic,
    text: &str,
    start: usize,
    end: usize,
    word: &str,
    stage: Option<Stage>,
) -> Option<Fix> {
    let replace = |title: String, new: &str| Fix {
        title,
        edits: vec![Edit {
            start,
            end,
            text: new.to_string(),
        }],
    };
    match word {
        "attribute" => Some(replace("use 'in'".into(), "in")),
        "varying" => {
            let new = match stage? {
                Stage::Vertex => "out",
                Stage::Fragment => "in",
                Stage::Compute => return None,
            };
            Some(replace(format!("use '{new}'"), new))
        }
        "gl_FragColor" => {
            // Declare an output after the #version line and write it everywhere.
            let name = ["fragColor", "glint_fragColor", "glint_fragColor0"]
                .into_iter()
                .find(|n| !words::contains(text, n))?;
            let after_version = text
                .find("#version")
                .map(|i| text[i..].find('\n').map_or(text.len(), |j| i + j + 1))
                .unwrap_or(0);
            let mut edits = vec![Edit {
                start: after_version,
                end: after_version,
                text: format!("out vec4 {name};\n"),
            }];
            for i in words::positions(text, "gl_FragColor") {
                edits.push(Edit {
                    start: i,
                    end: i + "gl_FragColor".len(),
                    text: name.to_string(),
                });
            }
            edits.sort_by_key(|e| e.start);
            Some(Fix {
                title: format!("declare 'out vec4 {name};' and write it"),
                edits,
            })
        }
        _ => {
            // texture2D and friends: the note names the function to call.
            let new = d
                .notes
                .iter()
                .find_map(|n| n.strip_prefix("use '"))
                .and_then(|n| n.split('\'').next())?;
            let new = new.to_string();
            if word.starts_with("shadow") {
                // shadow2D returns a vec4, texture() of a shadow sampler a float.
                let open = end + text[end..].find('(')?;
                let close = matching_paren(text, open)?;
                return Some(Fix {
                    title: format!("use 'vec4({new}(...))'"),
                    edits: vec![Edit {
                        start,
                        end: close + 1,
                        text: format!("vec4({new}{})", &text[end..=close]),
                    }],
                });
            }
            Some(replace(format!("use '{new}'"), &new))
        }
    }
}

/// The call of `function` whose arguments hold `start..end`: its bytes (from the name to the
/// closing parenthesis) and its arguments' texts.
fn call_around(
    text: &str,
    start: usize,
    end: usize,
    function: &str,
) -> Option<((usize, usize), Vec<String>)> {
    let bytes = text.as_bytes();
    // Walk back from the span to an unmatched '(' preceded by the function's name.
    let mut depth = 0i32;
    let mut i = start;
    let open = loop {
        if i == 0 {
            return None;
        }
        i -= 1;
        match bytes[i] {
            b')' => depth += 1,
            b'(' if depth == 0 => {
                let before = text[..i].trim_end();
                if before.ends_with(function)
                    && !before[..before.len() - function.len()]
                        .ends_with(|c: char| c.is_ascii_alphanumeric() || c == '_')
                {
                    break i;
                }
                depth -= 1;
                if depth < -8 {
                    return None;
                }
            }
            b'(' => depth -= 1,
            b';' | b'{' | b'}' => return None,
            _ => {}
        }
    };
    let name_start = text[..open].trim_end().len() - function.len();
    let mut depth = 0;
    let mut args = Vec::new();
    let mut arg_start = open + 1;
    let mut close = None;
    for (j, &b) in bytes.iter().enumerate().skip(open) {
        match b {
            b'(' => depth += 1,
            b')' => {
                depth -= 1;
                if depth == 0 {
                    args.push(text[arg_start..j].trim().to_string());
                    close = Some(j);
                    break;
                }
            }
            b',' if depth == 1 => {
                args.push(text[arg_start..j].trim().to_string());
                arg_start = j + 1;
            }
            _ => {}
        }
    }
    let close = close?;
    (close >= end).then_some(((name_start, close + 1), args))
}

/// The index of the `)` closing the `(` at `open`.
fn matching_paren(text: &str, open: usize) -> Option<usize> {
    let mut depth = 0;
    for (j, b) in text.bytes().enumerate().skip(open) {
        match b {
            b'(' => depth += 1,
            b')' => {
                depth -= 1;
                if depth == 0 {
                    return Some(j);
                }
            }
            _ => {}
        }
    }
    None
}

/// Removes the declaration of `word` (one declarator on its own statement), with its line.
fn remove_declaration(text: &str, start: usize, end: usize, word: &str) -> Option<Fix> {
    // A member of an interface block is matched with the other stage's: leave it.
    let depth =
        text[..start].matches('{').count() as i64 - text[..start].matches('}').count() as i64;
    if depth != 0 {
        return None;
    }
    let mut stmt_start = text[..start].rfind([';', '{', '}']).map_or(0, |i| i + 1);
    // A preprocessor line before it ends the previous statement too.
    let mut line = stmt_start;
    while line < start {
        let end = text[line..].find('\n').map_or(text.len(), |i| line + i + 1);
        if text[line..end].trim_start().starts_with('#') && end <= start {
            stmt_start = end;
        }
        line = end;
    }
    let stmt_end = start + text[start..].find(';')? + 1;
    let stmt = &text[stmt_start..stmt_end];
    // Only a whole declaration of this one name, not `uniform float a, b;` nor a block's.
    if stmt.contains(',')
        || stmt.contains('(') && !stmt.trim_start().starts_with("layout")
        || end > stmt_end
    {
        return None;
    }
    let line_start = text[..stmt_start].rfind('\n').map_or(0, |i| i + 1);
    let (from, to) = if text[line_start..stmt_start].trim().is_empty()
        && text[stmt_end..]
            .split('\n')
            .next()
            .is_some_and(|r| r.trim().is_empty())
    {
        let to = text[stmt_end..]
            .find('\n')
            .map_or(text.len(), |i| stmt_end + i + 1);
        (line_start, to)
    } else {
        (stmt_start, stmt_end)
    };
    Some(Fix {
        title: format!("remove '{word}'"),
        edits: vec![Edit {
            start: from,
            end: to,
            text: String::new(),
        }],
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn calls_are_found_around_their_argument() {
        let t = "x = normalize( a.xyz - b ) * 2.0;";
        let at = t.find("a.xyz").unwrap();
        let (call, args) = call_around(t, at, at + 9, "normalize").unwrap();
        assert_eq!(&t[call.0..call.1], "normalize( a.xyz - b )");
        assert_eq!(args, vec!["a.xyz - b"]);
        let t = "float c = pow( max(dot(N, H), 0.0), Shininess );";
        let at = t.find("max").unwrap();
        let (_, args) = call_around(t, at, at + 19, "pow").unwrap();
        assert_eq!(args, vec!["max(dot(N, H), 0.0)", "Shininess"]);
    }

    #[test]
    fn a_declaration_is_removed_with_its_line() {
        let t = "#version 150\nuniform float unused;\nvoid main() {}\n";
        let at = t.find("unused").unwrap();
        let f = remove_declaration(t, at, at + 6, "unused").unwrap();
        assert_eq!(apply(t, &f.edits), "#version 150\nvoid main() {}\n");
        let t = "uniform float a, b;\n";
        assert_eq!(remove_declaration(t, 17, 18, "b"), None);
    }
}
