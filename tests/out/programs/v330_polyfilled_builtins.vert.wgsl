struct Uniforms {
    mvp: mat4x4<f32>,
}

struct VertexOutput {
    @location(0) tint: vec4<f32>,
    @builtin(position) gl_Position: vec4<f32>,
}

var<private> p_1: vec4<f32>;
var<private> n_1: vec3<f32>;
var<private> tint: vec4<f32>;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;
var<private> gl_Position: vec4<f32>;

fn glint_outerProduct(c: vec2<f32>, r: vec2<f32>) -> mat2x2<f32> {
    var c_1: vec2<f32>;
    var r_1: vec2<f32>;

    c_1 = c;
    r_1 = r;
    let _e4 = c_1;
    let _e7 = r_1.x;
    let _e8 = (_e4 * _e7);
    let _e9 = c_1;
    let _e12 = r_1.y;
    let _e13 = (_e9 * _e12);
    return mat2x2<f32>(vec2<f32>(_e8.x, _e8.y), vec2<f32>(_e13.x, _e13.y));
}

fn glint_outerProduct_1(c_2: vec2<f32>, r_2: vec3<f32>) -> mat3x2<f32> {
    var c_3: vec2<f32>;
    var r_3: vec3<f32>;

    c_3 = c_2;
    r_3 = r_2;
    let _e4 = c_3;
    let _e7 = r_3.x;
    let _e8 = (_e4 * _e7);
    let _e9 = c_3;
    let _e12 = r_3.y;
    let _e13 = (_e9 * _e12);
    let _e14 = c_3;
    let _e17 = r_3.z;
    let _e18 = (_e14 * _e17);
    return mat3x2<f32>(vec2<f32>(_e8.x, _e8.y), vec2<f32>(_e13.x, _e13.y), vec2<f32>(_e18.x, _e18.y));
}

fn glint_outerProduct_2(c_4: vec2<f32>, r_4: vec4<f32>) -> mat4x2<f32> {
    var c_5: vec2<f32>;
    var r_5: vec4<f32>;

    c_5 = c_4;
    r_5 = r_4;
    let _e4 = c_5;
    let _e7 = r_5.x;
    let _e8 = (_e4 * _e7);
    let _e9 = c_5;
    let _e12 = r_5.y;
    let _e13 = (_e9 * _e12);
    let _e14 = c_5;
    let _e17 = r_5.z;
    let _e18 = (_e14 * _e17);
    let _e19 = c_5;
    let _e22 = r_5.w;
    let _e23 = (_e19 * _e22);
    return mat4x2<f32>(vec2<f32>(_e8.x, _e8.y), vec2<f32>(_e13.x, _e13.y), vec2<f32>(_e18.x, _e18.y), vec2<f32>(_e23.x, _e23.y));
}

fn glint_outerProduct_3(c_6: vec3<f32>, r_6: vec2<f32>) -> mat2x3<f32> {
    var c_7: vec3<f32>;
    var r_7: vec2<f32>;

    c_7 = c_6;
    r_7 = r_6;
    let _e4 = c_7;
    let _e7 = r_7.x;
    let _e8 = (_e4 * _e7);
    let _e9 = c_7;
    let _e12 = r_7.y;
    let _e13 = (_e9 * _e12);
    return mat2x3<f32>(vec3<f32>(_e8.x, _e8.y, _e8.z), vec3<f32>(_e13.x, _e13.y, _e13.z));
}

fn glint_outerProduct_4(c_8: vec3<f32>, r_8: vec3<f32>) -> mat3x3<f32> {
    var c_9: vec3<f32>;
    var r_9: vec3<f32>;

    c_9 = c_8;
    r_9 = r_8;
    let _e4 = c_9;
    let _e7 = r_9.x;
    let _e8 = (_e4 * _e7);
    let _e9 = c_9;
    let _e12 = r_9.y;
    let _e13 = (_e9 * _e12);
    let _e14 = c_9;
    let _e17 = r_9.z;
    let _e18 = (_e14 * _e17);
    return mat3x3<f32>(vec3<f32>(_e8.x, _e8.y, _e8.z), vec3<f32>(_e13.x, _e13.y, _e13.z), vec3<f32>(_e18.x, _e18.y, _e18.z));
}

