//! Uniform layout, level 4: the GPU reads the generated struct. The struct is written with
//! distinct values into a uniform buffer; a compute shader declaring the same uniforms (copied
//! from `glsl/layout.vert`, compiled by glint) copies every member's components into a storage
//! buffer; the test reads it back and compares. Runs on any wgpu adapter (lavapipe in CI);
//! without one the tests show as ignored, and with `CI=true` they fail.

#![allow(clippy::print_stderr)] // the test says why it skips

use shaders::layout::{Inner, Lone, Outer, Uniforms};
use shaders::mat2_structs as m2;

/// A device on Vulkan (lavapipe, or a real GPU) or GL: the harness runs these tests only where
/// one exists (they show as ignored elsewhere, and fail with `CI=true`).
fn device() -> (wgpu::Device, wgpu::Queue, wgpu::AdapterInfo) {
    let instance = wgpu::Instance::new(wgpu::InstanceDescriptor {
        backends: wgpu::Backends::VULKAN | wgpu::Backends::GL,
        ..wgpu::InstanceDescriptor::new_without_display_handle_from_env()
    });
    let adapter =
        pollster::block_on(instance.request_adapter(&wgpu::RequestAdapterOptions::default()))
            .expect("the harness found an adapter");
    let info = adapter.get_info();
    let (device, queue) =
        pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor::default()))
            .unwrap_or_else(|e| panic!("{} ({:?}) gives no device: {e}", info.name, info.backend));
    (device, queue, info)
}

/// The uniforms of `glsl/layout.vert`: its text up to `in vec4 vPosition;`.
fn declarations() -> String {
    declarations_of(include_str!("../glsl/layout.vert"), "struct Inner")
}

/// A vertex shader's structs (from `first`) and uniform declarations.
fn declarations_of(src: &str, first: &str) -> String {
    let start = src.find(first).expect("the structs");
    let end = src.find("in vec4 vPosition;").expect("the input");
    let uniforms: String = src[end..]
        .lines()
        .filter(|l| l.starts_with("uniform"))
        .map(|l| format!("{l}\n"))
        .collect();
    format!("{}{uniforms}", &src[start..end])
}

/// Every scalar component of every member, as GLSL expressions, in order.
const LEAVES: &[&str] = &[
    "a3.x",
    "a3.y",
    "a3.z",
    "afterA3",
    "b3.x",
    "b3.y",
    "b3.z",
    "c3.x",
    "c3.y",
    "c3.z",
    "w4[0]",
    "w4[1]",
    "w4[2]",
    "w4[3]",
    "uv3[0].x",
    "uv3[0].y",
    "uv3[1].x",
    "uv3[1].y",
    "uv3[2].x",
    "uv3[2].y",
    "m2[0][0]",
    "m2[0][1]",
    "m2[1][0]",
    "m2[1][1]",
    "m3[0][0]",
    "m3[0][1]",
    "m3[0][2]",
    "m3[1][0]",
    "m3[1][1]",
    "m3[1][2]",
    "m3[2][0]",
    "m3[2][1]",
    "m3[2][2]",
    "m32[0][0]",
    "m32[0][1]",
    "m32[1][0]",
    "m32[1][1]",
    "m32[2][0]",
    "m32[2][1]",
    "one.uv.x",
    "one.uv.y",
    "one.w",
    "two[0].uv.x",
    "two[0].uv.y",
    "two[0].w",
    "two[1].uv.x",
    "two[1].uv.y",
    "two[1].w",
    "(flag ? 1.0 : 0.0)",
    "float(iv2.x)",
    "float(iv2.y)",
    "float(u1)",
    "nested.p.x",
    "nested.p.y",
    "nested.p.z",
    "nested.inner.uv.x",
    "nested.inner.uv.y",
    "nested.inner.w",
    "nested.tail",
    "beforeLone",
    "lone.s",
    "afterLone",
    "lones[0].s",
    "lones[1].s",
];

