struct Uniforms {
    ambient: f32,
}

struct FragmentOutput {
    @location(0) color: vec4<f32>,
}

var<private> spread_1: vec4<f32>;
var<private> color: vec4<f32>;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;

fn glint_splat3_(x: f32) -> vec3<f32> {
    var x_1: f32;

    x_1 = x;
    let _e2 = x_1;
    return vec3(_e2);
}

fn glint_splat3_1(v: vec2<f32>) -> vec3<f32> {
    var v_1: vec2<f32>;

    v_1 = v;
    let _e2 = v_1;
    return _e2.xxx;
}

fn glint_splat3_2(v_2: vec3<f32>) -> vec3<f32> {
    var v_3: vec3<f32>;

    v_3 = v_2;
    let _e2 = v_3;
    return _e2.xxx;
}

fn glint_splat3_3(v_4: vec4<f32>) -> vec3<f32> {
    var v_5: vec4<f32>;

    v_5 = v_4;
    let _e2 = v_5;
    return _e2.xxx;
}

fn glint_splat3_4(x_2: i32) -> vec3<i32> {
    var x_3: i32;

    x_3 = x_2;
    let _e2 = x_3;
    return vec3(_e2);
}

fn glint_splat3_5(v_6: vec2<i32>) -> vec3<i32> {
    var v_7: vec2<i32>;

    v_7 = v_6;
    let _e2 = v_7;
    return _e2.xxx;
}

fn glint_splat3_6(v_8: vec3<i32>) -> vec3<i32> {
    var v_9: vec3<i32>;

    v_9 = v_8;
    let _e2 = v_9;
    return _e2.xxx;
}

fn glint_splat3_7(v_10: vec4<i32>) -> vec3<i32> {
    var v_11: vec4<i32>;

    v_11 = v_10;
    let _e2 = v_11;
    return _e2.xxx;
}

fn glint_splat3_8(x_4: u32) -> vec3<u32> {
    var x_5: u32;

    x_5 = x_4;
    let _e2 = x_5;
    return vec3(_e2);
}

fn glint_splat3_9(v_12: vec2<u32>) -> vec3<u32> {
    var v_13: vec2<u32>;

    v_13 = v_12;
    let _e2 = v_13;
    return _e2.xxx;
}

fn glint_splat3_10(v_14: vec3<u32>) -> vec3<u32> {
    var v_15: vec3<u32>;

    v_15 = v_14;
    let _e2 = v_15;
    return _e2.xxx;
}

fn glint_splat3_11(v_16: vec4<u32>) -> vec3<u32> {
    var v_17: vec4<u32>;

    v_17 = v_16;
    let _e2 = v_17;
    return _e2.xxx;
}

fn glint_splat3_12(x_6: bool) -> vec3<bool> {
    var x_7: bool;

    x_7 = x_6;
    let _e2 = x_7;
    return vec3(_e2);
}

fn glint_splat3_13(v_18: vec2<bool>) -> vec3<bool> {
    var v_19: vec2<bool>;

    v_19 = v_18;
    let _e2 = v_19;
    return _e2.xxx;
}

fn glint_splat3_14(v_20: vec3<bool>) -> vec3<bool> {
    var v_21: vec3<bool>;

    v_21 = v_20;
    let _e2 = v_21;
    return _e2.xxx;
}

fn glint_splat3_15(v_22: vec4<bool>) -> vec3<bool> {
    var v_23: vec4<bool>;

    v_23 = v_22;
    let _e2 = v_23;
    return _e2.xxx;
}

fn glint_splat2_(x_8: f32) -> vec2<f32> {
    var x_9: f32;

    x_9 = x_8;
    let _e2 = x_9;
    return vec2(_e2);
}

fn glint_splat2_1(v_24: vec2<f32>) -> vec2<f32> {
    var v_25: vec2<f32>;

    v_25 = v_24;
    let _e2 = v_25;
    return _e2.xx;
}

fn glint_splat2_2(v_26: vec3<f32>) -> vec2<f32> {
    var v_27: vec3<f32>;

    v_27 = v_26;
    let _e2 = v_27;
    return _e2.xx;
}

fn glint_splat2_3(v_28: vec4<f32>) -> vec2<f32> {
    var v_29: vec4<f32>;

    v_29 = v_28;
    let _e2 = v_29;
    return _e2.xx;
}

