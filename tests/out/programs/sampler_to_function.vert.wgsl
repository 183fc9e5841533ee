struct VertexOutput {
    @location(0) uv: vec2<f32>,
    @builtin(position) gl_Position: vec4<f32>,
}

var<private> pos_1: vec2<f32>;
var<private> uv: vec2<f32>;
var<private> gl_Position: vec4<f32>;

fn main_1() {
    let _e2 = pos_1;
    uv = _e2;
    let _e4 = pos_1;
    gl_Position = vec4<f32>(_e4.x, _e4.y, 0f, 1f);
    let _e11 = gl_Position;
    let _e13 = gl_Position;
    gl_Position.z = ((_e11.z + _e13.w) * 0.5f);
    return;
}

@vertex 
fn main(@location(0) pos: vec2<f32>) -> VertexOutput {
    pos_1 = pos;
    main_1();
    let _e7 = uv;
    let _e9 = gl_Position;
    return VertexOutput(_e7, _e9);
}
