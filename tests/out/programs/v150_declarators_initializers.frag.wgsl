struct Uniforms {
    a: f32,
    b: f32,
    c: f32,
    dir: vec3<f32>,
    count: i32,
    tint: vec4<f32>,
}

struct FragmentOutput {
    @location(0) fragColor: vec4<f32>,
}

var<private> fragColor: vec4<f32>;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;

fn main_1() {
    let _e13 = uniforms.tint;
    fragColor = _e13;
    return;
}

@fragment 
fn main() -> FragmentOutput {
    main_1();
    let _e15 = fragColor;
    return FragmentOutput(_e15);
}
