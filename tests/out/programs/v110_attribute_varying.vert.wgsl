struct Uniforms {
    uMVP: mat4x4<f32>,
    uAlpha: f32,
}

struct VertexOutput {
    @location(0) vColor: vec3<f32>,
    @builtin(position) gl_Position: vec4<f32>,
}

var<private> aPosition_1: vec4<f32>;
var<private> aColor_1: vec3<f32>;
var<private> vColor: vec3<f32>;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;
var<private> gl_Position: vec4<f32>;

fn main_1() {
    let _e7 = aColor_1;
    vColor = _e7;
    let _e9 = uniforms.uMVP;
    let _e10 = aPosition_1;
    gl_Position = (_e9 * _e10);
    let _e13 = gl_Position;
    let _e15 = gl_Position;
    gl_Position.z = ((_e13.z + _e15.w) * 0.5f);
    return;
}

@vertex 
fn main(@location(0) aPosition: vec4<f32>, @location(1) aColor: vec3<f32>) -> VertexOutput {
    aPosition_1 = aPosition;
    aColor_1 = aColor;
    main_1();
    let _e15 = vColor;
    let _e17 = gl_Position;
    return VertexOutput(_e15, _e17);
}
