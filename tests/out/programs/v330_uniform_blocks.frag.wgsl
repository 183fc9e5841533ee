struct Object {
    model: mat4x4<f32>,
    tint: vec4<f32>,
}

struct Uniforms {
    time: f32,
}

struct FragmentOutput {
    @location(0) frag: vec4<f32>,
}

@group(0) @binding(2) 
var<uniform> object: Object;
var<private> vTint_1: vec4<f32>;
var<private> frag: vec4<f32>;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;

fn main_1() {
    let _e9 = vTint_1;
    let _e10 = object;
    let _e12 = uniforms.time;
    frag = (_e9 + (_e10.tint * sin(_e12)));
    return;
}

@fragment 
fn main(@location(0) vTint: vec4<f32>) -> FragmentOutput {
    vTint_1 = vTint;
    main_1();
    let _e14 = frag;
    return FragmentOutput(_e14);
}
