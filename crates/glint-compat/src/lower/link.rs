//! Linking: the decisions that span both stages (the default block, bindings, locations,
//! generated names) and the link errors.

use super::*;

impl ProgramCx {
    pub(super) fn new(stages: &[StageCx], options: &Options) -> Self {
        let vertex = stages.iter().find(|s| s.input.stage == Stage::Vertex);
        let clip_remap = vertex.is_some_and(|v| match options.clip_space {
            ClipSpace::Gl => true,
            ClipSpace::Native => false,
            ClipSpace::Auto => v.version.is_es() || v.version.number < 440,
        } && v.info.writes_position);
        let mut cx = ProgramCx {
            polyfill_inverse: options.polyfill_inverse,
            uniforms: Vec::new(),
            uniform_binding: None,
            block_name: String::new(),
            instance_name: String::new(),
            blocks: Vec::new(),
            samplers: Vec::new(),
            resources: Vec::new(),
            dropped_inputs: HashSet::new(),
            vertex_inputs: Vec::new(),
            varyings: Vec::new(),
            fragment_outputs: Vec::new(),
            locations: vec![HashMap::new(); stages.len()],
            block_members: Vec::new(),
            structs: Structs::new(),
            struct_home: HashMap::new(),
            frag_color_name: String::new(),
            frag_data_names: Vec::new(),
            clip_remap,
            generated: Vec::new(),
            sampler_param_suffix: String::new(),
        };
        cx.block_name = cx.fresh(stages, "Uniforms");
        cx.instance_name = cx.fresh(stages, "uniforms");
        cx.frag_color_name = cx.fresh(stages, "fragColor");
        cx.sampler_param_suffix = "_sampler".into();
        cx
    }

    /// `base`, or `base_`, `base__`, ... : a name no user identifier and no earlier generated
    /// name has.
    pub(super) fn fresh(&mut self, stages: &[StageCx], base: &str) -> String {
        let mut name = base.to_string();
        while self.is_taken(stages, &name) {
            name.push('_');
        }
        self.generated.push(name.clone());
        name
    }

    pub(super) fn is_taken(&self, stages: &[StageCx], name: &str) -> bool {
        self.generated.iter().any(|g| g == name)
            || stages
                .iter()
                .any(|s| s.toks.iter().any(|t| t.is_ident() && t.is(name)))
    }

