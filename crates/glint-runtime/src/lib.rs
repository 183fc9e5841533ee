//! glint's small wgpu runtime: renders glint-compiled programs headless, into an offscreen
//! colour target (`Rgba8UnormSrgb` for pictures, `Rgba32Float` for accuracy checks) with a
//! depth buffer, and reads the pixels back. Everything about a program comes from the code
//! glint-build generated for it (WGSL, vertex layout, bind group entries, uniform size):
//!
//! ```no_run
//! # use glint_runtime::{Draw, Gpu, Pipeline, Mesh, program};
//! # fn demo(uniforms: &shaders::lecture::Uniforms, vertices: &[shaders::lecture::Vertex], indices: &[u32]) -> Result<(), glint_runtime::Error> {
//! let gpu = Gpu::new(wgpu::Backends::VULKAN | wgpu::Backends::GL)?;
//! let format = wgpu::TextureFormat::Rgba32Float;
//! let pipeline = Pipeline::new(&gpu, &program!(shaders::lecture, Uniforms), format)?;
//! let binding = pipeline.bind(&gpu, uniforms);
//! let mesh = Mesh::new(&gpu, vertices, indices);
//! let draw = Draw { pipeline: &pipeline, mesh: &mesh, binding: &binding };
//! let frame = glint_runtime::render(&gpu, &[draw], format, 256, 256, [0.0; 4])?;
//! # Ok(()) }
//! ```
//!
//! Compute programs run from their generated items too ([`Gpu::dispatch`],
//! [`Gpu::read_buffer`], [`Gpu::read_texture`], [`workgroups`]).
//!
//! A program with samplers binds its textures too:
//! `pipeline.bind_with(&gpu, &uniforms, &[&Texture::load(&gpu, path, TextureOptions::default())?])`.

mod compute;
mod frame;
pub mod mesh;
mod reload;
mod texture;

pub use compute::workgroups;
pub use frame::{render, storage_tolerance, time_frames, Clock, Draw, Frame};
pub use texture::{srgb_to_linear, Texels, Texture, TextureOptions};

use std::fmt;

/// What can go wrong, each with what to do about it.
#[derive(Debug)]
pub enum Error {
    /// No adapter: nothing to render with.
    NoAdapter(String),
    /// The adapter gave no device.
    Device(String),
    /// The adapter cannot render to this format.
    Format(wgpu::TextureFormat, String),
    /// Reading the frame back failed.
    Readback(String),
    /// The resources given do not fit the program's bind group (what it declares, what was
    /// given).
    Binding(String),
    /// An image file could not be read.
    Image(std::path::PathBuf, String),
    /// A reload kept the program it had: the new source does not compile (glint's
    /// diagnostics), or its layout is not the one the app was built with.
    Reload(String),
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::NoAdapter(e) => write!(
                f,
                "no GPU adapter ({e}); on Debian install `libvulkan1 mesa-vulkan-drivers` (Vulkan on lavapipe) or `libegl1 libegl-mesa0 libgl1-mesa-dri` (GL on llvmpipe)"
            ),
            Error::Device(e) => write!(f, "the adapter gives no device: {e}"),
            Error::Format(t, name) => write!(
                f,
                "{name} cannot render to {t:?} (wgpu's GL backend on Mesa cannot render to Rgba32Float: use Vulkan)"
            ),
            Error::Readback(e) => write!(f, "reading the frame back failed: {e}"),
            Error::Binding(e) => write!(f, "the resources do not fit the program: {e}"),
            Error::Image(p, e) => write!(f, "{}: {e}", p.display()),
            Error::Reload(e) => write!(f, "the program was not reloaded: {e}"),
        }
    }
}

impl std::error::Error for Error {}

/// An adapter, its device and queue.
#[derive(Debug)]
pub struct Gpu {
    pub adapter: wgpu::Adapter,
    pub device: wgpu::Device,
    pub queue: wgpu::Queue,
    pub info: wgpu::AdapterInfo,
}