fn values() -> (Uniforms, Vec<f32>) {
    let inner = |k: f32| Inner::new(glam::Vec2::new(k, k + 0.5), k + 0.25);
    let u = Uniforms::new(
        glam::Vec3::new(1.0, 2.0, 3.0),
        4.0,
        glam::Vec3::new(5.0, 5.5, 5.75),
        glam::Vec3::new(6.0, 6.5, 6.75),
        [7.0, 8.0, 9.0, 10.0],
        [
            glam::Vec2::new(11.0, 12.0),
            glam::Vec2::new(13.0, 14.0),
            glam::Vec2::new(15.0, 16.0),
        ],
        glam::Mat2::from_cols_array(&[17.0, 18.0, 19.0, 20.0]),
        glam::Mat3::from_cols_array(&[21.0, 22.0, 23.0, 24.0, 25.0, 26.0, 27.0, 28.0, 29.0]),
        [[30.0, 31.0], [32.0, 33.0], [34.0, 35.0]],
        inner(36.0),
        [inner(40.0), inner(44.0)],
        true,
        glam::IVec2::new(-1, -2),
        7,
        Outer::new(glam::Vec3::new(50.0, 50.5, 50.75), inner(51.0), 52.0),
        53.0,
        Lone::new(54.0),
        55.0,
        [Lone::new(56.0), Lone::new(57.0)],
    );
    let want = vec![
        1.0, 2.0, 3.0, 4.0, 5.0, 5.5, 5.75, 6.0, 6.5, 6.75, 7.0, 8.0, 9.0, 10.0, 11.0, 12.0, 13.0,
        14.0, 15.0, 16.0, 17.0, 18.0, 19.0, 20.0, 21.0, 22.0, 23.0, 24.0, 25.0, 26.0, 27.0, 28.0,
        29.0, 30.0, 31.0, 32.0, 33.0, 34.0, 35.0, 36.0, 36.5, 36.25, 40.0, 40.5, 40.25, 44.0, 44.5,
        44.25, 1.0, -1.0, -2.0, 7.0, 50.0, 50.5, 50.75, 51.0, 51.5, 51.25, 52.0, 53.0, 54.0, 55.0,
        56.0, 57.0,
    ];
    (u, want)
}

fn the_gpu_reads_every_member_where_the_struct_wrote_it() {
    let (device, queue, info) = device();
    eprintln!(
        "adapter: {} ({:?}, driver {} {})",
        info.name, info.backend, info.driver, info.driver_info
    );
    let (u, want) = values();
    assert_eq!(LEAVES.len(), want.len());
    let got = read_back(
        &device,
        &queue,
        &declarations(),
        "",
        LEAVES,
        bytemuck::bytes_of(&u),
    );
    for (k, (g, w)) in got.iter().zip(&want).enumerate() {
        assert_eq!(g, w, "{} read {g}, the struct wrote {w}", LEAVES[k]);
    }
}

/// Compiles with glint a compute shader of `declarations`, then `statements`, then a copy of
/// each of `leaves` into a storage buffer; runs it once on `uniforms` and reads the buffer back.
fn read_back(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    declarations: &str,
    statements: &str,
    leaves: &[&str],
    uniforms: &[u8],
) -> Vec<f32> {
    let options = glint_core::Options::default();
    read_back_with(
        &options,
        device,
        queue,
        declarations,
        statements,
        leaves,
        uniforms,
    )
}

