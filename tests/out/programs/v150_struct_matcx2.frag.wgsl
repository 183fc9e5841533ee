struct FragmentOutput {
    @location(0) fragColor: vec4<f32>,
}

var<private> fragColor: vec4<f32>;
var<private> uv_1: vec2<f32>;

fn main_1() {
    let _e2 = uv_1;
    fragColor = vec4<f32>(_e2.x, _e2.y, 0f, 1f);
    return;
}

@fragment 
fn main(@location(0) uv: vec2<f32>) -> FragmentOutput {
    uv_1 = uv;
    main_1();
    let _e7 = fragColor;
    return FragmentOutput(_e7);
}
