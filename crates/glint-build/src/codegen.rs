//! Rust for a compiled program: std140 uniform structs with compile-time layout proofs,
//! constructors that take glam values, a vertex struct and its `wgpu::VertexBufferLayout`,
//! bind group layout entries, entry points and the shader bytes. The generated code depends
//! on bytemuck, glam and wgpu only.
//!
//! Why one file of some 1 100 lines: every item of a program's module is written from the
//! same reflection and name rules (`snake_case`, `camel_case`, `resource_ident`), which one
//! file keeps in one place.

use std::fmt::Write as _;

use glint_core::reflect::{self, Reflection, ShaderStage, UniformBlock};
use glint_core::{Compiled, Program, Scalar, Ty};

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
/// Items at the top of the generated file that name what a missing crate feature breaks: the
/// generated structs are `bytemuck::Pod` with glam fields, so without glam's `bytemuck`
/// feature the error (E0277, `Vec4: Pod` not satisfied) points here, at a function whose name
/// says what to turn on.
pub const FEATURE_CHECKS: &str = "const _: () = {
    /// glint's generated structs need glam's `bytemuck` feature:
    /// `glam = { version = \"0.34\", features = [\"bytemuck\"] }` in Cargo.toml.
    const fn glam_needs_its_bytemuck_feature<T: bytemuck::Pod>() {}
    glam_needs_its_bytemuck_feature::<glam::Vec4>();
    glam_needs_its_bytemuck_feature::<glam::Mat4>();
};
";

/// Why the program's names cannot become Rust, or `Ok`: the program's name must be a module
/// name, and no two GLSL names of one struct may become the same field (`uColor` and
/// `u_color` are both `u_color`). The message names the GLSL names and what to write instead.
///
/// # Errors
/// The first problem found.
pub fn check_names(program: &str, c: &Compiled) -> Result<(), String> {
    let ident = !program.is_empty()
        && program
            .bytes()
            .enumerate()
            .all(|(i, b)| b == b'_' || b.is_ascii_alphabetic() || (i > 0 && b.is_ascii_digit()));
    if !ident || is_keyword(program) {
        let suggestion: String = program
            .chars()
            .map(|c| if c.is_ascii_alphanumeric() { c } else { '_' })
            .collect();
        return Err(format!(
            "program name '{program}' cannot be a Rust module name: use letters, digits and '_' (for example '{suggestion}_program' or '{}')",
            snake_case(&suggestion)
        ));
    }
    if let Some(b) = c.program.blocks.iter().find(|b| b.buffer) {
        return Err(format!(
            "buffer block '{}': the generated Rust binds uniform blocks and combined samplers only so far; {program} needs its storage buffer bound by hand (glint reflect lists its layout)",
            b.name
        ));
    }
    if let Some(b) = c.program.blocks.iter().find(|b| b.push_constant) {
        return Err(format!(
            "push-constant block '{}': the generated Rust has no push constants yet; declare it as a uniform block for {program}",
            b.name
        ));
    }
    if let Some(r) = c.program.resources.first() {
        return Err(format!(
            "'{}' is a {}: the generated Rust binds uniform blocks and combined samplers only; use a sampler2D (or the combined type of its dimension) for {program}",
            r.name, r.ty
        ));
    }
    let r = reflect::reflect(c);
    if let Some(t) = r.textures.iter().find(|t| t.set != 0) {
        return Err(format!(
            "sampler '{}' is in set {}: the generated Rust has one bind group, set 0; declare it with layout(set = 0) (or no set) for {program}",
            t.name, t.set
        ));
    }
    if let Some(b) = r.uniform_blocks.iter().find(|b| b.set != 0) {
        return Err(format!(
            "uniform block '{}' is in set {}: the generated Rust has one bind group, set 0; declare the block with layout(set = 0) (or no set) for {program}",
            b.name, b.set
        ));
    }
    let mut groups: Vec<(String, Vec<&str>)> = r
        .uniform_blocks
        .iter()
        .map(|b| {
            (
                format!("{program}::{}", camel_case(&b.name)),
                b.members.iter().map(|m| m.name.as_str()).collect(),
            )
        })
        .collect();
    for b in &r.uniform_blocks {
        for m in b.members.iter().filter(|m| !m.members.is_empty()) {
            let ty = m.ty.split('[').next().unwrap_or(&m.ty);
            groups.push((
                format!("{program}::{}", camel_case(ty)),
                m.members.iter().map(|x| x.name.as_str()).collect(),
            ));
        }
    }
    groups.push((
        format!("{program}::Vertex"),
        r.vertex_inputs.iter().map(|v| v.name.as_str()).collect(),
    ));
    for (owner, names) in groups {
        for (i, a) in names.iter().enumerate() {
            if let Some(b) = names[..i].iter().find(|b| snake_case(b) == snake_case(a)) {
                return Err(format!(
                    "'{b}' and '{a}' both become the Rust field '{}' of {owner}: rename one of them in the GLSL",
                    snake_case(a)
                ));
            }
        }
    }
    Ok(())
}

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

fn is_keyword(s: &str) -> bool {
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

/// How a GLSL type is stored in a std140 Rust struct, and what its constructor takes.
struct Field {
    /// The Rust type of the field.
    storage: String,
    /// The Rust type the constructor takes.
    param: String,
    /// The expression converting `param` (a variable named by `{}`) to `storage`.
    convert: String,
    /// Bytes of `storage`.
    size: u32,
}

fn scalar_rust(s: Scalar) -> &'static str {
    match s {
        Scalar::Float => "f32",
        Scalar::Int => "i32",
        Scalar::Uint | Scalar::Bool => "u32",
        Scalar::Double => "f64",
    }
}

fn vec_rust(s: Scalar, n: u8) -> String {
    let p = match s {
        Scalar::Float => "",
        Scalar::Int => "I",
        Scalar::Uint | Scalar::Bool => "U",
        Scalar::Double => "D",
    };
    format!("glam::{p}Vec{n}")
}

