// GLSL has no uniformity rule for derivatives; this keeps its meaning.
diagnostic(off, derivative_uniformity);

struct Uniforms {
    uWeight: array<vec4<f32>, 4>,
}

struct FragmentOutput {
    @location(0) fragColor: vec4<f32>,
}

var<private> fragColor: vec4<f32>;
var<private> vUv_1: vec2<f32>;
@group(0) @binding(1) 
var uLayer_0_: texture_2d<f32>;
@group(0) @binding(2) 
var uLayer_0_sampler: sampler;
@group(0) @binding(3) 
var uLayer_1_: texture_2d<f32>;
@group(0) @binding(4) 
var uLayer_1_sampler: sampler;
@group(0) @binding(5) 
var uLayer_2_: texture_2d<f32>;
@group(0) @binding(6) 
var uLayer_2_sampler: sampler;
@group(0) @binding(7) 
var uLayer_3_: texture_2d<f32>;
@group(0) @binding(8) 
var uLayer_3_sampler: sampler;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;

fn glint_at_uWeight(i: i32) -> f32 {
    var i_1: i32;

    i_1 = i;
    let _e14 = i_1;
    let _e16 = uniforms.uWeight[_e14];
    return _e16.x;
}

fn main_1() {
    var sum: vec4<f32> = vec4(0f);
    var i_2: i32 = 0i;
    var local: vec4<f32>;
    var local_1: vec4<f32>;
    var local_2: vec4<f32>;

    loop {
        let _e17 = i_2;
        if !((_e17 < 4i)) {
            break;
        }
        {
            let _e24 = sum;
            let _e25 = i_2;
            if (i32(_e25) == 0i) {
                let _e29 = vUv_1;
                let _e30 = textureSample(uLayer_0_, uLayer_0_sampler, _e29);
                local_2 = _e30;
            } else {
                let _e31 = i_2;
                if (i32(_e31) == 1i) {
                    let _e35 = vUv_1;
                    let _e36 = textureSample(uLayer_1_, uLayer_1_sampler, _e35);
                    local_1 = _e36;
                } else {
                    let _e37 = i_2;
                    if (i32(_e37) == 2i) {
                        let _e41 = vUv_1;
                        let _e42 = textureSample(uLayer_2_, uLayer_2_sampler, _e41);
                        local = _e42;
                    } else {
                        let _e43 = vUv_1;
                        let _e44 = textureSample(uLayer_3_, uLayer_3_sampler, _e43);
                        local = _e44;
                    }
                    let _e46 = local;
                    local_1 = _e46;
                }
                let _e48 = local_1;
                local_2 = _e48;
            }
            let _e50 = local_2;
            let _e51 = i_2;
            let _e53 = glint_at_uWeight(i32(_e51));
            sum = (_e24 + (_e50 * _e53));
        }
        continuing {
            let _e21 = i_2;
            i_2 = (_e21 + 1i);
        }
    }
    let _e56 = sum;
    fragColor = _e56;
    return;
}

@fragment 
fn main(@location(0) vUv: vec2<f32>) -> FragmentOutput {
    vUv_1 = vUv;
    main_1();
    let _e25 = fragColor;
    return FragmentOutput(_e25);
}
