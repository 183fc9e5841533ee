struct Uniforms {
    octaves: i32,
    persistence: f32,
    low: vec4<f32>,
    high: vec4<f32>,
}

struct FragmentOutput {
    @location(0) color: vec4<f32>,
}

var<private> height_1: f32;
var<private> color: vec4<f32>;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;

fn main_1() {
    let _e10 = height_1;
    switch i32((_e10 * 3f)) {
        case 0: {
            let _e14 = uniforms.low;
            color = _e14;
        }
        case 1: {
            let _e15 = uniforms.low;
            let _e16 = uniforms.high;
            color = mix(_e15, _e16, vec4(0.5f));
        }
        default: {
            let _e20 = uniforms.high;
            color = _e20;
        }
    }
    let _e21 = height_1;
    if (_e21 < 0f) {
        discard;
    } else {
        return;
    }
}

@fragment 
fn main(@location(0) height: f32) -> FragmentOutput {
    height_1 = height;
    main_1();
    let _e15 = color;
    return FragmentOutput(_e15);
}
