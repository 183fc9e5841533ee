//! GLSL types of global declarations, and how each is laid out in a std140 block that naga
//! accepts for both SPIR-V and WGSL.

use crate::lex::Text;
use std::collections::HashMap;
use std::fmt;

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Scalar {
    Bool,
    Int,
    Uint,
    Float,
    Double,
}

impl Scalar {
    fn prefix(self) -> &'static str {
        match self {
            Scalar::Bool => "b",
            Scalar::Int => "i",
            Scalar::Uint => "u",
            Scalar::Float => "",
            Scalar::Double => "d",
        }
    }

    fn name(self) -> &'static str {
        match self {
            Scalar::Bool => "bool",
            Scalar::Int => "int",
            Scalar::Uint => "uint",
            Scalar::Float => "float",
            Scalar::Double => "double",
        }
    }
}

/// A GLSL type as a declaration names it.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum Ty {
    Scalar(Scalar),
    Vector(Scalar, u8),
    /// `matCxR`: columns, rows (float only; `dmat` is rejected before this).
    Matrix(u8, u8),
    Struct(Text),
    Array(Box<Ty>, u32),
    /// A sampler, image or other opaque type, by its GLSL name.
    Opaque(Text),
    Void,
}

impl Ty {
    /// Parses a type name (`vec4`, `mat3x2`, `sampler2D`, a struct's name). `None` for a name
    /// that is neither built in nor in `structs`.
    pub fn from_name(name: &str, is_struct: impl Fn(&str) -> bool) -> Option<Ty> {
        let scalar = |s: &str| match s {
            "bool" => Some(Scalar::Bool),
            "int" => Some(Scalar::Int),
            "uint" => Some(Scalar::Uint),
            "float" => Some(Scalar::Float),
            "double" => Some(Scalar::Double),
            _ => None,
        };
        if name == "void" {
            return Some(Ty::Void);
        }
        if let Some(s) = scalar(name) {
            return Some(Ty::Scalar(s));
        }
        for (p, s) in [
            ("bvec", Scalar::Bool),
            ("ivec", Scalar::Int),
            ("uvec", Scalar::Uint),
            ("dvec", Scalar::Double),
            ("vec", Scalar::Float),
        ] {
            if let Some(n) = name.strip_prefix(p) {
                if let Ok(n @ 2..=4) = n.parse::<u8>() {
                    return Some(Ty::Vector(s, n));
                }
            }
        }
        if let Some(dims) = name.strip_prefix("mat") {
            let (c, r) = match dims.split_once('x') {
                Some((c, r)) => (c.parse::<u8>().ok()?, r.parse::<u8>().ok()?),
                None => {
                    let n = dims.parse::<u8>().ok()?;
                    (n, n)
                }
            };
            if (2..=4).contains(&c) && (2..=4).contains(&r) {
                return Some(Ty::Matrix(c, r));
            }
            return None;
        }
        if is_opaque_name(name) {
            return Some(Ty::Opaque(Text::from(name)));
        }
        if is_struct(name) {
            return Some(Ty::Struct(Text::from(name)));
        }
        None
    }

    pub fn is_opaque(&self) -> bool {
        match self {
            Ty::Opaque(_) => true,
            Ty::Array(e, _) => e.is_opaque(),
            _ => false,
        }
    }

    /// The scalar kind of a scalar, vector or matrix.
    pub fn scalar(&self) -> Option<Scalar> {
        match self {
            Ty::Scalar(s) | Ty::Vector(s, _) => Some(*s),
            Ty::Matrix(..) => Some(Scalar::Float),
            Ty::Array(e, _) => e.scalar(),
            _ => None,
        }
    }

    /// Locations an input or output of this type takes.
    pub fn location_count(&self) -> u32 {
        match self {
            Ty::Matrix(c, _) => *c as u32,
            Ty::Array(e, n) => e.location_count().saturating_mul(*n),
            Ty::Vector(Scalar::Double, 3 | 4) => 2,
            _ => 1,
        }
    }