/// [`read_back`], compiled with `options`.
fn read_back_with(
    options: &glint_core::Options,
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    declarations: &str,
    statements: &str,
    leaves: &[&str],
    uniforms: &[u8],
) -> Vec<f32> {
    let mut glsl = format!("#version 430\nlayout(local_size_x = 1) in;\n{declarations}");
    glsl.push_str("layout(std430, binding = 1) buffer Out { float data[]; };\nvoid main() {\n");
    glsl.push_str(statements);
    for (k, leaf) in leaves.iter().enumerate() {
        glsl.push_str(&format!("    data[{k}] = {leaf};\n"));
    }
    glsl.push_str("}\n");
    let mut files = glint_core::Files::new();
    let input = files.add_stage("roundtrip.comp", glsl, glint_core::Stage::Compute);
    let compiled = glint_core::compile_program(&files, &[input], options).unwrap_or_else(|d| {
        panic!(
            "{}",
            glint_core::render(&files, &d, glint_core::MessageFormat::Human, false)
        )
    });
    assert_eq!(compiled.program.uniform_binding, Some(0));
    let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some("roundtrip"),
        source: wgpu::ShaderSource::Wgsl(
            compiled.stages[0]
                .wgsl
                .clone()
                .expect("the default targets hold WGSL")
                .into(),
        ),
    });
    let pipeline = device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
        label: Some("roundtrip"),
        layout: None,
        module: &module,
        entry_point: Some("main"),
        compilation_options: Default::default(),
        cache: None,
    });
    let uniform = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("uniforms"),
        size: uniforms.len() as u64,
        usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    });
    queue.write_buffer(&uniform, 0, uniforms);
    let out_size = (leaves.len() * 4) as u64;
    let storage = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("out"),
        size: out_size,
        usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_SRC,
        mapped_at_creation: false,
    });
    let readback = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("readback"),
        size: out_size,
        usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    });
    let bind = device.create_bind_group(&wgpu::BindGroupDescriptor {
        label: None,
        layout: &pipeline.get_bind_group_layout(0),
        entries: &[
            wgpu::BindGroupEntry {
                binding: 0,
                resource: uniform.as_entire_binding(),
            },
            wgpu::BindGroupEntry {
                binding: 1,
                resource: storage.as_entire_binding(),
            },
        ],
    });
    let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor::default());
    {
        let mut pass = encoder.begin_compute_pass(&wgpu::ComputePassDescriptor::default());
        pass.set_pipeline(&pipeline);
        pass.set_bind_group(0, &bind, &[]);
        pass.dispatch_workgroups(1, 1, 1);
    }
    encoder.copy_buffer_to_buffer(&storage, 0, &readback, 0, out_size);
    queue.submit([encoder.finish()]);
    let slice = readback.slice(..);
    slice.map_async(wgpu::MapMode::Read, |r| r.expect("maps"));
    device
        .poll(wgpu::PollType::wait_indefinitely())
        .expect("the GPU finishes");
    let view = slice.get_mapped_range().expect("mapped");
    bytemuck::cast_slice(&view).to_vec()
}

/// The matCx2 struct members of `glsl/mat2_structs.vert`, which glint declares matCx3: read
/// from the uniforms, and through local copies written whole, by column and by component,
/// built by a constructor and returned by a function.
const MAT2_STATEMENTS: &str = "
    Frame2 l = frames[0];
    l.rot[1] = vec2(300.0, 301.0);
    l.rot[0][1] += 1.0;
    l.pair[1] = l.rot;
    l.pair[0][1].x = 7.0;
    l.skew = l.skew * 2.0;
    l.t *= 0.5;
    Pair2 c = Pair2(pair.a * loose, pair.s + 1.0, pair.b);
    Frame2 l2 = frames[1], l3 = frames[0];
";

const MAT2_MOVED: &str = "
Frame2 moved(Frame2 f, vec2 by)
{
    f.t += by;
    f.rot[1] = f.rot[1] + by;
    return f;
}
";