/// `[[f32; 4]; C]` columns of a matrix, from a glam matrix or column arrays.
fn matrix_field(c: u8, r: u8) -> Field {
    if c == r && c == 4 {
        return Field {
            storage: "glam::Mat4".into(),
            param: "glam::Mat4".into(),
            convert: "{}".into(),
            size: 64,
        };
    }
    let (param, col) = if c == r {
        (format!("glam::Mat{c}"), "{}.col(CI).to_array()".to_string())
    } else {
        (format!("[[f32; {r}]; {c}]"), "{}[CI]".to_string())
    };
    let cols: Vec<String> = (0..c)
        .map(|i| {
            let col = col.replace("CI", &i.to_string());
            let parts: Vec<String> = (0..4)
                .map(|k| {
                    if k < r {
                        format!("{col}[{k}]")
                    } else {
                        "0.0".into()
                    }
                })
                .collect();
            format!("[{}]", parts.join(", "))
        })
        .collect();
    Field {
        storage: format!("[[f32; 4]; {c}]"),
        param,
        convert: format!("[{}]", cols.join(", ")),
        size: 16 * c as u32,
    }
}

/// The generated Rust field of a uniform: its name and its type (`model_view`,
/// `glam::Mat4`), as [`program_module`] writes it.
pub fn rust_field(name: &str, ty: &Ty, program: &Program) -> (String, String) {
    (snake_case(name), field(ty, program).storage)
}

fn field(ty: &Ty, program: &Program) -> Field {
    match ty {
        Ty::Scalar(Scalar::Bool) => Field {
            storage: "u32".into(),
            param: "bool".into(),
            convert: "u32::from({})".into(),
            size: 4,
        },
        Ty::Scalar(s) => Field {
            storage: scalar_rust(*s).into(),
            param: scalar_rust(*s).into(),
            convert: "{}".into(),
            size: 4,
        },
        Ty::Vector(Scalar::Bool, n) => Field {
            storage: vec_rust(Scalar::Uint, *n),
            param: format!("[bool; {n}]"),
            convert: format!(
                "{}::from_array({{}}.map(u32::from))",
                vec_rust(Scalar::Uint, *n)
            ),
            size: 4 * *n as u32,
        },
        Ty::Vector(s, n) => Field {
            storage: vec_rust(*s, *n),
            param: vec_rust(*s, *n),
            convert: "{}".into(),
            size: 4 * *n as u32,
        },
        Ty::Matrix(c, r) => matrix_field(*c, *r),
        Ty::Struct(name) => Field {
            storage: camel_case(name),
            param: camel_case(name),
            convert: "{}".into(),
            size: struct_size(name, program),
        },
        Ty::Array(e, n) => {
            let n = *n;
            match &**e {
                // 16-byte std140 stride: each element in its own vec4.
                Ty::Scalar(s) => {
                    let (st, conv) = if *s == Scalar::Bool {
                        ("u32", "u32::from(x)")
                    } else {
                        (scalar_rust(*s), "x")
                    };
                    let zero = if st == "f32" { "0.0" } else { "0" };
                    Field {
                        storage: format!("[[{st}; 4]; {n}]"),
                        param: format!("[{}; {n}]", if *s == Scalar::Bool { "bool" } else { st }),
                        convert: format!("{{}}.map(|x| [{conv}, {zero}, {zero}, {zero}])"),
                        size: 16 * n,
                    }
                }
                Ty::Vector(s, k) if *k < 4 => {
                    let st = scalar_rust(*s);
                    let zero = if st == "f32" { "0.0" } else { "0" };
                    let conv = if *s == Scalar::Bool {
                        ".map(u32::from)"
                    } else {
                        ""
                    };
                    let parts: Vec<String> = (0..4)
                        .map(|i| {
                            if i < *k {
                                format!("a[{i}]")
                            } else {
                                zero.to_string()
                            }
                        })
                        .collect();
                    let param = if *s == Scalar::Bool {
                        format!("[[bool; {k}]; {n}]")
                    } else {
                        format!("[{}; {n}]", vec_rust(*s, *k))
                    };
                    let get = if *s == Scalar::Bool {
                        "x"
                    } else {
                        "x.to_array()"
                    };
                    Field {
                        storage: format!("[[{st}; 4]; {n}]"),
                        param,
                        convert: format!(
                            "{{}}.map(|x| {{ let a = {get}{conv}; [{}] }})",
                            parts.join(", ")
                        ),
                        size: 16 * n,
                    }
                }
                Ty::Matrix(c, r) if !(*c == 4 && *r == 4) => {
                    let m = matrix_field(*c, *r);
                    Field {
                        storage: format!("[{}; {n}]", m.storage),
                        param: format!("[{}; {n}]", m.param),
                        convert: format!("{{}}.map(|m| {})", m.convert.replace("{}", "m")),
                        size: m.size * n,
                    }
                }
                other => {
                    let f = field(other, program);
                    let convert = if f.convert == "{}" {
                        "{}".to_string()
                    } else {
                        format!("{{}}.map(|x| {})", f.convert.replace("{}", "x"))
                    };
                    Field {
                        storage: format!("[{}; {n}]", f.storage),
                        param: format!("[{}; {n}]", f.param),
                        convert,
                        size: f.size * n,
                    }
                }
            }
        }
        Ty::Opaque(_) | Ty::Void => Field {
            storage: "u32".into(),
            param: "u32".into(),
            convert: "{}".into(),
            size: 4,
        },
    }
}

/// std140 size of a struct (glint-compat's rules, through the program).
fn struct_size(name: &str, program: &Program) -> u32 {
    program.std140_align_size(&Ty::Struct(name.into())).1
}

