//! The targets besides SPIR-V and WGSL (docs/targets.md), written for every program glint has:
//! the corpus, the shader crate and the real-world collections.
//!
//! - The GLSL outputs (ES 300, 330) must link in glslangValidator and keep the uniform block's
//!   offsets (glslang's `-q` reflection of the output against glint's reflection).
//! - The MSL and HLSL uniform buffers must have the module's std140 offsets under each
//!   language's own layout rules (computed here from the structs naga wrote: MSL's natural
//!   alignment, HLSL's cbuffer packing), and no naga sampler heap may be left in the HLSL.
//! - spirv-cross, given glint's SPIR-V with each resource's binding set to glint's slot for the
//!   target, must put the same kinds of resources at the same slots, and its MSL buffer
//!   struct must have the same offsets.
//!
//! No Metal or DXC compiler runs on Linux: the MSL and HLSL are not compiled here.

mod common;

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};
use std::process::Command;

use common::{root, run, tool};
use glint_core::compile::buffer_layouts;
use glint_core::targets::ResourceKind;
use glint_core::{compile_program, Compiled, Files, Options, Stage, Target};

/// Every program: (name, vertex file, fragment file).
fn programs() -> Vec<(String, PathBuf, PathBuf)> {
    let mut out = common::corpus_programs();
    out.extend(
        common::shader_crate_programs()
            .into_iter()
            .map(|p| (p.name, p.vert, p.frag)),
    );
    out.extend(
        common::real_world_programs()
            .into_iter()
            .map(|(c, n, v, f)| (format!("{c}/{n}"), v, f)),
    );
    out
}

/// Programs that use what a target lacks (checked to be refused with a located E1300), and
/// the target: GLSL ES 3.00 has no `noperspective`; neither GLSL ES 3.00 nor GLSL 3.30 has
/// storage buffers or `textureGather`.
const LACKS: &[(&str, Target)] = &[
    ("texture_gather", Target::GlslEs300),
    ("texture_gather", Target::Glsl330),
    ("v130_interpolation", Target::GlslEs300),
    ("v150_io_block_anonymous", Target::GlslEs300),
    ("v330_clip_distances", Target::GlslEs300),
    ("v430_buffer_both_stages_read", Target::GlslEs300),
    ("v430_buffer_both_stages_read", Target::Glsl330),
];

/// Every target but those the program is known to lack.
fn compile_all_targets(vert: &Path, frag: &Path) -> (Files, Result<Compiled, String>) {
    let (files, inputs) = common::load(&[vert, frag]);
    let name = vert.file_stem().expect("a name").to_string_lossy();
    let targets = Target::ALL
        .into_iter()
        .filter(|t| !LACKS.contains(&(&*name, *t)))
        .collect();
    let options = Options {
        targets,
        ..Options::default()
    };
    let r = compile_program(&files, &inputs, &options)
        .map_err(|d| glint_core::render(&files, &d, glint_core::MessageFormat::Gcc, false));
    (files, r)
}

fn output(c: &Compiled, stage: Stage, target: Target) -> &str {
    c.stages
        .iter()
        .find(|s| s.stage() == stage)
        .and_then(|s| s.output(target))
        .unwrap_or_else(|| panic!("no {target} output for the {stage} stage"))
}

/// The module's uniform buffers as leaves (offset, components), by set and binding.
fn module_leaves(c: &Compiled) -> BTreeMap<(u32, u32), Vec<(u32, u32)>> {
    let mut out = BTreeMap::new();
    for s in &c.stages {
        for (binding, leaves) in buffer_layouts(&s.module) {
            out.insert(binding, leaves);
        }
    }
    out
}

// ---------------------------------------------------------------------------------------
// Struct declarations as naga and spirv-cross write them, and each language's layout rules.

/// Struct name -> members (type, name, array count).
type Structs = BTreeMap<String, Vec<(String, String, Option<u32>)>>;

