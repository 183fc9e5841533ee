// GLSL has no uniformity rule for derivatives; this keeps its meaning.
diagnostic(off, derivative_uniformity);

struct Params {
    samplerIndex: i32,
    lodBias: f32,
}

struct FragmentOutput {
    @location(0) outColor: vec4<f32>,
}

@group(0) @binding(0) 
var textures_0_: texture_2d<f32>;
@group(0) @binding(1) 
var textures_1_: texture_2d<f32>;
@group(0) @binding(2) 
var samplers_0_: sampler;
@group(0) @binding(3) 
var samplers_1_: sampler;
@group(0) @binding(4) 
var samplers_2_: sampler;
@group(0) @binding(5) 
var<uniform> params: Params;
var<private> inUV_1: vec2<f32>;
var<private> inTexture_1: i32;
var<private> outColor: vec4<f32>;

fn main_1() {
    var local: vec4<f32>;
    var local_1: vec4<f32>;
    var local_2: vec4<f32>;
    var local_3: vec4<f32>;
    var local_4: vec4<f32>;

    let _e13 = inTexture_1;
    if (i32(_e13) == 0i) {
        let _e17 = params;
        if (i32(_e17.samplerIndex) == 0i) {
            let _e22 = inUV_1;
            let _e23 = params;
            let _e25 = textureSampleBias(textures_0_, samplers_0_, _e22, _e23.lodBias);
            local_1 = _e25;
        } else {
            let _e26 = params;
            if (i32(_e26.samplerIndex) == 1i) {
                let _e31 = inUV_1;
                let _e32 = params;
                let _e34 = textureSampleBias(textures_0_, samplers_1_, _e31, _e32.lodBias);
                local = _e34;
            } else {
                let _e35 = inUV_1;
                let _e36 = params;
                let _e38 = textureSampleBias(textures_0_, samplers_2_, _e35, _e36.lodBias);
                local = _e38;
            }
            let _e40 = local;
            local_1 = _e40;
        }
        let _e42 = local_1;
        local_4 = _e42;
    } else {
        let _e43 = params;
        if (i32(_e43.samplerIndex) == 0i) {
            let _e48 = inUV_1;
            let _e49 = params;
            let _e51 = textureSampleBias(textures_1_, samplers_0_, _e48, _e49.lodBias);
            local_3 = _e51;
        } else {
            let _e52 = params;
            if (i32(_e52.samplerIndex) == 1i) {
                let _e57 = inUV_1;
                let _e58 = params;
                let _e60 = textureSampleBias(textures_1_, samplers_1_, _e57, _e58.lodBias);
                local_2 = _e60;
            } else {
                let _e61 = inUV_1;
                let _e62 = params;
                let _e64 = textureSampleBias(textures_1_, samplers_2_, _e61, _e62.lodBias);
                local_2 = _e64;
            }
            let _e66 = local_2;
            local_3 = _e66;
        }
        let _e68 = local_3;
        local_4 = _e68;
    }
    let _e70 = local_4;
    outColor = _e70;
    return;
}

@fragment 
fn main(@location(0) inUV: vec2<f32>, @location(1) @interpolate(flat) inTexture: i32) -> FragmentOutput {
    inUV_1 = inUV;
    inTexture_1 = inTexture;
    main_1();
    let _e26 = outColor;
    return FragmentOutput(_e26);
}
