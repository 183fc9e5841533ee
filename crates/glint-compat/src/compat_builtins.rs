//! Compatibility-profile built-ins (GLSL 110 to 140, and `compatibility` profiles): the
//! textbook generation of shaders reads `gl_ModelViewMatrix`, `gl_Vertex`, `gl_Normal`,
//! `ftransform()`, the fixed-function lighting state (`gl_LightSource[i]`, `gl_FrontMaterial`,
//! `gl_LightModel`, `gl_FrontLightProduct[i]`: the lecture's model as OpenGL 2 exposed it)
//! and fog (`gl_Fog`), and writes `gl_FrontColor`. WebGPU has no fixed-function state, so
//! each becomes what an application can set: the matrices and the lighting and fog state
//! loose uniforms (in the default block; the state's structs as GLSL declares them, named
//! `glint_gl_LightSourceParameters` ...), the vertex attributes inputs, the colours, texture
//! coordinates and fog coordinate varyings, each declared where a stage uses it, named
//! `glint_<name>` and shown and reflected under its GLSL name. `ftransform()` is
//! `gl_ModelViewProjectionMatrix * gl_Vertex` (GL's invariance between it and the
//! fixed-function transform is not kept).
//!
//! `gl_TextureMatrix` and `gl_TexCoord` have 4 elements (keeping the varyings within
//! WebGPU's 16), `gl_LightSource` and the light products `gl_MaxLights` (8, GL's minimum).
//! `gl_ClipVertex` is kept in a private variable with warning W0305: WebGPU has no user clip
//! planes.
//!
//! Also here, for every version: the built-in constants (`gl_MaxDrawBuffers`, ...), each use
//! replaced by its value.

use crate::diag::Diagnostic;
use crate::lex::{Kind, Text, Token};
use crate::version::{Profile, Stage, Version};

/// The fixed-function state's structs, as the GLSL 1.20 specification declares them (section
/// 7.5), under the names glint gives them.
const STRUCTS: &[(&str, &str)] = &[
    (
        "glint_gl_LightSourceParameters",
        "struct glint_gl_LightSourceParameters { vec4 ambient; vec4 diffuse; vec4 specular; vec4 position; vec4 halfVector; vec3 spotDirection; float spotExponent; float spotCutoff; float spotCosCutoff; float constantAttenuation; float linearAttenuation; float quadraticAttenuation; };",
    ),
    (
        "glint_gl_MaterialParameters",
        "struct glint_gl_MaterialParameters { vec4 emission; vec4 ambient; vec4 diffuse; vec4 specular; float shininess; };",
    ),
    (
        "glint_gl_LightModelParameters",
        "struct glint_gl_LightModelParameters { vec4 ambient; };",
    ),
    (
        "glint_gl_LightModelProducts",
        "struct glint_gl_LightModelProducts { vec4 sceneColor; };",
    ),
    (
        "glint_gl_LightProducts",
        "struct glint_gl_LightProducts { vec4 ambient; vec4 diffuse; vec4 specular; };",
    ),
    (
        "glint_gl_FogParameters",
        "struct glint_gl_FogParameters { vec4 color; float density; float start; float end; float scale; };",
    ),
];

/// A compatibility built-in: the declaration glint writes for it in the vertex stage and in
/// the fragment stage ("" where the stage has no such built-in; `NAME` is replaced by the
/// declared name), and the struct it needs.
struct Builtin {
    name: &'static str,
    vertex: &'static str,
    fragment: &'static str,
    needs: Option<&'static str>,
}

const fn both(name: &'static str, decl: &'static str) -> Builtin {
    Builtin {
        name,
        vertex: decl,
        fragment: decl,
        needs: None,
    }
}

const fn vertex(name: &'static str, decl: &'static str) -> Builtin {
    Builtin {
        name,
        vertex: decl,
        fragment: "",
        needs: None,
    }
}

const fn state(name: &'static str, decl: &'static str, needs: &'static str) -> Builtin {
    Builtin {
        name,
        vertex: decl,
        fragment: decl,
        needs: Some(needs),
    }
}

