//! Emission: each stage's GLSL 450 for naga, written with its source map (declarations
//! glint writes, the user's text with the rewriter's edits).
//!
//! Why one file (some 860 lines): a block's emission (its layout qualifiers, its std140 or
//! explicit-offset padding members, its members as written) writes into the one source map
//! in declaration order, beside the other items it interleaves with; the explicit-offset
//! placement could move to a module of its own if it grows.

use super::*;
use crate::BlockLayout;

impl ProgramCx {
    /// Structs the block needs, inner ones first.
    pub(super) fn struct_order(&self, ty: &Ty, out: &mut Vec<Text>) {
        match ty {
            Ty::Struct(s) => {
                if out.contains(s) {
                    return;
                }
                if let Some(members) = self.structs.get(s) {
                    for (_, t) in members {
                        self.struct_order(t, out);
                    }
                }
                out.push(s.clone());
            }
            Ty::Array(e, _) => self.struct_order(e, out),
            _ => {}
        }
    }

    pub(super) fn emit(
        &self,
        files: &Files,
        stages: &[StageCx],
        si: usize,
        diags: &mut Vec<Diagnostic>,
    ) -> LoweredStage {
        let s = &stages[si];
        let stage = s.input.stage;
        let toks = &s.toks;
        // The lowered text is about the user's, with the uniform block and locations added.
        let mut w = Writer::with_capacity(
            files,
            files.get(s.input.file).text.len() * 5 / 4 + 1024,
            toks.len() + 64,
        );
        let file_start = Span::new(s.input.file, 0, 0);
        w.gen_lines("#version 450", s.version.span.unwrap_or(file_start));

        // Rewrites inside function bodies and initializers.
        let mut edits = Edits::new(toks.len());
        let mut rw = Rewriter::new(self, s, &mut edits, diags);
        rw.plan();
        let workgroup_size_ids = rw.workgroup_size_ids;

        // Built-ins glint defines itself, before anything can call them.
        for p in &rw.polyfills {
            w.gen_lines(p.definition, file_start);
        }
        if let Some(span) = s.info.point_size {
            w.gen_lines(&format!("float {POINT_SIZE_VARIABLE} = 1.0;"), span);
        }

        // Fragment outputs for gl_FragColor / gl_FragData.
        if stage == Stage::Fragment {
            if let Some(span) = s.info.frag_color {
                w.gen_lines(
                    &format!("layout(location = 0) out vec4 {};", self.frag_color_name),
                    span,
                );
            }
            for (k, name) in &self.frag_data_names {
                if let Some(span) = s.info.frag_data.iter().find(|d| d.0 == *k).map(|d| d.1) {
                    w.gen_lines(&format!("layout(location = {k}) out vec4 {name};"), span);
                }
            }
        }

        let has_uniforms = !s.info.uniforms.is_empty();
        let first_uniform_item = s.info.uniforms.iter().map(|u| u.item).min();
        // Structs emitted with the uniform block, so their own definitions later are dropped.
        let mut injected: HashSet<Text> = HashSet::new();
        let mut emitted: HashSet<Text> = HashSet::new();
        let mut needed = Vec::new();
        if has_uniforms {
            for u in &self.uniforms {
                self.struct_order(&u.ty, &mut needed);
            }
            for name in &needed {
                let defined_before = s
                    .info
                    .structs
                    .iter()
                    .any(|d| d.0 == *name && Some(d.2) < first_uniform_item);
                if !defined_before {
                    injected.insert(name.clone());
                }
            }
        }

        // What `layout(std140) buffer;` makes of later buffer blocks without a packing of
        // their own (uniform blocks are std140 whatever the default says: shared and
        // packed lay out as std140 does, as glslang lays them out).
        let mut buffer_packing = "std430";
        for (idx, item) in s.items.iter().enumerate() {
            if Some(idx) == first_uniform_item {
                self.emit_uniform_section(&mut w, &needed, &injected, &mut emitted, file_start);
            }
            match item {
                Item::Empty(_) | Item::Precision(_) => {}
                Item::QualifierOnly(q, _) if collect::is_default_block_layout(q) => {
                    if q.storage() == Some(Storage::Buffer) {
                        for (k, _, _) in &q.layout {
                            match &**k {
                                "std140" | "shared" | "packed" => buffer_packing = "std140",
                                "std430" => buffer_packing = "std430",
                                _ => {}
                            }
                        }
                    }
                }
                Item::QualifierOnly(q, r) => {
                    if q.other.iter().any(|&i| toks[i].is("invariant")) {
                        diags.push(
                            Diagnostic::warning(
                                "W0301",
                                "'invariant' is dropped: naga does not keep it",
                            )
                            .at(tok_span(toks, r), "ignored"),
                        );
                    } else if let Some(&(_, _, at)) = q
                        .layout
                        .iter()
                        .find(|l| &*l.0 == "early_fragment_tests")
                        .filter(|_| q.layout.len() == 1)
                    {
                        // WebGPU has no way to ask for the depth and stencil tests before the
                        // fragment shader (GLSL 4.60, 4.4.1.3); an implementation runs them
                        // early where the shader cannot tell.
                        diags.push(
                            Diagnostic::warning(
                                "W0308",
                                "'early_fragment_tests' is dropped: WebGPU has no way to ask for the depth and stencil tests before the fragment shader",
                            )
                            .at(toks[at].span, "ignored")
                            .note("a shader that writes storage or images and relies on fragments the depth test rejects not running must test the depth itself (read the depth texture)"),
                        );
                    } else {
                        emit_range(&mut w, toks, r.clone(), &edits);
                    }
                }
                Item::Struct(def) => {
                    let skip = def.name.as_ref().is_some_and(|n| injected.contains(&n.0));
                    if !skip {
                        emit_range(&mut w, toks, def.range.start..item.range().end, &edits);
                    }
                }
                Item::Var(var) => self.emit_var(&mut w, s, si, idx, var, &edits, &injected),
                Item::Block(b) => {
                    let cx = BlockCx {
                        si,
                        idx,
                        buffer_packing,
                    };
                    self.emit_block(&mut w, s, cx, b, &edits, &mut emitted, diags);
                }
                Item::Function(f) => {
                    emit_range(&mut w, toks, f.range.clone(), &edits);
                }
            }
        }
        if has_uniforms && first_uniform_item.is_none() {
            self.emit_uniform_section(&mut w, &needed, &injected, &mut emitted, file_start);
        }
        let (source, map) = w.finish();
        LoweredStage {
            stage,
            file: s.input.file,
            version: s.version,
            source,
            map,
            clip_distances: s.clip_distances(),
            workgroup_size_ids,
        }
    }

