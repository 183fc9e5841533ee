struct Uniforms {
    tint: vec4<f32>,
}

struct FragmentOutput {
    @location(0) color: vec4<f32>,
}

var<private> color: vec4<f32>;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;

fn main_1() {
    let _e3 = uniforms.tint;
    color = _e3;
    return;
}

@fragment 
fn main() -> FragmentOutput {
    main_1();
    let _e5 = color;
    return FragmentOutput(_e5);
}