    /// `float` for `float`, `float[4]` for an array (the constructor's spelling).
    pub fn name(&self) -> String {
        self.to_string()
    }

    /// The declaration of `name` with this type: `float w[4]`, `vec4 m[2][3]`.
    pub fn declare(&self, name: &str) -> String {
        let mut out = String::with_capacity(name.len() + 16);
        self.declare_into(name, &mut out);
        out
    }

    /// [`Ty::declare`], appended to `out`.
    pub fn declare_into(&self, name: &str, out: &mut String) {
        let mut t = self;
        while let Ty::Array(e, _) = t {
            t = e;
        }
        t.write_base(out);
        out.push(' ');
        out.push_str(name);
        write_dims(self, out);
    }

    /// The spelling of a type that is not an array, appended to `out` (formatting machinery
    /// costs more than the lowering of a small shader's declarations).
    fn write_base(&self, out: &mut String) {
        const DIGIT: [&str; 5] = ["0", "1", "2", "3", "4"];
        let digit = |n: u8| DIGIT.get(n as usize).copied().unwrap_or("?");
        match self {
            Ty::Scalar(s) => out.push_str(s.name()),
            Ty::Vector(s, n) => {
                out.push_str(s.prefix());
                out.push_str("vec");
                out.push_str(digit(*n));
            }
            Ty::Matrix(c, r) => {
                out.push_str("mat");
                out.push_str(digit(*c));
                if c != r {
                    out.push('x');
                    out.push_str(digit(*r));
                }
            }
            Ty::Struct(n) | Ty::Opaque(n) => out.push_str(n),
            Ty::Array(..) => write_dims(self, out),
            Ty::Void => out.push_str("void"),
        }
    }
}

/// Appends `n` in decimal.
pub fn push_u32(out: &mut String, n: u32) {
    if n >= 10 {
        push_u32(out, n / 10);
    }
    out.push(char::from(b'0' + (n % 10) as u8));
}

/// `[4][2]` for the array dimensions of `ty` (outermost first; `[]` for an unsized one).
fn write_dims(ty: &Ty, out: &mut String) {
    let mut t = ty;
    while let Ty::Array(e, n) = t {
        out.push('[');
        if *n != 0 {
            push_u32(out, *n);
        }
        out.push(']');
        t = e;
    }
}

impl fmt::Display for Ty {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let mut t = self;
        while let Ty::Array(e, _) = t {
            t = e;
        }
        let mut out = String::new();
        t.write_base(&mut out);
        write_dims(self, &mut out);
        f.write_str(&out)
    }
}

pub fn is_opaque_name(name: &str) -> bool {
    let opaque =
        |n: &str| n.starts_with("sampler") || n.starts_with("image") || n.starts_with("texture");
    let opaque = |n: &str| opaque(n) || n.starts_with("subpassInput");
    opaque_stems(name).any(opaque) || name == "atomic_uint"
}

/// An opaque type's name and the name without an `i` or `u` prefix (`iimage2D`: `iimage2D`,
/// `image2D`), for the rules that look past the sample type: `image2D` itself starts with the
/// `i` of `iimage2D`, so each form is tried.
pub fn opaque_stems(name: &str) -> impl Iterator<Item = &str> {
    [Some(name), name.strip_prefix('i'), name.strip_prefix('u')]
        .into_iter()
        .flatten()
}

/// The combined sampler types glint splits into a texture and a sampler: the texture type and
/// whether the sampler is a comparison sampler.
pub fn split_sampler(name: &str) -> Option<(String, bool)> {
    let (prefix, rest) = match name.as_bytes().first() {
        Some(b'i') => ("i", &name[1..]),
        Some(b'u') => ("u", &name[1..]),
        _ => ("", name),
    };
    let dim = rest.strip_prefix("sampler")?;
    let (dim, shadow) = match dim.strip_suffix("Shadow") {
        Some(d) => (d, true),
        None => (dim, false),
    };
    // WGSL has no 1D array textures and no 1D depth textures.
    if !matches!(
        dim,
        "1D" | "2D" | "3D" | "Cube" | "2DArray" | "CubeArray" | "2DMS" | "2DMSArray"
    ) || (shadow && (!prefix.is_empty() || dim == "1D"))
    {
        return None;
    }
    Some((format!("{prefix}texture{dim}"), shadow))
}

