//! The rewriter: plans the per-token edits of one stage's function bodies and initializers
//! (legacy built-ins and texture functions, sampler arguments, uniforms read through their
//! std140 form, interface block members, widened matCx2 members, polyfills).
//!
//! Why one file (some 1 600 lines): every rule is applied in one walk over a body's tokens
//! (`Rewriter::body`), which carries the scopes, the call depth and the struct being
//! declared that the rules consult, or in the one walk that follows scalar names by scope
//! (`Rewriter::scalar_rules`); the rules' helpers (member accesses, matCx2 widening,
//! explicit levels, arguments and literals) stay beside those walks.

use super::*;

/// Plans the per-token rewrites of one stage.
pub(super) struct Rewriter<'a> {
    cx: &'a ProgramCx,
    s: &'a StageCx,
    edits: &'a mut Edits,
    diags: &'a mut Vec<Diagnostic>,
    matching: Vec<usize>,
    struct_names: HashSet<Text>,
    /// Sorted names that may need a rewrite; every other identifier is left as it is.
    interesting: Vec<&'a str>,
    /// Structs with a matCx2 member (or an array of them), which glint declares as matCx3
    /// ([`widened_member`]): per member, its declared type when widened.
    widened_structs: HashMap<Text, Vec<Option<Ty>>>,
    /// What the names outside functions hold, where it is a struct or a block instance:
    /// for telling `s.m` of a struct with widened members from a swizzle.
    global_types: HashMap<Text, Holder>,
    /// Functions returning a struct: name -> struct.
    returns: HashMap<Text, Text>,
    /// The built-ins called here that glint defines itself ([`polyfill`]), in first use order.
    pub(super) polyfills: Vec<&'static polyfill::Polyfill>,
    /// The specialization constant sizing each axis of the workgroup, where one declared
    /// with that id does (`LoweredStage::workgroup_size_ids`).
    pub(super) workgroup_size_ids: [Option<u32>; 3],
    /// The loose uniforms this stage declares, by name.
    stage_uniforms: HashMap<&'a str, &'a Uniform>,
}

/// What a name holds, as far as member accesses need to know.
#[derive(Clone, Debug, PartialEq)]
pub(super) enum Holder {
    /// A struct (or an array of it: indexing keeps the struct).
    Struct(Text),
    /// A uniform block's instance: block index in the stage's blocks.
    Block(usize),
}

impl<'a> Rewriter<'a> {
    pub(super) fn new(
        cx: &'a ProgramCx,
        s: &'a StageCx,
        edits: &'a mut Edits,
        diags: &'a mut Vec<Diagnostic>,
    ) -> Self {
        let toks = &s.toks;
        let mut matching = vec![usize::MAX; toks.len()];
        let mut stack = Vec::new();
        for (i, t) in toks.iter().enumerate() {
            match t.single() {
                b'(' | b'[' | b'{' => stack.push(i),
                b')' | b']' | b'}' => {
                    if let Some(o) = stack.pop() {
                        matching[o] = i;
                        matching[i] = o;
                    }
                }
                _ => {}
            }
        }
        let struct_names = s.info.structs.iter().map(|x| x.0.clone()).collect();
        let mut interesting: Vec<&str> = Vec::new();
        interesting.extend(cx.uniforms.iter().map(|u| u.name.as_str()));
        interesting.extend(cx.samplers.iter().map(|u| u.name.as_str()));
        for m in &cx.block_members {
            interesting.push(m.instance.as_ref().unwrap_or(&m.name));
        }
        for b in &s.info.io_blocks {
            match &b.instance {
                Some(i) => interesting.push(i),
                None => interesting.extend(b.members.iter().map(|m| m.0.as_str())),
            }
        }
        interesting.sort_unstable();
        interesting.dedup();
        let mut widened_structs = HashMap::new();
        for (name, members) in &cx.structs {
            let wide: Vec<Option<Ty>> = members.iter().map(|(_, t)| widened_member(t)).collect();
            if wide.iter().any(Option::is_some) {
                widened_structs.insert(name.clone(), wide);
            }
        }
        let mut global_types = HashMap::new();
        let mut returns = HashMap::new();
        if !widened_structs.is_empty() {
            for u in &cx.uniforms {
                if let Some(h) = struct_holder(&u.ty) {
                    global_types.insert(Text::from(u.name.as_str()), h);
                }
            }
            for (k, (_, instance, members)) in s.info.blocks.iter().enumerate() {
                match instance {
                    Some(i) => {
                        global_types.insert(i.clone(), Holder::Block(k));
                    }
                    None => {
                        for (m, t, _) in members {
                            if let Some(h) = struct_holder(t) {
                                global_types.insert(m.clone(), h);
                            }
                        }
                    }
                }
            }
            for item in &s.items {
                match item {
                    Item::Var(v) if cx.structs.contains_key(&v.ty.name) => {
                        for d in &v.decls {
                            global_types.insert(d.name.clone(), Holder::Struct(v.ty.name.clone()));
                        }
                    }
                    Item::Function(f) if cx.structs.contains_key(&f.ret.name) => {
                        returns.insert(f.name.clone(), f.ret.name.clone());
                    }
                    _ => {}
                }
            }
        }
        Rewriter {
            cx,
            s,
            edits,
            diags,
            matching,
            struct_names,
            interesting,
            widened_structs,
            global_types,
            returns,
            polyfills: Vec::new(),
            workgroup_size_ids: [None; 3],
            stage_uniforms: cx
                .uniforms
                .iter()
                .filter(|u| u.stages.contains(&s.input.stage))
                .map(|u| (u.name.as_str(), u))
                .collect(),
        }
    }

    /// The user's struct declarations: a matCx2 member is declared matCx3.
    pub(super) fn widen_struct_members(&mut self) {
        let s: &'a StageCx = self.s;
        let mut defs: Vec<&parse::StructDef> = Vec::new();
        for item in &s.items {
            match item {
                Item::Struct(d) => defs.push(d),
                Item::Var(v) => defs.extend(v.ty.def.as_deref()),
                _ => {}
            }
        }
        for def in defs {
            for m in &def.members {
                if let Some(Ty::Matrix(c, 2)) = Ty::from_name(&m.ty.name, |_| false) {
                    self.edits.set(m.ty.name_tok, Ty::Matrix(c, 3).name());
                }
            }
        }
    }

