struct Uniforms {
    col: vec4<f32>,
}

struct VertexOutput {
    @location(0) c: vec4<f32>,
    @builtin(position) gl_Position: vec4<f32>,
}

var<private> p_1: vec4<f32>;
var<private> c: vec4<f32>;
@group(0) @binding(0) 
var<uniform> uniforms: Uniforms;
var<private> gl_Position: vec4<f32>;

fn main_1() {
    let _e4 = uniforms.col;
    c = _e4;
    let _e6 = p_1;
    gl_Position = _e6;
    let _e8 = gl_Position;
    let _e10 = gl_Position;
    gl_Position.z = ((_e8.z + _e10.w) * 0.5f);
    return;
}

@vertex 
fn main(@location(0) p: vec4<f32>) -> VertexOutput {
    p_1 = p;
    main_1();
    let _e9 = c;
    let _e11 = gl_Position;
    return VertexOutput(_e9, _e11);
}
