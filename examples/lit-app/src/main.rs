//! Draws a textured quad lit by two point lights, headlessly, with what glint-build generated
//! for `glsl/lit.vert` and `glsl/lit.frag`: the uniform struct (from named glam values), the
//! vertex struct and buffer layout, the bind group layout, pipeline layout and bind group (the
//! arguments named after the GLSL resources), the shader modules and the stages with their
//! entry points. No binding number, layout entry or entry-point string is written here.
//!
//! Prints its inputs (`texels`, `light`, `ambient` lines) and then every pixel (`x y r g b`),
//! linear, from a floating-point target.

include!(concat!(env!("OUT_DIR"), "/glint_shaders.rs"));

use lit::{Uniforms, UniformsValues, Vertex};

/// The texture: 4x4 RGBA8 data texels, the first row at the top.
const SIZE: u32 = 4;
fn texels() -> Vec<u8> {
    (0..SIZE * SIZE)
        .flat_map(|i| {
            let (x, y) = (i % SIZE, i / SIZE);
            [
                (60 + 50 * x) as u8,
                (200 - 40 * y) as u8,
                (90 + 20 * (x + y)) as u8,
                255,
            ]
        })
        .collect()
}

const LIGHTS: [([f32; 3], [f32; 3]); 2] = [
    ([-0.8, 0.6, 1.2], [0.9, 0.5, 0.3]),
    ([1.0, -0.4, 0.7], [0.2, 0.4, 0.8]),
];
const AMBIENT: [f32; 3] = [0.05, 0.05, 0.1];
const WIDTH: u32 = 64;

