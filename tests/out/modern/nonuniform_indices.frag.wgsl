// GLSL has no uniformity rule for derivatives; this keeps its meaning.
diagnostic(off, derivative_uniformity);

struct FragmentOutput {
    @location(0) outColor: vec4<f32>,
}

@group(0) @binding(0) 
var textures_0_: texture_2d<f32>;
@group(0) @binding(7) 
var textures_0_sampler: sampler;
@group(0) @binding(1) 
var textures_1_: texture_2d<f32>;
@group(0) @binding(8) 
var textures_1_sampler: sampler;
@group(0) @binding(2) 
var textures_2_: texture_2d<f32>;
@group(0) @binding(9) 
var textures_2_sampler: sampler;
@group(0) @binding(3) 
var textures_3_: texture_2d<f32>;
@group(0) @binding(10) 
var textures_3_sampler: sampler;
@group(0) @binding(4) 
var images_0_: texture_2d<f32>;
@group(0) @binding(5) 
var images_1_: texture_2d<f32>;
@group(0) @binding(6) 
var linear: sampler;
var<private> inIndex_1: i32;
var<private> inUV_1: vec2<f32>;
var<private> outColor: vec4<f32>;

fn main_1() {
    var i: i32;
    var local: vec4<f32>;
    var local_1: vec4<f32>;
    var local_2: vec4<f32>;
    var local_3: vec4<f32>;

    let _e14 = inIndex_1;
    i = (_e14 & 3i);
    let _e18 = i;
    if (i32(_e18) == 0i) {
        let _e22 = inUV_1;
        let _e23 = textureSample(textures_0_, textures_0_sampler, _e22);
        local_2 = _e23;
    } else {
        let _e24 = i;
        if (i32(_e24) == 1i) {
            let _e28 = inUV_1;
            let _e29 = textureSample(textures_1_, textures_1_sampler, _e28);
            local_1 = _e29;
        } else {
            let _e30 = i;
            if (i32(_e30) == 2i) {
                let _e34 = inUV_1;
                let _e35 = textureSample(textures_2_, textures_2_sampler, _e34);
                local = _e35;
            } else {
                let _e36 = inUV_1;
                let _e37 = textureSample(textures_3_, textures_3_sampler, _e36);
                local = _e37;
            }
            let _e39 = local;
            local_1 = _e39;
        }
        let _e41 = local_1;
        local_2 = _e41;
    }
    let _e43 = local_2;
    let _e44 = inIndex_1;
    if (i32((_e44 & 1i)) == 0i) {
        let _e50 = inUV_1;
        let _e51 = textureSample(images_0_, linear, _e50);
        local_3 = _e51;
    } else {
        let _e52 = inUV_1;
        let _e53 = textureSample(images_1_, linear, _e52);
        local_3 = _e53;
    }
    let _e55 = local_3;
    outColor = (_e43 + _e55);
    return;
}

@fragment 
fn main(@location(0) @interpolate(flat) inIndex: i32, @location(1) inUV: vec2<f32>) -> FragmentOutput {
    inIndex_1 = inIndex;
    inUV_1 = inUV;
    main_1();
    let _e33 = outColor;
    return FragmentOutput(_e33);
}
