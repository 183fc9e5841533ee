struct Transforms {
    models: array<mat4x4<f32>>,
}

struct VertexOutput {
    @builtin(position) gl_Position: vec4<f32>,
}

@group(0) @binding(0) 
var<storage> transforms: Transforms;
@group(0) @binding(1) 
var heights: texture_storage_2d<r32float,read>;
var<private> position_1: vec3<f32>;
var<private> gl_VertexIndex_1: u32;
var<private> gl_Position: vec4<f32>;
var<private> gl_InstanceIndex_1: u32;

fn main_1() {
    var h: f32;

    let _e6 = gl_VertexIndex_1;
    let _e10 = textureLoad(heights, vec2<i32>(i32(_e6), 0i));
    h = _e10.x;
    let _e15 = gl_InstanceIndex_1;
    let _e18 = transforms.models[_e15];
    let _e19 = position_1;
    let _e21 = h;
    let _e24 = (_e19 + vec3<f32>(0f, _e21, 0f));
    gl_Position = (_e18 * vec4<f32>(_e24.x, _e24.y, _e24.z, 1f));
    return;
}

@vertex 
fn main(@location(0) position: vec3<f32>, @builtin(vertex_index) gl_VertexIndex: u32, @builtin(instance_index) gl_InstanceIndex: u32) -> VertexOutput {
    position_1 = position;
    gl_VertexIndex_1 = gl_VertexIndex;
    gl_InstanceIndex_1 = gl_InstanceIndex;
    main_1();
    let _e14 = gl_Position;
    return VertexOutput(_e14);
}