/// std140 (alignment, size) of a type (glint-compat's rules, through the program).
fn std140(ty: &Ty, program: &Program) -> (u32, u32) {
    program.std140_align_size(ty)
}

/// One generated `#[repr(C)]` struct: fields at the given offsets with explicit padding.
struct StructGen<'a> {
    rust_name: String,
    doc: String,
    /// (GLSL name, GLSL type, offset).
    members: Vec<(String, Ty, u32)>,
    size: u32,
    program: &'a Program,
    defaults: Vec<Option<String>>,
}

impl StructGen<'_> {
    fn write(&self, out: &mut String) {
        let name = &self.rust_name;
        let _ = writeln!(out, "#[doc = {:?}]", self.doc);
        // Padding fields are public so that `Struct { field, ..Zeroable::zeroed() }` works
        // outside the module; their names start with `_` so that no GLSL name collides.
        out.push_str("#[repr(C)]\n#[derive(Clone, Copy, Debug, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]\n#[allow(clippy::pub_underscore_fields)]\n");
        let _ = writeln!(out, "pub struct {name} {{");
        let mut cur = 0;
        let mut pad = 0;
        let mut fields = Vec::new();
        for (glsl, ty, offset) in &self.members {
            if *offset > cur {
                let _ = writeln!(
                    out,
                    "#[doc = \" std140 padding\"] pub _pad{pad}: [u32; {}],",
                    (offset - cur) / 4
                );
                pad += 1;
            }
            let f = field(ty, self.program);
            let _ = writeln!(
                out,
                "#[doc = {:?}] pub {}: {},",
                format!(" `{ty} {glsl}`"),
                snake_case(glsl),
                f.storage
            );
            cur = offset + f.size;
            fields.push((glsl, ty, offset, f));
        }
        let mut tail = None;
        if self.size > cur {
            let _ = writeln!(
                out,
                "#[doc = \" std140 padding\"] pub _pad{pad}: [u32; {}],",
                (self.size - cur) / 4
            );
            tail = Some(pad);
        }
        out.push_str("}\n");
        let _ = writeln!(
            out,
            "#[allow(clippy::manual_assert)] const _: () = if core::mem::size_of::<{name}>() != {} {{ panic!(\"{name} must be {} bytes, as the std140 block is\") }};",
            self.size, self.size
        );
        for (glsl, _, offset, _) in &fields {
            let _ = writeln!(
                out,
                "const _: () = assert!(core::mem::offset_of!({name}, {}) == {offset}, \"'{glsl}' must be at offset {offset}\");",
                snake_case(glsl)
            );
        }
        // The constructor: glam values in, padding zeroed.
        let _ = writeln!(out, "impl {name} {{");
        let _ = writeln!(
            out,
            "/// Builds the block from its members; padding is zeroed."
        );
        out.push_str("#[allow(clippy::too_many_arguments)]\n#[must_use]\n");
        let params: Vec<String> = fields
            .iter()
            .map(|(g, _, _, f)| format!("{}: {}", snake_case(g), f.param))
            .collect();
        let _ = writeln!(out, "pub fn new({}) -> Self {{", params.join(", "));
        out.push_str("Self {\n");
        let mut pad_i = 0;
        let mut cur = 0;
        for (g, _, offset, f) in &fields {
            if **offset > cur {
                let _ = writeln!(out, "_pad{pad_i}: [0; {}],", (**offset - cur) / 4);
                pad_i += 1;
            }
            let var = snake_case(g);
            if f.convert == "{}" {
                let _ = writeln!(out, "{var},");
            } else {
                let _ = writeln!(out, "{var}: {},", f.convert.replace("{}", &var));
            }
            cur = **offset + f.size;
        }
        if let Some(t) = tail {
            let _ = writeln!(out, "_pad{t}: [0; {}],", (self.size - cur) / 4);
        }
        out.push_str("}\n}\n}\n");
        // Default: the GLSL initializers where they are plain values, zero elsewhere.
        let sets: Vec<String> = fields
            .iter()
            .zip(&self.defaults)
            .filter_map(|((g, ty, _, f), d)| {
                let v = d.as_deref().and_then(|d| default_value(ty, d))?;
                Some(format!(
                    "value.{} = {};",
                    snake_case(g),
                    f.convert.replace("{}", &v)
                ))
            })
            .collect();
        let _ = writeln!(out, "impl Default for {name} {{");
        out.push_str("/// The GLSL initializers' values; members without one are zero.\n");
        out.push_str("fn default() -> Self {\n");
        if sets.is_empty() {
            out.push_str("bytemuck::Zeroable::zeroed()\n");
        } else {
            out.push_str("let mut value: Self = bytemuck::Zeroable::zeroed();\n");
            for s in sets {
                out.push_str(&s);
                out.push('\n');
            }
            out.push_str("value\n");
        }
        out.push_str("}\n}\n");
        // A setter per member, taking the glam or Rust value and storing it as std140 lays
        // it out (mat3, bool and scalar arrays have padded forms a field cannot take as is).
        let _ = writeln!(out, "impl {name} {{");
        for (g, ty, _, f) in &fields {
            let var = snake_case(g);
            let bare = var.trim_start_matches("r#");
            let _ = writeln!(out, "/// Sets `{ty} {g}`.");
            let _ = writeln!(
                out,
                "pub fn set_{bare}(&mut self, {var}: {}) {{ self.{var} = {}; }}",
                f.param,
                f.convert.replace("{}", &var)
            );
        }
        out.push_str("}\n");
        // The named initializer: every member by name, glam values, converted with `From`,
        // so two members of one type cannot be swapped by position.
        let values = format!("{name}Values");
        let first = fields
            .first()
            .map_or_else(|| "member".to_string(), |(g, _, _, _)| snake_case(g));
        let _ = writeln!(
            out,
            "/// [`{name}`]'s members by name, as glam and Rust values: `{name}::from({values} {{ {first}: value, ..Default::default() }})`. `Default` is each type's own (glam's matrices are the identity)."
        );
        // Arrays of over 32 elements have no `Default` to derive: then it is written out.
        let array_len = |param: &str| -> Option<(String, usize)> {
            let inner = param.strip_prefix('[')?.strip_suffix(']')?;
            let (elem, n) = inner.rsplit_once(';')?;
            Some((elem.trim().to_string(), n.trim().parse().ok()?))
        };
        let derive = fields
            .iter()
            .all(|(_, _, _, f)| array_len(&f.param).is_none_or(|(_, n)| n <= 32));
        out.push_str(if derive {
            "#[derive(Clone, Copy, Debug, Default, PartialEq)]\n"
        } else {
            "#[derive(Clone, Copy, Debug, PartialEq)]\n"
        });
        let _ = writeln!(out, "pub struct {values} {{");
        for (g, ty, _, f) in &fields {
            let _ = writeln!(out, "/// `{ty} {g}`");
            let _ = writeln!(out, "pub {}: {},", snake_case(g), f.param);
        }
        out.push_str("}\n");
        if !derive {
            let _ = writeln!(out, "impl Default for {values} {{");
            out.push_str("fn default() -> Self {\nSelf {\n");
            for (g, _, _, f) in &fields {
                let value = match array_len(&f.param) {
                    Some((elem, n)) => format!("[<{elem}>::default(); {n}]"),
                    None => format!("<{}>::default()", f.param),
                };
                let _ = writeln!(out, "{}: {value},", snake_case(g));
            }
            out.push_str("}\n}\n}\n");
        }
        let _ = writeln!(out, "impl From<{values}> for {name} {{");
        let args: Vec<String> = fields
            .iter()
            .map(|(g, _, _, _)| format!("v.{}", snake_case(g)))
            .collect();
        let _ = writeln!(
            out,
            "fn from(v: {values}) -> Self {{ Self::new({}) }}",
            args.join(", ")
        );
        out.push_str("}\n");
    }
}

