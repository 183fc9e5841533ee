//! What glint lowers for WGSL, drawn on the GPU and checked pixel by pixel: the shader crate's
//! `texture_forms` program (`glsl/texture_forms.frag`) samples element `uPick` of a sampler
//! array with a non-constant index (glint writes one texture call per element and the index
//! chooses) and a rectangle texture in texel coordinates (glint divides them by its size).
//! Each element is a 1x1 texture of its own colour; the rectangle texture is 4x1, one colour a
//! texel; the frame is 4x4, nearest sampling.

mod support;

use glint_runtime::{program, Mesh, Pipeline, Texture, TextureOptions};
use shaders::texture_forms;

const LAYERS: [[u8; 4]; 3] = [[255, 0, 0, 255], [0, 255, 0, 255], [0, 0, 255, 255]];
const RECT: [u8; 16] = [
    10, 20, 30, 255, 60, 70, 80, 255, 110, 120, 130, 255, 160, 170, 180, 255,
];

fn draw(gpu: &glint_runtime::Gpu, pick: i32) -> Vec<[u8; 4]> {
    let pipeline = Pipeline::new(
        gpu,
        &program!(shaders::texture_forms, Uniforms),
        support::PIXELS_FORMAT,
    )
    .expect("pipeline");
    let options = TextureOptions {
        srgb: false,
        nearest: true,
    };
    let layers: Vec<Texture> = LAYERS
        .iter()
        .map(|c| Texture::from_rgba8(gpu, 1, 1, c, options))
        .collect();
    let rect = Texture::from_rgba8(gpu, 4, 1, &RECT, options);
    let uniforms = texture_forms::Uniforms::new(pick);
    // In binding order: uLayers[0], uLayers[1], uLayers[2], uRect.
    let binding = pipeline
        .bind_with(gpu, &uniforms, &[&layers[0], &layers[1], &layers[2], &rect])
        .expect("binding");
    let quad = support::QUAD_CORNERS.map(|[x, y, u, t]| texture_forms::Vertex {
        a_position: [x, y],
        a_uv: [u, t],
    });
    let mesh = Mesh::new(gpu, &quad, &support::QUAD_INDICES);
    support::pixels(gpu, (&pipeline, &mesh, &binding), 4, 4)
}

fn a_dynamic_index_picks_its_element_and_rect_coordinates_are_texels() {
    let gpu = support::gpu();
    for pick in 0..3 {
        let frame = draw(&gpu, pick);
        for y in 0..4 {
            for x in 0..4 {
                let want = if y < 2 {
                    LAYERS[pick as usize]
                } else {
                    let t = &RECT[x * 4..x * 4 + 4];
                    [t[0], t[1], t[2], t[3]]
                };
                assert_eq!(
                    frame[y * 4 + x],
                    want,
                    "uPick = {pick}, pixel ({x}, {y}): {frame:?}"
                );
            }
        }
    }
}

glint_testkit::harness! {
    #[needs(glint_testkit::GPU)] a_dynamic_index_picks_its_element_and_rect_coordinates_are_texels,
}