    /// Layout-identical structs for the structs in `needed` that need lowering, and their
    /// converters; each once per stage.
    pub(super) fn emit_std140_structs(
        &self,
        w: &mut Writer,
        needed: &[Text],
        emitted: &mut HashSet<Text>,
        fallback: Span,
    ) {
        for name in needed {
            let span = self.struct_home.get(name).map_or(fallback, |h| h.1);
            let ty = Ty::Struct(name.clone());
            if !needs_std140_lowering(&ty, &self.structs) || !emitted.insert(name.clone()) {
                continue;
            }
            let members = &self.structs[name];
            let shadow = std140_struct_name(name);
            let pad = std140_padding(members.iter().map(|(_, t)| t), &self.structs);
            let mut next_pad = 0;
            let mut body = String::new();
            for (k, (m, t)) in members.iter().enumerate() {
                body.push_str("    ");
                pad.declare(k, &mut next_pad, &mut body);
                std140_storage(t, &self.structs).declare_into(m, &mut body);
                body.push_str(";\n");
            }
            if pad.after > 0 {
                body.push_str("    ");
                pad.declare(members.len(), &mut next_pad, &mut body);
                body.push('\n');
            }
            w.gen_lines(&format!("struct {shadow} {{\n{body}}};"), span);
            // Member by member: naga gives arrays inside structs the std140 stride, so a
            // constructor's `float[2](...)` would not have the member's type.
            let mut body = Vec::new();
            // A widened member (matCx2 declared matCx3) takes its value converted.
            let widen = |t: &Ty, e: String| match widened_member(t) {
                Some(w) => format!("{w}({e})"),
                None => e,
            };
            for (m, t) in members {
                match t {
                    Ty::Array(e, n) if needs_std140_lowering(t, &self.structs) => {
                        for i in 0..*n {
                            let load =
                                load_element(e, &format!("v.{m}"), &i.to_string(), &self.structs);
                            body.push(format!("    r.{m}[{i}] = {};", widen(e, load)));
                        }
                    }
                    _ => body.push(format!(
                        "    r.{m} = {};",
                        widen(t, load_expr(t, &format!("v.{m}"), &self.structs))
                    )),
                }
            }
            w.gen_lines(
                &format!(
                    "{name} {}({shadow} v) {{\n    {name} r;\n{}\n    return r;\n}}",
                    load_fn_name(name),
                    body.join("\n")
                ),
                span,
            );
        }
    }

