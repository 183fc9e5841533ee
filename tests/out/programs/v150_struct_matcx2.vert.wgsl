struct Light {
    rot: mat2x3<f32>,
    dir: vec3<f32>,
    w: array<f32, 2>,
    skew: mat3x3<f32>,
    pair: array<mat2x3<f32>, 2>,
    on: bool,
}

struct Xform {
    m: mat2x3<f32>,
    t: vec2<f32>,
    big: mat4x3<f32>,
}

struct glint_std140_Light {
    rot: array<vec4<f32>, 2>,
    dir: vec3<f32>,
    w: array<vec4<f32>, 2>,
    skew: array<vec4<f32>, 3>,
    pair: array<vec4<f32>, 4>,
    on: u32,
}

struct glint_std140_Xform {
    m: array<vec4<f32>, 2>,
    t: vec2<f32>,
    big: array<vec4<f32>, 4>,
}

struct Uniforms {
    lights: array<glint_std140_Light, 2>,
    xf: glint_std140_Xform,
    R: array<vec4<f32>, 2>,
}

struct VertexOutput {
    @location(0) uv: vec2<f32>,
    @builtin(position) gl_Position: vec4<f32>,
}

@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;
var<private> vPosition_1: vec4<f32>;
var<private> uv: vec2<f32>;
var<private> gl_Position: vec4<f32>;

fn glint_load_Light(v: glint_std140_Light) -> Light {
    var v_1: glint_std140_Light;
    var r: Light;

    v_1 = v;
    let _e7 = v_1.rot[0];
    let _e8 = _e7.xy;
    let _e12 = v_1.rot[1];
    let _e13 = _e12.xy;
    let _e20 = mat2x2<f32>(vec2<f32>(_e8.x, _e8.y), vec2<f32>(_e13.x, _e13.y));
    r.rot = mat2x3<f32>(vec3<f32>(_e20[0].x, _e20[0].y, 0f), vec3<f32>(_e20[1].x, _e20[1].y, 0f));
    let _e33 = v_1;
    r.dir = _e33.dir;
    let _e41 = v_1.w[0];
    r.w[0i] = _e41.x;
    let _e49 = v_1.w[1];
    r.w[1i] = _e49.x;
    let _e55 = v_1.skew[0];
    let _e56 = _e55.xy;
    let _e60 = v_1.skew[1];
    let _e61 = _e60.xy;
    let _e65 = v_1.skew[2];
    let _e66 = _e65.xy;
    let _e76 = mat3x2<f32>(vec2<f32>(_e56.x, _e56.y), vec2<f32>(_e61.x, _e61.y), vec2<f32>(_e66.x, _e66.y));
    r.skew = mat3x3<f32>(vec3<f32>(_e76[0].x, _e76[0].y, 0f), vec3<f32>(_e76[1].x, _e76[1].y, 0f), vec3<f32>(_e76[2].x, _e76[2].y, 1f));
    let _e102 = v_1.pair[0];
    let _e103 = _e102.xy;
    let _e111 = v_1.pair[1];
    let _e112 = _e111.xy;
    let _e119 = mat2x2<f32>(vec2<f32>(_e103.x, _e103.y), vec2<f32>(_e112.x, _e112.y));
    r.pair[0i] = mat2x3<f32>(vec3<f32>(_e119[0].x, _e119[0].y, 0f), vec3<f32>(_e119[1].x, _e119[1].y, 0f));
    let _e141 = v_1.pair[2];
    let _e142 = _e141.xy;
    let _e150 = v_1.pair[3];
    let _e151 = _e150.xy;
    let _e158 = mat2x2<f32>(vec2<f32>(_e142.x, _e142.y), vec2<f32>(_e151.x, _e151.y));
    r.pair[1i] = mat2x3<f32>(vec3<f32>(_e158[0].x, _e158[0].y, 0f), vec3<f32>(_e158[1].x, _e158[1].y, 0f));
    let _e171 = v_1;
    r.on = (_e171.on != 0u);
    let _e175 = r;
    return _e175;
}

fn glint_load_Xform(v_2: glint_std140_Xform) -> Xform {
    var v_3: glint_std140_Xform;
    var r_1: Xform;

    v_3 = v_2;
    let _e7 = v_3.m[0];
    let _e8 = _e7.xy;
    let _e12 = v_3.m[1];
    let _e13 = _e12.xy;
    let _e20 = mat2x2<f32>(vec2<f32>(_e8.x, _e8.y), vec2<f32>(_e13.x, _e13.y));
    r_1.m = mat2x3<f32>(vec3<f32>(_e20[0].x, _e20[0].y, 0f), vec3<f32>(_e20[1].x, _e20[1].y, 0f));
    let _e33 = v_3;
    r_1.t = _e33.t;
    let _e39 = v_3.big[0];
    let _e40 = _e39.xy;
    let _e44 = v_3.big[1];
    let _e45 = _e44.xy;
    let _e49 = v_3.big[2];
    let _e50 = _e49.xy;
    let _e54 = v_3.big[3];
    let _e55 = _e54.xy;
    let _e68 = mat4x2<f32>(vec2<f32>(_e40.x, _e40.y), vec2<f32>(_e45.x, _e45.y), vec2<f32>(_e50.x, _e50.y), vec2<f32>(_e55.x, _e55.y));
    r_1.big = mat4x3<f32>(vec3<f32>(_e68[0].x, _e68[0].y, 0f), vec3<f32>(_e68[1].x, _e68[1].y, 0f), vec3<f32>(_e68[2].x, _e68[2].y, 1f), vec3<f32>(_e68[3].x, _e68[3].y, 0f));
    let _e88 = r_1;
    return _e88;
}

