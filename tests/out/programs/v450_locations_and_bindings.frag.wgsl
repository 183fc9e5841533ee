struct FragmentOutput {
    @location(0) fragColor: vec4<f32>,
}

var<private> tint_1: vec4<f32>;
var<private> uv_1: vec2<f32>;
var<private> fragColor: vec4<f32>;

fn main_1() {
    let _e3 = tint_1;
    let _e4 = uv_1;
    fragColor = (_e3 * vec4<f32>(_e4.x, _e4.y, 0f, 1f));
    return;
}

@fragment 
fn main(@location(1) tint: vec4<f32>, @location(0) uv: vec2<f32>) -> FragmentOutput {
    tint_1 = tint;
    uv_1 = uv;
    main_1();
    let _e11 = fragColor;
    return FragmentOutput(_e11);
}
