struct Palette {
    colors: array<vec4<f32>, 4>,
}

struct VertexOutput {
    @location(0) tint: vec4<f32>,
    @builtin(position) gl_Position: vec4<f32>,
}

@group(0) @binding(0) 
var<storage> palette: Palette;
var<private> position_1: vec3<f32>;
var<private> tint: vec4<f32>;
var<private> gl_VertexIndex_1: u32;
var<private> gl_Position: vec4<f32>;

fn main_1() {
    let _e6 = gl_VertexIndex_1;
    let _e12 = palette.colors[(i32(_e6) % 4i)];
    tint = _e12;
    let _e14 = position_1;
    gl_Position = vec4<f32>(_e14.x, _e14.y, _e14.z, 1f);
    let _e21 = gl_Position;
    let _e23 = gl_Position;
    gl_Position.z = ((_e21.z + _e23.w) * 0.5f);
    return;
}

@vertex 
fn main(@location(0) position: vec3<f32>, @builtin(vertex_index) gl_VertexIndex: u32) -> VertexOutput {
    position_1 = position;
    gl_VertexIndex_1 = gl_VertexIndex;
    main_1();
    let _e12 = tint;
    let _e14 = gl_Position;
    return VertexOutput(_e12, _e14);
}
