// GLSL has no uniformity rule for derivatives; this keeps its meaning.
diagnostic(off, derivative_uniformity);

struct Uniforms {
    ModelView: mat4x4<f32>,
    Projection: mat4x4<f32>,
    LightPosition: vec4<f32>,
    AmbientProduct: vec4<f32>,
    SpecularProduct: vec4<f32>,
    Shininess: f32,
}

struct FragmentOutput {
    @location(0) fragColor: vec4<f32>,
}

var<private> fN_1: vec3<f32>;
var<private> fPos_1: vec3<f32>;
var<private> fUV_1: vec2<f32>;
var<private> fragColor: vec4<f32>;
@group(0) @binding(1) 
var diffuseTex: texture_2d<f32>;
@group(0) @binding(2) 
var diffuseTex_sampler: sampler;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;

fn main_1() {
    var N: vec3<f32>;
    var L: vec3<f32>;
    var E: vec3<f32>;
    var H: vec3<f32>;
    var kd: vec4<f32>;
    var nl: f32;
    var local: f32;
    var s: f32;

    let _e18 = fN_1;
    N = normalize(_e18);
    let _e21 = uniforms.LightPosition;
    let _e23 = fPos_1;
    L = normalize((_e21.xyz - _e23));
    let _e27 = fPos_1;
    E = normalize(-(_e27));
    let _e31 = L;
    let _e32 = E;
    H = normalize((_e31 + _e32));
    let _e36 = fUV_1;
    let _e37 = textureSample(diffuseTex, diffuseTex_sampler, _e36);
    kd = _e37;
    let _e39 = N;
    let _e40 = L;
    nl = max(dot(_e39, _e40), 0f);
    let _e45 = nl;
    if (_e45 > 0f) {
        let _e48 = N;
        let _e49 = H;
        let _e53 = uniforms.Shininess;
        local = pow(max(dot(_e48, _e49), 0f), _e53);
    } else {
        local = 0f;
    }
    let _e57 = local;
    s = _e57;
    let _e59 = uniforms.AmbientProduct;
    let _e60 = kd;
    let _e62 = nl;
    let _e63 = kd;
    let _e66 = s;
    let _e67 = uniforms.SpecularProduct;
    fragColor = (((_e59 * _e60) + (_e62 * _e63)) + (_e66 * _e67));
    return;
}

@fragment 
fn main(@location(0) fN: vec3<f32>, @location(1) fPos: vec3<f32>, @location(2) fUV: vec2<f32>) -> FragmentOutput {
    fN_1 = fN;
    fPos_1 = fPos;
    fUV_1 = fUV;
    main_1();
    let _e31 = fragColor;
    return FragmentOutput(_e31);
}
