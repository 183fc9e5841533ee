struct FragmentOutput {
    @location(0) color: vec4<f32>,
}

var<private> normal_1: vec3<f32>;
var<private> color: vec4<f32>;

fn main_1() {
    let _e2 = normal_1;
    let _e3 = normalize(_e2);
    color = vec4<f32>(_e3.x, _e3.y, _e3.z, 1f);
    return;
}

@fragment 
fn main(@location(0) normal: vec3<f32>) -> FragmentOutput {
    normal_1 = normal;
    main_1();
    let _e7 = color;
    return FragmentOutput(_e7);
}
