//! lower -> naga glsl-in -> naga Validator (all checks) -> SPIR-V and WGSL, the WGSL parsed and
//! validated again, its uniform layouts checked against the module's; then the other targets
//! (`crate::targets`). One file of about 1 250 lines (200 of them tests): the passes that
//! prepare a validated module for the WGSL writer (deep expressions named, fall-through
//! refused, derivatives) are read with the stage compile that runs them, and the order in
//! which the checks, targets, limits and lints run (beside each other on a large program)
//! with the stage compile too.

use std::borrow::Cow;
use std::panic::{catch_unwind, AssertUnwindSafe};

use glint_compat::{lower_program, Diagnostic, Files, Input, LoweredStage, Span, Stage};
use naga::valid::{Capabilities, ModuleInfo, ValidationFlags, Validator};

use crate::errors::{self, panic_message};
use crate::model::{Compiled, CompiledStage, Options};
use crate::targets::{naga_stage, BindingMap, Target, TargetOutput};

fn internal(files: &Files, stage: &LoweredStage, what: &str, msg: String) -> Diagnostic {
    Diagnostic::error(
        "E9000",
        format!("internal error in {what} while compiling {}: {msg}", files.get(stage.file).name),
    )
    .at(Span::new(stage.file, 0, 0), "in this file")
    .note("this is a bug in glint or naga, not in the shader; please report it with the shader attached")
}

/// Runs a naga back end that should not fail on a validated module: a panic or an error is an
/// internal error naming the file.
fn guarded<T, E: std::fmt::Display>(
    files: &Files,
    lowered: &LoweredStage,
    what: &str,
    f: impl FnOnce() -> Result<T, E>,
) -> Result<T, Vec<Diagnostic>> {
    match catch_unwind(AssertUnwindSafe(f)) {
        Err(p) => Err(vec![internal(files, lowered, what, panic_message(&*p))]),
        Ok(Err(e)) => Err(vec![internal(files, lowered, what, e.to_string())]),
        Ok(Ok(v)) => Ok(v),
    }
}

/// A storage buffer the vertex shader reads and the fragment shader writes: one bind group
/// layout entry holds it, and WebGPU's entries visible to a vertex shader are read-only
/// (front_fixes::storage_read_only makes each stage's so where it only reads).
fn vertex_read_fragment_written(stages: &[CompiledStage]) -> Option<Diagnostic> {
    let (vertex, fragment) = match stages {
        [v, f] if v.stage() == Stage::Vertex && f.stage() == Stage::Fragment => (v, f),
        _ => return None,
    };
    for (h, g) in vertex.module.global_variables.iter() {
        if !matches!(g.space, naga::AddressSpace::Storage { .. })
            || !crate::usage::references(&vertex.module, h)
        {
            continue;
        }
        let Some((fh, fg)) = fragment
            .module
            .global_variables
            .iter()
            .find(|(_, f)| f.binding.is_some() && f.binding == g.binding)
        else {
            continue;
        };
        let writes = matches!(fg.space, naga::AddressSpace::Storage { access } if access.contains(naga::StorageAccess::STORE));
        if writes && crate::usage::references(&fragment.module, fh) {
            let name = fg.name.as_deref().unwrap_or("this buffer");
            let span = fragment.module.global_variables.get_span(fh);
            return Some(
                Diagnostic::error(
                    "E0339",
                    format!("the vertex shader reads the storage buffer '{name}' the fragment shader writes: WebGPU's vertex shaders may only read storage"),
                )
                .at(errors::map_span(&fragment.lowered, span), "read-write here")
                .also(errors::map_span(&vertex.lowered, vertex.module.global_variables.get_span(h)), "read by the vertex shader")
                .note("one bind group entry holds the buffer for both stages, and an entry a vertex shader sees must be read-only: give each stage a buffer of its own"),
            );
        }
    }
    None
}

/// Is `d` an internal error (exit status 3) rather than an error in the input?
pub fn is_internal(d: &Diagnostic) -> bool {
    d.code == "E9000"
}

/// Compiles a program: one file per stage, linked.
///
/// # Errors
/// Every diagnostic found (errors and warnings) when any stage fails; internal errors (a panic
/// inside naga, invalid output) have code `E9000`.
pub fn compile_program(
    files: &Files,
    inputs: &[Input],
    options: &Options,
) -> Result<Compiled, Vec<Diagnostic>> {
    // A bug anywhere in glint (the lowering, the lints, the reflection) is an internal error
    // naming the file, not a panic in the caller's build script or editor. naga's parsers
    // recurse once per level of an expression: the compile runs on a stack of its own, sized
    // for the nesting the front end lets through, whatever thread calls it (a test thread has
    // 2 MB, a build script 8 MB).
    let guarded = || {
        catch_unwind(AssertUnwindSafe(|| {
            compile_unguarded(files, inputs, options)
        }))
    };
    // The main thread's stack (8 MB by default) is less than MIN_STACK, and asking how much
    // is left of it reads /proc: it always compiles on a stack of its own. Other threads (a
    // test's has 2 MB, a worker's may have plenty) ask.
    #[cfg(not(target_family = "wasm"))]
    let result = {
        let here = std::thread::current().name() != Some("main")
            && stacker::remaining_stack().is_some_and(|r| r >= MIN_STACK);
        if here {
            guarded()
        } else {
            stacker::grow(COMPILE_STACK, guarded)
        }
    };
    // WebAssembly has one stack, its size fixed when the module is linked (glint-wasm links
    // a deep one), and no threads: the compile runs here, and `on_thread` runs inline.
    #[cfg(target_family = "wasm")]
    let result = guarded();
    match result {
        Ok(r) => r,
        Err(p) => {
            // Looked up without indexing: the panic may have come from a bad file id.
            let file = inputs
                .first()
                .map(|i| i.file)
                .filter(|f| files.iter().any(|(id, _)| id == *f));
            let name = file
                .and_then(|f| files.iter().find(|(id, _)| *id == f))
                .map_or_else(|| "the program".to_string(), |(_, sf)| sf.name.clone());
            let mut d = Diagnostic::error(
                "E9000",
                format!("internal error in glint while compiling {name}: {}", panic_message(&*p)),
            )
            .note("this is a bug in glint, not in the shader; please report it with the shader attached");
            if let Some(f) = file {
                d = d.at(Span::new(f, 0, 0), "in this file");
            }
            Err(vec![d])
        }
    }
}