/// `struct NAME { TYPE member[N]; ... };` blocks.
fn structs(text: &str) -> Structs {
    let mut out = BTreeMap::new();
    let mut lines = text.lines();
    while let Some(line) = lines.next() {
        let Some(rest) = line.trim().strip_prefix("struct ") else {
            continue;
        };
        let name = rest.trim_end_matches('{').trim().to_string();
        if name.contains(' ') || name.contains(';') {
            continue;
        }
        let mut members = Vec::new();
        for l in lines.by_ref() {
            let l = l.trim();
            if l == "{" {
                continue;
            }
            if l.starts_with('}') {
                break;
            }
            let Some(decl) = l.strip_suffix(';') else {
                continue;
            };
            // Semantics and attributes (`: SV_Target0`, `[[color(0)]]`) mark an interface
            // struct, not a buffer's.
            let decl = decl.split(" : ").next().unwrap_or(decl);
            let decl = decl.split(" [[").next().unwrap_or(decl);
            let Some((ty, var)) = decl.rsplit_once(' ') else {
                continue;
            };
            let (var, count) = match var.split_once('[') {
                Some((v, n)) => (v, n.trim_end_matches(']').parse().ok()),
                None => (var, None),
            };
            members.push((
                ty.trim().trim_start_matches("metal::").to_string(),
                var.to_string(),
                count,
            ));
        }
        out.insert(name, members);
    }
    out
}

type Layout = (u32, u32, Vec<(u32, u32)>); // size, alignment, leaves

/// `float3` -> (`float`, 3); `float` -> (`float`, 1).
fn vector(ty: &str) -> Option<(&str, u32)> {
    for base in ["float", "int", "uint", "half", "bool"] {
        if let Some(n) = ty.strip_prefix(base) {
            if n.is_empty() {
                return Some((base, 1));
            }
            if let Ok(n) = n.parse::<u32>() {
                return Some((base, n));
            }
        }
    }
    None
}

/// `float4x3` -> (4, 3).
fn matrix(ty: &str) -> Option<(u32, u32)> {
    let dims = ty.strip_prefix("float")?;
    let (a, b) = dims.split_once('x')?;
    Some((a.parse().ok()?, b.parse().ok()?))
}

/// MSL's layout of `ty`: natural alignment, `floatN` aligned to 8 or 16, `packed_` to its
/// scalar, matrices as columns (`floatCxR`: C columns of `floatR`).
fn msl_layout(ty: &str, structs: &Structs) -> Layout {
    let ty = ty.trim_start_matches("metal::");
    if ty == "char" {
        return (1, 1, Vec::new());
    }
    if let Some(inner) = ty
        .strip_prefix("spvUnsafeArray<")
        .and_then(|r| r.strip_suffix('>'))
    {
        let (elem, n) = inner.rsplit_once(',').expect("spvUnsafeArray<T, N>");
        return msl_array(
            msl_layout(elem.trim(), structs),
            n.trim().parse().expect("N"),
        );
    }
    if let Some(packed) = ty.strip_prefix("packed_") {
        let (_, n) = vector(packed).expect("a packed vector");
        return (4 * n, 4, vec![(0, n)]);
    }
    if let Some((c, r)) = matrix(ty) {
        let col = if r == 2 { 8 } else { 16 };
        return (c * col, col, (0..c).map(|i| (i * col, r)).collect());
    }
    if let Some((_, n)) = vector(ty) {
        let size = match n {
            1 => 4,
            2 => 8,
            _ => 16,
        };
        return (size, size, vec![(0, n)]);
    }
    let members = structs
        .get(ty)
        .unwrap_or_else(|| panic!("MSL type '{ty}' not understood"));
    let (mut offset, mut align, mut leaves) = (0u32, 1u32, Vec::new());
    for (mty, _, count) in members {
        let mut l = msl_layout(mty, structs);
        if let Some(n) = count {
            l = msl_array(l, *n);
        }
        offset = offset.next_multiple_of(l.1);
        leaves.extend(l.2.iter().map(|(o, n)| (offset + o, *n)));
        offset += l.0;
        align = align.max(l.1);
    }
    (offset.next_multiple_of(align), align, leaves)
}