impl Gpu {
    /// Any adapter of `backends` (a real GPU, Vulkan on lavapipe, GL on llvmpipe).
    ///
    /// # Errors
    /// [`Error::NoAdapter`] says what to install; [`Error::Device`].
    pub fn new(backends: wgpu::Backends) -> Result<Self, Error> {
        // One backend at a time, Vulkan first: only a machine without a Vulkan adapter pays for
        // (and hears from) the GL probe, whose EGL platform search makes Mesa print
        // "XDG_RUNTIME_DIR is invalid" on a headless machine.
        let mut last = None;
        for one in [
            wgpu::Backends::VULKAN,
            wgpu::Backends::METAL,
            wgpu::Backends::DX12,
            wgpu::Backends::GL,
        ] {
            let b = backends & one;
            if b.is_empty() {
                continue;
            }
            let instance = wgpu::Instance::new(wgpu::InstanceDescriptor {
                backends: b,
                ..wgpu::InstanceDescriptor::new_without_display_handle_from_env()
            });
            match pollster::block_on(
                instance.request_adapter(&wgpu::RequestAdapterOptions::default()),
            ) {
                Ok(adapter) => return Self::on(adapter),
                Err(e) => last = Some(e.to_string()),
            }
        }
        Err(Error::NoAdapter(
            last.unwrap_or_else(|| "no backend asked for".into()),
        ))
    }

    fn on(adapter: wgpu::Adapter) -> Result<Self, Error> {
        let info = adapter.get_info();
        // Timestamp queries, where the adapter has them, time frames on the GPU itself;
        // immediates (push constants), where it has them, as much as it allows.
        let features =
            adapter.features() & (wgpu::Features::TIMESTAMP_QUERY | wgpu::Features::IMMEDIATES);
        let required_limits = wgpu::Limits {
            max_immediate_size: if features.contains(wgpu::Features::IMMEDIATES) {
                adapter.limits().max_immediate_size
            } else {
                0
            },
            ..Default::default()
        };
        let (device, queue) = pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor {
            required_features: features,
            required_limits,
            ..Default::default()
        }))
        .map_err(|e| Error::Device(e.to_string()))?;
        Ok(Gpu {
            adapter,
            device,
            queue,
            info,
        })
    }

    /// `adapter name (backend, driver)`, for reports.
    pub fn describe(&self) -> String {
        format!(
            "{} ({:?}, {} {})",
            self.info.name, self.info.backend, self.info.driver, self.info.driver_info
        )
    }

    pub fn can_render_to(&self, format: wgpu::TextureFormat) -> bool {
        self.adapter
            .get_texture_format_features(format)
            .allowed_usages
            .contains(wgpu::TextureUsages::RENDER_ATTACHMENT)
    }

    /// The floating-point format accuracy checks render to and read back: `Rgba32Float`
    /// (the GPU's f32 results exactly), else `Rgba16Float` (an adapter that cannot render
    /// that, such as wgpu's GL backend on llvmpipe; [`storage_tolerance`] says what it
    /// loses), or `None`.
    pub fn float_format(&self) -> Option<wgpu::TextureFormat> {
        [
            wgpu::TextureFormat::Rgba32Float,
            wgpu::TextureFormat::Rgba16Float,
        ]
        .into_iter()
        .find(|f| self.can_render_to(*f))
    }
}

/// A program as glint-build generated it; [`program!`] fills it from a generated module.
#[derive(Clone, Debug)]
pub struct ProgramDesc<'a> {
    pub vertex_wgsl: &'a str,
    pub fragment_wgsl: &'a str,
    pub vertex_entry: &'a str,
    pub fragment_entry: &'a str,
    pub vertex_layout: wgpu::VertexBufferLayout<'a>,
    pub bind_group_entries: &'a [wgpu::BindGroupLayoutEntry],
    /// The uniform block's size, bytes (the generated struct's).
    pub uniform_size: u64,
    /// The macros the program was compiled with (the generated `DEFINES`), for
    /// [`Pipeline::reload`].
    pub defines: &'a [(&'a str, &'a str)],
}