    /// `ElemTy at(int i)` for a lowered array, so `a[i]` reads one element.
    pub(super) fn emit_at_fn(
        &self,
        w: &mut Writer,
        ty: &Ty,
        base: &str,
        name: impl FnOnce() -> String,
        span: Span,
    ) {
        if let (true, Ty::Array(e, _)) = (needs_std140_lowering(ty, &self.structs), ty) {
            w.gen_lines(
                &format!(
                    "{e} {}(int i) {{\n    return {};\n}}",
                    name(),
                    load_element(e, base, "i", &self.structs)
                ),
                span,
            );
        }
    }

    pub(super) fn emit_uniform_section(
        &self,
        w: &mut Writer,
        needed: &[Text],
        injected: &HashSet<Text>,
        emitted: &mut HashSet<Text>,
        fallback: Span,
    ) {
        // User structs the block needs but this stage has not defined yet.
        for name in needed {
            let span = self.struct_home.get(name).map_or(fallback, |h| h.1);
            if injected.contains(name) {
                let members = &self.structs[name];
                let body: Vec<String> = members
                    .iter()
                    .map(|(m, t)| {
                        format!("    {};", widened_member(t).unwrap_or(t.clone()).declare(m))
                    })
                    .collect();
                w.gen_lines(&format!("struct {name} {{\n{}\n}};", body.join("\n")), span);
            }
        }
        self.emit_std140_structs(w, needed, emitted, fallback);
        let binding = self.uniform_binding.unwrap_or(0);
        w.gen_lines(
            &format!(
                "layout(std140, set = 0, binding = {binding}) uniform {} {{",
                self.block_name
            ),
            self.uniforms.first().map_or(fallback, |u| u.span),
        );
        let mut line = String::new();
        let pad = std140_padding(self.uniforms.iter().map(|u| &u.ty), &self.structs);
        let mut next_pad = 0;
        for (k, u) in self.uniforms.iter().enumerate() {
            line.clear();
            pad.declare(k, &mut next_pad, &mut line);
            u.storage.declare_into(&u.name, &mut line);
            line.push(';');
            w.gen_line("    ", &line, u.span);
        }
        w.gen_lines("};", self.uniforms.first().map_or(fallback, |u| u.span));
        for u in &self.uniforms {
            self.emit_at_fn(w, &u.ty, &u.name, || at_fn_name(&u.name), u.span);
        }
    }