fn msl_array((size, align, leaves): Layout, n: u32) -> Layout {
    let mut all = Vec::new();
    for i in 0..n {
        all.extend(leaves.iter().map(|(o, c)| (i * size + o, *c)));
    }
    (size * n, align, all)
}

/// HLSL's cbuffer packing of `ty`: a scalar or vector does not cross a 16-byte register, and
/// arrays, structs and matrices start at one; an array's elements each start at one; a
/// `row_major floatAxB` is A rows of B, each at a register. The size is where the last member
/// ends (not rounded). Padding members (`_pad..`, `_end_pad..`) take space but are no leaves.
fn hlsl_layout(ty: &str, structs: &Structs) -> (u32, Vec<(u32, u32)>) {
    let ty = ty.trim_start_matches("row_major ");
    if let Some((a, b)) = matrix(ty) {
        return ((a - 1) * 16 + 4 * b, (0..a).map(|i| (i * 16, b)).collect());
    }
    if let Some((_, n)) = vector(ty) {
        return (4 * n, vec![(0, n)]);
    }
    let members = structs
        .get(ty)
        .unwrap_or_else(|| panic!("HLSL type '{ty}' not understood"));
    let (mut offset, mut leaves) = (0u32, Vec::new());
    for (mty, name, count) in members {
        let (size, elem_leaves) = hlsl_layout(mty, structs);
        let aggregate = count.is_some()
            || structs.contains_key(mty.trim_start_matches("row_major "))
            || matrix(mty.trim_start_matches("row_major ")).is_some();
        if aggregate || offset % 16 + size > 16 {
            offset = offset.next_multiple_of(16);
        }
        let padding = name.starts_with("_pad") || name.starts_with("_end_pad");
        let n = count.unwrap_or(1);
        for i in 0..n {
            let base = offset + i * size.next_multiple_of(16);
            if !padding {
                leaves.extend(elem_leaves.iter().map(|(o, c)| (base + o, *c)));
            }
        }
        offset += (n - 1) * size.next_multiple_of(16) + size;
    }
    (offset, leaves)
}

/// The MSL entry point's resources: (table, index) -> the parameter's type.
fn msl_resources(text: &str) -> BTreeMap<(String, u32), String> {
    let mut out = BTreeMap::new();
    for table in ["buffer", "texture", "sampler"] {
        let needle = format!(" [[{table}(");
        for (i, _) in text.match_indices(&needle) {
            let rest = &text[i + needle.len()..];
            let n: u32 = rest[..rest.find(')').expect(")")]
                .parse()
                .expect("an index");
            let start = text[..i].rfind([',', '(']).expect("a parameter list") + 1;
            let param = text[start..i].trim();
            let ty = param
                .trim_start_matches("constant ")
                .split(['&', ' '])
                .next()
                .unwrap_or_default()
                .trim_start_matches("metal::")
                .to_string();
            out.insert((table.to_string(), n), ty);
        }
    }
    out
}

/// Every HLSL register a declaration takes: (space, class, number), from `register(t0)` (space
/// 0) or `register(t0, space1)`.
fn hlsl_registers(text: &str) -> BTreeSet<(u32, char, u32)> {
    let mut out = BTreeSet::new();
    for (i, _) in text.match_indices("register(") {
        let rest = &text[i + "register(".len()..];
        let end = rest.find([',', ')']).expect("register(..)");
        let spec = &rest[..end];
        let class = spec.chars().next().expect("a class");
        let space = rest[end..]
            .strip_prefix(", space")
            .map(|r| &r[..r.find(')').expect(")")]);
        let space = space.map_or(0, |s| s.parse().expect("a space number"));
        out.insert((space, class, spec[1..].parse().expect("a register number")));
    }
    out
}

