struct Uniforms {
    used: vec4<f32>,
    unusedVert: vec4<f32>,
    unusedScale: f32,
    unusedFrag: vec3<f32>,
}

struct FragmentOutput {
    @location(0) fragColor: vec4<f32>,
}

var<private> fragColor: vec4<f32>;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;

fn main_1() {
    fragColor = vec4(1f);
    return;
}

@fragment 
fn main() -> FragmentOutput {
    main_1();
    let _e11 = fragColor;
    return FragmentOutput(_e11);
}