    #[allow(clippy::too_many_arguments)]
    pub(super) fn emit_var(
        &self,
        w: &mut Writer,
        s: &StageCx,
        si: usize,
        idx: usize,
        var: &VarDecl,
        edits: &Edits,
        injected: &HashSet<Text>,
    ) {
        if builtin_redeclaration(var, s.input.stage) {
            return;
        }
        let toks = &s.toks;
        match var.quals.storage() {
            Some(Storage::Uniform) => {
                // A struct defined inside a uniform declaration lives on without it.
                if let Some(def) = &var.ty.def {
                    if def.name.as_ref().is_some_and(|n| !injected.contains(&n.0)) {
                        emit_range(w, toks, def.range.clone(), edits);
                        w.gen(";", toks[def.range.start].span);
                    }
                }
                for d in &var.decls {
                    let Some(smp) = self.samplers.iter().find(|x| *x.name == *d.name) else {
                        continue;
                    };
                    let (tex_ty, cmp) = split_sampler(&smp.ty).expect("checked in collect");
                    let span = toks[d.name_tok].span;
                    w.gen_lines(
                        &format!(
                            "layout(set = {}, binding = {}) uniform {tex_ty} {};\nlayout(set = {}, binding = {}) uniform {} {};",
                            smp.set,
                            smp.texture_binding,
                            smp.texture_name,
                            smp.set,
                            smp.sampler_binding,
                            if cmp { "samplerShadow" } else { "sampler" },
                            smp.sampler_name
                        ),
                        span,
                    );
                }
                self.emit_resources(w, s, idx, var);
            }
            Some(Storage::Attribute | Storage::Varying | Storage::In | Storage::Out) => {
                let start = toks[var.range.start].span;
                let stage = s.input.stage;
                let dropped = |d: &IoDecl| {
                    stage == Stage::Fragment && !d.output && self.dropped_inputs.contains(&d.name)
                };
                for io in s.info.io.iter().filter(|d| d.item == idx && !dropped(d)) {
                    self.emit_io(w, s, si, io, &var.quals, &[], start);
                }
            }
            _ => emit_range(w, toks, var.range.clone(), edits),
        }
    }

    /// A std140 buffer block's members that WGSL cannot lay out so (arrays of scalars and
    /// 2-vectors, and what holds them: WGSL's storage layout has no 16-byte stride for them,
    /// and glint lowers such members in uniform blocks only): E0337 at each.
    fn check_std140_buffer(&self, s: &StageCx, b: &BlockDecl, diags: &mut Vec<Diagnostic>) {
        for m in &b.members {
            for d in &m.decls {
                let Ok(ty) = s.resolve(&m.ty, &d.array) else {
                    continue;
                };
                if needs_std140_lowering(&ty, &self.structs) {
                    diags.push(
                        Diagnostic::error(
                            "E0337",
                            format!(
                                "'{}' ({ty}) in the std140 buffer block '{}' has no WGSL layout",
                                d.name, b.name
                            ),
                        )
                        .at(s.toks[d.name_tok].span, "std140 gives it 16 bytes an element")
                        .note("WGSL's storage buffers lay such arrays out as std430 does: declare the block std430 (and lay the data out so), or store vec4 elements"),
                    );
                }
            }
        }
    }

    /// The separate textures, samplers and storage images item `idx` declares, as written
    /// but for their set and binding (the program's) and precision (which naga does not
    /// take): `layout(rgba8, set = 0, binding = 2) uniform writeonly image2D img;`; a subpass
    /// input as its texture.
    fn emit_resources(&self, w: &mut Writer, s: &StageCx, idx: usize, var: &VarDecl) {
        let toks = &s.toks;
        for r in s.info.resources.iter().filter(|r| r.item == idx) {
            let Some(res) = self.resources.iter().find(|x| *x.name == *r.name) else {
                continue;
            };
            let mut layout: Vec<String> = var
                .quals
                .layout
                .iter()
                // A subpass input's attachment index names nothing in WebGPU.
                .filter(|(k, _, _)| !matches!(&**k, "binding" | "set" | "input_attachment_index"))
                .map(|(k, v, _)| match v {
                    Some(v) => format!("{k} = {}", token_text(&toks[v.clone()])),
                    None => k.to_string(),
                })
                .collect();
            layout.push(format!("set = {}, binding = {}", res.set, res.binding));
            let mut text = format!("layout({}) uniform ", layout.join(", "));
            text.push_str(&memory_qualifiers(toks, &var.quals));
            let qualifiers = text.len();
            text.push_str(&format!("{} {};", r.ty, r.name));
            w.gen_lines("", toks[var.range.start].span);
            w.gen(&text[..qualifiers], toks[var.range.start].span);
            w.gen(&text[qualifiers..], r.span);
            w.gen_lines("", r.span);
        }
    }

