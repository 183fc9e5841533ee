struct Palette {
    colors: array<vec4<f32>, 4>,
}

struct FragmentOutput {
    @location(0) color: vec4<f32>,
}

@group(0) @binding(0) 
var<storage> palette: Palette;
var<private> tint_1: vec4<f32>;
var<private> color: vec4<f32>;

fn main_1() {
    let _e5 = tint_1;
    let _e9 = palette.colors[0];
    color = (_e5 * _e9);
    return;
}

@fragment 
fn main(@location(0) tint: vec4<f32>) -> FragmentOutput {
    tint_1 = tint;
    main_1();
    let _e10 = color;
    return FragmentOutput(_e10);
}