/// `program!(shaders::lecture, Uniforms)`: a [`ProgramDesc`] from a module glint-build
/// generated, with the named uniform struct.
#[macro_export]
macro_rules! program {
    ($($m:ident)::+, $u:ident) => {
        $crate::ProgramDesc {
            vertex_wgsl: $($m)::+::VERTEX_WGSL,
            fragment_wgsl: $($m)::+::FRAGMENT_WGSL,
            vertex_entry: $($m)::+::VERTEX_ENTRY,
            fragment_entry: $($m)::+::FRAGMENT_ENTRY,
            vertex_layout: $($m)::+::VERTEX_BUFFER_LAYOUT,
            bind_group_entries: &$($m)::+::BIND_GROUP_LAYOUT_ENTRIES,
            uniform_size: $($m)::+::$u::SIZE,
            defines: $($m)::+::DEFINES,
        }
    };
}

/// A render pipeline for one program and target format.
#[derive(Debug)]
pub struct Pipeline {
    pipeline: wgpu::RenderPipeline,
    layout: wgpu::BindGroupLayout,
    /// The program's bind group entries, in binding order.
    entries: Vec<wgpu::BindGroupLayoutEntry>,
    pipeline_layout: wgpu::PipelineLayout,
    vertex_stride: u64,
    vertex_attributes: Vec<wgpu::VertexAttribute>,
    uniform_size: u64,
    format: wgpu::TextureFormat,
    /// What [`Pipeline::reload`] compiles with.
    defines: Vec<(String, String)>,
}

/// One draw's resources: a buffer for each uniform block (the first holds the struct
/// [`Binding::update`] replaces) and the bind group of them and the textures.
#[derive(Debug)]
pub struct Binding {
    buffer: wgpu::Buffer,
    /// The program's other uniform blocks' buffers, with their bindings.
    blocks: Vec<(u32, wgpu::Buffer)>,
    group: wgpu::BindGroup,
}

/// The depth format of every target.
pub const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;