fn glint_outerProduct_5(c_10: vec3<f32>, r_10: vec4<f32>) -> mat4x3<f32> {
    var c_11: vec3<f32>;
    var r_11: vec4<f32>;

    c_11 = c_10;
    r_11 = r_10;
    let _e4 = c_11;
    let _e7 = r_11.x;
    let _e8 = (_e4 * _e7);
    let _e9 = c_11;
    let _e12 = r_11.y;
    let _e13 = (_e9 * _e12);
    let _e14 = c_11;
    let _e17 = r_11.z;
    let _e18 = (_e14 * _e17);
    let _e19 = c_11;
    let _e22 = r_11.w;
    let _e23 = (_e19 * _e22);
    return mat4x3<f32>(vec3<f32>(_e8.x, _e8.y, _e8.z), vec3<f32>(_e13.x, _e13.y, _e13.z), vec3<f32>(_e18.x, _e18.y, _e18.z), vec3<f32>(_e23.x, _e23.y, _e23.z));
}

fn glint_outerProduct_6(c_12: vec4<f32>, r_12: vec2<f32>) -> mat2x4<f32> {
    var c_13: vec4<f32>;
    var r_13: vec2<f32>;

    c_13 = c_12;
    r_13 = r_12;
    let _e4 = c_13;
    let _e7 = r_13.x;
    let _e8 = (_e4 * _e7);
    let _e9 = c_13;
    let _e12 = r_13.y;
    let _e13 = (_e9 * _e12);
    return mat2x4<f32>(vec4<f32>(_e8.x, _e8.y, _e8.z, _e8.w), vec4<f32>(_e13.x, _e13.y, _e13.z, _e13.w));
}

fn glint_outerProduct_7(c_14: vec4<f32>, r_14: vec3<f32>) -> mat3x4<f32> {
    var c_15: vec4<f32>;
    var r_15: vec3<f32>;

    c_15 = c_14;
    r_15 = r_14;
    let _e4 = c_15;
    let _e7 = r_15.x;
    let _e8 = (_e4 * _e7);
    let _e9 = c_15;
    let _e12 = r_15.y;
    let _e13 = (_e9 * _e12);
    let _e14 = c_15;
    let _e17 = r_15.z;
    let _e18 = (_e14 * _e17);
    return mat3x4<f32>(vec4<f32>(_e8.x, _e8.y, _e8.z, _e8.w), vec4<f32>(_e13.x, _e13.y, _e13.z, _e13.w), vec4<f32>(_e18.x, _e18.y, _e18.z, _e18.w));
}

fn glint_outerProduct_8(c_16: vec4<f32>, r_16: vec4<f32>) -> mat4x4<f32> {
    var c_17: vec4<f32>;
    var r_17: vec4<f32>;

    c_17 = c_16;
    r_17 = r_16;
    let _e4 = c_17;
    let _e7 = r_17.x;
    let _e8 = (_e4 * _e7);
    let _e9 = c_17;
    let _e12 = r_17.y;
    let _e13 = (_e9 * _e12);
    let _e14 = c_17;
    let _e17 = r_17.z;
    let _e18 = (_e14 * _e17);
    let _e19 = c_17;
    let _e22 = r_17.w;
    let _e23 = (_e19 * _e22);
    return mat4x4<f32>(vec4<f32>(_e8.x, _e8.y, _e8.z, _e8.w), vec4<f32>(_e13.x, _e13.y, _e13.z, _e13.w), vec4<f32>(_e18.x, _e18.y, _e18.z, _e18.w), vec4<f32>(_e23.x, _e23.y, _e23.z, _e23.w));
}

fn glint_matrixCompMult(a: mat2x2<f32>, b: mat2x2<f32>) -> mat2x2<f32> {
    var a_1: mat2x2<f32>;
    var b_1: mat2x2<f32>;

    a_1 = a;
    b_1 = b;
    let _e6 = a_1[0];
    let _e9 = b_1[0];
    let _e10 = (_e6 * _e9);
    let _e13 = a_1[1];
    let _e16 = b_1[1];
    let _e17 = (_e13 * _e16);
    return mat2x2<f32>(vec2<f32>(_e10.x, _e10.y), vec2<f32>(_e17.x, _e17.y));
}