/// Every struct of a program by name: members in order.
pub type Structs = HashMap<Text, Vec<(Text, Ty)>>;

/// Whether naga cannot hold `ty` in a std140 uniform block as it is: bool (not host-shareable,
/// and forbidden in WGSL uniforms), matCx2 (naga rejects the 8-byte column stride), arrays of
/// scalars and 2-vectors (naga's WGSL drops the 16-byte std140 array stride), structs whose
/// members all align to less than 16 bytes (std140 rule 9 aligns and pads every struct to 16;
/// naga's GLSL front end and WGSL's layout do neither), and structs and arrays holding any of
/// them.
pub fn needs_std140_lowering(ty: &Ty, structs: &Structs) -> bool {
    match ty {
        Ty::Scalar(Scalar::Bool) | Ty::Vector(Scalar::Bool, _) => true,
        Ty::Matrix(_, 2) => true,
        Ty::Array(e, _) => match &**e {
            Ty::Scalar(_) | Ty::Vector(_, 2) => true,
            other => needs_std140_lowering(other, structs),
        },
        Ty::Struct(s) => structs.get(s).is_some_and(|m| {
            m.iter().any(|(_, t)| needs_std140_lowering(t, structs))
                || stored_natural_align(ty, structs) < STD140_STRUCT_ALIGN
        }),
        _ => false,
    }
}

/// std140's alignment of structs, arrays and matrices (rules 4, 5 and 9: a vec4's).
const STD140_STRUCT_ALIGN: u32 = 16;

fn round_up(align: u32, n: u32) -> u32 {
    n.div_ceil(align) * align
}

/// The two standard block layouts (OpenGL 4.6, section 7.6.2.2): `std140`, the uniform
/// blocks', and `std430`, which buffer blocks and push constants default to.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum BlockLayout {
    Std140,
    Std430,
}

impl BlockLayout {
    /// `std140` or `std430`, as GLSL's layout qualifier spells it.
    pub fn name(self) -> &'static str {
        match self {
            BlockLayout::Std140 => "std140",
            BlockLayout::Std430 => "std430",
        }
    }
}

/// The std140 base alignment and size of a value of `ty` in a uniform block (OpenGL 4.6,
/// section 7.6.2.2). glint's statement of the std140 rules: the storage types glint declares
/// are laid out to these offsets, and [`std140_padding`] makes naga and WGSL agree with them.
pub fn std140_align_size(ty: &Ty, structs: &Structs) -> (u32, u32) {
    align_size(ty, BlockLayout::Std140, structs)
}

/// The base alignment and size of a value of `ty` in a block of `layout` (OpenGL 4.6,
/// section 7.6.2.2): the one statement of both rule sets. std430 is std140 without rule 4's
/// and rule 9's rounding of arrays' and structs' alignment (and so their strides) up to a
/// vec4's: `float[4]` has stride 4, a `mat2` columns 8 bytes apart, a struct of one `float`
/// size 4.
pub fn align_size(ty: &Ty, layout: BlockLayout, structs: &Structs) -> (u32, u32) {
    let width = |s: &Scalar| if *s == Scalar::Double { 8 } else { 4 };
    // Rules 4 and 9: std140 rounds an array's or struct's alignment up to a vec4's.
    let min_align = match layout {
        BlockLayout::Std140 => STD140_STRUCT_ALIGN,
        BlockLayout::Std430 => 1,
    };
    match ty {
        Ty::Scalar(s) => (width(s), width(s)),
        Ty::Vector(s, n) => {
            let w = width(s);
            let align = if *n == 2 { 2 * w } else { 4 * w };
            (align, w * u32::from(*n))
        }
        // Rule 5: C columns, each an array element of rule 4 (a float column vector).
        Ty::Matrix(c, r) => {
            let (ca, cs) = align_size(&Ty::Vector(Scalar::Float, *r), layout, structs);
            let align = ca.max(min_align);
            (align, round_up(align, cs) * u32::from(*c))
        }
        Ty::Array(e, n) => {
            let (ea, es) = align_size(e, layout, structs);
            let align = ea.max(min_align);
            let stride = round_up(align, es);
            (align, stride.saturating_mul((*n).max(1)))
        }
        Ty::Struct(s) => {
            let mut end = 0;
            let mut align = min_align;
            for (_, t) in structs.get(s).into_iter().flatten() {
                let (a, sz) = align_size(t, layout, structs);
                align = align.max(a);
                end = round_up(a, end).saturating_add(sz);
            }
            (align, round_up(align, end))
        }
        Ty::Opaque(_) | Ty::Void => (1, 0),
    }
}

