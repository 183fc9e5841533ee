struct Frame {
    viewProjection: mat4x4<f32>,
    lightDirection: vec4<f32>,
}

struct Object {
    model: mat4x4<f32>,
}

struct VertexOutput {
    @location(0) vNormal: vec3<f32>,
    @location(1) vUv: vec2<f32>,
    @builtin(position) gl_Position: vec4<f32>,
}

@group(0) @binding(0) 
var<uniform> frame: Frame;
@group(2) @binding(0) 
var<uniform> object: Object;
var<private> position_1: vec3<f32>;
var<private> normal_1: vec3<f32>;
var<private> uv_1: vec2<f32>;
var<private> vNormal: vec3<f32>;
var<private> vUv: vec2<f32>;
var<private> gl_Position: vec4<f32>;

fn main_1() {
    let _e13 = object;
    let _e24 = normal_1;
    vNormal = (mat3x3<f32>(_e13.model[0].xyz, _e13.model[1].xyz, _e13.model[2].xyz) * _e24);
    let _e26 = uv_1;
    vUv = _e26;
    let _e28 = frame;
    let _e30 = object;
    let _e33 = position_1;
    gl_Position = ((_e28.viewProjection * _e30.model) * vec4<f32>(_e33.x, _e33.y, _e33.z, 1f));
    return;
}

@vertex 
fn main(@location(0) position: vec3<f32>, @location(1) normal: vec3<f32>, @location(2) uv: vec2<f32>) -> VertexOutput {
    position_1 = position;
    normal_1 = normal;
    uv_1 = uv;
    main_1();
    let _e25 = vNormal;
    let _e27 = vUv;
    let _e29 = gl_Position;
    return VertexOutput(_e25, _e27, _e29);
}
