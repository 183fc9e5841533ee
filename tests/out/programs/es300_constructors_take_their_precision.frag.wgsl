struct Uniforms {
    k: f32,
}

struct FragmentOutput {
    @location(0) color: vec4<f32>,
}

@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;
var<private> uv_1: vec2<f32>;
var<private> color: vec4<f32>;

fn twice(x: f32) -> f32 {
    var x_1: f32;

    x_1 = x;
    let _e6 = x_1;
    return (_e6 * 2f);
}

fn main_1() {
    var x_2: f32;

    let _e4 = uniforms.k;
    x_2 = _e4;
    let _e6 = uv_1;
    let _e7 = x_2;
    let _e8 = twice(_e7);
    color = (vec4<f32>(_e6.x, _e6.y, _e8, 1f) * vec4(0.5f));
    return;
}

@fragment 
fn main(@location(0) uv: vec2<f32>) -> FragmentOutput {
    uv_1 = uv;
    main_1();
    let _e9 = color;
    return FragmentOutput(_e9);
}
