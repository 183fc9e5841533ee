struct VertexOutput {
    @location(0) dir: vec3<f32>,
    @builtin(position) gl_Position: vec4<f32>,
}

var<private> p_1: vec4<f32>;
var<private> dir: vec3<f32>;
var<private> gl_Position: vec4<f32>;

fn main_1() {
    let _e2 = p_1;
    dir = _e2.xyz;
    let _e5 = p_1;
    gl_Position = _e5;
    let _e7 = gl_Position;
    let _e9 = gl_Position;
    gl_Position.z = ((_e7.z + _e9.w) * 0.5f);
    return;
}

@vertex 
fn main(@location(0) p: vec4<f32>) -> VertexOutput {
    p_1 = p;
    main_1();
    let _e7 = dir;
    let _e9 = gl_Position;
    return VertexOutput(_e7, _e9);
}
