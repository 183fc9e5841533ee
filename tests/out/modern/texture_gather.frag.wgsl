struct FragmentOutput {
    @location(0) color: vec4<f32>,
}

const GREEN: i32 = 1i;

@group(0) @binding(0) 
var heights: texture_2d<f32>;
@group(0) @binding(4) 
var heights_sampler: sampler;
@group(0) @binding(1) 
var shadowMap: texture_depth_2d;
@group(0) @binding(5) 
var shadowMap_sampler: sampler_comparison;
@group(0) @binding(2) 
var sky: texture_cube<f32>;
@group(0) @binding(6) 
var sky_sampler: sampler;
@group(0) @binding(3) 
var ids: texture_2d<u32>;
@group(0) @binding(7) 
var ids_sampler: sampler;
var<private> uv_1: vec2<f32>;
var<private> shadowCoord_1: vec3<f32>;
var<private> color: vec4<f32>;

fn reds(s: texture_2d<f32>, s_sampler: sampler, p: vec2<f32>) -> vec4<f32> {
    var p_1: vec2<f32>;

    p_1 = p;
    let _e16 = p_1;
    let _e17 = textureGather(0, s, s_sampler, _e16);
    return _e17;
}

fn main_1() {
    var h: vec4<f32>;
    var lit: f32;
    var s_1: vec4<f32>;
    var id: vec4<u32>;

    let _e12 = uv_1;
    let _e13 = textureGather(1, heights, heights_sampler, _e12);
    let _e14 = uv_1;
    let _e15 = reds(heights, heights_sampler, _e14);
    h = (_e13 + _e15);
    let _e18 = shadowCoord_1;
    let _e20 = shadowCoord_1;
    let _e22 = textureGatherCompare(shadowMap, shadowMap_sampler, _e18.xy, _e20.z);
    lit = dot(_e22, vec4(0.25f));
    let _e27 = uv_1;
    let _e33 = textureGather(2, sky, sky_sampler, vec3<f32>(_e27.x, _e27.y, 1f));
    s_1 = _e33;
    let _e35 = uv_1;
    let _e37 = textureGather(0, ids, ids_sampler, _e35);
    id = _e37;
    let _e39 = h;
    let _e40 = lit;
    let _e42 = s_1;
    let _e44 = id;
    color = (((_e39 * _e40) + _e42) + vec4<f32>(_e44));
    return;
}

@fragment 
fn main(@location(0) uv: vec2<f32>, @location(1) shadowCoord: vec3<f32>) -> FragmentOutput {
    uv_1 = uv;
    shadowCoord_1 = shadowCoord;
    main_1();
    let _e29 = color;
    return FragmentOutput(_e29);
}
