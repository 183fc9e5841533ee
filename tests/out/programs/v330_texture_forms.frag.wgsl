// GLSL has no uniformity rule for derivatives; this keeps its meaning.
diagnostic(off, derivative_uniformity);

struct Uniforms {
    uModel: mat4x4<f32>,
    uViewProjection: mat4x4<f32>,
    uLayer: f32,
}

struct FragmentOutput {
    @location(0) fragColor: vec4<f32>,
}

@group(0) @binding(1) 
var uRect: texture_2d<f32>;
@group(0) @binding(2) 
var uRect_sampler: sampler;
@group(0) @binding(3) 
var uRectShadow: texture_depth_2d;
@group(0) @binding(4) 
var uRectShadow_sampler: sampler_comparison;
@group(0) @binding(5) 
var uShadow1D: texture_depth_2d;
@group(0) @binding(6) 
var uShadow1D_sampler: sampler_comparison;
@group(0) @binding(7) 
var uRows: texture_2d_array<f32>;
@group(0) @binding(8) 
var uRows_sampler: sampler;
@group(0) @binding(9) 
var uRowShadows: texture_depth_2d_array;
@group(0) @binding(10) 
var uRowShadows_sampler: sampler_comparison;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;
var<private> vWorld_1: vec3<f32>;
var<private> vNormal_1: vec3<f32>;
var<private> vUv_1: vec2<f32>;
var<private> fragColor: vec4<f32>;

fn glint_1d_array_coord(p: vec2<f32>) -> vec3<f32> {
    var p_1: vec2<f32>;

    p_1 = p;
    let _e2 = p_1;
    let _e5 = p_1;
    return vec3<f32>(_e2.x, 0.5f, _e5.y);
}

fn glint_1d_array_coord_1(p_2: vec3<f32>) -> vec4<f32> {
    var p_3: vec3<f32>;

    p_3 = p_2;
    let _e2 = p_3;
    let _e5 = p_3;
    let _e7 = p_3;
    return vec4<f32>(_e2.x, 0.5f, _e5.y, _e7.z);
}

fn glint_rect_coord(p_4: vec2<f32>, size: vec2<f32>) -> vec2<f32> {
    var p_5: vec2<f32>;
    var size_1: vec2<f32>;

    p_5 = p_4;
    size_1 = size;
    let _e4 = p_5;
    let _e5 = size_1;
    return (_e4 / _e5);
}

fn glint_rect_coord_1(p_6: vec3<f32>, size_2: vec2<f32>) -> vec3<f32> {
    var p_7: vec3<f32>;
    var size_3: vec2<f32>;

    p_7 = p_6;
    size_3 = size_2;
    let _e4 = p_7;
    let _e6 = size_3;
    let _e7 = (_e4.xy / _e6);
    let _e8 = p_7;
    return vec3<f32>(_e7.x, _e7.y, _e8.z);
}

fn glint_rect_coord_2(p_8: vec4<f32>, size_4: vec2<f32>) -> vec4<f32> {
    var p_9: vec4<f32>;
    var size_5: vec2<f32>;

    p_9 = p_8;
    size_5 = size_4;
    let _e4 = p_9;
    let _e6 = size_5;
    let _e7 = (_e4.xy / _e6);
    let _e8 = p_9;
    let _e9 = _e8.zw;
    return vec4<f32>(_e7.x, _e7.y, _e9.x, _e9.y);
}

fn glint_1d_shadow_coord(p_10: vec3<f32>) -> vec3<f32> {
    var p_11: vec3<f32>;

    p_11 = p_10;
    let _e2 = p_11;
    let _e5 = p_11;
    return vec3<f32>(_e2.x, 0.5f, _e5.z);
}

fn glint_1d_shadow_coord_1(p_12: vec4<f32>) -> vec4<f32> {
    var p_13: vec4<f32>;

    p_13 = p_12;
    let _e2 = p_13;
    let _e5 = p_13;
    let _e8 = p_13;
    let _e10 = p_13;
    return vec4<f32>(_e2.x, (0.5f * _e5.w), _e8.z, _e10.w);
}

fn glint_1d_array_texel(p_14: vec2<i32>) -> vec3<i32> {
    var p_15: vec2<i32>;

    p_15 = p_14;
    let _e2 = p_15;
    let _e5 = p_15;
    return vec3<i32>(_e2.x, 0i, _e5.y);
}

fn rowShadow(s: texture_depth_2d_array, s_sampler: sampler_comparison, x: f32, ref_: f32) -> f32 {
    var x_1: f32;
    var ref_1: f32;

    x_1 = x;
    ref_1 = ref_;
    let _e26 = x_1;
    let _e27 = uniforms.uLayer;
    let _e28 = ref_1;
    let _e30 = glint_1d_array_coord_1(vec3<f32>(_e26, _e27, _e28));
    let _e35 = textureSampleCompare(s, s_sampler, _e30.xy, i32(_e30.z), _e30.w);
    return _e35;
}