/// A Rust value of the constructor's parameter type for a GLSL initializer such as `1.5`,
/// `vec3 ( 0.0 , 1.0 , 0.0 )` or `true`; `None` for anything else.
fn default_value(ty: &Ty, init: &str) -> Option<String> {
    let toks: Vec<&str> = init.split_whitespace().collect();
    let number = |t: &[&str], s: Scalar| -> Option<String> {
        let (neg, t) = match t {
            ["-", rest @ ..] => ("-", rest),
            _ => ("", t),
        };
        let [lit] = t else { return None };
        let lit = lit.trim_end_matches(['f', 'F', 'u', 'U']);
        match s {
            Scalar::Float => lit.parse::<f64>().ok().map(|v| format!("{neg}{v:?}_f32")),
            Scalar::Int => lit.parse::<i64>().ok().map(|v| format!("{neg}{v}_i32")),
            Scalar::Uint => lit.parse::<u64>().ok().map(|v| format!("{v}_u32")),
            Scalar::Bool => match lit {
                "true" => Some("true".into()),
                "false" => Some("false".into()),
                _ => None,
            },
            Scalar::Double => None,
        }
    };
    match ty {
        Ty::Scalar(s) => number(&toks, *s),
        Ty::Vector(s, n) if *s != Scalar::Bool => {
            let inner = toks.get(2..toks.len().checked_sub(1)?)?;
            if toks.first().is_none_or(|t| *t != ty.to_string())
                || toks.get(1) != Some(&"(")
                || toks.last() != Some(&")")
            {
                return None;
            }
            let args: Vec<Option<String>> =
                inner.split(|t| *t == ",").map(|a| number(a, *s)).collect();
            let args: Option<Vec<String>> = args.into_iter().collect();
            let args = args?;
            let v = vec_rust(*s, *n);
            match args.len() {
                1 => Some(format!("{v}::splat({})", args[0])),
                k if k == *n as usize => Some(format!("{v}::new({})", args.join(", "))),
                _ => None,
            }
        }
        _ => None,
    }
}

fn block_struct<'a>(c: &'a Compiled, b: &UniformBlock) -> StructGen<'a> {
    let program = &c.program;
    let users: Vec<(String, Ty, Option<String>)> = if b.default {
        program
            .uniforms
            .iter()
            .map(|u| (u.name.clone(), u.ty.clone(), u.default.clone()))
            .collect()
    } else {
        program
            .blocks
            .iter()
            .find(|x| x.name == b.name)
            .map(|x| {
                x.members
                    .iter()
                    .map(|(n, t)| (n.clone(), t.clone(), None))
                    .collect()
            })
            .unwrap_or_default()
    };
    let members = users
        .iter()
        .zip(&b.members)
        .map(|((n, t, _), m)| (n.clone(), t.clone(), m.offset))
        .collect();
    let glsl = if b.default {
        "the loose uniforms".to_string()
    } else {
        format!("uniform block `{}`", b.name)
    };
    StructGen {
        rust_name: camel_case(&b.name),
        doc: format!(
            " std140 layout of {glsl} (set {}, binding {}, {} bytes).",
            b.set, b.binding, b.size
        ),
        members,
        size: b.size,
        program,
        defaults: users.into_iter().map(|u| u.2).collect(),
    }
}

/// Structs (by GLSL name) that blocks' members use, inner ones first.
fn structs_used(ty: &Ty, program: &Program, out: &mut Vec<String>) {
    match ty {
        Ty::Struct(s) => {
            if out.iter().any(|x| x == &**s) {
                return;
            }
            for (_, t) in program.struct_members(s).unwrap_or(&[]) {
                structs_used(t, program, out);
            }
            out.push(s.to_string());
        }
        Ty::Array(e, _) => structs_used(e, program, out),
        _ => {}
    }
}