/// Each leaf and its value, worked out by hand from [`mat2_values`] (GLSL's m[column][row]).
const MAT2_LEAVES: &[(&str, f32)] = &[
    ("frames[0].rot[0][0]", 1.0),
    ("frames[0].rot[0][1]", 2.0),
    ("frames[0].rot[1][0]", 3.0),
    ("frames[0].rot[1][1]", 4.0),
    ("frames[0].rot[1].y", 4.0),
    ("frames[1].t.y", 106.0),
    ("frames[1].skew[2][1]", 112.0),
    ("frames[1].pair[1][0][1]", 118.0),
    ("(frames[1].rot * vec2(1.0, 2.0)).x", 307.0),
    ("(frames[0].skew * vec3(1.0)).y", 30.0),
    ("pair.a[1][0]", 203.0),
    ("pair.s", 205.0),
    ("pair.b[3][1]", 213.0),
    ("(pair.b * vec4(1.0, 0.0, 0.0, 1.0)).x", 418.0),
    ("loose[1][1]", 2.0),
    ("l.rot[0][0]", 1.0),
    ("l.rot[0][1]", 3.0),
    ("l.rot[1][0]", 300.0),
    ("l.rot[1][1]", 301.0),
    ("l.pair[1][0][1]", 3.0),
    ("l.pair[1][1][1]", 301.0),
    ("l.pair[0][1][0]", 7.0),
    ("l.pair[0][1][1]", 16.0),
    ("l.skew[2][0]", 22.0),
    ("l.t.x", 2.5),
    ("c.a[0][0]", 151.25),
    ("c.a[1][1]", 206.0),
    ("(c.a * vec2(0.0, 1.0)).y", 206.0),
    ("c.s", 206.0),
    ("c.b[2][0]", 210.0),
    ("l2.rot[1][0]", 103.0),
    ("(l3.rot * vec2(1.0, 0.0)).y", 2.0),
    ("moved(frames[1], vec2(1.0, 2.0)).rot[1][1]", 106.0),
    ("moved(frames[1], vec2(1.0, 2.0)).t.x", 106.0),
];

fn mat2_values() -> m2::Uniforms {
    let frame = |b: f32| {
        let m =
            |k: f32| glam::Mat2::from_cols_array(&[b + k, b + k + 1.0, b + k + 2.0, b + k + 3.0]);
        m2::Frame2::new(
            m(1.0),
            glam::Vec2::new(b + 5.0, b + 6.0),
            [
                [b + 7.0, b + 8.0],
                [b + 9.0, b + 10.0],
                [b + 11.0, b + 12.0],
            ],
            [m(13.0), m(17.0)],
        )
    };
    m2::Uniforms::new(
        [frame(0.0), frame(100.0)],
        m2::Pair2::new(
            glam::Mat2::from_cols_array(&[201.0, 202.0, 203.0, 204.0]),
            205.0,
            [
                [206.0, 207.0],
                [208.0, 209.0],
                [210.0, 211.0],
                [212.0, 213.0],
            ],
        ),
        glam::Mat2::from_cols_array(&[0.5, 0.25, -1.0, 2.0]),
    )
}

fn matcx2_struct_members_read_and_write_as_the_user_wrote_them() {
    let (device, queue, _) = device();
    let declarations = format!(
        "{}{MAT2_MOVED}",
        declarations_of(include_str!("../glsl/mat2_structs.vert"), "struct Frame2")
    );
    let leaves: Vec<&str> = MAT2_LEAVES.iter().map(|l| l.0).collect();
    let u = mat2_values();
    let got = read_back(
        &device,
        &queue,
        &declarations,
        MAT2_STATEMENTS,
        &leaves,
        bytemuck::bytes_of(&u),
    );
    for ((leaf, want), g) in MAT2_LEAVES.iter().zip(&got) {
        assert_eq!(g, want, "{leaf}");
    }
}

