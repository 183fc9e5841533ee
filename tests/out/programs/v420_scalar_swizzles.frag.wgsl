struct FragmentOutput {
    @location(0) color: vec4<f32>,
}

var<private> spread_1: vec4<f32>;
var<private> color: vec4<f32>;

fn main_1() {
    var a: f32;

    let _e2 = spread_1;
    a = _e2.w;
    let _e5 = spread_1;
    let _e7 = a;
    let _e9 = (_e5.xyz * vec3(_e7));
    let _e10 = a;
    color = vec4<f32>(_e9.x, _e9.y, _e9.z, _e10);
    return;
}

@fragment 
fn main(@location(0) spread: vec4<f32>) -> FragmentOutput {
    spread_1 = spread;
    main_1();
    let _e7 = color;
    return FragmentOutput(_e7);
}
