struct Uniforms {
    k: f32,
}

struct FragmentOutput {
    @location(0) color: vec4<f32>,
}

var<private> c_1: vec4<f32>;
var<private> color: vec4<f32>;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;

fn weight(v: vec4<f32>, s: f32) -> f32 {
    var v_1: vec4<f32>;
    var s_1: f32;

    v_1 = v;
    s_1 = s;
    let _e8 = v_1;
    let _e9 = s_1;
    return dot(_e8, vec4(_e9));
}

fn pick(x: f32) -> vec3<f32> {
    var x_1: f32;
    var glint_undefined: vec3<f32>;

    x_1 = x;
    let _e6 = x_1;
    if (_e6 > 0.5f) {
        return vec3<f32>(1f, 0f, 0f);
    } else {
        let _e13 = x_1;
        if (_e13 > 0.25f) {
            return vec3<f32>(0f, 1f, 0f);
        }
    }
    {
        let _e21 = glint_undefined;
        return _e21;
    }
}

fn shade(x_2: f32) -> vec3<f32> {
    var x_3: f32;
    var glint_undefined_1: vec3<f32>;

    x_3 = x_2;
    let _e6 = x_3;
    if (_e6 > 0.75f) {
        return vec3<f32>(0f, 0f, 1f);
    }
    if true {
        discard;
    }
    {
        let _e15 = glint_undefined_1;
        return _e15;
    }
}

fn main_1() {
    let _e4 = uniforms.k;
    let _e5 = pick(_e4);
    let _e6 = uniforms.k;
    let _e7 = shade(_e6);
    let _e9 = c_1;
    let _e10 = uniforms.k;
    let _e11 = weight(_e9, _e10);
    let _e12 = ((_e5 + _e7) * _e11);
    color = vec4<f32>(_e12.x, _e12.y, _e12.z, 1f);
    return;
}

@fragment 
fn main(@location(0) c: vec4<f32>) -> FragmentOutput {
    c_1 = c;
    main_1();
    let _e9 = color;
    return FragmentOutput(_e9);
}
