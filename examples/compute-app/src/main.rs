//! Runs the app's compute programs and draws what one of them wrote, with nothing but the
//! items glint-build generated: the std430 and std140 structs, `bind_group_layout`,
//! `bind_group`, `pipeline_layout`, `compute_module`, `compute_pipeline`, `WORKGROUP_SIZE`,
//! `Overrides` and the push-constant struct. It prints its inputs and what the GPU gave back,
//! one item a line, for glint-runtime's tests/compute_app.rs to check against the CPU.

#![allow(clippy::print_stdout)]

use wgpu::util::DeviceExt as _;

include!(concat!(env!("OUT_DIR"), "/glint_shaders.rs"));

const PARTICLES: u32 = 100;
const VALUES: u32 = 1000;
const RAMP: u32 = 16;

struct Gpu {
    device: wgpu::Device,
    queue: wgpu::Queue,
    /// The adapter has immediates (push constants), and the device was asked for them.
    immediates: bool,
}

fn gpu() -> Gpu {
    let instance = wgpu::Instance::new(wgpu::InstanceDescriptor {
        backends: wgpu::Backends::VULKAN | wgpu::Backends::GL,
        ..wgpu::InstanceDescriptor::new_without_display_handle_from_env()
    });
    let adapter = pollster::block_on(instance.request_adapter(&Default::default()))
        .expect("a wgpu adapter (lavapipe: mesa-vulkan-drivers)");
    let immediates = adapter.features().contains(wgpu::Features::IMMEDIATES)
        && adapter.limits().max_immediate_size >= scale::Push::SIZE;
    let mut limits = wgpu::Limits::downlevel_defaults().using_resolution(adapter.limits());
    let mut features = wgpu::Features::empty();
    if immediates {
        features |= wgpu::Features::IMMEDIATES;
        limits.max_immediate_size = scale::Push::SIZE;
    }
    let (device, queue) = pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor {
        required_features: features,
        required_limits: limits,
        ..Default::default()
    }))
    .expect("a device");
    Gpu {
        device,
        queue,
        immediates,
    }
}

impl Gpu {
    fn storage(&self, label: &str, bytes: &[u8]) -> wgpu::Buffer {
        self.device
            .create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some(label),
                contents: bytes,
                usage: wgpu::BufferUsages::STORAGE
                    | wgpu::BufferUsages::COPY_SRC
                    | wgpu::BufferUsages::COPY_DST,
            })
    }

    fn uniform(&self, label: &str, bytes: &[u8]) -> wgpu::Buffer {
        self.device
            .create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some(label),
                contents: bytes,
                usage: wgpu::BufferUsages::UNIFORM,
            })
    }

    /// The bytes of `buffer`, copied through a mappable buffer.
    fn read(&self, buffer: &wgpu::Buffer) -> Vec<u8> {
        let staging = self.device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("read back"),
            size: buffer.size(),
            usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let mut encoder = self.device.create_command_encoder(&Default::default());
        encoder.copy_buffer_to_buffer(buffer, 0, &staging, 0, buffer.size());
        self.queue.submit([encoder.finish()]);
        staging
            .slice(..)
            .map_async(wgpu::MapMode::Read, |r| r.expect("mapped"));
        self.device
            .poll(wgpu::PollType::wait_indefinitely())
            .expect("the device finishes");
        let bytes = staging
            .slice(..)
            .get_mapped_range()
            .expect("mapped")
            .to_vec();
        staging.unmap();
        bytes
    }

    /// Runs `pipeline` over `groups` workgroups with `bind_group`, and `immediates` if any.
    fn dispatch(
        &self,
        pipeline: &wgpu::ComputePipeline,
        bind_group: &wgpu::BindGroup,
        immediates: Option<&[u8]>,
        groups: [u32; 3],
    ) {
        let mut encoder = self.device.create_command_encoder(&Default::default());
        {
            let mut pass = encoder.begin_compute_pass(&Default::default());
            pass.set_pipeline(pipeline);
            pass.set_bind_group(0, bind_group, &[]);
            if let Some(data) = immediates {
                pass.set_immediates(0, data);
            }
            pass.dispatch_workgroups(groups[0], groups[1], groups[2]);
        }
        self.queue.submit([encoder.finish()]);
    }
}

fn numbers(v: impl IntoIterator<Item = impl std::fmt::Debug>) -> String {
    v.into_iter()
        .map(|x| format!("{x:?}"))
        .collect::<Vec<_>>()
        .join(" ")
}