/// The alignment WGSL's own layout (and naga's, for a struct) gives the type glint stores for
/// `ty` ([`std140_storage`]): a struct's is its largest member's, not 16.
fn stored_natural_align(ty: &Ty, structs: &Structs) -> u32 {
    match ty {
        Ty::Array(e, _) => match &**e {
            // Stored as vec4s (and matCx2 columns likewise).
            Ty::Scalar(_) | Ty::Vector(..) | Ty::Matrix(..) => STD140_STRUCT_ALIGN,
            other => stored_natural_align(other, structs),
        },
        Ty::Struct(s) => structs
            .get(s)
            .into_iter()
            .flatten()
            .map(|(_, t)| stored_natural_align(t, structs))
            .max()
            .unwrap_or(4),
        other => std140_align_size(other, structs).0,
    }
}

/// Padding glint declares among the members of a std140 block or struct it writes, so that
/// naga's GLSL front end and WGSL's layout both put every member at its std140 offset.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Std140Padding {
    /// Bytes of padding before each member (a multiple of 4).
    pub before: Vec<u32>,
    /// Bytes after the last member, for a struct (its std140 size is a multiple of 16).
    pub after: u32,
}

impl Std140Padding {
    /// The padding members to declare before member `k` (or after the last, for
    /// `k == before.len()`), numbered from `*next`: `float glint_pad0; float glint_pad1; `.
    pub fn declare(&self, k: usize, next: &mut u32, out: &mut String) {
        let bytes = self.before.get(k).copied().unwrap_or(self.after);
        for _ in 0..bytes / 4 {
            out.push_str("float ");
            out.push_str(PADDING_PREFIX);
            push_u32(out, *next);
            out.push_str("; ");
            *next += 1;
        }
    }
}

const PADDING_PREFIX: &str = "glint_pad";

/// The padding members that place a member at its `layout(offset = N)`.
pub(crate) const OFFSET_PADDING_PREFIX: &str = "glint_offset_pad";

/// Whether a block or struct member is padding glint declared ([`std140_padding`], or before
/// a member placed with `layout(offset = N)`).
pub fn is_std140_padding(name: &str) -> bool {
    [PADDING_PREFIX, OFFSET_PADDING_PREFIX].iter().any(|p| {
        name.strip_prefix(p)
            .is_some_and(|n| !n.is_empty() && n.bytes().all(|b| b.is_ascii_digit()))
    })
}

/// The padding a block or struct whose members have the user's types `members` needs (see
/// [`Std140Padding`]). A member is padded to where std140 puts it when the alignment of its
/// stored type in WGSL's layout would put it earlier; naga's GLSL front end aligns at least as
/// WGSL does and at most as std140 does, so both then agree.
pub fn std140_padding<'a>(
    members: impl IntoIterator<Item = &'a Ty>,
    structs: &Structs,
) -> Std140Padding {
    let mut pad = Std140Padding::default();
    let mut end = 0u32;
    let mut natural = 4;
    for ty in members {
        let (align, size) = std140_align_size(ty, structs);
        let at = round_up(align, end);
        let nat = stored_natural_align(ty, structs);
        natural = natural.max(nat);
        pad.before.push(if round_up(nat, end) == at {
            0
        } else {
            at - end
        });
        end = at.saturating_add(size);
    }
    let std140_end = round_up(STD140_STRUCT_ALIGN, end);
    if round_up(natural, end) != std140_end {
        pad.after = std140_end - end;
    }
    pad
}

