// GLSL has no uniformity rule for derivatives; this keeps its meaning.
diagnostic(off, derivative_uniformity);

struct Material {
    tint: vec4<f32>,
}

struct FragmentOutput {
    @location(0) color: vec4<f32>,
}

@group(0) @binding(0) 
var albedo: texture_2d<f32>;
@group(0) @binding(1) 
var linearSampler: sampler;
@group(0) @binding(2) 
var shadowMap: texture_depth_2d;
@group(0) @binding(3) 
var shadowSampler: sampler_comparison;
@group(1) @binding(0) 
var<uniform> material: Material;
var<private> uv_1: vec2<f32>;
var<private> shadowCoord_1: vec3<f32>;
var<private> color: vec4<f32>;

fn main_1() {
    var lit: f32;

    let _e10 = shadowCoord_1;
    let _e13 = textureSampleCompare(shadowMap, shadowSampler, _e10.xy, _e10.z);
    lit = _e13;
    let _e15 = uv_1;
    let _e16 = textureSample(albedo, linearSampler, _e15);
    let _e17 = material;
    let _e20 = lit;
    color = ((_e16 * _e17.tint) * _e20);
    return;
}

@fragment 
fn main(@location(0) uv: vec2<f32>, @location(1) shadowCoord: vec3<f32>) -> FragmentOutput {
    uv_1 = uv;
    shadowCoord_1 = shadowCoord;
    main_1();
    let _e22 = color;
    return FragmentOutput(_e22);
}
