// GLSL has no uniformity rule for derivatives; this keeps its meaning.
diagnostic(off, derivative_uniformity);

struct Uniforms {
    shadowCoord: vec3<f32>,
}

struct FragmentOutput {
    @location(0) o: vec4<f32>,
}

var<private> dir_1: vec3<f32>;
@group(0) @binding(1) 
var albedo: texture_2d<f32>;
@group(0) @binding(2) 
var albedo_sampler: sampler;
@group(0) @binding(3) 
var sky: texture_cube<f32>;
@group(0) @binding(4) 
var sky_sampler: sampler;
@group(0) @binding(5) 
var shadowMap: texture_depth_2d;
@group(0) @binding(6) 
var shadowMap_sampler: sampler_comparison;
@group(0) @binding(7) 
var volume: texture_3d<f32>;
@group(0) @binding(8) 
var volume_sampler: sampler;
@group(0) @binding(9) 
var ids: texture_2d<i32>;
@group(0) @binding(10) 
var ids_sampler: sampler;
@group(0) @binding(11) 
var masks: texture_2d<u32>;
@group(0) @binding(12) 
var masks_sampler: sampler;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;
var<private> o: vec4<f32>;

fn main_1() {
    var a: vec4<f32>;
    var s: vec4<f32>;
    var sh: f32;
    var legacy: vec4<f32>;
    var v: vec4<f32>;
    var i: vec4<i32>;
    var m: vec4<u32>;
    var size: vec2<i32>;

    let _e16 = dir_1;
    let _e18 = textureSample(albedo, albedo_sampler, _e16.xy);
    a = _e18;
    let _e20 = dir_1;
    let _e21 = textureSample(sky, sky_sampler, _e20);
    s = _e21;
    let _e23 = uniforms.shadowCoord;
    let _e26 = textureSampleCompare(shadowMap, shadowMap_sampler, _e23.xy, _e23.z);
    sh = _e26;
    let _e28 = uniforms.shadowCoord;
    let _e31 = textureSampleCompare(shadowMap, shadowMap_sampler, _e28.xy, _e28.z);
    legacy = vec4(_e31);
    let _e34 = dir_1;
    let _e35 = textureSample(volume, volume_sampler, _e34);
    v = _e35;
    let _e41 = textureLoad(ids, vec2<i32>(0i, 0i), 0i);
    i = _e41;
    let _e47 = textureLoad(masks, vec2<i32>(1i, 1i), 0i);
    m = _e47;
    let _e50 = textureDimensions(albedo, 0i);
    size = vec2<i32>(_e50);
    let _e53 = a;
    let _e54 = s;
    let _e55 = sh;
    let _e58 = legacy;
    let _e60 = v;
    let _e62 = i;
    let _e65 = m;
    let _e68 = size;
    let _e71 = vec2<f32>(_e68);
    o = ((((((_e53 + (_e54 * _e55)) + _e58) + _e60) + vec4<f32>(_e62)) + vec4<f32>(_e65)) + vec4<f32>(_e71.x, _e71.y, 0f, 0f));
    return;
}

@fragment 
fn main(@location(0) dir: vec3<f32>) -> FragmentOutput {
    dir_1 = dir;
    main_1();
    let _e33 = o;
    return FragmentOutput(_e33);
}
