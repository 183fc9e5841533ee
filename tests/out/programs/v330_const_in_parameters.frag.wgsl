struct FragmentOutput {
    @location(0) color: vec4<f32>,
}

var<private> shade_1: f32;
var<private> color: vec4<f32>;

fn grey(v: f32, alpha: f32) -> vec4<f32> {
    let _e4 = vec3(v);
    return vec4<f32>(_e4.x, _e4.y, _e4.z, alpha);
}

fn main_1() {
    let _e2 = shade_1;
    let _e4 = grey(_e2, 1f);
    color = _e4;
    return;
}

@fragment 
fn main(@location(0) shade: f32) -> FragmentOutput {
    shade_1 = shade;
    main_1();
    let _e7 = color;
    return FragmentOutput(_e7);
}
