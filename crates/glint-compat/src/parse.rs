//! Stage 3: splits preprocessed tokens into external declarations and parses the global ones
//! (qualifiers, types, declarators, interface blocks, function signatures). Function bodies stay
//! token ranges: lowering rewrites names in them, naga parses them.

use std::ops::Range;

use crate::diag::{Diagnostic, Span};
use crate::lex::{Text, Token};

/// Deepest bracket nesting accepted; beyond this the input is rejected before naga sees it.
pub const MAX_NESTING: usize = 512;

/// Most tokens in one declaration or function. naga's GLSL front end takes time quadratic in a
/// function's length (its typifier) and recurses over long operator chains; past this it would
/// take seconds or overflow the stack.
pub const MAX_ITEM_TOKENS: usize = 100_000;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Storage {
    Const,
    Uniform,
    In,
    Out,
    InOut,
    Attribute,
    Varying,
    Buffer,
    Shared,
}

#[derive(Clone, Debug, Default)]
pub struct Qualifiers {
    /// `layout(...)` qualifiers: name, optional value tokens, the name's token index.
    pub layout: Vec<(Text, Option<Range<usize>>, usize)>,
    /// Token range of every `layout(...)` (to drop or rewrite).
    pub layout_ranges: Vec<Range<usize>>,
    pub storage: Option<(Storage, usize)>,
    /// `flat`, `smooth`, `noperspective` and its token.
    pub interpolation: Option<(Text, usize)>,
    /// `highp`, `mediump`, `lowp` tokens.
    pub precision: Vec<usize>,
    /// Every other qualifier token (`centroid`, `invariant`, memory qualifiers, ...).
    pub other: Vec<usize>,
    /// The `in` of a `const in` parameter (GLSL 4.60, 6.1.1): it says nothing `const` does
    /// not, and naga takes `const` alone.
    pub redundant_in: Option<usize>,
    pub range: Range<usize>,
}

impl Qualifiers {
    pub fn storage(&self) -> Option<Storage> {
        self.storage.map(|s| s.0)
    }

    pub fn layout_value(&self, key: &str) -> Option<&Range<usize>> {
        self.layout
            .iter()
            .find(|l| &*l.0 == key)
            .and_then(|l| l.1.as_ref())
    }
}

/// `[N]` after a type or a name; `size` is empty for `[]`.
#[derive(Clone, Debug)]
pub struct ArrayDim {
    pub size: Range<usize>,
    pub range: Range<usize>,
}

#[derive(Clone, Debug)]
pub struct TypeSpec {
    pub name: Text,
    pub name_tok: usize,
    pub array: Vec<ArrayDim>,
    /// A `struct` defined in place (`uniform struct S { ... } s;`).
    pub def: Option<Box<StructDef>>,
    pub range: Range<usize>,
}

#[derive(Clone, Debug)]
pub struct Declarator {
    pub name: Text,
    pub name_tok: usize,
    pub array: Vec<ArrayDim>,
    /// The initializer's tokens after `=`.
    pub init: Option<Range<usize>>,
    pub range: Range<usize>,
}

/// `quals type a, b[2] = ...;` at global scope, or a member of a struct or block.
#[derive(Clone, Debug)]
pub struct VarDecl {
    pub quals: Qualifiers,
    pub ty: TypeSpec,
    pub decls: Vec<Declarator>,
    pub range: Range<usize>,
}

/// Global integer constants by name: what array sizes, layout values and constant indices
/// may name.
pub type IntConsts = std::collections::HashMap<Text, i64>;

impl VarDecl {
    /// Adds to `consts` the integer constants this declaration declares: each declarator of a
    /// `const int` or `const uint` that is not an array, with an initializer that evaluates
    /// with the constants before it (`const int N = 4, M = N * 2;` adds both). The one rule
    /// for the collection and for the sampler-array split, which runs before it.
    pub fn add_int_consts(&self, toks: &[Token], consts: &mut IntConsts) {
        if !matches!(self.quals.storage, Some((Storage::Const, _)))
            || !matches!(&*self.ty.name, "int" | "uint")
        {
            return;
        }
        for d in &self.decls {
            if let (true, Some(init)) = (d.array.is_empty(), &d.init) {
                if let Ok(value) = eval_int(&toks[init.clone()], consts) {
                    consts.insert(d.name.clone(), value);
                }
            }
        }
    }
}