    /// The widened member `toks[m]` names, after its `.`, if the expression before the `.`
    /// is a struct that has it: that member's user type, and where that expression starts.
    pub(super) fn widened_member_at(
        &self,
        m: usize,
        scopes: &[HashMap<Text, Text>],
    ) -> Option<(Ty, usize)> {
        let toks = &self.s.toks;
        let last = m.checked_sub(2)?;
        let start = chain_start(toks, &self.matching, last);
        let mut j = start;
        let t = &toks[j];
        let mut holder = if toks.get(j + 1).is_some_and(|n| n.is("(")) && t.is_ident() {
            j = self.matching[j + 1].checked_add(1)?;
            if self.cx.structs.contains_key(&t.text) {
                Holder::Struct(t.text.clone())
            } else {
                Holder::Struct(self.returns.get(&t.text)?.clone())
            }
        } else if t.is_ident() {
            j += 1;
            match scopes.iter().rev().find_map(|sc| sc.get(&t.text)) {
                Some(st) => Holder::Struct(st.clone()),
                None => self.global_types.get(&t.text)?.clone(),
            }
        } else {
            return None;
        };
        // Member accesses and indexing up to the `.` before `m`.
        while j < m - 1 {
            let x = &toks[j];
            if x.is("[") {
                j = self.matching[j].checked_add(1)?;
            } else if x.is(".") {
                let name = &toks.get(j + 1)?.text;
                let ty = match &holder {
                    Holder::Struct(st) => self
                        .cx
                        .structs
                        .get(st)?
                        .iter()
                        .find(|(n, _)| n == name)?
                        .1
                        .clone(),
                    Holder::Block(k) => self.s.info.blocks[*k]
                        .2
                        .iter()
                        .find(|(n, ..)| n == name)?
                        .1
                        .clone(),
                };
                holder = struct_holder(&ty)?;
                j += 2;
            } else {
                return None;
            }
        }
        let Holder::Struct(st) = holder else {
            return None;
        };
        let (_, ty) = self
            .cx
            .structs
            .get(&st)?
            .iter()
            .find(|(n, _)| *n == toks[m].text)?;
        widened_member(ty).map(|_| (ty.clone(), start))
    }

    /// A use of a widened member `toks[m]` (after its `.`): reads convert back to the user's
    /// matCx2, whole writes convert the value to matCx3, a column is its `.xy`. `start` is where
    /// the expression before the `.` begins.
    pub(super) fn widened_access(&mut self, m: usize, ty: Ty, start: usize) {
        let s: &'a StageCx = self.s;
        let toks = &s.toks;
        let t = &toks[m];
        let (cols, array) = match &ty {
            Ty::Matrix(c, _) => (*c, false),
            Ty::Array(e, _) => match **e {
                Ty::Matrix(c, _) => (c, true),
                _ => return,
            },
            _ => return,
        };
        let user = Ty::Matrix(cols, 2).name();
        let wide = Ty::Matrix(cols, 3).name();
        let unsupported = |what: &str| {
            Diagnostic::error("E0341", format!("{what} of the {user} struct member '{}' is not supported", t.text))
                .at(t.span, "here")
                .note("glint stores matCx2 struct members as matCx3 (naga cannot lay out matCx2 in a struct)")
        };
        // The end of the matrix value: the member, or its `[i]`.
        let mut end = m;
        if array {
            match toks.get(m + 1) {
                Some(n) if n.is("[") && self.matching[m + 1] != usize::MAX => {
                    end = self.matching[m + 1];
                }
                Some(n) if n.is(".") => return, // `.length()`
                _ => {
                    let d = unsupported("reading or writing the whole array");
                    self.diags.push(d.note("index it: a[i]"));
                    return;
                }
            }
        }
        let is_op =
            |i: usize, ops: &[&str]| toks.get(i).is_some_and(|n| ops.iter().any(|o| n.is(o)));
        if is_op(end + 1, &["+=", "-=", "*=", "/=", "++", "--"])
            || (start > 0 && is_op(start - 1, &["++", "--"]))
        {
            let d = unsupported("a compound assignment");
            self.diags.push(d.note("write it out: s.m = s.m * x"));
            return;
        }
        // The right-hand side of an assignment whose operator is toks[op]: its last token.
        let rhs_end = |op: usize| {
            let mut j = op + 1;
            while j < toks.len() {
                let x = &toks[j];
                if x.is("(") || x.is("[") || x.is("{") {
                    match self.matching[j] {
                        usize::MAX => break,
                        c => j = c + 1,
                    }
                    continue;
                }
                if x.is(";") || x.is(",") || x.is(")") || x.is("]") || x.is("}") {
                    break;
                }
                j += 1;
            }
            (j > op + 1).then(|| j - 1)
        };
        if is_op(end + 1, &["["]) {
            // A column: a vec3 holding the user's vec2 (its third component kept 0, or 1
            // under * and /, so nothing divides 0 by 0).
            let close = self.matching[end + 1];
            if close == usize::MAX {
                return;
            }
            if is_op(close + 1, &["=", "+=", "-="]) {
                if let Some(last) = rhs_end(close + 1) {
                    self.edits.wrap(close + 2, last, "vec3(vec2(", "), 0.0)");
                }
            } else if is_op(close + 1, &["*=", "/="]) {
                if let Some(last) = rhs_end(close + 1) {
                    self.edits.wrap(close + 2, last, "vec3(vec2(", "), 1.0)");
                }
            } else if is_op(close + 1, &["."]) {
                // naga cannot assign through a swizzle of a matrix column: one component is
                // an index instead.
                let assigned = is_op(close + 3, &["=", "+=", "-=", "*=", "/=", "++", "--"])
                    || is_op(start.wrapping_sub(1), &["++", "--"]);
                if let Some(sw) = toks.get(close + 2).filter(|_| assigned) {
                    match component(&sw.text) {
                        Some(k) => {
                            self.edits.set(close + 1, "");
                            self.edits.set(close + 2, format!("[{k}]"));
                        }
                        None => {
                            let d = unsupported("assigning through a swizzle of a column");
                            self.diags
                                .push(d.note("assign the components one at a time: m[i][0] = v.x"));
                        }
                    }
                }
            } else if !is_op(close + 1, &["["]) {
                self.edits.after(close, ".xy");
            }
            return;
        }
        if is_op(end + 1, &["="]) {
            if let Some(last) = rhs_end(end + 1) {
                self.edits.wrap(end + 2, last, &format!("{wide}("), ")");
            }
            return;
        }
        self.edits.wrap(start, end, &format!("{user}("), ")");
    }

    /// `S(...)` for a struct with widened members: those arguments convert to matCx3.
    pub(super) fn widened_constructor(&mut self, name: usize, members: &[Option<Ty>]) {
        let s: &'a StageCx = self.s;
        let toks = &s.toks;
        let open = name + 1;
        let close = self.matching[open];
        if close == usize::MAX {
            return;
        }
        let mut args = Vec::new();
        let (mut j, mut first) = (open + 1, open + 1);
        while j < close {
            let x = &toks[j];
            if (x.is("(") || x.is("[") || x.is("{")) && self.matching[j] != usize::MAX {
                j = self.matching[j] + 1;
                continue;
            }
            if x.is(",") {
                args.push(first..j);
                first = j + 1;
            }
            j += 1;
        }
        if first < close {
            args.push(first..close);
        }
        if args.len() != members.len() {
            return; // naga reports the count
        }
        for (r, w) in args.iter().zip(members) {
            match w {
                Some(w @ Ty::Matrix(..)) if !r.is_empty() => {
                    self.edits.wrap(r.start, r.end - 1, &format!("{w}("), ")");
                }
                Some(_) => self.diags.push(
                    Diagnostic::error(
                        "E0341",
                        "constructing a struct with an array of matCx2 member is not supported",
                    )
                    .at(toks[name].span, "here")
                    .note("glint stores matCx2 struct members as matCx3 (naga cannot lay out matCx2 in a struct): declare the struct variable and assign the array's elements one by one"),
                ),
                None => {}
            }
        }
    }

