// GLSL has no uniformity rule for derivatives; this keeps its meaning.
diagnostic(off, derivative_uniformity);

struct FragmentOutput {
    @location(0) fragColor: vec4<f32>,
}

var<private> fragColor: vec4<f32>;
var<private> uv_1: vec2<f32>;
@group(0) @binding(2) 
var env: texture_cube<f32>;
@group(0) @binding(3) 
var env_sampler: sampler;
@group(0) @binding(0) 
var displacement: texture_2d<f32>;
@group(0) @binding(1) 
var displacement_sampler: sampler;

fn main_1() {
    let _e6 = uv_1;
    let _e11 = textureSample(env, env_sampler, vec3<f32>(_e6.x, _e6.y, 1f));
    let _e12 = uv_1;
    let _e13 = textureSample(displacement, displacement_sampler, _e12);
    fragColor = (_e11 + _e13);
    return;
}

@fragment 
fn main(@location(0) uv: vec2<f32>) -> FragmentOutput {
    uv_1 = uv;
    main_1();
    let _e15 = fragColor;
    return FragmentOutput(_e15);
}