/// Every compatibility built-in glint lowers, sorted by name.
const BUILTINS: &[Builtin] = &[
    vertex("gl_BackColor", "varying vec4 NAME;"),
    state(
        "gl_BackLightModelProduct",
        "uniform glint_gl_LightModelProducts NAME;",
        "glint_gl_LightModelProducts",
    ),
    state(
        "gl_BackLightProduct",
        "uniform glint_gl_LightProducts NAME[8];",
        "glint_gl_LightProducts",
    ),
    state(
        "gl_BackMaterial",
        "uniform glint_gl_MaterialParameters NAME;",
        "glint_gl_MaterialParameters",
    ),
    vertex("gl_BackSecondaryColor", "varying vec4 NAME;"),
    vertex("gl_ClipVertex", "vec4 NAME;"),
    Builtin {
        name: "gl_Color",
        vertex: "attribute vec4 NAME;",
        fragment: "varying vec4 glint_gl_FrontColor;",
        needs: None,
    },
    state(
        "gl_Fog",
        "uniform glint_gl_FogParameters NAME;",
        "glint_gl_FogParameters",
    ),
    vertex("gl_FogCoord", "attribute float NAME;"),
    both("gl_FogFragCoord", "varying float NAME;"),
    vertex("gl_FrontColor", "varying vec4 NAME;"),
    state(
        "gl_FrontLightModelProduct",
        "uniform glint_gl_LightModelProducts NAME;",
        "glint_gl_LightModelProducts",
    ),
    state(
        "gl_FrontLightProduct",
        "uniform glint_gl_LightProducts NAME[8];",
        "glint_gl_LightProducts",
    ),
    state(
        "gl_FrontMaterial",
        "uniform glint_gl_MaterialParameters NAME;",
        "glint_gl_MaterialParameters",
    ),
    vertex("gl_FrontSecondaryColor", "varying vec4 NAME;"),
    state(
        "gl_LightModel",
        "uniform glint_gl_LightModelParameters NAME;",
        "glint_gl_LightModelParameters",
    ),
    state(
        "gl_LightSource",
        "uniform glint_gl_LightSourceParameters NAME[8];",
        "glint_gl_LightSourceParameters",
    ),
    both("gl_MaxLights", "const int NAME = 8;"),
    both("gl_MaxTextureCoords", "const int NAME = 4;"),
    both("gl_ModelViewMatrix", "uniform mat4 NAME;"),
    both("gl_ModelViewMatrixInverse", "uniform mat4 NAME;"),
    both("gl_ModelViewMatrixInverseTranspose", "uniform mat4 NAME;"),
    both("gl_ModelViewMatrixTranspose", "uniform mat4 NAME;"),
    both("gl_ModelViewProjectionMatrix", "uniform mat4 NAME;"),
    both("gl_ModelViewProjectionMatrixInverse", "uniform mat4 NAME;"),
    both(
        "gl_ModelViewProjectionMatrixInverseTranspose",
        "uniform mat4 NAME;",
    ),
    both(
        "gl_ModelViewProjectionMatrixTranspose",
        "uniform mat4 NAME;",
    ),
    vertex("gl_MultiTexCoord0", "attribute vec4 NAME;"),
    vertex("gl_MultiTexCoord1", "attribute vec4 NAME;"),
    vertex("gl_MultiTexCoord2", "attribute vec4 NAME;"),
    vertex("gl_MultiTexCoord3", "attribute vec4 NAME;"),
    vertex("gl_MultiTexCoord4", "attribute vec4 NAME;"),
    vertex("gl_MultiTexCoord5", "attribute vec4 NAME;"),
    vertex("gl_MultiTexCoord6", "attribute vec4 NAME;"),
    vertex("gl_MultiTexCoord7", "attribute vec4 NAME;"),
    vertex("gl_Normal", "attribute vec3 NAME;"),
    both("gl_NormalMatrix", "uniform mat3 NAME;"),
    both("gl_ProjectionMatrix", "uniform mat4 NAME;"),
    both("gl_ProjectionMatrixInverse", "uniform mat4 NAME;"),
    both("gl_ProjectionMatrixInverseTranspose", "uniform mat4 NAME;"),
    both("gl_ProjectionMatrixTranspose", "uniform mat4 NAME;"),
    Builtin {
        name: "gl_SecondaryColor",
        vertex: "attribute vec4 NAME;",
        fragment: "varying vec4 glint_gl_FrontSecondaryColor;",
        needs: None,
    },
    both("gl_TexCoord", "varying vec4 NAME[4];"),
    both("gl_TextureMatrix", "uniform mat4 NAME[4];"),
    both("gl_TextureMatrixInverse", "uniform mat4 NAME[4];"),
    both("gl_TextureMatrixInverseTranspose", "uniform mat4 NAME[4];"),
    both("gl_TextureMatrixTranspose", "uniform mat4 NAME[4];"),
    vertex("gl_Vertex", "attribute vec4 NAME;"),
];

