struct Uniforms {
    f: f32,
    i: i32,
    u: u32,
    b: u32,
    v2_: vec2<f32>,
    v3_: vec3<f32>,
    v4_: vec4<f32>,
    iv2_: vec2<i32>,
    iv3_: vec3<i32>,
    uv4_: vec4<u32>,
    bv2_: vec2<u32>,
    bv3_: vec3<u32>,
    extra: f32,
}

struct VertexOutput {
    @builtin(position) gl_Position: vec4<f32>,
}

var<private> p_1: vec3<f32>;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;
var<private> gl_Position: vec4<f32>;

fn main_1() {
    var local: f32;
    var s: f32;

    let _e27 = uniforms.f;
    let _e28 = uniforms.i;
    let _e31 = uniforms.u;
    let _e34 = uniforms.b;
    if (_e34 != 0u) {
        local = 1f;
    } else {
        local = 0f;
    }
    let _e40 = local;
    let _e42 = uniforms.v2_;
    let _e45 = uniforms.v3_;
    let _e48 = uniforms.v4_;
    s = ((((((_e27 + f32(_e28)) + f32(_e31)) + _e40) + _e42.x) + _e45.y) + _e48.z);
    let _e52 = s;
    let _e53 = uniforms.iv2_;
    let _e55 = uniforms.iv3_;
    let _e59 = uniforms.uv4_;
    s = (_e52 + (f32((_e53.x + _e55.z)) + f32(_e59.w)));
    let _e64 = uniforms.bv2_;
    let _e69 = uniforms.bv3_;
    if ((_e64 != vec2(0u)).y || any((_e69 != vec3(0u)))) {
        let _e75 = s;
        s = (_e75 + 1f);
    }
    let _e79 = p_1;
    let _e80 = s;
    let _e81 = (_e79 * _e80);
    gl_Position = vec4<f32>(_e81.x, _e81.y, _e81.z, 1f);
    let _e88 = gl_Position;
    let _e90 = gl_Position;
    gl_Position.z = ((_e88.z + _e90.w) * 0.5f);
    return;
}

@vertex 
fn main(@location(0) p: vec3<f32>) -> VertexOutput {
    p_1 = p;
    main_1();
    let _e31 = gl_Position;
    return VertexOutput(_e31);
}
