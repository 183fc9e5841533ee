//! The rewriter's edit buffer: per-token replacements, text after a token, and wrappers
//! around a token range (the longest outermost).

/// Per-token rewrites: replacement text (empty deletes) and text appended after.
pub(super) struct Edits {
    /// Per token: 1 + the index of its entry in `edits`, 0 for a token left as it is (most
    /// tokens; a zeroed vector costs next to nothing).
    slot: Vec<u32>,
    edits: Vec<TokenEdit>,
}

#[derive(Default)]
pub(super) struct TokenEdit {
    pub(super) replace: Option<String>,
    pub(super) append: Option<String>,
    /// Wrappers opened before the token, each with the token it closes after.
    pub(super) prepend: Vec<(usize, String)>,
}

impl Edits {
    pub(super) fn new(n: usize) -> Self {
        Edits {
            slot: vec![0; n],
            edits: Vec::new(),
        }
    }

    pub(super) fn at(&mut self, i: usize) -> &mut TokenEdit {
        if self.slot[i] == 0 {
            self.edits.push(TokenEdit::default());
            self.slot[i] = self.edits.len() as u32;
        }
        &mut self.edits[self.slot[i] as usize - 1]
    }

    pub(super) fn get(&self, i: usize) -> Option<&TokenEdit> {
        match self.slot[i] {
            0 => None,
            k => Some(&self.edits[k as usize - 1]),
        }
    }

    /// Wraps tokens `i..=end`: `open` before `i`, `close` after `end`. Of the wrappers opened
    /// at one token the one reaching furthest is outermost (the first, among equals).
    pub(super) fn wrap(&mut self, i: usize, end: usize, open: &str, close: &str) {
        self.at(i).prepend.push((end, open.to_string()));
        self.after(end, close);
    }

    pub(super) fn set(&mut self, i: usize, text: impl Into<String>) {
        self.at(i).replace = Some(text.into());
    }

    pub(super) fn after(&mut self, i: usize, text: &str) {
        self.at(i)
            .append
            .get_or_insert_with(String::new)
            .push_str(text);
    }
}
