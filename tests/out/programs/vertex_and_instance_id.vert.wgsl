struct Uniforms {
    offsets: array<vec4<f32>, 8>,
}

struct VertexOutput {
    @location(0) shade: f32,
    @builtin(position) gl_Position: vec4<f32>,
}

var<private> p_1: vec4<f32>;
var<private> shade: f32;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;
var<private> gl_VertexIndex_1: u32;
var<private> gl_Position: vec4<f32>;
var<private> gl_InstanceIndex_1: u32;

fn main_1() {
    let _e5 = gl_VertexIndex_1;
    shade = (f32(i32(_e5)) * 0.01f);
    let _e12 = p_1;
    let _e13 = gl_InstanceIndex_1;
    let _e16 = uniforms.offsets[i32(_e13)];
    gl_Position = (_e12 + _e16);
    let _e19 = gl_Position;
    let _e21 = gl_Position;
    gl_Position.z = ((_e19.z + _e21.w) * 0.5f);
    return;
}

@vertex 
fn main(@location(0) p: vec4<f32>, @builtin(vertex_index) gl_VertexIndex: u32, @builtin(instance_index) gl_InstanceIndex: u32) -> VertexOutput {
    p_1 = p;
    gl_VertexIndex_1 = gl_VertexIndex;
    gl_InstanceIndex_1 = gl_InstanceIndex;
    main_1();
    let _e13 = shade;
    let _e15 = gl_Position;
    return VertexOutput(_e13, _e15);
}