impl Pipeline {
    /// # Errors
    /// [`Error::Format`] when the adapter cannot render to `format`.
    pub fn new(
        gpu: &Gpu,
        desc: &ProgramDesc<'_>,
        format: wgpu::TextureFormat,
    ) -> Result<Self, Error> {
        if !gpu.can_render_to(format) {
            return Err(Error::Format(format, gpu.info.name.clone()));
        }
        let device = &gpu.device;
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("program"),
            entries: desc.bind_group_entries,
        });
        let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("program"),
            bind_group_layouts: &[Some(&layout)],
            immediate_size: 0,
        });
        let vertex_attributes = desc.vertex_layout.attributes.to_vec();
        let pipeline = build_pipeline(
            gpu,
            &pipeline_layout,
            desc.vertex_layout.array_stride,
            &vertex_attributes,
            [desc.vertex_wgsl, desc.fragment_wgsl],
            [desc.vertex_entry, desc.fragment_entry],
            format,
        );
        Ok(Pipeline {
            pipeline,
            layout,
            entries: desc.bind_group_entries.to_vec(),
            pipeline_layout,
            vertex_stride: desc.vertex_layout.array_stride,
            vertex_attributes,
            uniform_size: desc.uniform_size,
            format,
            defines: desc
                .defines
                .iter()
                .map(|(k, v)| ((*k).to_string(), (*v).to_string()))
                .collect(),
        })
    }

    /// Compiles the program's GLSL again from `files` (one per stage, with what they include,
    /// and the macros it was built with: the generated `DEFINES`) and draws with it from now
    /// on, keeping the bind group layout, the vertex layout and the uniform struct the app was
    /// built with: `layout` is the generated struct's (`Uniforms::LAYOUT`). Nothing changes on
    /// an error. Returns every file the compile read, included files among them (what a
    /// watcher watches).
    ///
    /// # Errors
    /// [`Error::Reload`] with glint's diagnostics when the source does not compile, or naming
    /// the first uniform whose name, type, offset or size differs from `layout` (or the
    /// vertex input or texture count that differs): the app must be rebuilt for that change.
    pub fn reload(
        &mut self,
        gpu: &Gpu,
        files: &[&std::path::Path],
        layout: &[(&str, &str, u32, u32)],
    ) -> Result<Vec<std::path::PathBuf>, Error> {
        let (compiled, read) = reload::compile_files(files, &self.defines)?;
        let r = glint_core::reflect::reflect(&compiled);
        let new: Vec<(String, String, u32, u32)> = r
            .uniform_blocks
            .iter()
            .find(|b| b.default)
            .map(glint_core::reflect::UniformBlock::layout)
            .unwrap_or_default();
        let old: Vec<(String, String, u32, u32)> = layout
            .iter()
            .map(|(n, t, o, s)| ((*n).to_string(), (*t).to_string(), *o, *s))
            .collect();
        if let Some(why) = reload::layout_difference(&old, &new) {
            return Err(Error::Reload(format!(
                "{why}; the app's generated struct must be rebuilt for that (glint-build regenerates it)"
            )));
        }
        let inputs: Vec<(u32, String)> = r
            .vertex_inputs
            .iter()
            .map(|i| (i.location, i.format.clone()))
            .collect();
        let ours: Vec<(u32, String)> = self
            .vertex_attributes
            .iter()
            .map(|a| (a.shader_location, format!("{:?}", a.format)))
            .collect();
        if inputs.len() != ours.len() || inputs.iter().any(|i| !ours.contains(i)) {
            return Err(Error::Reload(format!(
                "the vertex inputs (location, format) are {inputs:?}, the app's vertex layout has {ours:?}"
            )));
        }
        let textures = self
            .entries
            .iter()
            .filter(|e| matches!(e.ty, wgpu::BindingType::Texture { .. }))
            .count();
        if r.textures.len() != textures {
            return Err(Error::Reload(format!(
                "the program now has {} texture(s), the app binds {textures}",
                r.textures.len()
            )));
        }
        let stage = |s: glint_core::Stage| compiled.stages.iter().find(|c| c.stage() == s);
        let wgsl = |s| stage(s).and_then(|c| c.wgsl.as_deref());
        // reload compiles with WGSL on: a missing text is a missing stage.
        let (Some(v), Some(f)) = (
            wgsl(glint_core::Stage::Vertex),
            wgsl(glint_core::Stage::Fragment),
        ) else {
            return Err(Error::Reload(
                "the program needs a vertex and a fragment stage".into(),
            ));
        };
        self.pipeline = build_pipeline(
            gpu,
            &self.pipeline_layout,
            self.vertex_stride,
            &self.vertex_attributes,
            [v, f],
            ["main", "main"],
            self.format,
        );
        Ok(read)
    }

    /// A binding holding `u`, the program's uniform struct (as glint-build generated it).
    pub fn bind<U: bytemuck::Pod>(&self, gpu: &Gpu, u: &U) -> Binding {
        let buffer = uniform_buffer(gpu, "uniforms", bytemuck::bytes_of(u), self.uniform_size);
        let group = gpu.device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("program"),
            layout: &self.layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: buffer.as_entire_binding(),
            }],
        });
        Binding {
            buffer,
            blocks: Vec::new(),
            group,
        }
    }

    /// A binding of every resource the program declares: `u` for its uniform block, and
    /// `textures` in binding order, each for one texture of the program and the sampler bound
    /// after it (glint binds a GLSL `sampler2D` as a texture and then its sampler; a shadow
    /// sampler gets a comparison sampler, `LessEqual`).
    ///
    /// # Errors
    /// [`Error::Binding`] when the program declares another number of textures, or a resource
    /// this runtime does not bind (a storage buffer, a second uniform block).
    pub fn bind_with<U: bytemuck::Pod>(
        &self,
        gpu: &Gpu,
        u: &U,
        textures: &[&Texture],
    ) -> Result<Binding, Error> {
        let blocks: Vec<(u32, &[u8])> = self
            .entries
            .iter()
            .find(|e| is_uniform_block(e))
            .map(|e| (e.binding, bytemuck::bytes_of(u)))
            .into_iter()
            .collect();
        self.bind_blocks(gpu, &blocks, textures)
    }

    /// A binding of every resource the program declares, for a program of several uniform
    /// blocks (the loose uniforms' `Uniforms` and each `uniform Block { .. }`): `blocks` pairs
    /// each block's binding (the generated `Block::BINDING`) with its bytes
    /// (`bytemuck::bytes_of(&block)`), in any order; `textures` as [`Pipeline::bind_with`]
    /// takes them. [`Binding::update`] replaces the first block given.
    ///
    /// # Errors
    /// [`Error::Binding`] when a uniform block of the program has no bytes here (or bytes
    /// shorter than the block), bytes name a binding that is no uniform block, the program
    /// declares another number of textures, or a resource this runtime does not bind (a
    /// storage buffer).
    pub fn bind_blocks(
        &self,
        gpu: &Gpu,
        blocks: &[(u32, &[u8])],
        textures: &[&Texture],
    ) -> Result<Binding, Error> {
        let mut buffers: Vec<(u32, wgpu::Buffer)> = Vec::new();
        for (binding, bytes) in blocks {
            let entry = self
                .entries
                .iter()
                .find(|e| e.binding == *binding && is_uniform_block(e));
            let Some(entry) = entry else {
                return Err(Error::Binding(format!(
                    "binding {binding} is no uniform block of the program"
                )));
            };
            let size = match entry.ty {
                wgpu::BindingType::Buffer {
                    min_binding_size: Some(n),
                    ..
                } => n.get(),
                _ => 0,
            };
            if (bytes.len() as u64) < size {
                return Err(Error::Binding(format!(
                    "binding {binding}: the uniform block is {size} bytes, {} given",
                    bytes.len()
                )));
            }
            buffers.push((*binding, uniform_buffer(gpu, "uniforms", bytes, size)));
        }
        let mut comparison: Vec<wgpu::Sampler> = Vec::new();
        let wanted = self
            .entries
            .iter()
            .filter(|e| matches!(e.ty, wgpu::BindingType::Texture { .. }))
            .count();
        if wanted != textures.len() {
            return Err(Error::Binding(format!(
                "it declares {wanted} texture(s), {} given",
                textures.len()
            )));
        }
        for e in &self.entries {
            if let wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Comparison) = e.ty {
                comparison.push(gpu.device.create_sampler(&wgpu::SamplerDescriptor {
                    label: Some("comparison"),
                    compare: Some(wgpu::CompareFunction::LessEqual),
                    mag_filter: wgpu::FilterMode::Linear,
                    min_filter: wgpu::FilterMode::Linear,
                    ..Default::default()
                }));
            }
        }
        let mut entries = Vec::new();
        let (mut t, mut c) = (0usize, 0usize);
        let mut last_texture: Option<&Texture> = None;
        for e in &self.entries {
            let resource = match e.ty {
                wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Uniform,
                    ..
                } => buffers
                    .iter()
                    .find(|(b, _)| *b == e.binding)
                    .map(|(_, buffer)| buffer.as_entire_binding())
                    .ok_or_else(|| {
                        Error::Binding(format!(
                            "binding {}: the program's uniform block there has no bytes given",
                            e.binding
                        ))
                    })?,
                wgpu::BindingType::Texture { .. } => {
                    let tex = textures[t];
                    t += 1;
                    last_texture = Some(tex);
                    wgpu::BindingResource::TextureView(&tex.view)
                }
                wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Comparison) => {
                    c += 1;
                    wgpu::BindingResource::Sampler(&comparison[c - 1])
                }
                wgpu::BindingType::Sampler(_) => {
                    let tex = last_texture.ok_or_else(|| {
                        Error::Binding(format!(
                            "binding {}: a sampler before any texture",
                            e.binding
                        ))
                    })?;
                    wgpu::BindingResource::Sampler(&tex.sampler)
                }
                ref other => {
                    return Err(Error::Binding(format!(
                        "binding {}: {other:?} is not bound by glint-runtime",
                        e.binding
                    )))
                }
            };
            entries.push(wgpu::BindGroupEntry {
                binding: e.binding,
                resource,
            });
        }
        let group = gpu.device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("program"),
            layout: &self.layout,
            entries: &entries,
        });
        let mut buffers = buffers.into_iter();
        // A program without uniforms still gets a (small, unbound) buffer for `update`.
        let buffer = buffers
            .next()
            .map_or_else(|| uniform_buffer(gpu, "no uniforms", &[], 16), |(_, b)| b);
        Ok(Binding {
            buffer,
            blocks: buffers.collect(),
            group,
        })
    }

    pub fn format(&self) -> wgpu::TextureFormat {
        self.format
    }
}

