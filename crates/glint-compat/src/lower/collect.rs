//! Collection: what each stage declares (structs, uniforms, samplers, interface variables
//! and blocks, functions) and the version's and stage's rules, checked in one scan of the
//! stage's tokens.
//!
//! Why one file (some 1 200 lines): the version and stage rules are checked in one scan of a
//! stage's tokens (`StageCx::collect`), beside the per-declaration collection they depend on
//! (what is declared decides what a use may be); split, the scan would be repeated.

use super::*;

impl StageCx {
    pub(super) fn err(&self, d: Diagnostic, diags: &mut Vec<Diagnostic>) {
        diags.push(d);
    }

    /// A function declared and called but defined nowhere in the stage is a link error (as
    /// glslang's "No function definition (body) found"), at the first call and the declaration.
    pub(super) fn check_undefined_functions(&self, diags: &mut Vec<Diagnostic>) {
        let mut declared: Vec<(&Text, usize)> = Vec::new();
        let mut defined: HashSet<&Text> = HashSet::new();
        let mut bodies = Vec::new();
        for item in &self.items {
            if let Item::Function(f) = item {
                match &f.body {
                    Some(b) => {
                        defined.insert(&f.name);
                        bodies.push(b.clone());
                    }
                    None => declared.push((&f.name, f.name_tok)),
                }
            }
        }
        for (name, decl) in declared {
            if defined.contains(name) {
                continue;
            }
            let call = bodies.iter().flat_map(Clone::clone).find(|&i| {
                self.toks[i].text == *name && self.toks.get(i + 1).is_some_and(|t| t.is("("))
            });
            if let Some(call) = call {
                diags.push(
                    Diagnostic::error(
                        "E0407",
                        format!("function '{name}' is called but never defined"),
                    )
                    .at(self.toks[call].span, "called here")
                    .also(self.toks[decl].span, "declared here, without a body")
                    .note("define it in this shader: glint links one file per stage"),
                );
            }
        }
    }

    /// The value of the constant integer expression `range` (integer literals and integer
    /// `const`s declared before), or why it has none.
    pub(super) fn const_eval(
        &self,
        range: &std::ops::Range<usize>,
    ) -> Result<i64, consteval::EvalError> {
        crate::parse::eval_int(&self.toks[range.clone()], &self.info.consts)
    }

    /// The value of `layout(key = N)` in `quals`, range-checked: `None` when there is no such
    /// qualifier, and `None` with an error at the value in `diags` when it is not a constant
    /// integer in `0..=max`.
    pub(super) fn layout_u32(
        &self,
        quals: &Qualifiers,
        key: &str,
        max: u32,
        diags: &mut Vec<Diagnostic>,
    ) -> Option<u32> {
        let r = quals.layout_value(key)?;
        let span = tok_span(&self.toks, r);
        let error = match self.const_eval(r) {
            Ok(v) if (0..=i64::from(max)).contains(&v) => return Some(v as u32),
            Ok(v) => Diagnostic::error(
                "E0327",
                format!("layout({key} = {v}) is out of range: it must be from 0 to {max}"),
            )
            .at(span, "out of range"),
            Err(e) => Diagnostic::error(
                "E0328",
                format!("layout({key} = ...) must be a constant integer expression"),
            )
            .at(self.eval_error_span(r, &e), e.message),
        };
        diags.push(error);
        None
    }

    pub(super) fn array_len(&self, dim: &ArrayDim) -> Result<u32, Diagnostic> {
        let span = tok_span(&self.toks, &dim.range);
        if dim.size.is_empty() {
            return Err(Diagnostic::error("E0301", "array size is missing")
                .at(span, "this array needs a size"));
        }
        match self.const_eval(&dim.size) {
            Ok(n) if n > 0 && n <= 1 << 20 => Ok(n as u32),
            Ok(n) => Err(Diagnostic::error(
                "E0302",
                format!("array size must be positive and at most 1048576, found {n}"),
            )
            .at(span, "here")),
            Err(e) => Err(Diagnostic::error(
                "E0303",
                "array size must be a constant integer expression",
            )
            .at(self.eval_error_span(&dim.size, &e), e.message)),
        }
    }

    /// Where an evaluation error in the expression `range` points: the token it names, or the
    /// whole expression when it ended too early.
    pub(super) fn eval_error_span(
        &self,
        range: &std::ops::Range<usize>,
        e: &consteval::EvalError,
    ) -> Span {
        if range.start + e.at < range.end {
            self.toks[range.start + e.at].span
        } else {
            tok_span(&self.toks, range)
        }
    }

    pub(super) fn resolve(&self, ty: &TypeSpec, dims: &[ArrayDim]) -> Result<Ty, Diagnostic> {
        let structs = &self.info.structs;
        // Double precision is one diagnostic, whatever the shape (`double`, `dvec3`, `dmat4`).
        let double = matches!(ty.name.as_str(), "double")
            || ty.name.starts_with("dvec")
            || ty.name.starts_with("dmat");
        if double && !structs.iter().any(|s| *s.0 == *ty.name) {
            return Err(Diagnostic::error(
                "E0305",
                format!(
                    "'{}' (double precision) is not supported by glint's targets",
                    ty.name
                ),
            )
            .at(self.toks[ty.name_tok].span, "WGSL has no f64"));
        }
        if !structs.iter().any(|s| *s.0 == *ty.name) {
            if let Some(bits) = explicit_width(&ty.name) {
                return Err(width_error(&ty.name, bits, self.toks[ty.name_tok].span));
            }
            if matches!(ty.name.as_str(), "accelerationStructureEXT" | "rayQueryEXT") {
                return Err(Diagnostic::error(
                    "E0315",
                    format!("'{}' has no WGSL form: WebGPU has no ray tracing", ty.name),
                )
                .at(self.toks[ty.name_tok].span, "no WGSL form")
                .note("trace rays in a shader of your own against triangles or a bounding-volume hierarchy in a storage buffer"));
            }
        }
        let mut t =
            Ty::from_name(&ty.name, |n| structs.iter().any(|s| &*s.0 == n)).ok_or_else(|| {
                Diagnostic::error("E0304", format!("unknown type '{}'", ty.name))
                    .at(self.toks[ty.name_tok].span, "not a type")
            })?;
        for d in ty.array.iter().rev().chain(dims.iter().rev()) {
            t = Ty::Array(Box::new(t), self.array_len(d)?);
        }
        Ok(t)
    }