    pub(super) fn link(&mut self, stages: &[StageCx], diags: &mut Vec<Diagnostic>) {
        // Structs of both stages.
        for (si, s) in stages.iter().enumerate() {
            for (name, members, _, span) in &s.info.structs {
                match self.structs.get(name) {
                    Some(existing) if existing != members => {
                        let (hs, hspan) = self.struct_home[name];
                        let _ = hs;
                        diags.push(
                            Diagnostic::error(
                                "E0401",
                                format!("struct '{name}' is defined differently in the two stages"),
                            )
                            .at(*span, "this definition")
                            .also(hspan, "differs from this one"),
                        );
                    }
                    Some(_) => {}
                    None => {
                        self.structs.insert(name.clone(), members.clone());
                        self.struct_home.insert(name.clone(), (si, *span));
                    }
                }
            }
        }
        for s in stages {
            for (block, instance, members) in &s.info.blocks {
                for (name, ty, _) in members {
                    let known = self
                        .block_members
                        .iter()
                        .any(|m| m.block == *block && m.name == *name);
                    if !known && needs_std140_lowering(ty, &self.structs) {
                        self.block_members.push(BlockMember {
                            block: block.clone(),
                            instance: instance.clone(),
                            name: name.clone(),
                            ty: ty.clone(),
                        });
                    }
                }
            }
        }
        // The default block: vertex stage first, then what only later stages declare.
        let mut order: Vec<usize> = (0..stages.len()).collect();
        order.sort_by_key(|&i| stages[i].input.stage);
        // Uniform name -> index in `self.uniforms` (a program may declare thousands).
        let mut by_name: HashMap<String, usize> = self
            .uniforms
            .iter()
            .enumerate()
            .map(|(i, u)| (u.name.clone(), i))
            .collect();
        for &si in &order {
            let s = &stages[si];
            for u in &s.info.uniforms {
                if let Some(existing) = by_name.get(u.name.as_str()).map(|&i| &mut self.uniforms[i])
                {
                    if existing.ty != u.ty {
                        diags.push(
                            Diagnostic::error(
                                "E0402",
                                format!(
                                    "uniform '{}' is declared {} in one stage and {} in another",
                                    u.name, existing.ty, u.ty
                                ),
                            )
                            .at(u.span, format!("declared {} here", u.ty))
                            .also(existing.span, format!("declared {} here", existing.ty)),
                        );
                    } else {
                        add_stage(&mut existing.stages, s.input.stage);
                    }
                    continue;
                }
                by_name.insert(u.name.to_string(), self.uniforms.len());
                self.uniforms.push(Uniform {
                    name: u.name.as_str().to_owned(),
                    storage: std140_storage(&u.ty, &self.structs),
                    ty: u.ty.clone(),
                    default: u.init.clone(),
                    stages: vec![s.input.stage],
                    span: u.span,
                });
            }
        }
        // Bindings (set, binding): explicit ones are kept as written; the default block takes
        // set 0, binding 0 when free, then user blocks (in their set), then each sampler's
        // texture and sampler (in set 0).
        let mut used: HashSet<(u32, u32)> = HashSet::new();
        for &si in &order {
            let s = &stages[si];
            for item in &s.items {
                if let Item::Block(b) = item {
                    // Only uniform and buffer blocks take bindings (stage input and output
                    // blocks became variables of their own).
                    if &*b.name == "gl_PerVertex"
                        || !matches!(b.quals.storage(), Some(Storage::Uniform | Storage::Buffer))
                    {
                        continue;
                    }
                    let push_constant = b.quals.layout.iter().any(|l| &*l.0 == "push_constant");
                    let explicit = s.layout_u32(&b.quals, "binding", MAX_BINDING, diags);
                    let set = s.layout_u32(&b.quals, "set", MAX_SET, diags).unwrap_or(0);
                    let members: Vec<(String, Ty)> = s
                        .info
                        .blocks
                        .iter()
                        .chain(&s.info.buffer_blocks)
                        .find(|x| x.0 == b.name)
                        .map(|x| {
                            x.2.iter()
                                .map(|(n, t, _)| (n.as_str().to_owned(), t.clone()))
                                .collect()
                        })
                        .unwrap_or_default();
                    if let Some(e) = self.blocks.iter_mut().find(|e| e.info.name == *b.name) {
                        // One block of a program, however many stages declare it (GLSL 4.60,
                        // 4.3.9): the same members, of the same types, in the same order.
                        let is_uniform = !e.info.buffer;
                        if is_uniform && e.info.members != members {
                            diags.push(
                                Diagnostic::error(
                                    "E0408",
                                    format!(
                                        "uniform block '{}' has different members in the two stages",
                                        b.name
                                    ),
                                )
                                .at(s.toks[b.name_tok].span, "this declaration")
                                .also(e.info.span, "differs from this one")
                                .note("every stage that declares a block needs the same members, of the same types, in the same order"),
                            );
                        }
                        add_stage(&mut e.info.stages, s.input.stage);
                        // One block, one place: the stages that place it agree (GLSL 4.60,
                        // 4.4.5: a binding given in one stage binds the block in all).
                        let placed = |set: u32, b: Option<u32>| match b {
                            Some(b) => format!("set {set}, binding {b}"),
                            None => format!("set {set}"),
                        };
                        let differs = set != e.info.set
                            || matches!((explicit, e.explicit), (Some(a), Some(b)) if a != b);
                        if differs {
                            diags.push(
                                Diagnostic::error(
                                    "E0409",
                                    format!(
                                        "block '{}' is at {} in one stage and {} in another",
                                        b.name,
                                        placed(e.info.set, e.explicit),
                                        placed(set, explicit)
                                    ),
                                )
                                .at(s.toks[b.name_tok].span, "this declaration")
                                .also(e.info.span, "and this one")
                                .note("give the block the same layout(set, binding) in every stage, or in one of them only"),
                            );
                        }
                        if e.explicit.is_none() {
                            e.explicit = explicit;
                            if let Some(b) = explicit {
                                used.insert((set, b));
                            }
                        }
                        continue;
                    }
                    if let Some(e) = explicit {
                        used.insert((set, e));
                    }
                    // `layout(offset = N)` places a declaration's first member (the emission
                    // reports a bad one).
                    let offsets = b
                        .members
                        .iter()
                        .flat_map(|m| {
                            let at =
                                s.layout_u32(&m.quals, "offset", u32::MAX / 2, &mut Vec::new());
                            (0..m.decls.len()).map(move |k| at.filter(|_| k == 0))
                        })
                        .collect();
                    self.blocks.push(UserBlock {
                        info: Block {
                            name: b.name.as_str().to_owned(),
                            instance: b.instance.as_ref().map(|i| i.name.as_str().to_owned()),
                            members,
                            offsets,
                            set,
                            binding: explicit.unwrap_or(0),
                            buffer: b.quals.storage() == Some(Storage::Buffer),
                            push_constant,
                            stages: vec![s.input.stage],
                            span: s.toks[b.name_tok].span,
                        },
                        explicit,
                    });
                }
            }
            for smp in &s.info.samplers {
                if let Some(b) = smp.binding {
                    used.insert((smp.set, b));
                }
            }
            for r in &s.info.resources {
                if let Some(b) = r.binding {
                    used.insert((r.set, b));
                }
            }
        }
        let moved = self.binding_claims(stages, &order, diags);
        let take_in = |used: &mut HashSet<(u32, u32)>, set: u32| {
            let mut next = 0;
            while used.contains(&(set, next)) {
                next += 1;
            }
            used.insert((set, next));
            next
        };
        let take = |used: &mut HashSet<(u32, u32)>| take_in(used, 0);
        if !self.uniforms.is_empty() {
            self.uniform_binding = Some(take(&mut used));
        }
        for b in self.blocks.iter_mut().filter(|b| !b.info.push_constant) {
            b.info.binding = match b.explicit.filter(|_| !moved.contains(&b.info.name)) {
                Some(e) => e,
                None => take_in(&mut used, b.info.set),
            };
        }
        for &si in &order {
            let s = &stages[si];
            for smp in &s.info.samplers {
                if let Some(e) = self.samplers.iter_mut().find(|e| *e.name == *smp.name) {
                    let here = (smp.ty.as_str(), smp.span);
                    redeclared(&smp.name, here, (&e.ty, e.span), diags);
                    add_stage(&mut e.stages, s.input.stage);
                    continue;
                }
                let (_, comparison) = split_sampler(&smp.ty).expect("checked in collect");
                let texture_binding = smp
                    .binding
                    .filter(|_| !moved.contains(smp.name.as_str()))
                    .unwrap_or_else(|| take_in(&mut used, smp.set));
                let sampler_binding = take_in(&mut used, smp.set);
                let sampler_name = format!("{}{}", smp.name, self.sampler_param_suffix);
                let sampler_name = self.fresh(stages, &sampler_name);
                self.samplers.push(Sampler {
                    name: smp.name.as_str().to_owned(),
                    ty: smp.ty.as_str().to_owned(),
                    set: smp.set,
                    texture_binding,
                    sampler_binding,
                    texture_name: smp.name.as_str().to_owned(),
                    sampler_name,
                    comparison,
                    stages: vec![s.input.stage],
                    span: smp.span,
                });
            }
        }
        for &si in &order {
            let s = &stages[si];
            for r in &s.info.resources {
                if let Some(e) = self.resources.iter_mut().find(|e| *e.name == *r.name) {
                    redeclared(&r.name, (r.ty.as_str(), r.span), (&e.ty, e.span), diags);
                    add_stage(&mut e.stages, s.input.stage);
                    continue;
                }
                let binding = r
                    .binding
                    .filter(|_| !moved.contains(r.name.as_str()))
                    .unwrap_or_else(|| take_in(&mut used, r.set));
                self.resources.push(Resource {
                    name: r.name.as_str().to_owned(),
                    ty: r.ty.as_str().to_owned(),
                    set: r.set,
                    binding,
                    stages: vec![s.input.stage],
                    span: r.span,
                });
            }
        }
        self.assign_locations(stages, diags);
        if let Some(span) = stages
            .iter()
            .find(|s| s.input.stage == Stage::Fragment)
            .and_then(|s| s.info.frag_color)
        {
            self.fragment_outputs.push(Interface {
                name: "gl_FragColor".into(),
                shown: "gl_FragColor".into(),
                location: 0,
                ty: Ty::Vector(Scalar::Float, 4),
                interpolation: None,
                span,
            });
        }
        // Names for gl_FragData[n].
        let mut indices: Vec<u32> = stages
            .iter()
            .flat_map(|s| s.info.frag_data.iter().map(|d| d.0))
            .collect();
        indices.sort_unstable();
        indices.dedup();
        for k in indices {
            let n = self.fresh(stages, &format!("fragData{k}"));
            self.frag_data_names.push((k, n));
        }
    }