    /// `layout(local_size_x_id = N) in;` (GLSL for Vulkan): the workgroup's size on that axis
    /// is specialization constant N. naga's front end takes sizes only, so the layout gets
    /// N's default (the initializer of `layout(constant_id = N) const int`) and the axis is
    /// recorded in `workgroup_size_ids`, for glint-core to size WGSL's `@workgroup_size` by
    /// the override. With no constant of that id, or beside an explicit `local_size_x`, the
    /// size is fixed (the explicit size, else the default, else 1), warning W0307.
    fn workgroup_size_ids(&mut self) {
        let toks = &self.s.toks;
        let mut consts: Option<parse::IntConsts> = None;
        // The workgroup's size, for `gl_WorkGroupSize`: a number, or the constant's name.
        let mut sizes = [1i64; 3].map(|n| n.to_string());
        for item in &self.s.items {
            let Item::QualifierOnly(q, _) = item else {
                continue;
            };
            if q.storage() != Some(Storage::In) {
                continue;
            }
            for (axis, key) in ["local_size_x", "local_size_y", "local_size_z"]
                .iter()
                .enumerate()
            {
                if let Some(v) = q.layout_value(key) {
                    let consts =
                        consts.get_or_insert_with(|| parse::global_int_consts(&self.s.items, toks));
                    if let Ok(n) = parse::eval_int(&toks[v.clone()], consts) {
                        sizes[axis] = format!("{n}u");
                    }
                }
            }
            for (name, value, ni) in &q.layout {
                let Some(axis) = name
                    .strip_prefix("local_size_")
                    .and_then(|a| a.strip_suffix("_id"))
                    .filter(|a| matches!(*a, "x" | "y" | "z"))
                else {
                    continue;
                };
                let Some(value) = value else { continue };
                let consts =
                    consts.get_or_insert_with(|| parse::global_int_consts(&self.s.items, toks));
                let Ok(id) = parse::eval_int(&toks[value.clone()], consts) else {
                    continue; // naga's front end says what is wrong with it
                };
                let size_key = format!("local_size_{axis}");
                let explicit = q
                    .layout_value(&size_key)
                    .and_then(|v| parse::eval_int(&toks[v.clone()], consts).ok());
                // The specialization constant with that id, and its default.
                let spec = self.s.items.iter().find_map(|it| match it {
                    Item::Var(v) => {
                        let vid = v.quals.layout_value("constant_id")?;
                        if parse::eval_int(&toks[vid.clone()], consts).ok()? != id {
                            return None;
                        }
                        let d = v.decls.first()?;
                        Some((d.name.clone(), consts.get(&d.name).copied()))
                    }
                    _ => None,
                });
                let size = spec.as_ref().and_then(|s| s.1).or(explicit).unwrap_or(1);
                let k = usize::from(axis.as_bytes()[0] - b'x');
                // A declared constant sizes its axis in WGSL (glint-core writes its name
                // into `@workgroup_size`, which naga writes as numbers), and
                // `gl_WorkGroupSize` follows it.
                let overridden = match &spec {
                    Some((name, Some(_))) if explicit.is_none() => {
                        self.workgroup_size_ids[k] = u32::try_from(id).ok();
                        sizes[k] = format!("uint({name})");
                        self.workgroup_size_ids[k].is_some()
                    }
                    _ => false,
                };
                if explicit.is_none() && !overridden {
                    sizes[k] = format!("{size}u");
                }
                if explicit.is_some() {
                    // `local_size_x = M, local_size_x_id = N`: the size stays; the id goes,
                    // with the comma beside it.
                    let end = value.end;
                    let (from, to) = if toks.get(end).is_some_and(|t| t.is(",")) {
                        (*ni, end + 1)
                    } else {
                        (ni - 1, end)
                    };
                    for i in from..to {
                        self.edits.set(i, "");
                    }
                } else {
                    self.edits.set(*ni, &size_key);
                    for (k, i) in value.clone().enumerate() {
                        self.edits.set(
                            i,
                            if k == 0 {
                                size.to_string()
                            } else {
                                String::new()
                            },
                        );
                    }
                }
                if overridden {
                    continue;
                }
                let (named, note) = match &spec {
                    Some((n, _)) => (
                        format!("'{n}' (constant_id = {id})"),
                        "the layout gives this axis its size as well as the constant: write `local_size_{axis}_id` alone to size it by the constant".to_string(),
                    ),
                    None => (
                        format!("specialization constant {id}"),
                        format!("no constant is declared with that id, so WGSL has no override to size the workgroup by: declare one, `layout(constant_id = {id}) const uint NAME = {size};`"),
                    ),
                };
                self.diags.push(
                    Diagnostic::warning(
                        "W0307",
                        format!("the workgroup's {axis} size is fixed at {size}, the default of {named}"),
                    )
                    .at(toks[*ni].span.to(toks[value.end - 1].span), "taken as its default")
                    .note(note),
                );
            }
        }
        // `gl_WorkGroupSize` is the constant size (GLSL 4.60, 7.1.6), which naga's front end
        // reads as an input that its WGSL writer has no form of.
        if self.s.input.stage == Stage::Compute {
            let [x, y, z] = sizes;
            for (i, t) in toks.iter().enumerate() {
                if t.is("gl_WorkGroupSize") && !toks[..i].last().is_some_and(|p| p.is(".")) {
                    self.edits.set(i, format!("uvec3({x}, {y}, {z})"));
                }
            }
        }
    }