fn main() {
    let instance = wgpu::Instance::new(wgpu::InstanceDescriptor {
        backends: wgpu::Backends::VULKAN | wgpu::Backends::GL,
        ..wgpu::InstanceDescriptor::new_without_display_handle_from_env()
    });
    let adapter = pollster::block_on(instance.request_adapter(&Default::default()))
        .expect("a wgpu adapter (Mesa's lavapipe or llvmpipe on a machine without a GPU)");
    let (device, queue) =
        pollster::block_on(adapter.request_device(&Default::default())).expect("a device");
    let format = if adapter
        .get_texture_format_features(wgpu::TextureFormat::Rgba32Float)
        .allowed_usages
        .contains(wgpu::TextureUsages::RENDER_ATTACHMENT)
    {
        wgpu::TextureFormat::Rgba32Float
    } else {
        wgpu::TextureFormat::Rgba8Unorm
    };

    // The program: its modules, layouts and stages, all generated.
    let (vs, fs) = (lit::vertex_module(&device), lit::fragment_module(&device));
    let group_layout = lit::bind_group_layout(&device);
    let pipeline_layout = lit::pipeline_layout(&device, &group_layout);
    let targets = [Some(wgpu::ColorTargetState::from(format))];
    let pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some("lit"),
        layout: Some(&pipeline_layout),
        vertex: lit::vertex_state(&vs),
        fragment: Some(lit::fragment_state(&fs, &targets)),
        primitive: wgpu::PrimitiveState::default(),
        depth_stencil: None,
        multisample: wgpu::MultisampleState::default(),
        multiview_mask: None,
        cache: None,
    });

    // The uniforms by name, as glam values.
    let uniforms = Uniforms::from(UniformsValues {
        u_mvp: glam::Mat4::IDENTITY,
        u_model: glam::Mat4::IDENTITY,
        u_normal_matrix: glam::Mat3::IDENTITY,
        u_light_pos: LIGHTS.map(|l| glam::Vec3::from(l.0)),
        u_light_color: LIGHTS.map(|l| glam::Vec3::from(l.1)),
        u_ambient: glam::Vec3::from(AMBIENT),
        u_use_texture: true,
    });
    let uniform_buffer = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("uniforms"),
        size: Uniforms::SIZE,
        usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    });
    queue.write_buffer(&uniform_buffer, 0, bytemuck::bytes_of(&uniforms));

    // The texture and its sampler.
    let extent = wgpu::Extent3d {
        width: SIZE,
        height: SIZE,
        depth_or_array_layers: 1,
    };
    let texture = device.create_texture(&wgpu::TextureDescriptor {
        label: Some("uTex"),
        size: extent,
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format: wgpu::TextureFormat::Rgba8Unorm,
        usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
        view_formats: &[],
    });
    queue.write_texture(
        texture.as_image_copy(),
        &texels(),
        wgpu::TexelCopyBufferLayout {
            offset: 0,
            bytes_per_row: Some(4 * SIZE),
            rows_per_image: Some(SIZE),
        },
        extent,
    );
    let view = texture.create_view(&Default::default());
    let sampler = device.create_sampler(&wgpu::SamplerDescriptor {
        address_mode_u: wgpu::AddressMode::Repeat,
        address_mode_v: wgpu::AddressMode::Repeat,
        mag_filter: wgpu::FilterMode::Linear,
        min_filter: wgpu::FilterMode::Linear,
        ..Default::default()
    });
    let group = lit::bind_group(&device, &group_layout, &uniform_buffer, &view, &sampler);

    // A quad over the whole target, facing +z, its texture coordinates from the top left.
    let corner = |x: f32, y: f32| Vertex {
        a_position: [x, y, 0.0],
        a_normal: [0.0, 0.0, 1.0],
        a_uv: [(x + 1.0) / 2.0, (1.0 - y) / 2.0],
    };
    let quad = [
        corner(-1.0, -1.0),
        corner(1.0, -1.0),
        corner(1.0, 1.0),
        corner(-1.0, -1.0),
        corner(1.0, 1.0),
        corner(-1.0, 1.0),
    ];
    let vertices = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("quad"),
        size: std::mem::size_of_val(&quad) as u64,
        usage: wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    });
    queue.write_buffer(&vertices, 0, bytemuck::cast_slice(&quad));

    // Draw, copy out, print.
    let target = device.create_texture(&wgpu::TextureDescriptor {
        label: Some("frame"),
        size: wgpu::Extent3d {
            width: WIDTH,
            height: WIDTH,
            depth_or_array_layers: 1,
        },
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format,
        usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
        view_formats: &[],
    });
    let texel = format.block_copy_size(None).expect("a plain format");
    let row = (WIDTH * texel).div_ceil(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT)
        * wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
    let readback = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("readback"),
        size: u64::from(row * WIDTH),
        usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    });
    let mut encoder = device.create_command_encoder(&Default::default());
    {
        let target_view = target.create_view(&Default::default());
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("frame"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view: &target_view,
                depth_slice: None,
                resolve_target: None,
                ops: wgpu::Operations {
                    load: wgpu::LoadOp::Clear(wgpu::Color::TRANSPARENT),
                    store: wgpu::StoreOp::Store,
                },
            })],
            depth_stencil_attachment: None,
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        });
        pass.set_pipeline(&pipeline);
        pass.set_bind_group(0, &group, &[]);
        pass.set_vertex_buffer(0, vertices.slice(..));
        pass.draw(0..quad.len() as u32, 0..1);
    }
    encoder.copy_texture_to_buffer(
        target.as_image_copy(),
        wgpu::TexelCopyBufferInfo {
            buffer: &readback,
            layout: wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(row),
                rows_per_image: Some(WIDTH),
            },
        },
        target.size(),
    );
    queue.submit([encoder.finish()]);
    let slice = readback.slice(..);
    slice.map_async(wgpu::MapMode::Read, |r| r.expect("the frame maps"));
    device
        .poll(wgpu::PollType::wait_indefinitely())
        .expect("the GPU finishes");
    let bytes = slice.get_mapped_range().expect("the mapped frame");

    println!("format {format:?}");
    let t: Vec<String> = texels().iter().map(u8::to_string).collect();
    println!("texels {SIZE} {SIZE} {}", t.join(" "));
    for (p, c) in LIGHTS {
        println!(
            "light {} {} {} {} {} {}",
            p[0], p[1], p[2], c[0], c[1], c[2]
        );
    }
    println!("ambient {} {} {}", AMBIENT[0], AMBIENT[1], AMBIENT[2]);
    for y in 0..WIDTH {
        let line = &bytes[(y * row) as usize..(y * row + WIDTH * texel) as usize];
        for x in 0..WIDTH {
            let c: [f32; 3] = if format == wgpu::TextureFormat::Rgba32Float {
                let f: &[f32] = bytemuck::cast_slice(&line[16 * x as usize..16 * x as usize + 12]);
                [f[0], f[1], f[2]]
            } else {
                let b = &line[4 * x as usize..4 * x as usize + 3];
                [b[0], b[1], b[2]].map(|v| f32::from(v) / 255.0)
            };
            println!("{x} {y} {} {} {}", c[0], c[1], c[2]);
        }
    }
}
