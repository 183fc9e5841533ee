struct Uniforms {
    ModelViewProjection: mat4x4<f32>,
    LightDir: vec3<f32>,
    DiffuseProduct: vec4<f32>,
}

struct VertexOutput {
    @location(0) @interpolate(flat) color: vec4<f32>,
    @builtin(position) gl_Position: vec4<f32>,
}

var<private> vPosition_1: vec4<f32>;
var<private> vFaceNormal_1: vec3<f32>;
var<private> color: vec4<f32>;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;
var<private> gl_Position: vec4<f32>;

fn main_1() {
    let _e9 = vFaceNormal_1;
    let _e11 = uniforms.LightDir;
    let _e15 = uniforms.DiffuseProduct;
    color = (max(dot(normalize(_e9), _e11), 0f) * _e15);
    let _e18 = uniforms.ModelViewProjection;
    let _e19 = vPosition_1;
    gl_Position = (_e18 * _e19);
    let _e22 = gl_Position;
    let _e24 = gl_Position;
    gl_Position.z = ((_e22.z + _e24.w) * 0.5f);
    return;
}

@vertex 
fn main(@location(0) vPosition: vec4<f32>, @location(1) vFaceNormal: vec3<f32>) -> VertexOutput {
    vPosition_1 = vPosition;
    vFaceNormal_1 = vFaceNormal;
    main_1();
    let _e17 = color;
    let _e19 = gl_Position;
    return VertexOutput(_e17, _e19);
}
