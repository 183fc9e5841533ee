struct Uniforms {
    mvp: mat4x4<f32>,
}

struct VertexOutput {
    @location(0) normal: vec3<f32>,
    @builtin(position) gl_Position: vec4<f32>,
}

var<private> position_1: vec3<f32>;
var<private> inNormal_1: vec3<f32>;
var<private> normal: vec3<f32>;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;
var<private> gl_Position: vec4<f32>;

fn main_1() {
    let _e5 = inNormal_1;
    normal = _e5;
    let _e7 = uniforms.mvp;
    let _e8 = position_1;
    gl_Position = (_e7 * vec4<f32>(_e8.x, _e8.y, _e8.z, 1f));
    let _e16 = gl_Position;
    let _e18 = gl_Position;
    gl_Position.z = ((_e16.z + _e18.w) * 0.5f);
    return;
}

@vertex 
fn main(@location(0) position: vec3<f32>, @location(1) inNormal: vec3<f32>) -> VertexOutput {
    position_1 = position;
    inNormal_1 = inNormal;
    main_1();
    let _e13 = normal;
    let _e15 = gl_Position;
    return VertexOutput(_e13, _e15);
}