/// The render pipeline of a program's two stages.
fn build_pipeline(
    gpu: &Gpu,
    layout: &wgpu::PipelineLayout,
    stride: u64,
    attributes: &[wgpu::VertexAttribute],
    wgsl: [&str; 2],
    entries: [&str; 2],
    format: wgpu::TextureFormat,
) -> wgpu::RenderPipeline {
    let device = &gpu.device;
    let vs = device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some("vertex"),
        source: wgpu::ShaderSource::Wgsl(wgsl[0].into()),
    });
    let fs = device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some("fragment"),
        source: wgpu::ShaderSource::Wgsl(wgsl[1].into()),
    });
    device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some("program"),
        layout: Some(layout),
        vertex: wgpu::VertexState {
            module: &vs,
            entry_point: Some(entries[0]),
            compilation_options: Default::default(),
            buffers: &[Some(wgpu::VertexBufferLayout {
                array_stride: stride,
                step_mode: wgpu::VertexStepMode::Vertex,
                attributes,
            })],
        },
        fragment: Some(wgpu::FragmentState {
            module: &fs,
            entry_point: Some(entries[1]),
            compilation_options: Default::default(),
            targets: &[Some(format.into())],
        }),
        primitive: wgpu::PrimitiveState::default(),
        depth_stencil: Some(wgpu::DepthStencilState {
            format: DEPTH_FORMAT,
            depth_write_enabled: Some(true),
            depth_compare: Some(wgpu::CompareFunction::Less),
            stencil: Default::default(),
            bias: Default::default(),
        }),
        multisample: wgpu::MultisampleState::default(),
        multiview_mask: None,
        cache: None,
    })
}