    /// Gathers what lowering needs to know, and reports what the version forbids.
    pub(super) fn collect(&mut self, diags: &mut Vec<Diagnostic>) {
        let stage = self.input.stage;
        let v = self.version;
        let items = std::mem::take(&mut self.items);
        for (idx, item) in items.iter().enumerate() {
            match item {
                Item::Struct(s) => self.collect_struct(s, idx, diags),
                Item::Var(var) => {
                    if let Some(def) = &var.ty.def {
                        self.collect_struct(def, idx, diags);
                    }
                    self.collect_var(var, idx, diags);
                }
                Item::Function(f) => {
                    if !self.info.functions.contains(&f.name) {
                        self.info.functions.insert(f.name.clone());
                    }
                    if f.name.starts_with("gl_") {
                        self.err(
                            Diagnostic::error(
                                "E0306",
                                format!("'{}': names beginning with 'gl_' are reserved", f.name),
                            )
                            .at(self.toks[f.name_tok].span, "reserved name"),
                            diags,
                        );
                    }
                }
                Item::Block(b) => {
                    self.check_block_layout(&b.quals, diags);
                    for m in &b.members {
                        self.check_block_layout(&m.quals, diags);
                    }
                    self.collect_block(b, idx, diags);
                }
                Item::QualifierOnly(q, _) if is_default_block_layout(q) => {
                    self.check_block_layout(q, diags);
                }
                _ => {}
            }
        }
        self.items = items;
        self.check_undefined_functions(diags);
        // Built-ins used anywhere.
        let mut precision_float = false;
        let mut checked_precision = !(v.is_es() && stage == Stage::Fragment);
        let mut since_warned: Vec<String> = Vec::new();
        let mut width_reported = false;
        for (i, t) in self.toks.iter().enumerate() {
            // Only a GLSL ES fragment shader needs a default float precision.
            if !checked_precision && !precision_float {
                if t.is("precision") && self.toks.get(i + 2).is_some_and(|t| t.is("float")) {
                    precision_float = true;
                }
                // A constructor (`vec4(x)`) takes its precision from its arguments (GLSL ES
                // 3.00, 4.5.2): only declarations need one.
                let qualified = i > 0
                    && (parse::is_precision(&self.toks[i - 1].text)
                        || self.toks[i - 1].is("precision"))
                    || self.constructor_at(i);
                let float_type = || {
                    matches!(Ty::from_name(&t.text, |_| false),
                        Some(ty) if ty.scalar() == Some(Scalar::Float) && !ty.is_opaque())
                };
                if !precision_float && !qualified && float_type() {
                    checked_precision = true;
                    diags.push(
                        Diagnostic::error("E0307", format!("'{}' has no precision: a GLSL ES fragment shader needs a default precision for float", t.text))
                            .at(t.span, "no precision qualifier")
                            .note("add 'precision mediump float;' (or highp) at the top of the shader"),
                    );
                }
            }
            self.check_since(i, v, &mut since_warned, diags);
            if let Some(bits) = explicit_width(&t.text).filter(|_| !width_reported) {
                // (Once a file: a declaration's type said so already where one did.)
                width_reported = true;
                if !self.info.structs.iter().any(|s| *s.0 == *t.text)
                    && !diags.iter().any(|d| d.code == "E0305")
                {
                    diags.push(width_error(&t.text, bits, t.span));
                }
            }
            if !t.is_ident() || (i > 0 && self.toks[i - 1].is(".")) {
                continue;
            }
            // Every name below starts with one of these bytes (vector constructors too).
            if !matches!(
                t.text.as_bytes()[0],
                b'f' | b't' | b'd' | b'g' | b'v' | b'i' | b'u' | b'b' | b's'
            ) {
                continue;
            }
            match &*t.text {
                "float"
                    if !v.has_implicit_conversions()
                        && self.toks.get(i + 1).is_some_and(Token::is_ident)
                        && self.toks.get(i + 2).is_some_and(|t| t.is("="))
                        && self.toks.get(i + 3).is_some_and(|t| t.kind == Kind::Int)
                        && self.toks.get(i + 4).is_some_and(|t| t.is(";") || t.is(",")) =>
                {
                    let lit = &self.toks[i + 3];
                    diags.push(
                        Diagnostic::error("E0325", format!("cannot initialise 'float {}' with the int '{}': {v} has no implicit conversions", self.toks[i + 1].text, lit.text))
                            .at(lit.span, "an int")
                            .note(format!("write '{}.0'", lit.text)),
                    );
                }
                "texture" | "textureProj" | "textureLod" | "textureProjLod" | "textureGrad"
                | "textureOffset" | "texelFetch" | "textureSize"
                    if !v.at_least(130, 300)
                        && self.toks.get(i + 1).is_some_and(|t| t.is("("))
                        && !self.info.functions.contains(t.text.as_str()) =>
                {
                    diags.push(
                        Diagnostic::error("E0326", format!("'{}' is not available in {v}", t.text))
                            .at(t.span, "needs GLSL 130 or GLSL ES 300")
                            .note("use texture2D, textureCube and their friends"),
                    );
                }
                "discard" if stage != Stage::Fragment => diags.push(
                    Diagnostic::error("E0322", format!("'discard' is only allowed in a fragment shader, not in a {stage} shader"))
                        .at(t.span, "not a fragment shader"),
                ),
                name if self.toks.get(i + 1).is_some_and(|n| n.is("(")) && literal_constructor_overflow(name, &self.toks, i + 1) => {
                    diags.push(
                        Diagnostic::error("E0323", format!("too many arguments to the '{name}' constructor"))
                            .at(t.span, "more components than the type has"),
                    );
                }
                "gl_Position" | "gl_PointSize" | "gl_VertexID" | "gl_InstanceID" if stage == Stage::Fragment => diags.push(
                    Diagnostic::error("E0332", format!("'{}' is a vertex shader built-in, and this is a fragment shader", t.text))
                        .at(t.span, "vertex stage only")
                        .note("the stage comes from the file's extension (.vert, .frag) or -S; is this file compiled as the right stage?"),
                ),
                "gl_FragCoord" | "gl_FrontFacing" | "gl_FragDepth" | "gl_FragColor" | "gl_FragData" | "gl_PointCoord" if stage == Stage::Vertex => diags.push(
                    Diagnostic::error("E0332", format!("'{}' is a fragment shader built-in, and this is a vertex shader", t.text))
                        .at(t.span, "fragment stage only")
                        .note("the stage comes from the file's extension (.vert, .frag) or -S; is this file compiled as the right stage?"),
                ),
                "gl_Position" => self.info.writes_position = true,
                // Its redeclaration, `out float gl_ClipDistance[N];`.
                "gl_ClipDistance" if i > 0 && self.toks[i - 1].is("float") => {}
                "gl_ClipDistance" if stage == Stage::Vertex => {
                    let index = match (self.toks.get(i + 1), self.toks.get(i + 2), self.toks.get(i + 3)) {
                        (Some(o), Some(n), Some(c)) if o.is("[") && n.kind == Kind::Int && c.is("]") => {
                            parse_int(&n.text).and_then(|k| u32::try_from(k).ok())
                        }
                        _ => None,
                    };
                    let used = self.info.clip_used.get_or_insert((t.span, 0, false));
                    match index {
                        Some(k) => used.1 = used.1.max(k.saturating_add(1)),
                        None => used.2 = true,
                    }
                }
                "gl_ClipDistance" | "gl_CullDistance" => diags.push(
                    Diagnostic::error("E0329", format!("'{}' has no WGSL form here", t.text))
                        .at(t.span, "not a vertex output")
                        .note(if t.is("gl_CullDistance") {
                            "WGSL has no cull distances: discard in the fragment shader instead"
                        } else {
                            "WGSL's clip distances are vertex outputs only: pass the value to the fragment shader in a varying of your own"
                        }),
                ),
                "gl_PointSize" if stage == Stage::Vertex && self.info.point_size.is_none() => {
                    self.info.point_size = Some(t.span);
                    diags.push(
                        Diagnostic::warning("W0303", "gl_PointSize has no WGSL form: WebGPU draws every point one pixel wide")
                            .at(t.span, "kept in a private variable, which nothing reads")
                            .note("to draw larger points in WebGPU, draw each one as a quad (two triangles) of the size you want"),
                    );
                }
                "gl_ViewIndex" | "gl_ViewID_OVR" | "gl_ShadingRateEXT" | "gl_PrimitiveShadingRateEXT"
                | "gl_BaryCoordEXT" | "gl_BaryCoordNoPerspEXT" | "gl_BaryCoordNV"
                | "gl_BaryCoordNoPerspNV" => {
                    let (why, instead) = match &*t.text {
                        "gl_ViewIndex" | "gl_ViewID_OVR" => ("WebGPU draws one view a pass (no multiview)", "draw each view in a pass of its own and pass the view's index in a uniform"),
                        n if n.contains("ShadingRate") => ("WebGPU has no variable-rate shading", "shade every pixel: leave the rate out"),
                        _ => ("WebGPU gives a fragment shader no barycentric coordinates", "give each vertex of a triangle one of (1, 0, 0), (0, 1, 0), (0, 0, 1) as a varying (unindexed vertices) and read that"),
                    };
                    diags.push(
                        Diagnostic::error("E0329", format!("'{}' has no WGSL form: {why}", t.text))
                            .at(t.span, "no WGSL form")
                            .note(instead),
                    );
                }
                name if lacking_function(name).is_some()
                    && self.toks.get(i + 1).is_some_and(|n| n.is("("))
                    && !self.info.functions.contains(name) =>
                {
                    let (why, instead) = lacking_function(name).expect("checked above");
                    diags.push(
                        Diagnostic::error("E0344", format!("'{name}' has no WGSL form: {why}"))
                            .at(t.span, "no WGSL form")
                            .note(instead),
                    );
                }
                // WebGPU draws every point one pixel wide (W0303 for `gl_PointSize`); the one
                // fragment of such a point is at its centre, where GLSL's `gl_PointCoord` is
                // (0.5, 0.5) (GLSL 4.60, 7.1.2).
                "gl_PointCoord" if stage == Stage::Fragment && !self.info.point_coord => {
                    self.info.point_coord = true;
                    diags.push(
                        Diagnostic::warning("W0310", "gl_PointCoord is (0.5, 0.5) in WebGPU, which draws every point one pixel wide")
                            .at(t.span, "the centre of a one-pixel point")
                            .note("to draw point sprites, draw each point as a quad and pass the corner's coordinate (0 to 1) as a varying; read that instead"),
                    );
                }
                "gl_BaseInstance" | "gl_BaseVertex" | "gl_DrawID" | "gl_BaseInstanceARB"
                | "gl_BaseVertexARB" | "gl_DrawIDARB" => diags.push(
                    Diagnostic::error("E0329", format!("'{}' has no WGSL form: WebGPU gives a vertex shader no draw parameters", t.text))
                        .at(t.span, "a draw parameter")
                        .note(if t.text.starts_with("gl_Draw") {
                            "pass the draw's index in a uniform or an instance attribute of your own"
                        } else {
                            "WebGPU's vertex and instance indices count from the draw's first vertex and first instance already (gl_VertexIndex, gl_InstanceIndex); pass anything else in a uniform"
                        }),
                ),
                "gl_SamplePosition" if stage == Stage::Fragment => diags.push(
                    Diagnostic::error("E0329", "gl_SamplePosition has no WGSL form: WebGPU gives a sample's index, not its position")
                        .at(t.span, "the sample's position in the pixel")
                        .note("the standard sample positions of WebGPU's 4x multisampling are fixed: index a constant table of them with gl_SampleID"),
                ),
                "gl_FragColor" | "gl_FragData" if stage == Stage::Fragment => {
                    if !v.has_legacy_builtins() {
                        diags.push(
                            Diagnostic::error("E0308", format!("'{}' is not available in {v}", t.text))
                                .at(t.span, "removed in GLSL 420 core and GLSL ES 300")
                                .note("declare an output ('out vec4 fragColor;') and write to it"),
                        );
                    } else if t.is("gl_FragColor") {
                        if self.info.frag_color.is_none() && v.at_least(130, 300) {
                            diags.push(
                                Diagnostic::warning("W1006", "'gl_FragColor' is deprecated since GLSL 130")
                                    .at(t.span, "deprecated")
                                    .note("declare 'out vec4 fragColor;' and write to it"),
                            );
                        }
                        self.info.frag_color.get_or_insert(t.span);
                    } else {
                        match (self.toks.get(i + 1), self.toks.get(i + 2), self.toks.get(i + 3)) {
                            (Some(o), Some(n), Some(c))
                                if o.is("[") && n.kind == Kind::Int && c.is("]") =>
                            {
                                match parse_int(&n.text) {
                                    Some(k @ 0..=7) => self.info.frag_data.push((k as u32, t.span)),
                                    _ => diags.push(
                                        Diagnostic::error("E0331", format!("gl_FragData index {} is out of range", n.text))
                                            .at(n.span, "out of range")
                                            .note("gl_FragData has gl_MaxDrawBuffers elements; glint gives 8 (WebGPU's maxColorAttachments): indices 0 to 7"),
                                    ),
                                }
                            }
                            _ => diags.push(
                                Diagnostic::error("E0309", "gl_FragData must be indexed with a constant integer")
                                    .at(t.span, "glint maps each element to its own output"),
                            ),
                        }
                    }
                }
                name if (name.starts_with("gl_") || name == "ftransform") && COMPAT_BUILTINS.contains(&name) => diags.push(
                    Diagnostic::error("E0310", format!("compatibility-profile built-in '{name}' is not supported"))
                        .at(t.span, "fixed-function state")
                        .note("declare a vertex input or a uniform for it and set it from the application"),
                ),
                name if v.has_legacy_builtins()
                    && v.at_least(130, 300)
                    && texture_function(name).is_some()
                    && !self.info.functions.contains(name)
                    && self.toks.get(i + 1).is_some_and(|t| t.is("(")) =>
                {
                    diags.push(
                        Diagnostic::warning("W1006", format!("'{name}' is deprecated since GLSL 130"))
                            .at(t.span, "deprecated")
                            .note(format!("use '{}'", texture_function(name).map_or("texture", |f| f.0))),
                    );
                }
                name if !v.has_legacy_builtins()
                    && texture_function(name).is_some()
                    && !self.info.functions.contains(name)
                    && self.toks.get(i + 1).is_some_and(|t| t.is("(")) =>
                {
                    diags.push(
                        Diagnostic::error("E0311", format!("'{name}' is not available in {v}"))
                            .at(t.span, "removed in GLSL 420 core and GLSL ES 300")
                            .note(format!("use '{}'", texture_function(name).map_or("texture", |f| f.0))),
                    );
                }
                _ => {}
            }
        }
        if let (Some(c), Some(d)) = (self.info.frag_color, self.info.frag_data.first()) {
            diags.push(
                Diagnostic::error(
                    "E0312",
                    "a shader may not write both gl_FragColor and gl_FragData",
                )
                .at(d.1, "gl_FragData used here")
                .also(c, "gl_FragColor used here"),
            );
        }
    }

