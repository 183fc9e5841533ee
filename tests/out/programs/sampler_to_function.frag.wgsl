// GLSL has no uniformity rule for derivatives; this keeps its meaning.
diagnostic(off, derivative_uniformity);

struct FragmentOutput {
    @location(0) fragColor: vec4<f32>,
}

var<private> fragColor: vec4<f32>;
var<private> uv_1: vec2<f32>;
@group(0) @binding(0) 
var base: texture_2d<f32>;
@group(0) @binding(1) 
var base_sampler: sampler;
@group(0) @binding(2) 
var detail: texture_2d<f32>;
@group(0) @binding(3) 
var detail_sampler: sampler;

fn blur(tex: texture_2d<f32>, tex_sampler: sampler, at: vec2<f32>, r: f32) -> vec4<f32> {
    var at_1: vec2<f32>;
    var r_1: f32;

    at_1 = at;
    r_1 = r;
    let _e12 = at_1;
    let _e13 = r_1;
    let _e17 = textureSample(tex, tex_sampler, (_e12 + vec2<f32>(_e13, 0f)));
    let _e18 = at_1;
    let _e19 = r_1;
    let _e23 = textureSample(tex, tex_sampler, (_e18 - vec2<f32>(_e19, 0f)));
    return ((_e17 + _e23) * 0.5f);
}

fn sample3_(tex_1: texture_2d<f32>, tex_sampler_1: sampler, at_2: vec2<f32>) -> vec4<f32> {
    var at_3: vec2<f32>;

    at_3 = at_2;
    let _e10 = at_3;
    let _e12 = blur(tex_1, tex_sampler_1, _e10, 1f);
    let _e13 = at_3;
    let _e14 = textureSample(tex_1, tex_sampler_1, _e13);
    return (_e12 + _e14);
}

fn main_1() {
    let _e6 = uv_1;
    let _e7 = sample3_(base, base_sampler, _e6);
    let _e8 = uv_1;
    let _e11 = sample3_(detail, detail_sampler, (_e8 * 4f));
    fragColor = (_e7 * _e11);
    return;
}

@fragment 
fn main(@location(0) uv: vec2<f32>) -> FragmentOutput {
    uv_1 = uv;
    main_1();
    let _e15 = fragColor;
    return FragmentOutput(_e15);
}