    /// The rules that need to know which names are scalars, in one walk that follows names
    /// by scope (globals, an anonymous block's members, parameters, declarations in the body,
    /// `float a, b` among them): swizzles of a scalar variable (`x.rrr`, `x.x`; GLSL 4.20,
    /// 5.5: a scalar takes the first component's letters), which naga's front end takes of
    /// vectors only: `vec3(x)` and `x`, while a vector of the same name keeps its swizzle;
    /// a vector of a scalar bool; `dot` of floats; int literals beside a uint.
    fn scalar_rules(
        &mut self,
        range: std::ops::Range<usize>,
        params: Vec<(Text, Option<&'static str>)>,
    ) {
        let toks = &self.s.toks;
        if !toks[range.clone()].iter().any(|t| {
            t.is(".")
                || matches!(&*t.text, "dot" | "min" | "max" | "clamp")
                || vector_component(&t.text).is_some()
        }) {
            return;
        }
        let mut globals: HashMap<Text, Option<&'static str>> = HashMap::new();
        for item in &self.s.items {
            match item {
                Item::Var(v) => {
                    for d in &v.decls {
                        let scalar = scalar_vector(&v.ty.name)
                            .filter(|_| v.ty.array.is_empty() && d.array.is_empty());
                        globals.insert(d.name.clone(), scalar);
                    }
                }
                Item::Block(b) => {
                    // An anonymous block's members are named alone, as globals are.
                    for m in &b.members {
                        for d in &m.decls {
                            let scalar = scalar_vector(&m.ty.name).filter(|_| {
                                b.instance.is_none() && m.ty.array.is_empty() && d.array.is_empty()
                            });
                            globals.insert(d.name.clone(), scalar);
                        }
                    }
                }
                _ => {}
            }
        }
        let mut scopes: Vec<HashMap<Text, Option<&'static str>>> =
            vec![globals, params.into_iter().collect()];
        // The type a declaration statement declares (`float a, b`), and its bracket depth.
        let mut declaring: Option<(Option<&'static str>, usize)> = None;
        let mut depth = 0usize;
        let splat = |swz: Option<&Token>| {
            let swz = swz?;
            let n = swz.text.len();
            let first = swz.text.as_bytes().first().copied();
            ((1..=4).contains(&n)
                && matches!(first, Some(b'x' | b'r' | b's'))
                && swz.text.bytes().all(|b| Some(b) == first))
            .then_some(n)
        };
        for i in range {
            let t = &toks[i];
            // `(...).rrr`, `f(...).rrr`: the expression's type is not followed, so a function
            // of glint's takes it, a scalar or a vector (`glint_splat3`).
            if t.is(")") && toks.get(i + 1).is_some_and(|n| n.is(".")) {
                if let Some(n @ 2..=4) = splat(toks.get(i + 2)) {
                    let mut depth = 0usize;
                    let open = (0..=i).rev().find(|&k| {
                        match toks[k].single() {
                            b')' => depth += 1,
                            b'(' => depth -= 1,
                            _ => {}
                        }
                        depth == 0
                    });
                    if let Some(open) = open {
                        let start = match open.checked_sub(1).map(|k| &toks[k]) {
                            Some(c)
                                if c.is_ident()
                                    && !matches!(
                                        &*c.text,
                                        "return"
                                            | "if"
                                            | "while"
                                            | "for"
                                            | "switch"
                                            | "else"
                                            | "case"
                                    ) =>
                            {
                                open - 1
                            }
                            _ => open,
                        };
                        let name = format!("glint_splat{n}");
                        self.edits.wrap(start, i, &format!("{name}("), ")");
                        self.edits.set(i + 1, "");
                        self.edits.set(i + 2, "");
                        if let Some(p) = polyfill::of(&name) {
                            if !self.polyfills.iter().any(|q| q.name == p.name) {
                                self.polyfills.push(p);
                            }
                        }
                    }
                }
            }
            match t.single() {
                b'{' => scopes.push(HashMap::new()),
                b'}' => {
                    scopes.pop();
                }
                b'(' | b'[' => depth += 1,
                b')' | b']' => depth = depth.saturating_sub(1),
                b';' => declaring = None,
                _ => {}
            }
            if !t.is_ident() {
                continue;
            }
            let prev = i.checked_sub(1).map(|p| &toks[p]);
            if prev.is_some_and(|p| p.is(".")) {
                continue;
            }
            let next = toks.get(i + 1);
            let scalar_of = |name: &Token| scalar_in(&scopes, name);
            let args = next
                .filter(|n| n.is("("))
                .and_then(|_| crate::lex::arguments(toks, i + 1))
                .unwrap_or_default();
            // `vec3(b)` of a scalar bool (GLSL 4.60, 5.4.1: each component is 1.0 or 0.0):
            // naga's front end makes it a scalar, so the bool is converted first, `vec3(float(b))`.
            if let (Some(component), [arg]) = (vector_component(&t.text), &args[..]) {
                if is_scalar_bool(&toks[arg.clone()], scalar_of) {
                    self.edits
                        .wrap(arg.start, arg.end - 1, &format!("{component}("), ")");
                }
            }
            // `dot(a, b)` of scalars (genType, GLSL 4.60, 8.5) is their product, which naga's
            // front end has no overload for: `((a) * (b))`.
            if let ("dot", [a, b]) = (&*t.text, &args[..]) {
                let scalar = |r: &std::ops::Range<usize>| match &toks[r.clone()] {
                    [x] => {
                        is_float_literal(&x.text)
                            || (x.is_ident() && matches!(scalar_of(x), Some("vec" | "dvec")))
                    }
                    _ => false,
                };
                if !a.is_empty() && !b.is_empty() && (scalar(a) || scalar(b)) {
                    self.edits.set(i, "");
                    self.edits.wrap(a.start, a.end - 1, "(", ")");
                    self.edits.set(a.end, " * ");
                    self.edits.wrap(b.start, b.end - 1, "(", ")");
                }
            }
            // `max(1, u)`: an int literal beside a uint in `min`, `max` or `clamp` is converted
            // to uint (GLSL 4.60, 4.1.10; the only overload that matches), where naga's front
            // end finds the int and uint overloads equally good: it gets the `u` suffix.
            if matches!(&*t.text, "min" | "max" | "clamp") {
                let uint = |a: &std::ops::Range<usize>| {
                    let a = &toks[a.clone()];
                    match a {
                        [x] if x.text.ends_with(['u', 'U'])
                            && x.text.as_bytes()[0].is_ascii_digit() =>
                        {
                            true
                        }
                        [x] if x.is_ident() => {
                            x.is("gl_LocalInvocationIndex") || scalar_of(x) == Some("uvec")
                        }
                        [c, open, ..] => {
                            c.is("uint")
                                && open.is("(")
                                && crate::lex::closing(a, 1) == Some(a.len() - 1)
                        }
                        _ => false,
                    }
                };
                if args.iter().any(uint) {
                    for a in &args {
                        if let [lit] = &toks[a.clone()] {
                            if lit.text.bytes().all(|b| b.is_ascii_digit()) {
                                self.edits.set(a.start, format!("{}u", lit.text));
                            }
                        }
                    }
                }
            }
            // A declaration: `TYPE name` (not a call, not a member), or `, name` after one.
            let declared = match prev {
                Some(p)
                    if p.is_ident()
                        && !matches!(&*p.text, "return" | "else" | "do" | "case")
                        && !toks[..i - 1].last().is_some_and(|q| q.is(".")) =>
                {
                    let ty = scalar_vector(&p.text);
                    declaring = Some((ty, depth));
                    Some(ty)
                }
                Some(p) if p.is(",") => declaring.filter(|d| d.1 == depth).map(|d| d.0),
                _ => None,
            };
            if let Some(ty) = declared {
                if let Some(sc) = scopes.last_mut() {
                    sc.insert(t.text.clone(), ty);
                }
                continue;
            }
            let Some(vector) = scalar_in(&scopes, t) else {
                continue;
            };
            let Some(n) = next.filter(|n| n.is(".")).and(splat(toks.get(i + 2))) else {
                continue;
            };
            if n > 1 {
                self.edits.wrap(i, i, &format!("{vector}{n}("), ")");
            }
            self.edits.set(i + 1, "");
            self.edits.set(i + 2, "");
        }
    }

    /// Global, block-member and struct-member arrays sized by a specialization constant (`shared vec4 data[SIZE]` after
    /// `layout(constant_id = 0) const int SIZE = 512;`, GL_KHR_vulkan_glsl): naga's front end
    /// takes no override as a size (nor does WGSL, but for workgroup arrays), so the size is
    /// the constant's default, as glint's own layouts already count it, warning W0309.
    fn spec_constant_sizes(&mut self) {
        let toks = &self.s.toks;
        let specs: Vec<&Text> = self
            .s
            .items
            .iter()
            .filter_map(|it| match it {
                Item::Var(v) if v.quals.layout_value("constant_id").is_some() => {
                    v.decls.first().map(|d| &d.name)
                }
                _ => None,
            })
            .collect();
        if specs.is_empty() {
            return;
        }
        let consts = parse::global_int_consts(&self.s.items, toks);
        // Every array dimension of a global, a block member or a struct member, with the name
        // of what it sizes.
        fn of_decl<'a>(v: &'a VarDecl, dims: &mut Vec<(&'a ArrayDim, &'a Text)>) {
            for d in &v.decls {
                for a in v.ty.array.iter().chain(&d.array) {
                    dims.push((a, &d.name));
                }
            }
        }
        let mut dims: Vec<(&ArrayDim, &Text)> = Vec::new();
        for item in &self.s.items {
            match item {
                Item::Var(v) => of_decl(v, &mut dims),
                Item::Block(b) => b.members.iter().for_each(|m| of_decl(m, &mut dims)),
                Item::Struct(def) => def.members.iter().for_each(|m| of_decl(m, &mut dims)),
                _ => {}
            }
        }
        let mut seen = std::collections::HashSet::new();
        for (dim, name) in dims {
            // A dimension on the type (`float[SIZE] a, b`) sizes every declarator: once.
            if !seen.insert(dim.range.start) {
                continue;
            }
            for i in dim.size.clone() {
                let t = &toks[i];
                let Some(spec) = specs.iter().find(|s| ***s == *t.text) else {
                    continue;
                };
                let Some(value) = consts.get(*spec) else {
                    continue; // naga's front end says what is wrong with it
                };
                self.edits.set(i, value.to_string());
                self.diags.push(
                    Diagnostic::warning(
                        "W0309",
                        format!("the size of '{name}' is fixed at specialization constant '{spec}''s default, {value}"),
                    )
                    .at(t.span, "the default")
                    .note("WGSL sizes arrays with constants (naga's GLSL front end gives none an override): a pipeline that sets the constant still gets this size; declare the largest size it needs"),
                );
            }
        }
    }

    pub(super) fn plan(&mut self) {
        self.widen_struct_members();
        self.workgroup_size_ids();
        self.spec_constant_sizes();
        let toks = &self.s.toks;
        // Precision qualifiers go everywhere; naga has none.
        for (i, t) in toks.iter().enumerate() {
            if parse::is_precision(&t.text) {
                self.edits.set(i, "");
            }
        }
        for item in &self.s.items {
            match item {
                Item::Function(f) => {
                    // naga takes no parameter without a name (`float f(vec4);`): name it.
                    for (k, p) in f.params.iter().enumerate() {
                        if let Some(i) = p.quals.redundant_in {
                            self.edits.set(i, "");
                        }
                        if p.name.is_none() && p.ty.name.as_str() != "void" {
                            let last = p.ty.range.end.max(p.ty.name_tok + 1) - 1;
                            self.edits.after(last, &format!(" glint_arg{k}"));
                        }
                    }
                    // GLSL lets a non-void function fall off its end (the value is undefined);
                    // naga does not: a return of a zero value ends it, as naga zeroes locals.
                    if let Some(body) = f.body.as_ref().filter(|_| f.ret.name.as_str() != "void") {
                        let last = last_statement(&self.s.toks, body);
                        if let Some(k) = last.filter(|&k| self.s.toks[k].is("discard")) {
                            // naga's front end drops what follows a `discard` in its block,
                            // and WGSL's `discard` does not end a function (it demotes the
                            // invocation): the return below must stay.
                            self.edits.wrap(k, k, "if (true) ", "");
                        }
                        if !last.is_some_and(|k| self.s.toks[k].is("return")) {
                            let ret = &self.s.toks[f.ret.range.clone()];
                            let ty: String =
                                ret.iter().map(|t| &*t.text).collect::<Vec<_>>().join(" ");
                            self.edits.after(
                                body.end - 2,
                                &format!(" {{ {ty} glint_undefined; return glint_undefined; }}"),
                            );
                        }
                    }
                    let mut params: HashMap<Text, Text> = HashMap::new();
                    let mut shadow: Vec<Text> = Vec::new();
                    // Struct-typed parameters, for the member accesses of widened structs.
                    let mut struct_params: HashMap<Text, Text> = HashMap::new();
                    for p in &f.params {
                        let is_sampler = split_sampler(&p.ty.name).is_some();
                        if let Some((name, _)) = &p.name {
                            if self.cx.structs.contains_key(&p.ty.name) {
                                struct_params.insert(name.clone(), p.ty.name.clone());
                            }
                            if is_sampler {
                                params.insert(name.clone(), p.ty.name.clone());
                            } else {
                                shadow.push(name.clone());
                            }
                        }
                        if let Some((tex, _)) = split_sampler(&p.ty.name) {
                            // `in sampler2D s` -> `texture2D s, sampler s_sampler`
                            for &q in p.quals.storage.iter().map(|(_, i)| i) {
                                self.edits.set(q, "");
                            }
                            self.edits.set(p.ty.name_tok, tex);
                            let cmp = p.ty.name.ends_with("Shadow");
                            let stype = if cmp { "samplerShadow" } else { "sampler" };
                            let (last, sname) = match &p.name {
                                Some((n, i)) => {
                                    (*i, format!(" {n}{}", self.cx.sampler_param_suffix))
                                }
                                None => (p.ty.name_tok, String::new()),
                            };
                            self.edits.after(last, &format!(", {stype}{sname}"));
                        }
                    }
                    if self.s.input.stage == Stage::Vertex
                        && !self.s.info.writes_position
                        && &*f.name == "main"
                    {
                        // GL leaves the position undefined; glslang takes such a shader, WGSL
                        // needs one: the origin, said once.
                        if let Some(body) = &f.body {
                            self.edits.after(body.start, " gl_Position = vec4(0.0);");
                            self.diags.push(
                                Diagnostic::warning("W0304", "the vertex shader never writes gl_Position")
                                    .at(self.s.toks[f.name_tok].span, "glint writes vec4(0.0) at the start of main")
                                    .note("every vertex lands on the origin and nothing is drawn; write gl_Position"),
                            );
                        }
                    }
                    if &*f.name == "main" {
                        if let Some(body) = &f.body {
                            let (enter, exit) = matrix_io_copies(&self.s.info.io);
                            if !enter.is_empty() {
                                self.edits.after(body.start, &enter);
                            }
                            let remap = self.s.input.stage == Stage::Vertex && self.cx.clip_remap;
                            if remap || !exit.is_empty() {
                                self.at_main_exits(body.clone(), &exit, remap);
                            }
                        }
                    }
                    if let Some(body) = &f.body {
                        let scalars: Vec<(Text, Option<&'static str>)> = f
                            .params
                            .iter()
                            .filter_map(|p| {
                                let (n, _) = p.name.as_ref()?;
                                Some((
                                    n.clone(),
                                    scalar_vector(&p.ty.name).filter(|_| p.ty.array.is_empty()),
                                ))
                            })
                            .collect();
                        self.scalar_rules(body.clone(), scalars);
                        self.body(body.clone(), &params, shadow, struct_params);
                    }
                }
                Item::Var(v) if v.quals.storage() != Some(Storage::Uniform) => {
                    for d in &v.decls {
                        if let Some(init) = &d.init {
                            self.body(init.clone(), &HashMap::new(), Vec::new(), HashMap::new());
                        }
                    }
                }
                _ => {}
            }
        }
    }

    /// Outside fragment shaders GL samples the base level where there are no derivatives;
    /// naga wants that said: `texture(s, uv)` becomes `textureLod(s, uv, 0.0)`.
    pub(super) fn explicit_lod<'n>(&mut self, modern: &'n str, close: usize) -> &'n str {
        if self.s.input.stage == Stage::Fragment {
            return modern;
        }
        let lod = match modern {
            "texture" => "textureLod",
            "textureProj" => "textureProjLod",
            "textureOffset" => "textureLodOffset",
            other => return other,
        };
        if lod == "textureLodOffset" {
            // textureLodOffset(s, P, lod, offset): the level goes before the offset.
            let toks = &self.s.toks;
            let mut depth = 0;
            let mut last_comma = None;
            for (k, t) in toks
                .iter()
                .enumerate()
                .take(close)
                .skip(self.matching[close] + 1)
            {
                match &*t.text {
                    "(" | "[" | "{" => depth += 1,
                    ")" | "]" | "}" => depth -= 1,
                    "," if depth == 0 => last_comma = Some(k),
                    _ => {}
                }
            }
            let Some(c) = last_comma else { return modern };
            self.edits.after(c, " 0.0,");
        } else {
            self.edits.after(close - 1, ", 0.0");
        }
        lod
    }

