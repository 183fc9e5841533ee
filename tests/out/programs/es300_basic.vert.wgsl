struct Uniforms {
    u_worldViewProjection: mat4x4<f32>,
    u_world: mat4x4<f32>,
    u_reverseLightDirection: vec3<f32>,
    u_color: vec4<f32>,
}

struct VertexOutput {
    @location(0) v_normal: vec3<f32>,
    @builtin(position) gl_Position: vec4<f32>,
}

var<private> a_position_1: vec4<f32>;
var<private> a_normal_1: vec3<f32>;
var<private> v_normal: vec3<f32>;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;
var<private> gl_Position: vec4<f32>;

fn main_1() {
    let _e12 = uniforms.u_worldViewProjection;
    let _e13 = a_position_1;
    gl_Position = (_e12 * _e13);
    let _e15 = uniforms.u_world;
    let _e25 = a_normal_1;
    v_normal = (mat3x3<f32>(_e15[0].xyz, _e15[1].xyz, _e15[2].xyz) * _e25);
    let _e28 = gl_Position;
    let _e30 = gl_Position;
    gl_Position.z = ((_e28.z + _e30.w) * 0.5f);
    return;
}

@vertex 
fn main(@location(0) a_position: vec4<f32>, @location(1) a_normal: vec3<f32>) -> VertexOutput {
    a_position_1 = a_position;
    a_normal_1 = a_normal;
    main_1();
    let _e19 = v_normal;
    let _e21 = gl_Position;
    return VertexOutput(_e19, _e21);
}
