//! Words later GLSL versions reserve, used as names where the user's version allows them
//! (`vec3 sample[9];` in GLSL 330, as LearnOpenGL's post-processing shader has it): naga reads
//! GLSL 450, where they are keywords, so glint renames each to `glint_<word>` in the lowered
//! source; reflection and generated Rust show the user's name.

use crate::lex::{Text, Token};
use crate::version::Version;

/// (word, the desktop version that reserves it, the ES version that does; 0: never).
const LATER_KEYWORDS: &[(&str, u32, u32)] = &[
    ("buffer", 430, 310),
    ("coherent", 420, 310),
    ("patch", 400, 320),
    ("precise", 400, 320),
    ("readonly", 420, 310),
    ("restrict", 420, 310),
    ("sample", 400, 320),
    // A type in Vulkan's GLSL, which naga reads; desktop GLSL before 450 leaves it to users.
    ("sampler", 450, 310),
    ("subroutine", 400, 0),
    ("volatile", 420, 310),
    ("writeonly", 420, 310),
];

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
                version.number < desktop
            }
    })
}

/// Renames the identifier `t` if it is a later version's keyword (see the module
/// documentation); `shown` receives (new name, the user's name) the first time.
#[inline]
pub fn rename_one(t: &mut Token, version: Version, shown: &mut Vec<(String, String)>) {
    // Most names fail on their length (the words are 5 to 10 bytes) or their first byte.
    let bytes = t.text.as_bytes();
    if !(5..=10).contains(&bytes.len())
        || !matches!(bytes[0], b'b' | b'c' | b'p' | b'r' | b's' | b'v' | b'w')
    {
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
