//! Stage 2: the GLSL preprocessor. `#version`, `#define` (object- and function-like, `##`),
//! `#undef`, `#if`/`#ifdef`/`#ifndef`/`#elif`/`#else`/`#endif`, `#error`, `#extension`,
//! `#pragma`, `#line`. Tokens a macro produces carry the span of the macro's use, so every
//! diagnostic points at text the user wrote.
//!
//! Why one file of some 1 300 lines: directives, macro expansion (with its hide sets and
//! budgets) and the `#if` evaluator share the `Pp` state; the last 150 lines are its tests.

use std::collections::{HashMap, VecDeque};
use std::rc::Rc;

use crate::consteval;
use crate::diag::{Diagnostic, FileId, Span};
use crate::lex::{lex, Kind, Text, Token};
use crate::version::{Profile, Stage, Version, DESKTOP_VERSIONS, ES_VERSIONS};

/// Limits that keep hostile input from exhausting time or memory.
pub const MAX_EXPANDED_TOKENS: usize = 1_000_000;
pub const MAX_CONDITIONAL_DEPTH: usize = 256;

#[derive(Clone, Debug)]
struct Macro {
    id: u32,
    params: Option<Vec<Text>>,
    body: Vec<Token>,
    span: Span,
}

/// What preprocessing leaves: the tokens and what the directives said.
#[derive(Clone, Debug)]
pub struct Preprocessed {
    pub tokens: Vec<Token>,
    pub version: Version,
    /// `#extension NAME : behavior`, in order.
    pub extensions: Vec<(String, String, Span)>,
    /// Each live `#line`: the file, the byte offset where the directive ends, and the number
    /// of the line after it.
    pub line_directives: Vec<(FileId, usize, i64)>,
}

/// Whether `extensions` (`#extension NAME : behavior`, in order: `Preprocessed::extensions`)
/// name `name` with any behaviour but `disable`.
pub(crate) fn enabled(extensions: &[(String, String, Span)], name: &str) -> bool {
    extensions
        .iter()
        .any(|(n, b, _)| n == name && b != "disable")
}

struct Cond {
    /// This group's tokens are kept.
    active: bool,
    /// Some group of this `#if` chain was already taken.
    taken: bool,
    /// The enclosing group is active.
    parent_active: bool,
    seen_else: bool,
    span: Span,
}

struct Pp<'a> {
    file: FileId,
    stage: Stage,
    version: Version,
    macros: HashMap<Text, Macro>,
    /// Bit `b` is set when some macro's name starts with byte `b`.
    first_bytes: u128,
    next_id: u32,
    expanded: usize,
    diags: &'a mut Vec<Diagnostic>,
    /// The hide sets tokens name by index ([`Token::hide`]): sorted macro ids without
    /// repeats, each distinct set once; the first is empty.
    hides: Vec<Vec<u32>>,
    /// Each hide set's index, so that a set made again is not stored again.
    hide_index: HashMap<Vec<u32>, u32>,
    /// Unions already made: (hide set, hide set) to their union.
    unions: HashMap<(u32, u32), u32>,
    /// Macro ids stored in `hides`, all sets together: bounded by [`MAX_HIDE_IDS`].
    hide_ids: usize,
    /// An expansion went over a budget: it was reported once, and nothing expands any more.
    exhausted: bool,
    /// The last `#line` of each file: from this (zero-based, logical) line on, `__LINE__`
    /// counts from that number.
    line_shifts: HashMap<FileId, (u32, i64)>,
}

/// The hide sets of one file hold at most this many macro ids together (with the token budget,
/// this bounds the memory an expansion takes whatever the macros: a chain of 1000 nested
/// function-like macros needs about half a million).
pub const MAX_HIDE_IDS: usize = 4_000_000;

/// Preprocesses one file. `defines` are `-D NAME[=VALUE]` from the command line.
pub fn preprocess(
    file: FileId,
    text: &str,
    stage: Stage,
    defines: &[(String, String)],
    diags: &mut Vec<Diagnostic>,
) -> Preprocessed {
    let no_includes = |_: &str, _: FileId| -> Result<(FileId, String), String> {
        Err("#include needs an include directory (-I DIR)".into())
    };
    preprocess_with(file, text, stage, defines, &no_includes, diags)
}

/// Whether `name` may be defined as a macro, by `#define` or by `-D` alike: an identifier that
/// neither begins with `GL_` nor contains `__` (GLSL reserves those, and the predefined
/// macros `GL_ES`, `__LINE__`, `__VERSION__` are among them). The error says why not.
pub fn check_macro_name(name: &str) -> Result<(), String> {
    let ident = name
        .bytes()
        .enumerate()
        .all(|(i, c)| c == b'_' || c.is_ascii_alphabetic() || (i > 0 && c.is_ascii_digit()));
    if name.is_empty() || !ident {
        return Err(format!("'{name}' is not a macro name"));
    }
    if name.starts_with("GL_") || name.contains("__") {
        return Err(format!(
            "macro names beginning with 'GL_' or containing '__' are reserved (found '{name}')"
        ));
    }
    Ok(())
}

/// How `#include "name"` in a file finds the included file: its id and text, or why not.
pub type IncludeResolver<'a> = dyn Fn(&str, FileId) -> Result<(FileId, String), String> + 'a;

/// Most files open inside one another.
pub const MAX_INCLUDE_DEPTH: u32 = 32;

/// Appends `more` to `out`, taking its allocation when `out` is empty.
fn append(out: &mut Vec<Token>, more: Vec<Token>) {
    if out.is_empty() {
        *out = more;
    } else {
        out.extend(more);
    }
}