/// Reads what `inputs` include into `files` ([`glint_compat::load_includes`]), then compiles
/// the program: the include errors when there are any, else [`compile_program`]'s result.
///
/// # Errors
/// As [`compile_program`], or the include errors.
pub fn compile_with_includes(
    files: &mut Files,
    inputs: &[Input],
    options: &Options,
) -> Result<Compiled, Vec<Diagnostic>> {
    let errors = glint_compat::load_includes(files, inputs, &options.lower);
    if errors.is_empty() {
        compile_program(files, inputs, options)
    } else {
        Err(errors)
    }
}

/// [`compile_with_includes`] with the included files read through `loader`
/// ([`glint_compat::load_includes_with`]): a browser page's tabs, an editor's buffers.
///
/// # Errors
/// As [`compile_program`], or the include errors.
pub fn compile_with_loader(
    files: &mut Files,
    inputs: &[Input],
    options: &Options,
    loader: &dyn glint_compat::Loader,
) -> Result<Compiled, Vec<Diagnostic>> {
    let errors = glint_compat::load_includes_with(files, inputs, &options.lower, loader);
    if errors.is_empty() {
        compile_program(files, inputs, options)
    } else {
        Err(errors)
    }
}

/// The stack a compile runs on when the caller's has less than [`MIN_STACK`] left (mapped
/// on demand: only what it touches is memory).
pub const COMPILE_STACK: usize = 256 << 20;

/// A caller's thread with this much stack left compiles on it (a worker made with a deep
/// stack, as the CLI's and the compile's own threads are); any other gets [`COMPILE_STACK`]
/// (mapping it costs as much as a tenth of a small compile). The process's 8 MB is not
/// enough for every nesting the front end lets through in a debug build.
pub const MIN_STACK: usize = 64 << 20;

/// A program whose lowered stages hold more than this many bytes compiles its stages, and
/// checks their WGSL, on threads of their own: below it a thread costs more than it saves
/// (the lecture's program is some 4 KB).
const PARALLEL_BYTES: usize = 64 << 10;

/// Runs `f` on a scoped thread with [`COMPILE_STACK`] (naga recurses per level of nesting),
/// or here when no thread can be made; a panic there is resumed here, where
/// [`compile_program`]'s guard reports it.
fn on_thread<'scope, T: Send + 'scope>(
    scope: &'scope std::thread::Scope<'scope, '_>,
    f: impl FnOnce() -> T + Send + 'scope,
) -> Box<dyn FnOnce() -> T + 'scope> {
    // Held where both sides reach it: a thread that cannot start leaves `f` to run here.
    let f = std::sync::Arc::new(std::sync::Mutex::new(Some(f)));
    let spawned = std::thread::Builder::new()
        .stack_size(COMPILE_STACK)
        .spawn_scoped(scope, {
            let f = std::sync::Arc::clone(&f);
            move || {
                let f = f.lock().ok().and_then(|mut g| g.take());
                f.map(|f| f())
            }
        });
    match spawned {
        Ok(handle) => Box::new(move || match handle.join() {
            Ok(Some(t)) => t,
            // The thread started but found nothing to run: `f` was taken here (never).
            Ok(None) => unreachable!("the closure runs once"),
            Err(p) => std::panic::resume_unwind(p),
        }),
        Err(_) => {
            let f = f.lock().ok().and_then(|mut g| g.take());
            let t = f.expect("a thread that did not start took nothing")();
            Box::new(move || t)
        }
    }
}