    /// The explicit bindings, claimed blocks first, then samplers and textures, then the other
    /// resources (each in declaration order). GL numbers uniform blocks, storage blocks,
    /// texture units and image units apart (glslang `-l` takes an image and a sampler both at
    /// `binding = 0`); a WebGPU bind group numbers its resources together. Of two of different
    /// kinds at one binding the one claimed later moves to a free one (warning W0405, returned
    /// here; in a Vulkan program, where the numbering is one already, that mends the user's
    /// clash); two of one kind are error E0410 (GL lets two samplers share a texture unit, but
    /// a bind group holds one resource a binding).
    fn binding_claims(
        &self,
        stages: &[StageCx],
        order: &[usize],
        diags: &mut Vec<Diagnostic>,
    ) -> HashSet<String> {
        let mut claims: HashMap<(u32, u32), (&'static str, String, Span)> = HashMap::new();
        let mut moved = HashSet::new();
        let mut claim = |set: u32, binding: u32, kind: &'static str, name: &str, span: Span| {
            let Some((k, other, at)) = claims.get(&(set, binding)) else {
                claims.insert((set, binding), (kind, name.to_string(), span));
                return;
            };
            if other == name {
                return; // the same resource, declared by another stage
            }
            if *k != kind {
                diags.push(
                    Diagnostic::warning(
                        "W0405",
                        format!("'{name}' ({kind}) and '{other}' ({k}) both say binding {binding}: '{name}' moves to a free binding of set {set}"),
                    )
                    .at(span, "moved")
                    .also(*at, "keeps the binding")
                    .note("GL numbers uniform blocks, storage blocks, texture units and image units apart; a WebGPU bind group numbers them together. glint reflect gives the binding each resource has; give them different bindings to choose them yourself"),
                );
                moved.insert(name.to_string());
            } else {
                diags.push(
                    Diagnostic::error(
                        "E0410",
                        format!("'{name}' and '{other}' are both at set {set}, binding {binding}"),
                    )
                    .at(span, "this declaration")
                    .also(*at, "the binding's first")
                    .note("a bind group holds one resource at each binding: give one of them another binding"),
                );
            }
        };
        for b in self.blocks.iter().filter(|b| !b.info.push_constant) {
            if let Some(e) = b.explicit {
                let kind = if b.info.buffer {
                    "a storage block"
                } else {
                    "a uniform block"
                };
                claim(b.info.set, e, kind, &b.info.name, b.info.span);
            }
        }
        for &si in order {
            for smp in &stages[si].info.samplers {
                if let Some(e) = smp.binding {
                    claim(smp.set, e, "a texture", &smp.name, smp.span);
                }
            }
        }
        for &si in order {
            for r in &stages[si].info.resources {
                if let Some(e) = r.binding {
                    let kind = if r.ty.contains("image") {
                        "an image"
                    } else {
                        "a texture"
                    };
                    claim(r.set, e, kind, &r.name, r.span);
                }
            }
        }
        moved
    }

