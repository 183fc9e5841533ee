struct FragmentOutput {
    @location(0) color: vec4<f32>,
}

var<private> uv_1: vec2<f32>;
var<private> corner_1: i32;
var<private> color: vec4<f32>;

fn main_1() {
    var weights: array<f32, 3> = array<f32, 3>(0.25f, 0.5f, 0.25f);

    let _e8 = uv_1;
    let _e9 = corner_1;
    let _e11 = weights[_e9];
    color = vec4<f32>(_e8.x, _e8.y, _e11, 1f);
    return;
}

@fragment 
fn main(@location(0) uv: vec2<f32>, @location(1) @interpolate(flat) corner: i32) -> FragmentOutput {
    uv_1 = uv;
    corner_1 = corner;
    main_1();
    let _e11 = color;
    return FragmentOutput(_e11);
}
