struct VertexOutput {
    @location(0) @interpolate(flat) instance: i32,
    @location(1) shade: f32,
    @builtin(position) gl_Position: vec4<f32>,
}

var<private> position_1: vec3<f32>;
var<private> instance: i32;
var<private> shade: f32;
var<private> gl_InstanceIndex_1: u32;
var<private> gl_VertexIndex_1: u32;
var<private> gl_Position: vec4<f32>;

fn main_1() {
    var corner: i32;

    let _e4 = gl_InstanceIndex_1;
    instance = i32(_e4);
    let _e7 = gl_VertexIndex_1;
    corner = ((i32(_e7) % 3i) - 1i);
    let _e14 = corner;
    shade = f32(_e14);
    let _e17 = position_1;
    gl_Position = vec4<f32>(_e17.x, _e17.y, _e17.z, 1f);
    return;
}

@vertex 
fn main(@location(0) position: vec3<f32>, @builtin(instance_index) gl_InstanceIndex: u32, @builtin(vertex_index) gl_VertexIndex: u32) -> VertexOutput {
    position_1 = position;
    gl_InstanceIndex_1 = gl_InstanceIndex;
    gl_VertexIndex_1 = gl_VertexIndex;
    main_1();
    let _e13 = instance;
    let _e15 = shade;
    let _e17 = gl_Position;
    return VertexOutput(_e13, _e15, _e17);
}
