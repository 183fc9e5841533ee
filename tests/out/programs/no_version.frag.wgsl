struct Uniforms {
    tint: vec4<f32>,
}

struct FragmentOutput {
    @location(0) fragColor: vec4<f32>,
}

var<private> fragColor: vec4<f32>;
var<private> uv_1: vec2<f32>;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;

fn main_1() {
    let _e4 = uv_1;
    let _e10 = uniforms.tint;
    fragColor = (vec4<f32>(_e4.x, _e4.y, 0f, 1f) * _e10);
    return;
}

@fragment 
fn main(@location(0) uv: vec2<f32>) -> FragmentOutput {
    uv_1 = uv;
    main_1();
    let _e9 = fragColor;
    return FragmentOutput(_e9);
}