/// The built-ins glint defines itself (`isnan`, `isinf`, `outerProduct`, `matrixCompMult`;
/// naga has no WGSL for them) compute what GLSL defines, checked against Rust's f32 and glam.
fn polyfilled_builtins_compute_what_glsl_defines() {
    let (device, queue, _) = device();
    let declarations = "uniform vec4 a;\nuniform vec4 b;\nuniform vec3 c;\n";
    let statements = "    mat4 m = outerProduct(a, b);\n    mat3x4 o = outerProduct(a, c);\n    mat4 k = matrixCompMult(m, mat4(b, b, b, b));\n    bvec4 n = isnan(a);\n    bvec4 f = isinf(a);\n";
    let mut leaves: Vec<String> = Vec::new();
    for i in 0..4 {
        leaves.push(format!("n[{i}] ? 1.0 : 0.0"));
        leaves.push(format!("f[{i}] ? 1.0 : 0.0"));
    }
    leaves.push("isnan(a.x) ? 1.0 : 0.0".into());
    leaves.push("isinf(a.y) ? 1.0 : 0.0".into());
    // Finite products only (NaN and infinity in a, b are read through isnan and isinf).
    for col in 0..4 {
        for row in 2..4 {
            leaves.push(format!("m[{col}][{row}]"));
            leaves.push(format!("k[{col}][{row}]"));
        }
    }
    for col in 0..3 {
        for row in 2..4 {
            leaves.push(format!("o[{col}][{row}]"));
        }
    }
    let a = [f32::NAN, f32::INFINITY, 1.5, -2.0];
    let b = [0.5, -3.0, 2.0, 4.0];
    let c: [f32; 3] = [1.0, 2.0, -0.25];
    let mut bytes = Vec::new();
    for v in a.iter().chain(&b) {
        bytes.extend_from_slice(&v.to_le_bytes());
    }
    for v in c.iter().chain(&[0.0f32]) {
        bytes.extend_from_slice(&v.to_le_bytes());
    }
    let leaf_refs: Vec<&str> = leaves.iter().map(String::as_str).collect();
    let got = read_back(
        &device,
        &queue,
        declarations,
        statements,
        &leaf_refs,
        &bytes,
    );
    let mut want: Vec<f32> = Vec::new();
    for x in a {
        want.push(if x.is_nan() { 1.0 } else { 0.0 });
        want.push(if x.is_infinite() { 1.0 } else { 0.0 });
    }
    want.extend([1.0, 1.0]);
    // outerProduct(a, b): column j is a * b[j]; matrixCompMult multiplies element by element.
    let (ga, gb) = (glam::Vec4::from_array(a), glam::Vec4::from_array(b));
    let outer = glam::Mat4::from_cols(ga * gb.x, ga * gb.y, ga * gb.z, ga * gb.w);
    for col in 0..4 {
        for (row, b_row) in b.iter().enumerate().skip(2) {
            let m = outer.col(col)[row];
            want.push(m);
            // mat4(b, b, b, b): every column is b, so element [col][row] is b[row].
            want.push(m * b_row);
        }
    }
    for cj in c {
        for a_row in &a[2..4] {
            want.push(a_row * cj);
        }
    }
    assert_eq!(got, want, "{leaves:?}");
}

