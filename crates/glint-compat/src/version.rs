//! GLSL versions and profiles, and what each allows.

use std::fmt;

use crate::diag::Span;

/// A shader stage glint compiles.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Stage {
    Vertex,
    Fragment,
    Compute,
}

impl Stage {
    /// The program a file belongs to when files are grouped by name (`glint check DIR`, the
    /// language server): its name without the stage extension (`lecture.vert` -> `lecture`,
    /// `a.frag.glsl` -> `a`).
    pub fn program_name(path: &std::path::Path) -> String {
        let name = path
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        let name = name.strip_suffix(".glsl").unwrap_or(&name).to_string();
        match name.rsplit_once('.') {
            Some((stem, _)) if !stem.is_empty() => stem.to_string(),
            _ => name,
        }
    }

    /// The stage a file name implies: `.vert`/`.vs`/`.vsh`/`.glslv`, `.frag`/`.fs`/`.fsh`/`.glslf`,
    /// `.comp`/`.cs`. A trailing `.glsl` is looked through (`shader.vert.glsl`).
    pub fn from_path(path: &str) -> Option<Stage> {
        let name = path.rsplit(['/', '\\']).next().unwrap_or(path);
        let name = name.strip_suffix(".glsl").unwrap_or(name);
        let ext = name.rsplit_once('.')?.1.to_ascii_lowercase();
        Stage::from_name(&ext)
    }

    /// The stage GLSL has and WebGPU lacks that a file name implies (glslangValidator's
    /// extensions: `.geom`, `.tesc`, `.tese`, `.mesh`, `.task`, and the ray-tracing ones),
    /// named for a diagnostic: `"a geometry"`.
    pub fn lacking_from_path(path: &str) -> Option<&'static str> {
        let name = path.rsplit(['/', '\\']).next().unwrap_or(path);
        let name = name.strip_suffix(".glsl").unwrap_or(name);
        let ext = name.rsplit_once('.')?.1.to_ascii_lowercase();
        Some(match ext.as_str() {
            "geom" | "gs" => "a geometry",
            "tesc" => "a tessellation control",
            "tese" => "a tessellation evaluation",
            "mesh" => "a mesh",
            "task" => "a task",
            "rgen" | "rint" | "rahit" | "rchit" | "rmiss" | "rcall" => "a ray-tracing",
            _ => return None,
        })
    }

    /// `vert`, `vertex`, `vs`, `frag`, `fragment`, `fs`, `comp`, `compute`, `cs`.
    pub fn from_name(name: &str) -> Option<Stage> {
        match name {
            "vert" | "vertex" | "vs" | "vsh" | "glslv" => Some(Stage::Vertex),
            "frag" | "fragment" | "fs" | "fsh" | "glslf" => Some(Stage::Fragment),
            "comp" | "compute" | "cs" => Some(Stage::Compute),
            _ => None,
        }
    }

    /// The short name glint uses in file names (`vert`, `frag`, `comp`).
    pub fn short(self) -> &'static str {
        match self {
            Stage::Vertex => "vert",
            Stage::Fragment => "frag",
            Stage::Compute => "comp",
        }
    }
}

impl fmt::Display for Stage {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Stage::Vertex => "vertex",
            Stage::Fragment => "fragment",
            Stage::Compute => "compute",
        })
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Profile {
    Core,
    Compatibility,
    Es,
}

/// A `#version` directive, or the version a file without one has (110, as the GLSL spec says).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Version {
    pub number: u32,
    pub profile: Profile,
    /// The directive, if the file has one.
    pub span: Option<Span>,
}

impl Default for Version {
    fn default() -> Self {
        Version {
            number: 110,
            profile: Profile::Compatibility,
            span: None,
        }
    }
}

pub const DESKTOP_VERSIONS: &[u32] = &[
    110, 120, 130, 140, 150, 330, 400, 410, 420, 430, 440, 450, 460,
];
pub const ES_VERSIONS: &[u32] = &[100, 300, 310, 320];

impl Version {
    pub fn is_es(self) -> bool {
        self.profile == Profile::Es
    }

    /// Desktop GLSL at least `desktop`, or ES at least `es`.
    pub fn at_least(self, desktop: u32, es: u32) -> bool {
        if self.is_es() {
            self.number >= es
        } else {
            self.number >= desktop
        }
    }

    /// `in`/`out` at global scope: GLSL 130, ES 300.
    pub fn has_in_out_globals(self) -> bool {
        self.at_least(130, 300)
    }

    /// `attribute`/`varying`: every desktop version, ES 100 only.
    pub fn has_attribute_varying(self) -> bool {
        !self.is_es() || self.number == 100
    }

