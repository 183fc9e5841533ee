// GLSL has no uniformity rule for derivatives; this keeps its meaning.
diagnostic(off, derivative_uniformity);

struct FragmentOutput {
    @location(0) color: vec4<f32>,
}

@group(0) @binding(1) 
var shadowMap: texture_depth_2d;
@group(0) @binding(2) 
var shadowMap_sampler: sampler_comparison;
@group(0) @binding(3) 
var albedo: texture_2d<f32>;
@group(0) @binding(4) 
var albedo_sampler: sampler;
@group(0) @binding(5) 
var environment: texture_cube<f32>;
@group(0) @binding(6) 
var environment_sampler: sampler;
var<private> uv_1: vec2<f32>;
var<private> lightCoord_1: vec4<f32>;
var<private> color: vec4<f32>;

fn main_1() {
    var p: vec3<f32>;
    var lit: f32;
    var coverage: f32;
    var green: vec4<f32>;

    let _e9 = lightCoord_1;
    let _e11 = lightCoord_1;
    p = (((_e9.xyz / vec3(_e11.w)) * 0.5f) + vec3(0.5f));
    let _e21 = p;
    let _e23 = p;
    let _e25 = textureGatherCompare(shadowMap, shadowMap_sampler, _e21.xy, _e23.z);
    lit = dot(_e25, vec4(0.25f));
    let _e30 = uv_1;
    let _e32 = textureGather(3, albedo, albedo_sampler, _e30);
    coverage = dot(_e32, vec4(0.25f));
    let _e37 = uv_1;
    let _e42 = ((_e37 * 2f) - vec2(1f));
    let _e48 = textureGather(1, environment, environment_sampler, vec3<f32>(_e42.x, _e42.y, 1f));
    green = _e48;
    let _e50 = uv_1;
    let _e51 = textureSample(albedo, albedo_sampler, _e50);
    let _e53 = lit;
    let _e55 = green;
    let _e59 = ((_e51.xyz * _e53) + (_e55.xyz * 0.1f));
    let _e60 = coverage;
    color = vec4<f32>(_e59.x, _e59.y, _e59.z, _e60);
    return;
}

@fragment 
fn main(@location(0) uv: vec2<f32>, @location(1) lightCoord: vec4<f32>) -> FragmentOutput {
    uv_1 = uv;
    lightCoord_1 = lightCoord;
    main_1();
    let _e23 = color;
    return FragmentOutput(_e23);
}