    /// Before every `return` of `main` and at its end: `exit` (the matrix outputs' copies to
    /// their columns) and, with `remap`, GL's clip-space depth [-w, w] to [0, w].
    pub(super) fn at_main_exits(&mut self, body: std::ops::Range<usize>, exit: &str, remap: bool) {
        const REMAP: &str = "gl_Position.z = (gl_Position.z + gl_Position.w) * 0.5;";
        let toks = &self.s.toks;
        let both = format!("{exit}{}", if remap { REMAP } else { "" });
        for i in body.clone() {
            if !toks[i].is("return") {
                continue;
            }
            let Some(end) = (i..body.end).find(|&k| toks[k].is(";")) else {
                continue;
            };
            self.edits.set(i, format!("{{ {both} return"));
            self.edits.after(end, " }");
        }
        // The last statement before `}`: after the token preceding it.
        let mut tail = String::new();
        if !exit.is_empty() {
            tail.push_str(&format!("\n    {}", exit.trim_end()));
        }
        if remap {
            tail.push_str(&format!(
                "\n    // GL clip-space depth [-w, w] to [0, w]\n    {REMAP}"
            ));
        }
        tail.push('\n');
        self.edits.after(body.end - 2, &tail);
    }

    /// Whether the name at `i` (with any `.field` and `[index]` after it) is assigned to.
    pub(super) fn assigns(&self, i: usize) -> bool {
        let toks = &self.s.toks;
        if i > 0 && (toks[i - 1].is("++") || toks[i - 1].is("--")) {
            return true;
        }
        let mut k = i + 1;
        loop {
            match toks.get(k) {
                Some(t) if t.is(".") => k += 2,
                Some(t) if t.is("[") => k = self.matching[k] + 1,
                _ => break,
            }
        }
        toks.get(k).is_some_and(|t| {
            matches!(
                &*t.text,
                "=" | "+="
                    | "-="
                    | "*="
                    | "/="
                    | "%="
                    | "<<="
                    | ">>="
                    | "&="
                    | "|="
                    | "^="
                    | "++"
                    | "--"
            )
        })
    }

