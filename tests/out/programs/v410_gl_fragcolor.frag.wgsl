struct Uniforms {
    resolution: vec2<f32>,
}

struct FragmentOutput {
    @location(0) fragColor: vec4<f32>,
}

var<private> fragColor: vec4<f32>;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;
var<private> gl_FragCoord_1: vec4<f32>;
var<private> gl_FrontFacing_1: bool;

fn main_1() {
    var uv: vec2<f32>;
    var local: vec4<f32>;

    let _e4 = gl_FragCoord_1;
    let _e6 = uniforms.resolution;
    uv = (_e4.xy / _e6);
    let _e10 = gl_FrontFacing_1;
    if _e10 {
        let _e11 = uv;
        local = vec4<f32>(_e11.x, _e11.y, 0f, 1f);
    } else {
        local = vec4(1f);
    }
    let _e20 = local;
    fragColor = _e20;
    return;
}

@fragment 
fn main(@builtin(position) gl_FragCoord: vec4<f32>, @builtin(front_facing) gl_FrontFacing: bool) -> FragmentOutput {
    gl_FragCoord_1 = gl_FragCoord;
    gl_FrontFacing_1 = gl_FrontFacing;
    main_1();
    let _e9 = fragColor;
    return FragmentOutput(_e9);
}