/// The type glint declares for a struct member of type `ty` in the user's own struct: naga
/// lays out every struct with std140 and rejects matCx2 there, so a matCx2 member (or an
/// array of them) becomes matCx3: the same std140 bytes (columns 16 bytes apart), and a type
/// naga takes; every use converts. `None` for a member that stays as it is.
pub fn widened_member(ty: &Ty) -> Option<Ty> {
    match ty {
        Ty::Matrix(c, 2) => Some(Ty::Matrix(*c, 3)),
        Ty::Array(e, n) => widened_member(e).map(|w| Ty::Array(Box::new(w), *n)),
        _ => None,
    }
}

/// The name of the layout-identical struct glint declares for a struct that needs lowering.
pub fn std140_struct_name(s: &str) -> String {
    format!("glint_std140_{s}")
}

fn storage_scalar(s: Scalar) -> Scalar {
    if s == Scalar::Bool {
        Scalar::Uint
    } else {
        s
    }
}

/// The type glint declares in the block in place of `ty`: byte-identical under std140, and one
/// naga accepts. Equal to `ty` when it needs no lowering.
pub fn std140_storage(ty: &Ty, structs: &Structs) -> Ty {
    if !needs_std140_lowering(ty, structs) {
        return ty.clone();
    }
    match ty {
        Ty::Scalar(s) => Ty::Scalar(storage_scalar(*s)),
        Ty::Vector(s, n) => Ty::Vector(storage_scalar(*s), *n),
        Ty::Matrix(c, _) => Ty::Array(Box::new(Ty::Vector(Scalar::Float, 4)), *c as u32),
        Ty::Struct(s) => Ty::Struct(Text::from(std140_struct_name(s))),
        Ty::Array(e, n) => match &**e {
            Ty::Scalar(s) | Ty::Vector(s, _) => {
                Ty::Array(Box::new(Ty::Vector(storage_scalar(*s), 4)), *n)
            }
            Ty::Matrix(c, _) => Ty::Array(Box::new(Ty::Vector(Scalar::Float, 4)), *c as u32 * n),
            other => Ty::Array(Box::new(std140_storage(other, structs)), *n),
        },
        other => other.clone(),
    }
}

/// The function that converts a lowered struct back: `glint_load_S`.
pub fn load_fn_name(s: &str) -> String {
    format!("glint_load_{s}")
}

fn swizzle(n: u8) -> &'static str {
    match n {
        1 => "x",
        2 => "xy",
        3 => "xyz",
        _ => "xyzw",
    }
}

fn to_user_scalar(s: Scalar, n: u8, e: String) -> String {
    match (s, n) {
        (Scalar::Bool, 1) => format!("({e} != 0u)"),
        (Scalar::Bool, n) => format!("notEqual({e}, uvec{n}(0u))"),
        _ => e,
    }
}

/// A GLSL expression of type `ty` that reads the value stored, as [`std140_storage`] lays it
/// out, in the expression `stored`.
pub fn load_expr(ty: &Ty, stored: &str, structs: &Structs) -> String {
    if !needs_std140_lowering(ty, structs) {
        return stored.to_string();
    }
    match ty {
        Ty::Scalar(s) => to_user_scalar(*s, 1, stored.to_string()),
        Ty::Vector(s, n) => to_user_scalar(*s, *n, stored.to_string()),
        Ty::Matrix(..) => matrix_from_columns(ty, stored, "0"),
        Ty::Struct(s) => format!("{}({stored})", load_fn_name(s)),
        Ty::Array(e, n) => {
            let elems: Vec<String> = (0..*n)
                .map(|i| load_element(e, stored, &i.to_string(), structs))
                .collect();
            format!("{}({})", ty.name(), elems.join(", "))
        }
        _ => stored.to_string(),
    }
}