    /// The lowered block member named at `i`: `m` for a block without an instance, `inst.m`.
    pub(super) fn block_member(&self, i: usize) -> Option<&'a BlockMember> {
        let toks = &self.s.toks;
        self.cx
            .block_members
            .iter()
            .find(|x| member_access(toks, i, x.instance.as_deref(), &x.name).is_some())
    }

    /// The variable an interface block's member at `toks[i]` (`inst.member`, or `member` of a
    /// block without an instance name) becomes, and how many tokens after `i` the access
    /// takes.
    pub(super) fn io_member(&self, i: usize) -> Option<(&'a Text, usize)> {
        let toks = &self.s.toks;
        self.s.info.io_blocks.iter().find_map(|b| {
            b.members.iter().find_map(|(member, var, _)| {
                member_access(toks, i, b.instance.as_deref(), member).map(|skip| (var, skip))
            })
        })
    }

    /// The loose uniform `name` of this stage: one only another stage declares is not in scope
    /// here (the fragment shader may call its output what the vertex shader calls a uniform).
    pub(super) fn uniform(&self, name: &str) -> Option<&'a Uniform> {
        self.stage_uniforms.get(name).copied()
    }

    pub(super) fn body(
        &mut self,
        range: std::ops::Range<usize>,
        sampler_params: &HashMap<Text, Text>,
        params: Vec<Text>,
        struct_params: HashMap<Text, Text>,
    ) {
        let toks = &self.s.toks;
        let stage = self.s.input.stage;
        // The first bytes and the lengths (up to 63) of the names that may need a rewrite.
        let (first_bytes, lengths) = LEGACY_NAMES
            .iter()
            .copied()
            .chain(TEXTURE_FUNCTIONS.iter().map(|f| f.0))
            .chain(self.interesting.iter().copied())
            .chain(sampler_params.keys().map(|n| &**n))
            .chain(polyfill::builtins().map(|n| n as &str))
            .filter_map(|n| Some((*n.as_bytes().first()?, n.len())))
            .filter(|&(b, _)| b < 128)
            .fold((0u128, 0u64), |(m, l), (b, n)| {
                (m | 1u128 << b, l | 1u64 << n.min(63))
            });
        let mut scopes: Vec<Vec<Text>> = vec![params];
        // Struct-typed locals and parameters, by scope, for member accesses.
        let mut struct_vars: Vec<HashMap<Text, Text>> = vec![struct_params];
        // The struct a declaration statement declares, and the call depth it started at.
        let mut declaring: Option<(Text, usize)> = None;
        let mut calls: Vec<bool> = Vec::new();
        let mut i = range.start;
        while i < range.end {
            let t = &toks[i];
            let prev = i.checked_sub(1).map(|p| &toks[p]);
            let next = toks.get(i + 1);
            let single = t.single();
            if !self.widened_structs.is_empty() && t.is_ident() {
                if let Some(p) = prev.filter(|p| p.is_ident() || p.is(",")) {
                    let ty = if p.is(",") {
                        declaring
                            .as_ref()
                            .filter(|(_, depth)| *depth == calls.len())
                            .map(|d| d.0.clone())
                    } else {
                        self.cx
                            .structs
                            .contains_key(&p.text)
                            .then(|| p.text.clone())
                    };
                    if let Some(ty) = ty {
                        if p.is_ident() {
                            declaring = Some((ty.clone(), calls.len()));
                        }
                        if let Some(sc) = struct_vars.last_mut() {
                            sc.insert(t.text.clone(), ty);
                        }
                    }
                }
            }
            match single {
                b';' => declaring = None,
                b'{' => {
                    scopes.push(Vec::new());
                    struct_vars.push(HashMap::new());
                }
                b'}' => {
                    scopes.pop();
                    struct_vars.pop();
                }
                // A call whose sampler arguments are passed as texture and sampler: the user's
                // functions, and `textureGather`'s polyfill.
                b'(' => calls.push(prev.is_some_and(|p| {
                    p.is_ident()
                        && (self.s.info.functions.contains(&p.text) || p.is("textureGather"))
                })),
                b')' => {
                    calls.pop();
                }
                _ if t.is("precision") => {
                    while i < range.end && !toks[i].is(";") {
                        self.edits.set(i, "");
                        i += 1;
                    }
                    if i < range.end {
                        self.edits.set(i, "");
                    }
                }
                _ => {}
            }
            if t.is_ident() && !self.widened_structs.is_empty() {
                if prev.is_some_and(|p| p.is(".")) {
                    if let Some((w, start)) = self.widened_member_at(i, &struct_vars) {
                        self.widened_access(i, w, start);
                    }
                } else if next.is_some_and(|n| n.is("(")) {
                    if let Some(members) = self.widened_structs.get(&t.text).cloned() {
                        self.widened_constructor(i, &members);
                    }
                }
            }
            if !t.is_ident() || prev.is_some_and(|p| p.is(".")) {
                i += 1;
                continue;
            }
            // Only names that may need a rewrite matter, declared or used: a local that
            // nobody rewrites can shadow nothing that is rewritten. Most names fail on their
            // first byte.
            let name = &*t.text;
            let first = name.as_bytes()[0];
            if (first >= 128
                || first_bytes & (1u128 << first) == 0
                || lengths & (1u64 << name.len().min(63)) == 0)
                || (!sampler_params.contains_key(name)
                    && !is_legacy_name(name)
                    && polyfill::of(name).is_none()
                    && self.interesting.binary_search(&name).is_err())
            {
                i += 1;
                continue;
            }
            if let Some(p) = polyfill::of(name)
                .filter(|p| !p.optional || self.cx.polyfill_inverse)
                .filter(|_| next.is_some_and(|n| n.is("(")))
            {
                self.edits.set(i, p.name);
                if !self.polyfills.iter().any(|q| q.name == p.name) {
                    self.polyfills.push(p);
                }
                i += 1;
                continue;
            }
            let declares = prev.is_some_and(|p| {
                p.is_ident() && (is_builtin_type(&p.text) || self.struct_names.contains(&p.text))
            });
            if declares {
                if let Some(s) = scopes.last_mut() {
                    s.push(t.text.clone());
                }
                i += 1;
                continue;
            }
            if scopes.iter().any(|s| s.contains(&t.text)) {
                i += 1;
                continue;
            }
            if let Some(u) = self.uniform(name) {
                if self.assigns(i) {
                    self.diags.push(
                        Diagnostic::error("E0324", format!("cannot assign to uniform '{name}'"))
                            .at(t.span, "uniforms are read-only in shaders")
                            .also(u.span, "declared here"),
                    );
                }
            }
            let direct_arg = calls.last() == Some(&true)
                && prev.is_some_and(|p| p.is("(") || p.is(","))
                && next.is_some_and(|n| n.is(",") || n.is(")"));
            if let Some(sty) = sampler_params.get(name) {
                let sname = format!("{name}{}", self.cx.sampler_param_suffix);
                let text = if direct_arg {
                    format!("{name}, {sname}")
                } else {
                    format!("{sty}({name}, {sname})")
                };
                self.edits.set(i, text);
            } else if let Some(smp) = self.cx.samplers.iter().find(|s| s.name == name) {
                let text = if direct_arg {
                    format!("{}, {}", smp.texture_name, smp.sampler_name)
                } else {
                    format!("{}({}, {})", smp.ty, smp.texture_name, smp.sampler_name)
                };
                self.edits.set(i, text);
            } else if let Some(u) = self
                .uniform(name)
                .filter(|u| needs_std140_lowering(&u.ty, &self.cx.structs))
            {
                let indexed = next.is_some_and(|n| n.is("[")) && matches!(u.ty, Ty::Array(..));
                if indexed {
                    let open = i + 1;
                    let close = self.matching[open];
                    self.edits.set(i, format!("{}(int(", at_fn_name(&u.name)));
                    self.edits.set(open, "");
                    self.edits.set(close, "))");
                } else {
                    self.edits.set(
                        i,
                        format!("({})", load_expr(&u.ty, &u.name, &self.cx.structs)),
                    );
                }
            } else if let Some((var, skip)) = self.io_member(i) {
                self.edits.set(i, var.as_str());
                for k in 1..=skip {
                    self.edits.set(i + k, "");
                }
            } else if let Some(x) = self.block_member(i) {
                let skip = member_access(toks, i, x.instance.as_deref(), &x.name).unwrap_or(0);
                for k in 1..=skip {
                    self.edits.set(i + k, "");
                }
                let after = i + skip + 1;
                let indexed =
                    toks.get(after).is_some_and(|n| n.is("[")) && matches!(x.ty, Ty::Array(..));
                if indexed {
                    let close = self.matching[after];
                    self.edits.set(i, format!("{}(int(", x.at_fn()));
                    self.edits.set(after, "");
                    self.edits.set(close, "))");
                } else {
                    self.edits.set(
                        i,
                        format!("({})", load_expr(&x.ty, &x.base(), &self.cx.structs)),
                    );
                }
            } else if name == "gl_FragColor" && stage == Stage::Fragment {
                self.edits.set(i, self.cx.frag_color_name.clone());
            } else if name == "gl_FragDepthEXT" && stage == Stage::Fragment {
                self.edits.set(i, "gl_FragDepth");
            } else if name == "gl_FragData" && stage == Stage::Fragment {
                if let (Some(n), true) = (toks.get(i + 2), i + 3 < toks.len()) {
                    let k = parse_int(&n.text).unwrap_or(0) as u32;
                    if let Some((_, fname)) = self.cx.frag_data_names.iter().find(|d| d.0 == k) {
                        self.edits.set(i, fname.clone());
                        self.edits.set(i + 1, "");
                        self.edits.set(i + 2, "");
                        self.edits.set(i + 3, "");
                    }
                }
            } else if name == "gl_PointSize" && self.s.input.stage == Stage::Vertex {
                self.edits.set(i, POINT_SIZE_VARIABLE);
            } else if name == "gl_PointCoord" && self.s.input.stage == Stage::Fragment {
                self.edits.set(i, "vec2(0.5)");
            } else if name == "gl_VertexID" {
                self.edits.set(i, "int(gl_VertexIndex)");
            } else if matches!(
                name,
                "gl_VertexIndex" | "gl_InstanceIndex" | "gl_SampleID" | "gl_PrimitiveID"
            ) {
                // GLSL declares them `int` (GL_KHR_vulkan_glsl; GLSL 4.60, 7.1); naga's
                // front end, `uint`, which an `int` cannot be given without a conversion.
                self.edits.set(i, format!("int({name})"));
            } else if name == "gl_InstanceID" {
                self.edits.set(i, "int(gl_InstanceIndex)");
                self.diags.push(
                    Diagnostic::warning("W0302", "gl_InstanceID becomes gl_InstanceIndex, which counts from the draw's first instance")
                        .at(t.span, "differs from GL when the first instance (base instance) is not 0"),
                );
            } else if let (Some((modern, shadow)), true) = (
                texture_function(name),
                next.is_some_and(|n| n.is("(")) && !self.s.info.functions.contains(name),
            ) {
                let close = self.matching[i + 1];
                let modern = self.explicit_lod(modern, close);
                if shadow {
                    self.edits.set(i, format!("vec4({modern}"));
                    self.edits.after(close, ")");
                } else {
                    self.edits.set(i, modern);
                }
            } else if name == "subpassLoad"
                && next.is_some_and(|n| n.is("("))
                && !self.s.info.functions.contains(name)
            {
                // A subpass input is a texture read at the fragment's own pixel (see
                // `collect::subpass_texture`): subpassLoad(x) is texelFetch(x, pixel, 0), and
                // subpassLoad(x, sample) of a multisampled one texelFetch(x, pixel, sample).
                let close = self.matching[i + 1];
                let args = crate::lex::arguments(&self.s.toks, i + 1).unwrap_or_default();
                self.edits.set(i, "texelFetch");
                match args.first() {
                    Some(image) if args.len() > 1 => {
                        self.edits.after(image.end, " ivec2(gl_FragCoord.xy),");
                    }
                    _ => self.edits.after(close - 1, ", ivec2(gl_FragCoord.xy), 0"),
                }
            } else if matches!(name, "texture" | "textureProj" | "textureOffset")
                && next.is_some_and(|n| n.is("("))
                && !self.s.info.functions.contains(name)
            {
                let close = self.matching[i + 1];
                let modern = self.explicit_lod(name, close);
                if modern != name {
                    self.edits.set(i, modern);
                }
            }
            i += 1;
        }
    }
}