/// glint's `inverse()` (written for the MSL and HLSL targets, whose naga writers have none)
/// computes what naga's built-in and glam compute, for mat2, mat3 and mat4.
fn polyfilled_inverse_matches_the_builtin() {
    let (device, queue, _) = device();
    let declarations = "uniform vec4 c0;\nuniform vec4 c1;\nuniform vec4 c2;\nuniform vec4 c3;\n";
    let statements = "    mat4 i4 = inverse(mat4(c0, c1, c2, c3));\n    mat3 i3 = inverse(mat3(c0.xyz, c1.xyz, c2.xyz));\n    mat2 i2 = inverse(mat2(c0.xy, c1.xy));\n";
    let mut leaves = Vec::new();
    for (m, n) in [("i4", 4), ("i3", 3), ("i2", 2)] {
        for col in 0..n {
            for row in 0..n {
                leaves.push(format!("{m}[{col}][{row}]"));
            }
        }
    }
    let cols = [
        [2.0f32, 0.5, -1.0, 0.25],
        [0.0, 3.0, 1.0, -0.5],
        [1.0, -2.0, 4.0, 1.5],
        [0.5, 1.0, -0.75, 2.0],
    ];
    let bytes: Vec<u8> = cols
        .iter()
        .flatten()
        .flat_map(|v| v.to_le_bytes())
        .collect();
    let leaf_refs: Vec<&str> = leaves.iter().map(String::as_str).collect();
    let polyfilled = glint_core::Options {
        lower: glint_core::LowerOptions {
            polyfill_inverse: true,
            ..Default::default()
        },
        ..Default::default()
    };
    let ours = read_back_with(
        &polyfilled,
        &device,
        &queue,
        declarations,
        statements,
        &leaf_refs,
        &bytes,
    );
    let builtin = read_back(
        &device,
        &queue,
        declarations,
        statements,
        &leaf_refs,
        &bytes,
    );
    let c = cols.map(glam::Vec4::from_array);
    let mut want = Vec::new();
    want.extend(
        glam::Mat4::from_cols(c[0], c[1], c[2], c[3])
            .inverse()
            .to_cols_array(),
    );
    want.extend(
        glam::Mat3::from_cols(c[0].truncate(), c[1].truncate(), c[2].truncate())
            .inverse()
            .to_cols_array(),
    );
    want.extend(
        glam::Mat2::from_cols(c[0].truncate().truncate(), c[1].truncate().truncate())
            .inverse()
            .to_cols_array(),
    );
    for (k, leaf) in leaves.iter().enumerate() {
        for (what, got) in [("glint's", ours[k]), ("naga's", builtin[k])] {
            assert!(
                (got - want[k]).abs() <= 1e-5 * want[k].abs().max(1.0),
                "{what} {leaf} = {got}, glam {}",
                want[k]
            );
        }
    }
}