    /// A stage input or output on its own line: `layout(location = 2) flat out vec3 n;`, with
    /// the qualifiers of `quals` and `more` (an interface block's and its member's).
    #[allow(clippy::too_many_arguments)]
    pub(super) fn emit_io(
        &self,
        w: &mut Writer,
        s: &StageCx,
        si: usize,
        io: &IoDecl,
        quals: &parse::Qualifiers,
        more: &[&parse::Qualifiers],
        decl_start: Span,
    ) {
        let toks = &s.toks;
        let l = self.locations[si].get(&io.name).copied().unwrap_or(0);
        // What follows the location: the other layout qualifiers, interpolation, `in`/`out`.
        let mut tail = String::with_capacity(32);
        let all = std::iter::once(quals).chain(more.iter().copied());
        for (k, v, _) in all.clone().flat_map(|q| &q.layout) {
            if &**k == "location" || &**k == "index" && !s.info.dual_source {
                continue;
            }
            tail.push_str(", ");
            tail.push_str(k);
            if let Some(r) = v {
                tail.push_str(" = ");
                for t in &toks[r.clone()] {
                    tail.push_str(&t.text);
                }
            }
        }
        tail.push(')');
        if let Some(i) = &io.interpolation {
            tail.push(' ');
            tail.push_str(i);
        } else if io.output
            && s.input.stage == Stage::Vertex
            && matches!(io.ty.scalar(), Some(Scalar::Int | Scalar::Uint))
        {
            // GLSL asks `flat` of the fragment input only (GLSL 4.60, 4.5); WGSL of both
            // sides of an integer varying, and the vertex output's interpolation is no
            // other.
            tail.push_str(" flat");
        }
        for &o in all.flat_map(|q| &q.other) {
            tail.push(' ');
            tail.push_str(&toks[o].text);
        }
        tail.push_str(if io.output { " out " } else { " in " });
        let qualified = |location: u32, out: &mut String| {
            out.push_str("layout(location = ");
            push_u32(out, location);
            out.push_str(&tail);
        };
        if let Ty::Matrix(c, r) = io.ty {
            // naga takes no matrix between stages or from vertex buffers: one vector a column
            // at consecutive locations, and the matrix a private variable copied from or to
            // them in main ([`matrix_io_copies`]).
            let mut out = String::new();
            for k in 0..u32::from(c) {
                qualified(l + k, &mut out);
                out.push_str(&format!("vec{r} {};\n", matrix_column(&io.name, k)));
            }
            io.ty.declare_into(&io.name, &mut out);
            out.push(';');
            w.gen_lines(&out, io.span);
            return;
        }
        let mut text = String::with_capacity(64);
        qualified(l, &mut text);
        let qualifiers = text.len();
        io.ty.declare_into(&io.name, &mut text);
        text.push(';');
        w.gen_lines("", decl_start);
        w.gen(&text[..qualifiers], decl_start);
        w.gen(&text[qualifiers..], io.span);
        w.gen_lines("", io.span);
    }

