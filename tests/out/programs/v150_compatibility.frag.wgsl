// GLSL has no uniformity rule for derivatives; this keeps its meaning.
diagnostic(off, derivative_uniformity);

struct FragmentOutput {
    @location(0) fragColor: vec4<f32>,
}

var<private> fragColor: vec4<f32>;
var<private> c_1: vec4<f32>;
@group(0) @binding(1) 
var t: texture_2d<f32>;
@group(0) @binding(2) 
var t_sampler: sampler;

fn main_1() {
    let _e4 = c_1;
    let _e7 = textureSample(t, t_sampler, vec2(0.5f));
    fragColor = (_e4 * _e7);
    return;
}

@fragment 
fn main(@location(0) c: vec4<f32>) -> FragmentOutput {
    c_1 = c;
    main_1();
    let _e11 = fragColor;
    return FragmentOutput(_e11);
}
