struct VertexOutput {
    @location(0) parts: vec4<f32>,
    @builtin(position) gl_Position: vec4<f32>,
}

var<private> position_1: vec4<f32>;
var<private> parts: vec4<f32>;
var<private> gl_Position: vec4<f32>;

fn glint_modf(x: f32, i: ptr<function, f32>) -> f32 {
    var x_1: f32;

    x_1 = x;
    let _e3 = x_1;
    (*i) = trunc(_e3);
    let _e5 = x_1;
    let _e6 = (*i);
    return (_e5 - _e6);
}

fn glint_modf_1(x_2: vec2<f32>, i_1: ptr<function, vec2<f32>>) -> vec2<f32> {
    var x_3: vec2<f32>;

    x_3 = x_2;
    let _e3 = x_3;
    (*i_1) = trunc(_e3);
    let _e5 = x_3;
    let _e6 = (*i_1);
    return (_e5 - _e6);
}

fn glint_modf_2(x_4: vec3<f32>, i_2: ptr<function, vec3<f32>>) -> vec3<f32> {
    var x_5: vec3<f32>;

    x_5 = x_4;
    let _e3 = x_5;
    (*i_2) = trunc(_e3);
    let _e5 = x_5;
    let _e6 = (*i_2);
    return (_e5 - _e6);
}

fn glint_modf_3(x_6: vec4<f32>, i_3: ptr<function, vec4<f32>>) -> vec4<f32> {
    var x_7: vec4<f32>;

    x_7 = x_6;
    let _e3 = x_7;
    (*i_3) = trunc(_e3);
    let _e5 = x_7;
    let _e6 = (*i_3);
    return (_e5 - _e6);
}

fn main_1() {
    var whole: f32;
    var frac: f32;
    var wholes: vec3<f32>;
    var fracs: vec3<f32>;
    var v: vec4<f32> = vec4(0f);
    var f2_: f32;
    var local: f32;

    let _e3 = position_1;
    let _e9 = glint_modf((_e3.x * 3.5f), (&whole));
    frac = _e9;
    let _e12 = position_1;
    let _e19 = glint_modf_2((_e12.xyz * -2.25f), (&wholes));
    fracs = _e19;
    let _e24 = position_1;
    let _e26 = v;
    let _e58 = v.y;
    local = _e58;
    let _e30 = glint_modf(_e24.w, (&local));
    let _e59 = local;
    v.y = _e59;
    f2_ = _e30;
    let _e32 = frac;
    let _e33 = whole;
    let _e35 = fracs;
    let _e36 = wholes;
    let _e37 = (_e35 + _e36);
    let _e42 = v;
    let _e44 = f2_;
    parts = ((vec4<f32>((_e32 + _e33), _e37.x, _e37.y, _e37.z) + _e42) + vec4(_e44));
    let _e48 = position_1;
    gl_Position = _e48;
    let _e50 = gl_Position;
    let _e52 = gl_Position;
    gl_Position.z = ((_e50.z + _e52.w) * 0.5f);
    return;
}

@vertex 
fn main(@location(0) position: vec4<f32>) -> VertexOutput {
    position_1 = position;
    main_1();
    let _e7 = parts;
    let _e9 = gl_Position;
    return VertexOutput(_e7, _e9);
}
