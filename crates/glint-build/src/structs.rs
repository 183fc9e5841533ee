//! The `#[repr(C)]` Rust structs of GLSL blocks and structs: fields at their std140 or std430
//! offsets with explicit zeroed padding, glam types where the layout allows, compile-time
//! layout proofs, constructors, setters and named initializers.

use std::fmt::Write as _;

use glint_core::reflect::{self, Reflection, UniformBlock};
use glint_core::{BlockLayout, Compiled, Program, Scalar, Ty};

use crate::names::{camel_case, snake_case};

/// How a GLSL type is stored in a std140 or std430 Rust struct, and what its constructor
/// takes.
pub(crate) struct Field {
    /// The Rust type of the field.
    pub(crate) storage: String,
    /// The Rust type the constructor takes.
    pub(crate) param: String,
    /// The expression converting `param` (a variable named by `{}`) to `storage`.
    pub(crate) convert: String,
    /// Bytes of `storage`.
    pub(crate) size: u32,
}

pub(crate) fn scalar_rust(s: Scalar) -> &'static str {
    match s {
        Scalar::Float => "f32",
        Scalar::Int => "i32",
        Scalar::Uint | Scalar::Bool => "u32",
        Scalar::Double => "f64",
    }
}

pub(crate) fn vec_rust(s: Scalar, n: u8) -> String {
    let p = match s {
        Scalar::Float => "",
        Scalar::Int => "I",
        Scalar::Uint | Scalar::Bool => "U",
        Scalar::Double => "D",
    };
    format!("glam::{p}Vec{n}")
}

