//! Compute programs from the items glint-build generates (`bind_group_layout`, `bind_group`,
//! `pipeline_layout`, `compute_module`, `compute_pipeline`, `WORKGROUP_SIZE`): buffers made
//! from the generated structs' bytes, a dispatch, and buffers and textures read back.
//!
//! ```no_run
//! # fn demo(gpu: &glint_runtime::Gpu, pipeline: &wgpu::ComputePipeline, group: &wgpu::BindGroup, buffer: &wgpu::Buffer) -> Result<(), glint_runtime::Error> {
//! // `particles::compute_pipeline(...)`, `particles::bind_group(...)` from the generated module.
//! let groups = glint_runtime::workgroups([1000, 1, 1], [64, 1, 1]); // particles::WORKGROUP_SIZE
//! gpu.dispatch(pipeline, &[group], &[], groups);
//! let bytes = gpu.read_buffer(buffer)?;
//! # Ok(()) }
//! ```

use wgpu::util::DeviceExt as _;

use crate::{Error, Gpu};

/// The workgroups that cover `invocations` in each dimension with workgroups of `size`
/// (a compute program's `WORKGROUP_SIZE`): `invocations[i].div_ceil(size[i])`.
pub fn workgroups(invocations: [u32; 3], size: [u32; 3]) -> [u32; 3] {
    [0, 1, 2].map(|i| invocations[i].div_ceil(size[i].max(1)))
}

impl Gpu {
    /// A storage buffer holding `bytes` (a generated struct's `bytemuck::bytes_of`, or a
    /// buffer block's header and elements), which a dispatch may write and
    /// [`Gpu::read_buffer`] may read back.
    pub fn storage_buffer(&self, label: &str, bytes: &[u8]) -> wgpu::Buffer {
        self.device
            .create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some(label),
                contents: bytes,
                usage: wgpu::BufferUsages::STORAGE
                    | wgpu::BufferUsages::COPY_SRC
                    | wgpu::BufferUsages::COPY_DST,
            })
    }

    /// A uniform buffer holding `bytes` (a generated std140 struct's bytes).
    pub fn uniform_buffer(&self, label: &str, bytes: &[u8]) -> wgpu::Buffer {
        self.device
            .create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some(label),
                contents: bytes,
                usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            })
    }

    /// Whether the device has immediate data (push constants): the adapter offers
    /// `wgpu::Features::IMMEDIATES`, which [`Gpu::new`] then asks for.
    pub fn has_immediates(&self) -> bool {
        self.device.features().contains(wgpu::Features::IMMEDIATES)
    }

    /// Runs `pipeline` over `workgroups` with `bind_groups` as groups 0, 1, ... and
    /// `immediates` (a push-constant struct's bytes; empty for none), and submits it.
    pub fn dispatch(
        &self,
        pipeline: &wgpu::ComputePipeline,
        bind_groups: &[&wgpu::BindGroup],
        immediates: &[u8],
        workgroups: [u32; 3],
    ) {
        let mut encoder = self.device.create_command_encoder(&Default::default());
        {
            let mut pass = encoder.begin_compute_pass(&Default::default());
            pass.set_pipeline(pipeline);
            for (i, g) in (0u32..).zip(bind_groups) {
                pass.set_bind_group(i, *g, &[]);
            }
            if !immediates.is_empty() {
                pass.set_immediates(0, immediates);
            }
            pass.dispatch_workgroups(workgroups[0], workgroups[1], workgroups[2]);
        }
        self.queue.submit([encoder.finish()]);
    }

    /// The bytes of `buffer` (made with `COPY_SRC`), after the work submitted before.
    ///
    /// # Errors
    /// [`Error::Readback`] where the device fails to map the copy.
    pub fn read_buffer(&self, buffer: &wgpu::Buffer) -> Result<Vec<u8>, Error> {
        let staging = self.device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("read back"),
            size: buffer.size(),
            usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let mut encoder = self.device.create_command_encoder(&Default::default());
        encoder.copy_buffer_to_buffer(buffer, 0, &staging, 0, buffer.size());
        self.queue.submit([encoder.finish()]);
        map_read(self, &staging)
    }

    /// The texels of mip level 0, layer 0 of a 2D `texture` (made with `COPY_SRC`), row by
    /// row without padding, after the work submitted before.
    ///
    /// # Errors
    /// [`Error::Readback`] for a compressed or depth-stencil format, or a failed map.
    pub fn read_texture(&self, texture: &wgpu::Texture) -> Result<Vec<u8>, Error> {
        let texel = texture
            .format()
            .block_copy_size(Some(wgpu::TextureAspect::All))
            .ok_or_else(|| {
                Error::Readback(format!("{:?} cannot be copied whole", texture.format()))
            })?;
        let (width, height) = (texture.width(), texture.height());
        let row = (width * texel).div_ceil(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT)
            * wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
        let staging = self.device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("texture read back"),
            size: u64::from(row * height),
            usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let mut encoder = self.device.create_command_encoder(&Default::default());
        encoder.copy_texture_to_buffer(
            texture.as_image_copy(),
            wgpu::TexelCopyBufferInfo {
                buffer: &staging,
                layout: wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(row),
                    rows_per_image: Some(height),
                },
            },
            wgpu::Extent3d {
                width,
                height,
                depth_or_array_layers: 1,
            },
        );
        self.queue.submit([encoder.finish()]);
        let padded = map_read(self, &staging)?;
        Ok(padded
            .chunks_exact(row as usize)
            .flat_map(|r| &r[..(width * texel) as usize])
            .copied()
            .collect())
    }
}

/// The contents of a `MAP_READ` buffer once the device has finished the work submitted.
pub(crate) fn map_read(gpu: &Gpu, buffer: &wgpu::Buffer) -> Result<Vec<u8>, Error> {
    let slice = buffer.slice(..);
    let (tx, rx) = std::sync::mpsc::channel();
    slice.map_async(wgpu::MapMode::Read, move |r| {
        let _ = tx.send(r);
    });
    gpu.device
        .poll(wgpu::PollType::wait_indefinitely())
        .map_err(|e| Error::Readback(e.to_string()))?;
    rx.recv()
        .map_err(|e| Error::Readback(e.to_string()))?
        .map_err(|e| Error::Readback(e.to_string()))?;
    let bytes = slice
        .get_mapped_range()
        .map_err(|e| Error::Readback(format!("{e:?}")))?
        .to_vec();
    buffer.unmap();
    Ok(bytes)
}