/// Whether `toks[i]` starts a use of a block's `member`: `instance.member` (the tokens after
/// `i` it takes: 2) or, for a block without an instance name, `member` itself (0).
pub(super) fn member_access(
    toks: &[Token],
    i: usize,
    instance: Option<&str>,
    member: &str,
) -> Option<usize> {
    let t = &toks[i];
    match instance {
        None => t.is(member).then_some(0),
        Some(inst) => (t.is(inst)
            && toks.get(i + 1).is_some_and(|d| d.is("."))
            && toks.get(i + 2).is_some_and(|m| m.is(member)))
        .then_some(2),
    }
}

/// What a value of type `ty` holds for member accesses: a struct, or an array of one.
pub(super) fn struct_holder(ty: &Ty) -> Option<Holder> {
    match ty {
        Ty::Struct(s) => Some(Holder::Struct(s.clone())),
        Ty::Array(e, _) => struct_holder(e),
        _ => None,
    }
}

/// Whether `text` is a floating-point literal (`1.0`, `.5`, `2e3`, `1.0lf`; not hex).
fn is_float_literal(text: &str) -> bool {
    let b = text.as_bytes();
    matches!(b.first(), Some(b'0'..=b'9' | b'.'))
        && !text.starts_with("0x")
        && !text.starts_with("0X")
        && (text.contains('.') || text.contains(['e', 'E']) || text.ends_with(['f', 'F']))
}