fn main_1() {
    var texel: vec2<f32>;
    var rect: vec4<f32>;
    var rectLit: f32;
    var lit1d: f32;
    var row: vec4<f32>;
    var rowLit: f32;

    let _e20 = vUv_1;
    let _e22 = textureDimensions(uRect, 0i);
    texel = (_e20 * vec2<f32>(vec2<i32>(_e22)));
    let _e27 = texel;
    let _e29 = textureDimensions(uRect, 0i);
    let _e32 = glint_rect_coord(_e27, vec2<f32>(vec2<i32>(_e29)));
    let _e33 = textureSample(uRect, uRect_sampler, _e32);
    let _e34 = texel;
    let _e37 = textureLoad(uRect, vec2<i32>(_e34), 0i);
    let _e39 = texel;
    let _e45 = textureDimensions(uRect, 0i);
    let _e48 = glint_rect_coord_1(vec3<f32>(_e39.x, _e39.y, 1f), vec2<f32>(vec2<i32>(_e45)));
    let _e53 = textureSample(uRect, uRect_sampler, (_e48.xy / vec2(_e48.z)));
    let _e55 = texel;
    let _e57 = textureDimensions(uRect, 0i);
    let _e60 = glint_rect_coord(_e55, vec2<f32>(vec2<i32>(_e57)));
    let _e64 = textureSample(uRect, uRect_sampler, _e60, vec2<i32>(1i, 0i));
    let _e66 = texel;
    let _e68 = textureDimensions(uRect, 0i);
    let _e71 = glint_rect_coord(_e66, vec2<f32>(vec2<i32>(_e68)));
    let _e76 = textureDimensions(uRect, 0i);
    let _e79 = glint_rect_coord(vec2<f32>(1f, 0f), vec2<f32>(vec2<i32>(_e76)));
    let _e84 = textureDimensions(uRect, 0i);
    let _e87 = glint_rect_coord(vec2<f32>(0f, 1f), vec2<f32>(vec2<i32>(_e84)));
    let _e88 = textureSampleGrad(uRect, uRect_sampler, _e71, _e79, _e87);
    rect = ((((_e33 + _e37) + _e53) + _e64) + _e88);
    let _e91 = texel;
    let _e92 = vWorld_1;
    let _e98 = textureDimensions(uRectShadow, 0i);
    let _e101 = glint_rect_coord_1(vec3<f32>(_e91.x, _e91.y, _e92.z), vec2<f32>(vec2<i32>(_e98)));
    let _e104 = textureSampleCompare(uRectShadow, uRectShadow_sampler, _e101.xy, _e101.z);
    rectLit = _e104;
    let _e106 = vUv_1;
    let _e109 = vWorld_1;
    let _e112 = glint_1d_shadow_coord(vec3<f32>(_e106.x, 0f, _e109.z));
    let _e115 = textureSampleCompare(uShadow1D, uShadow1D_sampler, _e112.xy, _e112.z);
    let _e116 = vUv_1;
    let _e119 = vWorld_1;
    let _e123 = glint_1d_shadow_coord_1(vec4<f32>(_e116.x, 0f, _e119.z, 1f));
    let _e127 = (_e123.xyz / vec3(_e123.w));
    let _e130 = textureSampleCompare(uShadow1D, uShadow1D_sampler, _e127.xy, _e127.z);
    let _e132 = vUv_1;
    let _e135 = vWorld_1;
    let _e138 = glint_1d_shadow_coord(vec3<f32>(_e132.x, 0f, _e135.z));
    let _e142 = textureSampleCompareLevel(uShadow1D, uShadow1D_sampler, _e138.xy, _e138.z);
    let _e144 = vUv_1;
    let _e147 = vWorld_1;
    let _e150 = glint_1d_shadow_coord(vec3<f32>(_e144.x, 0f, _e147.z));
    let _e156 = textureSampleCompare(uShadow1D, uShadow1D_sampler, _e150.xy, _e150.z, vec2<i32>(1i, 0i));
    let _e159 = textureDimensions(uShadow1D, 0i);
    lit1d = ((((_e115 + _e130) + _e142) + _e156) + f32(vec2<i32>(_e159).x));
    let _e165 = vUv_1;
    let _e167 = uniforms.uLayer;
    let _e169 = glint_1d_array_coord(vec2<f32>(_e165.x, _e167));
    let _e173 = textureSample(uRows, uRows_sampler, _e169.xy, i32(_e169.z));
    let _e174 = vUv_1;
    let _e176 = uniforms.uLayer;
    let _e178 = glint_1d_array_coord(vec2<f32>(_e174.x, _e176));
    let _e183 = textureSampleLevel(uRows, uRows_sampler, _e178.xy, i32(_e178.z), 1f);
    let _e186 = uniforms.uLayer;
    let _e189 = glint_1d_array_texel(vec2<i32>(3i, i32(_e186)));
    let _e193 = textureLoad(uRows, _e189.xy, _e189.z, 0i);
    let _e196 = textureDimensions(uRows, 0i);
    let _e199 = textureNumLayers(uRows);
    let _e203 = vec2<f32>(vec3<i32>(vec3<u32>(_e196.x, _e196.y, _e199)).xz);
    row = (((_e173 + _e183) + _e193) + vec4<f32>(_e203.x, _e203.y, 0f, 0f));
    let _e211 = vUv_1;
    let _e213 = vWorld_1;
    let _e215 = rowShadow(uRowShadows, uRowShadows_sampler, _e211.x, _e213.z);
    rowLit = _e215;
    let _e217 = rect;
    let _e218 = rectLit;
    let _e220 = row;
    let _e221 = lit1d;
    let _e222 = rowLit;
    fragColor = ((_e217 * _e218) + (_e220 * (_e221 + _e222)));
    return;
}

@fragment 
fn main(@location(0) vWorld: vec3<f32>, @location(1) vNormal: vec3<f32>, @location(2) vUv: vec2<f32>) -> FragmentOutput {
    vWorld_1 = vWorld;
    vNormal_1 = vNormal;
    vUv_1 = vUv;
    main_1();
    let _e41 = fragColor;
    return FragmentOutput(_e41);
}
