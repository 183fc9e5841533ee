//! Words later GLSL versions reserve, used as names where the user's version allows them
//! (`vec3 sample[9];` in GLSL 330, as LearnOpenGL's post-processing shader has it): naga reads
//! GLSL 450, where they are keywords, so glint renames each to `glint_<word>` in the lowered
//! source; reflection and generated Rust show the user's name.

use crate::lex::{Text, Token};
use crate::version::Version;

/// (word, the desktop version that reserves it, the ES version that does; 0: never), as
/// glslang reserves them. Sorted by word.
const LATER_KEYWORDS: &[(&str, u32, u32)] = &[
    ("buffer", 430, 310),
    ("coherent", 420, 310),
    ("patch", 400, 300),
    ("precise", 400, 320),
    ("readonly", 420, 310),
    ("restrict", 420, 310),
    ("sample", 400, 300),
    // A type in Vulkan's GLSL, which naga reads; GL's GLSL leaves it to users in every
    // version (glslang takes `float sampler;` in GLSL 450 and ES 3.00). Followed by a name
    // (`uniform sampler smp;`, a parameter `sampler s`) it is the type: GL's GLSL has no
    // declaration of that shape (see `rename_one`).
    ("sampler", 0, 0),
    // Reserved from GLSL 140 and ES 3.00 (compute shaders' qualifier later).
    ("shared", 140, 300),
    ("subroutine", 400, 300),
    ("superp", 130, 100),
    ("volatile", 420, 310),
    ("writeonly", 420, 310),
];

/// Words GLSL reserves for future use in every version and profile (the GLSL 4.60 and ES
/// 3.00 specifications' lists, those glslang refuses as names in each of 110, 120, 330, 450,
/// ES 1.00 and ES 3.00). Sorted.
const RESERVED: &[&str] = &[
    "active",
    "asm",
    "cast",
    "class",
    "common",
    "enum",
    "extern",
    "external",
    "filter",
    "fixed",
    "fvec2",
    "fvec3",
    "fvec4",
    "goto",
    "half",
    "hvec2",
    "hvec3",
    "hvec4",
    "inline",
    "input",
    "interface",
    "long",
    "namespace",
    "noinline",
    "output",
    "partition",
    "public",
    "sampler3DRect",
    "short",
    "sizeof",
    "static",
    "template",
    "this",
    "typedef",
    "union",
    "unsigned",
    "using",
];

/// Whether `word` is reserved for future use in every GLSL version ([`RESERVED`]).
pub fn is_reserved(word: &str) -> bool {
    RESERVED_SHAPES.admit(word) && RESERVED.binary_search(&word).is_ok()
}

/// The first letters and lengths of a table's words: every identifier is looked up in both
/// tables, and most fail here, without a search.
struct Shapes([u16; 26]);

impl Shapes {
    /// Adds `word`: for its first letter (a-z), a bit for its length (below 16). Another word
    /// (one not lowercase-initial, or 16 long) fails the build.
    const fn with(mut self, word: &str) -> Shapes {
        let b = word.as_bytes();
        self.0[(b[0] - b'a') as usize] |= 1 << b.len();
        self
    }

    /// Whether some word of the table has `word`'s first letter and length.
    fn admit(&self, word: &str) -> bool {
        let b = word.as_bytes();
        b.len() < 16
            && b.first().is_some_and(|c| {
                c.is_ascii_lowercase() && self.0[usize::from(c - b'a')] & (1 << b.len()) != 0
            })
    }
}

const RESERVED_SHAPES: Shapes = {
    let mut shapes = Shapes([0; 26]);
    let mut i = 0;
    while i < RESERVED.len() {
        shapes = shapes.with(RESERVED[i]);
        i += 1;
    }
    shapes
};

const LATER_SHAPES: Shapes = {
    let mut shapes = Shapes([0; 26]);
    let mut i = 0;
    while i < LATER_KEYWORDS.len() {
        shapes = shapes.with(LATER_KEYWORDS[i].0);
        i += 1;
    }
    shapes
};

/// The name glint gives `word` where it is the user's identifier.
pub fn renamed(word: &str) -> String {
    format!("glint_{word}")
}

/// Whether `word` is a keyword of GLSL 450 that `version` leaves to users.
fn free_in(word: &str, version: Version) -> bool {
    LATER_KEYWORDS.iter().any(|&(w, desktop, es)| {
        w == word
            && if version.is_es() {
                es == 0 || version.number < es
            } else {
                desktop == 0 || version.number < desktop
            }
    })
}

/// Whether `word` is one of these later keywords that `version` reserves: then it is no name.
pub fn reserved_in(word: &str, version: Version) -> bool {
    LATER_SHAPES.admit(word)
        && LATER_KEYWORDS
            .binary_search_by(|(w, _, _)| w.cmp(&word))
            .is_ok()
        && !free_in(word, version)
}

/// Renames the identifier `t` if it is a later version's keyword (see the module
/// documentation); `shown` receives (new name, the user's name) the first time.
/// `name_follows`: the next token is an identifier, as after a type (`sampler smp`).
#[inline]
pub fn rename_one(
    t: &mut Token,
    version: Version,
    name_follows: bool,
    shown: &mut Vec<(String, String)>,
) {
    if !LATER_SHAPES.admit(&t.text) || (name_follows && t.is("sampler")) {
        return;
    }
    rename_word(t, version, shown);
}

fn rename_word(t: &mut Token, version: Version, shown: &mut Vec<(String, String)>) {
    if !free_in(&t.text, version) {
        return;
    }
    let name = renamed(&t.text);
    if !shown.iter().any(|(n, _)| *n == name) {
        shown.push((name.clone(), t.text.to_string()));
    }
    t.text = Text::from(name);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tables_are_sorted() {
        assert!(RESERVED.windows(2).all(|w| w[0] < w[1]));
        assert!(LATER_KEYWORDS.windows(2).all(|w| w[0].0 < w[1].0));
        // The quick filters let every word of their tables through, and only those.
        for (w, _, _) in LATER_KEYWORDS {
            assert!(LATER_SHAPES.admit(w), "{w}");
        }
        assert!(!LATER_SHAPES.admit("vec4") && !LATER_SHAPES.admit("normal"));
        for w in RESERVED {
            assert!(is_reserved(w), "{w}");
        }
        for w in [
            "",
            "a",
            "Active",
            "activex",
            "sampler3D",
            "vec4",
            "gl_Position",
            "é",
        ] {
            assert!(!is_reserved(w), "{w}");
        }
    }
}
