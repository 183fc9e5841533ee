//! Drawing into offscreen targets: one frame read back (`render`), or frames timed without
//! reading back (`time_frames`).

use std::fmt;

use crate::{Binding, Error, Gpu, Mesh, Pipeline, DEPTH_FORMAT};

/// A frame read back: RGBA per pixel, row by row from the top. For `Rgba8UnormSrgb` the values
/// are the stored (sRGB-encoded) bytes divided by 255.
#[derive(Clone, Debug)]
pub struct Frame {
    pub width: u32,
    pub height: u32,
    pub format: wgpu::TextureFormat,
    pub pixels: Vec<[f32; 4]>,
}

impl Frame {
    pub fn at(&self, x: u32, y: u32) -> [f32; 4] {
        self.pixels[(y * self.width + x) as usize]
    }
}

/// One draw: a mesh with its uniforms, through a pipeline.
#[derive(Clone, Copy, Debug)]
pub struct Draw<'a> {
    pub pipeline: &'a Pipeline,
    pub mesh: &'a Mesh,
    pub binding: &'a Binding,
}

/// Renders `draws` into a `width` x `height` target of `format`, cleared to `clear`.
///
/// # Errors
/// [`Error::Readback`] when mapping the frame fails.
pub fn render(
    gpu: &Gpu,
    draws: &[Draw<'_>],
    format: wgpu::TextureFormat,
    width: u32,
    height: u32,
    clear: [f64; 4],
) -> Result<Frame, Error> {
    let device = &gpu.device;
    let size = wgpu::Extent3d {
        width,
        height,
        depth_or_array_layers: 1,
    };
    let (color, depth) = targets(gpu, format, width, height);
    let color_view = color.create_view(&Default::default());
    let depth_view = depth.create_view(&Default::default());
    let texel = format.block_copy_size(None).unwrap_or(4);
    let row = (width * texel).div_ceil(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT)
        * wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
    let readback = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("readback"),
        size: (row * height) as u64,
        usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    });
    let mut encoder = device.create_command_encoder(&Default::default());
    encode_pass(&mut encoder, &color_view, &depth_view, clear, draws, None);
    encoder.copy_texture_to_buffer(
        wgpu::TexelCopyTextureInfo {
            texture: &color,
            mip_level: 0,
            origin: wgpu::Origin3d::ZERO,
            aspect: wgpu::TextureAspect::All,
        },
        wgpu::TexelCopyBufferInfo {
            buffer: &readback,
            layout: wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(row),
                rows_per_image: Some(height),
            },
        },
        size,
    );
    gpu.queue.submit([encoder.finish()]);
    let view = crate::compute::map_read(gpu, &readback)?;
    let mut pixels = Vec::with_capacity((width * height) as usize);
    for y in 0..height {
        let line = &view[(y * row) as usize..(y * row + width * texel) as usize];
        match format {
            wgpu::TextureFormat::Rgba32Float => {
                let f: &[f32] = bytemuck::cast_slice(line);
                pixels.extend(f.chunks_exact(4).map(|c| [c[0], c[1], c[2], c[3]]));
            }
            wgpu::TextureFormat::Rgba16Float => {
                let h = |b: &[u8]| half::f16::from_bits(u16::from_le_bytes([b[0], b[1]])).to_f32();
                pixels.extend(
                    line.chunks_exact(8)
                        .map(|c| [h(&c[0..2]), h(&c[2..4]), h(&c[4..6]), h(&c[6..8])]),
                );
            }
            _ => pixels.extend(
                line.chunks_exact(4)
                    .map(|c| [c[0], c[1], c[2], c[3]].map(|b| b as f32 / 255.0)),
            ),
        }
    }
    Ok(Frame {
        width,
        height,
        format,
        pixels,
    })
}

/// Clears the targets and draws every draw in one render pass.
fn encode_pass(
    encoder: &mut wgpu::CommandEncoder,
    color_view: &wgpu::TextureView,
    depth_view: &wgpu::TextureView,
    clear: [f64; 4],
    draws: &[Draw<'_>],
    timestamps: Option<&wgpu::QuerySet>,
) {
    let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
        label: Some("frame"),
        color_attachments: &[Some(wgpu::RenderPassColorAttachment {
            view: color_view,
            depth_slice: None,
            resolve_target: None,
            ops: wgpu::Operations {
                load: wgpu::LoadOp::Clear(wgpu::Color {
                    r: clear[0],
                    g: clear[1],
                    b: clear[2],
                    a: clear[3],
                }),
                store: wgpu::StoreOp::Store,
            },
        })],
        depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
            view: depth_view,
            depth_ops: Some(wgpu::Operations {
                load: wgpu::LoadOp::Clear(1.0),
                store: wgpu::StoreOp::Store,
            }),
            stencil_ops: None,
        }),
        timestamp_writes: timestamps.map(|query_set| wgpu::RenderPassTimestampWrites {
            query_set,
            beginning_of_pass_write_index: Some(0),
            end_of_pass_write_index: Some(1),
        }),
        occlusion_query_set: None,
        multiview_mask: None,
    });
    for d in draws {
        pass.set_pipeline(&d.pipeline.pipeline);
        pass.set_bind_group(0, &d.binding.group, &[]);
        pass.set_vertex_buffer(0, d.mesh.vertices.slice(..));
        pass.set_index_buffer(d.mesh.indices.slice(..), wgpu::IndexFormat::Uint32);
        pass.draw_indexed(0..d.mesh.count, 0, 0..1);
    }
}

