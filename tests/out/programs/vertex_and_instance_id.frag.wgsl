struct FragmentOutput {
    @location(0) c: vec4<f32>,
}

var<private> shade_1: f32;
var<private> c: vec4<f32>;

fn main_1() {
    let _e2 = shade_1;
    c = vec4(_e2);
    return;
}

@fragment 
fn main(@location(0) shade: f32) -> FragmentOutput {
    shade_1 = shade;
    main_1();
    let _e7 = c;
    return FragmentOutput(_e7);
}