/// Element `index` (a GLSL int expression) of an array of `elem`, stored as
/// [`std140_storage`] lays out the whole array in `stored`.
pub fn load_element(elem: &Ty, stored: &str, index: &str, structs: &Structs) -> String {
    match elem {
        Ty::Scalar(s) => to_user_scalar(*s, 1, format!("{stored}[{index}].x")),
        Ty::Vector(s, n) if *n <= 2 => {
            to_user_scalar(*s, *n, format!("{stored}[{index}].{}", swizzle(*n)))
        }
        Ty::Matrix(c, 2) => matrix_from_columns(elem, stored, &format!("{c} * ({index})")),
        other => load_expr(other, &format!("{stored}[{index}]"), structs),
    }
}

/// `matCx2(stored[base + 0].xy, ...)`: a matCx2 from its std140 columns.
fn matrix_from_columns(ty: &Ty, stored: &str, base: &str) -> String {
    let Ty::Matrix(c, r) = ty else {
        unreachable!("only matrices are built from columns")
    };
    let cols: Vec<String> = (0..*c)
        .map(|k| {
            let idx = if base == "0" {
                k.to_string()
            } else {
                format!("{base} + {k}")
            };
            format!("{stored}[{idx}].{}", swizzle(*r))
        })
        .collect();
    format!("{ty}({})", cols.join(", "))
}