/// `[[f32; 4]; C]` columns of a matrix, from a glam matrix or column arrays; `size` is the
/// layout's (the caller's `align_size`).
fn matrix_field(c: u8, r: u8, size: u32) -> Field {
    if c == r && c == 4 {
        return Field {
            storage: "glam::Mat4".into(),
            param: "glam::Mat4".into(),
            convert: "{}".into(),
            size,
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
        size,
    }
}

/// The generated Rust field of a uniform: its name and its type (`model_view`,
/// `glam::Mat4`), as [`program_module`] writes it.
pub fn rust_field(name: &str, ty: &Ty, program: &Program) -> (String, String) {
    (
        snake_case(name),
        field(ty, program, BlockLayout::Std140).storage,
    )
}

/// The Rust field of a member of `ty` in a block of `layout`.
pub(crate) fn field(ty: &Ty, program: &Program, layout: BlockLayout) -> Field {
    if layout == BlockLayout::Std430 {
        if let Some(f) = std430_field(ty, program) {
            return f;
        }
    }
    // The field's size is the layout's (glint-compat's `align_size`, the one statement of
    // the std140 and std430 rules): the arms below say only how it is stored.
    let size = program.align_size(ty, layout).1;
    match ty {
        Ty::Scalar(Scalar::Bool) => Field {
            storage: "u32".into(),
            param: "bool".into(),
            convert: "u32::from({})".into(),
            size,
        },
        Ty::Scalar(s) => Field {
            storage: scalar_rust(*s).into(),
            param: scalar_rust(*s).into(),
            convert: "{}".into(),
            size,
        },
        Ty::Vector(Scalar::Bool, n) => Field {
            storage: vec_rust(Scalar::Uint, *n),
            param: format!("[bool; {n}]"),
            convert: format!(
                "{}::from_array({{}}.map(u32::from))",
                vec_rust(Scalar::Uint, *n)
            ),
            size,
        },
        Ty::Vector(s, n) => Field {
            storage: vec_rust(*s, *n),
            param: vec_rust(*s, *n),
            convert: "{}".into(),
            size,
        },
        Ty::Matrix(c, r) => matrix_field(*c, *r, size),
        Ty::Struct(name) => Field {
            storage: camel_case(name),
            param: camel_case(name),
            convert: "{}".into(),
            size,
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
                        size,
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
                        size,
                    }
                }
                Ty::Matrix(c, r) if !(*c == 4 && *r == 4) => {
                    let m = matrix_field(*c, *r, size);
                    Field {
                        storage: format!("[{}; {n}]", m.storage),
                        param: format!("[{}; {n}]", m.param),
                        convert: format!("{{}}.map(|m| {})", m.convert.replace("{}", "m")),
                        size,
                    }
                }
                other => {
                    let f = field(other, program, layout);
                    let convert = if f.convert == "{}" {
                        "{}".to_string()
                    } else {
                        format!("{{}}.map(|x| {})", f.convert.replace("{}", "x"))
                    };
                    Field {
                        storage: format!("[{}; {n}]", f.storage),
                        param: format!("[{}; {n}]", f.param),
                        convert,
                        size,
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

/// Where std430 stores a type otherwise than std140 (arrays of scalars and vec2s packed, a
/// matrix of two-component columns 8 bytes apart), its field; `None` where both store it
/// alike, as [`field`] writes it. The strides are glint-compat's rules (`align_size`).
fn std430_field(ty: &Ty, program: &Program) -> Option<Field> {
    let size = program.align_size(ty, BlockLayout::Std430).1;
    match ty {
        Ty::Matrix(c, 2) => Some(Field {
            storage: format!("[[f32; 2]; {c}]"),
            param: if *c == 2 {
                "glam::Mat2".into()
            } else {
                format!("[[f32; 2]; {c}]")
            },
            convert: if *c == 2 {
                "{}.to_cols_array_2d()".into()
            } else {
                "{}".into()
            },
            size,
        }),
        Ty::Array(e, n) => match &**e {
            Ty::Scalar(Scalar::Bool) => Some(Field {
                storage: format!("[u32; {n}]"),
                param: format!("[bool; {n}]"),
                convert: "{}.map(u32::from)".into(),
                size,
            }),
            Ty::Scalar(s) => Some(Field {
                storage: format!("[{}; {n}]", scalar_rust(*s)),
                param: format!("[{}; {n}]", scalar_rust(*s)),
                convert: "{}".into(),
                size,
            }),
            Ty::Vector(Scalar::Bool, 2) => Some(Field {
                storage: format!("[glam::UVec2; {n}]"),
                param: format!("[[bool; 2]; {n}]"),
                convert: "{}.map(|x| glam::UVec2::from_array(x.map(u32::from)))".into(),
                size,
            }),
            Ty::Vector(s, 2) => Some(Field {
                storage: format!("[{}; {n}]", vec_rust(*s, 2)),
                param: format!("[{}; {n}]", vec_rust(*s, 2)),
                convert: "{}".into(),
                size,
            }),
            Ty::Matrix(_, 2) | Ty::Array(..) | Ty::Struct(_) => {
                let f = field(e, program, BlockLayout::Std430);
                let convert = if f.convert == "{}" {
                    "{}".to_string()
                } else {
                    format!("{{}}.map(|x| {})", f.convert.replace("{}", "x"))
                };
                Some(Field {
                    storage: format!("[{}; {n}]", f.storage),
                    param: format!("[{}; {n}]", f.param),
                    convert,
                    size,
                })
            }
            _ => None,
        },
        _ => None,
    }
}

/// One generated `#[repr(C)]` struct: fields at the given offsets with explicit padding.
pub(crate) struct StructGen<'a> {
    pub(crate) rust_name: String,
    pub(crate) doc: String,
    /// The rules its offsets follow (the padding fields' docs, std430's packed arrays).
    pub(crate) layout: BlockLayout,
    /// (GLSL name, GLSL type, offset).
    pub(crate) members: Vec<(String, Ty, u32)>,
    pub(crate) size: u32,
    pub(crate) program: &'a Program,
    pub(crate) defaults: Vec<Option<String>>,
}

impl StructGen<'_> {
    pub(crate) fn write(&self, out: &mut String) {
        let name = &self.rust_name;
        let rules = self.layout.name();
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
                    "#[doc = \" {rules} padding\"] pub _pad{pad}: [u32; {}],",
                    (offset - cur) / 4
                );
                pad += 1;
            }
            let f = field(ty, self.program, self.layout);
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
                "#[doc = \" {rules} padding\"] pub _pad{pad}: [u32; {}],",
                (self.size - cur) / 4
            );
            tail = Some(pad);
        }
        out.push_str("}\n");
        let _ = writeln!(
            out,
            "#[allow(clippy::manual_assert)] const _: () = if core::mem::size_of::<{name}>() != {} {{ panic!(\"{name} must be {} bytes, as the {rules} block is\") }};",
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

pub(crate) fn block_struct<'a>(c: &'a Compiled, b: &UniformBlock) -> StructGen<'a> {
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
        layout: BlockLayout::Std140,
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
pub(crate) fn structs_used(ty: &Ty, program: &Program, out: &mut Vec<String>) {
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

/// The reflected offsets of struct `name`'s members wherever a buffer block or the
/// push-constant block holds it (naga's std430 offsets).
fn buffer_struct_offsets(r: &Reflection, name: &str) -> Option<Vec<u32>> {
    use glint_core::reflect::BufferMember;
    fn find(list: &[BufferMember], name: &str) -> Option<Vec<u32>> {
        for m in list {
            let elem = m.ty.split('[').next().unwrap_or("");
            if elem == name && !m.members.is_empty() {
                return Some(m.members.iter().map(|x| x.offset).collect());
            }
            if let Some(found) = find(&m.members, name) {
                return Some(found);
            }
        }
        None
    }
    let arrays = r
        .storage_buffers
        .iter()
        .filter_map(|b| b.runtime_array.as_ref());
    for a in arrays.clone() {
        if a.ty == name && !a.members.is_empty() {
            return Some(a.members.iter().map(|x| x.offset).collect());
        }
    }
    r.storage_buffers
        .iter()
        .map(|b| b.members.as_slice())
        .chain(r.push_constants.iter().map(|p| p.members.as_slice()))
        .chain(arrays.map(|a| a.members.as_slice()))
        .find_map(|list| find(list, name))
}

/// The struct `name` as blocks of `layout` hold it.
pub(crate) fn nested_struct<'a>(
    name: &str,
    program: &'a Program,
    r: &Reflection,
    layout: BlockLayout,
) -> StructGen<'a> {
    let members = program.struct_members(name).unwrap_or(&[]);
    // Offsets from naga's layout of the validated module; glint-compat's rules only as a
    // fallback.
    let reflected = match layout {
        BlockLayout::Std140 => struct_layout(r, name),
        BlockLayout::Std430 => buffer_struct_offsets(r, name)
            .map(|o| (o, program.align_size(&Ty::Struct(name.into()), layout).1)),
    };
    let (offsets, size) = reflected.unwrap_or_else(|| {
        (
            program.member_offsets(members.iter().map(|m| &m.1), layout),
            program.align_size(&Ty::Struct(name.into()), layout).1,
        )
    });
    let rules = layout.name();
    StructGen {
        rust_name: camel_case(name),
        layout,
        doc: format!(" {rules} layout of GLSL struct `{name}`."),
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

#[cfg(test)]
mod tests {
    use super::*;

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
