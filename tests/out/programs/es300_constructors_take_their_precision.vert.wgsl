struct VertexOutput {
    @location(0) uv: vec2<f32>,
    @builtin(position) gl_Position: vec4<f32>,
}

var<private> position_1: vec2<f32>;
var<private> uv: vec2<f32>;
var<private> gl_Position: vec4<f32>;

fn main_1() {
    let _e2 = position_1;
    uv = ((_e2 * 0.5f) + vec2(0.5f));
    let _e9 = position_1;
    gl_Position = vec4<f32>(_e9.x, _e9.y, 0f, 1f);
    let _e16 = gl_Position;
    let _e18 = gl_Position;
    gl_Position.z = ((_e16.z + _e18.w) * 0.5f);
    return;
}

@vertex 
fn main(@location(0) position: vec2<f32>) -> VertexOutput {
    position_1 = position;
    main_1();
    let _e7 = uv;
    let _e9 = gl_Position;
    return VertexOutput(_e7, _e9);
}
