enable dual_source_blending;

struct Uniforms {
    tint: vec4<f32>,
}

struct FragmentOutput {
    @location(0) @blend_src(0) color: vec4<f32>,
    @location(0) @blend_src(1) coverage: vec4<f32>,
}

var<private> color: vec4<f32>;
var<private> coverage: vec4<f32>;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;

fn main_1() {
    let _e4 = uniforms.tint;
    color = _e4;
    let _e5 = uniforms.tint;
    coverage = vec4(_e5.w);
    return;
}

@fragment 
fn main() -> FragmentOutput {
    main_1();
    let _e7 = color;
    let _e9 = coverage;
    return FragmentOutput(_e7, _e9);
}
