// GLSL has no uniformity rule for derivatives; this keeps its meaning.
diagnostic(off, derivative_uniformity);

struct Light {
    position: vec3<f32>,
    color: vec3<f32>,
    lightSpace: mat4x4<f32>,
}

struct Uniforms {
    uModel: mat4x4<f32>,
    uViewProjection: mat4x4<f32>,
    lights: array<Light, 2>,
    uAmbient: vec3<f32>,
}

struct FragmentOutput {
    @location(0) fragColor: vec4<f32>,
}

@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;
@group(0) @binding(1) 
var lights_shadowMap_0_: texture_depth_2d;
@group(0) @binding(2) 
var lights_shadowMap_0_sampler: sampler_comparison;
@group(0) @binding(3) 
var lights_shadowMap_1_: texture_depth_2d;
@group(0) @binding(4) 
var lights_shadowMap_1_sampler: sampler_comparison;
var<private> vWorld_1: vec3<f32>;
var<private> vNormal_1: vec3<f32>;
var<private> fragColor: vec4<f32>;

fn visibility(i: i32) -> f32 {
    var i_1: i32;
    var p: vec4<f32>;
    var q: vec3<f32>;
    var local: f32;

    i_1 = i;
    let _e17 = i_1;
    let _e19 = uniforms.lights[_e17];
    let _e21 = vWorld_1;
    p = (_e19.lightSpace * vec4<f32>(_e21.x, _e21.y, _e21.z, 1f));
    let _e29 = p;
    let _e31 = p;
    q = (((_e29.xyz / vec3(_e31.w)) * 0.5f) + vec3(0.5f));
    let _e41 = i_1;
    if (i32(_e41) == 0i) {
        let _e45 = q;
        let _e48 = textureSampleCompare(lights_shadowMap_0_, lights_shadowMap_0_sampler, _e45.xy, _e45.z);
        local = _e48;
    } else {
        let _e49 = q;
        let _e52 = textureSampleCompare(lights_shadowMap_1_, lights_shadowMap_1_sampler, _e49.xy, _e49.z);
        local = _e52;
    }
    let _e54 = local;
    return _e54;
}

fn main_1() {
    var n: vec3<f32>;
    var c: vec3<f32>;
    var i_2: i32 = 0i;
    var l: vec3<f32>;

    let _e15 = vNormal_1;
    n = normalize(_e15);
    let _e18 = uniforms.uAmbient;
    c = _e18;
    loop {
        let _e22 = i_2;
        if !((_e22 < 2i)) {
            break;
        }
        {
            let _e29 = i_2;
            let _e31 = uniforms.lights[_e29];
            let _e33 = vWorld_1;
            l = normalize((_e31.position - _e33));
            let _e37 = c;
            let _e38 = i_2;
            let _e40 = uniforms.lights[_e38];
            let _e42 = n;
            let _e43 = l;
            let _e48 = i_2;
            let _e49 = visibility(_e48);
            c = (_e37 + ((_e40.color * max(dot(_e42, _e43), 0f)) * _e49));
        }
        continuing {
            let _e26 = i_2;
            i_2 = (_e26 + 1i);
        }
    }
    let _e52 = c;
    fragColor = vec4<f32>(_e52.x, _e52.y, _e52.z, 1f);
    return;
}

@fragment 
fn main(@location(0) vWorld: vec3<f32>, @location(1) vNormal: vec3<f32>) -> FragmentOutput {
    vWorld_1 = vWorld;
    vNormal_1 = vNormal;
    main_1();
    let _e27 = fragColor;
    return FragmentOutput(_e27);
}
