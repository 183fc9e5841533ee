//! The compiled program, as every pass after the compile reads it: the options a compile
//! takes, each stage's validated module and outputs, and the program's lowering decisions. A
//! leaf: the compile (`crate::compile`) builds it; the lints, limits, reflection, usage and
//! targets read it.

use glint_compat::{Diagnostic, LoweredStage, Program, Stage};
use naga::valid::ModuleInfo;

use crate::targets::{BindingMap, Target, TargetOutput};

#[derive(Clone, Debug)]
pub struct Options {
    pub lower: glint_compat::Options,
    /// Write SPIR-V with `gl_Position.y` flipped (naga's `ADJUST_COORDINATE_SPACE`), for raw
    /// Vulkan with a GL-style projection. Off for wgpu, which does not flip it back.
    pub spv_flip_y: bool,
    /// Write WGSL (on by default). Off, a compile writes SPIR-V and [`Options::targets`]
    /// only, and refuses nothing that only WGSL's text cannot express (a switch case falling
    /// through, blocks nested past its 127 levels): SPIR-V and the other targets have both.
    pub wgsl: bool,
    /// Parse and validate the WGSL naga wrote and check its buffer layouts against the
    /// module's (on by default; it costs about as much as the WGSL writer's input again).
    pub verify_wgsl: bool,
    /// Run the numerical-hazard lints (`crate::lint`; on by default).
    pub lints: bool,
    /// The languages to write besides SPIR-V and WGSL (which every compile writes: the
    /// reflection and the checks read them): GLSL ES 300, GLSL 330, MSL, HLSL.
    pub targets: Vec<Target>,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            lower: glint_compat::Options::default(),
            spv_flip_y: false,
            wgsl: true,
            verify_wgsl: true,
            lints: true,
            targets: Vec::new(),
        }
    }
}

/// One stage, compiled and validated.
#[derive(Debug)]
pub struct CompiledStage {
    pub lowered: LoweredStage,
    pub module: naga::Module,
    pub info: ModuleInfo,
    pub spirv: Vec<u32>,
    /// `None` when [`Options::wgsl`] is off.
    pub wgsl: Option<String>,
    /// The stage in each of [`Options::targets`] other than SPIR-V and WGSL, in glint's
    /// target order.
    pub outputs: Vec<TargetOutput>,
}

impl CompiledStage {
    pub fn stage(&self) -> Stage {
        self.lowered.stage
    }

    /// The stage's text in `target` (`None` for SPIR-V, and for a target not asked for).
    pub fn output(&self, target: Target) -> Option<&str> {
        match target {
            Target::Wgsl => self.wgsl.as_deref(),
            Target::Spirv => None,
            t => self
                .outputs
                .iter()
                .find(|o| o.target == t)
                .map(|o| o.source.as_str()),
        }
    }

    /// SPIR-V words as little-endian bytes, as a `.spv` file holds them.
    pub fn spirv_bytes(&self) -> Vec<u8> {
        self.spirv.iter().flat_map(|w| w.to_le_bytes()).collect()
    }
}

/// A compiled program: the lowering's decisions and each stage's outputs.
#[derive(Debug)]
pub struct Compiled {
    /// The lowering's decisions; its `stages` are moved into [`CompiledStage::lowered`].
    pub program: Program,
    pub stages: Vec<CompiledStage>,
    /// Warnings (compilation succeeded).
    pub warnings: Vec<Diagnostic>,
    /// Where each resource is in the MSL and HLSL outputs (`crate::targets`).
    pub binding_map: BindingMap,
}
