struct Uniforms {
    scale: f32,
    invert: u32,
}

struct FragmentOutput {
    @location(0) fragColor: vec4<f32>,
}

var<private> fragColor: vec4<f32>;
var<private> col_1: vec4<f32>;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;

fn main_1() {
    var c: vec4<f32>;

    let _e6 = col_1;
    c = _e6;
    let _e8 = uniforms.invert;
    if (_e8 != 0u) {
        let _e13 = c;
        c = (vec4(1f) - _e13);
    }
    let _e15 = c;
    fragColor = _e15;
    return;
}

@fragment 
fn main(@location(0) col: vec4<f32>) -> FragmentOutput {
    col_1 = col;
    main_1();
    let _e11 = fragColor;
    return FragmentOutput(_e11);
}
