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
    let _e19 = transforms.models[i32(_e15)];
    let _e20 = position_1;
    let _e22 = h;
    let _e25 = (_e20 + vec3<f32>(0f, _e22, 0f));
    gl_Position = (_e19 * vec4<f32>(_e25.x, _e25.y, _e25.z, 1f));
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
