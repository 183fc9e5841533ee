struct FragmentOutput {
    @location(0) color: vec4<f32>,
}

var<private> tint_1: vec4<f32>;
var<private> color: vec4<f32>;

fn glint_isnan(x: f32) -> bool {
    var x_1: f32;

    x_1 = x;
    let _e2 = x_1;
    return ((bitcast<u32>(_e2) & 2147483647u) > 2139095040u);
}

fn glint_isnan_1(x_2: vec2<f32>) -> vec2<bool> {
    var x_3: vec2<f32>;

    x_3 = x_2;
    let _e2 = x_3;
    return ((bitcast<vec2<u32>>(_e2) & vec2(2147483647u)) > vec2(2139095040u));
}

fn glint_isnan_2(x_4: vec3<f32>) -> vec3<bool> {
    var x_5: vec3<f32>;

    x_5 = x_4;
    let _e2 = x_5;
    return ((bitcast<vec3<u32>>(_e2) & vec3(2147483647u)) > vec3(2139095040u));
}

fn glint_isnan_3(x_6: vec4<f32>) -> vec4<bool> {
    var x_7: vec4<f32>;

    x_7 = x_6;
    let _e2 = x_7;
    return ((bitcast<vec4<u32>>(_e2) & vec4(2147483647u)) > vec4(2139095040u));
}

fn glint_isinf(x_8: f32) -> bool {
    var x_9: f32;

    x_9 = x_8;
    let _e2 = x_9;
    return ((bitcast<u32>(_e2) & 2147483647u) == 2139095040u);
}

fn glint_isinf_1(x_10: vec2<f32>) -> vec2<bool> {
    var x_11: vec2<f32>;

    x_11 = x_10;
    let _e2 = x_11;
    return ((bitcast<vec2<u32>>(_e2) & vec2(2147483647u)) == vec2(2139095040u));
}

fn glint_isinf_2(x_12: vec3<f32>) -> vec3<bool> {
    var x_13: vec3<f32>;

    x_13 = x_12;
    let _e2 = x_13;
    return ((bitcast<vec3<u32>>(_e2) & vec3(2147483647u)) == vec3(2139095040u));
}

fn glint_isinf_3(x_14: vec4<f32>) -> vec4<bool> {
    var x_15: vec4<f32>;

    x_15 = x_14;
    let _e2 = x_15;
    return ((bitcast<vec4<u32>>(_e2) & vec4(2147483647u)) == vec4(2139095040u));
}

fn main_1() {
    var bad: vec3<bool>;
    var local: vec4<f32>;

    let _e2 = tint_1;
    let _e4 = glint_isnan_2(_e2.xyz);
    bad = _e4;
    let _e6 = bad;
    let _e8 = tint_1;
    let _e10 = glint_isinf(_e8.w);
    if (any(_e6) || _e10) {
        local = vec4(0f);
    } else {
        let _e14 = tint_1;
        local = _e14;
    }
    let _e16 = local;
    color = _e16;
    return;
}

@fragment 
fn main(@location(0) tint: vec4<f32>) -> FragmentOutput {
    tint_1 = tint;
    main_1();
    let _e7 = color;
    return FragmentOutput(_e7);
}