/// One step of the particle program, with the default drag and with `DRAG` overridden.
fn run_particles(gpu: &Gpu) {
    // Values with few significant bits: every product and sum of the step is exact in f32,
    // so the GPU's result (fused or not) equals the CPU's bit for bit.
    let start: Vec<particles::Particle> = (0..PARTICLES)
        .map(|i| {
            let f = i as f32;
            particles::Particle {
                position: glam::Vec3::new(f, -f * 0.5, 2.0),
                mass: 1.0 + f * 0.25,
                velocity: glam::Vec3::new(0.125 * f, 1.0, -0.5),
                age: f * 0.0625,
            }
        })
        .collect();
    let sim = particles::Sim::from(particles::SimValues {
        dt: 0.25,
        count: PARTICLES,
        gravity: glam::Vec3::new(0.0, -8.0, 0.5),
    });
    for p in &start {
        println!(
            "particle-in {}",
            numbers([
                p.position.x,
                p.position.y,
                p.position.z,
                p.mass,
                p.velocity.x,
                p.velocity.y,
                p.velocity.z,
                p.age
            ])
        );
    }
    println!(
        "sim {} {}",
        numbers([sim.dt, sim.gravity.x, sim.gravity.y, sim.gravity.z]),
        sim.count
    );
    let layout = particles::bind_group_layout(&gpu.device);
    let pipeline_layout = particles::pipeline_layout(&gpu.device, &layout);
    let module = particles::compute_module(&gpu.device);
    let drags = [
        None,
        Some(particles::Overrides {
            drag: 0.5,
            ..Default::default()
        }),
    ];
    for overrides in drags {
        let pipeline = match overrides {
            None => particles::compute_pipeline(&gpu.device, &pipeline_layout, &module),
            Some(o) => particles::compute_pipeline_with(
                &gpu.device,
                &pipeline_layout,
                &module,
                &o.constants(),
            ),
        };
        let mut bytes = vec![0u8; particles::Particles::size_for(u64::from(PARTICLES)) as usize];
        let at = particles::Particles::ARRAY_OFFSET as usize;
        bytes[at..].copy_from_slice(bytemuck::cast_slice(&start));
        let buffer = gpu.storage("particles", &bytes);
        let sim_buffer = gpu.uniform("sim", bytemuck::bytes_of(&sim));
        let bind_group = particles::bind_group(&gpu.device, &layout, &buffer, &sim_buffer);
        let groups = PARTICLES.div_ceil(particles::WORKGROUP_SIZE[0]);
        gpu.dispatch(&pipeline, &bind_group, None, [groups, 1, 1]);
        let out = gpu.read(&buffer);
        let out: &[particles::ParticlesElement] = bytemuck::cast_slice(&out[at..]);
        let drag = overrides.unwrap_or_default().drag;
        for p in out {
            println!(
                "particle-out {drag:?} {}",
                numbers([
                    p.position.x,
                    p.position.y,
                    p.position.z,
                    p.mass,
                    p.velocity.x,
                    p.velocity.y,
                    p.velocity.z,
                    p.age
                ])
            );
        }
    }
}

/// A histogram with atomics: a read-only buffer (a count, then the values) and the bins.
fn run_histogram(gpu: &Gpu) {
    let values: Vec<u32> = (0..VALUES).map(|i| (i * i + 7 * i) % 23).collect();
    println!("values {}", numbers(&values));
    let mut bytes = vec![0u8; histogram::Values::size_for(u64::from(VALUES)) as usize];
    let header = histogram::Values {
        count: VALUES,
        ..bytemuck::Zeroable::zeroed()
    };
    bytes[..core::mem::size_of::<histogram::Values>()].copy_from_slice(bytemuck::bytes_of(&header));
    let at = histogram::Values::ARRAY_OFFSET as usize;
    bytes[at..].copy_from_slice(bytemuck::cast_slice(&values));
    let values_buffer = gpu.storage("values", &bytes);
    let bins = gpu.storage("bins", bytemuck::bytes_of(&histogram::Bins::new([0; 16])));
    let layout = histogram::bind_group_layout(&gpu.device);
    let pipeline = histogram::compute_pipeline(
        &gpu.device,
        &histogram::pipeline_layout(&gpu.device, &layout),
        &histogram::compute_module(&gpu.device),
    );
    let bind_group = histogram::bind_group(&gpu.device, &layout, &values_buffer, &bins);
    let groups = VALUES.div_ceil(histogram::WORKGROUP_SIZE[0]);
    gpu.dispatch(&pipeline, &bind_group, None, [groups, 1, 1]);
    let out: histogram::Bins = bytemuck::pod_read_unaligned(&gpu.read(&bins));
    println!("bins {}", numbers(out.bins));
}

