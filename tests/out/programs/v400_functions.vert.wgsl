struct Uniforms {
    model: mat4x4<f32>,
    viewProj: mat4x4<f32>,
    eye: vec3<f32>,
}

struct VertexOutput {
    @location(0) world: vec3<f32>,
    @builtin(position) gl_Position: vec4<f32>,
}

var<private> position_1: vec3<f32>;
var<private> world: vec3<f32>;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;
var<private> gl_Position: vec4<f32>;

fn transform(p: vec3<f32>, w: ptr<function, vec4<f32>>) {
    var p_1: vec3<f32>;

    p_1 = p;
    let _e11 = uniforms.model;
    let _e12 = p_1;
    (*w) = (_e11 * vec4<f32>(_e12.x, _e12.y, _e12.z, 1f));
    return;
}

fn main_1() {
    var w_1: vec4<f32>;

    let _e9 = position_1;
    transform(_e9, (&w_1));
    let _e12 = w_1;
    world = _e12.xyz;
    let _e15 = uniforms.viewProj;
    let _e16 = w_1;
    gl_Position = (_e15 * _e16);
    let _e19 = gl_Position;
    let _e21 = gl_Position;
    gl_Position.z = ((_e19.z + _e21.w) * 0.5f);
    return;
}

@vertex 
fn main(@location(0) position: vec3<f32>) -> VertexOutput {
    position_1 = position;
    main_1();
    let _e13 = world;
    let _e15 = gl_Position;
    return VertexOutput(_e13, _e15);
}