fn glint_matrixCompMult_1(a_2: mat3x3<f32>, b_2: mat3x3<f32>) -> mat3x3<f32> {
    var a_3: mat3x3<f32>;
    var b_3: mat3x3<f32>;

    a_3 = a_2;
    b_3 = b_2;
    let _e6 = a_3[0];
    let _e9 = b_3[0];
    let _e10 = (_e6 * _e9);
    let _e13 = a_3[1];
    let _e16 = b_3[1];
    let _e17 = (_e13 * _e16);
    let _e20 = a_3[2];
    let _e23 = b_3[2];
    let _e24 = (_e20 * _e23);
    return mat3x3<f32>(vec3<f32>(_e10.x, _e10.y, _e10.z), vec3<f32>(_e17.x, _e17.y, _e17.z), vec3<f32>(_e24.x, _e24.y, _e24.z));
}

fn glint_matrixCompMult_2(a_4: mat4x4<f32>, b_4: mat4x4<f32>) -> mat4x4<f32> {
    var a_5: mat4x4<f32>;
    var b_5: mat4x4<f32>;

    a_5 = a_4;
    b_5 = b_4;
    let _e6 = a_5[0];
    let _e9 = b_5[0];
    let _e10 = (_e6 * _e9);
    let _e13 = a_5[1];
    let _e16 = b_5[1];
    let _e17 = (_e13 * _e16);
    let _e20 = a_5[2];
    let _e23 = b_5[2];
    let _e24 = (_e20 * _e23);
    let _e27 = a_5[3];
    let _e30 = b_5[3];
    let _e31 = (_e27 * _e30);
    return mat4x4<f32>(vec4<f32>(_e10.x, _e10.y, _e10.z, _e10.w), vec4<f32>(_e17.x, _e17.y, _e17.z, _e17.w), vec4<f32>(_e24.x, _e24.y, _e24.z, _e24.w), vec4<f32>(_e31.x, _e31.y, _e31.z, _e31.w));
}

fn glint_matrixCompMult_3(a_6: mat2x3<f32>, b_6: mat2x3<f32>) -> mat2x3<f32> {
    var a_7: mat2x3<f32>;
    var b_7: mat2x3<f32>;

    a_7 = a_6;
    b_7 = b_6;
    let _e6 = a_7[0];
    let _e9 = b_7[0];
    let _e10 = (_e6 * _e9);
    let _e13 = a_7[1];
    let _e16 = b_7[1];
    let _e17 = (_e13 * _e16);
    return mat2x3<f32>(vec3<f32>(_e10.x, _e10.y, _e10.z), vec3<f32>(_e17.x, _e17.y, _e17.z));
}

fn glint_matrixCompMult_4(a_8: mat2x4<f32>, b_8: mat2x4<f32>) -> mat2x4<f32> {
    var a_9: mat2x4<f32>;
    var b_9: mat2x4<f32>;

    a_9 = a_8;
    b_9 = b_8;
    let _e6 = a_9[0];
    let _e9 = b_9[0];
    let _e10 = (_e6 * _e9);
    let _e13 = a_9[1];
    let _e16 = b_9[1];
    let _e17 = (_e13 * _e16);
    return mat2x4<f32>(vec4<f32>(_e10.x, _e10.y, _e10.z, _e10.w), vec4<f32>(_e17.x, _e17.y, _e17.z, _e17.w));
}

fn glint_matrixCompMult_5(a_10: mat3x2<f32>, b_10: mat3x2<f32>) -> mat3x2<f32> {
    var a_11: mat3x2<f32>;
    var b_11: mat3x2<f32>;

    a_11 = a_10;
    b_11 = b_10;
    let _e6 = a_11[0];
    let _e9 = b_11[0];
    let _e10 = (_e6 * _e9);
    let _e13 = a_11[1];
    let _e16 = b_11[1];
    let _e17 = (_e13 * _e16);
    let _e20 = a_11[2];
    let _e23 = b_11[2];
    let _e24 = (_e20 * _e23);
    return mat3x2<f32>(vec2<f32>(_e10.x, _e10.y), vec2<f32>(_e17.x, _e17.y), vec2<f32>(_e24.x, _e24.y));
}