/// A logical line: a range of one file's tokens, and how deep in `#include`s the file is.
struct Line {
    depth: u32,
    tokens: Rc<Vec<Token>>,
    range: std::ops::Range<usize>,
}

impl Line {
    fn tokens(&self) -> &[Token] {
        &self.tokens[self.range.clone()]
    }
}

/// Splits tokens into logical lines, sharing one allocation for all of them.
fn split_lines(tokens: Vec<Token>, depth: u32) -> VecDeque<Line> {
    let tokens = Rc::new(tokens);
    // At most one line a token, however many empty lines the file has.
    let lines_at_most = tokens.last().map_or(0, |t| t.line as usize + 1);
    let mut lines = VecDeque::with_capacity(lines_at_most.min(tokens.len()));
    let mut start = 0;
    for i in 1..=tokens.len() {
        if i == tokens.len() || tokens[i].line != tokens[start].line {
            lines.push_back(Line {
                depth,
                tokens: tokens.clone(),
                range: start..i,
            });
            start = i;
        }
    }
    lines
}

/// Preprocesses one file, `#include` resolved by `include` (GL_GOOGLE_include_directive
/// style: the included file's text in place of the directive).
pub fn preprocess_with(
    file: FileId,
    text: &str,
    stage: Stage,
    defines: &[(String, String)],
    include: &IncludeResolver<'_>,
    diags: &mut Vec<Diagnostic>,
) -> Preprocessed {
    let tokens = lex(file, text, diags);
    let count = tokens.len();
    let version_line = (tokens.first().is_some_and(|t| t.is("#"))
        && tokens.get(1).is_some_and(|t| t.is("version")))
    .then(|| {
        tokens
            .iter()
            .take_while(|t| t.line == tokens[0].line)
            .count()
    });
    // Most files have no directive but #version: their text goes to macro expansion in one
    // piece, without being split into lines and copied.
    let mut directives = 0;
    // The first bytes of the names the file uses: where no macro name starts with one of
    // them, no macro can expand.
    let mut name_bytes = 0u128;
    for t in &tokens {
        if t.is_ident() {
            name_bytes |= first_byte_bit(&t.text);
        } else if t.first && t.is("#") {
            directives += 1;
        }
    }
    let (mut lines, plain) = if directives == usize::from(version_line.is_some()) {
        (VecDeque::new(), Some(tokens))
    } else {
        (split_lines(tokens, 0), None)
    };
    let mut pp = Pp {
        file,
        stage,
        version: Version::default(),
        macros: HashMap::new(),
        first_bytes: 0,
        next_id: 0,
        expanded: 0,
        diags,
        hides: vec![Vec::new()],
        hide_index: HashMap::from([(Vec::new(), 0)]),
        unions: HashMap::new(),
        hide_ids: 0,
        exhausted: false,
        line_shifts: HashMap::new(),
    };
    if let (Some(toks), Some(n)) = (&plain, version_line) {
        pp.version = pp.parse_version(&toks[..n]);
    } else if let Some(line) = lines.front().map(Line::tokens) {
        if line[0].is("#") && line.get(1).is_some_and(|t| t.is("version")) {
            pp.version = pp.parse_version(line);
            lines.pop_front();
        }
    }
    // The predefined macros (`__VERSION__`, `GL_ES`, ...) start with `_` or `G`: a file
    // without directives that uses no such name cannot see them.
    if plain.is_none() || name_bytes & (first_byte_bit("_") | first_byte_bit("G")) != 0 {
        pp.predefine();
    }
    for (name, value) in defines {
        let mut d = Vec::new();
        let body = lex(file, value, &mut d);
        let body = body
            .into_iter()
            .map(|mut t| {
                t.span = Span::new(file, 0, 0);
                t
            })
            .collect();
        pp.define_builtin(Text::from(name.as_str()), body);
    }

    let mut out: Vec<Token> = Vec::new();
    if let Some(mut toks) = plain {
        toks.drain(..version_line.unwrap_or(0));
        out = if name_bytes & (pp.first_bytes | first_byte_bit("__LINE__")) == 0 {
            toks
        } else {
            pp.expand(toks)
        };
    }
    // Text between directives is expanded a chunk at a time; most files are one chunk.
    let mut chunk: Vec<Token> = Vec::with_capacity(if lines.is_empty() { 0 } else { count });
    let mut conds: Vec<Cond> = Vec::new();
    let mut extensions = Vec::new();
    let mut line_directives = Vec::new();
    while let Some(l) = lines.pop_front() {
        let depth = l.depth;
        let line = l.tokens();
        let active = conds.last().is_none_or(|c| c.active);
        if !(line[0].is("#") && line[0].first) {
            if active {
                chunk.extend(line.iter().cloned());
            }
            continue;
        }
        // A directive ends the text before it: expand that first (macros it defines apply after).
        if !chunk.is_empty() {
            let c = std::mem::take(&mut chunk);
            append(&mut out, pp.expand(c));
        }
        let hash = &line[0];
        let Some(name) = line.get(1) else { continue };
        let args = &line[2..];
        let dspan = hash.span.to(line[line.len() - 1].span);
        match &*name.text {
            "if" | "ifdef" | "ifndef" => {
                if conds.len() >= MAX_CONDITIONAL_DEPTH {
                    pp.diags.push(
                        Diagnostic::error("E0110", "conditional directives nested too deeply")
                            .at(dspan, format!("more than {MAX_CONDITIONAL_DEPTH} levels")),
                    );
                    continue;
                }
                let value = active && pp.condition(&name.text, args, dspan);
                conds.push(Cond {
                    active: value,
                    taken: value,
                    parent_active: active,
                    seen_else: false,
                    span: dspan,
                });
            }
            "elif" => {
                let Some(c) = conds.last() else {
                    pp.unmatched(name, dspan);
                    continue;
                };
                let (parent_active, taken, seen_else) = (c.parent_active, c.taken, c.seen_else);
                if seen_else {
                    pp.diags.push(
                        Diagnostic::error("E0111", "#elif after #else").at(dspan, "here"),
                    );
                }
                let value = parent_active && !taken && pp.condition("if", args, dspan);
                let c = conds.last_mut().expect("checked above");
                c.active = value;
                c.taken |= value;
            }
            "else" => {
                let Some(c) = conds.last_mut() else {
                    pp.unmatched(name, dspan);
                    continue;
                };
                if c.seen_else {
                    pp.diags.push(
                        Diagnostic::error("E0111", "#else after #else").at(dspan, "here"),
                    );
                }
                c.seen_else = true;
                c.active = c.parent_active && !c.taken;
                c.taken = true;
            }
            "endif" => {
                if conds.pop().is_none() {
                    pp.unmatched(name, dspan);
                }
            }
            _ if !active => {}
            "define" => pp.define(args, dspan),
            "undef" => {
                if let Some(n) = args.first().filter(|t| t.is_ident()) {
                    if n.text.starts_with("GL_") || n.text.starts_with("__") {
                        pp.diags.push(
                            Diagnostic::error(
                                "E0103",
                                format!("cannot undefine the predefined macro '{}'", n.text),
                            )
                            .at(n.span, "predefined"),
                        );
                    } else {
                        pp.macros.remove(&n.text);
                    }
                } else {
                    pp.diags.push(
                        Diagnostic::error("E0101", "#undef needs a macro name").at(dspan, "here"),
                    );
                }
            }
            "error" => {
                let msg: Vec<&str> = args.iter().map(|t| &*t.text).collect();
                pp.diags.push(
                    Diagnostic::error("E0120", format!("#error {}", msg.join(" ")))
                        .at(dspan, "#error directive"),
                );
            }
            "extension" => {
                let parts: Vec<&str> = args.iter().map(|t| &*t.text).collect();
                match parts.as_slice() {
                    [name, ":", behavior]
                        if matches!(*behavior, "require" | "enable" | "warn" | "disable") =>
                    {
                        extensions.push((name.to_string(), behavior.to_string(), dspan));
                    }
                    _ => pp.diags.push(
                        Diagnostic::error(
                            "E0121",
                            "malformed #extension: expected '#extension NAME : require|enable|warn|disable'",
                        )
                        .at(dspan, "here"),
                    ),
                }
            }
            "pragma" => {}
            "line" => {
                let last = &line[line.len() - 1];
                if let Some(number) = pp.line_directive(args, dspan) {
                    pp.line_shifts.insert(hash.span.file, (last.line + 1, number));
                    line_directives.push((hash.span.file, dspan.end as usize, number));
                }
            }
            "version" => pp.diags.push(
                Diagnostic::error(
                    "E0104",
                    "#version must occur before anything else in the file except comments and white space",
                )
                .at(dspan, "too late"),
            ),
            "include" => {
                let Some(h) = args.first().filter(|t| t.kind == Kind::HeaderName) else {
                    pp.diags.push(
                        Diagnostic::error("E0122", "#include needs a file name in quotes")
                            .at(dspan, "expected #include \"file\""),
                    );
                    continue;
                };
                if depth >= MAX_INCLUDE_DEPTH {
                    pp.diags.push(
                        Diagnostic::error("E0123", format!("#include nested more than {MAX_INCLUDE_DEPTH} deep (does a file include itself?)"))
                            .at(dspan, "too deep"),
                    );
                    continue;
                }
                let name = h.text.trim_matches('"');
                match include(name, h.span.file) {
                    Ok((id, text)) => {
                        let toks = lex(id, &text, pp.diags);
                        for l in split_lines(toks, depth + 1).into_iter().rev() {
                            lines.push_front(l);
                        }
                    }
                    Err(why) => pp.diags.push(
                        Diagnostic::error("E0122", format!("cannot include \"{name}\": {why}"))
                            .at(h.span, "this file"),
                    ),
                }
            }
            other => pp.diags.push(
                Diagnostic::error("E0100", format!("unknown preprocessor directive '#{other}'"))
                    .at(name.span, "unknown directive"),
            ),
        }
    }
    if !chunk.is_empty() {
        append(&mut out, pp.expand(chunk));
    }
    // A line continuation (a backslash at the end of a line) is GLSL 4.20's and ES 3.00's,
    // and GL_ARB_shading_language_420pack's (glslang refuses it elsewhere; in a comment it
    // ends the comment there). glint joins the lines in every version: a warning says that a
    // driver may not.
    if !pp.version.at_least(420, 300) && !enabled(&extensions, "GL_ARB_shading_language_420pack") {
        let bytes = text.as_bytes();
        let at = (0..bytes.len()).find(|&i| {
            bytes[i] == b'\\'
                && (bytes.get(i + 1) == Some(&b'\n')
                    || (bytes.get(i + 1) == Some(&b'\r') && bytes.get(i + 2) == Some(&b'\n')))
        });
        if let Some(i) = at {
            pp.diags.push(
                Diagnostic::warning(
                    "W0101",
                    format!(
                        "a line continuation needs GLSL 4.20 or ES 3.00; this file is {}",
                        pp.version
                    ),
                )
                .at(Span::new(file, i, i + 1), "the line goes on after this backslash")
                .note("glslang and some drivers refuse it here (in a comment, they end the comment at the line's end): join the lines, or add '#extension GL_ARB_shading_language_420pack : require'"),
            );
        }
    }
    let eof = Span::new(file, text.len(), text.len());
    for c in conds {
        pp.diags.push(
            Diagnostic::error("E0112", "unexpected end of file: missing #endif")
                .at(eof, "the file ends here")
                .also(c.span, "this conditional needs an #endif"),
        );
    }
    Preprocessed {
        tokens: out,
        version: pp.version,
        extensions,
        line_directives,
    }
}

