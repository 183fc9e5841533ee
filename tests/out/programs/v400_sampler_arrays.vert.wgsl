struct Uniforms {
    uMvp: mat4x4<f32>,
    uLightSpace: array<mat4x4<f32>, 3>,
    uSplits: array<vec4<f32>, 3>,
    uBlend: f32,
}

struct VertexOutput {
    @location(0) vUv: vec2<f32>,
    @location(1) vWorld: vec3<f32>,
    @builtin(position) gl_Position: vec4<f32>,
}

var<private> aPos_1: vec3<f32>;
var<private> aUv_1: vec2<f32>;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;
var<private> vUv: vec2<f32>;
var<private> vWorld: vec3<f32>;
var<private> gl_Position: vec4<f32>;

fn glint_at_uSplits(i: i32) -> f32 {
    var i_1: i32;

    i_1 = i;
    let _e12 = i_1;
    let _e14 = uniforms.uSplits[_e12];
    return _e14.x;
}

fn main_1() {
    let _e12 = aUv_1;
    vUv = _e12;
    let _e13 = aPos_1;
    vWorld = _e13;
    let _e15 = uniforms.uMvp;
    let _e16 = aPos_1;
    gl_Position = (_e15 * vec4<f32>(_e16.x, _e16.y, _e16.z, 1f));
    let _e24 = gl_Position;
    let _e26 = gl_Position;
    gl_Position.z = ((_e24.z + _e26.w) * 0.5f);
    return;
}

@vertex 
fn main(@location(0) aPos: vec3<f32>, @location(1) aUv: vec2<f32>) -> VertexOutput {
    aPos_1 = aPos;
    aUv_1 = aUv;
    main_1();
    let _e21 = vUv;
    let _e23 = vWorld;
    let _e25 = gl_Position;
    return VertexOutput(_e21, _e23, _e25);
}