fn find(name: &str) -> Option<&'static Builtin> {
    BUILTINS
        .binary_search_by(|b| b.name.cmp(name))
        .ok()
        .map(|k| &BUILTINS[k])
}

fn decl_of(b: &Builtin, stage: Stage) -> &'static str {
    if stage == Stage::Vertex {
        b.vertex
    } else {
        b.fragment
    }
}

/// GLSL's built-in constants (every version and profile), with WebGPU's default limits where
/// one says the same (glint's outputs run within those), GL's minimums otherwise: each use is
/// the value. Sorted.
const CONSTANTS: &[(&str, i32)] = &[
    ("gl_MaxClipDistances", 8),
    ("gl_MaxCombinedTextureImageUnits", 32),
    ("gl_MaxDrawBuffers", 8),
    ("gl_MaxFragmentInputComponents", 60),
    ("gl_MaxFragmentUniformComponents", 16384),
    ("gl_MaxFragmentUniformVectors", 4096),
    ("gl_MaxProgramTexelOffset", 7),
    ("gl_MaxTextureImageUnits", 16),
    ("gl_MaxVaryingComponents", 60),
    ("gl_MaxVaryingFloats", 60),
    ("gl_MaxVaryingVectors", 15),
    ("gl_MaxVertexAttribs", 16),
    ("gl_MaxVertexOutputComponents", 60),
    ("gl_MaxVertexTextureImageUnits", 16),
    ("gl_MaxVertexUniformComponents", 16384),
    ("gl_MaxVertexUniformVectors", 4096),
    ("gl_MinProgramTexelOffset", -8),
];

/// The value of the built-in constant `name` (`gl_MaxDrawBuffers`), if it is one.
pub fn constant(name: &str) -> Option<i32> {
    CONSTANTS
        .binary_search_by(|(n, _)| n.cmp(&name))
        .ok()
        .map(|k| CONSTANTS[k].1)
}

/// Each built-in constant in `toks` becomes its value (a negative one in parentheses).
fn constants(toks: Vec<Token>) -> Vec<Token> {
    if !toks
        .iter()
        .any(|t| t.is_ident() && t.text.starts_with("gl_M") && constant(&t.text).is_some())
    {
        return toks;
    }
    let mut out = Vec::with_capacity(toks.len() + 4);
    for t in toks {
        let Some(v) = constant(&t.text).filter(|_| t.is_ident()) else {
            out.push(t);
            continue;
        };
        let piece = |text: String, kind: Kind, first: bool| {
            let mut p = t.clone();
            p.text = Text::from(text);
            p.kind = kind;
            if !first {
                p.first = false;
                p.space = false;
            }
            p
        };
        if v < 0 {
            out.push(piece("(".into(), Kind::Punct, true));
            out.push(piece("-".into(), Kind::Punct, false));
            out.push(piece(v.unsigned_abs().to_string(), Kind::Int, false));
            out.push(piece(")".into(), Kind::Punct, false));
        } else {
            out.push(piece(v.to_string(), Kind::Int, true));
        }
    }
    out
}

/// The names a built-in's declaration shows, in the fragment stage, where it is the vertex
/// stage's output under another name.
const FRAGMENT_ALIASES: &[(&str, &str)] = &[
    ("gl_Color", "gl_FrontColor"),
    ("gl_SecondaryColor", "gl_FrontSecondaryColor"),
];

/// The declaration glint writes for compatibility built-in `builtin` in `stage` (`uniform mat4
/// glint_gl_ModelViewMatrix;`), or `None` for a name that is none or a stage that has no such
/// built-in.
pub fn declaration(builtin: &str, stage: Stage) -> Option<String> {
    let template = decl_of(find(builtin)?, stage);
    (!template.is_empty()).then(|| template.replace("NAME", &declared(builtin, stage)))
}

