struct Uniforms {
    albedo: vec4<f32>,
}

struct FragmentOutput {
    @location(0) fragData0_: vec4<f32>,
    @location(1) fragData1_: vec4<f32>,
}

var<private> fragData0_: vec4<f32>;
var<private> fragData1_: vec4<f32>;
var<private> n_1: vec3<f32>;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;

fn main_1() {
    let _e5 = uniforms.albedo;
    fragData0_ = _e5;
    let _e6 = n_1;
    let _e12 = ((normalize(_e6) * 0.5f) + vec3(0.5f));
    fragData1_ = vec4<f32>(_e12.x, _e12.y, _e12.z, 1f);
    return;
}

@fragment 
fn main(@location(0) n: vec3<f32>) -> FragmentOutput {
    n_1 = n;
    main_1();
    let _e11 = fragData0_;
    let _e13 = fragData1_;
    return FragmentOutput(_e11, _e13);
}