/// Built-in type names, for telling declarations from expressions in function bodies.
pub fn is_builtin_type(name: &str) -> bool {
    Ty::from_name(name, |_| false).is_some()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn structs() -> Structs {
        let mut s = Structs::new();
        s.insert(
            Text::from("L"),
            vec![
                (Text::from("pos"), Ty::Vector(Scalar::Float, 3)),
                (Text::from("on"), Ty::Scalar(Scalar::Bool)),
            ],
        );
        s.insert(
            Text::from("P"),
            vec![(Text::from("c"), Ty::Vector(Scalar::Float, 4))],
        );
        s
    }

    #[test]
    fn names_parse() {
        assert_eq!(Ty::from_name("mat3x2", |_| false), Some(Ty::Matrix(3, 2)));
        assert_eq!(
            Ty::from_name("uvec3", |_| false),
            Some(Ty::Vector(Scalar::Uint, 3))
        );
        assert_eq!(Ty::from_name("vec5", |_| false), None);
        assert!(Ty::from_name("sampler2DShadow", |_| false).is_some_and(|t| t.is_opaque()));
    }

    #[test]
    fn what_needs_lowering() {
        let s = structs();
        let f = Ty::Scalar(Scalar::Float);
        assert!(!needs_std140_lowering(&f, &s));
        assert!(needs_std140_lowering(
            &Ty::Array(Box::new(f.clone()), 4),
            &s
        ));
        assert!(!needs_std140_lowering(
            &Ty::Array(Box::new(Ty::Vector(Scalar::Float, 3)), 4),
            &s
        ));
        assert!(needs_std140_lowering(&Ty::Matrix(3, 2), &s));
        assert!(!needs_std140_lowering(&Ty::Matrix(2, 3), &s));
        assert!(needs_std140_lowering(&Ty::Struct(Text::from("L")), &s));
        assert!(!needs_std140_lowering(&Ty::Struct(Text::from("P")), &s));
    }

    #[test]
    fn storage_and_loads() {
        let s = structs();
        let w = Ty::Array(Box::new(Ty::Scalar(Scalar::Float)), 3);
        assert_eq!(std140_storage(&w, &s).declare("w"), "vec4 w[3]");
        assert_eq!(load_expr(&w, "w", &s), "float[3](w[0].x, w[1].x, w[2].x)");
        let m = Ty::Array(Box::new(Ty::Matrix(2, 2)), 2);
        assert_eq!(std140_storage(&m, &s).declare("m"), "vec4 m[4]");
        assert_eq!(
            load_element(&Ty::Matrix(2, 2), "m", "i", &s),
            "mat2(m[2 * (i) + 0].xy, m[2 * (i) + 1].xy)"
        );
        let b = Ty::Vector(Scalar::Bool, 3);
        assert_eq!(load_expr(&b, "b", &s), "notEqual(b, uvec3(0u))");
        let l = Ty::Array(Box::new(Ty::Struct(Text::from("L"))), 2);
        assert_eq!(std140_storage(&l, &s).declare("ls"), "glint_std140_L ls[2]");
        assert_eq!(
            load_element(&Ty::Struct(Text::from("L")), "ls", "i", &s),
            "glint_load_L(ls[i])"
        );
    }

    #[test]
    fn std140_rule_9_pads_structs_of_small_members() {
        let mut s = structs();
        s.insert(
            Text::from("S"),
            vec![(Text::from("a"), Ty::Scalar(Scalar::Float))],
        );
        let f = Ty::Scalar(Scalar::Float);
        let st = Ty::Struct(Text::from("S"));
        assert_eq!(std140_align_size(&st, &s), (16, 16));
        assert_eq!(
            std140_align_size(&Ty::Array(Box::new(st.clone()), 3), &s),
            (16, 48)
        );
        assert!(needs_std140_lowering(&st, &s));
        // vec3 v; S s; float x: s at 16 (4 bytes of padding after v's 12), x at 32.
        let pad = std140_padding([&Ty::Vector(Scalar::Float, 3), &st, &f], &s);
        assert_eq!(pad.before, [0, 4, 0]);
        // Inside S: 12 bytes after a.
        let inner = std140_padding([&f], &s);
        assert_eq!((inner.before.as_slice(), inner.after), (&[0][..], 12));
        // A struct of vec4s needs none.
        let p = std140_padding([&f, &Ty::Struct(Text::from("P")), &f], &s);
        assert_eq!((p.before, p.after), (vec![0, 0, 0], 0));
        assert!(is_std140_padding("glint_pad12") && !is_std140_padding("glint_pad"));
    }

    #[test]
    fn std430_drops_rule_4_and_9_rounding() {
        let mut s = structs();
        s.insert(
            Text::from("S"),
            vec![(Text::from("a"), Ty::Scalar(Scalar::Float))],
        );
        s.insert(
            Text::from("Particle"),
            vec![
                (Text::from("position"), Ty::Vector(Scalar::Float, 3)),
                (Text::from("mass"), Ty::Scalar(Scalar::Float)),
                (Text::from("velocity"), Ty::Vector(Scalar::Float, 3)),
                (Text::from("age"), Ty::Scalar(Scalar::Float)),
            ],
        );
        let std430 = |t: &Ty| align_size(t, BlockLayout::Std430, &s);
        let f = Ty::Scalar(Scalar::Float);
        let arr = |t: Ty, n| Ty::Array(Box::new(t), n);
        // Arrays of scalars and vec2s are tight; vec3's alignment stays a vec4's (rule 3).
        assert_eq!(std430(&arr(f.clone(), 4)), (4, 16));
        assert_eq!(std430(&arr(Ty::Vector(Scalar::Float, 2), 3)), (8, 24));
        assert_eq!(std430(&arr(Ty::Vector(Scalar::Float, 3), 2)), (16, 32));
        // Matrices are arrays of their columns: mat2's are 8 bytes apart, mat3's 16.
        assert_eq!(std430(&Ty::Matrix(2, 2)), (8, 16));
        assert_eq!(std430(&Ty::Matrix(3, 2)), (8, 24));
        assert_eq!(std430(&Ty::Matrix(3, 3)), (16, 48));
        assert_eq!(std430(&Ty::Matrix(4, 4)), (16, 64));
        // Structs keep their largest member's alignment; std140 rounds it to 16.
        assert_eq!(std430(&Ty::Struct(Text::from("S"))), (4, 4));
        assert_eq!(std430(&Ty::Struct(Text::from("Particle"))), (16, 32));
        assert_eq!(std430(&arr(Ty::Struct(Text::from("S")), 3)), (4, 12));
        // std140 is unchanged through the same function.
        assert_eq!(align_size(&arr(f, 4), BlockLayout::Std140, &s), (16, 64));
        assert_eq!(std140_align_size(&Ty::Matrix(2, 2), &s), (16, 32));
    }
}
