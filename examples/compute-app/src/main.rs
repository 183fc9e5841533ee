//! Runs the app's compute programs and draws what one of them wrote, with nothing but the
//! items glint-build generated: the std430 and std140 structs, `bind_group_layout`,
//! `bind_group`, `pipeline_layout`, `compute_module`, `compute_pipeline`, `WORKGROUP_SIZE`,
//! `Overrides` and the push-constant struct, and glint-runtime's buffers, dispatch and read
//! back. It prints its inputs and what the GPU gave back,
//! one item a line, for glint-runtime's tests/compute_app.rs to check against the CPU.

#![allow(clippy::print_stdout)]

use glint_runtime::{workgroups, Gpu};

include!(concat!(env!("OUT_DIR"), "/glint_shaders.rs"));

const PARTICLES: u32 = 100;
const VALUES: u32 = 1000;
const RAMP: u32 = 16;

/// glint-runtime's adapter (Vulkan, else GL), with immediates where the adapter has them.
fn gpu() -> Gpu {
    Gpu::new(wgpu::Backends::VULKAN | wgpu::Backends::GL)
        .expect("a wgpu adapter (lavapipe: mesa-vulkan-drivers)")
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
        let buffer = gpu.storage_buffer("particles", &bytes);
        let sim_buffer = gpu.uniform_buffer("sim", bytemuck::bytes_of(&sim));
        let bind_group = particles::bind_group(&gpu.device, &layout, &buffer, &sim_buffer);
        let groups = workgroups([PARTICLES, 1, 1], particles::WORKGROUP_SIZE);
        gpu.dispatch(&pipeline, &[&bind_group], &[], groups);
        let out = gpu.read_buffer(&buffer).expect("read back");
        let out: Vec<particles::ParticlesElement> = bytemuck::pod_collect_to_vec(&out[at..]);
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

/// A histogram with atomics: a read-only buffer (a count, then the values) and the bins, with
/// the workgroup's default width and with its width overridden.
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
    let values_buffer = gpu.storage_buffer("values", &bytes);
    let layout = histogram::bind_group_layout(&gpu.device);
    let pipeline_layout = histogram::pipeline_layout(&gpu.device, &layout);
    let module = histogram::compute_module(&gpu.device);
    for overrides in [histogram::Overrides::default(), histogram::Overrides { group: 8 }] {
        let bins = gpu.storage_buffer("bins", bytemuck::bytes_of(&histogram::Bins::new([0; 16], 0)));
        let pipeline = histogram::compute_pipeline_with(
            &gpu.device,
            &pipeline_layout,
            &module,
            &overrides.constants(),
        );
        let bind_group = histogram::bind_group(&gpu.device, &layout, &values_buffer, &bins);
        let groups = workgroups([VALUES, 1, 1], overrides.workgroup_size());
        gpu.dispatch(&pipeline, &[&bind_group], &[], groups);
        let out: histogram::Bins =
            bytemuck::pod_read_unaligned(&gpu.read_buffer(&bins).expect("read back"));
        println!(
            "bins {} {} {}",
            overrides.group,
            out.widest,
            numbers(out.bins)
        );
    }
    println!("workgroup-size {}", numbers(histogram::WORKGROUP_SIZE));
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
    gpu.dispatch(
        &pipeline,
        &[&bind_group],
        &[],
        workgroups([RAMP, RAMP, 1], gradient::WORKGROUP_SIZE),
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
    gpu.queue.submit([encoder.finish()]);
    let bytes = gpu.read_texture(&frame).expect("read back");
    for y in 0..RAMP {
        for x in 0..RAMP {
            let at = ((y * RAMP + x) * 4) as usize;
            println!("ramp {x} {y} {}", numbers(&bytes[at..at + 4]));
        }
    }
}

/// Scales an array by a factor given in the push-constant block, where the adapter has
/// immediates.
fn run_scale(gpu: &Gpu) {
    if !gpu.has_immediates() {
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
    let buffer = gpu.storage_buffer("data", bytemuck::cast_slice(&data));
    let layout = scale::bind_group_layout(&gpu.device);
    let pipeline = scale::compute_pipeline(
        &gpu.device,
        &scale::pipeline_layout(&gpu.device, &layout),
        &scale::compute_module(&gpu.device),
    );
    let bind_group = scale::bind_group(&gpu.device, &layout, &buffer);
    gpu.dispatch(
        &pipeline,
        &[&bind_group],
        bytemuck::bytes_of(&push),
        workgroups([VALUES, 1, 1], scale::WORKGROUP_SIZE),
    );
    let out = gpu.read_buffer(&buffer).expect("read back");
    let out: Vec<scale::DataElement> = bytemuck::pod_collect_to_vec(&out);
    println!("data-out {}", numbers(out));
}

/// The byte size of a `vec3` array's element, as the generated type holds it (16: std430
/// aligns a vec3 as a vec4), checked when the app is built.
const _: () = assert!(core::mem::size_of::<normals::NormalsElement>() == 16);

fn main() {
    let gpu = gpu();
    run_particles(&gpu);
    run_histogram(&gpu);
    run_ramp(&gpu);
    run_scale(&gpu);
}