    #[allow(clippy::too_many_arguments)]
    pub(super) fn emit_block(
        &self,
        w: &mut Writer,
        s: &StageCx,
        cx: BlockCx,
        b: &BlockDecl,
        edits: &Edits,
        emitted: &mut HashSet<Text>,
        diags: &mut Vec<Diagnostic>,
    ) {
        let BlockCx {
            si,
            idx,
            buffer_packing,
        } = cx;
        let toks = &s.toks;
        if &*b.name == "gl_PerVertex" {
            return;
        }
        if matches!(b.quals.storage(), Some(Storage::In | Storage::Out)) {
            // Each member on its own, in the order collect_io_block numbered them.
            let start = toks[b.range.start].span;
            let decls = b
                .members
                .iter()
                .flat_map(|m| m.decls.iter().map(move |_| m));
            for (k, m) in decls.enumerate() {
                if let Some(io) = s.info.io.iter().find(|d| d.item == idx && d.decl == k) {
                    self.emit_io(w, s, si, io, &b.quals, &[&m.quals], start);
                }
            }
            return;
        }
        let mut needed = Vec::new();
        for x in self.block_members.iter().filter(|x| *x.block == *b.name) {
            self.struct_order(&x.ty, &mut needed);
        }
        self.emit_std140_structs(w, &needed, emitted, toks[b.name_tok].span);
        let info = self
            .blocks
            .iter()
            .find(|x| x.info.name == *b.name)
            .map(|x| &x.info);
        let Some(info) = info else { return };
        let mut layout: Vec<String> = b
            .quals
            .layout
            .iter()
            .filter(|(k, _, _)| {
                !matches!(
                    &**k,
                    "binding" | "set" | "shared" | "packed" | "std140" | "column_major"
                )
            })
            .map(|(k, v, _)| match v {
                Some(r) => format!("{k} = {}", token_text(&toks[r.clone()])),
                None => k.to_string(),
            })
            .collect();
        if info.push_constant && !layout.iter().any(|l| l == "std430") {
            // Vulkan's GLSL lays push constants out std430 by default, as glslang does.
            let explicit_std140 = b.quals.layout.iter().any(|(k, _, _)| &**k == "std140");
            layout.insert(0, if explicit_std140 { "std140" } else { "std430" }.into());
        } else if !info.buffer && !layout.iter().any(|l| l == "std430") {
            layout.insert(0, "std140".into());
        } else if info.buffer && !layout.iter().any(|l| l == "std430" || l == "std140") {
            let explicit_std140 = b
                .quals
                .layout
                .iter()
                .any(|(k, _, _)| matches!(&**k, "shared" | "packed" | "std140"));
            let packing = if explicit_std140 {
                "std140"
            } else {
                buffer_packing
            };
            if packing == "std140" {
                self.check_std140_buffer(s, b, diags);
            }
            layout.insert(0, packing.into());
        }
        if !info.push_constant {
            layout.push(format!("set = {}, binding = {}", info.set, info.binding));
        }
        let span = toks[b.name_tok].span;
        w.gen_lines("", span);
        // Memory qualifiers naga takes (`readonly buffer`: WGSL's `var<storage, read>`) stay;
        // `coherent` and `volatile` go (WGSL's storage is coherent, and naga knows neither).
        let memory = memory_qualifiers(toks, &b.quals);
        w.gen(
            &format!(
                "layout({}) {memory}{} ",
                layout.join(", "),
                if info.buffer { "buffer" } else { "uniform" }
            ),
            toks[b.range.start].span,
        );
        let lowered = |m: &str| {
            self.block_members
                .iter()
                .find(|x| *x.block == *b.name && *x.name == *m)
        };
        let relaid = b.quals.storage() == Some(Storage::Uniform)
            && b.members
                .iter()
                .flat_map(|m| &m.decls)
                .any(|d| lowered(&d.name).is_some());
        let explicit = b
            .members
            .iter()
            .any(|m| m.quals.layout_value("offset").is_some());
        if explicit {
            let packing = if layout.iter().any(|l| l == "std430") {
                BlockLayout::Std430
            } else {
                BlockLayout::Std140
            };
            if relaid {
                diags.push(
                    Diagnostic::error(
                        "E0340",
                        format!("block '{}' places members with layout(offset = N) and holds members glint lays out again for WGSL's std140 (arrays of scalars or 2-vectors, structs of them)", b.name),
                    )
                    .at(span, "this block")
                    .note("give the block either explicit offsets or such members, not both: move one kind into a block of its own"),
                );
                return;
            }
            self.emit_explicit_offsets(w, s, b, &info.members, packing, edits, diags);
            return;
        }
        if !relaid {
            // The rest of the block as written, from its name on.
            emit_range(w, toks, b.name_tok..b.range.end, edits);
            return;
        }
        w.token(&toks[b.name_tok]);
        w.gen(" {", span);
        let pad = std140_padding(info.members.iter().map(|(_, t)| t), &self.structs);
        let mut next_pad = 0;
        let mut k = 0;
        for m in &b.members {
            for d in &m.decls {
                let dspan = toks[d.name_tok].span;
                let mut padding = String::new();
                pad.declare(k, &mut next_pad, &mut padding);
                k += 1;
                match lowered(&d.name) {
                    Some(x) => {
                        let decl = std140_storage(&x.ty, &self.structs).declare(&x.name);
                        w.gen_lines(&format!("    {padding}{decl};"), dspan);
                    }
                    None => {
                        w.gen_lines("", dspan);
                        if !toks[m.range.start].first {
                            w.gen("    ", dspan);
                        }
                        if !padding.is_empty() {
                            w.gen(&padding, dspan);
                        }
                        emit_range(w, toks, m.quals.range.start..m.ty.range.end, edits);
                        emit_range(w, toks, d.range.clone(), edits);
                        w.gen(";", dspan);
                    }
                }
            }
        }
        w.gen_lines("", span);
        let close = b
            .instance
            .as_ref()
            .map_or(b.range.end - 2, |i| i.range.start - 1);
        emit_range(w, toks, close..b.range.end, edits);
        for x in self.block_members.iter().filter(|x| *x.block == *b.name) {
            self.emit_at_fn(w, &x.ty, &x.base(), || x.at_fn(), span);
        }
    }
}