    /// Whether the type name at token `i` is a constructor's: `vec4(`, or an array's,
    /// `float[2](`.
    fn constructor_at(&self, i: usize) -> bool {
        let toks = &self.toks;
        match toks.get(i + 1) {
            Some(n) if n.is("(") => true,
            Some(n) if n.is("[") => {
                let close = (i + 1..toks.len()).find(|&k| toks[k].is("]"));
                close.is_some_and(|k| toks.get(k + 1).is_some_and(|t| t.is("(")))
            }
            _ => false,
        }
    }

    /// Warning W0103 at token `i` where it is a built-in function, type, operator or `{ }`
    /// initializer list the file's version lacks (`crate::version::since`, as glslang reads
    /// them), once per name a file: glint compiles it, glslang and some drivers refuse it.
    fn check_since(
        &self,
        i: usize,
        v: crate::version::Version,
        warned: &mut Vec<String>,
        diags: &mut Vec<Diagnostic>,
    ) {
        let t = &self.toks[i];
        // Every entry of the table is in GLSL 4.20 and GLSL ES 3.10; initializer lists aside.
        if v.at_least(420, 310) && !t.is("{") {
            return;
        }
        let (name, (desktop, es)) =
            if t.is("{") && i > 0 && self.toks[i - 1].is("=") && !self.info.pack420 {
                ("{ } initializer lists", crate::version::INITIALIZER_LISTS)
            } else {
                let Some(s) = crate::version::since(&t.text) else {
                    return;
                };
                // A built-in function only where it is called and not the user's own.
                let called = self.toks.get(i + 1).is_some_and(|n| n.is("("));
                let function = t.is_ident()
                    && t.text.as_bytes()[0].is_ascii_lowercase()
                    && !matches!(&*t.text, "uint" | "uvec2" | "uvec3" | "uvec4" | "switch")
                    && !t.text.starts_with("mat");
                if function && (!called || self.info.functions.contains(t.text.as_str())) {
                    return;
                }
                if i > 0 && self.toks[i - 1].is(".") {
                    return;
                }
                (&*t.text, s)
            };
        if v.at_least(desktop, es) || warned.iter().any(|w| w == name) {
            return;
        }
        warned.push(name.to_string());
        let needs = match (desktop, es) {
            (d, crate::version::NEVER) => format!("GLSL {d} (no GLSL ES has it)"),
            (crate::version::NEVER, e) => format!("GLSL ES {e} (no desktop GLSL has it)"),
            (d, e) => format!("GLSL {d} or GLSL ES {e}"),
        };
        diags.push(
            Diagnostic::warning("W0103", format!("'{name}' needs {needs}; this file is {v}"))
                .at(t.span, "not in this version")
                .note("glint compiles it, but glslangValidator and a driver that keeps to the version refuse it: raise the #version, or write it as the version has it"),
        );
    }

