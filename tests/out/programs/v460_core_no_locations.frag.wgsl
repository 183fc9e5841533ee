struct Uniforms {
    mvp: mat4x4<f32>,
    gamma: f32,
}

struct FragmentOutput {
    @location(0) outColor: vec4<f32>,
}

var<private> fragColor_1: vec3<f32>;
var<private> outColor: vec4<f32>;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;

fn main_1() {
    let _e6 = fragColor_1;
    let _e8 = uniforms.gamma;
    let _e11 = pow(_e6, vec3((1f / _e8)));
    outColor = vec4<f32>(_e11.x, _e11.y, _e11.z, 1f);
    return;
}

@fragment 
fn main(@location(0) fragColor: vec3<f32>) -> FragmentOutput {
    fragColor_1 = fragColor;
    main_1();
    let _e11 = outColor;
    return FragmentOutput(_e11);
}