impl Pp<'_> {
    fn parse_version(&mut self, line: &[Token]) -> Version {
        let span = line[0].span.to(line[line.len() - 1].span);
        let mut v = Version {
            span: Some(span),
            ..Version::default()
        };
        let Some(num) = line.get(2) else {
            self.diags.push(
                Diagnostic::error("E0105", "#version needs a version number").at(span, "here"),
            );
            return v;
        };
        let number: Option<u32> = num.text.parse().ok();
        let profile = line.get(3).map(|t| &*t.text);
        let Some(number) = number else {
            self.diags.push(
                Diagnostic::error("E0105", format!("invalid version number '{}'", num.text))
                    .at(num.span, "expected a number such as 150 or 300"),
            );
            return v;
        };
        v.number = number;
        v.profile = match profile {
            Some("es") => Profile::Es,
            Some("core") => Profile::Core,
            Some("compatibility") => Profile::Compatibility,
            None if number == 100 => Profile::Es,
            None if number >= 150 => Profile::Core,
            None => Profile::Compatibility,
            Some(other) => {
                self.diags.push(
                    Diagnostic::error("E0106", format!("unknown profile '{other}'"))
                        .at(line[3].span, "expected core, compatibility or es"),
                );
                Profile::Core
            }
        };
        if line.len() > 4 {
            self.diags.push(
                Diagnostic::error("E0106", "unexpected text after #version")
                    .at(line[4].span, "here"),
            );
        }
        let known = if v.profile == Profile::Es {
            ES_VERSIONS
        } else {
            DESKTOP_VERSIONS
        };
        if !known.contains(&number) {
            self.diags.push(
                Diagnostic::error("E0105", format!("unsupported GLSL version {number}"))
                    .at(num.span, "not a GLSL version")
                    .note("glint accepts GLSL 110, 120, 130, 140, 150, 330, 400-460 and GLSL ES 100, 300, 310, 320"),
            );
        } else if v.profile == Profile::Es && !ES_VERSIONS.contains(&number) {
            self.diags.push(
                Diagnostic::error("E0105", format!("there is no GLSL ES version {number}"))
                    .at(num.span, "here"),
            );
        } else if number == 100 && profile.is_some_and(|p| p != "es") {
            self.diags.push(
                Diagnostic::error("E0106", "GLSL ES 100 takes no profile").at(line[3].span, "here"),
            );
        } else if number < 150 && matches!(profile, Some("core" | "compatibility")) {
            self.diags.push(
                Diagnostic::error(
                    "E0106",
                    format!(
                        "versions before 150 do not take a profile (found '{}')",
                        profile.unwrap_or("")
                    ),
                )
                .at(line[3].span, "here"),
            );
        }
        v
    }

    fn predefine(&mut self) {
        let v = self.version;
        let mut ints: Vec<(&str, u32)> = vec![("__VERSION__", v.number), ("__FILE__", 0)];
        if v.is_es() {
            ints.push(("GL_ES", 1));
            if self.stage == Stage::Fragment {
                ints.push(("GL_FRAGMENT_PRECISION_HIGH", 1));
            }
        } else {
            ints.push(("GL_core_profile", 1));
            if v.profile == Profile::Compatibility && v.number >= 150 {
                ints.push(("GL_compatibility_profile", 1));
            }
        }
        ints.extend(crate::extensions::predefined(v.is_es()).map(|e| (e, 1)));
        debug_assert!(ints.iter().all(|(n, _)| n.starts_with(['_', 'G'])));
        // The names and values share one allocation.
        let mut text = String::new();
        let mut ranges = Vec::with_capacity(ints.len());
        for (name, value) in &ints {
            let start = text.len();
            text.push_str(name);
            let middle = text.len();
            crate::types::push_u32(&mut text, *value);
            ranges.push((start, middle, text.len()));
        }
        let text: Rc<str> = Rc::from(text);
        for (start, middle, end) in ranges {
            let tok = Token {
                kind: Kind::Int,
                text: Text::slice(&text, middle, end),
                span: Span::new(self.file, 0, 0),
                line: 0,
                first: false,
                space: false,
                hide: 0,
            };
            self.define_builtin(Text::slice(&text, start, middle), vec![tok]);
        }
    }

    fn define_builtin(&mut self, name: Text, body: Vec<Token>) {
        let id = self.next_id;
        self.next_id += 1;
        self.first_bytes |= first_byte_bit(&name);
        self.macros.insert(
            name,
            Macro {
                id,
                params: None,
                body,
                span: Span::new(self.file, 0, 0),
            },
        );
    }

    fn unmatched(&mut self, name: &Token, span: Span) {
        self.diags.push(
            Diagnostic::error("E0113", format!("#{} without #if", name.text))
                .at(span, "nothing to match"),
        );
    }

    fn define(&mut self, args: &[Token], span: Span) {
        let Some(name) = args.first().filter(|t| t.is_ident()) else {
            self.diags
                .push(Diagnostic::error("E0101", "#define needs a macro name").at(span, "here"));
            return;
        };
        if let Err(why) = check_macro_name(&name.text) {
            self.diags
                .push(Diagnostic::error("E0102", why).at(name.span, "reserved name"));
            return;
        }
        let mut rest = &args[1..];
        let mut params = None;
        if let Some(open) = rest.first().filter(|t| t.is("(") && !t.space) {
            let mut ps = Vec::new();
            let mut i = 1;
            let mut ok = false;
            while i < rest.len() {
                let t = &rest[i];
                if t.is(")") && (ps.is_empty() || !rest[i - 1].is(",")) {
                    ok = true;
                    break;
                }
                if t.is_ident() && (i == 1 || rest[i - 1].is(",")) {
                    ps.push(t.text.clone());
                } else if !(t.is(",") && rest[i - 1].is_ident()) {
                    break;
                }
                i += 1;
            }
            if !ok {
                self.diags.push(
                    Diagnostic::error("E0101", "malformed macro parameter list")
                        .at(open.span, "parameters start here"),
                );
                return;
            }
            rest = &rest[i + 1..];
            params = Some(ps);
        }
        let body: Vec<Token> = rest.to_vec();
        if let Some(old) = self.macros.get(&name.text) {
            let same = old.params == params
                && old.body.len() == body.len()
                && old.body.iter().zip(&body).all(|(a, b)| a.text == b.text);
            if !same {
                self.diags.push(
                    Diagnostic::error(
                        "E0107",
                        format!("macro '{}' redefined with a different body", name.text),
                    )
                    .at(name.span, "redefined here")
                    .also(old.span, "first defined here"),
                );
            }
            return;
        }
        let id = self.next_id;
        self.next_id += 1;
        self.first_bytes |= first_byte_bit(&name.text);
        self.macros.insert(
            name.text.clone(),
            Macro {
                id,
                params,
                body,
                span: name.span,
            },
        );
    }

    /// `#line LINE [SOURCE]`, each a constant integer expression after macro expansion (a
    /// name that is no macro is 0, as in `#if`): the number of the line after it, as glslang
    /// counts (GLSL 330 and later, and GLSL ES: `LINE`; earlier desktop versions: `LINE + 1`).
    /// The source-string number (or, as GL_GOOGLE_cpp_style_line_directive allows, a file name
    /// in quotes) is checked and otherwise unused: diagnostics name files.
    fn line_directive(&mut self, args: &[Token], span: Span) -> Option<i64> {
        let toks = self.expand(args.to_vec());
        let es = self.version.is_es();
        let name = |t: &Token| {
            if es {
                Err(format!(
                    "undefined macro '{}' in #line (not allowed in GLSL ES)",
                    t.text
                ))
            } else {
                Ok(0)
            }
        };
        let line = consteval::eval_prefix(&toks, "#line", name).and_then(|(line, used)| {
            // GL_GOOGLE_cpp_style_line_directive: a file name in quotes for the source.
            let quoted = toks.get(used).is_some_and(|t| t.text.starts_with('"'))
                && toks.last().is_some_and(|t| t.text.ends_with('"'));
            if used < toks.len() && !quoted {
                consteval::eval(&toks[used..], "#line", name).map_err(|mut e| {
                    e.at += used;
                    e
                })?;
            }
            Ok(line)
        });
        match line {
            Ok(line) => {
                let legacy = !es && self.version.number < 330;
                Some(line.saturating_add(i64::from(legacy)))
            }
            Err(e) => {
                let at = toks.get(e.at).map_or(span, |t| t.span);
                self.diags.push(
                    Diagnostic::error("E0124", format!("malformed #line: {}", e.message))
                        .at(at, "here")
                        .note("write '#line LINE' or '#line LINE SOURCE', each an integer"),
                );
                None
            }
        }
    }

    fn condition(&mut self, directive: &str, args: &[Token], span: Span) -> bool {
        match directive {
            "ifdef" | "ifndef" => {
                let Some(n) = args.first().filter(|t| t.is_ident()) else {
                    self.diags.push(
                        Diagnostic::error("E0101", format!("#{directive} needs a macro name"))
                            .at(span, "here"),
                    );
                    return false;
                };
                self.macros.contains_key(&n.text) == (directive == "ifdef")
            }
            _ => {
                if args.is_empty() {
                    self.diags.push(
                        Diagnostic::error("E0114", "#if needs an expression").at(span, "here"),
                    );
                    return false;
                }
                // `defined X` and `defined(X)` are resolved before macro expansion.
                let mut toks = Vec::new();
                let mut i = 0;
                while i < args.len() {
                    let t = &args[i];
                    if t.is("defined") {
                        let (name, skip) = match (args.get(i + 1), args.get(i + 2), args.get(i + 3))
                        {
                            (Some(o), Some(n), Some(c)) if o.is("(") && c.is(")") => (Some(n), 4),
                            (Some(n), _, _) if n.is_ident() => (Some(n), 2),
                            _ => (None, 1),
                        };
                        let Some(name) = name else {
                            self.diags.push(
                                Diagnostic::error("E0114", "'defined' needs a macro name")
                                    .at(t.span, "here"),
                            );
                            return false;
                        };
                        let mut one = t.clone();
                        one.kind = Kind::Int;
                        one.text = Text::from(if self.macros.contains_key(&name.text) {
                            "1"
                        } else {
                            "0"
                        });
                        toks.push(one);
                        i += skip;
                    } else {
                        toks.push(t.clone());
                        i += 1;
                    }
                }
                let toks = self.expand(toks);
                let es = self.version.is_es();
                let v = consteval::eval(&toks, "#if expression", |t| {
                    if es {
                        Err(format!(
                            "undefined macro '{}' in #if expression (not allowed in GLSL ES)",
                            t.text
                        ))
                    } else {
                        // An identifier that is not a macro evaluates to 0, as in C.
                        Ok(0)
                    }
                });
                let v = match v {
                    Ok(v) => v,
                    Err(e) => {
                        let s = toks.get(e.at).or(toks.last()).map_or(span, |t| t.span);
                        self.diags.push(
                            Diagnostic::error("E0114", e.message).at(s, "in this #if expression"),
                        );
                        return false;
                    }
                };
                v != 0
            }
        }
    }

    /// Expands every macro in `input`, rescanning results (Prosser's algorithm, with hide sets
    /// taken from the macro's name).
    /// The macro `tok` names, if it may expand here: most names fail on their first byte,
    /// before the lookup; a macro in the token's hide set does not expand again.
    fn active_macro(&self, tok: &Token) -> Option<&Macro> {
        let first = *tok.text.as_bytes().first()?;
        if !tok.is_ident() || first >= 128 || self.first_bytes & (1u128 << first) == 0 {
            return None;
        }
        self.macros
            .get(&tok.text)
            .filter(|m| self.hides[tok.hide as usize].binary_search(&m.id).is_err())
    }

    fn expand(&mut self, input: Vec<Token>) -> Vec<Token> {
        if self.exhausted {
            return Vec::new();
        }
        // Most text uses no macro: then it is its own expansion, and is not copied.
        if !input
            .iter()
            .any(|t| t.is("__LINE__") || self.active_macro(t).is_some())
        {
            return input;
        }
        let mut input: VecDeque<Token> = input.into();
        let mut out = Vec::with_capacity(input.len());
        while let Some(tok) = input.pop_front() {
            if tok.is("__LINE__") {
                let mut t = tok.clone();
                t.kind = Kind::Int;
                let n = match self.line_shifts.get(&tok.span.file) {
                    Some(&(from, number)) if tok.line >= from => {
                        number + i64::from(tok.line - from)
                    }
                    _ => i64::from(tok.line) + 1,
                };
                t.text = Text::from(n.max(0).to_string());
                out.push(t);
                continue;
            }
            let Some(m) = self.active_macro(&tok) else {
                out.push(tok);
                continue;
            };
            let m = m.clone();
            let mut span = tok.span;
            let hide = self.hide_union(tok.hide, &[m.id]);
            let body = match &m.params {
                None => paste(&m.body, self.file, self.diags),
                Some(params) => {
                    if !input.front().is_some_and(|t| t.is("(")) {
                        out.push(tok);
                        continue;
                    }
                    let Some((args, close)) = collect_args(&mut input) else {
                        self.diags.push(
                            Diagnostic::error(
                                "E0108",
                                format!("unterminated call of macro '{}'", tok.text),
                            )
                            .at(tok.span, "arguments start here"),
                        );
                        return out;
                    };
                    span = span.to(close);
                    let args = if params.is_empty() && args.len() == 1 && args[0].is_empty() {
                        Vec::new()
                    } else {
                        args
                    };
                    if args.len() != params.len() {
                        self.diags.push(
                            Diagnostic::error(
                                "E0109",
                                format!(
                                    "macro '{}' takes {} argument(s) but {} were given",
                                    tok.text,
                                    params.len(),
                                    args.len()
                                ),
                            )
                            .at(span, "this call")
                            .also(m.span, "defined here"),
                        );
                        continue;
                    }
                    // Each argument is expanded on its own first: its tokens count against the
                    // budget, so nested calls (P(P(P(...)))) cannot copy without bound.
                    self.expanded += args.iter().map(Vec::len).sum::<usize>();
                    if self.over_budget(&tok) {
                        return out;
                    }
                    let expanded: Vec<Vec<Token>> =
                        args.iter().map(|a| self.expand(a.clone())).collect();
                    let mut body = Vec::new();
                    for (k, b) in m.body.iter().enumerate() {
                        let pasting = m.body.get(k + 1).is_some_and(|t| t.is("##"))
                            || (k > 0 && m.body[k - 1].is("##"));
                        match params.iter().position(|p| *p == b.text) {
                            Some(p) if pasting => body.extend(args[p].iter().cloned()),
                            Some(p) => body.extend(expanded[p].iter().cloned()),
                            None => body.push(b.clone()),
                        }
                    }
                    paste(&body, self.file, self.diags)
                }
            };
            self.expanded += body.len();
            if self.over_budget(&tok) {
                return out;
            }
            let hide_set = self.hides[hide as usize].clone();
            for (k, mut t) in body.into_iter().enumerate().rev() {
                t.span = span;
                t.line = tok.line;
                t.first = k == 0 && tok.first;
                t.space = if k == 0 { tok.space } else { t.space };
                t.hide = self.hide_union(t.hide, &hide_set);
                input.push_front(t);
            }
            if self.hide_ids > MAX_HIDE_IDS && !self.exhausted {
                self.exhausted = true;
                self.diags.push(
                    Diagnostic::error("E0115", "macro expansion is too large").at(
                        tok.span,
                        format!("expanding this nests macros too deeply (over {MAX_HIDE_IDS} macro ids in hide sets)"),
                    ),
                );
                return out;
            }
        }
        out
    }

    /// Whether the expansion has produced more tokens than [`MAX_EXPANDED_TOKENS`] (said once,
    /// at `tok`).
    fn over_budget(&mut self, tok: &Token) -> bool {
        if self.exhausted {
            return true;
        }
        if self.expanded <= MAX_EXPANDED_TOKENS {
            return false;
        }
        self.exhausted = true;
        self.diags.push(
            Diagnostic::error("E0115", "macro expansion is too large").at(
                tok.span,
                format!("expanding this exceeds {MAX_EXPANDED_TOKENS} tokens"),
            ),
        );
        true
    }

    /// The index of the hide set `hides[a]` with the (sorted, distinct) ids `more` added:
    /// made once per pair of sets, stored once per distinct set.
    fn hide_union(&mut self, a: u32, more: &[u32]) -> u32 {
        if more.is_empty() {
            return a;
        }
        let b = self.intern_hide(more.to_vec());
        if a == 0 || a == b {
            return b;
        }
        if let Some(&u) = self.unions.get(&(a, b)) {
            return u;
        }
        let (x, y) = (&self.hides[a as usize], &self.hides[b as usize]);
        let mut merged = Vec::with_capacity(x.len() + y.len());
        let (mut i, mut j) = (0, 0);
        while i < x.len() && j < y.len() {
            match x[i].cmp(&y[j]) {
                std::cmp::Ordering::Less => {
                    merged.push(x[i]);
                    i += 1;
                }
                std::cmp::Ordering::Greater => {
                    merged.push(y[j]);
                    j += 1;
                }
                std::cmp::Ordering::Equal => {
                    merged.push(x[i]);
                    i += 1;
                    j += 1;
                }
            }
        }
        merged.extend_from_slice(&x[i..]);
        merged.extend_from_slice(&y[j..]);
        let u = self.intern_hide(merged);
        self.unions.insert((a, b), u);
        u
    }

    /// The index of the hide set `set` (sorted, distinct), stored when new.
    fn intern_hide(&mut self, set: Vec<u32>) -> u32 {
        if let Some(&u) = self.hide_index.get(&set) {
            return u;
        }
        let u = self.hides.len() as u32;
        self.hide_ids += set.len();
        self.hides.push(set.clone());
        self.hide_index.insert(set, u);
        u
    }
}