/// The reflected layout of struct `name` (member offsets, size) wherever a block holds it.
fn struct_layout(r: &Reflection, name: &str) -> Option<(Vec<u32>, u32)> {
    fn find(list: &[reflect::Member], name: &str) -> Option<(Vec<u32>, u32)> {
        for m in list {
            let elem = m.ty.split('[').next().unwrap_or("");
            if elem == name && !m.members.is_empty() {
                let size = m.array_stride.unwrap_or(m.size);
                return Some((m.members.iter().map(|x| x.offset).collect(), size));
            }
            if let Some(found) = find(&m.members, name) {
                return Some(found);
            }
        }
        None
    }
    r.uniform_blocks.iter().find_map(|b| find(&b.members, name))
}

fn nested_struct<'a>(name: &str, program: &'a Program, r: &Reflection) -> StructGen<'a> {
    let members = program.struct_members(name).unwrap_or(&[]);
    // Offsets from naga's layout of the validated module; std140's rules only as a fallback.
    let (offsets, size) = struct_layout(r, name).unwrap_or_else(|| {
        let mut off = 0u32;
        let mut list = Vec::new();
        for (_, t) in members {
            let (a, s) = std140(t, program);
            off = off.div_ceil(a) * a;
            list.push(off);
            off += s;
        }
        (list, struct_size(name, program))
    });
    StructGen {
        rust_name: camel_case(name),
        doc: format!(" std140 layout of GLSL struct `{name}`."),
        members: members
            .iter()
            .zip(offsets)
            .map(|((n, t), o)| (n.clone(), t.clone(), o))
            .collect(),
        size,
        program,
        defaults: vec![None; members.len()],
    }
}

/// `vertex`, `fragment`, `compute`: the generated functions' prefix.
fn short_stage_fn(s: glint_core::Stage) -> &'static str {
    match s {
        glint_core::Stage::Vertex => "vertex",
        glint_core::Stage::Fragment => "fragment",
        glint_core::Stage::Compute => "compute",
    }
}

fn stage_const(s: glint_core::Stage) -> &'static str {
    match s {
        glint_core::Stage::Vertex => "VERTEX",
        glint_core::Stage::Fragment => "FRAGMENT",
        glint_core::Stage::Compute => "COMPUTE",
    }
}

fn visibility(stages: &[ShaderStage]) -> &'static str {
    let v = stages.contains(&ShaderStage::Vertex);
    let f = stages.contains(&ShaderStage::Fragment);
    let c = stages.contains(&ShaderStage::Compute);
    match (v, f, c) {
        (true, true, _) => "wgpu::ShaderStages::VERTEX_FRAGMENT",
        (true, false, _) => "wgpu::ShaderStages::VERTEX",
        (false, true, _) => "wgpu::ShaderStages::FRAGMENT",
        (false, false, true) => "wgpu::ShaderStages::COMPUTE",
        _ => "wgpu::ShaderStages::VERTEX_FRAGMENT",
    }
}

/// The module for one program. `files` names the sources (for the docs), `file_prefix` the
/// shader files written beside the generated Rust (`lecture` for `lecture.vert.spv`).
pub fn program_module(name: &str, files: &[String], c: &Compiled) -> String {
    program_module_with(name, files, c, &CodegenOptions::default())
}

/// What [`program_module_with`] writes besides the layouts, bindings and stages.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct CodegenOptions {
    /// `vertex_module(device)` and friends: each stage's WGSL as a `wgpu::ShaderModule`
    /// (the app's wgpu needs its `wgsl` feature).
    pub shader_modules: bool,
    /// The macros the program was compiled with (the builder's and its variant's), written
    /// as `DEFINES` for a compile at run time to build the same variant.
    pub defines: Vec<(String, String)>,
}

