//! The WGSL check (`compile::check_wgsl`) reads back, with naga's WGSL front end, the WGSL that
//! naga's writer made. That front end compacts every module it reads and its compaction pops
//! one function at a time from the end of a bit set, scanning it each time: quadratic in the
//! number of functions (a fifth of a compile at 8 000 functions, most of it past that).
//!
//! A large module is therefore read back in parts. Each part is the WGSL text itself, cut at
//! its top-level items: every item that is not a function (structs, globals, constants, in
//! their order), one group of consecutive functions, and every function those call, directly
//! or not (found in their text: WGSL names a function only to call it, `name(`, so none is
//! missed). Every function is read and validated in some part with everything it refers to,
//! byte for byte as written; an item that is not a function is in every part. A text with a
//! function name declared twice, which no single part would show, is read whole (and naga
//! reports it).

use rustc_hash::{FxHashMap, FxHashSet};

/// Functions in a part, at least; more when the items every part repeats are large.
const PART_FUNCTIONS: usize = 256;

/// A top-level item of WGSL text: its text and, for a function, its name.
struct Item<'a> {
    text: &'a str,
    function: Option<&'a str>,
}

/// The parts to read back instead of `wgsl` whole, or `None` when it is read whole (few
/// functions, a function declared twice, or calls that would put most functions in one part).
pub(crate) fn parts(wgsl: &str) -> Option<Vec<String>> {
    // Cheap test first: a small module is read whole.
    if wgsl.matches("\nfn ").take(2 * PART_FUNCTIONS).count() < 2 * PART_FUNCTIONS {
        return None;
    }
    let items = items(wgsl)?;
    let mut index = FxHashMap::default();
    for (k, item) in items.iter().enumerate() {
        if let Some(name) = item.function {
            if index.insert(name, k).is_some() {
                return None;
            }
        }
    }
    let functions: Vec<usize> = (0..items.len())
        .filter(|&k| items[k].function.is_some())
        .collect();
    let shared: Vec<usize> = (0..items.len())
        .filter(|&k| items[k].function.is_none())
        .collect();
    let shared_bytes: usize = shared.iter().map(|&k| items[k].text.len()).sum();
    // Parts repeat the shared items: keep their total within the text's size.
    let per_part = PART_FUNCTIONS.max((functions.len() * shared_bytes).div_ceil(wgsl.len().max(1)));
    if per_part * 2 > functions.len() {
        return None;
    }
    let calls: Vec<Vec<usize>> = items
        .iter()
        .map(|item| match item.function {
            Some(_) => calls_in(item.text)
                .filter_map(|id| index.get(id).copied())
                .collect(),
            None => Vec::new(),
        })
        .collect();
    let mut out = Vec::new();
    for group in functions.chunks(per_part) {
        let mut take: FxHashSet<usize> = group.iter().copied().collect();
        let mut work: Vec<usize> = group.to_vec();
        while let Some(k) = work.pop() {
            for &callee in &calls[k] {
                if take.insert(callee) {
                    work.push(callee);
                }
            }
        }
        // A part with most of the functions would be as slow as the whole text.
        if take.len() > 4 * per_part {
            return None;
        }
        // The shared items and this part's functions, in the text's order.
        let mut keep: Vec<usize> = take.into_iter().chain(shared.iter().copied()).collect();
        keep.sort_unstable();
        let mut text = String::new();
        for k in keep {
            text.push_str(items[k].text);
            text.push('\n');
        }
        out.push(text);
    }
    Some(out)
}

/// `wgsl` cut after each top-level `;` and after each `}` that closes a top-level brace, with
/// the attributes before an item in the item; `None` if the text does not end where an item
/// ends (then it is read whole).
fn items(wgsl: &str) -> Option<Vec<Item<'_>>> {
    let bytes = wgsl.as_bytes();
    let mut items = Vec::new();
    let (mut start, mut depth, mut i) = (0, 0usize, 0);
    while i < bytes.len() {
        // Straight to the next byte that can matter (most of the text is none).
        if !MATTERS[usize::from(bytes[i])] {
            i += 1;
            continue;
        }
        match bytes[i] {
            b'/' if bytes.get(i + 1) == Some(&b'/') => {
                while i < bytes.len() && bytes[i] != b'\n' {
                    i += 1;
                }
                continue;
            }
            b'/' if bytes.get(i + 1) == Some(&b'*') => {
                // Block comments nest in WGSL.
                let mut nest = 0usize;
                while i < bytes.len() {
                    if bytes[i..].starts_with(b"/*") {
                        nest += 1;
                        i += 2;
                    } else if bytes[i..].starts_with(b"*/") {
                        nest -= 1;
                        i += 2;
                        if nest == 0 {
                            break;
                        }
                    } else {
                        i += 1;
                    }
                }
                continue;
            }
            b'{' => depth += 1,
            b'}' => {
                depth = depth.checked_sub(1)?;
                if depth == 0 {
                    items.push(item(&wgsl[start..=i]));
                    start = i + 1;
                }
            }
            b';' if depth == 0 => {
                items.push(item(&wgsl[start..=i]));
                start = i + 1;
            }
            _ => {}
        }
        i += 1;
    }
    (depth == 0 && wgsl[start..].trim().is_empty()).then_some(items)
}