fn first_byte_bit(name: &str) -> u128 {
    match name.as_bytes().first() {
        Some(&b) if b < 128 => 1u128 << b,
        _ => 0,
    }
}

/// Splits `( a, (b, c) )` at its top-level commas; returns the arguments and the `)` span.
fn collect_args(input: &mut VecDeque<Token>) -> Option<(Vec<Vec<Token>>, Span)> {
    input.pop_front(); // `(`
    let mut args = vec![Vec::new()];
    let mut depth = 0usize;
    while let Some(t) = input.pop_front() {
        if t.is("(") {
            depth += 1;
        } else if t.is(")") {
            if depth == 0 {
                return Some((args, t.span));
            }
            depth -= 1;
        } else if t.is(",") && depth == 0 {
            args.push(Vec::new());
            continue;
        }
        args.last_mut().expect("never empty").push(t);
    }
    None
}

/// Applies `##` token pasting.
fn paste(body: &[Token], file: FileId, diags: &mut Vec<Diagnostic>) -> Vec<Token> {
    if !body.iter().any(|t| t.is("##")) {
        return body.to_vec();
    }
    let mut out: Vec<Token> = Vec::new();
    let mut i = 0;
    while i < body.len() {
        if body[i].is("##") && !out.is_empty() && i + 1 < body.len() {
            let left = out.pop().expect("checked");
            let text = format!("{}{}", left.text, body[i + 1].text);
            let mut d = Vec::new();
            let toks = lex(file, &text, &mut d);
            if toks.len() == 1 && d.is_empty() {
                let mut t = left.clone();
                t.kind = toks[0].kind;
                t.text = Text::from(text);
                out.push(t);
            } else {
                diags.push(
                    Diagnostic::error(
                        "E0116",
                        format!(
                            "pasting '{}' and '{}' does not give a valid token",
                            left.text,
                            body[i + 1].text
                        ),
                    )
                    .at(body[i].span, "here"),
                );
                out.push(left);
                out.push(body[i + 1].clone());
            }
            i += 2;
        } else {
            out.push(body[i].clone());
            i += 1;
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pp(src: &str, defines: &[(&str, &str)]) -> (String, Vec<Diagnostic>) {
        let mut d = Vec::new();
        let defines: Vec<_> = defines
            .iter()
            .map(|(a, b)| (a.to_string(), b.to_string()))
            .collect();
        let p = preprocess(FileId(0), src, Stage::Vertex, &defines, &mut d);
        let text: Vec<&str> = p.tokens.iter().map(|t| &*t.text).collect();
        (text.join(" "), d)
    }

    #[test]
    fn line_renumbers_line_macro() {
        let (t, d) = pp(
            "#version 330\n#line 40\nint a = __LINE__;\nint b = __LINE__;",
            &[],
        );
        assert!(d.is_empty(), "{d:?}");
        assert_eq!(t, "int a = 40 ; int b = 41 ;");
        // Before GLSL 330 the line after `#line N` is N + 1.
        let (t, _) = pp("#version 110\n#line 40\nint a = __LINE__;", &[]);
        assert_eq!(t, "int a = 41 ;");
    }

    #[test]
    fn object_and_function_macros() {
        let (t, d) = pp(
            "#define N 4\n#define SQ(x) ((x)*(x))\nfloat a[N]; float b = SQ(N+1);",
            &[],
        );
        assert!(d.is_empty(), "{d:?}");
        assert_eq!(t, "float a [ 4 ] ; float b = ( ( 4 + 1 ) * ( 4 + 1 ) ) ;");
    }

    #[test]
    fn a_file_without_directives_still_expands_predefined_and_command_line_macros() {
        let src = "#version 150\nfloat v = float(__VERSION__) * SCALE;\nint l = __LINE__ + GL_core_profile;";
        let (t, d) = pp(src, &[("SCALE", "2.0")]);
        assert!(d.is_empty(), "{d:?}");
        assert_eq!(t, "float v = float ( 150 ) * 2.0 ; int l = 3 + 1 ;");
        // And one whose names no macro can start leaves its tokens as they are.
        let (t, _) = pp("#version 150\nfloat x = y;", &[]);
        assert_eq!(t, "float x = y ;");
    }

    #[test]
    fn if_with_a_macro_call_left_open_is_an_error_not_a_panic() {
        // Found by fuzzing: the expansion leaves no tokens for the #if expression.
        let (_, d) = pp("#define SQ(x) ((x)*(x))\n#if SQ(\nx) > 1\n#endif\n", &[]);
        let codes: Vec<&str> = d.iter().map(|d| d.code).collect();
        assert_eq!(codes, ["E0108", "E0114"], "{d:?}");
    }

    #[test]
    fn conditionals_drop_disabled_text() {
        let src = "#version 150\n#ifdef SPOT\nuniform float cutoff;\n#elif defined(DIR) && __VERSION__ >= 150\nuniform vec4 dir;\n#else\nuniform vec4 pos;\n#endif\n";
        assert_eq!(pp(src, &[]).0, "uniform vec4 pos ;");
        assert_eq!(pp(src, &[("SPOT", "1")]).0, "uniform float cutoff ;");
        assert_eq!(pp(src, &[("DIR", "")]).0, "uniform vec4 dir ;");
    }

    #[test]
    fn self_reference_does_not_loop() {
        let (t, d) = pp("#define A A + B\n#define B A\nA", &[]);
        assert!(d.is_empty());
        assert_eq!(t, "A + A");
    }

    #[test]
    fn macro_tokens_point_at_the_use() {
        let mut d = Vec::new();
        let src = "#define N 4\nfloat a[N];";
        let p = preprocess(FileId(0), src, Stage::Vertex, &[], &mut d);
        let four = p.tokens.iter().find(|t| t.is("4")).expect("expanded");
        assert_eq!(&src[four.span.start as usize..four.span.end as usize], "N");
    }

    #[test]
    fn version_and_profile() {
        let mut d = Vec::new();
        let p = preprocess(FileId(0), "#version 300 es\n", Stage::Fragment, &[], &mut d);
        assert_eq!((p.version.number, p.version.profile), (300, Profile::Es));
        let p = preprocess(FileId(0), "void main(){}", Stage::Fragment, &[], &mut d);
        assert_eq!(
            (p.version.number, p.version.profile),
            (110, Profile::Compatibility)
        );
        assert!(d.is_empty());
    }

    #[test]
    fn errors_are_located() {
        let (_, d) = pp("#if 1/0\n#endif\n#foo\n#if 1\n", &[]);
        let msgs: Vec<_> = d.iter().map(|d| d.message.as_str()).collect();
        assert_eq!(
            msgs,
            [
                "division by zero in #if expression",
                "unknown preprocessor directive '#foo'",
                "unexpected end of file: missing #endif"
            ]
        );
    }

    #[test]
    fn exponential_macros_hit_the_limit() {
        let mut src = String::from("#define A0 x x\n");
        for i in 1..40 {
            src.push_str(&format!("#define A{i} A{} A{}\n", i - 1, i - 1));
        }
        src.push_str("A39");
        let (_, d) = pp(&src, &[]);
        assert_eq!(d.len(), 1);
        assert_eq!(d[0].message, "macro expansion is too large");
    }

    /// 2000 nested function-like macros (F1(x) is F0(x), ...): each hide set is stored once
    /// and without repeats, so this takes a few MB (it took gigabytes, growing with the cube
    /// of the depth).
    #[test]
    fn deep_macro_chains_expand_in_bounded_memory() {
        let mut src = String::from("#define F0(x) x\n");
        for i in 1..2000 {
            src.push_str(&format!("#define F{i}(x) F{}(x)\n", i - 1));
        }
        src.push_str("F1999(1.0) F1999(2.0)");
        let (text, d) = pp(&src, &[]);
        assert!(d.is_empty(), "{d:?}");
        assert_eq!(text, "1.0 2.0");
    }

    /// P(P(P(...))) 10 000 deep copies each argument once per level: the copies count against
    /// the token budget, so it stops with one error, early.
    #[test]
    fn deeply_nested_calls_stop_at_the_budget_with_one_error() {
        let n = 10_000;
        let src = format!("#define P(x) (x)\n{}1.0{}", "P(".repeat(n), ")".repeat(n));
        let (_, d) = pp(&src, &[]);
        assert_eq!(d.len(), 1, "{d:?}");
        assert_eq!(d[0].code, "E0115");
    }

    /// A line continuation is GLSL 4.20's, ES 3.00's and GL_ARB_shading_language_420pack's
    /// (glslang refuses it elsewhere): the lines are joined, with warning W0101 at the first.
    #[test]
    fn line_continuation_before_420_is_a_warning() {
        let warned = |src: &str| {
            let mut d = Vec::new();
            let p = preprocess(FileId(0), src, Stage::Fragment, &[], &mut d);
            assert!(
                p.tokens.iter().any(|t| t.is("vec4")),
                "{src}: the lines are joined"
            );
            d.iter()
                .filter(|d| d.code == "W0101")
                .map(|d| d.primary_span().map(|s| s.start))
                .collect::<Vec<_>>()
        };
        let body = "#define TINT(c) \\\n    vec4(c)\n#define TWO \\\n 2\nvec4 y = TINT(TWO);\n";
        assert_eq!(warned(&format!("#version 330\n{body}")), vec![Some(29)]);
        assert_eq!(warned(&format!("#version 100\n{body}")), vec![Some(29)]);
        assert_eq!(
            warned(&format!("#version 110\n// a note \\\n{body}")),
            vec![Some(23)]
        );
        assert!(warned(&format!("#version 420\n{body}")).is_empty());
        assert!(warned(&format!("#version 300 es\n{body}")).is_empty());
        let pack = "#extension GL_ARB_shading_language_420pack : enable\n";
        assert!(warned(&format!("#version 330\n{pack}{body}")).is_empty());
    }
}