/// [`program_module`] with `options`.
pub fn program_module_with(
    name: &str,
    files: &[String],
    c: &Compiled,
    options: &CodegenOptions,
) -> String {
    let r: Reflection = reflect::reflect(c);
    let program = &c.program;
    let mut out = String::new();
    let _ = writeln!(
        out,
        "#[doc = {:?}]",
        format!(
            " The program `{name}`: {}.",
            files
                .iter()
                .map(|f| format!("`{f}`"))
                .collect::<Vec<_>>()
                .join(", ")
        )
    );
    let _ = writeln!(out, "pub mod {} {{", snake_case(name));
    // Structs used by blocks, then the blocks.
    let mut used = Vec::new();
    for u in &program.uniforms {
        structs_used(&u.ty, program, &mut used);
    }
    for b in &program.blocks {
        for (_, t) in &b.members {
            structs_used(t, program, &mut used);
        }
    }
    for s in &used {
        nested_struct(s, program, &r).write(&mut out);
    }
    for b in &r.uniform_blocks {
        block_struct(c, b).write(&mut out);
        let rust = camel_case(&b.name);
        let _ = writeln!(
            out,
            "impl {rust} {{ /// The bind group the block is in. \n pub const GROUP: u32 = {}; /// The block's binding in [`Self::GROUP`]. \n pub const BINDING: u32 = {}; /// The binding's size, bytes (the std140 block's, a multiple of 16). \n pub const SIZE: u64 = {}; /// Each member's GLSL name, type, offset and size: the layout this struct was generated for (a shader reloaded at run time must keep it). \n pub const LAYOUT: &[(&str, &str, u32, u32)] = &[{}]; }}",
            b.set,
            b.binding,
            b.size,
            b.layout()
                .iter()
                .map(|(n, t, o, sz)| format!("({n:?}, {t:?}, {o}, {sz})"))
                .collect::<Vec<_>>()
                .join(", ")
        );
    }
    // The vertex struct and its layout.
    if !r.vertex_inputs.is_empty() {
        let mut inputs = r.vertex_inputs.clone();
        inputs.sort_by_key(|i| i.location);
        out.push_str("/// One vertex, as the vertex shader's inputs take it (tightly packed).\n");
        out.push_str("#[repr(C)]\n#[derive(Clone, Copy, Debug, Default, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]\n");
        out.push_str("pub struct Vertex {\n");
        let mut attrs = Vec::new();
        let mut offset = 0u32;
        let mut asserts = Vec::new();
        for i in &inputs {
            let (comp, n) = match i.format.as_str() {
                f if f.starts_with("Float32") => (
                    "f32",
                    f.strip_prefix("Float32x")
                        .map_or(1, |k| k.parse().unwrap_or(1)),
                ),
                f if f.starts_with("Sint32") => (
                    "i32",
                    f.strip_prefix("Sint32x")
                        .map_or(1, |k| k.parse().unwrap_or(1)),
                ),
                f => (
                    "u32",
                    f.strip_prefix("Uint32x")
                        .map_or(1, |k| k.parse().unwrap_or(1)),
                ),
            };
            let ty = if i.location_count > 1 {
                format!("[[{comp}; {n}]; {}]", i.location_count)
            } else if n == 1 {
                comp.to_string()
            } else {
                format!("[{comp}; {n}]")
            };
            let _ = writeln!(
                out,
                "#[doc = {:?}] pub {}: {ty},",
                format!(" `in {} {}` at location {}", i.ty, i.name, i.location),
                snake_case(&i.name)
            );
            asserts.push((snake_case(&i.name), offset, i.name.clone()));
            for k in 0..i.location_count {
                attrs.push(format!(
                    "wgpu::VertexAttribute {{ format: wgpu::VertexFormat::{}, offset: {}, shader_location: {} }}",
                    i.format,
                    offset + k * 4 * n,
                    i.location + k
                ));
            }
            offset += 4 * n * i.location_count;
        }
        out.push_str("}\n");
        let _ = writeln!(out, "#[allow(clippy::manual_assert)] const _: () = if core::mem::size_of::<Vertex>() != {offset} {{ panic!(\"Vertex must be {offset} bytes\") }};");
        for (f, o, g) in asserts {
            let _ = writeln!(out, "const _: () = assert!(core::mem::offset_of!(Vertex, {f}) == {o}, \"vertex input '{g}' must be at offset {o}\");");
        }
        let _ = writeln!(out, "/// The vertex attributes, one per shader location.");
        let _ = writeln!(
            out,
            "pub const VERTEX_ATTRIBUTES: [wgpu::VertexAttribute; {}] = [{}];",
            attrs.len(),
            attrs.join(", ")
        );
        out.push_str("/// The vertex buffer layout of [`Vertex`].\n");
        let _ = writeln!(out, "pub const VERTEX_BUFFER_LAYOUT: wgpu::VertexBufferLayout<'static> = wgpu::VertexBufferLayout {{ array_stride: {offset}, step_mode: wgpu::VertexStepMode::Vertex, attributes: &VERTEX_ATTRIBUTES }};");
    }
    // Bind group layout entries, in binding order.
    let mut entries: Vec<(u32, String)> = Vec::new();
    for b in &r.uniform_blocks {
        let stages: Vec<ShaderStage> = c.stages.iter().map(|s| s.lowered.stage.into()).collect();
        entries.push((
            b.binding,
            format!(
                "wgpu::BindGroupLayoutEntry {{ binding: {}, visibility: {}, ty: wgpu::BindingType::Buffer {{ ty: wgpu::BufferBindingType::Uniform, has_dynamic_offset: false, min_binding_size: core::num::NonZeroU64::new({}) }}, count: None }}",
                b.binding,
                visibility(&stages),
                b.size
            ),
        ));
    }
    for t in &r.textures {
        use reflect::{SampleType, TextureDimension as D};
        let sample = match t.sample_type {
            SampleType::Sint => "wgpu::TextureSampleType::Sint".to_string(),
            SampleType::Uint => "wgpu::TextureSampleType::Uint".to_string(),
            SampleType::Depth => "wgpu::TextureSampleType::Depth".to_string(),
            SampleType::Float => format!(
                "wgpu::TextureSampleType::Float {{ filterable: {} }}",
                !t.multisampled
            ),
        };
        // WebGPU has no 1D array view: glint refuses sampler1DArray before this (E0315).
        let dim = match t.dimension {
            D::D1 | D::D1Array => "D1",
            D::D2 => "D2",
            D::D2Array => "D2Array",
            D::D3 => "D3",
            D::Cube => "Cube",
            D::CubeArray => "CubeArray",
        };
        entries.push((
            t.binding,
            format!(
                "wgpu::BindGroupLayoutEntry {{ binding: {}, visibility: {}, ty: wgpu::BindingType::Texture {{ sample_type: {sample}, view_dimension: wgpu::TextureViewDimension::{dim}, multisampled: {} }}, count: None }}",
                t.binding,
                visibility(&t.stages),
                t.multisampled
            ),
        ));
    }
    for s in &r.samplers {
        let filtering = r
            .textures
            .iter()
            .find(|t| t.name == s.name)
            .is_some_and(|t| t.sample_type == reflect::SampleType::Float && !t.multisampled);
        let kind = if s.comparison {
            "Comparison"
        } else if filtering {
            "Filtering"
        } else {
            "NonFiltering"
        };
        entries.push((
            s.binding,
            format!(
                "wgpu::BindGroupLayoutEntry {{ binding: {}, visibility: {}, ty: wgpu::BindingType::Sampler(wgpu::SamplerBindingType::{kind}), count: None }}",
                s.binding,
                visibility(&s.stages)
            ),
        ));
    }
    entries.sort_by_key(|e| e.0);
    out.push_str("/// The program's bind group 0, in binding order.\n");
    let _ = writeln!(
        out,
        "pub const BIND_GROUP_LAYOUT_ENTRIES: [wgpu::BindGroupLayoutEntry; {}] = [{}];",
        entries.len(),
        entries
            .into_iter()
            .map(|e| e.1)
            .collect::<Vec<_>>()
            .join(", ")
    );
    write_bindings(&mut out, name, &r);
    let _ = writeln!(
        out,
        "/// The macros the program was compiled with (`NAME`, `VALUE`), the builder's and its variant's: a compile at run time (glint-runtime's `Pipeline::reload`) builds the same variant with them.\npub const DEFINES: &[(&str, &str)] = &[{}];",
        options
            .defines
            .iter()
            .map(|(k, v)| format!("({k:?}, {v:?})"))
            .collect::<Vec<_>>()
            .join(", ")
    );
    for s in &c.stages {
        let k = stage_const(s.stage());
        let short = s.stage().short();
        let _ = writeln!(out, "/// The {} stage's entry point.", s.stage());
        let _ = writeln!(out, "pub const {k}_ENTRY: &str = \"main\";");
        let _ = writeln!(
            out,
            "/// The {} stage as SPIR-V (little-endian words).",
            s.stage()
        );
        let _ = writeln!(
            out,
            "pub const {k}_SPIRV: &[u8] = include_bytes!(\"{name}.{short}.spv\");"
        );
        let _ = writeln!(out, "/// The {} stage as WGSL.", s.stage());
        let _ = writeln!(
            out,
            "pub const {k}_WGSL: &str = include_str!(\"{name}.{short}.wgsl\");"
        );
        if options.shader_modules {
            let f = short_stage_fn(s.stage());
            let _ = writeln!(
                out,
                "/// The {stage} stage as a shader module, from [`{k}_WGSL`] (wgpu's `wgsl` feature).\n#[must_use]\npub fn {f}_module(device: &wgpu::Device) -> wgpu::ShaderModule {{ device.create_shader_module(wgpu::ShaderModuleDescriptor {{ label: Some(\"{name} {stage}\"), source: wgpu::ShaderSource::Wgsl({k}_WGSL.into()) }}) }}",
                stage = s.stage()
            );
        }
        for o in &s.outputs {
            let t = o.target.constant_suffix();
            if o.resources.is_empty() {
                let _ = writeln!(
                    out,
                    "/// The {} stage as {} (it binds no resource).",
                    s.stage(),
                    o.target.language()
                );
            } else {
                let _ = writeln!(
                    out,
                    "/// The {} stage as {}, binding (glint's binding: name there, slot):",
                    s.stage(),
                    o.target.language()
                );
                for r in &o.resources {
                    let _ = writeln!(out, "/// - {}: `{}`, `{}`", r.binding, r.name, r.slot);
                }
            }
            let _ = writeln!(
                out,
                "pub const {k}_{t}: &str = include_str!(\"{name}.{short}.{}\");",
                o.target.extension()
            );
            let _ = writeln!(
                out,
                "/// The {} stage's entry point in [`{k}_{t}`].",
                s.stage()
            );
            let _ = writeln!(out, "pub const {k}_{t}_ENTRY: &str = {:?};", o.entry_point);
        }
    }
    out.push_str("}\n");
    out
}

