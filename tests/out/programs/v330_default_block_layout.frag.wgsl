struct Camera {
    viewProjection: mat4x4<f32>,
    eye: vec3<f32>,
    exposure: f32,
}

struct FragmentOutput {
    @location(0) color: vec4<f32>,
}

@group(0) @binding(0) 
var<uniform> global: Camera;
var<private> toEye_1: vec3<f32>;
var<private> color: vec4<f32>;

fn main_1() {
    let _e8 = toEye_1;
    let _e10 = global.exposure;
    let _e12 = (normalize(_e8) * exp2(_e10));
    color = vec4<f32>(_e12.x, _e12.y, _e12.z, 1f);
    return;
}

@fragment 
fn main(@location(0) toEye: vec3<f32>) -> FragmentOutput {
    toEye_1 = toEye;
    main_1();
    let _e13 = color;
    return FragmentOutput(_e13);
}
