struct F {
    m: mat2x3<f32>,
    t: vec2<f32>,
}

struct glint_std140_F {
    m: array<vec4<f32>, 2>,
    t: vec2<f32>,
}

struct B {
    f: glint_std140_F,
    loose: array<vec4<f32>, 2>,
}

struct C {
    g: glint_std140_F,
}

struct VertexOutput {
    @builtin(position) gl_Position: vec4<f32>,
}

@group(0) @binding(0) 
var<uniform> inst: B;
@group(0) @binding(1) 
var<uniform> global: C;
var<private> v_3: vec4<f32>;
var<private> gl_Position: vec4<f32>;

fn glint_load_F(v_1: glint_std140_F) -> F {
    var v_2: glint_std140_F;
    var r: F;

    v_2 = v_1;
    let _e7 = v_2.m[0];
    let _e8 = _e7.xy;
    let _e12 = v_2.m[1];
    let _e13 = _e12.xy;
    let _e20 = mat2x2<f32>(vec2<f32>(_e8.x, _e8.y), vec2<f32>(_e13.x, _e13.y));
    r.m = mat2x3<f32>(vec3<f32>(_e20[0].x, _e20[0].y, 0f), vec3<f32>(_e20[1].x, _e20[1].y, 0f));
    let _e33 = v_2;
    r.t = _e33.t;
    let _e35 = r;
    return _e35;
}

fn main_1() {
    var p: vec2<f32>;

    let _e8 = inst;
    let _e10 = glint_load_F(_e8.f);
    let _e19 = v_3;
    let _e22 = global.g;
    let _e23 = glint_load_F(_e22);
    let _e32 = v_3;
    let _e37 = inst;
    let _e39 = glint_load_F(_e37.f);
    let _e45 = global.g;
    let _e46 = glint_load_F(_e45);
    p = ((((mat2x2<f32>(_e10.m[0].xy, _e10.m[1].xy) * _e19.xy) + (mat2x2<f32>(_e23.m[0].xy, _e23.m[1].xy) * _e32.yx)) + _e39.m[1].xy) + _e46.m[0].xy);
    let _e53 = p;
    gl_Position = vec4<f32>(_e53.x, _e53.y, 0f, 1f);
    let _e60 = gl_Position;
    let _e62 = gl_Position;
    gl_Position.z = ((_e60.z + _e62.w) * 0.5f);
    return;
}

@vertex 
fn main(@location(0) v: vec4<f32>) -> VertexOutput {
    v_3 = v;
    main_1();
    let _e12 = gl_Position;
    return VertexOutput(_e12);
}
