//! The runtime binds textures: the shader crate's textured program (`#version 120`,
//! `uniform sampler2D uTex`, `texture2D`) drawn through `Pipeline::bind_with` with a texture
//! made from texels, the same texture read from a PNG file, and an sRGB texture, each frame
//! checked texel by texel; a binding with the wrong number of textures is refused; a program
//! of several uniform blocks gets each its buffer (`Pipeline::bind_blocks`).

mod support;

use glint_runtime::{program, Error, Mesh, Pipeline, Texture, TextureOptions};
use shaders::textured;

/// The 2x2 texture: red, green / blue, white (first row at the top).
const TEXELS: [u8; 16] = [
    255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255,
];

/// Draws a quad over a 4x4 frame sampling `texture` at nearest, tinted by `tint`: the frame's
/// pixels as bytes.
fn draw(gpu: &glint_runtime::Gpu, texture: &Texture, tint: glam::Vec4) -> Vec<[u8; 4]> {
    let pipeline = Pipeline::new(
        gpu,
        &program!(shaders::textured, Uniforms),
        support::PIXELS_FORMAT,
    )
    .expect("pipeline");
    let uniforms = textured::Uniforms::new(glam::Vec2::ONE, tint);
    let binding = pipeline
        .bind_with(gpu, &uniforms, &[texture])
        .expect("binding");
    let quad = support::QUAD_CORNERS.map(|[x, y, u, t]| textured::Vertex {
        a_position: [x, y],
        a_uv: [u, t],
    });
    let mesh = Mesh::new(gpu, &quad, &support::QUAD_INDICES);
    support::pixels(gpu, (&pipeline, &mesh, &binding), 4, 4)
}

/// Each quadrant of the 4x4 frame is its texel times the tint.
fn expect_quadrants(frame: &[[u8; 4]], texel: impl Fn(usize) -> [u8; 4]) {
    for y in 0..4 {
        for x in 0..4 {
            let want = texel((y / 2) * 2 + x / 2);
            assert_eq!(frame[y * 4 + x], want, "pixel ({x}, {y}): {frame:?}");
        }
    }
}

fn texels_from_memory_and_from_a_png_draw_the_same() {
    let gpu = support::gpu();
    let data = TextureOptions {
        srgb: false,
        nearest: true,
    };
    let tint = glam::Vec4::new(1.0, 0.5, 1.0, 1.0);
    let tinted = |i: usize| {
        let t = &TEXELS[i * 4..i * 4 + 4];
        [t[0], (f32::from(t[1]) * 0.5).round() as u8, t[2], t[3]]
    };
    let a = draw(&gpu, &Texture::from_rgba8(&gpu, 2, 2, &TEXELS, data), tint);
    expect_quadrants(&a, tinted);
    let png = std::env::temp_dir().join(format!("glint-texture-{}.png", std::process::id()));
    image::RgbaImage::from_raw(2, 2, TEXELS.to_vec())
        .expect("an image")
        .save(&png)
        .expect("write the PNG");
    let loaded = Texture::load(&gpu, &png, data).expect("load the PNG");
    let _ = std::fs::remove_file(&png);
    assert_eq!(draw(&gpu, &loaded, tint), a);
    let missing = Texture::load(&gpu, std::path::Path::new("/nonexistent.png"), data);
    assert!(matches!(missing, Err(Error::Image(..))));
}

/// An sRGB texture is decoded to linear when sampled: texel 188 is 0.5 (to a byte), which a
/// linear target stores as 128.
fn srgb_textures_are_decoded() {
    let gpu = support::gpu();
    let texels: Vec<u8> = (0..4).flat_map(|_| [188, 188, 188, 255]).collect();
    let t = Texture::from_rgba8(
        &gpu,
        2,
        2,
        &texels,
        TextureOptions {
            srgb: true,
            nearest: true,
        },
    );
    let frame = draw(&gpu, &t, glam::Vec4::ONE);
    for p in &frame {
        // sRGB 188/255 = 0.5029 in linear light: 128.2 of 255.
        assert_eq!(*p, [128, 128, 128, 255], "{frame:?}");
    }
}

