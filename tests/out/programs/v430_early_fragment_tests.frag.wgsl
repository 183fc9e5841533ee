struct FragmentOutput {
    @location(0) color: vec4<f32>,
}

var<private> normal_1: vec3<f32>;
var<private> color: vec4<f32>;

fn main_1() {
    let _e2 = normal_1;
    let _e8 = ((normalize(_e2) * 0.5f) + vec3(0.5f));
    color = vec4<f32>(_e8.x, _e8.y, _e8.z, 1f);
    return;
}

@fragment 
fn main(@location(0) normal: vec3<f32>) -> FragmentOutput {
    normal_1 = normal;
    main_1();
    let _e7 = color;
    return FragmentOutput(_e7);
}