    /// A uniform or buffer block's layout (or the default one, `layout(std140) uniform;`):
    /// `row_major` has no form in WGSL or naga, whose matrices are column-major.
    fn check_block_layout(&self, quals: &parse::Qualifiers, diags: &mut Vec<Diagnostic>) {
        if let Some((_, _, tok)) = quals.layout.iter().find(|l| &*l.0 == "row_major") {
            diags.push(
                Diagnostic::error("E0336", "row_major matrices are not supported")
                    .at(self.toks[*tok].span, "no WGSL form")
                    .note("WGSL's matrices are column-major: drop row_major and upload each matrix transposed (or transpose it where the shader reads it)"),
            );
        }
    }

    pub(super) fn collect_struct(
        &mut self,
        s: &parse::StructDef,
        idx: usize,
        diags: &mut Vec<Diagnostic>,
    ) {
        let mut members = Vec::new();
        for m in &s.members {
            for d in &m.decls {
                match self.resolve(&m.ty, &d.array) {
                    Ok(t) => members.push((d.name.clone(), t)),
                    Err(e) => diags.push(e),
                }
            }
        }
        if let Some((name, tok)) = &s.name {
            self.info
                .structs
                .push((name.clone(), members, idx, self.toks[*tok].span));
        }
    }

    pub(super) fn collect_block(&mut self, b: &BlockDecl, idx: usize, diags: &mut Vec<Diagnostic>) {
        let storage = b.quals.storage();
        if matches!(storage, Some(Storage::In | Storage::Out)) && &*b.name != "gl_PerVertex" {
            self.collect_io_block(b, idx, storage == Some(Storage::Out), diags);
            return;
        }
        let mut members = Vec::new();
        let last = b.members.len().saturating_sub(1);
        for (mi, m) in b.members.iter().enumerate() {
            for d in &m.decls {
                // A buffer's last member may be a runtime-sized array: `float data[];`, or
                // `float[] data;` (the size on the type).
                let unsized_dim =
                    |dims: &[ArrayDim]| dims.first().is_some_and(|a| a.size.is_empty());
                let on_type = d.array.is_empty() && unsized_dim(&m.ty.array);
                let runtime = storage == Some(Storage::Buffer)
                    && mi == last
                    && (unsized_dim(&d.array) || on_type);
                if runtime {
                    // The element: the type without the runtime dimension, wherever it stood.
                    let element = if on_type {
                        let ty = parse::TypeSpec {
                            array: m.ty.array[1..].to_vec(),
                            ..m.ty.clone()
                        };
                        self.resolve(&ty, &[])
                    } else {
                        self.resolve(&m.ty, &d.array[1..])
                    };
                    match element {
                        Ok(t) => members.push((
                            d.name.clone(),
                            Ty::Array(Box::new(t), 0),
                            self.toks[d.name_tok].span,
                        )),
                        Err(e) => diags.push(e),
                    }
                    continue;
                }
                match self.resolve(&m.ty, &d.array) {
                    Ok(t) => members.push((d.name.clone(), t, self.toks[d.name_tok].span)),
                    Err(e) => diags.push(e),
                }
            }
        }
        let push_constant = b.quals.layout.iter().any(|l| &*l.0 == "push_constant");
        if push_constant {
            // WGSL's immediate data is std430 and holds no arrays (tint refuses them).
            for (name, ty, span) in &members {
                if let Some((path, ty)) = self.array_within(name, ty) {
                    diags.push(
                        Diagnostic::error(
                            "E0338",
                            format!("'{path}' ({ty}): a push-constant block holds no arrays in WebGPU"),
                        )
                        .at(*span, if path == **name { "an array" } else { "holds an array" })
                        .note("WGSL's immediate data takes scalars, vectors, matrices and structs of them: give each element a member of its own, or move the array to a uniform block"),
                    );
                }
            }
        }
        let info = (
            b.name.clone(),
            b.instance.as_ref().map(|i| i.name.clone()),
            members,
        );
        if storage == Some(Storage::Uniform) && !push_constant {
            // Uniform blocks are std140: their members get glint's std140 lowering.
            self.info.blocks.push(info);
        } else {
            self.info.buffer_blocks.push(info);
        }
    }

