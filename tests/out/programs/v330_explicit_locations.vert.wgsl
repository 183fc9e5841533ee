struct Uniforms {
    mvp: mat4x4<f32>,
}

struct VertexOutput {
    @location(0) vNormal: vec3<f32>,
    @location(1) vUv: vec2<f32>,
    @builtin(position) gl_Position: vec4<f32>,
}

var<private> position_1: vec4<f32>;
var<private> normal_1: vec3<f32>;
var<private> uv_1: vec2<f32>;
var<private> color_1: vec4<f32>;
var<private> vNormal: vec3<f32>;
var<private> vUv: vec2<f32>;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;
var<private> gl_Position: vec4<f32>;

fn main_1() {
    let _e8 = normal_1;
    vNormal = _e8;
    let _e9 = uv_1;
    vUv = _e9;
    let _e11 = uniforms.mvp;
    let _e12 = position_1;
    let _e14 = color_1;
    gl_Position = ((_e11 * _e12) + (_e14 * 0f));
    let _e19 = gl_Position;
    let _e21 = gl_Position;
    gl_Position.z = ((_e19.z + _e21.w) * 0.5f);
    return;
}

@vertex 
fn main(@location(2) position: vec4<f32>, @location(1) normal: vec3<f32>, @location(3) uv: vec2<f32>, @location(0) color: vec4<f32>) -> VertexOutput {
    position_1 = position;
    normal_1 = normal;
    uv_1 = uv;
    color_1 = color;
    main_1();
    let _e23 = vNormal;
    let _e25 = vUv;
    let _e27 = gl_Position;
    return VertexOutput(_e23, _e25, _e27);
}
