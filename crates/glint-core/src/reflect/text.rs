//! `glint reflect --format text`: the reflection, one line an item.

use super::{Member, Reflection, ResourceKind};

impl Reflection {
    /// A plain-text summary, one line per item.
    pub fn to_text(&self) -> String {
        use std::fmt::Write as _;
        let mut s = String::new();
        fn members(s: &mut String, list: &[Member], indent: usize) {
            for m in list {
                let _ = writeln!(
                    s,
                    "{:indent$}{:>6} {:>6}  {} {}{}",
                    "",
                    m.offset,
                    m.size,
                    m.ty,
                    m.name,
                    m.default
                        .as_ref()
                        .map(|d| format!(" = {d}"))
                        .unwrap_or_default(),
                );
                members(s, &m.members, indent + 4);
            }
        }
        for b in &self.uniform_blocks {
            let _ = writeln!(
                s,
                "uniform block {} (set {}, binding {}): {} bytes",
                b.name, b.set, b.binding, b.size
            );
            let _ = writeln!(s, "  offset   size  member");
            members(&mut s, &b.members, 2);
        }
        for t in &self.textures {
            let _ = writeln!(
                s,
                "texture {} ({} {}) at set {}, binding {}",
                t.name, t.dimension, t.sample_type, t.set, t.binding
            );
        }
        for t in &self.samplers {
            let _ = writeln!(
                s,
                "sampler {}{} at set {}, binding {}",
                t.name,
                if t.comparison { " (comparison)" } else { "" },
                t.set,
                t.binding
            );
        }
        for b in &self.storage_buffers {
            let _ = writeln!(
                s,
                "storage buffer {} (set {}, binding {}{}): {} bytes{}",
                b.name,
                b.set,
                b.binding,
                if b.read_only { ", read-only" } else { "" },
                b.size,
                b.runtime_array
                    .as_ref()
                    .map(|r| format!(" + {} per element of {}", r.element_stride, r.name))
                    .unwrap_or_default()
            );
            let _ = writeln!(s, "  offset   size  member");
            for m in &b.members {
                let _ = writeln!(s, "  {:>6} {:>6}  {} {}", m.offset, m.size, m.ty, m.name);
            }
            if let Some(r) = &b.runtime_array {
                let _ = writeln!(s, "  {:>6} {:>6}  {} {}[]", r.offset, "n", r.ty, r.name);
            }
        }
        for r in &self.resources {
            let what = match r.kind {
                ResourceKind::Texture => format!(
                    "texture {} ({} {})",
                    r.name,
                    r.dimension.map_or("?", |d| d.name()),
                    r.sample_type.map_or_else(|| "?".into(), |t| t.to_string())
                ),
                ResourceKind::StorageTexture => format!(
                    "storage texture {} ({} {}, {})",
                    r.name,
                    r.dimension.map_or("?", |d| d.name()),
                    r.format.as_deref().unwrap_or("?"),
                    r.access.as_deref().unwrap_or("?")
                ),
                ResourceKind::Sampler => format!(
                    "sampler {}{}",
                    r.name,
                    if r.comparison { " (comparison)" } else { "" }
                ),
            };
            let _ = writeln!(s, "{what} at set {}, binding {}", r.set, r.binding);
        }
        if let Some(p) = &self.push_constants {
            let _ = writeln!(s, "push constants {}: {} bytes", p.name, p.size);
            let _ = writeln!(s, "  offset   size  member");
            for m in &p.members {
                let _ = writeln!(s, "  {:>6} {:>6}  {} {}", m.offset, m.size, m.ty, m.name);
            }
        }
        for o in &self.overrides {
            let _ = writeln!(
                s,
                "override {} {}{}{}",
                o.ty,
                o.name,
                o.id.map(|i| format!(" (id {i})")).unwrap_or_default(),
                o.default
                    .as_ref()
                    .map(|d| format!(" = {d}"))
                    .unwrap_or_default()
            );
        }
        if let Some([x, y, z]) = self.workgroup_size {
            let by: Vec<String> = ["x", "y", "z"]
                .iter()
                .zip(self.workgroup_size_ids.unwrap_or_default())
                .filter_map(|(axis, id)| Some(format!("{axis} by constant id {}", id?)))
                .collect();
            let by = if by.is_empty() {
                String::new()
            } else {
                format!(" ({}, these the defaults)", by.join(", "))
            };
            let _ = writeln!(s, "workgroup size {x} x {y} x {z}{by}");
        }
        for i in &self.vertex_inputs {
            if i.location_count > 1 {
                let _ = writeln!(
                    s,
                    "vertex input {} {} at locations {} to {} ({} each)",
                    i.ty,
                    i.name,
                    i.location,
                    i.location + i.location_count - 1,
                    i.format
                );
            } else {
                let _ = writeln!(
                    s,
                    "vertex input {} {} at location {} ({})",
                    i.ty, i.name, i.location, i.format
                );
            }
        }
        for i in &self.varyings {
            let _ = writeln!(
                s,
                "varying {} {} {} at location {}",
                i.interpolation, i.ty, i.name, i.location
            );
        }
        for i in &self.fragment_outputs {
            let _ = write!(
                s,
                "fragment output {} {} at location {}",
                i.ty, i.name, i.location
            );
            if let Some(b) = i.blend_src {
                let _ = write!(s, ", blend source {b}");
            }
            s.push('\n');
        }
        for t in &self.targets {
            for st in &t.stages {
                let _ = writeln!(
                    s,
                    "{} {} stage: entry point {}",
                    t.target, st.stage, st.entry_point
                );
                for r in &st.resources {
                    if r.binding == crate::targets::Placed::ADDED {
                        let _ = writeln!(s, "  (the target's): {} {}", r.name, r.slot);
                    } else {
                        let _ = writeln!(s, "  binding {}: {} {}", r.binding, r.name, r.slot);
                    }
                }
            }
        }
        s
    }
}