/// A Rust identifier from a GLSL resource name (`material.diffuse` is `material_diffuse`,
/// an element of a sampler array `shadowMaps[2]` is `shadow_maps_2`, `lights[1].shadowMap`
/// is `lights_1_shadow_map`).
fn resource_ident(name: &str) -> String {
    snake_case(&name.replace(['.', '['], "_").replace(']', ""))
}

/// Binding constants named after the GLSL resources, and the wgpu objects of group 0 and the
/// pipeline's stages built from the generated items alone: `bind_group_layout`,
/// `pipeline_layout`, `bind_group` (one argument per resource, in binding order, named after
/// the GLSL names), `vertex_state` and `fragment_state`.
fn write_bindings(out: &mut String, program: &str, r: &Reflection) {
    // (binding, argument, its type, the entry's resource expression)
    let mut resources: Vec<(u32, String, &str, String)> = Vec::new();
    for b in &r.uniform_blocks {
        let arg = if b.default {
            "uniforms".to_string()
        } else {
            resource_ident(&b.name)
        };
        let resource = format!("{arg}.as_entire_binding()");
        resources.push((b.binding, arg, "&wgpu::Buffer", resource));
    }
    for t in &r.textures {
        let base = resource_ident(&t.name);
        let upper = base.trim_start_matches("r#").to_uppercase();
        let _ = writeln!(out, "/// The binding of `{}`'s texture in group 0.", t.name);
        let _ = writeln!(
            out,
            "pub const {upper}_TEXTURE_BINDING: u32 = {};",
            t.binding
        );
        let resource = format!("wgpu::BindingResource::TextureView({base})");
        resources.push((t.binding, base, "&wgpu::TextureView", resource));
    }
    for smp in &r.samplers {
        let base = resource_ident(&smp.name);
        let upper = base.trim_start_matches("r#").to_uppercase();
        let _ = writeln!(
            out,
            "/// The binding of `{}`'s sampler in group 0.",
            smp.name
        );
        let _ = writeln!(
            out,
            "pub const {upper}_SAMPLER_BINDING: u32 = {};",
            smp.binding
        );
        let arg = format!("{}_sampler", base.trim_start_matches("r#"));
        let resource = format!("wgpu::BindingResource::Sampler({arg})");
        resources.push((smp.binding, arg, "&wgpu::Sampler", resource));
    }
    resources.sort_by_key(|x| x.0);
    let _ = writeln!(
        out,
        "/// Group 0's layout ([`BIND_GROUP_LAYOUT_ENTRIES`]).\n#[must_use]\npub fn bind_group_layout(device: &wgpu::Device) -> wgpu::BindGroupLayout {{ device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {{ label: Some(\"{program}\"), entries: &BIND_GROUP_LAYOUT_ENTRIES }}) }}"
    );
    let _ = writeln!(
        out,
        "/// A pipeline layout with `layout` (from [`bind_group_layout`]) as group 0.\n#[must_use]\npub fn pipeline_layout(device: &wgpu::Device, layout: &wgpu::BindGroupLayout) -> wgpu::PipelineLayout {{ device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {{ label: Some(\"{program}\"), bind_group_layouts: &[Some(layout)], immediate_size: 0 }}) }}"
    );
    let params: Vec<String> = resources
        .iter()
        .map(|(_, arg, ty, _)| format!("{arg}: {ty}"))
        .collect();
    let entries: Vec<String> = resources
        .iter()
        .map(|(binding, _, _, resource)| {
            format!("wgpu::BindGroupEntry {{ binding: {binding}, resource: {resource} }}")
        })
        .collect();
    let docs: Vec<String> = resources
        .iter()
        .map(|(binding, arg, _, _)| format!("`{}` at {binding}", arg.trim_start_matches("r#")))
        .collect();
    let comma = if params.is_empty() { "" } else { ", " };
    let _ = writeln!(
        out,
        "/// Group 0's bind group, each resource at its binding: {}.\n#[must_use]\n#[allow(clippy::too_many_arguments)]\npub fn bind_group(device: &wgpu::Device, layout: &wgpu::BindGroupLayout{comma}{}) -> wgpu::BindGroup {{ device.create_bind_group(&wgpu::BindGroupDescriptor {{ label: Some(\"{program}\"), layout, entries: &[{}] }}) }}",
        if docs.is_empty() { "none".to_string() } else { docs.join(", ") },
        params.join(", "),
        entries.join(", ")
    );
    if r.vertex_inputs.is_empty() {
        let _ = writeln!(out, "/// The vertex stage of a render pipeline: `module` holds [`VERTEX_WGSL`] or [`VERTEX_SPIRV`]; the program takes no vertex buffer.\n#[must_use]\npub fn vertex_state(module: &wgpu::ShaderModule) -> wgpu::VertexState<'_> {{ wgpu::VertexState {{ module, entry_point: Some(VERTEX_ENTRY), compilation_options: wgpu::PipelineCompilationOptions::default(), buffers: &[] }} }}");
    } else {
        let _ = writeln!(out, "/// The vertex stage of a render pipeline: `module` holds [`VERTEX_WGSL`] or [`VERTEX_SPIRV`], one vertex buffer of [`Vertex`].\n#[must_use]\npub fn vertex_state(module: &wgpu::ShaderModule) -> wgpu::VertexState<'_> {{ wgpu::VertexState {{ module, entry_point: Some(VERTEX_ENTRY), compilation_options: wgpu::PipelineCompilationOptions::default(), buffers: &[Some(VERTEX_BUFFER_LAYOUT)] }} }}");
    }
    let _ = writeln!(out, "/// The fragment stage of a render pipeline: `module` holds [`FRAGMENT_WGSL`] or [`FRAGMENT_SPIRV`], writing `targets` (one per fragment output location).\n#[must_use]\npub fn fragment_state<'a>(module: &'a wgpu::ShaderModule, targets: &'a [Option<wgpu::ColorTargetState>]) -> wgpu::FragmentState<'a> {{ wgpu::FragmentState {{ module, entry_point: Some(FRAGMENT_ENTRY), compilation_options: wgpu::PipelineCompilationOptions::default(), targets }} }}");
}