/// A copy of `spirv` whose `Binding` decorations are glint's slot for `target`.
fn rebind(spirv: &[u32], c: &Compiled, target: Target) -> Vec<u8> {
    let mut words = spirv.to_vec();
    // OpDecorate %id DescriptorSet n: each variable's set.
    let mut sets = BTreeMap::new();
    let mut i = 5;
    while i < words.len() {
        let count = (words[i] >> 16) as usize;
        if words[i] & 0xffff == 71 && count == 4 && words[i + 2] == 34 {
            sets.insert(words[i + 1], words[i + 3]);
        }
        i += count.max(1);
    }
    let mut i = 5;
    while i < words.len() {
        let count = (words[i] >> 16) as usize;
        let opcode = words[i] & 0xffff;
        // OpDecorate %id Binding n
        if opcode == 71 && count == 4 && words[i + 2] == 33 {
            let set = sets.get(&words[i + 1]).copied().unwrap_or(0);
            let slot = c
                .binding_map
                .get(set, words[i + 3])
                .expect("every binding has a slot");
            words[i + 3] = match target {
                Target::Msl => slot.msl_index,
                _ => slot.hlsl_register,
            };
        }
        i += count.max(1);
    }
    words.iter().flat_map(|w| w.to_le_bytes()).collect()
}

// ---------------------------------------------------------------------------------------

