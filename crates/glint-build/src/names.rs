//! The names glint-build gives GLSL names in Rust: fields and functions in snake case,
//! types in camel case, Rust's keywords escaped.

/// `AmbientProduct` -> `ambient_product`, `vPosition` -> `v_position`, `u_color` -> `u_color`.
pub fn snake_case(name: &str) -> String {
    let mut out = String::new();
    let chars: Vec<char> = name.chars().collect();
    for (i, &c) in chars.iter().enumerate() {
        if c.is_ascii_uppercase() {
            let prev_lower =
                i > 0 && (chars[i - 1].is_ascii_lowercase() || chars[i - 1].is_ascii_digit());
            let next_lower = chars.get(i + 1).is_some_and(|n| n.is_ascii_lowercase());
            let prev_upper = i > 0 && chars[i - 1].is_ascii_uppercase();
            if i > 0 && (prev_lower || (prev_upper && next_lower)) && !out.ends_with('_') {
                out.push('_');
            }
            out.push(c.to_ascii_lowercase());
        } else {
            out.push(c);
        }
    }
    let out = out.trim_start_matches('_').to_string();
    let out = if out.is_empty() {
        "field".to_string()
    } else {
        out
    };
    if is_keyword(&out) {
        format!("r#{out}")
    } else {
        out
    }
}

/// `lecture` -> `Lecture`, `Light` -> `Light`.
pub fn camel_case(name: &str) -> String {
    let mut out = String::new();
    let mut up = true;
    for c in name.chars() {
        if c == '_' || c == '-' {
            up = true;
        } else if up {
            out.push(c.to_ascii_uppercase());
            up = false;
        } else {
            out.push(c);
        }
    }
    out
}

pub(crate) fn is_keyword(s: &str) -> bool {
    matches!(
        s,
        "as" | "break"
            | "const"
            | "continue"
            | "crate"
            | "else"
            | "enum"
            | "extern"
            | "false"
            | "fn"
            | "for"
            | "if"
            | "impl"
            | "in"
            | "let"
            | "loop"
            | "match"
            | "mod"
            | "move"
            | "mut"
            | "pub"
            | "ref"
            | "return"
            | "self"
            | "static"
            | "struct"
            | "super"
            | "trait"
            | "true"
            | "type"
            | "unsafe"
            | "use"
            | "where"
            | "while"
            | "async"
            | "await"
            | "dyn"
            | "abstract"
            | "become"
            | "box"
            | "do"
            | "final"
            | "macro"
            | "override"
            | "priv"
            | "typeof"
            | "unsized"
            | "virtual"
            | "yield"
            | "try"
            | "gen"
    )
}

/// A Rust identifier from a GLSL resource name (`material.diffuse` is `material_diffuse`,
/// an element of a sampler array `shadowMaps[2]` is `shadow_maps_2`, `lights[1].shadowMap`
/// is `lights_1_shadow_map`).
pub(crate) fn resource_ident(name: &str) -> String {
    snake_case(&name.replace(['.', '['], "_").replace(']', ""))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names() {
        assert_eq!(snake_case("AmbientProduct"), "ambient_product");
        assert_eq!(snake_case("vPosition"), "v_position");
        assert_eq!(snake_case("u_matrix"), "u_matrix");
        assert_eq!(snake_case("MVPMatrix"), "mvp_matrix");
        assert_eq!(snake_case("type"), "r#type");
        assert_eq!(camel_case("phong_vertex"), "PhongVertex");
    }
}
