// GLSL has no uniformity rule for derivatives; this keeps its meaning.
diagnostic(off, derivative_uniformity);

struct FragmentOutput {
    @location(0) fragColor: vec4<f32>,
}

var<private> fragColor: vec4<f32>;
@group(0) @binding(1) 
var frame: texture_2d<f32>;
@group(0) @binding(2) 
var frame_sampler: sampler;
@group(0) @binding(3) 
var depthRect: texture_depth_2d;
@group(0) @binding(4) 
var depthRect_sampler: sampler_comparison;
@group(0) @binding(5) 
var ramp: texture_depth_2d;
@group(0) @binding(6) 
var ramp_sampler: sampler_comparison;
var<private> texel_1: vec2<f32>;
var<private> shadowCoord_1: vec3<f32>;

fn glint_rect_coord(p: vec2<f32>, size: vec2<f32>) -> vec2<f32> {
    var p_1: vec2<f32>;
    var size_1: vec2<f32>;

    p_1 = p;
    size_1 = size;
    let _e4 = p_1;
    let _e5 = size_1;
    return (_e4 / _e5);
}

fn glint_rect_coord_1(p_2: vec3<f32>, size_2: vec2<f32>) -> vec3<f32> {
    var p_3: vec3<f32>;
    var size_3: vec2<f32>;

    p_3 = p_2;
    size_3 = size_2;
    let _e4 = p_3;
    let _e6 = size_3;
    let _e7 = (_e4.xy / _e6);
    let _e8 = p_3;
    return vec3<f32>(_e7.x, _e7.y, _e8.z);
}

fn glint_rect_coord_2(p_4: vec4<f32>, size_4: vec2<f32>) -> vec4<f32> {
    var p_5: vec4<f32>;
    var size_5: vec2<f32>;

    p_5 = p_4;
    size_5 = size_4;
    let _e4 = p_5;
    let _e6 = size_5;
    let _e7 = (_e4.xy / _e6);
    let _e8 = p_5;
    let _e9 = _e8.zw;
    return vec4<f32>(_e7.x, _e7.y, _e9.x, _e9.y);
}

fn glint_1d_shadow_coord(p_6: vec3<f32>) -> vec3<f32> {
    var p_7: vec3<f32>;

    p_7 = p_6;
    let _e2 = p_7;
    let _e5 = p_7;
    return vec3<f32>(_e2.x, 0.5f, _e5.z);
}

fn glint_1d_shadow_coord_1(p_8: vec4<f32>) -> vec4<f32> {
    var p_9: vec4<f32>;

    p_9 = p_8;
    let _e2 = p_9;
    let _e5 = p_9;
    let _e8 = p_9;
    let _e10 = p_9;
    return vec4<f32>(_e2.x, (0.5f * _e5.w), _e8.z, _e10.w);
}

fn main_1() {
    var c: vec4<f32>;
    var s: vec4<f32>;

    let _e9 = texel_1;
    let _e11 = textureDimensions(frame, 0i);
    let _e14 = glint_rect_coord(_e9, vec2<f32>(vec2<i32>(_e11)));
    let _e15 = textureSample(frame, frame_sampler, _e14);
    let _e16 = texel_1;
    let _e22 = textureDimensions(frame, 0i);
    let _e25 = glint_rect_coord_1(vec3<f32>(_e16.x, _e16.y, 1f), vec2<f32>(vec2<i32>(_e22)));
    let _e30 = textureSample(frame, frame_sampler, (_e25.xy / vec2(_e25.z)));
    c = (_e15 + _e30);
    let _e33 = texel_1;
    let _e34 = shadowCoord_1;
    let _e40 = textureDimensions(depthRect, 0i);
    let _e43 = glint_rect_coord_1(vec3<f32>(_e33.x, _e33.y, _e34.z), vec2<f32>(vec2<i32>(_e40)));
    let _e46 = textureSampleCompare(depthRect, depthRect_sampler, _e43.xy, _e43.z);
    let _e48 = shadowCoord_1;
    let _e49 = glint_1d_shadow_coord(_e48);
    let _e52 = textureSampleCompare(ramp, ramp_sampler, _e49.xy, _e49.z);
    s = (vec4(_e46) * vec4(_e52));
    let _e56 = c;
    let _e57 = s;
    fragColor = (_e56 * _e57);
    return;
}

@fragment 
fn main(@location(0) texel: vec2<f32>, @location(1) shadowCoord: vec3<f32>) -> FragmentOutput {
    texel_1 = texel;
    shadowCoord_1 = shadowCoord;
    main_1();
    let _e23 = fragColor;
    return FragmentOutput(_e23);
}
