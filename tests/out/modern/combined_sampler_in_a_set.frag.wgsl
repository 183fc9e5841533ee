// GLSL has no uniformity rule for derivatives; this keeps its meaning.
diagnostic(off, derivative_uniformity);

struct Frame {
    tint: vec4<f32>,
}

struct FragmentOutput {
    @location(0) color: vec4<f32>,
}

@group(1) @binding(0) 
var albedo: texture_2d<f32>;
@group(1) @binding(1) 
var albedo_sampler: sampler;
@group(0) @binding(0) 
var<uniform> frame: Frame;
var<private> uv_1: vec2<f32>;
var<private> color: vec4<f32>;

fn main_1() {
    let _e7 = uv_1;
    let _e8 = textureSample(albedo, albedo_sampler, _e7);
    let _e9 = frame;
    color = (_e8 * _e9.tint);
    return;
}

@fragment 
fn main(@location(0) uv: vec2<f32>) -> FragmentOutput {
    uv_1 = uv;
    main_1();
    let _e14 = color;
    return FragmentOutput(_e14);
}
