struct Camera {
    viewProjection: mat4x4<f32>,
    eye: vec3<f32>,
    exposure: f32,
}

struct VertexOutput {
    @location(0) toEye: vec3<f32>,
    @builtin(position) gl_Position: vec4<f32>,
}

@group(0) @binding(0) 
var<uniform> global: Camera;
var<private> position_1: vec3<f32>;
var<private> toEye: vec3<f32>;
var<private> gl_Position: vec4<f32>;

fn main_1() {
    let _e8 = global.eye;
    let _e9 = position_1;
    toEye = (_e8 - _e9);
    let _e12 = global.viewProjection;
    let _e13 = position_1;
    gl_Position = (_e12 * vec4<f32>(_e13.x, _e13.y, _e13.z, 1f));
    let _e21 = gl_Position;
    let _e23 = gl_Position;
    gl_Position.z = ((_e21.z + _e23.w) * 0.5f);
    return;
}

@vertex 
fn main(@location(0) position: vec3<f32>) -> VertexOutput {
    position_1 = position;
    main_1();
    let _e13 = toEye;
    let _e15 = gl_Position;
    return VertexOutput(_e13, _e15);
}
