//! A compute workgroup sized by specialization constants (`local_size_x_id`) in WGSL.
//!
//! naga's GLSL front end takes the layout's sizes only (glint-compat gives it each constant's
//! default), and its WGSL writer writes `@workgroup_size` as numbers in any case. WGSL sizes a
//! workgroup by override expressions: each axis that a constant sizes
//! (`LoweredStage::workgroup_size_ids`) gets the override naga wrote for that constant, so a
//! pipeline that sets it (`PipelineCompilationOptions::constants`) gets the size it asks for.
//! The SPIR-V keeps the defaults, as every other specialization constant in it
//! (`targets::without_overrides`).

/// `wgsl` with each axis of its `@workgroup_size` that `ids` names replaced by the override
/// with that `@id`, as a `u32` (WGSL's sizes are all of one type). An id with no override in
/// the text leaves its axis as written.
pub(crate) fn size_by_overrides(wgsl: &mut String, ids: [Option<u32>; 3]) {
    if ids.iter().all(Option::is_none) {
        return;
    }
    let Some(start) = wgsl.find("@workgroup_size(") else {
        return;
    };
    let args_start = start + "@workgroup_size(".len();
    let Some(len) = wgsl[args_start..].find(')') else {
        return;
    };
    let mut args: Vec<String> = wgsl[args_start..args_start + len]
        .split(',')
        .map(|a| a.trim().to_string())
        .collect();
    args.resize(3, "1".to_string());
    let mut changed = false;
    for (arg, id) in args.iter_mut().zip(ids) {
        if let Some((name, ty)) = id.and_then(|id| override_named(wgsl, id)) {
            *arg = if ty == "u32" {
                name.to_string()
            } else {
                format!("u32({name})")
            };
            changed = true;
        }
    }
    if changed {
        wgsl.replace_range(args_start..args_start + len, &args.join(", "));
    }
}

/// The name and type of the override declared `@id(id)` in `wgsl`, as naga writes it:
/// `@id(3) override NAME: i32 = 64i;`.
fn override_named(wgsl: &str, id: u32) -> Option<(&str, &str)> {
    let at = wgsl.find(&format!("@id({id}) override "))?;
    let rest = &wgsl[at..].split_once("override ")?.1;
    let (name, rest) = rest.split_once(':')?;
    let ty = rest
        .trim_start()
        .split(|c: char| !c.is_ascii_alphanumeric())
        .next()?;
    Some((name.trim(), ty))
}

#[cfg(test)]
mod tests {
    use super::*;

    const WGSL: &str = "@id(3) override GROUP: i32 = 64i;\n@id(4) override ROWS: u32 = 2u;\n\n@compute @workgroup_size(64, 2, 1) \nfn main() {\n}\n";

    #[test]
    fn axes_named_by_an_id_take_its_override() {
        let mut w = WGSL.to_string();
        size_by_overrides(&mut w, [Some(3), Some(4), None]);
        assert!(w.contains("@workgroup_size(u32(GROUP), ROWS, 1) "), "{w}");
        let mut w = WGSL.to_string();
        size_by_overrides(&mut w, [None, None, Some(4)]);
        assert!(w.contains("@workgroup_size(64, 2, ROWS) "), "{w}");
    }

    #[test]
    fn an_id_without_an_override_leaves_the_size() {
        let mut w = WGSL.to_string();
        size_by_overrides(&mut w, [Some(9), None, None]);
        assert_eq!(w, WGSL);
        size_by_overrides(&mut w, [None; 3]);
        assert_eq!(w, WGSL);
    }
}
