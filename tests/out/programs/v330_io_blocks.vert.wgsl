struct Uniforms {
    model: mat4x4<f32>,
    viewProjection: mat4x4<f32>,
    lightDir: vec3<f32>,
}

struct VertexOutput {
    @location(0) VS_OUT_normal: vec3<f32>,
    @location(1) @interpolate(flat) VS_OUT_id: i32,
    @location(2) VS_OUT_uv: vec2<f32>,
    @location(3) VS_OUT_uv_1: vec2<f32>,
    @builtin(position) gl_Position: vec4<f32>,
}

var<private> aPos_1: vec3<f32>;
var<private> aNormal_1: vec3<f32>;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;
var<private> VS_OUT_normal: vec3<f32>;
var<private> VS_OUT_id: i32;
var<private> VS_OUT_uv: array<vec2<f32>, 2>;
var<private> gl_VertexIndex_1: u32;
var<private> gl_Position: vec4<f32>;

fn main_1() {
    let _e11 = uniforms.model;
    let _e21 = aNormal_1;
    VS_OUT_normal = (mat3x3<f32>(_e11[0].xyz, _e11[1].xyz, _e11[2].xyz) * _e21);
    let _e24 = gl_VertexIndex_1;
    VS_OUT_id = i32(_e24);
    let _e28 = aPos_1;
    VS_OUT_uv[0i] = _e28.xy;
    let _e32 = aPos_1;
    VS_OUT_uv[1i] = _e32.yz;
    let _e35 = uniforms.viewProjection;
    let _e36 = uniforms.model;
    let _e38 = aPos_1;
    gl_Position = ((_e35 * _e36) * vec4<f32>(_e38.x, _e38.y, _e38.z, 1f));
    let _e46 = gl_Position;
    let _e48 = gl_Position;
    gl_Position.z = ((_e46.z + _e48.w) * 0.5f);
    return;
}

@vertex 
fn main(@location(0) aPos: vec3<f32>, @location(1) aNormal: vec3<f32>, @builtin(vertex_index) gl_VertexIndex: u32) -> VertexOutput {
    aPos_1 = aPos;
    aNormal_1 = aNormal;
    gl_VertexIndex_1 = gl_VertexIndex;
    main_1();
    let _e23 = VS_OUT_normal;
    let _e25 = VS_OUT_id;
    let _e28 = VS_OUT_uv[0];
    let _e30 = VS_OUT_uv[1];
    let _e32 = gl_Position;
    return VertexOutput(_e23, _e25, _e28, _e30, _e32);
}
