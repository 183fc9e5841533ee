// GLSL has no uniformity rule for derivatives; this keeps its meaning.
diagnostic(off, derivative_uniformity);

struct Frame {
    viewProjection: mat4x4<f32>,
    lightDirection: vec4<f32>,
}

struct Material {
    tint: vec4<f32>,
    roughness: f32,
}

struct FragmentOutput {
    @location(0) color: vec4<f32>,
}

@group(0) @binding(0) 
var<uniform> frame: Frame;
@group(1) @binding(0) 
var albedo: texture_2d<f32>;
@group(1) @binding(1) 
var albedoSampler: sampler;
@group(1) @binding(2) 
var<uniform> material: Material;
var<private> vNormal_1: vec3<f32>;
var<private> vUv_1: vec2<f32>;
var<private> color: vec4<f32>;

fn main_1() {
    var light: f32;
    var base: vec4<f32>;

    let _e15 = vNormal_1;
    let _e17 = frame;
    light = max(dot(normalize(_e15), -(_e17.lightDirection.xyz)), 0f);
    let _e25 = vUv_1;
    let _e26 = textureSample(albedo, albedoSampler, _e25);
    let _e27 = material;
    base = (_e26 * _e27.tint);
    let _e31 = base;
    let _e33 = light;
    let _e37 = material;
    let _e41 = ((_e31.xyz * _e33) * (1f - (0.5f * _e37.roughness)));
    let _e42 = base;
    color = vec4<f32>(_e41.x, _e41.y, _e41.z, _e42.w);
    return;
}

@fragment 
fn main(@location(0) vNormal: vec3<f32>, @location(1) vUv: vec2<f32>) -> FragmentOutput {
    vNormal_1 = vNormal;
    vUv_1 = vUv;
    main_1();
    let _e25 = color;
    return FragmentOutput(_e25);
}