/// A storage image written by a compute program, then drawn by a render program that reads
/// it through a separate texture and sampler; the frame is read back.
fn run_ramp(gpu: &Gpu) {
    let size = wgpu::Extent3d {
        width: RAMP,
        height: RAMP,
        depth_or_array_layers: 1,
    };
    let ramp = gpu.device.create_texture(&wgpu::TextureDescriptor {
        label: Some("ramp"),
        size,
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format: wgpu::TextureFormat::Rgba8Unorm,
        usage: wgpu::TextureUsages::STORAGE_BINDING | wgpu::TextureUsages::TEXTURE_BINDING,
        view_formats: &[],
    });
    let view = ramp.create_view(&Default::default());
    let layout = gradient::bind_group_layout(&gpu.device);
    let pipeline = gradient::compute_pipeline(
        &gpu.device,
        &gradient::pipeline_layout(&gpu.device, &layout),
        &gradient::compute_module(&gpu.device),
    );
    let bind_group = gradient::bind_group(&gpu.device, &layout, &view);
    let [wx, wy, _] = gradient::WORKGROUP_SIZE;
    gpu.dispatch(
        &pipeline,
        &bind_group,
        None,
        [RAMP.div_ceil(wx), RAMP.div_ceil(wy), 1],
    );

    let frame = gpu.device.create_texture(&wgpu::TextureDescriptor {
        label: Some("frame"),
        size,
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format: wgpu::TextureFormat::Rgba8Unorm,
        usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
        view_formats: &[],
    });
    let sampler = gpu.device.create_sampler(&wgpu::SamplerDescriptor {
        label: Some("nearest"),
        ..Default::default()
    });
    let layout = show::bind_group_layout(&gpu.device);
    let layout_1 = show::bind_group_1_layout(&gpu.device);
    let vertex = show::vertex_module(&gpu.device);
    let fragment = show::fragment_module(&gpu.device);
    let targets = [Some(wgpu::ColorTargetState::from(
        wgpu::TextureFormat::Rgba8Unorm,
    ))];
    let pipeline = gpu
        .device
        .create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some("show"),
            layout: Some(&show::pipeline_layout(&gpu.device, &layout, &layout_1)),
            vertex: show::vertex_state(&vertex),
            fragment: Some(show::fragment_state(&fragment, &targets)),
            primitive: wgpu::PrimitiveState::default(),
            depth_stencil: None,
            multisample: wgpu::MultisampleState::default(),
            multiview_mask: None,
            cache: None,
        });
    let bind_group = show::bind_group(&gpu.device, &layout, &view);
    let bind_group_1 = show::bind_group_1(&gpu.device, &layout_1, &sampler);
    let target = frame.create_view(&Default::default());
    let mut encoder = gpu.device.create_command_encoder(&Default::default());
    {
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("show"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view: &target,
                depth_slice: None,
                resolve_target: None,
                ops: wgpu::Operations {
                    load: wgpu::LoadOp::Clear(wgpu::Color::BLACK),
                    store: wgpu::StoreOp::Store,
                },
            })],
            ..Default::default()
        });
        pass.set_pipeline(&pipeline);
        pass.set_bind_group(0, &bind_group, &[]);
        pass.set_bind_group(1, &bind_group_1, &[]);
        pass.draw(0..3, 0..1);
    }
    // 16 texels of 4 bytes: 64 bytes a row; rows are padded to wgpu's 256.
    let row = wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
    let read = gpu.device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("frame read back"),
        size: u64::from(row * RAMP),
        usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    });
    encoder.copy_texture_to_buffer(
        frame.as_image_copy(),
        wgpu::TexelCopyBufferInfo {
            buffer: &read,
            layout: wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(row),
                rows_per_image: None,
            },
        },
        size,
    );
    gpu.queue.submit([encoder.finish()]);
    read.slice(..)
        .map_async(wgpu::MapMode::Read, |r| r.expect("mapped"));
    gpu.device
        .poll(wgpu::PollType::wait_indefinitely())
        .expect("the device finishes");
    let bytes = read.slice(..).get_mapped_range().expect("mapped").to_vec();
    for y in 0..RAMP {
        for x in 0..RAMP {
            let at = (y * row + x * 4) as usize;
            println!("ramp {x} {y} {}", numbers(&bytes[at..at + 4]));
        }
    }
}

/// Scales an array by a factor given in the push-constant block, where the adapter has
/// immediates.
fn run_scale(gpu: &Gpu) {
    if !gpu.immediates {
        println!("scale skipped: the adapter has no wgpu::Features::IMMEDIATES");
        return;
    }
    let data: Vec<f32> = (0..VALUES).map(|i| i as f32 * 0.5 - 100.0).collect();
    let push = scale::Push::from(scale::PushValues {
        factor: -2.5,
        count: VALUES,
    });
    println!("scale-factor {:?}", push.factor);
    println!("data-in {}", numbers(&data));
    let buffer = gpu.storage("data", bytemuck::cast_slice(&data));
    let layout = scale::bind_group_layout(&gpu.device);
    let pipeline = scale::compute_pipeline(
        &gpu.device,
        &scale::pipeline_layout(&gpu.device, &layout),
        &scale::compute_module(&gpu.device),
    );
    let bind_group = scale::bind_group(&gpu.device, &layout, &buffer);
    let groups = VALUES.div_ceil(scale::WORKGROUP_SIZE[0]);
    gpu.dispatch(
        &pipeline,
        &bind_group,
        Some(bytemuck::bytes_of(&push)),
        [groups, 1, 1],
    );
    let out = gpu.read(&buffer);
    let out: &[scale::DataElement] = bytemuck::cast_slice(&out);
    println!("data-out {}", numbers(out));
}

fn main() {
    let gpu = gpu();
    run_particles(&gpu);
    run_histogram(&gpu);
    run_ramp(&gpu);
    run_scale(&gpu);
}