/// How [`time_frames`] measured.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Clock {
    /// GPU timestamps at the start and end of the render pass.
    Timestamps,
    /// Wall time of encode, submit and wait for the device, where the adapter has no
    /// timestamp queries.
    Wall,
}

impl fmt::Display for Clock {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Clock::Timestamps => "GPU timestamp queries around the render pass",
            Clock::Wall => {
                "wall time of encode, submit and wait (the adapter has no timestamp queries)"
            }
        })
    }
}

/// The time, in milliseconds, of each of `frames` frames drawn into one pair of targets, no read
/// back, and how it was measured. The first frame is a warm-up and is not returned.
///
/// # Errors
/// [`Error::Readback`] when waiting for the device or reading the timestamps fails.
pub fn time_frames(
    gpu: &Gpu,
    draws: &[Draw<'_>],
    format: wgpu::TextureFormat,
    width: u32,
    height: u32,
    frames: usize,
) -> Result<(Vec<f64>, Clock), Error> {
    let (color, depth) = targets(gpu, format, width, height);
    let color_view = color.create_view(&Default::default());
    let depth_view = depth.create_view(&Default::default());
    let device = &gpu.device;
    let queries = device
        .features()
        .contains(wgpu::Features::TIMESTAMP_QUERY)
        .then(|| {
            let set = device.create_query_set(&wgpu::QuerySetDescriptor {
                label: Some("frame time"),
                ty: wgpu::QueryType::Timestamp,
                count: 2,
            });
            let buffer = |usage| {
                device.create_buffer(&wgpu::BufferDescriptor {
                    label: Some("timestamps"),
                    size: 16,
                    usage,
                    mapped_at_creation: false,
                })
            };
            let resolve = buffer(wgpu::BufferUsages::QUERY_RESOLVE | wgpu::BufferUsages::COPY_SRC);
            let read = buffer(wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST);
            (set, resolve, read)
        });
    let wait = || {
        device
            .poll(wgpu::PollType::wait_indefinitely())
            .map(|_| ())
            .map_err(|e| Error::Readback(e.to_string()))
    };
    let mut times = Vec::with_capacity(frames);
    for i in 0..=frames {
        let t = std::time::Instant::now();
        let mut encoder = device.create_command_encoder(&Default::default());
        encode_pass(
            &mut encoder,
            &color_view,
            &depth_view,
            [0.0; 4],
            draws,
            queries.as_ref().map(|q| &q.0),
        );
        if let Some((set, resolve, read)) = &queries {
            encoder.resolve_query_set(set, 0..2, resolve, 0);
            encoder.copy_buffer_to_buffer(resolve, 0, read, 0, 16);
        }
        gpu.queue.submit([encoder.finish()]);
        wait()?;
        let wall = t.elapsed().as_secs_f64() * 1e3;
        let ms = match &queries {
            Some((_, _, read)) => {
                let slice = read.slice(..);
                let (tx, rx) = std::sync::mpsc::channel();
                slice.map_async(wgpu::MapMode::Read, move |r| {
                    let _ = tx.send(r);
                });
                wait()?;
                rx.recv()
                    .map_err(|e| Error::Readback(e.to_string()))?
                    .map_err(|e| Error::Readback(e.to_string()))?;
                let ticks: [u64; 2] = {
                    let view = slice
                        .get_mapped_range()
                        .map_err(|e| Error::Readback(format!("{e:?}")))?;
                    let t: &[u64] = bytemuck::cast_slice(&view);
                    [t[0], t[1]]
                };
                read.unmap();
                ticks[1].saturating_sub(ticks[0]) as f64
                    * f64::from(gpu.queue.get_timestamp_period())
                    / 1e6
            }
            None => wall,
        };
        if i > 0 {
            times.push(ms);
        }
    }
    let clock = if queries.is_some() {
        Clock::Timestamps
    } else {
        Clock::Wall
    };
    Ok((times, clock))
}

/// A colour target (renderable, copyable) and a depth target of one size.
fn targets(
    gpu: &Gpu,
    format: wgpu::TextureFormat,
    width: u32,
    height: u32,
) -> (wgpu::Texture, wgpu::Texture) {
    let device = &gpu.device;
    let size = wgpu::Extent3d {
        width,
        height,
        depth_or_array_layers: 1,
    };
    let color = device.create_texture(&wgpu::TextureDescriptor {
        label: Some("color"),
        size,
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format,
        usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
        view_formats: &[],
    });
    let depth = device.create_texture(&wgpu::TextureDescriptor {
        label: Some("depth"),
        size,
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format: DEPTH_FORMAT,
        usage: wgpu::TextureUsages::RENDER_ATTACHMENT,
        view_formats: &[],
    });
    (color, depth)
}

/// What storing a channel in `format` adds to the tolerance, as (relative, absolute): nothing
/// for `Rgba32Float` (the GPU's own f32 result is read back); for `Rgba16Float`, for adapters
/// (wgpu's GL backend on Mesa) that cannot render `Rgba32Float`, one unit in the last place of
/// a half (2^-10 of the value: llvmpipe's conversion truncates rather than rounds, measured
/// at up to 1.9 times the f32 tolerance with half an ulp) and the smallest subnormal (2^-24).
pub fn storage_tolerance(format: wgpu::TextureFormat) -> (f64, f64) {
    match format {
        wgpu::TextureFormat::Rgba16Float => (2f64.powi(-10), 2f64.powi(-24)),
        _ => (0.0, 0.0),
    }
}
