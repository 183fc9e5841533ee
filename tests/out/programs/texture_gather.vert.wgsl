struct Uniforms {
    modelViewProjection: mat4x4<f32>,
    lightViewProjection: mat4x4<f32>,
}

struct VertexOutput {
    @location(0) uv: vec2<f32>,
    @location(1) lightCoord: vec4<f32>,
    @builtin(position) gl_Position: vec4<f32>,
}

@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;
var<private> position_1: vec3<f32>;
var<private> uv: vec2<f32>;
var<private> lightCoord: vec4<f32>;
var<private> gl_Position: vec4<f32>;

fn main_1() {
    let _e7 = position_1;
    uv = ((_e7.xy * 0.5f) + vec2(0.5f));
    let _e14 = uniforms.lightViewProjection;
    let _e15 = position_1;
    lightCoord = (_e14 * vec4<f32>(_e15.x, _e15.y, _e15.z, 1f));
    let _e23 = uniforms.modelViewProjection;
    let _e24 = position_1;
    gl_Position = (_e23 * vec4<f32>(_e24.x, _e24.y, _e24.z, 1f));
    let _e32 = gl_Position;
    let _e34 = gl_Position;
    gl_Position.z = ((_e32.z + _e34.w) * 0.5f);
    return;
}

@vertex 
fn main(@location(0) position: vec3<f32>) -> VertexOutput {
    position_1 = position;
    main_1();
    let _e13 = uv;
    let _e15 = lightCoord;
    let _e17 = gl_Position;
    return VertexOutput(_e13, _e15, _e17);
}
