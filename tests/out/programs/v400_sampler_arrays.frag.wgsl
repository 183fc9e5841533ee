// GLSL has no uniformity rule for derivatives; this keeps its meaning.
diagnostic(off, derivative_uniformity);

struct Uniforms {
    uMvp: mat4x4<f32>,
    uLightSpace: array<mat4x4<f32>, 3>,
    uSplits: array<vec4<f32>, 3>,
    uBlend: f32,
}

struct FragmentOutput {
    @location(0) fragColor: vec4<f32>,
}

const LAYERS: i32 = 2i;

var<private> vUv_1: vec2<f32>;
var<private> vWorld_1: vec3<f32>;
@group(0) @binding(1) 
var uShadow_0_: texture_depth_2d;
@group(0) @binding(2) 
var uShadow_0_sampler: sampler_comparison;
@group(0) @binding(3) 
var uShadow_1_: texture_depth_2d;
@group(0) @binding(4) 
var uShadow_1_sampler: sampler_comparison;
@group(0) @binding(5) 
var uShadow_2_: texture_depth_2d;
@group(0) @binding(6) 
var uShadow_2_sampler: sampler_comparison;
@group(0) @binding(7) 
var uLayers_0_: texture_2d<f32>;
@group(0) @binding(8) 
var uLayers_0_sampler: sampler;
@group(0) @binding(9) 
var uLayers_1_: texture_2d<f32>;
@group(0) @binding(10) 
var uLayers_1_sampler: sampler;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;
var<private> fragColor: vec4<f32>;

fn glint_at_uSplits(i: i32) -> f32 {
    var i_1: i32;

    i_1 = i;
    let _e23 = i_1;
    let _e25 = uniforms.uSplits[_e23];
    return _e25.x;
}

fn shadow(cascade: i32) -> f32 {
    var cascade_1: i32;
    var p: vec4<f32>;
    var q: vec3<f32>;
    var local: f32;
    var local_1: f32;

    cascade_1 = cascade;
    let _e24 = cascade_1;
    let _e26 = uniforms.uLightSpace[_e24];
    let _e27 = vWorld_1;
    p = (_e26 * vec4<f32>(_e27.x, _e27.y, _e27.z, 1f));
    let _e35 = p;
    let _e37 = p;
    q = (((_e35.xyz / vec3(_e37.w)) * 0.5f) + vec3(0.5f));
    let _e47 = cascade_1;
    if (i32(_e47) == 0i) {
        let _e51 = q;
        let _e54 = textureSampleCompare(uShadow_0_, uShadow_0_sampler, _e51.xy, _e51.z);
        local_1 = _e54;
    } else {
        let _e55 = cascade_1;
        if (i32(_e55) == 1i) {
            let _e59 = q;
            let _e62 = textureSampleCompare(uShadow_1_, uShadow_1_sampler, _e59.xy, _e59.z);
            local = _e62;
        } else {
            let _e63 = q;
            let _e66 = textureSampleCompare(uShadow_2_, uShadow_2_sampler, _e63.xy, _e63.z);
            local = _e66;
        }
        let _e68 = local;
        local_1 = _e68;
    }
    let _e70 = local_1;
    return _e70;
}

fn main_1() {
    var lit: f32 = 1f;
    var i_2: i32 = 0i;
    var base: vec4<f32>;

    loop {
        let _e26 = i_2;
        if !((_e26 < 3i)) {
            break;
        }
        {
            let _e33 = vWorld_1;
            let _e35 = i_2;
            let _e37 = glint_at_uSplits(i32(_e35));
            if (_e33.z < _e37) {
                {
                    let _e39 = i_2;
                    let _e40 = shadow(_e39);
                    lit = _e40;
                    break;
                }
            }
        }
        continuing {
            let _e30 = i_2;
            i_2 = (_e30 + 1i);
        }
    }
    let _e41 = vUv_1;
    let _e42 = textureSample(uLayers_0_, uLayers_0_sampler, _e41);
    let _e43 = vUv_1;
    let _e46 = textureSample(uLayers_1_, uLayers_1_sampler, (_e43 * 2f));
    let _e47 = uniforms.uBlend;
    base = mix(_e42, _e46, vec4(_e47));
    let _e51 = base;
    let _e53 = lit;
    let _e54 = (_e51.xyz * _e53);
    let _e55 = base;
    fragColor = vec4<f32>(_e54.x, _e54.y, _e54.z, _e55.w);
    return;
}

@fragment 
fn main(@location(0) vUv: vec2<f32>, @location(1) vWorld: vec3<f32>) -> FragmentOutput {
    vUv_1 = vUv;
    vWorld_1 = vWorld;
    main_1();
    let _e41 = fragColor;
    return FragmentOutput(_e41);
}
