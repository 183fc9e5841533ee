struct Lights {
    lights: array<vec4<f32>, 4>,
    basis: mat3x4<f32>,
}

struct FragmentOutput {
    @location(0) color: vec4<f32>,
}

@group(0) @binding(0) 
var<uniform> ubo: Lights;
var<private> normal_1: vec3<f32>;
var<private> color: vec4<f32>;

fn sum(v: vec2<f32>) -> f32 {
    var v_1: vec2<f32>;
    var s: f32 = 0f;
    var i: i32 = 0i;

    v_1 = v;
    loop {
        let _e13 = i;
        if !((_e13 < i32(2u))) {
            break;
        }
        {
            let _e22 = s;
            let _e23 = i;
            let _e25 = v_1[_e23];
            s = (_e22 + _e25);
        }
        continuing {
            let _e19 = i;
            i = (_e19 + 1i);
        }
    }
    let _e27 = s;
    return _e27;
}

fn main_1() {
    var acc: vec4<f32> = vec4(0f);
    var i_1: i32 = 0i;
    var n: vec3<i32>;

    loop {
        let _e12 = i_1;
        let _e13 = i_1;
        if !((_e12 < i32(4u))) {
            break;
        }
        {
            let _e24 = acc;
            let _e25 = i_1;
            let _e28 = ubo.lights[_e25];
            acc = (_e24 + _e28);
        }
        continuing {
            let _e21 = i_1;
            i_1 = (_e21 + 1i);
        }
    }
    let _e33 = ubo;
    n = vec3<i32>(i32(3u), i32(3u), i32(4u));
    let _e45 = acc;
    let _e46 = n;
    let _e48 = n;
    let _e51 = n;
    let _e56 = normal_1;
    let _e58 = sum(_e56.xy);
    color = ((_e45 * f32(((_e46.x + _e48.y) + _e51.z))) + vec4(_e58));
    return;
}

@fragment 
fn main(@location(0) normal: vec3<f32>) -> FragmentOutput {
    normal_1 = normal;
    main_1();
    let _e12 = color;
    return FragmentOutput(_e12);
}