fn glint_at_lights(i: i32) -> Light {
    var i_1: i32;

    i_1 = i;
    let _e8 = i_1;
    let _e10 = uniforms.lights[_e8];
    let _e11 = glint_load_Light(_e10);
    return _e11;
}

fn tweak(l: Light) -> Light {
    var l_1: Light;

    l_1 = l;
    let _e11 = l_1;
    let _e25 = (mat2x2<f32>(_e11.rot[0].xy, _e11.rot[1].xy) * mat2x2<f32>(vec2<f32>(2f, 0f), vec2<f32>(0f, 2f)));
    l_1.rot = mat2x3<f32>(vec3<f32>(_e25[0].x, _e25[0].y, 0f), vec3<f32>(_e25[1].x, _e25[1].y, 0f));
    l_1.rot[1i] = vec3<f32>(0.5f, 1.5f, 0f);
    let _e58 = l_1.rot[0][1];
    l_1.rot[0i][1i] = (_e58 + 3f);
    let _e64 = l_1;
    let _e72 = mat2x2<f32>(_e64.rot[0].xy, _e64.rot[1].xy);
    l_1.pair[1i] = mat2x3<f32>(vec3<f32>(_e72[0].x, _e72[0].y, 0f), vec3<f32>(_e72[1].x, _e72[1].y, 0f));
    l_1.pair[0i][1i][0i] = 2f;
    let _e92 = l_1;
    return _e92;
}

fn main_1() {
    var a: Light;
    var b: Light;
    var x: Xform;
    var c: Light;
    var p: vec2<f32>;

    let _e10 = glint_at_lights(1i);
    a = _e10;
    let _e12 = a;
    b = _e12;
    b.on = true;
    let _e16 = uniforms.xf;
    let _e17 = glint_load_Xform(_e16);
    let _e31 = (mat2x2<f32>(_e17.m[0].xy, _e17.m[1].xy) * mat2x2<f32>(vec2<f32>(3f, 0f), vec2<f32>(0f, 3f)));
    x = Xform(mat2x3<f32>(vec3<f32>(_e31[0].x, _e31[0].y, 0f), vec3<f32>(_e31[1].x, _e31[1].y, 0f)), vec2(1f), mat4x3<f32>(vec3<f32>(1f, 0f, 0f), vec3<f32>(0f, 1f, 0f), vec3<f32>(0f, 0f, 1f), vec3<f32>(0f, 0f, 0f)));
    let _e62 = x;
    let _e67 = x.m[1];
    let _e69 = x;
    x.t = (_e62.t + (_e67.xy + (mat4x2<f32>(_e69.big[0].xy, _e69.big[1].xy, _e69.big[2].xy, _e69.big[3].xy) * vec4(1f))));
    let _e87 = a;
    let _e88 = tweak(_e87);
    c = _e88;
    let _e90 = a;
    let _e101 = uniforms.R[0];
    let _e102 = _e101.xy;
    let _e105 = uniforms.R[1];
    let _e106 = _e105.xy;
    let _e115 = vPosition_1;
    let _e121 = glint_at_lights(0i);
    let _e126 = c;
    let _e145 = glint_at_lights(1i);
    p = (((((mat2x2<f32>(_e90.rot[0].xy, _e90.rot[1].xy) * mat2x2<f32>(vec2<f32>(_e102.x, _e102.y), vec2<f32>(_e106.x, _e106.y))) * _e115.xy) + _e121.rot[1].xy) + (mat3x2<f32>(_e126.skew[0].xy, _e126.skew[1].xy, _e126.skew[2].xy) * vec3(1f))) + _e145.pair[1][0].xy);
    let _e154 = glint_at_lights(0i);
    let _e156 = b;
    if (_e154.on && _e156.on) {
        let _e159 = p;
        let _e163 = glint_at_lights(0i);
        let _e170 = glint_at_lights(1i);
        p = (_e159 * (_e163.w[1] + _e170.rot[1].x));
    }
    let _e176 = c;
    let _e185 = p;
    let _e190 = b.rot[0];
    let _e198 = c.pair[1][1];
    uv = (((mat2x2<f32>(_e176.rot[0].xy, _e176.rot[1].xy) * _e185) + _e190.xy) * _e198.y);
    let _e202 = p;
    let _e205 = glint_at_lights(1i);
    gl_Position = vec4<f32>(_e202.x, _e202.y, _e205.dir.z, 1f);
    let _e213 = gl_Position;
    let _e215 = gl_Position;
    gl_Position.z = ((_e213.z + _e215.w) * 0.5f);
    return;
}

@vertex 
fn main(@location(0) vPosition: vec4<f32>) -> VertexOutput {
    vPosition_1 = vPosition;
    main_1();
    let _e13 = uv;
    let _e15 = gl_Position;
    return VertexOutput(_e13, _e15);
}