/// A textured program drawn from the generated items alone: binding constants, the bind
/// group layout, pipeline layout and bind group, the vertex and fragment states, the vertex
/// struct and the named initializer; no binding number, layout entry or entry point written
/// here. A 2x2 texture (nearest) covers the 4x4 frame: each quadrant is its texel times the
/// tint.
fn a_textured_program_draws_from_the_generated_items_alone() {
    use shaders::textured;
    let (device, queue, _) = device();
    let texels: [[u8; 4]; 4] = [
        [255, 0, 0, 255],
        [0, 255, 0, 255],
        [0, 0, 255, 255],
        [255, 255, 255, 255],
    ];
    let size = wgpu::Extent3d {
        width: 2,
        height: 2,
        depth_or_array_layers: 1,
    };
    let texture = device.create_texture(&wgpu::TextureDescriptor {
        label: None,
        size,
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format: wgpu::TextureFormat::Rgba8Unorm,
        usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
        view_formats: &[],
    });
    queue.write_texture(
        texture.as_image_copy(),
        bytemuck::cast_slice(&texels),
        wgpu::TexelCopyBufferLayout {
            offset: 0,
            bytes_per_row: Some(8),
            rows_per_image: Some(2),
        },
        size,
    );
    let view = texture.create_view(&Default::default());
    let sampler = device.create_sampler(&wgpu::SamplerDescriptor::default());
    let uniforms = textured::Uniforms::from(textured::UniformsValues {
        u_scale: glam::Vec2::ONE,
        u_tint: glam::Vec4::new(1.0, 0.5, 1.0, 1.0),
    });
    let buffer = device.create_buffer(&wgpu::BufferDescriptor {
        label: None,
        size: textured::Uniforms::SIZE,
        usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    });
    queue.write_buffer(&buffer, 0, bytemuck::bytes_of(&uniforms));
    let layout = textured::bind_group_layout(&device);
    let bind = textured::bind_group(&device, &layout, &buffer, &view, &sampler);
    assert_eq!(
        textured::U_TEX_TEXTURE_BINDING + 1,
        textured::U_TEX_SAMPLER_BINDING
    );
    let (vs, fs) = (
        textured::vertex_module(&device),
        textured::fragment_module(&device),
    );
    let format = wgpu::TextureFormat::Rgba8Unorm;
    let targets = [Some(wgpu::ColorTargetState::from(format))];
    let pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: None,
        layout: Some(&textured::pipeline_layout(&device, &layout)),
        vertex: textured::vertex_state(&vs),
        fragment: Some(textured::fragment_state(&fs, &targets)),
        primitive: wgpu::PrimitiveState::default(),
        depth_stencil: None,
        multisample: wgpu::MultisampleState::default(),
        multiview_mask: None,
        cache: None,
    });
    // A quad over the frame; the texture's first row at the top.
    let v = |x: f32, y: f32, u: f32, t: f32| textured::Vertex {
        a_position: [x, y],
        a_uv: [u, t],
    };
    let quad = [
        v(-1.0, 1.0, 0.0, 0.0),
        v(-1.0, -1.0, 0.0, 1.0),
        v(1.0, -1.0, 1.0, 1.0),
        v(-1.0, 1.0, 0.0, 0.0),
        v(1.0, -1.0, 1.0, 1.0),
        v(1.0, 1.0, 1.0, 0.0),
    ];
    let vertices = device.create_buffer(&wgpu::BufferDescriptor {
        label: None,
        size: std::mem::size_of_val(&quad) as u64,
        usage: wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    });
    queue.write_buffer(&vertices, 0, bytemuck::cast_slice(&quad));
    let target = device.create_texture(&wgpu::TextureDescriptor {
        label: None,
        size: wgpu::Extent3d {
            width: 4,
            height: 4,
            depth_or_array_layers: 1,
        },
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format,
        usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
        view_formats: &[],
    });
    let readback = device.create_buffer(&wgpu::BufferDescriptor {
        label: None,
        size: 256 * 4,
        usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    });
    let mut encoder = device.create_command_encoder(&Default::default());
    {
        let target_view = target.create_view(&Default::default());
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: None,
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view: &target_view,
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
        pass.set_bind_group(0, &bind, &[]);
        pass.set_vertex_buffer(0, vertices.slice(..));
        pass.draw(0..6, 0..1);
    }
    encoder.copy_texture_to_buffer(
        target.as_image_copy(),
        wgpu::TexelCopyBufferInfo {
            buffer: &readback,
            layout: wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(256),
                rows_per_image: Some(4),
            },
        },
        wgpu::Extent3d {
            width: 4,
            height: 4,
            depth_or_array_layers: 1,
        },
    );
    queue.submit([encoder.finish()]);
    let slice = readback.slice(..);
    slice.map_async(wgpu::MapMode::Read, |r| r.expect("maps"));
    device
        .poll(wgpu::PollType::wait_indefinitely())
        .expect("polls");
    let data = slice.get_mapped_range().expect("mapped").to_vec();
    for y in 0..4usize {
        for x in 0..4usize {
            let texel = texels[(y / 2) * 2 + x / 2];
            let want = [
                texel[0],
                (f32::from(texel[1]) * 0.5).round() as u8,
                texel[2],
                255,
            ];
            let at = y * 256 + x * 4;
            let got = &data[at..at + 4];
            assert!(
                got.iter().zip(want).all(|(g, w)| g.abs_diff(w) <= 1),
                "pixel ({x}, {y}): {got:?}, want {want:?}"
            );
        }
    }
}

glint_testkit::harness! {
    #[needs(glint_testkit::GPU)] a_textured_program_draws_from_the_generated_items_alone,
    #[needs(glint_testkit::GPU)] polyfilled_builtins_compute_what_glsl_defines,
    #[needs(glint_testkit::GPU)] polyfilled_inverse_matches_the_builtin,
    #[needs(glint_testkit::GPU)] the_gpu_reads_every_member_where_the_struct_wrote_it,
    #[needs(glint_testkit::GPU)] matcx2_struct_members_read_and_write_as_the_user_wrote_them,
}