    /// `gl_FragColor`, `gl_FragData` and `texture2D` and its friends: desktop before 420 or in the
    /// compatibility profile, ES 100.
    pub fn has_legacy_builtins(self) -> bool {
        if self.is_es() {
            self.number == 100
        } else {
            self.number < 420 || self.profile == Profile::Compatibility
        }
    }

    /// Implicit int-to-float conversions: desktop GLSL 120 and later, never ES.
    pub fn has_implicit_conversions(self) -> bool {
        !self.is_es() && self.number >= 120
    }
}

impl fmt::Display for Version {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.profile {
            Profile::Es if self.number == 100 => write!(f, "GLSL ES 100"),
            Profile::Es => write!(f, "GLSL ES {} es", self.number),
            _ if self.number < 150 => write!(f, "GLSL {}", self.number),
            Profile::Core => write!(f, "GLSL {} core", self.number),
            Profile::Compatibility => write!(f, "GLSL {} compatibility", self.number),
        }
    }
}

/// Never, in this profile (for [`since`]).
pub const NEVER: u32 = u32::MAX;

/// The versions a built-in function, type, operator or form first appears in (desktop GLSL,
/// GLSL ES; [`NEVER`] where the profile lacks it), as glslang's `-l` reads them: the one table
/// of them, which warning W0103 asks. `(name, desktop, es)`.
const SINCE: &[(&str, u32, u32)] = &[
    ("%", 130, 300),
    ("%=", 130, 300),
    ("&", 130, 300),
    ("&=", 130, 300),
    ("<<", 130, 300),
    ("<<=", 130, 300),
    (">>", 130, 300),
    (">>=", 130, 300),
    ("^", 130, 300),
    ("^=", 130, 300),
    ("acosh", 130, 300),
    ("asinh", 130, 300),
    ("atanh", 130, 300),
    ("bitCount", 400, 310),
    ("bitfieldExtract", 400, 310),
    ("bitfieldInsert", 400, 310),
    ("bitfieldReverse", 400, 310),
    ("cosh", 130, 300),
    ("determinant", 150, 300),
    ("findLSB", 400, 310),
    ("findMSB", 400, 310),
    ("floatBitsToInt", 330, 300),
    ("floatBitsToUint", 330, 300),
    ("intBitsToFloat", 330, 300),
    ("inverse", 150, 300),
    ("isinf", 130, 300),
    ("isnan", 130, 300),
    ("mat2x2", 120, 300),
    ("mat2x3", 120, 300),
    ("mat2x4", 120, 300),
    ("mat3x2", 120, 300),
    ("mat3x3", 120, 300),
    ("mat3x4", 120, 300),
    ("mat4x2", 120, 300),
    ("mat4x3", 120, 300),
    ("mat4x4", 120, 300),
    ("outerProduct", 120, 300),
    ("packHalf2x16", 420, 300),
    ("round", 130, 300),
    ("roundEven", 130, 300),
    ("sinh", 130, 300),
    ("switch", 130, 300),
    ("tanh", 130, 300),
    ("transpose", 120, 300),
    ("trunc", 130, 300),
    ("uint", 130, 300),
    ("uintBitsToFloat", 330, 300),
    ("unpackHalf2x16", 420, 300),
    ("uvec2", 130, 300),
    ("uvec3", 130, 300),
    ("uvec4", 130, 300),
    ("|", 130, 300),
    ("|=", 130, 300),
    ("~", 130, 300),
];

/// For each first byte, the lengths (bit n: n bytes) of [`SINCE`]'s names that start with it,
/// so that most tokens are passed over with one bit test.
const SINCE_FILTER: [u64; 128] = {
    let mut table = [0u64; 128];
    let mut k = 0;
    while k < SINCE.len() {
        let n = SINCE[k].0.as_bytes();
        table[n[0] as usize] |= 1 << n.len();
        k += 1;
    }
    table
};

/// The versions `name` (a built-in's name, a type, an operator's token) first appears in:
/// `(desktop, es)` ([`NEVER`] where the profile lacks it). `None` for what every version has.
pub fn since(name: &str) -> Option<(u32, u32)> {
    let b = name.as_bytes();
    let first = *b.first()?;
    if first >= 128 || b.len() >= 64 || SINCE_FILTER[first as usize] & (1 << b.len()) == 0 {
        return None;
    }
    let k = SINCE.binary_search_by(|(n, _, _)| n.cmp(&name)).ok()?;
    Some((SINCE[k].1, SINCE[k].2))
}

/// Every entry of the table [`since`] reads: `(name, desktop, es)`.
pub fn since_table() -> &'static [(&'static str, u32, u32)] {
    SINCE
}

/// `{ ... }` initializer lists (`float a[2] = { 1.0, 2.0 };`): GLSL 4.20 (or
/// `GL_ARB_shading_language_420pack`); no GLSL ES.
pub const INITIALIZER_LISTS: (u32, u32) = (420, NEVER);
