struct Uniforms {
    uMvp: mat4x4<f32>,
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

fn main_1() {
    let _e6 = aUv_1;
    vUv = _e6;
    let _e7 = aPos_1;
    vWorld = _e7;
    let _e9 = uniforms.uMvp;
    let _e10 = aPos_1;
    gl_Position = (_e9 * vec4<f32>(_e10.x, _e10.y, _e10.z, 1f));
    let _e18 = gl_Position;
    let _e20 = gl_Position;
    gl_Position.z = ((_e18.z + _e20.w) * 0.5f);
    return;
}

@vertex 
fn main(@location(0) aPos: vec3<f32>, @location(1) aUv: vec2<f32>) -> VertexOutput {
    aPos_1 = aPos;
    aUv_1 = aUv;
    main_1();
    let _e15 = vUv;
    let _e17 = vWorld;
    let _e19 = gl_Position;
    return VertexOutput(_e15, _e17, _e19);
}
