struct FragmentOutput {
    @location(1) normalOut: vec4<f32>,
    @location(0) colorOut: vec4<f32>,
}

var<private> vUv_1: vec2<f32>;
var<private> vNormal_1: vec3<f32>;
var<private> normalOut: vec4<f32>;
var<private> colorOut: vec4<f32>;

fn main_1() {
    let _e4 = vUv_1;
    colorOut = vec4<f32>(_e4.x, _e4.y, 0f, 1f);
    let _e10 = vNormal_1;
    normalOut = vec4<f32>(_e10.x, _e10.y, _e10.z, 0f);
    return;
}

@fragment 
fn main(@location(1) vUv: vec2<f32>, @location(0) vNormal: vec3<f32>) -> FragmentOutput {
    vUv_1 = vUv;
    vNormal_1 = vNormal;
    main_1();
    let _e13 = normalOut;
    let _e15 = colorOut;
    return FragmentOutput(_e13, _e15);
}
