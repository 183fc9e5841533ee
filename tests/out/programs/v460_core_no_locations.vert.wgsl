struct Uniforms {
    mvp: mat4x4<f32>,
    gamma: f32,
}

struct VertexOutput {
    @location(0) fragColor: vec3<f32>,
    @builtin(position) gl_Position: vec4<f32>,
}

var<private> inPos_1: vec3<f32>;
var<private> inColor_1: vec3<f32>;
var<private> fragColor: vec3<f32>;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;
var<private> gl_Position: vec4<f32>;

fn main_1() {
    let _e7 = inColor_1;
    fragColor = _e7;
    let _e9 = uniforms.mvp;
    let _e10 = inPos_1;
    gl_Position = (_e9 * vec4<f32>(_e10.x, _e10.y, _e10.z, 1f));
    return;
}

@vertex 
fn main(@location(0) inPos: vec3<f32>, @location(1) inColor: vec3<f32>) -> VertexOutput {
    inPos_1 = inPos;
    inColor_1 = inColor;
    main_1();
    let _e15 = fragColor;
    let _e17 = gl_Position;
    return VertexOutput(_e15, _e17);
}