/// The bytes [`items`] looks at: braces, semicolons and the slash that starts a comment.
static MATTERS: [bool; 256] = {
    let mut t = [false; 256];
    t[b'{' as usize] = true;
    t[b'}' as usize] = true;
    t[b';' as usize] = true;
    t[b'/' as usize] = true;
    t
};

/// One item, named if it declares a function (`fn name(` before its first brace, after any
/// attributes).
fn item(text: &str) -> Item<'_> {
    let head = &text[..text.find('{').unwrap_or(text.len())];
    let mut words = identifiers(head).skip_while(|w| *w != "fn");
    let function = words.next().and_then(|_| words.next());
    Item { text, function }
}

/// The names that WGSL text calls: each identifier followed by `(`, after any white space
/// (type constructors among them; no function is named any other way).
fn calls_in(text: &str) -> impl Iterator<Item = &str> {
    let bytes = text.as_bytes();
    text.match_indices('(').filter_map(move |(at, _)| {
        let end = bytes[..at]
            .iter()
            .rposition(|b| !b.is_ascii_whitespace())
            .map_or(0, |e| e + 1);
        let start = bytes[..end]
            .iter()
            .rposition(|&b| !(b.is_ascii_alphanumeric() || b == b'_' || b >= 0x80))
            .map_or(0, |s| s + 1);
        (start < end).then(|| &text[start..end])
    })
}

/// The identifiers and keywords of WGSL text, in order.
fn identifiers(text: &str) -> impl Iterator<Item = &str> {
    text.split(|c: char| !(c.is_alphanumeric() || c == '_'))
        .filter(|w| w.starts_with(|c: char| c.is_alphabetic() || c == '_'))
}

#[cfg(test)]
mod tests {
    use std::collections::HashSet;

    use super::*;

    fn program(n: usize) -> String {
        let mut s = String::from(
            "struct S {\n    a: f32,\n}\n\n@group(0) @binding(0) \nvar<uniform> u: S;\nvar<private> c: vec4<f32>;\n\n",
        );
        for i in 0..n {
            // Each function calls the one before it every 100th: chains of 100.
            let call = if i % 100 == 0 {
                String::from("u.a")
            } else {
                format!("f{}_(x)", i - 1)
            };
            s.push_str(&format!(
                "fn f{i}_(x: f32) -> f32 {{\n    /* {{ */ return x + {call}; // }}\n}}\n\n"
            ));
        }
        s.push_str(&format!(
            "@fragment \nfn main() -> @location(0) vec4<f32> {{\n    return vec4(f{}_(1f));\n}}\n",
            n - 1
        ));
        s
    }

    #[test]
    fn a_small_module_is_read_whole() {
        assert!(parts(&program(10)).is_none());
    }

    #[test]
    fn every_function_is_in_a_part_with_what_it_calls() {
        let text = program(2000);
        let parts = parts(&text).expect("parts");
        assert!(parts.len() > 4, "{} parts", parts.len());
        let mut seen = HashSet::new();
        for part in &parts {
            assert!(part.starts_with("struct S {"), "{part:.40}");
            assert!(part.contains("var<uniform> u: S;"));
            let module = naga::front::wgsl::parse_str(part).expect("a part parses");
            naga::valid::Validator::new(
                naga::valid::ValidationFlags::all(),
                naga::valid::Capabilities::empty(),
            )
            .validate(&module)
            .expect("a part validates");
            for (_, f) in module.functions.iter() {
                seen.insert(f.name.clone().expect("named"));
            }
            // Parts stay small: a group and the chains it calls into.
            assert!(module.functions.len() <= 4 * PART_FUNCTIONS);
        }
        assert_eq!(seen.len(), 2000);
        assert!(parts.iter().filter(|p| p.contains("@fragment")).count() == 1);
    }

    #[test]
    fn a_function_declared_twice_is_read_whole() {
        let mut text = program(2000);
        text.push_str("\nfn f5_(x: f32) -> f32 {\n    return x;\n}\n");
        assert!(parts(&text).is_none());
        assert!(naga::front::wgsl::parse_str(&text).is_err());
    }

    #[test]
    fn calls_through_every_function_read_whole() {
        // One chain through all the functions: every part would hold all of them.
        let mut s = String::new();
        for i in 0..1200 {
            let call = if i == 0 {
                String::from("x")
            } else {
                format!("g{}(x)", i - 1)
            };
            s.push_str(&format!(
                "fn g{i}(x: f32) -> f32 {{\n    return {call};\n}}\n\n"
            ));
        }
        assert!(parts(&s).is_none());
    }
}