/// The value of the constant integer expression `toks` (integer literals and the integer
/// constants in `consts`), or why it has none.
pub fn eval_int(toks: &[Token], consts: &IntConsts) -> Result<i64, crate::consteval::EvalError> {
    crate::consteval::eval(toks, "constant expression", |t| {
        consts
            .get(&t.text)
            .copied()
            .ok_or_else(|| format!("'{}' is not a constant integer", t.text))
    })
}

/// The integer constants `items` declare at global scope, in order.
pub fn global_int_consts(items: &[Item], toks: &[Token]) -> IntConsts {
    let mut consts = IntConsts::new();
    for item in items {
        if let Item::Var(var) = item {
            var.add_int_consts(toks, &mut consts);
        }
    }
    consts
}

#[derive(Clone, Debug)]
pub struct StructDef {
    pub name: Option<(Text, usize)>,
    pub members: Vec<VarDecl>,
    pub range: Range<usize>,
}

#[derive(Clone, Debug)]
pub struct BlockDecl {
    pub quals: Qualifiers,
    pub name: Text,
    pub name_tok: usize,
    pub members: Vec<VarDecl>,
    pub instance: Option<Declarator>,
    pub range: Range<usize>,
}

#[derive(Clone, Debug)]
pub struct Param {
    pub quals: Qualifiers,
    pub ty: TypeSpec,
    pub name: Option<(Text, usize)>,
}

#[derive(Clone, Debug)]
pub struct FunctionDecl {
    pub ret: TypeSpec,
    pub name: Text,
    pub name_tok: usize,
    pub params: Vec<Param>,
    /// Token range of `{ ... }`, for a definition.
    pub body: Option<Range<usize>>,
    pub range: Range<usize>,
}

#[derive(Clone, Debug)]
pub enum Item {
    Empty(usize),
    Precision(Range<usize>),
    Struct(StructDef),
    Var(VarDecl),
    Block(BlockDecl),
    Function(FunctionDecl),
    /// `layout(...) in;`, `invariant gl_Position;`, `precise x;`.
    QualifierOnly(Qualifiers, Range<usize>),
}

impl Item {
    pub fn range(&self) -> Range<usize> {
        match self {
            Item::Empty(i) => *i..*i + 1,
            Item::Precision(r) | Item::QualifierOnly(_, r) => r.clone(),
            Item::Struct(s) => s.range.clone(),
            Item::Var(v) => v.range.clone(),
            Item::Block(b) => b.range.clone(),
            Item::Function(f) => f.range.clone(),
        }
    }
}

pub fn is_precision(t: &str) -> bool {
    matches!(t, "highp" | "mediump" | "lowp")
}

fn storage_of(t: &str) -> Option<Storage> {
    Some(match t {
        "const" => Storage::Const,
        "uniform" => Storage::Uniform,
        "in" => Storage::In,
        "out" => Storage::Out,
        "inout" => Storage::InOut,
        "attribute" => Storage::Attribute,
        "varying" => Storage::Varying,
        "buffer" => Storage::Buffer,
        "shared" => Storage::Shared,
        _ => return None,
    })
}

fn is_other_qualifier(t: &str) -> bool {
    matches!(
        t,
        "centroid"
            | "sample"
            | "patch"
            | "invariant"
            | "precise"
            | "coherent"
            | "volatile"
            | "restrict"
            | "readonly"
            | "writeonly"
    )
}

struct Parser<'a> {
    toks: &'a [Token],
    pos: usize,
}

type PResult<T> = Result<T, Diagnostic>;

