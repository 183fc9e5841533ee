// GLSL has no uniformity rule for derivatives; this keeps its meaning.
diagnostic(off, derivative_uniformity);

struct FragmentOutput {
    @location(0) fragColor: vec4<f32>,
}

const BASE: i32 = 1i;
const LAYERS: i32 = 3i;

var<private> vUv_1: vec2<f32>;
var<private> vWorld_1: vec3<f32>;
@group(0) @binding(1) 
var uLayers_0_: texture_2d<f32>;
@group(0) @binding(2) 
var uLayers_0_sampler: sampler;
@group(0) @binding(3) 
var uLayers_1_: texture_2d<f32>;
@group(0) @binding(4) 
var uLayers_1_sampler: sampler;
@group(0) @binding(5) 
var uLayers_2_: texture_2d<f32>;
@group(0) @binding(6) 
var uLayers_2_sampler: sampler;
var<private> fragColor: vec4<f32>;

fn main_1() {
    var a: vec4<f32>;
    var b: vec4<f32>;

    let _e11 = vUv_1;
    let _e12 = textureSample(uLayers_1_, uLayers_1_sampler, _e11);
    a = _e12;
    let _e14 = vUv_1;
    let _e17 = textureSample(uLayers_2_, uLayers_2_sampler, (_e14 * 2f));
    b = _e17;
    let _e19 = a;
    let _e20 = b;
    let _e21 = vWorld_1;
    fragColor = mix(_e19, _e20, vec4(clamp(_e21.z, 0f, 1f)));
    return;
}

@fragment 
fn main(@location(0) vUv: vec2<f32>, @location(1) vWorld: vec3<f32>) -> FragmentOutput {
    vUv_1 = vUv;
    vWorld_1 = vWorld;
    main_1();
    let _e27 = fragColor;
    return FragmentOutput(_e27);
}