    pub(super) fn assign_locations(&mut self, stages: &[StageCx], diags: &mut Vec<Diagnostic>) {
        let vert = stages.iter().position(|s| s.input.stage == Stage::Vertex);
        let frag = stages.iter().position(|s| s.input.stage == Stage::Fragment);
        let number = |decls: Vec<&IoDecl>| -> Vec<(IoDecl, u32)> {
            let mut used: HashSet<u32> = HashSet::new();
            for d in &decls {
                if let Some(l) = d.location {
                    used.extend(l..l.saturating_add(d.ty.location_count()));
                }
            }
            let mut next = 0;
            decls
                .into_iter()
                .map(|d| {
                    let l = d.location.unwrap_or_else(|| {
                        let n = d.ty.location_count();
                        while (next..next + n).any(|l| used.contains(&l)) {
                            next += 1;
                        }
                        used.extend(next..next + n);
                        let l = next;
                        next += n;
                        l
                    });
                    (d.clone(), l)
                })
                .collect()
        };
        let iface = |d: &IoDecl, l: u32| Interface {
            name: d.name.to_string(),
            shown: d.shown().to_owned(),
            location: l,
            ty: d.ty.clone(),
            interpolation: d.interpolation.as_ref().map(|i| i.to_string()),
            span: d.span,
        };
        if let Some(vi) = vert {
            let io = &stages[vi].info.io;
            for (d, l) in number(io.iter().filter(|d| !d.output).collect()) {
                self.locations[vi].insert(d.name.clone(), l);
                self.vertex_inputs.push(iface(&d, l));
            }
            for (d, l) in number(io.iter().filter(|d| d.output).collect()) {
                self.locations[vi].insert(d.name.clone(), l);
                self.varyings.push(iface(&d, l));
            }
        }
        if let Some(fi) = frag {
            let io = &stages[fi].info.io;
            let inputs: Vec<&IoDecl> = io.iter().filter(|d| !d.output).collect();
            if let Some(vi) = vert {
                // A block matches the other stage's block of its name member by member.
                for fb in &stages[fi].info.io_blocks {
                    let Some(vb) = stages[vi].info.io_blocks.iter().find(|b| b.name == fb.name)
                    else {
                        continue;
                    };
                    let same = |a: &IoBlock, b: &IoBlock| {
                        a.members.len() == b.members.len()
                            && a.members
                                .iter()
                                .zip(&b.members)
                                .all(|(x, y)| x.0 == y.0 && x.2 == y.2)
                    };
                    if !same(fb, vb) {
                        diags.push(
                            Diagnostic::error(
                                "E0406",
                                format!(
                                    "interface block '{}' has different members in the two stages",
                                    fb.name
                                ),
                            )
                            .at(fb.span, "fragment input block")
                            .also(vb.span, "vertex output block")
                            .note("both stages need the same members, of the same types, in the same order"),
                        );
                    }
                }
                let vouts: Vec<&IoDecl> = stages[vi].info.io.iter().filter(|d| d.output).collect();
                // The vertex outputs some fragment input reads.
                let mut read: HashSet<&str> = HashSet::new();
                for d in &inputs {
                    // Where both stages place a variable (GLSL 4.10 and later, GLSL ES 3.10,
                    // Vulkan), the location matches them, whatever their names; otherwise
                    // the name does.
                    let at_location = d.location.and_then(|l| {
                        vouts
                            .iter()
                            .find(|v| v.location.is_some() && self.locations[vi][&v.name] == l)
                    });
                    let matched = at_location.or_else(|| vouts.iter().find(|v| v.name == d.name));
                    if let Some(v) = matched {
                        read.insert(v.name.as_str());
                    }
                    match matched {
                        // GLSL's link rule holds for the inputs a shader uses (GLSL 4.60,
                        // 4.3.4): one nothing reads is dropped, as glslang links it.
                        None if d.shown.is_none() && !stages[fi].reads(d) => {
                            diags.push(
                                Diagnostic::warning(
                                    "W0402",
                                    format!(
                                        "fragment input '{}' is never read and no vertex output feeds it: dropped",
                                        d.name
                                    ),
                                )
                                .at(d.span, "not read"),
                            );
                            self.dropped_inputs.insert(d.name.clone());
                        }
                        None => diags.push(
                            Diagnostic::error(
                                "E0403",
                                format!(
                                    "fragment input '{}' has no matching vertex output",
                                    d.shown()
                                ),
                            )
                            .at(d.span, "read here")
                            .note(match d.location {
                                Some(l) => format!(
                                    "the vertex shader declares no output named '{}' and none at location {l}",
                                    d.shown()
                                ),
                                None => format!(
                                    "the vertex shader declares no output named '{}'",
                                    d.shown()
                                ),
                            }),
                        ),
                        Some(v) if v.ty != d.ty => diags.push(
                            Diagnostic::error(
                                "E0404",
                                format!(
                                    "fragment input '{}' is {} but the vertex output is {}",
                                    d.shown(),
                                    d.ty,
                                    v.ty
                                ),
                            )
                            .at(d.span, format!("declared {} here", d.ty))
                            .also(v.span, format!("declared {} here", v.ty)),
                        ),
                        Some(v) => {
                            let l = self.locations[vi][&v.name];
                            if let Some(explicit) = d.location.filter(|e| *e != l) {
                                diags.push(
                                    Diagnostic::error("E0405", format!("fragment input '{}' is at location {explicit} but the vertex output is at location {l}", d.shown()))
                                        .at(d.span, "here")
                                        .also(v.span, "vertex output"),
                                );
                            }
                            self.locations[fi].insert(d.name.clone(), l);
                        }
                    }
                }
                for v in &vouts {
                    if !read.contains(v.name.as_str()) {
                        diags.push(
                            Diagnostic::warning(
                                "W0401",
                                format!(
                                    "vertex output '{}' is not read by the fragment shader",
                                    v.shown()
                                ),
                            )
                            .at(v.span, "written but never read"),
                        );
                    }
                }
            } else {
                for (d, l) in number(inputs) {
                    self.locations[fi].insert(d.name.clone(), l);
                    self.varyings.push(iface(&d, l));
                }
            }
            let outputs: Vec<&IoDecl> = io.iter().filter(|d| d.output).collect();
            for (d, l) in number(outputs) {
                self.locations[fi].insert(d.name.clone(), l);
                self.fragment_outputs.push(iface(&d, l));
            }
        }
    }
}

/// An opaque uniform a later stage declares again (`here`: its type and place): E0402 where
/// its type differs from the `earlier` declaration's.
fn redeclared(name: &str, here: (&str, Span), earlier: (&str, Span), diags: &mut Vec<Diagnostic>) {
    if here.0 != earlier.0 {
        diags.push(
            Diagnostic::error(
                "E0402",
                format!(
                    "uniform '{name}' is declared {} in one stage and {} in another",
                    earlier.0, here.0
                ),
            )
            .at(here.1, "here")
            .also(earlier.1, "and here"),
        );
    }
}

/// Adds `stage` to the stages that declare a resource, once.
fn add_stage(stages: &mut Vec<Stage>, stage: Stage) {
    if !stages.contains(&stage) {
        stages.push(stage);
    }
}