fn a_binding_needs_every_texture() {
    let gpu = support::gpu();
    let pipeline = Pipeline::new(
        &gpu,
        &program!(shaders::textured, Uniforms),
        wgpu::TextureFormat::Rgba8Unorm,
    )
    .expect("pipeline");
    let uniforms = textured::Uniforms::new(glam::Vec2::ONE, glam::Vec4::ONE);
    let e = pipeline
        .bind_with(&gpu, &uniforms, &[])
        .expect_err("no texture given");
    assert_eq!(
        e.to_string(),
        "the resources do not fit the program: it declares 1 texture(s), 0 given"
    );
}

/// A program with loose uniforms and two uniform blocks (`Transform` in the vertex stage,
/// `Material` with an instance name in the fragment stage) and a texture: each block gets its
/// buffer from the generated struct at its generated binding; the quad, scaled to the left
/// half and moved by the block's offset, shows each texel times the material; an update of one
/// block reaches the next frame; a block left out is refused.
fn every_uniform_block_is_bound() {
    use shaders::blocks;
    let gpu = support::gpu();
    let pipeline = Pipeline::new(
        &gpu,
        &program!(shaders::blocks, Uniforms),
        support::PIXELS_FORMAT,
    )
    .expect("pipeline");
    let texture = Texture::from_rgba8(
        &gpu,
        2,
        2,
        &TEXELS,
        TextureOptions {
            srgb: false,
            nearest: true,
        },
    );
    let uniforms = blocks::Uniforms::from(blocks::UniformsValues {
        u_scale: glam::Vec2::new(0.5, 1.0),
    });
    let transform = blocks::Transform::from(blocks::TransformValues {
        offset: glam::Vec2::new(-0.5, 0.0),
    });
    let material = |gain: f32| {
        blocks::Material::from(blocks::MaterialValues {
            tint: glam::Vec4::new(1.0, 0.5, 1.0, 1.0),
            gain,
        })
    };
    let m = material(1.0);
    let binding = pipeline
        .bind_blocks(
            &gpu,
            &[
                (blocks::Uniforms::BINDING, bytemuck::bytes_of(&uniforms)),
                (blocks::Material::BINDING, bytemuck::bytes_of(&m)),
                (blocks::Transform::BINDING, bytemuck::bytes_of(&transform)),
            ],
            &[&texture],
        )
        .expect("binding");
    let quad = support::QUAD_CORNERS.map(|[x, y, u, t]| blocks::Vertex {
        a_position: [x, y],
        a_uv: [u, t],
    });
    let mesh = Mesh::new(&gpu, &quad, &support::QUAD_INDICES);
    let frame =
        |binding: &glint_runtime::Binding| support::pixels(&gpu, (&pipeline, &mesh, binding), 8, 4);
    let check = |pixels: &[[u8; 4]], gain: f32| {
        for y in 0..4 {
            for x in 0..8 {
                let got = pixels[y * 8 + x];
                if x >= 4 {
                    assert_eq!(got, [0; 4], "pixel ({x}, {y}) is right of the moved quad");
                    continue;
                }
                let t = &TEXELS[((y / 2) * 2 + x / 2) * 4..][..4];
                let want = [t[0], (f32::from(t[1]) * 0.5).round() as u8, t[2], t[3]]
                    .map(|c| (f32::from(c) * gain).round().min(255.0) as u8);
                assert_eq!(got, want, "pixel ({x}, {y}) at gain {gain}");
            }
        }
    };
    check(&frame(&binding), 1.0);
    binding
        .update_block(
            &gpu,
            blocks::Material::BINDING,
            bytemuck::bytes_of(&material(0.5)),
        )
        .expect("the material block is there");
    check(&frame(&binding), 0.5);
    let e = pipeline
        .bind_blocks(
            &gpu,
            &[(blocks::Uniforms::BINDING, bytemuck::bytes_of(&uniforms))],
            &[&texture],
        )
        .expect_err("two blocks left out");
    assert!(e.to_string().contains("has no bytes given"), "{e}");
}

glint_testkit::harness! {
    #[needs(glint_testkit::GPU)] every_uniform_block_is_bound,
    #[needs(glint_testkit::GPU)] texels_from_memory_and_from_a_png_draw_the_same,
    #[needs(glint_testkit::GPU)] srgb_textures_are_decoded,
    #[needs(glint_testkit::GPU)] a_binding_needs_every_texture,
}