fn compile_unguarded(
    files: &Files,
    inputs: &[Input],
    options: &Options,
) -> Result<Compiled, Vec<Diagnostic>> {
    let (mut program, mut warnings) = lower_program(files, inputs, &options.lower)?;
    // Each stage's lowered source moves into its compiled stage.
    let lowered = std::mem::take(&mut program.stages);
    let parallel = lowered.iter().map(|s| s.source.len()).sum::<usize>() > PARALLEL_BYTES;
    let block = program
        .uniform_binding
        .map(|b| (b, program.uniform_instance_name.as_str()));
    let results: Vec<Result<CompiledStage, Vec<Diagnostic>>> = if parallel && lowered.len() > 1 {
        // The stages are independent until linking: all but the first on threads of their own.
        std::thread::scope(|scope| {
            let mut stages = lowered.into_iter();
            let first = stages.next();
            let others: Vec<_> = stages
                .map(|lowered| {
                    on_thread(scope, move || compile_stage(files, block, lowered, options))
                })
                .collect();
            let mut results: Vec<_> = first
                .map(|lowered| compile_stage(files, block, lowered, options))
                .into_iter()
                .collect();
            results.extend(others.into_iter().map(|join| join()));
            results
        })
    } else {
        lowered
            .into_iter()
            .map(|lowered| compile_stage(files, block, lowered, options))
            .collect()
    };
    let mut stages = Vec::new();
    let mut errors = Vec::new();
    for r in results {
        match r {
            Ok(s) => stages.push(s),
            Err(mut e) => errors.append(&mut e),
        }
    }
    if !errors.is_empty() {
        warnings.append(&mut errors);
        return Err(warnings);
    }
    if let Some(d) = vertex_read_fragment_written(&stages) {
        warnings.push(d);
        return Err(warnings);
    }
    let binding_map = BindingMap::of(stages.iter().map(|s| &s.module));
    let mut compiled = Compiled {
        program,
        stages,
        warnings,
        binding_map,
    };
    // The WGSL check reads each stage's module and WGSL, whole or in parts
    // (`crate::wgsl_parts`); the other targets, the limits and the lints read the same and
    // write nothing: on a large program they run beside it, and the parts left when they are
    // done are shared between two threads.
    // Each stage's buffer layouts, once: every part of its WGSL is compared with them.
    let layouts: Vec<BufferLayouts> = if options.wgsl && options.verify_wgsl {
        compiled
            .stages
            .iter()
            .map(|st| buffer_layouts(&st.module))
            .collect()
    } else {
        Vec::new()
    };
    let jobs: Vec<(&CompiledStage, &BufferLayouts, Cow<'_, str>)> = compiled
        .stages
        .iter()
        .zip(&layouts)
        .filter_map(|(st, layout)| Some((st, layout, st.wgsl.as_deref()?)))
        .flat_map(|(st, layout, wgsl)| match crate::wgsl_parts::parts(wgsl) {
            None => vec![(st, layout, Cow::Borrowed(wgsl))],
            Some(parts) => parts
                .into_iter()
                .map(|part| (st, layout, Cow::Owned(part)))
                .collect(),
        })
        .collect();
    let next = std::sync::atomic::AtomicUsize::new(0);
    // Checks the jobs not yet taken, and returns the failures with their job's index: the first
    // by index is reported, whichever thread found it.
    let check = || {
        let mut failed = Vec::new();
        loop {
            let k = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
            let Some((st, layouts, text)) = jobs.get(k) else {
                return failed;
            };
            if let Err(e) = check_wgsl(files, &st.lowered, layouts, text) {
                failed.push((k, e));
                if !parallel {
                    return failed;
                }
            }
        }
    };
    let rest = |compiled: &Compiled| {
        let outputs = target_outputs(files, inputs, options, compiled);
        let limits = crate::limits::check(compiled);
        let lints = if options.lints && !limits.iter().any(Diagnostic::is_error) {
            crate::lint::lint(compiled)
        } else {
            Vec::new()
        };
        (outputs, limits, lints)
    };
    let (mut failed, (outputs, limits, lints)) = if parallel && jobs.len() > 1 {
        std::thread::scope(|scope| {
            let helper = on_thread(scope, check);
            let rest = rest(&compiled);
            let mut failed = check();
            failed.append(&mut helper());
            (failed, rest)
        })
    } else {
        (check(), rest(&compiled))
    };
    drop(jobs);
    failed.sort_by_key(|(k, _)| *k);
    if let Some((_, mut e)) = failed.into_iter().next() {
        compiled.warnings.append(&mut e);
        return Err(compiled.warnings);
    }
    match outputs {
        Ok(outputs) => {
            for (stage, outputs) in compiled.stages.iter_mut().zip(outputs) {
                stage.outputs = outputs;
            }
        }
        Err(mut e) => {
            compiled.warnings.append(&mut e);
            return Err(compiled.warnings);
        }
    }
    if limits.iter().any(Diagnostic::is_error) {
        let mut all = compiled.warnings;
        all.extend(limits);
        return Err(all);
    }
    compiled.warnings.extend(limits);
    compiled.warnings.extend(lints);
    Ok(compiled)
}

/// `stage`'s lowered source through naga's GLSL front end and validator, the default block's
/// instance given glint's name.
fn module_of(
    files: &Files,
    block: Option<(u32, &str)>,
    lowered: &LoweredStage,
) -> Result<(naga::Module, ModuleInfo), Vec<Diagnostic>> {
    let source = lowered.source.as_str();
    let parsed = catch_unwind(AssertUnwindSafe(|| {
        naga::front::glsl::Frontend::default().parse(
            &naga::front::glsl::Options::from(naga_stage(lowered.stage)),
            source,
        )
    }));
    let mut module = match parsed {
        Err(p) => {
            return Err(vec![internal(
                files,
                lowered,
                "naga's GLSL front end",
                panic_message(&*p),
            )])
        }
        Ok(Err(e)) => {
            // naga's front end reports some errors twice (a qualifier it does not take, once
            // per pass over the declaration): each once.
            let mut diags: Vec<Diagnostic> = Vec::with_capacity(e.errors.len());
            for d in e.errors.iter().map(|e| errors::from_glsl(lowered, e)) {
                let same = |x: &Diagnostic| {
                    x.code == d.code && x.message == d.message && x.labels == d.labels
                };
                if !diags.iter().any(same) {
                    diags.push(d);
                }
            }
            return Err(diags);
        }
        Ok(Ok(m)) => m,
    };
    if let Some((binding, name)) = block {
        name_uniform_instance(&mut module, binding, name);
    }
    if let Some(n) = lowered.clip_distances {
        size_clip_distances(&mut module, n);
    }
    crate::front_fixes::call_order(&mut module);
    crate::front_fixes::workgroup_barriers(&mut module);
    crate::front_fixes::memory_barriers(&mut module);
    let atomics = crate::atomics::lower(&mut module);
    // After the atomics: a block holding atomics is one of those that cannot be loaded whole.
    crate::front_fixes::member_loads(&mut module);
    crate::front_fixes::out_arguments(&mut module);
    crate::front_fixes::switch_cases_that_end(&mut module);
    crate::front_fixes::vector_lengths(&mut module);
    let gathers = crate::front_fixes::gathers(&mut module);
    if !gathers.is_empty() {
        return Err(gathers
            .iter()
            .map(|&span| {
                Diagnostic::error(
                    "E0346",
                    "textureGather's component must be a constant integer from 0 to 3",
                )
                .at(errors::map_span(lowered, span), "not such a constant")
                .note("write the component as a literal (0 for red, 1 green, 2 blue, 3 alpha) or a const int; GLSL and WGSL both take a constant only")
            })
            .collect());
    }
    let vertex_writes = crate::front_fixes::storage_read_only(&mut module);
    if !vertex_writes.is_empty() {
        return Err(vertex_writes
            .iter()
            .map(|&(h, span)| {
                let g = &module.global_variables[h];
                let name = g.name.as_deref().unwrap_or("this resource");
                let what = match g.space {
                    naga::AddressSpace::Storage { .. } => "storage buffer",
                    _ => "storage image",
                };
                Diagnostic::error(
                    "E0339",
                    format!("the vertex shader writes the {what} '{name}': WebGPU's vertex shaders may only read storage"),
                )
                .at(errors::map_span(lowered, span), "written by the vertex shader")
                .note("write it from a compute or fragment shader, or pass the value on to the fragment shader as an output")
            })
            .collect());
    }
    if let Err(unlowered) = &atomics {
        return Err(unlowered
            .iter()
            .map(|u| {
                Diagnostic::error(
                    "E1400",
                    format!(
                        "'{}' takes a member of a buffer block or a shared variable",
                        u.builtin
                    ),
                )
                .at(errors::map_span(lowered, u.span), "not such memory")
                .note("atomic functions work on an int or uint of a storage buffer or shared memory (a member, an element, or the whole variable), which other invocations can see")
            })
            .collect());
    }
    let mut info = validate(files, lowered, &module)?;
    if matches!(atomics, Ok(true)) {
        guarded(files, lowered, "naga's compaction", || {
            crate::atomics::prune(&mut module);
            Ok::<(), String>(())
        })?;
        info = validate(files, lowered, &module)?;
    }
    Ok((module, info))
}

/// Gives `gl_ClipDistance` its `n` elements: naga's GLSL front end declares the built-in as an
/// array without a size, which no backend can write. The private global, the entry point's
/// output member and the output struct (laid out again) get `array<f32, n>`.
fn size_clip_distances(module: &mut naga::Module, n: u32) {
    use naga::{ArraySize, Binding, BuiltIn, Expression, Type, TypeInner};
    let Some(n) = std::num::NonZeroU32::new(n) else {
        return;
    };

    let dynamic = |module: &naga::Module, ty: naga::Handle<Type>| {
        matches!(
            module.types[ty].inner,
            TypeInner::Array {
                size: ArraySize::Dynamic,
                ..
            }
        )
    };
    let Some(result) = module
        .entry_points
        .first()
        .and_then(|ep| ep.function.result.as_ref())
    else {
        return;
    };
    let old_struct = result.ty;
    let TypeInner::Struct { members, .. } = module.types[old_struct].inner.clone() else {
        return;
    };
    let Some(member) = members.iter().find(|m| {
        matches!(m.binding, Some(Binding::BuiltIn(BuiltIn::ClipDistances))) && dynamic(module, m.ty)
    }) else {
        return;
    };
    let TypeInner::Array { base, stride, .. } = module.types[member.ty].inner else {
        return;
    };
    let old_array = member.ty;
    let sized = module.types.insert(
        Type {
            name: None,
            inner: TypeInner::Array {
                base,
                size: ArraySize::Constant(n),
                stride,
            },
        },
        naga::Span::UNDEFINED,
    );
    for (_, g) in module.global_variables.iter_mut() {
        if g.ty == old_array && g.space == naga::AddressSpace::Private {
            g.ty = sized;
        }
    }
    // The output struct, its members one after another as naga's front end lays them out
    // (an interface struct is no memory layout).
    let mut offset = 0u32;
    let mut new_members = members.clone();
    for m in &mut new_members {
        if m.ty == old_array {
            m.ty = sized;
        }
        m.offset = offset;
        offset += module.types[m.ty].inner.size(module.to_ctx());
    }
    let new_struct = module.types.insert(
        Type {
            name: module.types[old_struct].name.clone(),
            inner: TypeInner::Struct {
                members: new_members,
                span: offset,
            },
        },
        naga::Span::UNDEFINED,
    );
    let ep = &mut module.entry_points[0];
    if let Some(r) = ep.function.result.as_mut() {
        r.ty = new_struct;
    }

    for (_, e) in ep.function.expressions.iter_mut() {
        if let Expression::Compose { ty, .. } = e {
            if *ty == old_struct {
                *ty = new_struct;
            }
        }
    }
    // The unsized types go: a writer would write them still.
    naga::compact::compact(module, naga::compact::KeepUnused::Yes);
}

fn compile_stage(
    files: &Files,
    block: Option<(u32, &str)>,
    stage: LoweredStage,
    options: &Options,
) -> Result<CompiledStage, Vec<Diagnostic>> {
    let lowered = &stage;
    let naga_stage = naga_stage(lowered.stage);
    let (mut module, info) = module_of(files, block, lowered)?;

    let mut flags = naga::back::spv::WriterFlags::LABEL_VARYINGS;
    if options.spv_flip_y {
        flags |= naga::back::spv::WriterFlags::ADJUST_COORDINATE_SPACE;
    }
    let spv_options = naga::back::spv::Options {
        lang_version: (1, 0),
        flags,
        // With no binding map, naga decorates each resource with its own group and binding.
        fake_missing_bindings: true,
        ..naga::back::spv::Options::default()
    };
    let pipeline = naga::back::spv::PipelineOptions {
        shader_stage: naga_stage,
        entry_point: "main".into(),
    };
    let write_spirv = |module: &naga::Module| {
        guarded(files, lowered, "naga's SPIR-V writer", || {
            let (module, info) = crate::targets::without_overrides(module, &info)?;
            naga::back::spv::write_vec(&module, &info, &spv_options, Some(&pipeline))
                .map_err(|e| e.to_string())
        })
    };
    let write_wgsl = |module: &naga::Module| {
        guarded(files, lowered, "naga's WGSL writer", || {
            naga::back::wgsl::write_string(module, &info, naga::back::wgsl::WriterFlags::empty())
        })
    };
    // WGSL readers limit how deeply an expression nests (naga's parser at 200 levels, so a
    // sum of 200 terms could not be read back); naming every 32nd level keeps each statement
    // shallow. The SPIR-V writer evaluates every named expression, used or not: the SPIR-V is
    // written before the names unless each one names an expression that is used anyway (and
    // before a fall-through is refused, so that a SPIR-V writer's failure is the one reported).
    let deep = DeepNames::of(&module, &info);
    if let Some(d) = crate::uniformity::divergent_barriers(&module).filter(|_| options.wgsl) {
        return Err(vec![Diagnostic::error(
            "E1204",
            "this barrier is reached by only some invocations of the workgroup, which WGSL forbids",
        )
        .at(errors::map_span(lowered, d.barrier), "not every invocation reaches it")
        .also(errors::map_span(lowered, d.cause), "invocations part here")
        .note("WGSL requires every workgroup barrier in uniform control flow (tint refuses the shader otherwise): instead of returning early, put the work under the condition (`if (index < count) { ... }`) and keep each barrier outside it, where every invocation reaches it; or leave WGSL out of the targets")
        .note("WGSL counts as differing between invocations the invocation's own built-ins, read-write storage, shared memory and module-scope private variables, where glint keeps GLSL's globals and built-ins: a condition on gl_WorkGroupID or on a global variable counts too; a uniform block's value does not")]);
    }
    let fall_through = fall_through_switch(&module).filter(|_| options.wgsl);
    let spirv_first = if fall_through.is_some() || deep.names_unused(&info) {
        Some(write_spirv(&module)?)
    } else {
        None
    };
    deep.apply(&mut module);
    if let Some(span) = fall_through {
        return Err(vec![Diagnostic::error(
            "E1203",
            "a switch case falls through into the next one, which WGSL cannot express",
        )
        .at(errors::map_span(lowered, span), "a case of this switch has no 'break'")
        .note("end each case with 'break' (repeat the next case's statements where the fall-through was meant); an empty case that shares the next one's statements ('case 1: case 2: ...') is fine; or leave WGSL out of the targets")]);
    }
    let (spirv, wgsl) = match spirv_first {
        // On a large stage the two writers read the module side by side.
        None if options.wgsl && lowered.source.len() > PARALLEL_BYTES => {
            let (spirv, wgsl) = std::thread::scope(|scope| {
                let spirv = on_thread(scope, || write_spirv(&module));
                let wgsl = write_wgsl(&module);
                (spirv(), wgsl)
            });
            (spirv?, Some(wgsl?))
        }
        spirv => (
            spirv.map_or_else(|| write_spirv(&module), Ok)?,
            options.wgsl.then(|| write_wgsl(&module)).transpose()?,
        ),
    };
    let wgsl = wgsl.map(|mut wgsl| {
        if uses_derivatives(&module) {
            wgsl.insert_str(0, DERIVATIVE_UNIFORMITY_OFF);
        }
        crate::workgroup::size_by_overrides(&mut wgsl, lowered.workgroup_size_ids);
        wgsl
    });
    Ok(CompiledStage {
        lowered: stage,
        module,
        info,
        spirv,
        wgsl,
        outputs: Vec::new(),
    })
}

/// The program's stages lowered with `lower` instead, as validated naga modules (for a
/// target that needs a different lowering; nothing is written from them but that target).
fn relower(
    files: &Files,
    inputs: &[Input],
    lower: &glint_compat::Options,
) -> Result<Vec<(Stage, naga::Module, ModuleInfo)>, Vec<Diagnostic>> {
    let (program, _) = lower_program(files, inputs, lower)?;
    let block = program
        .uniform_binding
        .map(|b| (b, program.uniform_instance_name.as_str()));
    program
        .stages
        .iter()
        .map(|stage| {
            // As the compile's own module is after its SPIR-V: deep expressions named.
            let (mut m, i) = module_of(files, block, stage)?;
            name_deep_expressions(&mut m, &i);
            Ok((stage.stage, m, i))
        })
        .collect()
}

/// Whether any function of `module` calls `inverse()`.
fn uses_inverse(module: &naga::Module) -> bool {
    crate::usage::any_expression(module, |e| {
        matches!(
            e,
            naga::Expression::Math {
                fun: naga::MathFunction::Inverse,
                ..
            }
        )
    })
}

/// A target's refusal, at the first use in the stage's code (not its comments) of a word that
/// needs what the target lacks (else at the file's start).
fn target_error(
    files: &Files,
    file: glint_compat::FileId,
    e: &crate::targets::TargetError,
) -> Diagnostic {
    // The file's tokens (glint-compat's lexer: comments are no tokens).
    let at = glint_compat::lex::lex(file, &files.get(file).text, &mut Vec::new())
        .into_iter()
        .find(|t| e.words.iter().any(|w| t.is(w)))
        .map(|t| t.span);
    let (span, label) = match at {
        Some(span) => (span, format!("{} cannot express this", e.target)),
        None => (Span::new(file, 0, 0), "in this shader".to_string()),
    };
    Diagnostic::error(
        "E1300",
        format!(
            "this stage cannot be written as {}: {}",
            e.target, e.message
        ),
    )
    .at(span, label)
    .note(format!(
        "write it without this construct, or leave {} out of the targets",
        e.target
    ))
}

/// Each stage's outputs in the other languages `options` asks for (every target but the
/// SPIR-V and WGSL the compile writes itself), in stage order; the errors alone when a target
/// lacks what the program uses. The GLSL targets keep GL's clip space: when the program's
/// vertex stage got the depth remap, it is lowered and validated once more without it for
/// them.
fn target_outputs(
    files: &Files,
    inputs: &[Input],
    options: &Options,
    compiled: &Compiled,
) -> Result<Vec<Vec<TargetOutput>>, Vec<Diagnostic>> {
    let wanted: Vec<Target> = options
        .targets
        .iter()
        .copied()
        .filter(|t| !Target::DEFAULT.contains(t))
        .collect();
    if wanted.is_empty() {
        return Ok(compiled.stages.iter().map(|_| Vec::new()).collect());
    }
    // GLSL keeps GL's clip space: lowered again without the depth remap where the program
    // has it. naga's MSL and HLSL writers have no inverse(): lowered again with glint's.
    let gl = if compiled.program.clip_remap && wanted.iter().any(|t| t.is_glsl()) {
        let mut lower = options.lower.clone();
        lower.clip_space = glint_compat::ClipSpace::Native;
        Some(relower(files, inputs, &lower)?)
    } else {
        None
    };
    let uses_inverse = compiled.stages.iter().any(|s| uses_inverse(&s.module));
    let polyfilled = if uses_inverse && wanted.iter().any(|t| !t.is_glsl()) {
        let mut lower = options.lower.clone();
        lower.polyfill_inverse = true;
        Some(relower(files, inputs, &lower)?)
    } else {
        None
    };
    let mut errors = Vec::new();
    let mut all = Vec::new();
    for stage in &compiled.stages {
        let mut outputs = Vec::new();
        for &target in &wanted {
            let variant = if target.is_glsl() { &gl } else { &polyfilled };
            let (module, info) = variant
                .as_ref()
                .and_then(|v| v.iter().find(|(s, _, _)| *s == stage.stage()))
                .map_or((&stage.module, &stage.info), |(_, m, i)| (m, i));
            match crate::targets::write(target, stage.stage(), module, info, &compiled.binding_map)
            {
                Ok(out) => outputs.push(out),
                Err(e) => errors.push(target_error(files, stage.lowered.file, &e)),
            }
        }
        all.push(outputs);
    }
    if errors.is_empty() {
        Ok(all)
    } else {
        Err(errors)
    }
}

/// WGSL rejects implicit derivatives (`textureSample`, `dpdx`, ...) under control flow it
/// cannot prove uniform; GLSL has no such rule, and legal GLSL does it (a parallax loop that
/// samples, a `discard` before a lookup). glint turns the rule off for such a stage, which
/// keeps GLSL's meaning: derivatives there are what the GPU computes, as in GL.
const DERIVATIVE_UNIFORMITY_OFF: &str = "// GLSL has no uniformity rule for derivatives; this keeps its meaning.\ndiagnostic(off, derivative_uniformity);\n\n";

/// Whether any function of `module` takes an implicit derivative: a derivative built-in, or a
/// texture sample whose level the GPU derives.
fn uses_derivatives(module: &naga::Module) -> bool {
    crate::usage::any_expression(module, |e| match e {
        naga::Expression::Derivative { .. } => true,
        naga::Expression::ImageSample { level, .. } => {
            matches!(level, naga::SampleLevel::Auto | naga::SampleLevel::Bias(_))
        }
        _ => false,
    })
}

/// WGSL has no fall-through between switch cases; GLSL does (a case without `break` goes on
/// into the next). naga's WGSL writer cannot write a case that falls through with statements
/// of its own (an empty one joins the next case's selectors, which WGSL has): such a case is
/// a located error, not an internal one. The span of the switch that holds it, if any.
fn fall_through_switch(module: &naga::Module) -> Option<naga::Span> {
    fn find(block: &naga::Block) -> Option<naga::Span> {
        for (st, span) in block.span_iter() {
            let inner = match st {
                naga::Statement::Switch { cases, .. } => {
                    if cases.iter().any(|c| c.fall_through && !c.body.is_empty()) {
                        return Some(*span);
                    }
                    cases.iter().find_map(|c| find(&c.body))
                }
                naga::Statement::Block(b) => find(b),
                naga::Statement::If { accept, reject, .. } => find(accept).or_else(|| find(reject)),
                naga::Statement::Loop {
                    body, continuing, ..
                } => find(body).or_else(|| find(continuing)),
                _ => None,
            };
            if inner.is_some() {
                return inner;
            }
        }
        None
    }
    crate::usage::functions(module).find_map(|f| find(&f.body))
}

/// Expressions nest at most this deep in the WGSL glint writes.
const MAX_EXPRESSION_DEPTH: u32 = 32;

/// Gives a name to every expression that would otherwise nest [`MAX_EXPRESSION_DEPTH`] levels
/// deep in a statement, so that naga's writers declare it with its own `let` where it is
/// evaluated (its `Emit`), which is where the IR evaluates it anyway: the meaning is the same.
/// Only emitted, non-pointer values are named.
fn name_deep_expressions(module: &mut naga::Module, info: &ModuleInfo) {
    DeepNames::of(module, info).apply(module);
}

/// The expressions [`name_deep_expressions`] names, found without changing the module.
struct DeepNames {
    functions: Vec<(
        naga::Handle<naga::Function>,
        Vec<naga::Handle<naga::Expression>>,
    )>,
    /// By index into the module's entry points.
    entry_points: Vec<(usize, Vec<naga::Handle<naga::Expression>>)>,
}

impl DeepNames {
    fn of(module: &naga::Module, info: &ModuleInfo) -> Self {
        let functions = module
            .functions
            .iter()
            .map(|(h, f)| (h, deep_in(f, &info[h], &module.types)))
            .filter(|(_, names)| !names.is_empty())
            .collect();
        let entry_points = module
            .entry_points
            .iter()
            .enumerate()
            .map(|(i, ep)| {
                (
                    i,
                    deep_in(&ep.function, info.get_entry_point(i), &module.types),
                )
            })
            .filter(|(_, names)| !names.is_empty())
            .collect();
        DeepNames {
            functions,
            entry_points,
        }
    }

    /// Whether any of the names is given to an expression that nothing uses (which the
    /// SPIR-V writer would then evaluate; a used one it evaluates anyway).
    fn names_unused(&self, info: &ModuleInfo) -> bool {
        let unused = |fi: &naga::valid::FunctionInfo,
                      handles: &[naga::Handle<naga::Expression>]| {
            handles.iter().any(|&h| fi[h].ref_count == 0)
        };
        self.functions.iter().any(|(f, hs)| unused(&info[*f], hs))
            || self
                .entry_points
                .iter()
                .any(|(i, hs)| unused(info.get_entry_point(*i), hs))
    }

    fn apply(self, module: &mut naga::Module) {
        fn name(f: &mut naga::Function, handles: Vec<naga::Handle<naga::Expression>>) {
            for h in handles {
                f.named_expressions
                    .insert(h, format!("glint_t{}", h.index()));
            }
        }
        for (h, handles) in self.functions {
            name(&mut module.functions[h], handles);
        }
        for (i, handles) in self.entry_points {
            name(&mut module.entry_points[i].function, handles);
        }
    }
}

/// The expressions of `f` that [`name_deep_expressions`] names, in order.
fn deep_in(
    f: &naga::Function,
    info: &naga::valid::FunctionInfo,
    types: &naga::UniqueArena<naga::Type>,
) -> Vec<naga::Handle<naga::Expression>> {
    use naga::Expression as E;
    let mut depth: Vec<u32> = Vec::with_capacity(f.expressions.len());
    let mut name = Vec::new();
    for (h, e) in f.expressions.iter() {
        let d = |x: &naga::Handle<naga::Expression>| depth.get(x.index()).copied().unwrap_or(1);
        let children = match e {
            E::Binary { left, right, .. } => d(left).max(d(right)),
            E::Unary { expr, .. }
            | E::As { expr, .. }
            | E::Derivative { expr, .. }
            | E::Splat { value: expr, .. }
            | E::Swizzle { vector: expr, .. }
            | E::AccessIndex { base: expr, .. }
            | E::Load { pointer: expr }
            | E::Relational { argument: expr, .. } => d(expr),
            E::Access { base, index } => d(base).max(d(index)),
            E::Select {
                condition,
                accept,
                reject,
            } => d(condition).max(d(accept)).max(d(reject)),
            E::Math {
                arg,
                arg1,
                arg2,
                arg3,
                ..
            } => [Some(arg), arg1.as_ref(), arg2.as_ref(), arg3.as_ref()]
                .into_iter()
                .flatten()
                .map(d)
                .max()
                .unwrap_or(0),
            E::Compose { components, .. } => components.iter().map(d).max().unwrap_or(0),
            _ => 0,
        };
        let mut here = children + 1;
        let value = !matches!(
            info[h].ty.inner_with(types),
            naga::TypeInner::Pointer { .. } | naga::TypeInner::ValuePointer { .. }
        );
        if here >= MAX_EXPRESSION_DEPTH && value && !e.needs_pre_emit() {
            if !f.named_expressions.contains_key(&h) {
                name.push(h);
            }
            here = 1;
        }
        depth.push(here);
    }
    name
}

/// What glint's validator allows: naga's defaults (multisampled shading, cube array
/// textures) and what every WebGPU implementation has besides. `SHADER_FLOAT16_IN_FLOAT32` is WGSL's core `pack2x16float` / `unpack2x16float`
/// (GLSL's `packHalf2x16`, `unpackHalf2x16`), which wgpu allows wherever its downlevel flag
/// `SHADER_F16_IN_F32` is set, as on every WebGPU-compliant adapter. `CLIP_DISTANCES` is
/// WebGPU's optional `clip-distances` feature: only a program that writes `gl_ClipDistance`
/// needs it, and glint warns it does (W0306). `IMMEDIATES` is wgpu's feature of that name
/// (push constants): only a program with a `layout(push_constant)` block needs it, and glint
/// warns it does (W1008).
const CAPABILITIES: Capabilities = Capabilities::MULTISAMPLED_SHADING
    .union(Capabilities::CUBE_ARRAY_TEXTURES)
    .union(Capabilities::SHADER_FLOAT16_IN_FLOAT32)
    .union(Capabilities::CLIP_DISTANCES)
    .union(Capabilities::IMMEDIATES)
    .union(Capabilities::DUAL_SOURCE_BLENDING);

fn validate(
    files: &Files,
    lowered: &LoweredStage,
    module: &naga::Module,
) -> Result<ModuleInfo, Vec<Diagnostic>> {
    let result = catch_unwind(AssertUnwindSafe(|| {
        Validator::new(ValidationFlags::all(), CAPABILITIES)
            .validate(module)
            .map_err(Box::new)
    }));
    match result {
        Err(p) => Err(vec![internal(
            files,
            lowered,
            "naga's validator",
            panic_message(&*p),
        )]),
        Ok(Err(e)) => Err(vec![errors::from_validation(lowered, module, &e)]),
        Ok(Ok(info)) => Ok(info),
    }
}

/// naga calls an anonymous block's instance `global` in WGSL: give it glint's name.
fn name_uniform_instance(module: &mut naga::Module, binding: u32, name: &str) {
    for (_, var) in module.global_variables.iter_mut() {
        if var.space == naga::AddressSpace::Uniform
            && var.binding == Some(naga::ResourceBinding { group: 0, binding })
        {
            var.name = Some(name.to_string());
        }
    }
}

/// Parses and validates the WGSL naga wrote, the whole text or a part of it
/// (`crate::wgsl_parts`: a module of many functions is read in parts, since naga's WGSL front
/// end is quadratic in the functions it reads), and checks that every buffer has the same
/// layout in it as in the module, `expected` (naga's WGSL writer has dropped std140 array
/// strides before).
fn check_wgsl(
    files: &Files,
    lowered: &LoweredStage,
    expected: &BufferLayouts,
    wgsl: &str,
) -> Result<(), Vec<Diagnostic>> {
    // Every failure here is glint's (or naga's): the WGSL came from naga's writer.
    let fail = |stage: &str, message: String| Err(vec![internal(files, lowered, stage, message)]);
    let reparsed = catch_unwind(AssertUnwindSafe(|| naga::front::wgsl::parse_str(wgsl)));
    let back = match reparsed {
        Err(p) => return fail("naga's WGSL front end", panic_message(&*p)),
        Ok(Err(e)) if e.message().contains("nesting limit") => {
            return Err(vec![Diagnostic::error(
                "E1200",
                "the shader nests blocks too deeply for WGSL: naga and tint accept at most 127 levels",
            )
            .at(Span::new(lowered.file, 0, 0), "in this shader")
            .note("each 'else if' of a chain is one level deeper in WGSL; use a switch or split the chain, or leave WGSL out of the targets")])
        }
        Ok(Err(e)) => return fail("the WGSL naga wrote", e.emit_to_string(wgsl)),
        Ok(Ok(m)) => m,
    };
    let valid = catch_unwind(AssertUnwindSafe(|| {
        Validator::new(ValidationFlags::all(), CAPABILITIES)
            .validate(&back)
            .map_err(Box::new)
    }));
    match valid {
        Ok(Ok(_)) => {}
        Ok(Err(e)) => return fail("the WGSL naga wrote", e.emit_to_string(wgsl)),
        Err(p) => return fail("naga's validator", panic_message(&*p)),
    }
    let found = buffer_layouts(&back);
    if *expected != found {
        return fail(
            "naga's WGSL writer",
            format!(
                "the uniform layout differs between SPIR-V and WGSL: {expected:?} against {found:?}"
            ),
        );
    }
    Ok(())
}

/// [`buffer_layouts`]' result: each buffer's set and binding and its leaves' (offset, scalar
/// width).
pub type BufferLayouts = Vec<((u32, u32), Vec<(u32, u32)>)>;

/// Every buffer's set and binding and the flattened (offset, scalar width) of each leaf
/// member.
pub fn buffer_layouts(module: &naga::Module) -> BufferLayouts {
    let mut out = Vec::new();
    for (_, var) in module.global_variables.iter() {
        if !matches!(
            var.space,
            naga::AddressSpace::Uniform | naga::AddressSpace::Storage { .. }
        ) {
            continue;
        }
        let Some(b) = var.binding else { continue };
        let mut leaves = Vec::new();
        flatten(module, var.ty, 0, &mut leaves);
        out.push(((b.group, b.binding), leaves));
    }
    out.sort();
    out
}

fn flatten(
    module: &naga::Module,
    ty: naga::Handle<naga::Type>,
    base: u32,
    out: &mut Vec<(u32, u32)>,
) {
    use naga::TypeInner as T;
    match &module.types[ty].inner {
        T::Struct { members, .. } => {
            for m in members {
                flatten(module, m.ty, base + m.offset, out);
            }
        }
        T::Array {
            base: elem,
            size: naga::ArraySize::Constant(n),
            stride,
        } => {
            for i in 0..n.get() {
                flatten(module, *elem, base + i * stride, out);
            }
        }
        T::Matrix {
            columns,
            rows,
            scalar,
        } => {
            let col_stride = if *rows as u32 == 2 { 8 } else { 16 } * scalar.width as u32 / 4;
            for c in 0..*columns as u32 {
                out.push((base + c * col_stride, *rows as u32));
            }
        }
        T::Vector { size, .. } => out.push((base, *size as u32)),
        T::Scalar(_) | T::Atomic(_) => out.push((base, 1)),
        _ => out.push((base, 0)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `source`'s fragment stage as the compile has it before the WGSL passes.
    fn module(source: &str) -> (naga::Module, ModuleInfo) {
        let mut files = Files::new();
        let input = files.add_stage("a.frag", source, Stage::Fragment);
        let (program, _) =
            lower_program(&files, &[input], &glint_compat::Options::default()).expect("lowers");
        let block = program
            .uniform_binding
            .map(|b| (b, program.uniform_instance_name.as_str()));
        module_of(&files, block, &program.stages[0]).expect("validates")
    }

    fn spirv(module: &naga::Module, info: &ModuleInfo) -> Vec<u32> {
        naga::back::spv::write_vec(module, info, &naga::back::spv::Options::default(), None)
            .expect("writes")
    }

    /// A sum of `n` uniforms, nested `n` deep.
    fn sum(n: usize) -> String {
        (0..n).map(|_| "u").collect::<Vec<_>>().join(" + ")
    }

    /// Naming a used expression leaves the SPIR-V as it was (so the writers may run after the
    /// names, side by side); naming one that nothing uses does not, and is seen.
    #[test]
    fn deep_names_change_the_spirv_only_for_unused_expressions() {
        // naga's parsers recurse per level: on a stack as deep as a compile's.
        std::thread::Builder::new()
            .stack_size(COMPILE_STACK)
            .spawn(deep_names_check)
            .expect("a thread")
            .join()
            .expect("the check passes");
    }

    fn deep_names_check() {
        let used = format!(
            "#version 150\nuniform float u;\nout vec4 c;\nvoid main() {{ c = vec4({}); }}\n",
            sum(100)
        );
        let (mut m, info) = module(&used);
        let before = spirv(&m, &info);
        let deep = DeepNames::of(&m, &info);
        assert!(
            !(deep.functions.is_empty() && deep.entry_points.is_empty()),
            "a 100-term sum nests past 32"
        );
        assert!(!deep.names_unused(&info));
        deep.apply(&mut m);
        assert_eq!(spirv(&m, &info), before);

        // An expression statement's value is used by nothing: where a name falls on it (its
        // depth a multiple of the naming's step), the SPIR-V would change.
        let mut seen = 0;
        for n in 20..80 {
            let unused = format!(
                "#version 150\nuniform float u;\nout vec4 c;\nvoid main() {{ {}; c = vec4(u); }}\n",
                sum(n)
            );
            let (mut m, info) = module(&unused);
            let before = spirv(&m, &info);
            let deep = DeepNames::of(&m, &info);
            let names_unused = deep.names_unused(&info);
            deep.apply(&mut m);
            assert_eq!(spirv(&m, &info) != before, names_unused, "a sum of {n}");
            seen += usize::from(names_unused);
        }
        assert!(seen > 0, "some sum's top is named");
    }

    /// A panic inside glint's own code (here: a file id that `files` does not hold, which the
    /// lowering indexes with) is an internal error, not a panic in the caller.
    #[test]
    fn a_panic_in_the_lowering_is_an_internal_error() {
        let mut files = Files::new();
        let good = files.add_stage(
            "a.vert",
            "#version 150\nvoid main() { gl_Position = vec4(0.0); }\n",
            Stage::Vertex,
        );
        let bad = Input {
            file: glint_compat::FileId(7),
            stage: good.stage,
        };
        let hook = std::panic::take_hook();
        std::panic::set_hook(Box::new(|_| {}));
        let r = compile_program(&files, &[bad], &Options::default());
        std::panic::set_hook(hook);
        let Err(d) = r else {
            panic!("an internal error")
        };
        assert_eq!(d.len(), 1);
        assert!(is_internal(&d[0]), "{:?}", d[0]);
        assert!(
            d[0].message
                .starts_with("internal error in glint while compiling the program"),
            "{}",
            d[0].message
        );
    }
}