fn every_program_writes_every_target_with_its_layout() {
    let mut failures = Vec::new();
    let mut checked = 0;
    for (name, vert, frag) in programs() {
        let (_, r) = compile_all_targets(&vert, &frag);
        let c = match r {
            Ok(c) => c,
            Err(e) => {
                failures.push(format!("{name}: {e}"));
                continue;
            }
        };
        let leaves = module_leaves(&c);
        for stage in [Stage::Vertex, Stage::Fragment] {
            let msl = output(&c, stage, Target::Msl);
            let msl_structs = structs(msl);
            for ((table, index), ty) in msl_resources(msl) {
                if table != "buffer" {
                    continue;
                }
                // Uniform blocks' layouts (a storage buffer, or MSL's buffer of runtime array
                // sizes, is not one).
                let Some(slot) = c
                    .binding_map
                    .slots
                    .iter()
                    .find(|s| s.kind == ResourceKind::UniformBuffer && s.msl_index == index)
                else {
                    continue;
                };
                let (_, _, got) = msl_layout(&ty, &msl_structs);
                if Some(&got) != leaves.get(&(slot.set, slot.binding)) {
                    failures.push(format!(
                        "{name} {stage}: MSL {ty} at buffer({index}) lays out as {got:?}, the module as {:?}",
                        leaves.get(&(slot.set, slot.binding))
                    ));
                }
            }
            let hlsl = output(&c, stage, Target::Hlsl);
            if hlsl.contains("nagaSamplerHeap") || hlsl.contains("SamplerIndexArray") {
                failures.push(format!(
                    "{name} {stage}: a sampler heap is left in the HLSL"
                ));
            }
            let hlsl_structs = structs(hlsl);
            for line in hlsl.lines().filter(|l| l.starts_with("cbuffer ")) {
                // cbuffer uniforms : register(b0) { Uniforms uniforms; }, or
                // register(b0, space2) for set 2.
                let spec = line
                    .split("register(b")
                    .nth(1)
                    .and_then(|r| r.split(')').next())
                    .expect("a b register");
                let (register, space) = spec.split_once(", space").unwrap_or((spec, "0"));
                let register: u32 = register.parse().expect("a b register");
                let space: u32 = space.parse().expect("a space");
                let ty = line
                    .split('{')
                    .nth(1)
                    .and_then(|r| r.split_whitespace().next())
                    .expect("the buffer's type");
                let slot = c
                    .binding_map
                    .slots
                    .iter()
                    .find(|s| {
                        s.kind.hlsl_class() == 'b' && s.hlsl_register == register && s.set == space
                    })
                    .expect("a b slot");
                let (_, got) = hlsl_layout(ty, &hlsl_structs);
                if Some(&got) != leaves.get(&(slot.set, slot.binding)) {
                    failures.push(format!(
                        "{name} {stage}: HLSL {ty} at b{register}, space{space} packs as {got:?}, the module as {:?}",
                        leaves.get(&(slot.set, slot.binding))
                    ));
                }
            }
        }
        checked += 1;
    }
    assert!(checked >= 150, "only {checked} programs");
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// glslang's `-q` reflection of a linked program: `uniforms.NAME` -> offset, and each block's
/// size.
fn glslang_reflection(text: &str) -> (BTreeMap<String, u32>, BTreeMap<String, u32>) {
    let mut members = BTreeMap::new();
    let mut blocks = BTreeMap::new();
    let mut section = "";
    for line in text.lines() {
        if line.ends_with("reflection:") {
            section = line;
            continue;
        }
        let Some((name, rest)) = line.split_once(": ") else {
            continue;
        };
        let field = |key: &str| -> Option<u32> {
            rest.split(", ")
                .find_map(|f| f.strip_prefix(key))
                .and_then(|v| v.parse().ok())
        };
        match section {
            "Uniform reflection:" => {
                if let Some(o) = field("offset ") {
                    members.insert(name.to_string(), o);
                }
            }
            "Uniform block reflection:" => {
                if let Some(s) = field("size ") {
                    blocks.insert(name.to_string(), s);
                }
            }
            _ => {}
        }
    }
    (members, blocks)
}

/// glint's reflection as glslang names the leaves: `s.m` (element 0 of an array of structs),
/// absolute offsets.
fn flatten_members(
    members: &[glint_core::reflect::Member],
    prefix: &str,
    base: u32,
    out: &mut BTreeMap<String, u32>,
) {
    for m in members {
        let path = format!("{prefix}{}", m.name);
        if m.members.is_empty() {
            out.insert(path, base + m.offset);
        } else {
            flatten_members(&m.members, &format!("{path}."), base + m.offset, out);
        }
    }
}

fn glsl_targets_link_in_glslang_with_the_same_layout() {
    let glslang = tool("glslangValidator");
    let scratch = root().join("target/test-scratch/targets-glsl");
    std::fs::create_dir_all(&scratch).expect("scratch");
    let mut failures = Vec::new();
    let mut compared = 0;
    for (name, vert, frag) in programs() {
        let (_, r) = compile_all_targets(&vert, &frag);
        let Ok(c) = r else { continue }; // the test above reports it
        let reflection = glint_core::reflect::reflect(&c);
        let default = reflection.uniform_blocks.iter().find(|b| b.default);
        for target in [Target::GlslEs300, Target::Glsl330] {
            if c.stages[0].output(target).is_none() {
                continue; // a construct the target lacks (LACKS)
            }
            let v = scratch.join(format!("{}.vert", target.name()));
            let f = scratch.join(format!("{}.frag", target.name()));
            std::fs::write(&v, output(&c, Stage::Vertex, target)).expect("write");
            std::fs::write(&f, output(&c, Stage::Fragment, target)).expect("write");
            let (ok, text) = run(Command::new(&glslang).args(["-l", "-q"]).arg(&v).arg(&f));
            if !ok {
                failures.push(format!(
                    "{name} {target}: glslangValidator refuses it:\n{text}"
                ));
                continue;
            }
            let (members, blocks) = glslang_reflection(&text);
            let Some(block) = default else { continue };
            // The block's name and size as the reflection gives them.
            let placed = reflection
                .targets
                .iter()
                .find(|t| t.target == target.name())
                .and_then(|t| {
                    t.stages
                        .iter()
                        .flat_map(|s| &s.resources)
                        .find(|r| r.binding == block.binding)
                });
            if let Some(p) = placed {
                match blocks.get(&p.name) {
                    Some(size) if p.slot.contains(&format!(" {size} bytes")) => {}
                    other => failures.push(format!(
                        "{name} {target}: glint says block {} is '{}', glslang has {other:?}",
                        p.name, p.slot
                    )),
                }
            }
            let mut ours = BTreeMap::new();
            flatten_members(&block.members, "", 0, &mut ours);
            for (path, offset) in &members {
                // `uniforms.nested.inner.uv`; naga writes a name that ends in a digit, or
                // that is a word of the target's language (a uniform `textureSize` in GLSL
                // 100), with a '_' after it; glint's own std140 padding is not in its
                // reflection.
                // Only the loose uniforms' block (its instance is glint's name for it).
                let Some(path) =
                    path.strip_prefix(&format!("{}.", c.program.uniform_instance_name))
                else {
                    continue;
                };
                // glint's renamed names (`glint_gl_NormalMatrix`, `glint_patch`) are
                // reflected under the user's.
                let path: Vec<&str> = path
                    .split('.')
                    .map(|c| match c.strip_suffix('_') {
                        Some(n) if n.ends_with(|d: char| d.is_ascii_digit()) => n,
                        Some(n) if !ours.keys().any(|k| k.split('.').any(|w| w == c)) => n,
                        _ => c,
                    })
                    .map(|c| c.strip_prefix("glint_").unwrap_or(c))
                    .collect();
                let path = path.join(".");
                if path.contains("pad") && !ours.contains_key(&path) {
                    continue;
                }
                compared += 1;
                match ours.get(&path) {
                    Some(o) if o == offset => {}
                    other => failures.push(format!(
                        "{name} {target}: '{path}' at {offset} in glslang, {other:?} in glint"
                    )),
                }
            }
        }
    }
    assert!(compared >= 500, "only {compared} members compared");
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

fn spirv_cross_puts_the_resources_at_the_same_slots() {
    let cross = tool("spirv-cross");
    let scratch = root().join("target/test-scratch/targets-cross");
    std::fs::create_dir_all(&scratch).expect("scratch");
    let mut failures = Vec::new();
    let (mut msl_compared, mut hlsl_compared) = (0, 0);
    for (name, vert, frag) in programs() {
        let (_, r) = compile_all_targets(&vert, &frag);
        let Ok(c) = r else { continue };
        let leaves = module_leaves(&c);
        for s in &c.stages {
            let stage = s.stage();
            let spv = scratch.join("msl.spv");
            std::fs::write(&spv, rebind(&s.spirv, &c, Target::Msl)).expect("write");
            let (ok, theirs) = run(Command::new(&cross)
                .args([
                    "--msl",
                    "--msl-version",
                    "10200",
                    "--msl-decoration-binding",
                ])
                .arg(&spv));
            if !ok {
                failures.push(format!("{name} {stage}: spirv-cross --msl: {theirs}"));
                continue;
            }
            let ours = s.output(Target::Msl).expect("msl");
            let (ours_r, theirs_r) = (msl_resources(ours), msl_resources(&theirs));
            let keys = |m: &BTreeMap<(String, u32), String>| m.keys().cloned().collect::<Vec<_>>();
            if keys(&ours_r) != keys(&theirs_r) {
                failures.push(format!(
                    "{name} {stage}: MSL slots {:?}, spirv-cross {:?}",
                    keys(&ours_r),
                    keys(&theirs_r)
                ));
            }
            let qualifier = match stage {
                Stage::Vertex => "\nvertex ",
                _ => "\nfragment ",
            };
            if ours.matches(qualifier).count() != 1 || theirs.matches(qualifier).count() != 1 {
                failures.push(format!(
                    "{name} {stage}: not one {qualifier:?} entry point in each"
                ));
            }
            let their_structs = structs(&theirs);
            for ((table, index), ty) in &theirs_r {
                if table != "buffer" {
                    continue;
                }
                // Uniform blocks' layouts (see above).
                let Some(slot) = c
                    .binding_map
                    .slots
                    .iter()
                    .find(|s| s.kind == ResourceKind::UniformBuffer && s.msl_index == *index)
                else {
                    continue;
                };
                let (_, _, got) = msl_layout(ty, &their_structs);
                if Some(&got) != leaves.get(&(slot.set, slot.binding)) {
                    failures.push(format!(
                        "{name} {stage}: spirv-cross's MSL {ty} lays out as {got:?}, glint's module as {:?}",
                        leaves.get(&(slot.set, slot.binding))
                    ));
                }
                msl_compared += 1;
            }

            let spv = scratch.join("hlsl.spv");
            std::fs::write(&spv, rebind(&s.spirv, &c, Target::Hlsl)).expect("write");
            let (ok, theirs) = run(Command::new(&cross)
                .args(["--hlsl", "--shader-model", "51"])
                .arg(&spv));
            if !ok {
                // spirv-cross cannot write a cbuffer whose struct member HLSL packing and
                // packoffset both misplace (naga pads it instead), nor a gather compared with
                // a reference depth (HLSL's GatherCmp, which naga writes): nothing to compare.
                assert!(
                    theirs.contains("cannot be expressed")
                        || theirs.contains("GatherCmp does not exist in HLSL"),
                    "{name} {stage}: {theirs}"
                );
                continue;
            }
            let ours = s.output(Target::Hlsl).expect("hlsl");
            // spirv-cross leaves out what the stage never reads (naga declares it).
            if !hlsl_registers(&theirs).is_subset(&hlsl_registers(ours)) {
                failures.push(format!(
                    "{name} {stage}: HLSL registers {:?}, spirv-cross {:?}",
                    hlsl_registers(ours),
                    hlsl_registers(&theirs)
                ));
            }
            hlsl_compared += 1;
        }
    }
    assert!(
        msl_compared >= 200,
        "only {msl_compared} MSL buffers compared"
    );
    assert!(
        hlsl_compared >= 100,
        "only {hlsl_compared} HLSL stages compared"
    );
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// A construct a target lacks is a located error naming the target, and the other targets
/// still compile the same program.
fn a_target_that_lacks_a_construct_says_where() {
    for (name, target) in LACKS {
        let dir = root().join("tests/in/programs");
        let (files, inputs) = common::load(&[
            &dir.join(format!("{name}.vert")),
            &dir.join(format!("{name}.frag")),
        ]);
        let options = Options {
            targets: vec![*target],
            ..Options::default()
        };
        let d = compile_program(&files, &inputs, &options).expect_err("refused");
        let errors: Vec<_> = d.iter().filter(|d| d.is_error()).collect();
        assert!(!errors.is_empty());
        for e in errors {
            assert_eq!(e.code, "E1300", "{e:?}");
            assert!(e.message.contains(target.name()), "{e:?}");
            let span = e.labels[0].span;
            assert!(span.end > span.start, "{name}: not located: {e:?}");
            // At the construct's use in code, not at a comment that names it.
            let text = &files.get(span.file).text;
            let line_start = text[..span.start as usize].rfind('\n').map_or(0, |n| n + 1);
            let before = &text[line_start..span.start as usize];
            assert!(
                !before.contains("//") && !text[..span.start as usize].contains("/*"),
                "{name}: located in a comment: {e:?}"
            );
        }
    }
    let mut files = Files::new();
    let frag = files.add_stage(
        "pack.frag",
        "#version 450\nlayout(location = 0) in vec4 c;\nlayout(location = 0) out vec4 o;\nvoid main() {\n    o = vec4(float(packUnorm4x8(c)));\n}\n",
        Stage::Fragment,
    );
    let options = |targets: Vec<Target>| Options {
        targets,
        ..Options::default()
    };
    let d = compile_program(&files, &[frag], &options(vec![Target::GlslEs300]))
        .expect_err("ES 300 has no packUnorm4x8");
    let text = glint_core::render(&files, &d, glint_core::MessageFormat::Gcc, false);
    assert_eq!(
        text.lines().next(),
        Some("pack.frag:5:20: error: this stage cannot be written as glsl-es300: GLSL ES 3.00 has no packUnorm4x8, which this stage calls [E1300]"),
        "{text}"
    );
    compile_program(&files, &[frag], &options(vec![Target::Msl, Target::Hlsl]))
        .expect("the other targets have it");
}

/// The GLSL outputs keep GL's clip space (no depth remap); MSL and HLSL have the remap that
/// SPIR-V and WGSL have.
fn glsl_keeps_gl_clip_space_and_the_others_remap() {
    let dir = root().join("shaders/glsl");
    let (_, r) = compile_all_targets(&dir.join("lecture.vert"), &dir.join("lecture.frag"));
    let c = r.expect("the lecture compiles");
    for t in [Target::GlslEs300, Target::Glsl330] {
        let v = output(&c, Stage::Vertex, t);
        assert!(!v.contains("* 0.5)"), "{t} has the depth remap:\n{v}");
    }
    assert!(output(&c, Stage::Vertex, Target::Msl).contains("* 0.5"));
    assert!(output(&c, Stage::Vertex, Target::Hlsl).contains("* 0.5"));
    assert!(output(&c, Stage::Vertex, Target::Wgsl).contains("* 0.5"));
}

/// The shader crate's programs in GLSL ES 300, GLSL 330, MSL and HLSL, as snapshots to review
/// (`tests/out/targets/`, bless with `GLINT_BLESS=1`): no Metal or HLSL compiler runs here, so
/// a change in these outputs shows in `git diff`.
fn target_outputs_match_their_snapshots() {
    let mut failures = Vec::new();
    let mut written = 0;
    for p in common::shader_crate_programs() {
        let (_, r) = compile_all_targets(&p.vert, &p.frag);
        let c = r.unwrap_or_else(|e| panic!("{}: {e}", p.name));
        for s in &c.stages {
            for o in &s.outputs {
                let rel = format!(
                    "targets/{}.{}.{}",
                    p.name.trim_start_matches("shaders-"),
                    s.stage().short(),
                    o.target.extension()
                );
                common::snapshot(&rel, &o.source, &mut failures);
                written += 1;
            }
        }
    }
    assert!(written >= 80, "only {written} outputs");
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// docs/targets.md's example is what `glint reflect --target` prints for the textured program.
fn the_documented_binding_map_is_what_reflect_says() {
    let dir = root().join("shaders/glsl");
    let (_, r) = compile_all_targets(&dir.join("textured.vert"), &dir.join("textured.frag"));
    let text = glint_core::reflect::reflect(&r.expect("it compiles")).to_text();
    let doc = std::fs::read_to_string(root().join("docs/targets.md")).expect("docs/targets.md");
    let lines: Vec<&str> = text.lines().collect();
    let mut checked = 0;
    for (i, l) in lines.iter().enumerate() {
        if l.starts_with("glsl-es300 fragment")
            || l.starts_with("msl fragment")
            || l.starts_with("hlsl fragment")
        {
            for l in &lines[i..i + 4] {
                assert!(
                    doc.contains(&format!("\n{l}\n")),
                    "docs/targets.md lacks '{l}'"
                );
                checked += 1;
            }
        }
    }
    assert_eq!(checked, 12);
}

glint_testkit::harness! {
    target_outputs_match_their_snapshots,
    the_documented_binding_map_is_what_reflect_says,
    every_program_writes_every_target_with_its_layout,
    a_target_that_lacks_a_construct_says_where,
    glsl_keeps_gl_clip_space_and_the_others_remap,
    #[needs(glint_testkit::tool("glslangValidator"))] glsl_targets_link_in_glslang_with_the_same_layout,
    #[needs(glint_testkit::tool("spirv-cross"))] spirv_cross_puts_the_resources_at_the_same_slots,
}