/// The largest `layout(offset = N)` glint pads up to (WebGPU's default `maxUniformBufferBindingSize`).
const MAX_EXPLICIT_OFFSET: u32 = 65536;

impl ProgramCx {
    /// A block's members from its name on, members placed with `layout(offset = N)` (GLSL
    /// 4.60, 4.4.5; Vulkan's push constants split between stages) preceded by the padding
    /// members that put them there, the qualifier dropped (naga's front end has none). The
    /// offset must be a multiple of the member's alignment and not before the end of the
    /// member before it (as glslang requires): E0340 otherwise.
    #[allow(clippy::too_many_arguments)]
    fn emit_explicit_offsets(
        &self,
        w: &mut Writer,
        s: &StageCx,
        b: &BlockDecl,
        members: &[(String, Ty)],
        packing: BlockLayout,
        edits: &Edits,
        diags: &mut Vec<Diagnostic>,
    ) {
        let toks = &s.toks;
        let open = b.members.first().map_or(b.range.end - 2, |m| m.range.start);
        emit_range(w, toks, b.name_tok..open, edits);
        let mut end = 0u32;
        let mut next_pad = 0u32;
        let mut k = 0;
        for m in &b.members {
            let offset = m.quals.layout_value("offset").map(|r| {
                (
                    s.layout_u32(&m.quals, "offset", u32::MAX / 2, diags),
                    tok_span(toks, r),
                )
            });
            let mut from = m.range.start;
            for (j, d) in m.decls.iter().enumerate() {
                let ty = members.get(k).map(|x| &x.1);
                k += 1;
                let Some(ty) = ty else { continue };
                let (align, size) = crate::types::align_size(ty, packing, &self.structs);
                let natural = end.div_ceil(align.max(1)) * align.max(1);
                let mut at = natural;
                if let (0, Some((Some(n), span))) = (j, offset) {
                    if n % align.max(1) != 0 || n < natural || n > MAX_EXPLICIT_OFFSET {
                        let why = if n > MAX_EXPLICIT_OFFSET {
                            format!("glint places members up to byte {MAX_EXPLICIT_OFFSET} (a uniform binding's default limit in WebGPU)")
                        } else if n % align.max(1) != 0 {
                            format!(
                                "'{}' ({ty}) is aligned to {align} bytes in {}",
                                d.name,
                                packing.name()
                            )
                        } else {
                            format!("the member before it ends at byte {end}")
                        };
                        diags.push(
                            Diagnostic::error(
                                "E0340",
                                format!("layout(offset = {n}) cannot place '{}': {why}", d.name),
                            )
                            .at(span, "this offset")
                            .note(format!("the next offset it may have is {natural}")),
                        );
                    } else {
                        // Floats to a 16-byte boundary, vec4s, then floats (each lands right
                        // after the one before: 4- and 16-byte aligned in both layouts).
                        let mut padding = String::new();
                        let mut pad_at = end;
                        while pad_at < n {
                            let ty = if pad_at.is_multiple_of(16) && n - pad_at >= 16 {
                                "vec4"
                            } else {
                                "float"
                            };
                            padding.push_str(&format!(
                                "{ty} {}{next_pad}; ",
                                crate::types::OFFSET_PADDING_PREFIX
                            ));
                            next_pad += 1;
                            pad_at += if ty == "vec4" { 16 } else { 4 };
                        }
                        w.gen(&padding, toks[d.name_tok].span);
                        at = n;
                    }
                    // The declaration without its layout qualifier.
                    let q = m.quals.layout_ranges.last().map_or(from, |r| r.end);
                    emit_range(
                        w,
                        toks,
                        from..m.quals.layout_ranges.first().map_or(from, |r| r.start),
                        edits,
                    );
                    from = q;
                }
                end = at.saturating_add(size);
            }
            emit_range(w, toks, from..m.range.end, edits);
        }
        emit_range(
            w,
            toks,
            b.members.last().map_or(open, |m| m.range.end)..b.range.end,
            edits,
        );
    }
}

