struct FragmentOutput {
    @location(0) color: vec4<f32>,
}

var<private> parts_1: vec4<f32>;
var<private> color: vec4<f32>;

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
    var w: vec2<f32>;
    var f: vec2<f32>;
    var w4_: vec4<f32>;

    let _e3 = parts_1;
    let _e7 = glint_modf_1(_e3.xy, (&w));
    f = _e7;
    let _e10 = f;
    let _e11 = w;
    let _e17 = parts_1;
    let _e20 = glint_modf_3(_e17, (&w4_));
    let _e22 = w4_;
    color = ((vec4<f32>(_e10.x, _e10.y, _e11.x, _e11.y) + _e20) + _e22);
    return;
}

@fragment 
fn main(@location(0) parts: vec4<f32>) -> FragmentOutput {
    parts_1 = parts;
    main_1();
    let _e7 = color;
    return FragmentOutput(_e7);
}
