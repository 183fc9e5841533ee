struct Uniforms {
    mvp: mat4x4<f32>,
    palette: array<vec4<f32>, 4>,
}

struct VertexOutput {
    @location(0) @interpolate(flat) vMaterial: i32,
    @location(1) @interpolate(linear) vScreen: vec2<f32>,
    @location(2) vNormal: vec3<f32>,
    @location(3) vDepth: f32,
    @builtin(position) gl_Position: vec4<f32>,
}

var<private> position_1: vec4<f32>;
var<private> material_1: i32;
var<private> vMaterial: i32;
var<private> vScreen: vec2<f32>;
var<private> vNormal: vec3<f32>;
var<private> vDepth: f32;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;
var<private> gl_Position: vec4<f32>;

fn main_1() {
    let _e11 = uniforms.mvp;
    let _e12 = position_1;
    gl_Position = (_e11 * _e12);
    let _e14 = material_1;
    vMaterial = _e14;
    let _e15 = gl_Position;
    let _e17 = gl_Position;
    vScreen = (_e15.xy / vec2(_e17.w));
    let _e21 = position_1;
    vNormal = normalize(_e21.xyz);
    let _e24 = gl_Position;
    vDepth = _e24.z;
    let _e27 = gl_Position;
    let _e29 = gl_Position;
    gl_Position.z = ((_e27.z + _e29.w) * 0.5f);
    return;
}

@vertex 
fn main(@location(0) position: vec4<f32>, @location(1) material: i32) -> VertexOutput {
    position_1 = position;
    material_1 = material;
    main_1();
    let _e21 = vMaterial;
    let _e23 = vScreen;
    let _e25 = vNormal;
    let _e27 = vDepth;
    let _e29 = gl_Position;
    return VertexOutput(_e21, _e23, _e25, _e27, _e29);
}
