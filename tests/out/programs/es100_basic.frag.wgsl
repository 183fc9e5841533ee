// GLSL has no uniformity rule for derivatives; this keeps its meaning.
diagnostic(off, derivative_uniformity);

struct Uniforms {
    u_matrix: mat4x4<f32>,
    u_color: vec4<f32>,
}

struct FragmentOutput {
    @location(0) fragColor: vec4<f32>,
}

var<private> fragColor: vec4<f32>;
var<private> v_texcoord_1: vec2<f32>;
@group(0) @binding(1) 
var u_texture: texture_2d<f32>;
@group(0) @binding(2) 
var u_texture_sampler: sampler;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;

fn main_1() {
    let _e8 = v_texcoord_1;
    let _e9 = textureSample(u_texture, u_texture_sampler, _e8);
    let _e10 = uniforms.u_color;
    fragColor = (_e9 * _e10);
    return;
}

@fragment 
fn main(@location(0) v_texcoord: vec2<f32>) -> FragmentOutput {
    v_texcoord_1 = v_texcoord;
    main_1();
    let _e15 = fragColor;
    return FragmentOutput(_e15);
}