/// Formats generated Rust: prettyplease in-process, then rustfmt where it is installed (as
/// rustup's default profile installs it; `$RUSTFMT` names another), so that the file is
/// rustfmt-clean. The same input and rustfmt give the same bytes; without rustfmt (or if it
/// fails) the prettyplease text stands.
///
/// # Errors
/// The text is not valid Rust (a bug in glint's generator): the parser's message.
pub fn format(source: &str) -> Result<String, String> {
    let file =
        syn::parse_file(source).map_err(|e| format!("generated Rust does not parse: {e}"))?;
    let pretty = prettyplease::unparse(&file);
    Ok(rustfmt(&pretty).unwrap_or(pretty))
}

/// `text` through `rustfmt --edition 2021`, if it runs and succeeds.
fn rustfmt(text: &str) -> Option<String> {
    use std::io::Write as _;
    use std::process::{Command, Stdio};
    let program = std::env::var_os("RUSTFMT").unwrap_or_else(|| "rustfmt".into());
    let mut child = Command::new(program)
        .args(["--edition", "2021", "--emit", "stdout", "--quiet"])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .ok()?;
    // A thread writes while this one reads: a large file would fill both pipes otherwise.
    let mut stdin = child.stdin.take()?;
    let input = text.to_string();
    let writer = std::thread::spawn(move || stdin.write_all(input.as_bytes()));
    let out = child.wait_with_output().ok()?;
    writer.join().ok()?.ok()?;
    if !out.status.success() {
        return None;
    }
    String::from_utf8(out.stdout)
        .ok()
        .filter(|s| !s.trim().is_empty())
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

    #[test]
    fn defaults() {
        assert_eq!(
            default_value(&Ty::Scalar(Scalar::Float), "1.5"),
            Some("1.5_f32".into())
        );
        assert_eq!(
            default_value(&Ty::Scalar(Scalar::Int), "- 3"),
            Some("-3_i32".into())
        );
        assert_eq!(
            default_value(&Ty::Vector(Scalar::Float, 3), "vec3 ( 0.0 , 1.0 , 0.0 )"),
            Some("glam::Vec3::new(0.0_f32, 1.0_f32, 0.0_f32)".into())
        );
        assert_eq!(
            default_value(&Ty::Vector(Scalar::Float, 4), "vec4 ( 1.0 )"),
            Some("glam::Vec4::splat(1.0_f32)".into())
        );
        assert_eq!(
            default_value(&Ty::Scalar(Scalar::Float), "sin ( 1.0 )"),
            None
        );
    }
}