fn glint_splat2_4(x_10: i32) -> vec2<i32> {
    var x_11: i32;

    x_11 = x_10;
    let _e2 = x_11;
    return vec2(_e2);
}

fn glint_splat2_5(v_30: vec2<i32>) -> vec2<i32> {
    var v_31: vec2<i32>;

    v_31 = v_30;
    let _e2 = v_31;
    return _e2.xx;
}

fn glint_splat2_6(v_32: vec3<i32>) -> vec2<i32> {
    var v_33: vec3<i32>;

    v_33 = v_32;
    let _e2 = v_33;
    return _e2.xx;
}

fn glint_splat2_7(v_34: vec4<i32>) -> vec2<i32> {
    var v_35: vec4<i32>;

    v_35 = v_34;
    let _e2 = v_35;
    return _e2.xx;
}

fn glint_splat2_8(x_12: u32) -> vec2<u32> {
    var x_13: u32;

    x_13 = x_12;
    let _e2 = x_13;
    return vec2(_e2);
}

fn glint_splat2_9(v_36: vec2<u32>) -> vec2<u32> {
    var v_37: vec2<u32>;

    v_37 = v_36;
    let _e2 = v_37;
    return _e2.xx;
}

fn glint_splat2_10(v_38: vec3<u32>) -> vec2<u32> {
    var v_39: vec3<u32>;

    v_39 = v_38;
    let _e2 = v_39;
    return _e2.xx;
}

fn glint_splat2_11(v_40: vec4<u32>) -> vec2<u32> {
    var v_41: vec4<u32>;

    v_41 = v_40;
    let _e2 = v_41;
    return _e2.xx;
}

fn glint_splat2_12(x_14: bool) -> vec2<bool> {
    var x_15: bool;

    x_15 = x_14;
    let _e2 = x_15;
    return vec2(_e2);
}

fn glint_splat2_13(v_42: vec2<bool>) -> vec2<bool> {
    var v_43: vec2<bool>;

    v_43 = v_42;
    let _e2 = v_43;
    return _e2.xx;
}

fn glint_splat2_14(v_44: vec3<bool>) -> vec2<bool> {
    var v_45: vec3<bool>;

    v_45 = v_44;
    let _e2 = v_45;
    return _e2.xx;
}

fn glint_splat2_15(v_46: vec4<bool>) -> vec2<bool> {
    var v_47: vec4<bool>;

    v_47 = v_46;
    let _e2 = v_47;
    return _e2.xx;
}

fn main_1() {
    var a: f32;
    var n: vec3<f32>;
    var diffuse: vec3<f32>;
    var both: vec2<f32>;
    var firsts: vec3<f32>;
    var i: vec2<i32>;
    var b: vec3<bool>;

    let _e4 = spread_1;
    a = _e4.w;
    let _e7 = spread_1;
    n = normalize(_e7.xyz);
    let _e11 = n;
    let _e17 = uniforms.ambient;
    let _e19 = glint_splat3_(max(dot(_e11, vec3<f32>(0f, 0f, 1f)), _e17));
    diffuse = _e19;
    let _e21 = a;
    let _e22 = uniforms.ambient;
    let _e24 = glint_splat2_((_e21 + _e22));
    both = _e24;
    let _e26 = spread_1;
    let _e28 = glint_splat3_3(normalize(_e26));
    firsts = _e28;
    let _e30 = a;
    let _e34 = glint_splat2_4(i32((_e30 * 4f)));
    i = _e34;
    let _e36 = a;
    let _e39 = glint_splat3_12((_e36 > 0.5f));
    b = _e39;
    let _e41 = spread_1;
    let _e43 = a;
    let _e46 = diffuse;
    let _e48 = firsts;
    let _e49 = (((_e41.xyz * vec3(_e43)) + _e46) + _e48);
    let _e50 = a;
    let _e55 = both;
    let _e56 = i;
    let _e57 = vec2<f32>(_e56);
    let _e64 = b;
    let _e66 = vec3<f32>(_e64);
    color = ((vec4<f32>(_e49.x, _e49.y, _e49.z, _e50) + vec4<f32>(_e55.x, _e55.y, _e57.x, _e57.y)) + vec4<f32>(_e66.x, _e66.y, _e66.z, 1f));
    return;
}

@fragment 
fn main(@location(0) spread: vec4<f32>) -> FragmentOutput {
    spread_1 = spread;
    main_1();
    let _e9 = color;
    return FragmentOutput(_e9);
}
