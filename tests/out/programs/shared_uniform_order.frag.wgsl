struct Uniforms {
    a: f32,
    b: vec3<f32>,
    m: mat4x4<f32>,
    onlyFrag: vec2<f32>,
    onlyFrag2_: vec4<f32>,
}

struct FragmentOutput {
    @location(0) fragColor: vec4<f32>,
}

var<private> fragColor: vec4<f32>;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;

fn main_1() {
    let _e11 = uniforms.b;
    let _e12 = uniforms.a;
    let _e17 = uniforms.onlyFrag;
    let _e24 = uniforms.onlyFrag2_;
    fragColor = ((vec4<f32>(_e11.x, _e11.y, _e11.z, _e12) + vec4<f32>(_e17.x, _e17.y, 0f, 0f)) + _e24);
    return;
}

@fragment 
fn main() -> FragmentOutput {
    main_1();
    let _e13 = fragColor;
    return FragmentOutput(_e13);
}