/// Parses a whole translation unit. Returns the items that parsed and one diagnostic per
/// declaration that did not (parsing resumes after the next `;` or `}` at the top level).
/// `eof` is the (empty) span at the end of the file, where an unclosed bracket is reported.
pub fn parse(toks: &[Token], eof: Span, diags: &mut Vec<Diagnostic>) -> Vec<Item> {
    if let Err(d) = check_nesting(toks, eof) {
        diags.push(d);
        return Vec::new();
    }
    let mut p = Parser { toks, pos: 0 };
    let mut items = Vec::new();
    while p.pos < toks.len() {
        let start = p.pos;
        match p.external() {
            Ok(item) if item.range().len() > MAX_ITEM_TOKENS => {
                let what = match &item {
                    Item::Function(f) => format!("function '{}'", f.name),
                    _ => "declaration".to_string(),
                };
                diags.push(
                    Diagnostic::error(
                        "E0207",
                        format!(
                            "{what} is too long: {} tokens (glint takes at most {MAX_ITEM_TOKENS})",
                            item.range().len()
                        ),
                    )
                    .at(toks[start].span, "starts here")
                    .note("split it into smaller functions"),
                );
            }
            Ok(item) => items.push(item),
            Err(d) => {
                diags.push(d);
                p.pos = start;
                p.recover();
            }
        }
    }
    items
}

/// Rejects unbalanced or too deeply nested brackets before anything recurses over them.
fn check_nesting(toks: &[Token], eof: Span) -> PResult<()> {
    let mut stack: Vec<&Token> = Vec::new();
    for t in toks {
        match t.single() {
            b'(' | b'[' | b'{' => {
                stack.push(t);
                if stack.len() > MAX_NESTING {
                    return Err(Diagnostic::error(
                        "E0201",
                        format!("brackets nested more than {MAX_NESTING} deep"),
                    )
                    .at(t.span, "too deep here"));
                }
            }
            b')' | b']' | b'}' => {
                let want = match &*t.text {
                    ")" => "(",
                    "]" => "[",
                    _ => "{",
                };
                match stack.pop() {
                    Some(open) if open.is(want) => {}
                    Some(open) => {
                        return Err(Diagnostic::error(
                            "E0202",
                            format!("'{}' does not match '{}'", t.text, open.text),
                        )
                        .at(t.span, "mismatched")
                        .also(open.span, "opened here"))
                    }
                    None => {
                        return Err(
                            Diagnostic::error("E0202", format!("unmatched '{}'", t.text))
                                .at(t.span, "nothing to close"),
                        )
                    }
                }
            }
            _ => {}
        }
    }
    if let Some(open) = stack.pop() {
        let end = eof;
        return Err(Diagnostic::error(
            "E0202",
            format!("unexpected end of file: '{}' is never closed", open.text),
        )
        .at(end, "the file ends here")
        .also(open.span, "opened here"));
    }
    Ok(())
}

