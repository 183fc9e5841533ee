struct FragmentOutput {
    @location(0) fragColor: vec4<f32>,
}

var<private> color_1: vec4<f32>;
var<private> fragColor: vec4<f32>;

fn main_1() {
    let _e2 = color_1;
    fragColor = _e2;
    return;
}

@fragment 
fn main(@location(0) color: vec4<f32>) -> FragmentOutput {
    color_1 = color;
    main_1();
    let _e7 = fragColor;
    return FragmentOutput(_e7);
}