    /// The first array in a value of type `ty` named `name`, looking into the structs it
    /// holds: its path (`cull.frustum`) and type.
    fn array_within(&self, name: &str, ty: &Ty) -> Option<(String, Ty)> {
        match ty {
            Ty::Array(..) => Some((name.to_string(), ty.clone())),
            Ty::Struct(s) => {
                let (_, members, ..) = self.info.structs.iter().find(|d| d.0 == *s)?;
                members
                    .iter()
                    .find_map(|(m, t)| self.array_within(&format!("{name}.{m}"), t))
            }
            _ => None,
        }
    }

    /// An `in`/`out` block: its members become stage inputs or outputs of their own.
    pub(super) fn collect_io_block(
        &mut self,
        b: &BlockDecl,
        idx: usize,
        output: bool,
        diags: &mut Vec<Diagnostic>,
    ) {
        let stage = self.input.stage;
        let v = self.version;
        let span = self.toks[b.name_tok].span;
        let error = |message: String, label: &str| {
            Diagnostic::error("E0313", message).at(span, label.to_string())
        };
        if v.is_es() || v.number < 150 {
            diags.push(error(
                format!("interface blocks for stage inputs and outputs are not available in {v}"),
                "needs desktop GLSL 150 or later",
            ));
            return;
        }
        if (stage == Stage::Vertex) != output {
            diags.push(error(
                format!(
                    "'{}' block in a {stage} shader: vertex inputs and fragment outputs cannot be blocks",
                    if output { "out" } else { "in" }
                ),
                "not allowed here",
            ));
            return;
        }
        if b.instance.as_ref().is_some_and(|i| !i.array.is_empty()) {
            diags.push(error(
                format!("arrays of interface block '{}' are not supported", b.name),
                "array of blocks",
            ));
            return;
        }
        if let Some((q, tok)) = &b.quals.interpolation {
            diags.push(
                Diagnostic::error(
                    "E0313",
                    format!("'{q}' cannot qualify an interface block, only its members"),
                )
                .at(self.toks[*tok].span, "on the block"),
            );
            return;
        }
        let mut location = self.layout_u32(&b.quals, "location", MAX_LOCATION, diags);
        let mut members = Vec::new();
        for m in &b.members {
            let interpolation = m.quals.interpolation.as_ref().map(|i| i.0.clone());
            if let Some(l) = self.layout_u32(&m.quals, "location", MAX_LOCATION, diags) {
                location = Some(l);
            }
            for d in &m.decls {
                let ty = match self.resolve(&m.ty, &d.array) {
                    Ok(t) => t,
                    Err(e) => {
                        diags.push(e);
                        continue;
                    }
                };
                let name = Text::from(format!("{}__{}", b.name, d.name));
                // Members after one with a location take the locations that follow.
                let next = location.map(|l| l.saturating_add(ty.location_count()));
                let io = IoDecl {
                    name: name.clone(),
                    shown: Some(format!("{}.{}", b.name, d.name)),
                    ty: ty.clone(),
                    output,
                    interpolation: interpolation.clone(),
                    location,
                    span: self.toks[d.name_tok].span,
                    item: idx,
                    decl: members.len(),
                };
                if !io_ok(&io, stage, diags) {
                    continue;
                }
                members.push((d.name.clone(), name, ty));
                self.info.io.push(io);
                location = next;
            }
        }
        self.info.io_blocks.push(IoBlock {
            name: b.name.clone(),
            span,
            instance: b.instance.as_ref().map(|i| i.name.clone()),
            members,
        });
    }

    /// How many clip distances the vertex stage writes: the redeclared size, else the largest
    /// constant index used plus one.
    pub(super) fn clip_distances(&self) -> Option<u32> {
        let (_, used, _) = self.info.clip_used?;
        Some(self.info.clip_declared.unwrap_or(used))
    }

