struct Uniforms {
    u_matrix: mat4x4<f32>,
    u_color: vec4<f32>,
}

struct VertexOutput {
    @location(0) v_texcoord: vec2<f32>,
    @builtin(position) gl_Position: vec4<f32>,
}

var<private> a_position_1: vec4<f32>;
var<private> a_texcoord_1: vec2<f32>;
var<private> v_texcoord: vec2<f32>;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;
var<private> gl_Position: vec4<f32>;

fn main_1() {
    let _e8 = uniforms.u_matrix;
    let _e9 = a_position_1;
    gl_Position = (_e8 * _e9);
    let _e11 = a_texcoord_1;
    v_texcoord = _e11;
    let _e13 = gl_Position;
    let _e15 = gl_Position;
    gl_Position.z = ((_e13.z + _e15.w) * 0.5f);
    return;
}

@vertex 
fn main(@location(0) a_position: vec4<f32>, @location(1) a_texcoord: vec2<f32>) -> VertexOutput {
    a_position_1 = a_position;
    a_texcoord_1 = a_texcoord;
    main_1();
    let _e15 = v_texcoord;
    let _e17 = gl_Position;
    return VertexOutput(_e15, _e17);
}
