struct S {
    a: f32,
}

struct Quad {
    a: f32,
    b: f32,
    c: f32,
    d: f32,
}

struct glint_std140_S {
    a: f32,
    glint_pad0_: f32,
    glint_pad1_: f32,
    glint_pad2_: f32,
}

struct glint_std140_Quad {
    a: f32,
    b: f32,
    c: f32,
    d: f32,
}

struct Lights {
    count: f32,
    glint_pad0_: f32,
    glint_pad1_: f32,
    glint_pad2_: f32,
    first: glint_std140_S,
    k: vec2<f32>,
    glint_pad3_: f32,
    glint_pad4_: f32,
    q0_: glint_std140_Quad,
    more: array<glint_std140_S, 2>,
    tail: f32,
}

struct V2_ {
    a: vec2<f32>,
    b: f32,
}

struct Nested {
    f: f32,
    s: S,
    t: vec2<f32>,
}

struct Outer {
    w: vec4<f32>,
    g: f32,
    n: Nested,
}

struct glint_std140_V2_ {
    a: vec2<f32>,
    b: f32,
}

struct glint_std140_Nested {
    f: f32,
    glint_pad0_: f32,
    glint_pad1_: f32,
    glint_pad2_: f32,
    s: glint_std140_S,
    t: vec2<f32>,
    glint_pad3_: f32,
    glint_pad4_: f32,
}

struct glint_std140_Outer {
    w: vec4<f32>,
    g: f32,
    glint_pad0_: f32,
    glint_pad1_: f32,
    glint_pad2_: f32,
    n: glint_std140_Nested,
}

struct Uniforms {
    v: vec3<f32>,
    glint_pad0_: f32,
    s: glint_std140_S,
    x: f32,
    glint_pad1_: f32,
    glint_pad2_: f32,
    glint_pad3_: f32,
    v2_: glint_std140_V2_,
    y: f32,
    glint_pad4_: f32,
    glint_pad5_: f32,
    glint_pad6_: f32,
    q: glint_std140_Quad,
    sa: array<glint_std140_S, 3>,
    z: f32,
    glint_pad7_: f32,
    glint_pad8_: f32,
    glint_pad9_: f32,
    nested: glint_std140_Nested,
    outer: glint_std140_Outer,
    na: array<glint_std140_Nested, 2>,
    last: i32,
    gain: f32,
    glint_pad10_: f32,
    glint_pad11_: f32,
    fs: glint_std140_S,
}

struct FragmentOutput {
    @location(0) color: vec4<f32>,
}

@group(0) @binding(1) 
var<uniform> lights: Lights;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;
var<private> o_1: f32;
var<private> color: vec4<f32>;

fn glint_load_S(v: glint_std140_S) -> S {
    var v_1: glint_std140_S;
    var r: S;

    v_1 = v;
    let _e4 = v_1;
    r.a = _e4.a;
    let _e6 = r;
    return _e6;
}

fn glint_load_Quad(v_2: glint_std140_Quad) -> Quad {
    var v_3: glint_std140_Quad;
    var r_1: Quad;

    v_3 = v_2;
    let _e4 = v_3;
    r_1.a = _e4.a;
    let _e7 = v_3;
    r_1.b = _e7.b;
    let _e10 = v_3;
    r_1.c = _e10.c;
    let _e13 = v_3;
    r_1.d = _e13.d;
    let _e15 = r_1;
    return _e15;
}

fn glint_at_Lights_more(i: i32) -> S {
    var i_1: i32;

    i_1 = i;
    let _e25 = i_1;
    let _e28 = lights.more[_e25];
    let _e29 = glint_load_S(_e28);
    return _e29;
}

fn glint_load_V2_(v_4: glint_std140_V2_) -> V2_ {
    var v_5: glint_std140_V2_;
    var r_2: V2_;

    v_5 = v_4;
    let _e27 = v_5;
    r_2.a = _e27.a;
    let _e30 = v_5;
    r_2.b = _e30.b;
    let _e32 = r_2;
    return _e32;
}

fn glint_load_Nested(v_6: glint_std140_Nested) -> Nested {
    var v_7: glint_std140_Nested;
    var r_3: Nested;

    v_7 = v_6;
    let _e27 = v_7;
    r_3.f = _e27.f;
    let _e30 = v_7;
    let _e32 = glint_load_S(_e30.s);
    r_3.s = _e32;
    let _e34 = v_7;
    r_3.t = _e34.t;
    let _e36 = r_3;
    return _e36;
}

fn glint_load_Outer(v_8: glint_std140_Outer) -> Outer {
    var v_9: glint_std140_Outer;
    var r_4: Outer;

    v_9 = v_8;
    let _e27 = v_9;
    r_4.w = _e27.w;
    let _e30 = v_9;
    r_4.g = _e30.g;
    let _e33 = v_9;
    let _e35 = glint_load_Nested(_e33.n);
    r_4.n = _e35;
    let _e36 = r_4;
    return _e36;
}

fn glint_at_sa(i_2: i32) -> S {
    var i_3: i32;

    i_3 = i_2;
    let _e77 = i_3;
    let _e79 = uniforms.sa[_e77];
    let _e80 = glint_load_S(_e79);
    return _e80;
}

fn glint_at_na(i_4: i32) -> Nested {
    var i_5: i32;

    i_5 = i_4;
    let _e77 = i_5;
    let _e79 = uniforms.na[_e77];
    let _e80 = glint_load_Nested(_e79);
    return _e80;
}

fn main_1() {
    var l: f32;

    let _e77 = lights;
    let _e79 = lights;
    let _e81 = glint_load_S(_e79.first);
    let _e84 = lights;
    let _e88 = lights;
    let _e90 = glint_load_Quad(_e88.q0_);
    let _e95 = glint_at_Lights_more(1i);
    let _e98 = lights;
    l = (((((_e77.count + _e81.a) + _e84.k.y) + _e90.c) + _e95.a) + _e98.tail);
    let _e102 = o_1;
    let _e103 = uniforms.gain;
    let _e105 = uniforms.fs;
    let _e106 = glint_load_S(_e105);
    let _e109 = l;
    color = vec4((((_e102 * _e103) + _e106.a) + _e109));
    return;
}

@fragment 
fn main(@location(0) o: f32) -> FragmentOutput {
    o_1 = o;
    main_1();
    let _e82 = color;
    return FragmentOutput(_e82);
}
