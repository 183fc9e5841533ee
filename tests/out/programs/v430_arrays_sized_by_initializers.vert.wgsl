struct VertexOutput {
    @location(0) uv: vec2<f32>,
    @location(1) @interpolate(flat) corner: i32,
    @builtin(position) gl_Position: vec4<f32>,
}

const corners: array<vec2<f32>, 3> = array<vec2<f32>, 3>(vec2<f32>(-1f, -1f), vec2<f32>(3f, -1f), vec2<f32>(-1f, 3f));

var<private> uv: vec2<f32>;
var<private> corner: i32;
var<private> gl_VertexIndex_1: u32;
var<private> gl_Position: vec4<f32>;

fn main_1() {
    var scale: array<f32, 3> = array<f32, 3>(1f, 1f, 1f);
    var order: array<i32, 3> = array<i32, 3>(0i, 1i, 2i);
    var local: array<vec2<f32>, 3> = corners;
    var local_1: array<vec2<f32>, 3> = corners;

    let _e14 = gl_VertexIndex_1;
    let _e19 = order[(i32(_e14) % 3i)];
    corner = _e19;
    let _e20 = corner;
    let _e24 = local[_e20];
    uv = ((_e24 * 0.5f) + vec2(0.5f));
    let _e31 = corner;
    let _e35 = local_1[_e31];
    let _e36 = corner;
    let _e38 = scale[_e36];
    let _e39 = (_e35 * _e38);
    gl_Position = vec4<f32>(_e39.x, _e39.y, 0f, 1f);
    let _e46 = gl_Position;
    let _e48 = gl_Position;
    gl_Position.z = ((_e46.z + _e48.w) * 0.5f);
    return;
}

@vertex 
fn main(@builtin(vertex_index) gl_VertexIndex: u32) -> VertexOutput {
    gl_VertexIndex_1 = gl_VertexIndex;
    main_1();
    let _e9 = uv;
    let _e11 = corner;
    let _e13 = gl_Position;
    return VertexOutput(_e9, _e11, _e13);
}