/// Whether `version` has the compatibility built-ins.
fn has_them(version: Version) -> bool {
    !version.is_es() && (version.number <= 140 || version.profile == Profile::Compatibility)
}

/// The name glint declares for a built-in (in the fragment stage `gl_Color` is the vertex
/// stage's `gl_FrontColor`).
fn declared(builtin: &str, stage: Stage) -> String {
    if stage == Stage::Fragment {
        if let Some((_, to)) = FRAGMENT_ALIASES.iter().find(|(from, _)| *from == builtin) {
            return format!("glint_{to}");
        }
    }
    format!("glint_{builtin}")
}

/// Rewrites the compatibility built-ins `toks` uses (see the module documentation); `shown`
/// receives (declared name, GLSL name) for each.
pub fn lower(
    toks: Vec<Token>,
    version: Version,
    stage: Stage,
    shown: &mut Vec<(String, String)>,
    diags: &mut Vec<Diagnostic>,
) -> Vec<Token> {
    let toks = constants(toks);
    let uses_any = toks.iter().any(|t| {
        t.is_ident()
            && (t.is("ftransform") || (t.text.starts_with("gl_") && find(&t.text).is_some()))
    });
    if !has_them(version) || !uses_any {
        return toks;
    }
    let mut used: Vec<(&'static str, Token)> = Vec::new();
    let mut declared_by_user: Vec<&'static str> = Vec::new();
    let mut out = Vec::with_capacity(toks.len());
    let mut i = 0;
    while i < toks.len() {
        let t = &toks[i];
        // ftransform() -> (gl_ModelViewProjectionMatrix * gl_Vertex)
        if stage == Stage::Vertex
            && t.is("ftransform")
            && toks.get(i + 1).is_some_and(|x| x.is("("))
            && toks.get(i + 2).is_some_and(|x| x.is(")"))
        {
            for (text, kind) in [
                ("(", Kind::Punct),
                ("glint_gl_ModelViewProjectionMatrix", Kind::Ident),
                ("*", Kind::Punct),
                ("glint_gl_Vertex", Kind::Ident),
                (")", Kind::Punct),
            ] {
                let mut tok = t.clone();
                tok.text = Text::from(text);
                tok.kind = kind;
                out.push(tok);
            }
            for b in ["gl_ModelViewProjectionMatrix", "gl_Vertex"] {
                if !used.iter().any(|u| u.0 == b) {
                    used.push((find(b).expect("in the table").name, t.clone()));
                }
            }
            i += 3;
            continue;
        }
        if t.is_ident() {
            if let Some(b) = find(&t.text).filter(|b| !decl_of(b, stage).is_empty()) {
                let mut tok = t.clone();
                tok.text = Text::from(declared(b.name, stage));
                out.push(tok);
                // The user's own declaration (`varying vec4 gl_TexCoord[6];`, sizing it as
                // GLSL allows): it stands, under glint's name, instead of glint's.
                let redeclared = i >= 2
                    && toks[i - 1].is_ident()
                    && matches!(
                        &*toks[i - 2].text,
                        "varying" | "in" | "out" | "attribute" | "uniform"
                    );
                if redeclared {
                    if !shown.iter().any(|(n, _)| **n == *tok_name(&out)) {
                        shown.push((tok_name(&out).to_string(), b.name.to_string()));
                    }
                    declared_by_user.push(b.name);
                }
                if !used.iter().any(|u| u.0 == b.name) {
                    if b.name == "gl_ClipVertex" {
                        diags.push(
                            Diagnostic::warning("W0305", "gl_ClipVertex has no WGSL form: WebGPU has no user clip planes")
                                .at(t.span, "kept in a private variable, which nothing reads")
                                .note("to clip against a plane in WebGPU, discard in the fragment shader where dot(position, plane) < 0"),
                        );
                    }
                    used.push((b.name, t.clone()));
                }
                i += 1;
                continue;
            }
        }
        out.push(t.clone());
        i += 1;
    }
    used.retain(|(b, _)| !declared_by_user.contains(b));
    if used.is_empty() {
        return out;
    }
    // The declarations first, each attributed to the built-in's first use; the attributes in
    // GL's conventional order (gl_Vertex at location 0, as applications that alias it expect).
    const ORDER: &[&str] = &[
        "gl_Vertex",
        "gl_Normal",
        "gl_Color",
        "gl_MultiTexCoord0",
        "gl_MultiTexCoord1",
        "gl_MultiTexCoord2",
        "gl_MultiTexCoord3",
        "gl_MultiTexCoord4",
        "gl_MultiTexCoord5",
        "gl_MultiTexCoord6",
        "gl_MultiTexCoord7",
    ];
    used.sort_by_key(|(b, _)| ORDER.iter().position(|o| o == b).unwrap_or(ORDER.len()));
    let mut decls: Vec<Token> = Vec::new();
    let mut structs: Vec<&str> = Vec::new();
    for (b, at) in &used {
        let row = find(b).expect("in the table");
        let name = declared(b, stage);
        let shown_name = name.strip_prefix("glint_").unwrap_or(&name).to_string();
        if !shown.iter().any(|(n, _)| *n == name) {
            shown.push((name.clone(), shown_name));
        }
        // A struct the state needs goes first, once.
        let mut text = String::new();
        if let Some(st) = row.needs.filter(|st| !structs.contains(st)) {
            structs.push(st);
            let def = STRUCTS
                .iter()
                .find(|(n, _)| *n == st)
                .expect("in the table");
            text.push_str(def.1);
            text.push(' ');
        }
        // GLSL 130 and later spell them `in` and `out`.
        text.push_str(&decl_of(row, stage).replace("NAME", &name));
        if version.number >= 130 {
            text = text
                .replace("attribute", "in")
                .replace("varying", if stage == Stage::Vertex { "out" } else { "in" });
        }
        let mut first = true;
        for word in split_words(&text) {
            let mut tok = at.clone();
            tok.kind = if word
                .chars()
                .next()
                .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
            {
                Kind::Ident
            } else if word.chars().all(|c| c.is_ascii_digit()) {
                Kind::Int
            } else {
                Kind::Punct
            };
            tok.text = Text::from(word.as_str());
            tok.first = first;
            tok.space = !first;
            first = false;
            decls.push(tok);
        }
    }
    decls.extend(out);
    decls
}

/// The text of the last token of `out`.
fn tok_name(out: &[Token]) -> &str {
    out.last().map_or("", |t| &t.text)
}

/// `varying vec4 NAME[4];` as its tokens' texts.
fn split_words(text: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut cur = String::new();
    for c in text.chars() {
        if c.is_ascii_alphanumeric() || c == '_' {
            cur.push(c);
        } else {
            if !cur.is_empty() {
                out.push(std::mem::take(&mut cur));
            }
            if !c.is_whitespace() {
                out.push(c.to_string());
            }
        }
    }
    if !cur.is_empty() {
        out.push(cur);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_tables_are_sorted_and_complete() {
        assert!(BUILTINS.windows(2).all(|w| w[0].name < w[1].name));
        assert!(CONSTANTS.windows(2).all(|w| w[0].0 < w[1].0));
        assert_eq!(constant("gl_MaxDrawBuffers"), Some(8));
        for b in BUILTINS {
            if let Some(st) = b.needs {
                assert!(STRUCTS.iter().any(|(n, _)| *n == st), "{st}");
                assert!(
                    b.vertex.contains(st) && b.fragment.contains(st),
                    "{}",
                    b.name
                );
            }
            for (_, to) in FRAGMENT_ALIASES {
                assert!(find(to).is_some_and(|b| !b.vertex.is_empty()), "{to}");
            }
        }
    }

    #[test]
    fn declarations_are_what_the_lowering_writes() {
        assert_eq!(
            declaration("gl_ModelViewMatrix", Stage::Vertex).as_deref(),
            Some("uniform mat4 glint_gl_ModelViewMatrix;")
        );
        assert_eq!(
            declaration("gl_Color", Stage::Fragment).as_deref(),
            Some("varying vec4 glint_gl_FrontColor;")
        );
        assert_eq!(declaration("gl_Vertex", Stage::Fragment), None);
        assert_eq!(declaration("gl_Position", Stage::Vertex), None);
    }
}