impl<'a> Parser<'a> {
    fn peek(&self) -> Option<&'a Token> {
        self.toks.get(self.pos)
    }

    fn peek_is(&self, s: &str) -> bool {
        self.peek().is_some_and(|t| t.is(s))
    }

    fn at(&self, k: usize) -> Option<&'a Token> {
        self.toks.get(self.pos + k)
    }

    fn span_here(&self) -> Span {
        self.peek()
            .or(self.toks.last())
            .map(|t| t.span)
            .expect("parse is never called on no tokens at a position past the end")
    }

    fn err(&self, msg: impl Into<String>, label: &str) -> Diagnostic {
        Diagnostic::error("E0200", msg).at(self.span_here(), label)
    }

    fn expect(&mut self, s: &str) -> PResult<usize> {
        if self.peek_is(s) {
            self.pos += 1;
            Ok(self.pos - 1)
        } else {
            Err(match self.peek() {
                Some(t) => self.err(format!("expected '{s}', found '{}'", t.text), "here"),
                None => self.err(format!("expected '{s}' at the end of the file"), "here"),
            })
        }
    }

    fn ident(&mut self, what: &str) -> PResult<(Text, usize)> {
        match self.peek() {
            Some(t) if t.is_ident() => {
                self.pos += 1;
                Ok((t.text.clone(), self.pos - 1))
            }
            Some(t) => Err(self.err(format!("expected {what}, found '{}'", t.text), "here")),
            None => Err(self.err(format!("expected {what} at the end of the file"), "here")),
        }
    }

    /// Skips to just after the next `;` or `}` at bracket depth 0.
    fn recover(&mut self) {
        let mut depth = 0i32;
        while let Some(t) = self.peek() {
            self.pos += 1;
            match &*t.text {
                "(" | "[" | "{" => depth += 1,
                ")" | "]" => depth -= 1,
                "}" => {
                    depth -= 1;
                    if depth <= 0 {
                        return;
                    }
                }
                ";" if depth <= 0 => return,
                _ => {}
            }
        }
    }

    /// Index just past the bracket that closes the one at `open`.
    fn skip_balanced(&mut self) -> PResult<usize> {
        let open = self.pos;
        let mut depth = 0usize;
        while let Some(t) = self.peek() {
            self.pos += 1;
            match t.single() {
                b'(' | b'[' | b'{' => depth += 1,
                b')' | b']' | b'}' => {
                    depth -= 1;
                    if depth == 0 {
                        return Ok(self.pos);
                    }
                }
                _ => {}
            }
        }
        self.pos = open;
        Err(self.err("unbalanced brackets", "opened here"))
    }

    fn qualifiers(&mut self) -> PResult<Qualifiers> {
        self.qualifiers_of(false)
    }

    /// Qualifiers of a declaration, or of a function's parameter (`param`), which may be
    /// `const in` (`in const` too: GLSL 4.20 takes qualifiers in any order).
    fn qualifiers_of(&mut self, param: bool) -> PResult<Qualifiers> {
        let mut q = Qualifiers {
            range: self.pos..self.pos,
            ..Qualifiers::default()
        };
        while let Some(t) = self.peek() {
            let i = self.pos;
            if t.is("layout") {
                self.pos += 1;
                self.expect("(")?;
                loop {
                    let (name, ni) = self.ident("a layout qualifier")?;
                    let value = if self.peek_is("=") {
                        self.pos += 1;
                        let s = self.pos;
                        while self.peek().is_some_and(|t| !t.is(",") && !t.is(")")) {
                            self.pos += 1;
                        }
                        Some(s..self.pos)
                    } else {
                        None
                    };
                    q.layout.push((name, value, ni));
                    if self.peek_is(",") {
                        self.pos += 1;
                        continue;
                    }
                    self.expect(")")?;
                    break;
                }
                q.layout_ranges.push(i..self.pos);
            } else if let Some(s) = storage_of(&t.text) {
                if let Some((prev_s, prev)) = q.storage.filter(|_| param) {
                    match (prev_s, s) {
                        (Storage::Const, Storage::In) if q.redundant_in.is_none() => {
                            q.redundant_in = Some(i);
                            self.pos += 1;
                            continue;
                        }
                        (Storage::In, Storage::Const) if q.redundant_in.is_none() => {
                            q.storage = Some((s, i));
                            q.redundant_in = Some(prev);
                            self.pos += 1;
                            continue;
                        }
                        _ => {}
                    }
                }
                if let Some((_, prev)) = q.storage {
                    // `centroid in` etc. are separate tokens; two storage words are an error.
                    return Err(Diagnostic::error(
                        "E0203",
                        format!(
                            "more than one storage qualifier ('{}' and '{}')",
                            self.toks[prev].text, t.text
                        ),
                    )
                    .at(t.span, "second storage qualifier"));
                }
                q.storage = Some((s, i));
                self.pos += 1;
            } else if matches!(&*t.text, "flat" | "smooth" | "noperspective") {
                q.interpolation = Some((t.text.clone(), i));
                self.pos += 1;
            } else if is_precision(&t.text) {
                q.precision.push(i);
                self.pos += 1;
            } else if is_other_qualifier(&t.text) {
                q.other.push(i);
                self.pos += 1;
            } else {
                break;
            }
        }
        q.range.end = self.pos;
        Ok(q)
    }

    fn array_dims(&mut self) -> PResult<Vec<ArrayDim>> {
        let mut dims = Vec::new();
        while self.peek_is("[") {
            let s = self.pos;
            let end = self.skip_balanced()?;
            dims.push(ArrayDim {
                size: s + 1..end - 1,
                range: s..end,
            });
        }
        Ok(dims)
    }

    fn type_spec(&mut self) -> PResult<TypeSpec> {
        let start = self.pos;
        if self.peek_is("struct") {
            let def = self.struct_def()?;
            let name = def.name.clone().unwrap_or((Text::from(""), start));
            let array = self.array_dims()?;
            return Ok(TypeSpec {
                name: name.0,
                name_tok: name.1,
                array,
                def: Some(Box::new(def)),
                range: start..self.pos,
            });
        }
        let (name, name_tok) = self.ident("a type")?;
        let array = self.array_dims()?;
        Ok(TypeSpec {
            name,
            name_tok,
            array,
            def: None,
            range: start..self.pos,
        })
    }

    fn struct_def(&mut self) -> PResult<StructDef> {
        let start = self.expect("struct")?;
        let name = if self.peek().is_some_and(Token::is_ident) {
            Some(self.ident("a struct name")?)
        } else {
            None
        };
        self.expect("{")?;
        let mut members = Vec::new();
        while !self.peek_is("}") {
            if self.peek().is_none() {
                return Err(self.err("struct is never closed", "here"));
            }
            members.push(self.member()?);
        }
        self.pos += 1;
        if members.is_empty() {
            return Err(
                Diagnostic::error("E0204", "a struct needs at least one member")
                    .at(self.toks[start].span, "empty struct"),
            );
        }
        Ok(StructDef {
            name,
            members,
            range: start..self.pos,
        })
    }

    /// A member of a struct or block: `[quals] type a, b[2];`.
    fn member(&mut self) -> PResult<VarDecl> {
        let start = self.pos;
        let quals = self.qualifiers()?;
        let ty = self.type_spec()?;
        let mut decls = Vec::new();
        loop {
            let ds = self.pos;
            let (name, name_tok) = self.ident("a member name")?;
            let array = self.array_dims()?;
            decls.push(Declarator {
                name,
                name_tok,
                array,
                init: None,
                range: ds..self.pos,
            });
            if self.peek_is(",") {
                self.pos += 1;
                continue;
            }
            self.expect(";")?;
            break;
        }
        Ok(VarDecl {
            quals,
            ty,
            decls,
            range: start..self.pos,
        })
    }

    fn external(&mut self) -> PResult<Item> {
        let start = self.pos;
        if self.peek_is(";") {
            self.pos += 1;
            return Ok(Item::Empty(start));
        }
        if self.peek_is("precision") {
            self.pos += 1;
            let (p, _) = self.ident("a precision qualifier")?;
            if !is_precision(&p) {
                return Err(Diagnostic::error(
                    "E0205",
                    format!("expected highp, mediump or lowp, found '{p}'"),
                )
                .at(self.toks[self.pos - 1].span, "here"));
            }
            self.ident("a type")?;
            self.expect(";")?;
            return Ok(Item::Precision(start..self.pos));
        }
        let quals = self.qualifiers()?;
        if self.peek_is(";") {
            self.pos += 1;
            return Ok(Item::QualifierOnly(quals, start..self.pos));
        }
        // `invariant gl_Position;` and `precise x, y;`
        if quals.storage.is_none()
            && !quals.other.is_empty()
            && self.peek().is_some_and(Token::is_ident)
            && self.at(1).is_some_and(|t| t.is(";") || t.is(","))
        {
            while self.peek().is_some_and(|t| !t.is(";")) {
                self.pos += 1;
            }
            self.expect(";")?;
            return Ok(Item::QualifierOnly(quals, start..self.pos));
        }
        // Interface block: `uniform Name { ... } [instance];`
        if matches!(
            quals.storage(),
            Some(Storage::Uniform | Storage::Buffer | Storage::In | Storage::Out)
        ) && self.peek().is_some_and(Token::is_ident)
            && self.at(1).is_some_and(|t| t.is("{"))
        {
            let (name, name_tok) = self.ident("a block name")?;
            self.expect("{")?;
            let mut members = Vec::new();
            while !self.peek_is("}") {
                if self.peek().is_none() {
                    return Err(self.err("block is never closed", "here"));
                }
                members.push(self.member()?);
            }
            self.pos += 1;
            let instance = if self.peek().is_some_and(Token::is_ident) {
                let ds = self.pos;
                let (n, ni) = self.ident("an instance name")?;
                let array = self.array_dims()?;
                Some(Declarator {
                    name: n,
                    name_tok: ni,
                    array,
                    init: None,
                    range: ds..self.pos,
                })
            } else {
                None
            };
            self.expect(";")?;
            return Ok(Item::Block(BlockDecl {
                quals,
                name,
                name_tok,
                members,
                instance,
                range: start..self.pos,
            }));
        }
        let ty = self.type_spec()?;
        if self.peek_is(";") {
            self.pos += 1;
            if let Some(mut def) = ty.def {
                if quals.range.is_empty() {
                    def.range.end = self.pos;
                    return Ok(Item::Struct(*def));
                }
            }
            return Err(
                Diagnostic::error("E0206", "declaration declares nothing").at(
                    self.toks[start].span.to(self.toks[self.pos - 1].span),
                    "no name here",
                ),
            );
        }
        let (name, name_tok) = self.ident("a name")?;
        if self.peek_is("(") {
            self.pos += 1;
            let mut params = Vec::new();
            if self.peek_is("void") && self.at(1).is_some_and(|t| t.is(")")) {
                self.pos += 1;
            }
            while !self.peek_is(")") {
                let pq = self.qualifiers_of(true)?;
                let pty = self.type_spec()?;
                let pname = if self.peek().is_some_and(Token::is_ident) {
                    Some(self.ident("a parameter name")?)
                } else {
                    None
                };
                // A parameter's array size is checked here and read again from its tokens.
                self.array_dims()?;
                params.push(Param {
                    quals: pq,
                    ty: pty,
                    name: pname,
                });
                if self.peek_is(",") {
                    self.pos += 1;
                } else if !self.peek_is(")") {
                    return Err(match self.peek() {
                        Some(t) => self.err(
                            format!(
                                "expected ',' or ')' in the parameter list, found '{}'",
                                t.text
                            ),
                            "here",
                        ),
                        None => self.err("parameter list is never closed", "here"),
                    });
                }
            }
            self.pos += 1;
            let body = if self.peek_is("{") {
                let b = self.pos;
                let e = self.skip_balanced()?;
                Some(b..e)
            } else {
                self.expect(";")?;
                None
            };
            return Ok(Item::Function(FunctionDecl {
                ret: ty,
                name,
                name_tok,
                params,
                body,
                range: start..self.pos,
            }));
        }
        let mut decls = Vec::new();
        let mut cur = (name, name_tok);
        loop {
            let ds = cur.1;
            let array = self.array_dims()?;
            let init = if self.peek_is("=") {
                self.pos += 1;
                let s = self.pos;
                while let Some(t) = self.peek() {
                    if t.is(",") || t.is(";") {
                        break;
                    }
                    if t.is("(") || t.is("[") || t.is("{") {
                        self.skip_balanced()?;
                    } else {
                        self.pos += 1;
                    }
                }
                if s == self.pos {
                    return Err(self.err("expected an initializer after '='", "here"));
                }
                Some(s..self.pos)
            } else {
                None
            };
            decls.push(Declarator {
                name: cur.0,
                name_tok: cur.1,
                array,
                init,
                range: ds..self.pos,
            });
            if self.peek_is(",") {
                self.pos += 1;
                cur = self.ident("a name")?;
                continue;
            }
            self.expect(";")?;
            break;
        }
        Ok(Item::Var(VarDecl {
            quals,
            ty,
            decls,
            range: start..self.pos,
        }))
    }
}

#[cfg(test)]
mod tests;
