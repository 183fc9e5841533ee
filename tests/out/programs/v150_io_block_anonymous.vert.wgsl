struct Uniforms {
    mvp: mat4x4<f32>,
}

struct VertexOutput {
    @location(0) @interpolate(linear) Shading_tint: vec3<f32>,
    @location(1) Shading_depth: f32,
    @location(2) @interpolate(flat) Ids_instance: i32,
    @builtin(position) gl_Position: vec4<f32>,
}

var<private> position_1: vec4<f32>;
var<private> color_1: vec3<f32>;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;
var<private> Shading_tint: vec3<f32>;
var<private> Shading_depth: f32;
var<private> Ids_instance: i32;
var<private> gl_InstanceIndex_1: u32;
var<private> gl_Position: vec4<f32>;

fn main_1() {
    let _e7 = color_1;
    Shading_tint = _e7;
    let _e8 = position_1;
    Shading_depth = _e8.z;
    let _e11 = gl_InstanceIndex_1;
    Ids_instance = i32(_e11);
    let _e14 = uniforms.mvp;
    let _e15 = position_1;
    gl_Position = (_e14 * _e15);
    let _e18 = gl_Position;
    let _e20 = gl_Position;
    gl_Position.z = ((_e18.z + _e20.w) * 0.5f);
    return;
}

@vertex 
fn main(@location(0) position: vec4<f32>, @location(1) color: vec3<f32>, @builtin(instance_index) gl_InstanceIndex: u32) -> VertexOutput {
    position_1 = position;
    color_1 = color;
    gl_InstanceIndex_1 = gl_InstanceIndex;
    main_1();
    let _e19 = Shading_tint;
    let _e21 = Shading_depth;
    let _e23 = Ids_instance;
    let _e25 = gl_Position;
    return VertexOutput(_e19, _e21, _e23, _e25);
}
