struct Uniforms {
    uMVP: mat4x4<f32>,
    uAlpha: f32,
}

struct FragmentOutput {
    @location(0) fragColor: vec4<f32>,
}

var<private> fragColor: vec4<f32>;
var<private> vColor_1: vec3<f32>;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;

fn main_1() {
    let _e6 = vColor_1;
    let _e7 = uniforms.uAlpha;
    fragColor = vec4<f32>(_e6.x, _e6.y, _e6.z, _e7);
    return;
}

@fragment 
fn main(@location(0) vColor: vec3<f32>) -> FragmentOutput {
    vColor_1 = vColor;
    main_1();
    let _e11 = fragColor;
    return FragmentOutput(_e11);
}