/// The component type of a numeric vector type's name (`vec3`: `float`).
fn vector_component(name: &str) -> Option<&'static str> {
    let (component, n) = [
        ("ivec", "int"),
        ("uvec", "uint"),
        ("dvec", "double"),
        ("vec", "float"),
    ]
    .iter()
    .find_map(|(p, c)| Some((*c, name.strip_prefix(p)?)))?;
    matches!(n, "2" | "3" | "4").then_some(component)
}

/// Whether the tokens `arg` are an expression of type `bool` (a scalar): `true`, `false`, a
/// name `lookup` finds declared `bool` (`bvec`, as [`scalar_vector`] says), or a comparison or
/// logical operation outside brackets (below those only `?:`, assignments and the comma bind,
/// and a comparison of vectors is a scalar too), or one in brackets, or a `!` of one.
fn is_scalar_bool<'t>(
    arg: &'t [Token],
    lookup: impl Fn(&'t Token) -> Option<&'static str>,
) -> bool {
    match arg {
        [] => return false,
        [t] => return t.is("true") || t.is("false") || (t.is_ident() && lookup(t) == Some("bvec")),
        _ => {}
    }
    let mut depth = 0usize;
    let mut operator = false;
    for t in arg {
        match t.single() {
            b'(' | b'[' => depth += 1,
            b')' | b']' => depth = depth.saturating_sub(1),
            b'?' | b',' | b'=' if depth == 0 => return false,
            _ => {}
        }
        if depth == 0
            && ["<", ">", "<=", ">=", "==", "!=", "&&", "||", "^^"]
                .iter()
                .any(|op| t.is(op))
        {
            operator = true;
        }
    }
    if operator {
        return true;
    }
    if arg[0].is("(") && crate::lex::closing(arg, 0) == Some(arg.len() - 1) {
        return is_scalar_bool(&arg[1..arg.len() - 1], lookup);
    }
    arg[0].is("!") && is_scalar_bool(&arg[1..], lookup)
}

/// The scalar type stem ([`scalar_vector`]) the innermost of `scopes` that names `name` gives
/// it: `None` where it is no scalar, or not named.
fn scalar_in(scopes: &[HashMap<Text, Option<&'static str>>], name: &Token) -> Option<&'static str> {
    scopes
        .iter()
        .rev()
        .find_map(|sc| sc.get(&name.text))
        .copied()
        .flatten()
}

/// The vector type stem of a scalar type (`float` -> `vec`), for scalar swizzles.
fn scalar_vector(ty: &str) -> Option<&'static str> {
    Some(match ty {
        "float" => "vec",
        "int" => "ivec",
        "uint" => "uvec",
        "bool" => "bvec",
        _ => return None,
    })
}

/// The index of a one-component swizzle (`y`, `g`, `t`: 1).
pub(super) fn component(swizzle: &str) -> Option<usize> {
    let c = swizzle.chars().next().filter(|_| swizzle.len() == 1)?;
    ["xyzw", "rgba", "stpq"].iter().find_map(|set| set.find(c))
}

/// The first token of the postfix expression that ends at `toks[last]` (`a.b[i].c(x)`):
/// names, member accesses, indexing, calls, or one parenthesized expression.
pub(super) fn chain_start(toks: &[Token], matching: &[usize], last: usize) -> usize {
    let mut j = last;
    loop {
        let t = &toks[j];
        if t.is("]") || t.is(")") {
            let open = matching[j];
            if open == usize::MAX || open == 0 {
                return j;
            }
            if t.is(")") && !toks[open - 1].is_ident() {
                return open;
            }
            j = open - 1;
            if t.is("]") {
                continue;
            }
        }
        if j >= 2 && toks[j - 1].is(".") {
            j -= 2;
            continue;
        }
        return j;
    }
}

/// The first token of the body's last statement where it ends in `;` (a `return`, say), so
/// that whether control can fall off the end can be read from it.
pub(super) fn last_statement(toks: &[Token], body: &std::ops::Range<usize>) -> Option<usize> {
    // The last `;` before the closing brace, and the statement it ends.
    let inner = body.start + 1..body.end.saturating_sub(1);
    if inner.is_empty() || !toks[inner.end - 1].is(";") {
        return None;
    }
    let mut k = inner.end - 1;
    while k > inner.start {
        let t = &toks[k - 1];
        if t.is(";") || t.is("{") || t.is("}") {
            break;
        }
        k -= 1;
    }
    Some(k)
}
