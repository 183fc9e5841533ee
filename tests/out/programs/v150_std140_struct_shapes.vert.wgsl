struct S {
    a: f32,
}

struct V2_ {
    a: vec2<f32>,
    b: f32,
}

struct Quad {
    a: f32,
    b: f32,
    c: f32,
    d: f32,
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

struct glint_std140_S {
    a: f32,
    glint_pad0_: f32,
    glint_pad1_: f32,
    glint_pad2_: f32,
}

struct glint_std140_V2_ {
    a: vec2<f32>,
    b: f32,
}

struct glint_std140_Quad {
    a: f32,
    b: f32,
    c: f32,
    d: f32,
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

struct VertexOutput {
    @location(0) o: f32,
    @builtin(position) gl_Position: vec4<f32>,
}

@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;
var<private> p_1: vec4<f32>;
var<private> o: f32;
var<private> gl_Position: vec4<f32>;

fn glint_load_S(v: glint_std140_S) -> S {
    var v_1: glint_std140_S;
    var r: S;

    v_1 = v;
    let _e4 = v_1;
    r.a = _e4.a;
    let _e6 = r;
    return _e6;
}

fn glint_load_V2_(v_2: glint_std140_V2_) -> V2_ {
    var v_3: glint_std140_V2_;
    var r_1: V2_;

    v_3 = v_2;
    let _e4 = v_3;
    r_1.a = _e4.a;
    let _e7 = v_3;
    r_1.b = _e7.b;
    let _e9 = r_1;
    return _e9;
}

fn glint_load_Quad(v_4: glint_std140_Quad) -> Quad {
    var v_5: glint_std140_Quad;
    var r_2: Quad;

    v_5 = v_4;
    let _e4 = v_5;
    r_2.a = _e4.a;
    let _e7 = v_5;
    r_2.b = _e7.b;
    let _e10 = v_5;
    r_2.c = _e10.c;
    let _e13 = v_5;
    r_2.d = _e13.d;
    let _e15 = r_2;
    return _e15;
}

fn glint_load_Nested(v_6: glint_std140_Nested) -> Nested {
    var v_7: glint_std140_Nested;
    var r_3: Nested;

    v_7 = v_6;
    let _e4 = v_7;
    r_3.f = _e4.f;
    let _e7 = v_7;
    let _e9 = glint_load_S(_e7.s);
    r_3.s = _e9;
    let _e11 = v_7;
    r_3.t = _e11.t;
    let _e13 = r_3;
    return _e13;
}

fn glint_load_Outer(v_8: glint_std140_Outer) -> Outer {
    var v_9: glint_std140_Outer;
    var r_4: Outer;

    v_9 = v_8;
    let _e4 = v_9;
    r_4.w = _e4.w;
    let _e7 = v_9;
    r_4.g = _e7.g;
    let _e10 = v_9;
    let _e12 = glint_load_Nested(_e10.n);
    r_4.n = _e12;
    let _e13 = r_4;
    return _e13;
}

fn glint_at_sa(i: i32) -> S {
    var i_1: i32;

    i_1 = i;
    let _e54 = i_1;
    let _e56 = uniforms.sa[_e54];
    let _e57 = glint_load_S(_e56);
    return _e57;
}

fn glint_at_na(i_2: i32) -> Nested {
    var i_3: i32;

    i_3 = i_2;
    let _e54 = i_3;
    let _e56 = uniforms.na[_e54];
    let _e57 = glint_load_Nested(_e56);
    return _e57;
}

fn main_1() {
    var sum: f32;
    var i_4: i32 = 0i;
    var copy: S;

    let _e54 = uniforms.v;
    let _e56 = uniforms.s;
    let _e57 = glint_load_S(_e56);
    let _e60 = uniforms.x;
    let _e62 = uniforms.v2_;
    let _e63 = glint_load_V2_(_e62);
    let _e67 = uniforms.v2_;
    let _e68 = glint_load_V2_(_e67);
    let _e71 = uniforms.y;
    let _e73 = uniforms.q;
    let _e74 = glint_load_Quad(_e73);
    let _e77 = uniforms.q;
    let _e78 = glint_load_Quad(_e77);
    let _e81 = uniforms.z;
    sum = ((((((((_e54.x + _e57.a) + _e60) + _e63.a.y) + _e68.b) + _e71) + _e74.a) + _e78.d) + _e81);
    loop {
        let _e86 = i_4;
        if !((_e86 < 3i)) {
            break;
        }
        let _e93 = sum;
        let _e94 = i_4;
        let _e96 = glint_at_sa(i32(_e94));
        sum = (_e93 + _e96.a);
        continuing {
            let _e90 = i_4;
            i_4 = (_e90 + 1i);
        }
    }
    let _e99 = uniforms.nested;
    let _e100 = glint_load_Nested(_e99);
    copy = _e100.s;
    let _e103 = sum;
    let _e104 = uniforms.nested;
    let _e105 = glint_load_Nested(_e104);
    let _e107 = copy;
    let _e110 = uniforms.nested;
    let _e111 = glint_load_Nested(_e110);
    let _e115 = uniforms.outer;
    let _e116 = glint_load_Outer(_e115);
    let _e120 = uniforms.outer;
    let _e121 = glint_load_Outer(_e120);
    let _e124 = uniforms.outer;
    let _e125 = glint_load_Outer(_e124);
    let _e130 = uniforms.outer;
    let _e131 = glint_load_Outer(_e130);
    sum = (_e103 + ((((((_e105.f + _e107.a) + _e111.t.x) + _e116.w.z) + _e121.g) + _e125.n.s.a) + _e131.n.t.y));
    let _e137 = sum;
    let _e140 = glint_at_na(1i);
    let _e145 = glint_at_na(0i);
    let _e149 = uniforms.last;
    sum = (_e137 + ((_e140.s.a + _e145.t.x) + f32(_e149)));
    let _e153 = sum;
    o = _e153;
    let _e155 = p_1;
    gl_Position = _e155;
    let _e157 = gl_Position;
    let _e159 = gl_Position;
    gl_Position.z = ((_e157.z + _e159.w) * 0.5f);
    return;
}

@vertex 
fn main(@location(0) p: vec4<f32>) -> VertexOutput {
    p_1 = p;
    main_1();
    let _e59 = o;
    let _e61 = gl_Position;
    return VertexOutput(_e59, _e61);
}
