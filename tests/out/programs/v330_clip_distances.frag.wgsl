struct FragmentOutput {
    @location(0) fragColor: vec4<f32>,
}

var<private> vWorld_1: vec3<f32>;
var<private> fragColor: vec4<f32>;

fn main_1() {
    let _e2 = vWorld_1;
    let _e3 = fract(_e2);
    fragColor = vec4<f32>(_e3.x, _e3.y, _e3.z, 1f);
    return;
}

@fragment 
fn main(@location(0) vWorld: vec3<f32>) -> FragmentOutput {
    vWorld_1 = vWorld;
    main_1();
    let _e7 = fragColor;
    return FragmentOutput(_e7);
}