fn glint_matrixCompMult_6(a_12: mat3x4<f32>, b_12: mat3x4<f32>) -> mat3x4<f32> {
    var a_13: mat3x4<f32>;
    var b_13: mat3x4<f32>;

    a_13 = a_12;
    b_13 = b_12;
    let _e6 = a_13[0];
    let _e9 = b_13[0];
    let _e10 = (_e6 * _e9);
    let _e13 = a_13[1];
    let _e16 = b_13[1];
    let _e17 = (_e13 * _e16);
    let _e20 = a_13[2];
    let _e23 = b_13[2];
    let _e24 = (_e20 * _e23);
    return mat3x4<f32>(vec4<f32>(_e10.x, _e10.y, _e10.z, _e10.w), vec4<f32>(_e17.x, _e17.y, _e17.z, _e17.w), vec4<f32>(_e24.x, _e24.y, _e24.z, _e24.w));
}

fn glint_matrixCompMult_7(a_14: mat4x2<f32>, b_14: mat4x2<f32>) -> mat4x2<f32> {
    var a_15: mat4x2<f32>;
    var b_15: mat4x2<f32>;

    a_15 = a_14;
    b_15 = b_14;
    let _e6 = a_15[0];
    let _e9 = b_15[0];
    let _e10 = (_e6 * _e9);
    let _e13 = a_15[1];
    let _e16 = b_15[1];
    let _e17 = (_e13 * _e16);
    let _e20 = a_15[2];
    let _e23 = b_15[2];
    let _e24 = (_e20 * _e23);
    let _e27 = a_15[3];
    let _e30 = b_15[3];
    let _e31 = (_e27 * _e30);
    return mat4x2<f32>(vec2<f32>(_e10.x, _e10.y), vec2<f32>(_e17.x, _e17.y), vec2<f32>(_e24.x, _e24.y), vec2<f32>(_e31.x, _e31.y));
}

fn glint_matrixCompMult_8(a_16: mat4x3<f32>, b_16: mat4x3<f32>) -> mat4x3<f32> {
    var a_17: mat4x3<f32>;
    var b_17: mat4x3<f32>;

    a_17 = a_16;
    b_17 = b_16;
    let _e6 = a_17[0];
    let _e9 = b_17[0];
    let _e10 = (_e6 * _e9);
    let _e13 = a_17[1];
    let _e16 = b_17[1];
    let _e17 = (_e13 * _e16);
    let _e20 = a_17[2];
    let _e23 = b_17[2];
    let _e24 = (_e20 * _e23);
    let _e27 = a_17[3];
    let _e30 = b_17[3];
    let _e31 = (_e27 * _e30);
    return mat4x3<f32>(vec3<f32>(_e10.x, _e10.y, _e10.z), vec3<f32>(_e17.x, _e17.y, _e17.z), vec3<f32>(_e24.x, _e24.y, _e24.z), vec3<f32>(_e31.x, _e31.y, _e31.z));
}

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
    var nn: mat3x3<f32>;
    var scale: mat4x4<f32>;
    var side: mat2x3<f32>;

    let _e5 = n_1;
    let _e6 = n_1;
    let _e7 = glint_outerProduct_4(_e5, _e6);
    nn = _e7;
    let _e9 = uniforms.mvp;
    let _e17 = glint_matrixCompMult_2(_e9, mat4x4<f32>(vec4<f32>(2f, 0f, 0f, 0f), vec4<f32>(0f, 2f, 0f, 0f), vec4<f32>(0f, 0f, 2f, 0f), vec4<f32>(0f, 0f, 0f, 2f)));
    scale = _e17;
    let _e19 = n_1;
    let _e20 = p_1;
    let _e22 = glint_outerProduct_3(_e19, _e20.xy);
    side = _e22;
    let _e26 = nn[0];
    let _e29 = side[1];
    let _e30 = (_e26 + _e29);
    tint = vec4<f32>(_e30.x, _e30.y, _e30.z, 1f);
    let _e36 = p_1;
    let _e37 = glint_isnan_3(_e36);
    let _e39 = p_1;
    let _e41 = glint_isinf(_e39.w);
    if (any(_e37) || _e41) {
        tint = vec4<f32>(1f, 0f, 1f, 1f);
    }
    let _e49 = scale;
    let _e50 = p_1;
    gl_Position = (_e49 * _e50);
    let _e53 = gl_Position;
    let _e55 = gl_Position;
    gl_Position.z = ((_e53.z + _e55.w) * 0.5f);
    return;
}

@vertex 
fn main(@location(0) p: vec4<f32>, @location(1) n: vec3<f32>) -> VertexOutput {
    p_1 = p;
    n_1 = n;
    main_1();
    let _e13 = tint;
    let _e15 = gl_Position;
    return VertexOutput(_e13, _e15);
}