/// A uniform buffer holding `bytes`, at least `min_size` bytes long, in whole 16-byte rows.
fn uniform_buffer(gpu: &Gpu, label: &str, bytes: &[u8], min_size: u64) -> wgpu::Buffer {
    let buffer = gpu.device.create_buffer(&wgpu::BufferDescriptor {
        label: Some(label),
        size: (bytes.len() as u64).max(min_size).div_ceil(16) * 16,
        usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    });
    if !bytes.is_empty() {
        gpu.queue.write_buffer(&buffer, 0, bytes);
    }
    buffer
}

/// Whether a bind group entry is a uniform block's buffer.
fn is_uniform_block(e: &wgpu::BindGroupLayoutEntry) -> bool {
    matches!(
        e.ty,
        wgpu::BindingType::Buffer {
            ty: wgpu::BufferBindingType::Uniform,
            ..
        }
    )
}

impl Binding {
    /// Replaces the uniforms (the first block given to [`Pipeline::bind_blocks`]).
    pub fn update<U: bytemuck::Pod>(&self, gpu: &Gpu, u: &U) {
        gpu.queue
            .write_buffer(&self.buffer, 0, bytemuck::bytes_of(u));
    }

    /// Replaces the bytes of the uniform block at `binding` (one given to
    /// [`Pipeline::bind_blocks`] after the first).
    ///
    /// # Errors
    /// [`Error::Binding`] when no such block was given.
    pub fn update_block(&self, gpu: &Gpu, binding: u32, bytes: &[u8]) -> Result<(), Error> {
        let (_, buffer) = self
            .blocks
            .iter()
            .find(|(b, _)| *b == binding)
            .ok_or_else(|| Error::Binding(format!("binding {binding}: no such block here")))?;
        gpu.queue.write_buffer(buffer, 0, bytes);
        Ok(())
    }
}

/// Vertex and index buffers.
#[derive(Debug)]
pub struct Mesh {
    vertices: wgpu::Buffer,
    indices: wgpu::Buffer,
    count: u32,
}

impl Mesh {
    pub fn new<V: bytemuck::Pod>(gpu: &Gpu, vertices: &[V], indices: &[u32]) -> Self {
        use wgpu::util::DeviceExt;
        let vb = gpu
            .device
            .create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some("vertices"),
                contents: bytemuck::cast_slice(vertices),
                usage: wgpu::BufferUsages::VERTEX,
            });
        let ib = gpu
            .device
            .create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some("indices"),
                contents: bytemuck::cast_slice(indices),
                usage: wgpu::BufferUsages::INDEX,
            });
        Mesh {
            vertices: vb,
            indices: ib,
            count: indices.len() as u32,
        }
    }
}