    /// The clip distances' checks, once the stage is collected: a size to give them, within
    /// WebGPU's 8, and the device feature they need.
    pub(super) fn check_clip_distances(&self, diags: &mut Vec<Diagnostic>) {
        let Some((span, used, dynamic)) = self.info.clip_used else {
            return;
        };
        if dynamic && self.info.clip_declared.is_none() {
            diags.push(
                Diagnostic::error("E0335", "gl_ClipDistance is indexed with a value that is not a constant, and has no size")
                    .at(span, "how many clip distances?")
                    .note("redeclare it with its size: 'out float gl_ClipDistance[2];'"),
            );
            return;
        }
        let n = self.info.clip_declared.unwrap_or(used);
        if n > MAX_CLIP_DISTANCES || n < used {
            diags.push(
                Diagnostic::error("E0335", format!("{} clip distances: WebGPU has at most {MAX_CLIP_DISTANCES}, and every index must be below the size", n.max(used)))
                    .at(span, "here"),
            );
            return;
        }
        diags.push(
            Diagnostic::warning("W0306", "gl_ClipDistance needs WebGPU's optional 'clip-distances' feature")
                .at(span, format!("{n} clip distance{}", if n == 1 { "" } else { "s" }))
                .note("the WGSL says 'enable clip_distances;': request wgpu::Features::CLIP_DISTANCES when creating the device (adapters without it refuse the shader)"),
        );
    }

    pub(super) fn collect_var(&mut self, var: &VarDecl, idx: usize, diags: &mut Vec<Diagnostic>) {
        let stage = self.input.stage;
        let v = self.version;
        if builtin_redeclaration(var, stage) {
            // Dropped from the lowered source: naga knows the built-in as declared.
            if let Some(dim) = var.decls[0]
                .array
                .first()
                .filter(|_| var.decls[0].name == "gl_ClipDistance")
            {
                match self.array_len(dim) {
                    Ok(n) => self.info.clip_declared = Some(n),
                    Err(e) => diags.push(e),
                }
            }
            return;
        }
        for d in &var.decls {
            let note = match &*d.name {
                "gl_FragCoord" => Some("glint keeps 'in vec4 gl_FragCoord;' with at most origin_upper_left: WebGPU's fragment coordinates have their origin at the top left and pixel centers at .5, so pixel_center_integer (and the GL default origin, bottom left) have no form here"),
                "gl_FragDepth" => Some("glint keeps 'out float gl_FragDepth;', with or without a depth layout qualifier (depth_any, depth_greater, depth_less, depth_unchanged)"),
                "gl_ClipDistance" => Some("glint keeps 'out float gl_ClipDistance[N];' in a vertex shader: WGSL's clip distances are vertex outputs"),
                "gl_CullDistance" => Some("WGSL has no cull distances: discard in the fragment shader instead"),
                _ => None,
            };
            if let Some(note) = note {
                diags.push(
                    Diagnostic::error(
                        "E0330",
                        format!(
                            "this redeclaration of the built-in '{}' is not supported",
                            d.name
                        ),
                    )
                    .at(self.toks[d.name_tok].span, "redeclared here")
                    .note(note),
                );
            } else if d.name.starts_with("gl_") {
                diags.push(
                    Diagnostic::error(
                        "E0306",
                        format!("'{}': names beginning with 'gl_' are reserved", d.name),
                    )
                    .at(self.toks[d.name_tok].span, "reserved name"),
                );
            }
        }
        let Some((storage, stok)) = var.quals.storage else {
            return;
        };
        let stok_span = self.toks[stok].span;
        match storage {
            Storage::Const => var.add_int_consts(&self.toks, &mut self.info.consts),
            Storage::Uniform => {
                for d in &var.decls {
                    let ty = match self.resolve(&var.ty, &d.array) {
                        Ok(t) => t,
                        Err(e) => {
                            diags.push(e);
                            continue;
                        }
                    };
                    let span = self.toks[d.name_tok].span;
                    if ty.is_opaque() {
                        if matches!(ty, Ty::Array(..)) {
                            diags.push(
                                Diagnostic::error(
                                    "E0314",
                                    format!("arrays of samplers ('{}') are not supported", d.name),
                                )
                                .at(span, "sampler array"),
                            );
                            continue;
                        }
                        let subpass = subpass_texture(&var.ty.name);
                        if let Some(texture) = &subpass {
                            diags.push(
                                Diagnostic::warning("W0311", format!("the subpass input '{}' becomes the texture '{texture} {}', read at this fragment's pixel", d.name, d.name))
                                    .at(span, "read with texelFetch at ivec2(gl_FragCoord.xy)")
                                    .note("WebGPU has no subpasses: end the pass that writes the attachment and bind its view here as a texture"),
                            );
                        }
                        if subpass.is_some() || is_separate_resource(&var.ty.name) {
                            let binding =
                                self.layout_u32(&var.quals, "binding", MAX_BINDING, diags);
                            let set = self
                                .layout_u32(&var.quals, "set", MAX_SET, diags)
                                .unwrap_or(0);
                            self.info.resources.push(ResourceDecl {
                                name: d.name.clone(),
                                ty: subpass.map_or_else(|| var.ty.name.clone(), Text::from),
                                set,
                                binding,
                                item: idx,
                                span,
                            });
                            continue;
                        }
                        if split_sampler(&var.ty.name).is_none() {
                            let name = var.ty.name.as_str();
                            let note = match name {
                                "samplerBuffer" | "isamplerBuffer" | "usamplerBuffer" | "textureBuffer" | "itextureBuffer" | "utextureBuffer" | "imageBuffer" | "iimageBuffer" | "uimageBuffer" => "WGSL has no buffer textures: read a storage buffer instead",
                                _ if name.contains("image") => "WGSL's storage textures are 1D, 2D, 2D arrays and 3D",
                                _ if name.contains("texture") => "WGSL's textures are 1D, 2D, 2D arrays, 3D, cubes, cube arrays and 2D multisampled",
                                _ => "glint splits combined samplers of 1D, 2D, 3D, cube and 2D and cube array textures (and lowers rectangle, 1D shadow and 1D array ones to 2D forms)",
                            };
                            diags.push(
                                Diagnostic::error(
                                    "E0315",
                                    format!("uniform type '{}' is not supported", var.ty.name),
                                )
                                .at(self.toks[var.ty.name_tok].span, "no WGSL form")
                                .note(note),
                            );
                            continue;
                        }
                        let binding = self.layout_u32(&var.quals, "binding", MAX_BINDING, diags);
                        let set = self
                            .layout_u32(&var.quals, "set", MAX_SET, diags)
                            .unwrap_or(0);
                        self.info.samplers.push(SamplerDecl {
                            name: d.name.clone(),
                            ty: var.ty.name.clone(),
                            set,
                            binding,
                            span,
                        });
                        continue;
                    }
                    let init = d.init.as_ref().map(|r| {
                        self.toks[r.clone()]
                            .iter()
                            .map(|t| &*t.text)
                            .collect::<Vec<_>>()
                            .join(" ")
                    });
                    self.info.uniforms.push(UniformDecl {
                        name: d.name.clone(),
                        ty,
                        span,
                        init,
                        item: idx,
                    });
                }
            }
            Storage::Attribute | Storage::Varying | Storage::In | Storage::Out => {
                let word = &*self.toks[stok].text;
                let legacy = matches!(storage, Storage::Attribute | Storage::Varying);
                if legacy && !v.has_attribute_varying() {
                    diags.push(
                        Diagnostic::error("E0316", format!("'{word}' is a reserved word in {v}"))
                            .at(stok_span, "removed in GLSL ES 300")
                            .note(if storage == Storage::Attribute {
                                "use 'in'"
                            } else {
                                "use 'out' in the vertex shader and 'in' in the fragment shader"
                            }),
                    );
                    return;
                }
                if !legacy && !v.has_in_out_globals() {
                    diags.push(
                        Diagnostic::error(
                            "E0317",
                            format!("'{word}' at global scope is not available in {v}"),
                        )
                        .at(stok_span, "needs GLSL 130 or GLSL ES 300")
                        .note(
                            if stage == Stage::Vertex && storage == Storage::In {
                                "use 'attribute'"
                            } else {
                                "use 'varying'"
                            },
                        ),
                    );
                    return;
                }
                if storage == Storage::Attribute && stage != Stage::Vertex {
                    diags.push(
                        Diagnostic::error("E0318", "'attribute' declares vertex inputs and cannot be used in a fragment shader")
                            .at(stok_span, "not a vertex shader"),
                    );
                    return;
                }
                if legacy && v.at_least(130, 300) && !v.is_es() {
                    diags.push(
                        Diagnostic::warning(
                            "W1006",
                            format!("'{word}' is deprecated since GLSL 130"),
                        )
                        .at(stok_span, "deprecated")
                        .note(if storage == Storage::Attribute {
                            "use 'in'"
                        } else {
                            "use 'out' in the vertex shader and 'in' in the fragment shader"
                        }),
                    );
                }
                let output = match storage {
                    Storage::Out => true,
                    Storage::Varying => stage == Stage::Vertex,
                    _ => false,
                };
                let location = self.layout_u32(&var.quals, "location", MAX_LOCATION, diags);
                // A fragment output's blend index (GL_ARB_blend_func_extended, GLSL 3.30):
                // index 1 is dual-source blending's second colour; index 0 alone is the
                // default and asks for nothing (`emit_io` leaves it out then).
                if output
                    && stage == Stage::Fragment
                    && self.layout_u32(&var.quals, "index", 1, diags) == Some(1)
                    && !self.info.dual_source
                {
                    self.info.dual_source = true;
                    let r = var.quals.layout_value("index").expect("read above");
                    diags.push(
                        Diagnostic::warning("W0312", "dual-source blending needs WebGPU's optional 'dual-source-blending' feature")
                            .at(tok_span(&self.toks, r), "the second source")
                            .note("ask the adapter for wgpu::Features::DUAL_SOURCE_BLENDING; the WGSL enables dual_source_blending"),
                    );
                }
                let interpolation = var.quals.interpolation.as_ref().map(|i| i.0.clone());
                for (k, d) in var.decls.iter().enumerate() {
                    let ty = match self.resolve(&var.ty, &d.array) {
                        Ok(t) => t,
                        Err(e) => {
                            diags.push(e);
                            continue;
                        }
                    };
                    let io = IoDecl {
                        name: d.name.clone(),
                        shown: None,
                        ty,
                        output,
                        interpolation: interpolation.clone(),
                        location: if k == 0 {
                            location
                        } else {
                            location.map(|l| l + k as u32)
                        },
                        span: self.toks[d.name_tok].span,
                        item: idx,
                        decl: k,
                    };
                    if io_ok(&io, stage, diags) {
                        self.info.io.push(io);
                    }
                }
            }
            _ => {}
        }
    }
}

