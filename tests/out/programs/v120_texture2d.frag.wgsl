// GLSL has no uniformity rule for derivatives; this keeps its meaning.
diagnostic(off, derivative_uniformity);

struct Uniforms {
    mvp: mat4x4<f32>,
    height: f32,
    lightColor: vec3<f32>,
}

struct FragmentOutput {
    @location(0) fragColor: vec4<f32>,
}

var<private> fragColor: vec4<f32>;
var<private> v_uv_1: vec2<f32>;
@group(0) @binding(1) 
var diffuseMap: texture_2d<f32>;
@group(0) @binding(2) 
var diffuseMap_sampler: sampler;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;

fn main_1() {
    var c: vec4<f32>;
    var p: vec4<f32>;

    let _e10 = v_uv_1;
    let _e11 = textureSample(diffuseMap, diffuseMap_sampler, _e10);
    c = _e11;
    let _e13 = v_uv_1;
    let _e17 = vec3<f32>(_e13.x, _e13.y, 1f);
    let _e22 = textureSample(diffuseMap, diffuseMap_sampler, (_e17.xy / vec2(_e17.z)));
    p = _e22;
    let _e24 = c;
    let _e26 = uniforms.lightColor;
    let _e27 = (_e24.xyz * _e26);
    let _e28 = c;
    let _e35 = p;
    fragColor = (vec4<f32>(_e27.x, _e27.y, _e27.z, _e28.w) + (0f * _e35));
    return;
}

@fragment 
fn main(@location(0) v_uv: vec2<f32>) -> FragmentOutput {
    v_uv_1 = v_uv;
    main_1();
    let _e17 = fragColor;
    return FragmentOutput(_e17);
}