/// Where a block stands: its stage, its item, and the buffer packing the default layouts
/// before it give.
#[derive(Clone, Copy)]
pub(super) struct BlockCx {
    si: usize,
    idx: usize,
    buffer_packing: &'static str,
}

pub(super) fn emit_range(w: &mut Writer, toks: &[Token], r: std::ops::Range<usize>, edits: &Edits) {
    let mut i = r.start;
    while i < r.end {
        let Some(e) = edits.get(i) else {
            // A run of tokens left as they are.
            let mut j = i + 1;
            while j < r.end && edits.get(j).is_none() {
                j += 1;
            }
            while i < j {
                i += w.tokens(&toks[i..j]);
            }
            continue;
        };
        if !e.prepend.is_empty() {
            let mut p: Vec<&(usize, String)> = e.prepend.iter().collect();
            p.sort_by_key(|x| std::cmp::Reverse(x.0));
            let text: String = p.iter().map(|x| x.1.as_str()).collect();
            w.gen(&text, toks[i].span);
        }
        match &e.replace {
            Some(t) => w.replace(&toks[i], t),
            None => w.token(&toks[i]),
        }
        if let Some(a) = &e.append {
            w.gen(a, toks[i].span);
        }
        i += 1;
    }
}

/// The vector glint declares for column `k` of a matrix input or output: `m__c0`.
pub(super) fn matrix_column(name: &str, k: u32) -> String {
    let mut s = String::with_capacity(name.len() + 5);
    s.push_str(name);
    s.push_str("__c");
    push_u32(&mut s, k);
    s
}

/// The tokens' text run together: a layout value (`binding = N + 1`).
fn token_text(toks: &[Token]) -> String {
    toks.iter().map(|t| &*t.text).collect()
}

/// The memory qualifiers of a block's `quals` that naga's GLSL front end takes, each followed
/// by a space: `readonly`, `restrict`, and `writeonly` but on a buffer block (WGSL's storage
/// buffers are read or read-write; GLSL forbids reading a `writeonly` one, so read-write
/// means the same).
fn memory_qualifiers(toks: &[Token], quals: &Qualifiers) -> String {
    let buffer = quals.storage() == Some(Storage::Buffer);
    quals
        .other
        .iter()
        .map(|&i| &*toks[i].text)
        .filter(|q| matches!(*q, "readonly" | "restrict") || (*q == "writeonly" && !buffer))
        .map(|q| format!("{q} "))
        .collect()
}
