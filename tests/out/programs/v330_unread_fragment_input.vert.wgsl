struct VertexOutput {
    @location(0) normal: vec3<f32>,
    @builtin(position) gl_Position: vec4<f32>,
}

var<private> position_1: vec3<f32>;
var<private> normal: vec3<f32>;
var<private> gl_Position: vec4<f32>;

fn main_1() {
    let _e2 = position_1;
    normal = _e2;
    let _e4 = position_1;
    gl_Position = vec4<f32>(_e4.x, _e4.y, _e4.z, 1f);
    let _e11 = gl_Position;
    let _e13 = gl_Position;
    gl_Position.z = ((_e11.z + _e13.w) * 0.5f);
    return;
}

@vertex 
fn main(@location(0) position: vec3<f32>) -> VertexOutput {
    position_1 = position;
    main_1();
    let _e7 = normal;
    let _e9 = gl_Position;
    return VertexOutput(_e7, _e9);
}
