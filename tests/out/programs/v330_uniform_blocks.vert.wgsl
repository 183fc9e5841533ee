struct Matrices {
    projection: mat4x4<f32>,
    view: mat4x4<f32>,
}

struct Object {
    model: mat4x4<f32>,
    tint: vec4<f32>,
}

struct Uniforms {
    time: f32,
}

struct VertexOutput {
    @location(0) vTint: vec4<f32>,
    @builtin(position) gl_Position: vec4<f32>,
}

@group(0) @binding(1) 
var<uniform> global: Matrices;
@group(0) @binding(2) 
var<uniform> object: Object;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;
var<private> position_1: vec3<f32>;
var<private> vTint: vec4<f32>;
var<private> gl_Position: vec4<f32>;

fn main_1() {
    let _e13 = object;
    let _e15 = uniforms.time;
    vTint = (_e13.tint * _e15);
    let _e18 = global.projection;
    let _e19 = global.view;
    let _e21 = object;
    let _e24 = position_1;
    gl_Position = (((_e18 * _e19) * _e21.model) * vec4<f32>(_e24.x, _e24.y, _e24.z, 1f));
    let _e32 = gl_Position;
    let _e34 = gl_Position;
    gl_Position.z = ((_e32.z + _e34.w) * 0.5f);
    return;
}

@vertex 
fn main(@location(0) position: vec3<f32>) -> VertexOutput {
    position_1 = position;
    main_1();
    let _e18 = vTint;
    let _e20 = gl_Position;
    return VertexOutput(_e18, _e20);
}
