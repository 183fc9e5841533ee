struct VertexOutput {
    @location(0) height: f32,
    @builtin(position) gl_Position: vec4<f32>,
}

var<private> position_1: vec3<f32>;
var<private> height: f32;
var<private> gl_Position: vec4<f32>;

fn main_1() {
    let _e2 = position_1;
    height = _e2.y;
    let _e5 = position_1;
    gl_Position = vec4<f32>(_e5.x, _e5.y, _e5.z, 1f);
    let _e12 = gl_Position;
    let _e14 = gl_Position;
    gl_Position.z = ((_e12.z + _e14.w) * 0.5f);
    return;
}

@vertex 
fn main(@location(0) position: vec3<f32>) -> VertexOutput {
    position_1 = position;
    main_1();
    let _e7 = height;
    let _e9 = gl_Position;
    return VertexOutput(_e7, _e9);
}