/// Whether `io` can be a stage input or output of `stage` (reported where not).
pub(super) fn io_ok(io: &IoDecl, stage: Stage, diags: &mut Vec<Diagnostic>) -> bool {
    let (name, ty, span) = (io.shown(), &io.ty, io.span);
    let first = io.location.unwrap_or(0);
    if u64::from(first) + u64::from(ty.location_count()) > u64::from(MAX_LOCATION) + 1 {
        diags.push(
            Diagnostic::error(
                "E0327",
                format!(
                    "'{name}' of type {ty} takes {} locations from location {first}; glint takes locations 0 to {MAX_LOCATION}",
                    ty.location_count()
                ),
            )
            .at(span, "too many locations"),
        );
        return false;
    }
    let interpolation = io.interpolation.as_deref();
    let output = io.output;
    let integer = matches!(ty.scalar(), Some(Scalar::Int | Scalar::Uint));
    let problem = if matches!(ty, Ty::Struct(_) | Ty::Opaque(_))
        || matches!(ty, Ty::Array(e, _) if matches!(**e, Ty::Struct(_)))
    {
        (
            "E0319",
            format!("'{name}': stage inputs and outputs of type '{ty}' are not supported"),
            "struct or opaque interface variable",
        )
    } else if ty.scalar() == Some(Scalar::Bool) {
        (
            "E0320",
            format!("'{name}': stage inputs and outputs cannot be bool"),
            "bool interface variable",
        )
    } else if integer && stage == Stage::Fragment && !output && interpolation != Some("flat") {
        (
            "E0321",
            format!("integer fragment input '{name}' must be qualified 'flat'"),
            "integers are not interpolated",
        )
    } else {
        return true;
    };
    diags.push(Diagnostic::error(problem.0, problem.1).at(span, problem.2));
    false
}

/// `vec2(1.0, 2.0, 3.0)`: a vector constructor given more literal scalars than it has
/// components (naga drops the extra ones; GLSL rejects them).
pub(super) fn literal_constructor_overflow(name: &str, toks: &[Token], open: usize) -> bool {
    let Some(Ty::Vector(_, n)) = Ty::from_name(name, |_| false) else {
        return false;
    };
    let mut args = 1;
    let mut i = open + 1;
    while let Some(t) = toks.get(i) {
        match &*t.text {
            ")" => return args > n as usize,
            "," => args += 1,
            "-" | "+" => {}
            _ if matches!(t.kind, Kind::Int | Kind::Float) || t.is("true") || t.is("false") => {}
            _ => return false,
        }
        i += 1;
    }
    false
}

pub(super) const COMPAT_BUILTINS: &[&str] = &[
    "gl_Vertex",
    "gl_Normal",
    "gl_Color",
    "gl_SecondaryColor",
    "gl_MultiTexCoord0",
    "gl_MultiTexCoord1",
    "gl_MultiTexCoord2",
    "gl_MultiTexCoord3",
    "gl_MultiTexCoord4",
    "gl_MultiTexCoord5",
    "gl_MultiTexCoord6",
    "gl_MultiTexCoord7",
    "gl_FogCoord",
    "gl_ModelViewMatrix",
    "gl_ProjectionMatrix",
    "gl_ModelViewProjectionMatrix",
    "gl_NormalMatrix",
    "gl_TextureMatrix",
    "gl_ModelViewMatrixInverse",
    "gl_FrontColor",
    "gl_BackColor",
    "gl_TexCoord",
    "gl_LightSource",
    "gl_FrontMaterial",
    "gl_LightModel",
    "gl_FogFragCoord",
    "gl_ClipVertex",
    "ftransform",
];

/// WebGPU's `maxClipDistances` (and GL's minimum `gl_MaxClipDistances`).
pub(super) const MAX_CLIP_DISTANCES: u32 = 8;

/// The largest `layout(location = N)` glint takes (GL's and WebGPU's limits are far lower; a
/// larger number is a typo or an attack, and location arithmetic stays far from overflow).
pub(super) const MAX_LOCATION: u32 = 1023;

/// `layout(std140) uniform;`, `layout(shared, column_major) uniform;`,
/// `layout(std430) buffer;`: the layout later blocks of that storage take by default (GLSL
/// 4.60, 4.4.5), declaring nothing.
pub(super) fn is_default_block_layout(q: &parse::Qualifiers) -> bool {
    matches!(q.storage(), Some(Storage::Uniform | Storage::Buffer))
        && !q.layout.is_empty()
        && q.other.is_empty()
        && q.interpolation.is_none()
}

/// Vulkan's GLSL's separate textures (`texture2D`, `utexture3D`, ...), samplers (`sampler`,
/// `samplerShadow`) and storage images (`image2D`, `uimage2DArray`, ...): naga takes them
/// as they are written. Buffer textures and subpass inputs are not among them.
pub(super) fn is_separate_resource(ty: &str) -> bool {
    // The dimensions WGSL's sampled and storage textures have.
    let kind = |t: &str| match (t.strip_prefix("texture"), t.strip_prefix("image")) {
        (Some(dim), _) => matches!(
            dim,
            "1D" | "2D" | "2DArray" | "3D" | "Cube" | "CubeArray" | "2DMS"
        ),
        (_, Some(dim)) => matches!(dim, "1D" | "2D" | "2DArray" | "3D"),
        _ => false,
    };
    matches!(ty, "sampler" | "samplerShadow") || crate::types::opaque_stems(ty).any(kind)
}

/// The texture a subpass input (GL_KHR_vulkan_glsl) is read from in WebGPU, which has no
/// subpasses: `subpassInput` is `texture2D`, `usubpassInputMS` is `utexture2DMS`. A subpass
/// load reads the attachment at the fragment's own pixel, as `texelFetch` at
/// `ivec2(gl_FragCoord.xy)` reads the texture (the rewrite writes each `subpassLoad` so).
pub(super) fn subpass_texture(ty: &str) -> Option<String> {
    let (prefix, rest) = match ty.as_bytes().first() {
        Some(b'i' | b'u') => ty.split_at(1),
        _ => ("", ty),
    };
    match rest {
        "subpassInput" => Some(format!("{prefix}texture2D")),
        "subpassInputMS" => Some(format!("{prefix}texture2DMS")),
        _ => None,
    }
}

/// The bit width of a scalar, vector or matrix type of an explicit width other than 32
/// (GL_EXT_shader_explicit_arithmetic_types: `float16_t`, `f16vec4`, `u8vec2`, `int64_t`, ...),
/// which WGSL lacks; `double` and `dvec` are E0305 by their own rule.
fn explicit_width(name: &str) -> Option<u32> {
    // Most names fail on their first and last bytes (the scan asks of every token).
    let b = name.as_bytes();
    if !matches!(b.first(), Some(b'f' | b'i' | b'u'))
        || !b.last().is_some_and(|l| *l == b't' || l.is_ascii_digit())
    {
        return None;
    }
    let rest = name
        .strip_prefix("float")
        .or_else(|| name.strip_prefix("uint"))
        .or_else(|| name.strip_prefix("int"))
        .and_then(|r| r.strip_suffix("_t"))
        .or_else(|| {
            let r = name.strip_prefix(['f', 'i', 'u'])?;
            let digits = r.bytes().take_while(u8::is_ascii_digit).count();
            let (bits, shape) = r.split_at(digits);
            (shape.starts_with("vec") || shape.starts_with("mat")).then_some(bits)
        })?;
    let bits: u32 = rest.parse().ok()?;
    matches!(bits, 8 | 16 | 64).then_some(bits)
}

/// A built-in function of an extension WebGPU has no form of: why, and what to write instead.
fn lacking_function(name: &str) -> Option<(&'static str, &'static str)> {
    // Most names fail on their first byte (the scan asks of every identifier).
    if !matches!(
        name.as_bytes().first(),
        Some(b'i' | b's' | b'd' | b'b' | b'e')
    ) {
        return None;
    }
    if name.starts_with("imageAtomic") {
        return Some((
            "WebGPU has no atomics on storage textures",
            "keep the values in a storage buffer of uints, one a pixel (index y * width + x), and use atomicAdd, atomicMax, atomicExchange ... on its elements",
        ));
    }
    if name.starts_with("sparseTexture") || name.starts_with("sparseTexel") {
        return Some((
            "WebGPU has no sparse (partially resident) textures",
            "sample the texture with texture(), textureLod() ...: every texel of a WebGPU texture is resident",
        ));
    }
    match name {
        "debugPrintfEXT" => Some((
            "WebGPU's shaders cannot print",
            "write the values to a storage buffer and read it back (glint-runtime's read_buffer)",
        )),
        "beginInvocationInterlockARB" | "endInvocationInterlockARB" => Some((
            "WebGPU has no fragment shader interlock",
            "order the writes with atomics on a storage buffer instead",
        )),
        _ => None,
    }
}

/// Error E0305 for a type of `bits` other than 32 ([`explicit_width`]).
fn width_error(name: &str, bits: u32, span: Span) -> Diagnostic {
    Diagnostic::error(
        "E0305",
        format!("'{name}' ({bits}-bit) is not supported by glint's targets"),
    )
    .at(span, "no WGSL form")
    .note("WGSL's scalars are 32-bit (f16 only with WebGPU's shader-f16 feature, which glint does not write): use float, int, uint and their vectors, and packHalf2x16 or bit operations to store narrower values")
}
